"""Measured run times shipped with the source: ``paper/run_times.csv`` (issue 29).

A fresh clone has no ``results/``, so its documentation and ``mamp list`` would say "run time unknown"
everywhere. The pipeline's ``run_times`` rule collects every scenario's wall time from its
``provenance.json`` (``elapsed_s``) into ``paper/run_times.csv``, kept for the scenarios it did not rerun;
each row carries the parameters' hash it was measured with, the date and the machine, so a row whose
scenario has changed since is not shown as its time. Where a run exists locally its own provenance wins.
"""

from __future__ import annotations

import csv
import platform
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mamp.repro import paths
from mamp.repro.config import params_hash
from mamp.repro.provenance import elapsed_seconds, read_provenance

COLUMNS = ("study", "scenario", "params_hash", "elapsed_s", "measured_utc", "machine")


@dataclass(frozen=True)
class Shipped:
    """One measured wall time: the scenario, the parameters' hash it ran with, when and where."""

    study: str
    scenario: str
    params_hash: str
    elapsed_s: float
    measured_utc: str
    machine: str


def shipped_file(root: Path | None = None) -> Path:
    return paths.paper_dir(root) / "run_times.csv"


def machine_label(record: Mapping[str, Any]) -> str:
    """The machine a run recorded: its platform and its BLAS kernels (the numeric personality it ran under)."""
    kernels = sorted(set((record.get("numeric") or {}).get("openblas", {}).values()))
    return f"{record.get('platform') or platform.platform()}; BLAS {'/'.join(kernels) or 'unknown'}"


def measured(results_root: Path, scenarios: Mapping[str, Mapping[str, Mapping[str, Any]]]) -> list[Shipped]:
    """The runs under ``results_root`` whose provenance has a wall time and the current parameters' hash."""
    rows = []
    for study, entries in scenarios.items():
        for scenario, params in entries.items():
            folder = results_root / study / scenario
            seconds, record = elapsed_seconds(folder), read_provenance(folder)
            if seconds is None or not record or record.get("params_hash") != params_hash(params):
                continue
            rows.append(Shipped(study, scenario, record["params_hash"], seconds,
                                str(record.get("created_utc", "")), machine_label(record)))
    return rows


def read_shipped(path: Path) -> list[Shipped]:
    if not path.is_file():
        return []
    with path.open(newline="") as handle:
        return [Shipped(r["study"], r["scenario"], r["params_hash"], float(r["elapsed_s"]), r["measured_utc"],
                        r["machine"]) for r in csv.DictReader(handle)]


def merged(previous: list[Shipped], fresh: list[Shipped],
           scenarios: Mapping[str, Mapping[str, Mapping[str, Any]]]) -> list[Shipped]:
    """The fresh rows, and the previous ones of scenarios still in the config that were not rerun (sorted)."""
    rows = {(r.study, r.scenario): r for r in previous if r.scenario in scenarios.get(r.study, {})}
    rows.update({(r.study, r.scenario): r for r in fresh})
    return [rows[key] for key in sorted(rows)]


def write_shipped(path: Path, rows: list[Shipped]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(COLUMNS)
        for r in rows:
            writer.writerow((r.study, r.scenario, r.params_hash, f"{r.elapsed_s:.3f}", r.measured_utc, r.machine))
    return path


def refresh(results_root: Path, scenarios: Mapping[str, Mapping[str, Mapping[str, Any]]], path: Path) -> list[Shipped]:
    """Merge the wall times measured under ``results_root`` into the shipped file; returns its rows."""
    rows = merged(read_shipped(path), measured(results_root, scenarios), scenarios)
    write_shipped(path, rows)
    return rows


def shipped_run_time(path: Path, scenarios: Mapping[str, Mapping[str, Mapping[str, Any]]]
                     ) -> Callable[[str, str], float | None]:
    """``(study, scenario) -> seconds`` from the shipped file, None where absent or measured with other parameters."""
    rows = {(r.study, r.scenario): r for r in read_shipped(path)}

    def run_time(study: str, scenario: str) -> float | None:
        row = rows.get((study, scenario))
        params = scenarios.get(study, {}).get(scenario)
        if row is None or params is None or row.params_hash != params_hash(params):
            return None
        return row.elapsed_s

    return run_time
