"""Rigid-link RPR model of a planar soft continuum robot (Sec. 2.1.1).

Each soft segment ``i`` is a constant-curvature arc of length ``L_i`` and bending angle
``alpha_i``, replaced by an RPR mechanism whose prismatic link is the arc's chord
(Eq. 2.1). The robot's joint state is, per segment, the chord vector ``ip_i`` in the
segment's own frame and the frame's orientation ``theta_i`` (Eq. 2.2); frames rotate
about the plane's normal ``z``.

Vectors are 3-vectors (z = 0 in the plane) so that Eq. (2.1)-(2.6) read as printed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import ParameterError, require_int_at_least

Z_AXIS = np.array([0.0, 0.0, 1.0])


def chord_vector(arc_length: float, bending_angle: float) -> np.ndarray:
    """Local chord vector of a constant-curvature segment, Eq. (2.1).

    .. math:: {}^i p_i = [L \\sin\\alpha/\\alpha,\\; L (1-\\cos\\alpha)/\\alpha,\\; 0]^T

    with the straight-segment limit ``[L, 0, 0]`` at ``alpha = 0``. Written as
    ``sinc`` terms, ``(1 - cos a)/a = (a/2) sinc^2(a/2)``, to stay exact for small angles.
    """
    if arc_length <= 0:
        raise ParameterError(f"arc_length must be positive, got {arc_length!r}")
    a = float(bending_angle)
    sinc = np.sinc(a / np.pi)  # sin(a) / a
    half_sinc = np.sinc(a / (2 * np.pi))  # sin(a/2) / (a/2)
    return np.array([arc_length * sinc, arc_length * (a / 2) * half_sinc**2, 0.0])


def arc_from_chord(local_chord: np.ndarray) -> tuple[float, float]:
    """Invert Eq. (2.1): the arc length and bending angle whose chord is ``local_chord``.

    The chord leaves the segment's tangent frame at ``alpha / 2`` and has length
    ``2 L sin(alpha/2) / alpha``. Only defined for chords pointing forward
    (``|alpha| < 2 pi``).
    """
    x, y = float(local_chord[0]), float(local_chord[1])
    length = float(np.hypot(x, y))
    if length == 0.0:
        raise ParameterError("local_chord has zero length; the arc is undefined")
    alpha = 2.0 * np.arctan2(y, x)
    half = alpha / 2.0
    arc_length = length if abs(half) < 1e-12 else length * half / np.sin(half)
    return arc_length, alpha


def generalized_coordinates(local_chord: np.ndarray, theta: float) -> np.ndarray:
    """The segment's generalized coordinates ``q_i = [ip_i^T, 0, 0, theta_i]^T``, Eq. (2.2)."""
    return np.concatenate([np.asarray(local_chord, dtype=float), [0.0, 0.0, float(theta)]])


def skew(v: np.ndarray) -> np.ndarray:
    """The skew-symmetric matrix ``v^`` with ``v^ w = v x w``."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def segment_map(local_chord: np.ndarray) -> np.ndarray:
    """``G_i = [I_3, -ip_i^]`` (3 x 6), Eq. (2.4): maps ``q_i``-rates to chord-vector rates."""
    return np.hstack([np.eye(3), -skew(np.asarray(local_chord, dtype=float))])


def rotation_z(theta: float | np.ndarray) -> np.ndarray:
    """Rotation(s) about ``z`` by ``theta``; shape (3, 3) or (..., 3, 3)."""
    theta = np.asarray(theta, dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    zero, one = np.zeros_like(theta), np.ones_like(theta)
    return np.stack(
        [np.stack([c, -s, zero], -1), np.stack([s, c, zero], -1), np.stack([zero, zero, one], -1)],
        -2,
    )


@dataclass(frozen=True)
class ChainState:
    """Joint state of an N-segment robot: local chords (N, 3) and frame angles (N,) [rad].

    ``theta_i`` is the orientation of segment ``i``'s frame in the global frame, so that
    ``GR_i = Rz(theta_i)`` and the frames' angular velocities are ``[0, 0, theta_i']``
    (Sec. 2.1.2).
    """

    local_chords: np.ndarray
    thetas: np.ndarray

    def __post_init__(self) -> None:
        chords = np.asarray(self.local_chords, dtype=float)
        thetas = np.asarray(self.thetas, dtype=float)
        if chords.ndim != 2 or chords.shape[1] != 3:
            raise ParameterError(f"local_chords must have shape (N, 3), got {chords.shape}")
        if thetas.shape != (chords.shape[0],):
            raise ParameterError(
                f"thetas must have shape ({chords.shape[0]},), got {thetas.shape}"
            )
        object.__setattr__(self, "local_chords", chords)
        object.__setattr__(self, "thetas", thetas)

    @property
    def n_segments(self) -> int:
        return self.local_chords.shape[0]

    def to_vector(self) -> np.ndarray:
        return np.concatenate([self.local_chords.ravel(), self.thetas])

    @classmethod
    def from_vector(cls, y: np.ndarray) -> "ChainState":
        n = y.size // 4
        return cls(y[: 3 * n].reshape(n, 3), y[3 * n :])


def global_chords(state: ChainState) -> np.ndarray:
    """``Gp_i = GR_i ip_i`` for every segment, Eq. (2.10); shape (N, 3)."""
    return np.einsum("nij,nj->ni", rotation_z(state.thetas), state.local_chords)


def joint_positions(state: ChainState) -> np.ndarray:
    """Base, joints and tip in the global frame, (N + 1, 3); the tip is Eq. (2.21)."""
    chords = global_chords(state)
    return np.vstack([np.zeros(3), np.cumsum(chords, axis=0)])


def tip_position(state: ChainState) -> np.ndarray:
    """``Gp_tip = sum_i Gp_i``, Eq. (2.21)."""
    return global_chords(state).sum(axis=0)


def state_from_global_chords(chords_xy: np.ndarray, thetas: np.ndarray | None = None) -> ChainState:
    """A joint state whose global chords are ``chords_xy`` (N, 2).

    By default each frame is aligned with its chord (``theta_i`` = chord direction), so
    each local chord lies on its frame's x axis, as in Fig. 2.3.
    """
    chords_xy = np.asarray(chords_xy, dtype=float)
    if chords_xy.ndim != 2 or chords_xy.shape[1] != 2:
        raise ParameterError(f"chords must have shape (N, 2), got {chords_xy.shape}")
    require_int_at_least("n_segments", chords_xy.shape[0], 1)
    if thetas is None:
        thetas = np.arctan2(chords_xy[:, 1], chords_xy[:, 0])
    chords3 = np.column_stack([chords_xy, np.zeros(len(chords_xy))])
    local = np.einsum("nji,nj->ni", rotation_z(thetas), chords3)
    return ChainState(local, np.asarray(thetas, dtype=float))


def chain_from_lengths_and_directions(lengths: np.ndarray, directions: np.ndarray) -> ChainState:
    """A state with link lengths [m] along absolute directions [rad], frames along the links."""
    lengths = np.asarray(lengths, dtype=float)
    directions = np.asarray(directions, dtype=float)
    if lengths.shape != directions.shape or lengths.ndim != 1:
        raise ParameterError(
            f"lengths and directions must be 1-D of equal size, got {lengths.shape} and {directions.shape}"
        )
    if np.any(lengths <= 0):
        raise ParameterError(f"link lengths must be positive, got {lengths.tolist()}")
    chords = np.column_stack([lengths * np.cos(directions), lengths * np.sin(directions)])
    return state_from_global_chords(chords, directions)
