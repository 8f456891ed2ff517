"""The decentralized consensus regulator and the switching tracker (Sec. 2.1.2).

The per-segment law :func:`segment_rate` is the controller as deployed: it receives
segment ``i``'s own chord, one :class:`NeighbourMessage` per neighbour, and, for the
leader segment ``N`` only, the global tip error and its own global rotation. Nothing
else reaches it, which makes the decentralization of Remark 2.1.1 structural.
:func:`robot_rates` assembles the messages of the chain and calls it segment by
segment; :func:`robot_rates_fast` is the same computation vectorized for simulation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mamp.consensus.model import ChainState, global_chords, rotation_z, tip_position
from mamp.repro.errors import require_positive


@dataclass(frozen=True)
class NeighbourMessage:
    """What neighbour ``j`` gives segment ``i``: its local chord ``jp_j`` and ``iR_j``.

    ``iR_j`` follows from the relative joint rotations the two segments measure and share
    (Fig. 2.2a).
    """

    local_chord: np.ndarray
    rotation_to_receiver: np.ndarray


@dataclass(frozen=True)
class LeaderInput:
    """The leader's extra measurements: tip error ``E`` (Eq. 2.6) and ``GR_N``."""

    tip_error: np.ndarray
    rotation_to_global: np.ndarray


def pseudo_inverse_map(local_chord: np.ndarray) -> np.ndarray:
    """Moore-Penrose inverse of ``G_i`` (Eq. 2.4) in closed form, shape (6, 3).

    ``G G^T = (1 + |p|^2) I - p p^T`` has the inverse ``(I + p p^T) / (1 + |p|^2)``, so
    ``G^+ v = [w; p x w]`` with ``w = (v + p (p . v)) / (1 + |p|^2)``.
    """
    p = np.asarray(local_chord, dtype=float)
    inverse_ggt = (np.eye(3) + np.outer(p, p)) / (1.0 + p @ p)
    skew_p = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    return np.vstack([inverse_ggt, skew_p @ inverse_ggt])


def consensus_term(local_chord: np.ndarray, messages: Sequence[NeighbourMessage]) -> np.ndarray:
    """``-sum_{j in N_i} (ip_i - iR_j jp_j)``, the consensus part of Eq. (2.3)."""
    total = np.zeros(3)
    for message in messages:
        total -= local_chord - message.rotation_to_receiver @ message.local_chord
    return total


def leader_term(leader: LeaderInput, gain: float) -> np.ndarray:
    """``B_N E = -GR_N^{-1} K E`` (Eq. 2.5, 2.6); ``B_i = 0`` for the followers."""
    return -gain * (leader.rotation_to_global.T @ leader.tip_error)


def segment_rate(
    local_chord: np.ndarray,
    messages: Sequence[NeighbourMessage],
    gain: float,
    leader: LeaderInput | None = None,
) -> np.ndarray:
    """``q_i' = G_i^+ (-sum_j (ip_i - iR_j jp_j) + B_i E)``, Eq. (2.3), shape (6,).

    ``leader`` is given to segment N only (Eq. 2.5); the followers get ``None``.
    """
    require_positive("gain K", gain)
    command = consensus_term(local_chord, messages)
    if leader is not None:
        command = command + leader_term(leader, gain)
    return pseudo_inverse_map(local_chord) @ command


def neighbour_messages(state: ChainState, i: int, neighbours: Sequence[Sequence[int]]) -> list[NeighbourMessage]:
    """The messages segment ``i`` receives from its neighbours in ``state``."""
    return [
        NeighbourMessage(
            state.local_chords[j], rotation_z(state.thetas[j] - state.thetas[i])
        )
        for j in neighbours[i]
    ]


def robot_rates(
    state: ChainState,
    neighbours: Sequence[Sequence[int]],
    target: np.ndarray,
    gain: float,
) -> np.ndarray:
    """Every segment's ``q_i'`` (N, 6), each from its local data only (Eq. 2.3)."""
    n = state.n_segments
    tip_error = tip_position(state) - np.asarray(target, dtype=float)  # Eq. (2.6)
    rates = np.empty((n, 6))
    for i in range(n):
        leader = None
        if i == n - 1:
            leader = LeaderInput(tip_error, rotation_z(state.thetas[i]))
        rates[i] = segment_rate(state.local_chords[i], neighbour_messages(state, i, neighbours), gain, leader)
    return rates


def robot_rates_fast(state: ChainState, laplacian: np.ndarray, target: np.ndarray, gain: float) -> np.ndarray:
    """The same as :func:`robot_rates` for all segments at once (for simulation speed).

    Uses ``iR_j jp_j = Rz(-theta_i) Gp_j``: the consensus term of segment ``i`` is
    ``-Rz(-theta_i) (L Gp)_i``. Tested against :func:`robot_rates`.
    """
    chords_global = global_chords(state)
    tip_error = chords_global.sum(axis=0) - target
    command_global = -laplacian @ chords_global
    command_global[-1] -= gain * tip_error
    rot_t = rotation_z(-state.thetas)
    command = np.einsum("nij,nj->ni", rot_t, command_global)
    p = state.local_chords
    w = (command + p * np.einsum("ni,ni->n", p, command)[:, None]) / (1.0 + np.einsum("ni,ni->n", p, p))[:, None]
    return np.hstack([w, np.cross(p, w)])


def state_derivative(rates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split ``q'`` (N, 6) into chord rates (N, 3) and frame rates ``theta'`` (N,).

    Components 4 and 5 of ``q_i'`` are rotation rates about the in-plane axes; for planar
    commands the pseudo-inverse makes them zero (tested), so only ``z`` rotation remains.
    """
    return rates[:, :3], rates[:, 5]


def tracking_target_index(tip: np.ndarray, targets: np.ndarray, current: int, gamma: float) -> int:
    """The switching rule of Eq. (2.8): advance to ``l + 1`` once the tip is in ``B_gamma^(l)``."""
    require_positive("gamma", gamma)
    if current < len(targets) - 1 and np.linalg.norm(tip - targets[current]) <= gamma:
        return current + 1
    return current
