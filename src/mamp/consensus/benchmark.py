"""Speed of the Sec. 2.1 controller: per-segment law, vectorized law, and a naive baseline."""

from __future__ import annotations

import numpy as np
import pandas as pd

from mamp.consensus.controller import robot_rates, robot_rates_fast
from mamp.consensus.graph import chain_neighbours, laplacian
from mamp.consensus.model import ChainState, segment_map
from mamp.consensus.simulation import closed_loop
from mamp.repro.bench import benchmark_table


def naive_rates(state: ChainState, neighbours, target: np.ndarray, gain: float) -> np.ndarray:
    """Eq. (2.3) with ``numpy.linalg.pinv`` of each G_i and explicit rotations: the baseline."""
    from mamp.consensus.model import rotation_z, tip_position

    error = tip_position(state) - target
    rates = np.empty((state.n_segments, 6))
    for i in range(state.n_segments):
        command = np.zeros(3)
        for j in neighbours[i]:
            command -= state.local_chords[i] - rotation_z(state.thetas[j] - state.thetas[i]) @ state.local_chords[j]
        if i == state.n_segments - 1:
            command -= gain * rotation_z(state.thetas[i]).T @ error
        rates[i] = np.linalg.pinv(segment_map(state.local_chords[i])) @ command
    return rates


def controller_benchmark(sizes: tuple[int, ...] = (5, 15, 50)) -> pd.DataFrame:
    """Per-call time of the three implementations of Eq. (2.3) for several N."""
    tables = []
    rng = np.random.default_rng(0)
    for n in sizes:
        chords = np.column_stack([rng.uniform(0.005, 0.015, n), rng.uniform(-0.002, 0.002, n), np.zeros(n)])
        state = ChainState(chords, rng.uniform(-1, 1, n))
        neighbours = chain_neighbours(n)
        lap = laplacian(neighbours)
        target = np.array([0.5 * n * 0.01, 0.01, 0.0])
        rhs = closed_loop(lap, target[:2], 0.25)
        y = state.to_vector()
        cases = {
            f"N={n} naive: numpy pinv per segment": (lambda: naive_rates(state, neighbours, target, 0.25), 20),
            f"N={n} per-segment law (robot_rates)": (lambda: robot_rates(state, neighbours, target, 0.25), 20),
            f"N={n} vectorized (robot_rates_fast)": (lambda: robot_rates_fast(state, lap, target, 0.25), 200),
            f"N={n} ODE right-hand side": (lambda: rhs(0.0, y), 200),
        }
        table = benchmark_table(cases, baseline=f"N={n} naive: numpy pinv per segment")
        table.insert(0, "N", n)
        tables.append(table)
    return pd.concat(tables, ignore_index=True)
