"""The registry of studies: study id -> its :class:`~mamp.repro.study.Study`.

Adding a study means adding its package under ``src/mamp/<id>/`` exposing ``STUDY`` and
one line here (see CONTRIBUTING.md).
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import Any

from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

STUDY_MODULES = {  # in the dissertation's order
    "consensus": "mamp.consensus",
    "octopus": "mamp.octopus",
    "omni": "mamp.omni",
    "quaternion": "mamp.quaternion",
    "nmpc_pose": "mamp.nmpc_pose",
    "nmpc_cbf": "mamp.nmpc_cbf",
    "nmpc_lbf": "mamp.nmpc_lbf",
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


def scenario_threads(study_id: str, scenario: dict, cores: int, read_as_time: bool = False) -> int:
    """Cores a scenario's job claims: all of them when its kind measures time (``Study.timed_kinds``) or a
    machine-dependent claim reads it (``read_as_time``, :func:`mamp.repro.claims.machine_dependent_scenarios`),
    else one."""
    return cores if read_as_time or scenario.get("kind") in get_study(study_id).timed_kinds else 1


def all_studies() -> list[Study]:
    return [get_study(study_id) for study_id in STUDY_MODULES]


ALL_TIER = "all"  # the tier of every study (`snakemake all`, `make reproduce`, `make test-all`)


def tier_studies(config: Mapping[str, Any], tier: str | None = None) -> tuple[str, ...]:
    """The studies a tier builds, in the dissertation's order: every study for ``"all"``, else the list
    ``config["tiers"][tier]``. ``tier`` defaults to ``config["tier"]`` (``--config tier=quick``). Campaigns
    are not part of a tier: every tier builds them (their size is ``config["campaign"]``)."""
    tier = config.get("tier", ALL_TIER) if tier is None else tier
    if tier == ALL_TIER:
        return tuple(STUDY_MODULES)
    tiers = config.get("tiers", {})
    if tier not in tiers:
        raise KeyError(f"unknown tier {tier!r}; known: {[ALL_TIER, *tiers]}")
    unknown = [s for s in tiers[tier] if s not in STUDY_MODULES]
    if unknown:
        raise KeyError(f"tier {tier!r} names unknown studies {unknown}; known: {list(STUDY_MODULES)}")
    return tuple(s for s in STUDY_MODULES if s in tiers[tier])


def _find(kind: str, name: str, study_id: str | None = None):
    """The study that declares ``name`` among its ``kind`` (figures, tables, benchmarks) and the spec.

    With ``study_id`` only that study is imported (the workflow passes it: a job then loads one
    study's modules, not all eight); without it every study is searched.
    """
    studies = [get_study(study_id)] if study_id is not None else all_studies()
    for study in studies:
        for spec in getattr(study, kind):
            if spec.name == name:
                return study, spec
    if study_id is not None:
        raise KeyError(f"study {study_id!r} declares no {kind[:-1]} {name!r}")
    raise KeyError(f"no study declares {kind[:-1]} {name!r}")


def find_figure(name: str, study_id: str | None = None) -> tuple[Study, FigureSpec]:
    return _find("figures", name, study_id)


def find_table(name: str, study_id: str | None = None) -> tuple[Study, TableSpec]:
    return _find("tables", name, study_id)


def find_benchmark(name: str, study_id: str | None = None) -> tuple[Study, BenchmarkSpec]:
    return _find("benchmarks", name, study_id)
