"""Benchmarks: time callables in one process and tabulate median, spread and a ratio.

Timings are never asserted by tests; they are written as tables (``tables/bench_*``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping

import numpy as np
import pandas as pd

from mamp.repro.errors import require_int_at_least


def time_per_call(function: Callable[[], object], repeats: int, number: int) -> np.ndarray:
    """Seconds per call, ``repeats`` samples each averaging ``number`` calls (after one warm-up)."""
    require_int_at_least("repeats", repeats, 3)
    require_int_at_least("number", number, 1)
    function()
    samples = np.empty(repeats)
    for k in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            function()
        samples[k] = (time.perf_counter() - start) / number
    return samples


def benchmark_table(cases: Mapping[str, tuple[Callable[[], object], int]], baseline: str, repeats: int = 15) -> pd.DataFrame:
    """One row per case: median and quartiles [us per call], and the median's ratio to ``baseline``.

    ``cases`` maps a label to ``(function, calls per sample)``; all run in this process,
    interleaved case by case, so the ratio compares like with like.
    """
    if baseline not in cases:
        raise KeyError(f"baseline {baseline!r} is not among the cases {sorted(cases)}")
    rows = []
    for label, (function, number) in cases.items():
        samples = time_per_call(function, repeats, number) * 1e6
        rows.append({"case": label, "median [us]": float(np.median(samples)),
                     "q25 [us]": float(np.percentile(samples, 25)), "q75 [us]": float(np.percentile(samples, 75)),
                     "samples": repeats, "calls per sample": number})
    table = pd.DataFrame(rows)
    base = float(table.loc[table["case"] == baseline, "median [us]"].iloc[0])
    table["speed-up vs baseline"] = base / table["median [us]"]
    table["baseline"] = baseline
    return table
