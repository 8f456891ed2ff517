"""The registry of studies: study id -> its :class:`~mamp.repro.study.Study`.

Adding a study means adding its package under ``src/mamp/<id>/`` exposing ``STUDY`` and
one line here (see CONTRIBUTING.md).
"""

from __future__ import annotations

import importlib

from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

STUDY_MODULES = {  # in the dissertation's order
    "consensus": "mamp.consensus",
    "octopus": "mamp.octopus",
    "omni": "mamp.omni",
    "quaternion": "mamp.quaternion",
    "nmpc_pose": "mamp.nmpc_pose",
    "nmpc_cbf": "mamp.nmpc_cbf",
    "uav": "mamp.uav",
}


# Studies whose code is here but which are not yet in the pipeline: their claims wait in
# paper/pending/ (see paper/pending/README.md for why and what is left).
PENDING_STUDIES: dict[str, str] = {}


def get_study(study_id: str) -> Study:
    modules = {**STUDY_MODULES, **PENDING_STUDIES}
    if study_id not in modules:
        raise KeyError(f"unknown study {study_id!r}; known: {sorted(modules)}")
    return importlib.import_module(modules[study_id]).STUDY


def scenario_threads(study_id: str, scenario: dict, cores: int) -> int:
    """Cores a scenario's job claims: all of them when its kind measures time (``Study.timed_kinds``), else one."""
    return cores if scenario.get("kind") in get_study(study_id).timed_kinds else 1


def all_studies() -> list[Study]:
    return [get_study(study_id) for study_id in STUDY_MODULES]


def _find(kind: str, name: str):
    """The study that declares ``name`` among its ``kind`` (figures, tables, benchmarks) and the spec."""
    for study in all_studies():
        for spec in getattr(study, kind):
            if spec.name == name:
                return study, spec
    raise KeyError(f"no study declares {kind[:-1]} {name!r}")


def find_figure(name: str) -> tuple[Study, FigureSpec]:
    return _find("figures", name)


def find_table(name: str) -> tuple[Study, TableSpec]:
    return _find("tables", name)


def find_benchmark(name: str) -> tuple[Study, BenchmarkSpec]:
    return _find("benchmarks", name)
