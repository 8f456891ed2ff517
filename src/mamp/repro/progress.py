"""Progress of long scenarios on stderr: steps done, time elapsed and time left.

``mamp run`` turns reporting on around a scenario's runner (:func:`reporting`), so the lines
go to the terminal, and the workflow's ``simulate`` rule keeps them in the scenario's log.
A simulation marks its loops with :func:`track`; outside :func:`reporting` (a library call,
a test) a tracker does nothing. Trackers nest (the runs of a sweep, the steps of each run's
closed loop): one line shows every level, and the time left is extrapolated from the
fraction of the whole done so far, elapsed x (1 - f) / f. A level whose total is an upper
bound (a closed loop that may stop early at its stop test) makes the estimate an upper
bound too, said as "at most". Lines are written at most every ``interval_s`` seconds.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterable, Iterator, Sized
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import TextIO, TypeVar

from mamp.repro.errors import ParameterError
from mamp.repro.provenance import format_duration

T = TypeVar("T")


@dataclass
class _Reporter:
    label: str
    stream: TextIO
    interval_s: float
    clock: Callable[[], float]
    start: float
    last: float = float("-inf")
    levels: list[Tracker] = field(default_factory=list)

    best: float = 0.0

    def fraction(self) -> float:
        """The fraction of the whole done: the outer level's count plus the inner levels' fractions.

        Never less than before: between the end of an inner loop and the next count of the outer
        one, the levels alone would say less."""
        done = 0.0
        for level in reversed(self.levels):
            done = (min(level.done, level.total) + (done if level.done < level.total else 0.0)) / level.total
        self.best = max(self.best, done)
        return self.best

    def line(self, now: float) -> str:
        parts = [f"{level.what} {level.done} of {'at most ' if level.bounded else ''}{level.total}"
                 for level in self.levels]
        elapsed = now - self.start
        f = self.fraction()
        text = f"mamp: {self.label}: {', '.join(parts)}; {format_duration(elapsed)} elapsed"
        if f > 0:
            bound = "at most " if any(level.bounded for level in self.levels) else "about "
            text += f", {bound}{format_duration(elapsed * (1 - f) / f)} left"
        return text

    def maybe_write(self, force: bool = False) -> None:
        now = self.clock()
        if force or now - self.last >= self.interval_s:
            self.last = now
            print(self.line(now), file=self.stream, flush=True)


_ACTIVE: list[_Reporter] = []


@dataclass
class Tracker:
    """One loop's counter: ``what`` (a plural noun, ``"closed-loop steps"``), ``done`` of ``total``."""

    what: str
    total: int
    bounded: bool = False
    done: int = 0
    reporter: _Reporter | None = None

    def at(self, done: int) -> None:
        """Mark ``done`` items finished (and write a line if the count moved and the interval has passed)."""
        moved, self.done = int(done) != self.done, int(done)
        if moved and self.reporter is not None:
            self.reporter.fraction()   # keeps the largest fraction seen, whether a line is written or not
            self.reporter.maybe_write()

    def advance(self, n: int = 1) -> None:
        self.at(self.done + n)


@contextmanager
def reporting(label: str, stream: TextIO | None = None, interval_s: float = 10.0,
              clock: Callable[[], float] = time.monotonic) -> Iterator[None]:
    """Write the progress of the trackers opened inside to ``stream`` (stderr), prefixed by ``label``."""
    if interval_s < 0:
        raise ParameterError(f"interval_s must be >= 0, got {interval_s}")
    reporter = _Reporter(label, stream or sys.stderr, interval_s, clock, clock())
    reporter.last = reporter.start   # the first line after one interval: short runs stay silent
    _ACTIVE.append(reporter)
    try:
        yield
    finally:
        _ACTIVE.remove(reporter)


@contextmanager
def track(what: str, total: int, bounded: bool = False) -> Iterator[Tracker]:
    """A counter of one loop of ``total`` items (``bounded``: ``total`` is only an upper bound).

    Inside :func:`reporting` it reports; elsewhere it only counts.
    """
    if isinstance(total, bool) or not isinstance(total, int) or total < 1:
        raise ParameterError(f"progress total of {what!r} must be an integer >= 1, got {total!r}")
    reporter = _ACTIVE[-1] if _ACTIVE else None
    tracker = Tracker(what, total, bounded, reporter=reporter)
    if reporter is not None:
        reporter.levels.append(tracker)
    try:
        yield tracker
    finally:
        if reporter is not None:
            reporter.levels.remove(tracker)


def each(what: str, items: Iterable[T]) -> Iterator[T]:
    """The items one by one, counted by a tracker of ``what`` (``for case in each("cases", cases)``)."""
    items = items if isinstance(items, Sized) else list(items)
    if not len(items):
        return
    with track(what, len(items)) as tracker:
        for i, item in enumerate(items):
            tracker.at(i)
            yield item
        tracker.at(len(items))
