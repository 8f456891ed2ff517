"""The segments' communication graph (Fig. 2.2b) and its Laplacian."""

from __future__ import annotations

import numpy as np

from mamp.repro.errors import require_int_at_least


def chain_neighbours(n_segments: int) -> tuple[tuple[int, ...], ...]:
    """Neighbour sets N_i of the chain graph: segment i talks to i - 1 and i + 1."""
    n = require_int_at_least("n_segments", n_segments, 1)
    return tuple(tuple(j for j in (i - 1, i + 1) if 0 <= j < n) for i in range(n))


def laplacian(neighbours: tuple[tuple[int, ...], ...]) -> np.ndarray:
    """Graph Laplacian ``L = D - A`` of an undirected graph given by its neighbour sets."""
    n = len(neighbours)
    lap = np.zeros((n, n))
    for i, nbrs in enumerate(neighbours):
        for j in nbrs:
            if i not in neighbours[j]:
                raise ValueError(f"graph is not undirected: {j} is a neighbour of {i} but not the reverse")
            lap[i, j] = -1.0
        lap[i, i] = len(nbrs)
    return lap


def algebraic_connectivity(n_segments: int) -> float:
    """lambda_2 of the chain Laplacian (Sec. 2.1.4; 0.382 for N = 5).

    For a path of N nodes, ``lambda_2 = 2 (1 - cos(pi / N))``; computed here from the
    eigenvalues so that the closed form is a test, not an assumption. For N = 1 there is
    no second eigenvalue and the function returns ``inf`` (no consensus dynamics).
    """
    n = require_int_at_least("n_segments", n_segments, 1)
    if n == 1:
        return float("inf")
    eigenvalues = np.linalg.eigvalsh(laplacian(chain_neighbours(n)))
    return float(np.sort(eigenvalues)[1])
