"""The author's published code beside ours: the pieces the report's section "The author's code" is built from.

A study that replays one of the author's scripts (issue 27) has an ``author`` module (``mamp.<study>.author``)
that declares, besides the replay itself:

- ``SCRIPT_DEFECTS``: a tuple of :class:`ScriptDefect`, every way the script departs from the dissertation (or
  is broken), each with the switch of the replay's settings whose default (or registered value) is the script's
  behaviour;
- ``REPLAYS``: replayed scenario -> :class:`ReplayPairing`, which of our scenarios is the text's method on the
  same problem and which is the repair, each pairing with its reason;
- ``COMPARISON_ROWS``: a tuple of :class:`ComparisonRow`, the metric keys of the study that give the final
  error, the closest approach, the cost, the failed solves and the CPU ratio.

:func:`comparison_table` turns one pairing and the three runs' metrics into the table the report shows; it
reads nothing from disk (the report passes the metrics), so it is tested on fake mappings. A study never
imports another study: the shared pieces live here, and :func:`author_modules` finds the studies' modules.
"""

from __future__ import annotations

import importlib
import importlib.util
import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import pandas as pd

#: The table's columns: the replayed script, our run of the text's method on the same problem, the repair.
COLUMNS = ("the author's script", "the text's method (ours)", "repair")
#: A cell whose run was not built (its study is not in the tier): ``NOT_BUILT.format(tier=...)``.
NOT_BUILT = "not built in tier {tier}"
#: A cell whose run should be there but whose metrics.json is missing.
MISSING = "missing (run not saved)"
#: A cell of a metric the run does not record.
NOT_RECORDED = "not recorded"
#: The repair column of a pairing without a repair.
NO_REPAIR = "none registered"
#: Marks a value of the ours column taken from the replay's own run of our reference configuration on the
#: replay's problem (``compare_reference``), not from a scenario of ours.
REFERENCE_MARK = " †"


@dataclass(frozen=True)
class ScriptDefect:
    """One way the author's script departs from the dissertation, as the replay keeps it.

    ``switch`` is the field of the replay's settings dataclass whose default (or registered value, ``value``) is
    the script's behaviour; a departure the replay keeps without a switch names the replay's function that
    implements it, written ``"name()"``. ``script`` says what the script does, ``text`` what the dissertation
    says (or, where it says nothing, what our runs do), ``effect`` what it changes; a number in ``effect`` names
    where it was measured (a claim id or a ``scenario:metric`` key).
    """

    switch: str
    script: str
    text: str
    effect: str
    value: Any = None        # the switch's value that is the script's behaviour (None: a function, no value)

    @property
    def switchable(self) -> bool:
        """Whether a settings field switches it (else the replay's function ``switch`` keeps the script's)."""
        return not self.switch.endswith("()")


@dataclass(frozen=True)
class ReplayPairing:
    """A replayed scenario's neighbours: ``ours`` runs the text's method on the same problem (None: no scenario of
    ours has the replay's problem, and the ours column reads the replay's own run of our reference configuration,
    ``compare_reference``); ``repair`` is the registered run that repairs the failure the two share (None: none).
    ``switched`` lists the switches this scenario sets off the script's behaviour on purpose."""

    ours: str | None
    repair: str | None
    why: str
    switched: tuple[str, ...] = ()


@dataclass(frozen=True)
class ComparisonRow:
    """One row of the table: what it measures and where each column finds it.

    ``replay`` is the key in the replay's metrics, ``ours`` the key in our scenario's (and a non-replay repair's)
    metrics, ``reference`` the key in the replay's metrics that holds our reference run on the replay's problem
    (the ours column's value when ``ours`` is not recorded or the pairing has no scenario of ours). A ``ratio`` row
    divides each column's ``ours`` key by the ours column's; ``replay`` then names a ratio the replay measured in
    its own run (used for the author's column when present). ``absent`` says why the study has no such number.
    """

    quantity: str
    meaning: str
    replay: str | None = None
    ours: str | None = None
    reference: str | None = None
    ratio: bool = False
    absent: str = ""



#: The rows a replayed feedback law (no optimization, no solver, no CPU timing) has no number for, with why.
FEEDBACK_LAW_ROWS: tuple[ComparisonRow, ...] = (
    ComparisonRow("cost", "", absent="not defined: a feedback law, no optimization"),
    ComparisonRow("failed solves", "", absent="no solver: a closed-form law"),
    ComparisonRow("CPU ratio", "", absent="not recorded: neither run measures its CPU time"),
)

def _shown(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if value is None:
        return "none"
    if isinstance(value, float):
        return f"{value:.4g}" if math.isfinite(value) else str(value)
    return str(value)


def _number(metrics: Mapping[str, Any] | None, key: str | None) -> float | None:
    value = None if metrics is None or key is None else metrics.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def _cell(metrics: Mapping[str, Any] | None, key: str | None, unavailable: str) -> str:
    if metrics is None:
        return unavailable
    if key is None or key not in metrics:
        return NOT_RECORDED
    return _shown(metrics[key])


def comparison_table(rows: tuple[ComparisonRow, ...] | list[ComparisonRow], pairing: ReplayPairing,
                     replay: Mapping[str, Any] | None, ours: Mapping[str, Any] | None,
                     repair: Mapping[str, Any] | None, repair_is_replay: bool = False,
                     unavailable: str = MISSING) -> pd.DataFrame:
    """The table of one replayed scenario: a row per :class:`ComparisonRow`, the :data:`COLUMNS` as columns.

    ``replay``, ``ours`` and ``repair`` are the three runs' metrics (``None``: the run is not there, shown as
    ``unavailable``); ``repair_is_replay`` reads the repair with the replay's keys (a repair that is the script
    with a switch changed). The ours column falls back to the replay's ``reference`` key (marked
    :data:`REFERENCE_MARK`) when the pairing names no scenario of ours or ours does not record the metric.
    """
    index, cells = [], []
    for row in rows:
        index.append(f"{row.quantity}: {row.meaning}" if row.meaning else row.quantity)
        if row.absent:
            cells.append((row.absent,) * 3)
            continue
        repair_key = row.replay if repair_is_replay and not row.ratio else row.ours
        if row.ratio:
            cells.append(_ratio_cells(row, pairing, replay, ours, repair, unavailable))
            continue
        author = _cell(replay, row.replay, unavailable)
        if pairing.ours is not None:
            mine = _cell(ours, row.ours, unavailable)
        else:   # the replay's own reference run: there only if the replay is
            mine = unavailable if replay is None else NOT_RECORDED
        if (mine == NOT_RECORDED and row.reference and replay is not None and row.reference in replay):
            mine = _shown(replay[row.reference]) + REFERENCE_MARK
        fixed = NO_REPAIR if pairing.repair is None else _cell(repair, repair_key, unavailable)
        cells.append((author, mine, fixed))
    return pd.DataFrame(cells, index=index, columns=list(COLUMNS))


def _ratio_cells(row: ComparisonRow, pairing: ReplayPairing, replay: Mapping[str, Any] | None,
                 ours: Mapping[str, Any] | None, repair: Mapping[str, Any] | None, unavailable: str
                 ) -> tuple[str, str, str]:
    """Each column's per-step figure (``row.ours``) over the ours column's; the replay's own ratio first."""
    base = _number(ours, row.ours) if pairing.ours is not None else None
    measured = _number(replay, row.replay)
    if replay is None:
        author = unavailable
    elif measured is not None:
        author = _shown(measured) + REFERENCE_MARK      # measured in the replay's run, against its reference
    elif base is not None and _number(replay, row.ours) is not None:
        author = _shown(_number(replay, row.ours) / base)
    else:
        author = NOT_RECORDED
    if (ours if pairing.ours is not None else replay) is None:
        mine = unavailable
    elif base is not None:
        mine = "1"
    elif measured is not None:
        mine = "1" + REFERENCE_MARK
    else:
        mine = NOT_RECORDED
    if pairing.repair is None:
        fixed = NO_REPAIR
    elif repair is None:
        fixed = unavailable
    elif base is not None and _number(repair, row.ours) is not None:
        fixed = _shown(_number(repair, row.ours) / base)
    else:
        fixed = NOT_RECORDED
    return author, mine, fixed


def author_modules() -> dict[str, ModuleType]:
    """Study id -> its ``mamp.<study>.author`` module, for the studies that replay the author's code (those whose
    author module declares ``SCRIPT_DEFECTS``), in the dissertation's order."""
    from mamp.studies import STUDY_MODULES

    found = {}
    for study_id, package in STUDY_MODULES.items():
        name = f"{package}.author"
        if importlib.util.find_spec(name) is None:
            continue
        module = importlib.import_module(name)
        if hasattr(module, "SCRIPT_DEFECTS"):
            found[study_id] = module
    return found
