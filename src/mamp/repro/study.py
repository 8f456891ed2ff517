"""What a study declares so that the workflow, the CLI and the report can drive it.

A study (one dissertation section) exposes a :class:`Study`: the scenario kinds it can
simulate, the figures and tables it draws from saved results, and the captions. The
workflow rules, the command line and the report read this one declaration.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
from matplotlib.figure import Figure as MplFigure

from mamp.repro.results import SimulationResult

Runner = Callable[[Mapping[str, Any]], SimulationResult]
Results = Mapping[str, SimulationResult]


@dataclass(frozen=True)
class FigureSpec:
    """A figure drawn from saved results; ``draw`` returns the figure and its plotted data."""

    name: str
    caption: str
    scenarios: tuple[str, ...]
    draw: Callable[[Results], tuple[MplFigure, pd.DataFrame]]
    note: str = ""


@dataclass(frozen=True)
class TableSpec:
    """A table built from saved results."""

    name: str
    title: str
    scenarios: tuple[str, ...]
    build: Callable[[Results], pd.DataFrame]


@dataclass(frozen=True)
class BenchmarkSpec:
    """A benchmark writing ``tables/<name>.{csv,md}`` (timings are never asserted)."""

    name: str
    title: str
    run: Callable[[], pd.DataFrame]


@dataclass(frozen=True)
class Study:
    """One dissertation section: its scenario kinds, figures and tables."""

    id: str
    section: str
    title: str
    kinds: Mapping[str, Runner]
    figures: tuple[FigureSpec, ...]
    tables: tuple[TableSpec, ...] = ()
    benchmarks: tuple[BenchmarkSpec, ...] = ()
    summary: str = ""  # the report's introduction to the study (Markdown)
    observations: Callable[[Path], str] | None = None  # results folder -> Markdown, beyond the claims
    timed_kinds: tuple[str, ...] = ()  # scenario kinds that measure time: their jobs claim the whole machine
    # scenario parameters that are the initial state: a numeric personality may perturb them (mamp.repro.sensitivity)
    initial_state: tuple[str, ...] = ()

    def figure(self, name: str) -> FigureSpec:
        return _by_name(self.figures, name, "figure", self.id)

    def table(self, name: str) -> TableSpec:
        return _by_name(self.tables, name, "table", self.id)


def _by_name(items, name: str, what: str, study: str):
    for item in items:
        if item.name == name:
            return item
    known = [item.name for item in items]
    raise KeyError(f"study {study!r} has no {what} {name!r}; known: {known}")
