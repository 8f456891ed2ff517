"""Saving and loading simulation results: the only module that touches result files.

A scenario's folder ``results/<study>/<scenario>/`` holds

- ``data.npz``: every array of the run (SI units; names say the unit where it is not SI),
- ``metrics.json``: the scalar numbers and predicates that claims refer to,
- ``trajectory.csv``: the tidy table ``t, agent, x, y[, z], theta`` of what the agents did,
- ``provenance.json``: package versions, config hash and git revision (a sidecar).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mamp.repro.errors import ResultsError

TRAJECTORY_COLUMNS = ("t", "agent", "x", "y")
Metric = float | int | bool | str | None


@dataclass(frozen=True)
class SimulationResult:
    """What a simulation returns: arrays, scalar metrics and the agents' trajectory."""

    arrays: Mapping[str, np.ndarray]
    metrics: Mapping[str, Metric]
    trajectory: pd.DataFrame | None = None
    provenance: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.trajectory is not None:
            missing = [c for c in TRAJECTORY_COLUMNS if c not in self.trajectory.columns]
            if missing:
                raise ValueError(f"trajectory lacks the columns {missing}")


def _plain(value: Any) -> Metric:
    """A JSON-ready scalar; NaN and infinities become None (JSON has no NaN)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        number = float(value)
        return number if math.isfinite(number) else None
    if value is None or isinstance(value, str):
        return value
    raise TypeError(f"metric values must be scalars, got {type(value).__name__}")


def storable_array(name: str, value: Any) -> np.ndarray:
    """An array npz can hold without pickling: object arrays become float or text arrays."""
    array = np.asarray(value)
    if array.dtype != object:
        return array
    try:
        return array.astype(float)
    except (TypeError, ValueError):
        pass
    if all(isinstance(item, str) for item in array.ravel()):
        return array.astype(str)
    raise TypeError(f"array {name!r} mixes types that npz cannot store without pickling")


def save_result(result: SimulationResult, folder: Path) -> list[Path]:
    """Write the result's files into ``folder`` and return their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    np.savez_compressed(folder / "data.npz", **{k: storable_array(k, v) for k, v in result.arrays.items()})
    written.append(folder / "data.npz")
    metrics = {key: _plain(value) for key, value in result.metrics.items()}
    (folder / "metrics.json").write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    written.append(folder / "metrics.json")
    trajectory = result.trajectory
    if trajectory is None:
        trajectory = pd.DataFrame(columns=list(TRAJECTORY_COLUMNS))
    trajectory.to_csv(folder / "trajectory.csv", index=False, float_format="%.10g")
    written.append(folder / "trajectory.csv")
    (folder / "provenance.json").write_text(
        json.dumps(dict(result.provenance), indent=2, sort_keys=True, default=str) + "\n"
    )
    written.append(folder / "provenance.json")
    return written


def load_metrics(folder: Path) -> dict[str, Metric]:
    path = folder / "metrics.json"
    if not path.is_file():
        raise ResultsError(f"{path} is missing: run the scenario first (snakemake or python -m mamp run)")
    return json.loads(path.read_text())


def load_result(folder: Path, trajectory: bool = True) -> SimulationResult:
    """Read back what :func:`save_result` wrote."""
    data_path = folder / "data.npz"
    if not data_path.is_file():
        raise ResultsError(f"{data_path} is missing: run the scenario first")
    with np.load(data_path, allow_pickle=False) as data:
        arrays = {key: data[key] for key in data.files}
    frame = pd.read_csv(folder / "trajectory.csv") if trajectory else None
    provenance_path = folder / "provenance.json"
    provenance = json.loads(provenance_path.read_text()) if provenance_path.is_file() else {}
    return SimulationResult(arrays, load_metrics(folder), frame, provenance)


def save_table(frame: pd.DataFrame, csv_path: Path, md_path: Path, title: str = "") -> None:
    """Write a table as CSV and as a Markdown table (with an optional title line)."""
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    frame.to_csv(csv_path, index=False, float_format="%.6g")
    header = f"**{title}**\n\n" if title else ""
    md_path.write_text(header + frame.to_markdown(index=False, floatfmt=".4g") + "\n")
