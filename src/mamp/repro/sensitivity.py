"""Numeric personalities: one machine emulating other CPUs' arithmetic, and how the claims move with it.

A *personality* is a set of environment variables that changes which kernels the numerical
libraries run (OpenBLAS's ``OPENBLAS_CORETYPE``, numpy's ``NPY_DISABLE_CPU_FEATURES``, torch's
``ATEN_CPU_CAPABILITY``, the thread counts), or a relative perturbation of every scenario's
initial state (:func:`perturb_initial_state`). ``snakemake sensitivity`` reruns the pipeline's
runs under each personality into ``results/sensitivity/<personality>/`` and
:func:`claims_spread` / :func:`trajectory_deviations` compare them with the registered runs.

A personality that silently does nothing would make every claim look robust, so a run under one
checks that each setting took effect (:func:`personality_problems`): numpy 2.4, for instance,
ignores ``NPY_DISABLE_CPU_FEATURES=AVX2,FMA3`` without a word (its features are the groups
``X86_V2``, ``X86_V3``, ``X86_V4``) and obeys ``X86_V3``.
"""

from __future__ import annotations

import ctypes
import math
import os
import sys
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mamp.repro.errors import MampError

# the settings a personality may change: each is checked against what the process then runs on
KNOWN_VARIABLES = ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "ATEN_CPU_CAPABILITY", "OPENBLAS_NUM_THREADS",
                   "OMP_NUM_THREADS", "MKL_NUM_THREADS")
REFERENCE = "reference"  # the registered runs (results/): the machine's default kernels
PERTURBATION_SEED = "mamp.sensitivity"  # with study and scenario: the seed of one run's perturbation


class PersonalityError(MampError):
    """A personality is malformed, or a setting it asks for did not take effect in this process."""


@dataclass(frozen=True)
class Personality:
    """Environment settings for the numerical libraries, and whether the initial state is perturbed."""

    name: str
    env: Mapping[str, str] = field(default_factory=dict)
    perturb: bool = False
    about: str = ""

    def __post_init__(self) -> None:
        if not self.name.isidentifier() or self.name == REFERENCE:
            raise PersonalityError(f"personality name {self.name!r}: a lower-case identifier other than {REFERENCE!r}")
        unknown = sorted(set(self.env) - set(KNOWN_VARIABLES))
        if unknown:
            raise PersonalityError(f"personality {self.name!r}: unknown variables {unknown}; known: "
                                   f"{list(KNOWN_VARIABLES)}")
        if not self.env and not self.perturb:
            raise PersonalityError(f"personality {self.name!r} changes nothing (no env, perturb false)")

    def shell_prefix(self) -> str:
        """``env VAR=value ...`` for a shell command (``env`` alone when nothing is set)."""
        return " ".join(["env", *(f"{key}={value}" for key, value in sorted(self.env.items()))])


@dataclass(frozen=True)
class SensitivityPlan:
    """What ``snakemake sensitivity`` builds: the personalities and the runs ``(study, scenario)``."""

    name: str
    personalities: tuple[Personality, ...]
    runs: tuple[tuple[str, str], ...]
    relative_perturbation: float


def personalities_from_config(section: Mapping[str, Any]) -> dict[str, Personality]:
    """Config ``sensitivity.personalities`` -> personalities by name."""
    return {name: Personality(name, {k: str(v) for k, v in spec.get("env", {}).items()}, bool(spec.get("perturb")),
                              spec.get("about", ""))
            for name, spec in section["personalities"].items()}


def sensitivity_plan(config: Mapping[str, Any], tier_studies: Sequence[str], set_name: str | None = None
                     ) -> SensitivityPlan:
    """The plan of config ``sensitivity.sets.<set>`` (default: the set config ``sensitivity_set`` names).

    A set lists personalities and runs; ``runs: tier`` means every scenario of the tier's studies.
    A run of a study outside the tier is left out (its reference run is not built).
    """
    section = config["sensitivity"]
    name = set_name or config["sensitivity_set"]
    if name not in section["sets"]:
        raise PersonalityError(f"sensitivity set {name!r} is not in config sensitivity.sets "
                               f"({sorted(section['sets'])})")
    spec = section["sets"][name]
    known = personalities_from_config(section)
    missing = [p for p in spec["personalities"] if p not in known]
    if missing:
        raise PersonalityError(f"sensitivity set {name!r}: unknown personalities {missing}; known: {sorted(known)}")
    if spec["runs"] == "tier":
        runs = [(study, scenario) for study in tier_studies for scenario in config[study]["scenarios"]]
    else:
        runs = []
        for item in spec["runs"]:
            study, _, scenario = item.partition("/")
            if study not in config or scenario not in config[study].get("scenarios", {}):
                raise PersonalityError(f"sensitivity set {name!r}: no scenario {item!r} (study/scenario)")
            if study in tier_studies:
                runs.append((study, scenario))
    return SensitivityPlan(name, tuple(known[p] for p in spec["personalities"]), tuple(runs),
                           float(section["relative_perturbation"]))


def _perturbed(value: Any, relative: float, rng: np.random.Generator) -> Any:
    if isinstance(value, float):
        return value * (1.0 + relative * rng.uniform(-1.0, 1.0))
    if isinstance(value, list):
        return [_perturbed(v, relative, rng) for v in value]
    if isinstance(value, dict):
        return {k: _perturbed(v, relative, rng) for k, v in value.items()}
    return value  # integers, booleans and strings are not states


def perturb_initial_state(params: Mapping[str, Any], keys: Sequence[str], relative: float, label: str
                          ) -> dict[str, Any]:
    """``params`` with every float under ``keys`` multiplied by ``1 + relative u``, u uniform in [-1, 1].

    The draw is seeded by ``label`` (study and scenario), so a perturbed run is reproducible; zeros
    stay zeros (the perturbation is relative). Keys absent from ``params`` are skipped.
    """
    if not (0.0 < relative < 1e-3):
        raise PersonalityError(f"relative_perturbation must be in (0, 1e-3), got {relative!r}")
    rng = np.random.default_rng(zlib.crc32(f"{PERTURBATION_SEED}/{label}".encode()))
    out = dict(params)
    for key in keys:
        if key in out:
            out[key] = _perturbed(out[key], relative, rng)
    return out


# ---- what this process runs on

# numpy 2.4 dispatches by group; a feature named alone is disabled only through its group's name
NUMPY_GROUP = {**dict.fromkeys(("AVX", "AVX2", "FMA3", "F16C", "BMI", "BMI2", "LZCNT", "MOVBE"), "X86_V3"),
               **dict.fromkeys(("AVX512F", "AVX512CD", "AVX512BW", "AVX512DQ", "AVX512VL"), "X86_V4")}

def openblas_cores() -> dict[str, str]:
    """The kernel each loaded OpenBLAS library uses (``openblas_get_corename``), by library file name."""
    cores = {}
    libraries = sorted({line.split()[-1] for line in Path("/proc/self/maps").read_text().splitlines()
                        if "openblas" in line.lower() and line.split()[-1].startswith("/")}) \
        if Path("/proc/self/maps").is_file() else []
    for path in libraries:
        try:
            library = ctypes.CDLL(path)
        except OSError:
            continue
        for symbol in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename", "openblas_get_corename64_",
                       "openblas_get_corename"):
            function = getattr(library, symbol, None)
            if function is not None:
                function.restype = ctypes.c_char_p
                cores[Path(path).name] = function().decode()
                break
    return cores


def numpy_simd() -> list[str]:
    """numpy's dispatched SIMD groups in use (beyond its baseline)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]


def numeric_environment() -> dict[str, Any]:
    """The kernels and threads of this process: recorded in every run's provenance (``numeric``)."""
    import scipy.linalg  # noqa: F401  (loads scipy's OpenBLAS, so its kernel is listed)

    record: dict[str, Any] = {"openblas": openblas_cores(), "numpy_simd": numpy_simd(),
                              "env": {key: os.environ[key] for key in KNOWN_VARIABLES if key in os.environ}}
    if "torch" in sys.modules:  # torch is imported only by the studies that use it
        record["torch_capability"] = sys.modules["torch"].backends.cpu.get_cpu_capability()
    return record


def default_openblas_cores() -> dict[str, str]:
    """The kernels OpenBLAS picks on this CPU by itself (a fresh interpreter without ``OPENBLAS_CORETYPE``)."""
    import json
    import subprocess

    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    code = "import json, scipy.linalg; from mamp.repro.sensitivity import openblas_cores; print(json.dumps(openblas_cores()))"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def personality_problems(env: Mapping[str, str], numeric: Mapping[str, Any],
                         default_cores: Mapping[str, str] | None = None) -> list[str]:
    """The settings of ``env`` that did not take effect according to ``numeric`` (:func:`numeric_environment`).

    OpenBLAS may run a forced core type with the kernels of a neighbour (``Prescott`` reports
    ``Katmai`` in the lock's build); that counts as taking effect when the kernel differs from the one
    OpenBLAS picks by itself (``default_cores``, :func:`default_openblas_cores` when not given).
    """
    problems = []
    if "OPENBLAS_CORETYPE" in env:
        wanted = env["OPENBLAS_CORETYPE"].lower()
        if not numeric["openblas"]:
            problems.append(f"OPENBLAS_CORETYPE={env['OPENBLAS_CORETYPE']} but no OpenBLAS library is loaded")
        elif any(core.lower() != wanted for core in numeric["openblas"].values()):
            default = default_openblas_cores() if default_cores is None else default_cores
            same = {lib: core for lib, core in numeric["openblas"].items()
                    if core.lower() != wanted and default.get(lib, "").lower() == core.lower()}
            if same:
                problems.append(f"OPENBLAS_CORETYPE={env['OPENBLAS_CORETYPE']} but the kernels stay the CPU's own "
                                f"{same}")
    if "NPY_DISABLE_CPU_FEATURES" in env:
        asked = env["NPY_DISABLE_CPU_FEATURES"].replace(",", " ").split()
        still = [f for f in asked if f in numeric["numpy_simd"] or NUMPY_GROUP.get(f) in numeric["numpy_simd"]]
        if still:
            problems.append(f"NPY_DISABLE_CPU_FEATURES={env['NPY_DISABLE_CPU_FEATURES']} but numpy still dispatches "
                            f"{still} (numpy 2.4 names the groups X86_V2, X86_V3, X86_V4)")
    if "ATEN_CPU_CAPABILITY" in env and "torch_capability" in numeric:
        if numeric["torch_capability"].lower() != env["ATEN_CPU_CAPABILITY"].lower():
            problems.append(f"ATEN_CPU_CAPABILITY={env['ATEN_CPU_CAPABILITY']} but torch runs "
                            f"{numeric['torch_capability']}")
    return problems


# ---- comparing the personalities' runs with the registered ones

def _number(value: Any) -> float | None:
    if isinstance(value, bool):
        return float(value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def _verdict(row: Mapping[str, Any]) -> str:
    """A claim's outcome as the check sees it: its status, with explained and drifted failures apart."""
    status = str(row["status"])
    if status == "failed" and str(row.get("known_failure") or "") not in ("", "nan", "None"):
        return "failed (explained)" if str(row.get("explained")).lower() == "true" else "failed (drifted)"
    return status


def claims_spread(tables: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """Per claim: its value and outcome under each personality, the spread, and whether the outcome changed.

    ``tables`` maps ``reference`` and each personality to a claims table (:func:`mamp.repro.claims.claims_table`)
    of its results root. A claim is compared where its runs exist under a personality (status not
    ``not-applicable``); machine-dependent claims (measured times) are listed, never counted as a change.
    """
    reference = tables[REFERENCE].set_index("id")
    rows = []
    for claim_id, ref in reference.iterrows():
        if ref["status"] in ("not-computational", "not-in-tier"):
            continue
        row: dict[str, Any] = {"id": claim_id, "study": ref["study"], "kind": ref["kind"],
                               "machine_dependent": bool(ref["machine_dependent"])}
        values, verdicts = [], {}
        for name, table in tables.items():
            entry = table.set_index("id").loc[claim_id]
            if entry["status"] == "not-applicable":
                row[f"value_{name}"], row[f"status_{name}"] = "", "not swept"
                continue
            verdicts[name] = _verdict(entry)
            row[f"value_{name}"], row[f"status_{name}"] = entry["reproduced"], verdicts[name]
            number = _number(entry["reproduced"])
            if number is not None:
                values.append(number)
        if len(verdicts) < 2:
            continue  # no personality ran this claim's runs
        spread = max(values) - min(values) if values else float("nan")
        scale = abs(_number(ref["reproduced"]) or 0.0)
        row.update({"personalities": len(verdicts), "spread": spread,
                    "relative_spread": spread / scale if scale > 0 else float("nan"),
                    "status_changed": len(set(verdicts.values())) > 1})
        rows.append(row)
    return pd.DataFrame(rows)


def machine_dependent_outcomes(spread: pd.DataFrame) -> pd.DataFrame:
    """The claims whose outcome changes with the personality, measured times left out (they move by nature)."""
    if spread.empty:
        return spread
    return spread[spread["status_changed"] & ~spread["machine_dependent"].astype(bool)]


def trajectory_deviation(reference: Path, other: Path) -> dict[str, Any]:
    """Largest difference between two ``trajectory.csv`` files of one run: absolute, and relative to its extent."""
    a, b = pd.read_csv(reference), pd.read_csv(other)
    columns = [c for c in a.columns if c not in ("t", "agent") and pd.api.types.is_numeric_dtype(a[c])]
    if len(a) != len(b) or list(a.columns) != list(b.columns):
        return {"rows": len(a), "rows_other": len(b), "max_abs_deviation": float("nan"),
                "relative_deviation": float("nan"), "worst_column": "shape differs"}
    diff = (a[columns] - b[columns]).abs().max() if columns else pd.Series(dtype=float)
    worst = str(diff.idxmax()) if len(diff) and diff.notna().any() else ""
    largest = float(diff.max()) if len(diff) else 0.0
    extent = float(a[columns].abs().max().max()) if columns else 0.0
    return {"rows": len(a), "rows_other": len(b), "max_abs_deviation": largest,
            "relative_deviation": largest / extent if extent > 0 else float("nan"), "worst_column": worst}


def trajectory_deviations(reference_root: Path, roots: Mapping[str, Path], runs: Sequence[tuple[str, str]]
                          ) -> pd.DataFrame:
    """Per personality and run: the largest deviation of its trajectory from the registered run's."""
    rows = []
    for name, root in roots.items():
        for study, scenario in runs:
            ref, other = reference_root / study / scenario / "trajectory.csv", root / study / scenario / "trajectory.csv"
            if not (ref.is_file() and other.is_file()):
                continue
            rows.append({"personality": name, "study": study, "scenario": scenario,
                         **trajectory_deviation(ref, other)})
    return pd.DataFrame(rows)


def write_sensitivity_tables(plan: SensitivityPlan, tables: Mapping[str, pd.DataFrame], reference_root: Path,
                             roots: Mapping[str, Path], root: Path | None = None
                             ) -> tuple[list[Path], pd.DataFrame]:
    """``tables/sensitivity_claims`` and ``tables/sensitivity_trajectories`` (csv and md); returns the files and
    the claims whose outcome changed with the personality (measured times aside)."""
    from mamp.repro import paths

    spread = claims_spread(tables)
    changed = machine_dependent_outcomes(spread)
    deviations = trajectory_deviations(reference_root, roots, plan.runs)
    names = "; ".join(f"`{p.name}`: {p.about}" for p in plan.personalities)
    header = (f"**Sensitivity to the machine** (set {plan.name}: {len(plan.runs)} runs under {len(roots)} "
              f"personalities beside the registered runs: {names})\n\n")
    claims_csv, claims_md = paths.table_file("sensitivity_claims", "csv", root), paths.table_file(
        "sensitivity_claims", "md", root)
    claims_csv.parent.mkdir(parents=True, exist_ok=True)
    spread.insert(0, "set", plan.name)
    spread.to_csv(claims_csv, index=False)
    if spread.empty:
        body = "No claim reads only runs of this set.\n"
    else:
        shown = spread.sort_values("relative_spread", ascending=False, na_position="last")
        columns = ["id", "kind", "machine_dependent", *[c for c in spread.columns if c.startswith("status_")],
                   "spread", "relative_spread"]
        body = (f"{len(spread)} claims compared; outcome changed (measured times aside): "
                f"{', '.join(changed['id']) if not changed.empty else 'none'}.\n\nLargest relative spreads:\n\n"
                + shown[columns].head(25).to_markdown(index=False, floatfmt=".3g") + "\n")
    claims_md.write_text(header + body)
    traj_csv, traj_md = paths.table_file("sensitivity_trajectories", "csv", root), paths.table_file(
        "sensitivity_trajectories", "md", root)
    deviations.to_csv(traj_csv, index=False)
    traj_md.write_text(header + ("No trajectories.\n" if deviations.empty else
                                 deviations.sort_values("relative_deviation", ascending=False)
                                 .to_markdown(index=False, floatfmt=".3g") + "\n"))
    return [claims_csv, claims_md, traj_csv, traj_md], changed
