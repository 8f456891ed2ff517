"""The pseudo-inverse Jacobian regulator of Sec. 2.2.2, fast and dense.

Eq. (2.54): ``Q_dot = -K J_v^+ E``. The robot Jacobian (Eq. 2.50) stacks the blocks
``Ad_{T_{i-1}} J_i``; with the adjoint of Eq. (2.49) taken about the tip (its position
vector ``o_i - p_tip`` from the tip to the end-effector origin of segment i), the upper
half of each block is the tip's linear velocity per unit leg rate:

    J_v,i = [G R_{i-1},  hat(o_i - p_tip) G R_{i-1}] J_i        (3 x 6).

:func:`joint_rates` exploits the chain: ``J_v^+ E = J_v^T (J_v J_v^T)^{-1} E`` with
``J_v J_v^T = sum_i J_v,i J_v,i^T`` (3 x 3), so one step is linear in N and never forms
the 6 x 6N matrix. :func:`joint_rates_dense` is the baseline: the dense Jacobian built
segment by segment in a Python loop and ``numpy.linalg.pinv``.

Both take optional per-segment ``weights`` w_i >= 1: the weighted least-norm resolution (not
in the dissertation, a documented alternative to Eq. 2.54, errata and config ``redundancy``)

    Q_dot = -K W^{-1} J_v^T (J_v W^{-1} J_v^T)^{-1} E,   W = diag(w_1 I_6, ..., w_N I_6),

the rates that minimise ``sum_i w_i ||Q_dot_i||^2`` subject to ``J_v Q_dot = -K E``. With every
w_i = 1 it is Eq. (2.54); it keeps ``J_v Q_dot = -K E`` exactly (Eq. 2.55-2.56), so the tip
path of Eq. (2.60) is unchanged, and only the split of the motion among the segments moves.
:func:`limit_weights` gives the limit-aware weights ``max(1, (h0_i / h_i)^p)`` (p = 4) from
each segment's height: a segment that flattens toward its base (h_i -> 0, where Eq. 2.48 is
singular) gets an ever larger weight, so the redundancy is spent on the other segments.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.octopus.model import (
    SingularJacobianError,
    check_segments_regular,
    frames_from_base,
    frames_from_tip,
    hat,
    inverse_jacobians,
)
from mamp.repro.errors import ParameterError, require_positive

RANK_TOLERANCE = 1e-12  # smallest eigenvalue of J_v J_v^T relative to the largest


@dataclass(frozen=True)
class Step:
    """One controller evaluation: leg rates (N, 6), segment twists (N, 6), tip error."""

    rates: np.ndarray
    twists: np.ndarray
    error: np.ndarray
    frames: np.ndarray


def _blocks(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float, frames: np.ndarray
            ) -> tuple[np.ndarray, np.ndarray]:
    """``J_i^{-1}`` (N, 6, 6) and the adjoint rows ``M_i = [G R_{i-1}, hat(o_i - p_tip) G R_{i-1}]`` (N, 3, 6)."""
    inverse = inverse_jacobians(p, R, radii, alpha)
    check_segments_regular(inverse)
    rot_prev = frames[:-1, :3, :3]
    arm = frames[1:, :3, 3] - frames[-1, :3, 3]
    M = np.concatenate([rot_prev, hat(arm) @ rot_prev], axis=2)
    return inverse, M


REDUNDANCY = ("least_norm", "weighted_least_norm")
"""Redundancy resolutions: ``least_norm`` is Eq. (2.54) (the dissertation's); ``weighted_least_norm`` the
limit-aware alternative with the weights of :func:`limit_weights` (errata)."""


def require_redundancy(name: str) -> str:
    """One of :data:`REDUNDANCY`, else a ParameterError."""
    if name not in REDUNDANCY:
        raise ParameterError(f"redundancy must be one of {list(REDUNDANCY)}, got {name!r}")
    return name


def limit_weights(heights: np.ndarray, initial_heights: np.ndarray, exponent: float = 4.0) -> np.ndarray:
    """Limit-aware weights ``w_i = max(1, (h0_i / h_i)^p)`` of the weighted least norm (N,).

    ``h_i`` is segment i's height (the axial extent ``p_z`` of its end-effector in its base frame),
    ``h0_i`` its initial value. A segment at or above its initial height keeps weight 1 (plain
    Eq. 2.54); one that flattens toward its base (``h_i -> 0``, Eq. 2.48 singular) is penalised
    by ``(h0_i / h_i)^p``. A height <= 0 (a segment folded onto or through its base) has no
    weight: SingularJacobianError, as for the singular Jacobian it is.
    """
    h = np.asarray(heights, float)
    h0 = np.asarray(initial_heights, float)
    if h.ndim != 1 or h.shape != h0.shape:
        raise ParameterError(f"heights and initial_heights must be two (N,) arrays, got {h.shape} and {h0.shape}")
    if not (np.all(np.isfinite(h)) and np.all(np.isfinite(h0))):
        raise ParameterError("heights and initial_heights must be finite")
    if np.any(h0 <= 0):
        raise ParameterError(f"initial_heights must be positive, got min {h0.min()!r}")
    exponent = require_positive("weight exponent p", exponent)
    if np.any(h <= 0):
        i = int(np.argmin(h))
        raise SingularJacobianError(f"segment {i + 1} has height {h[i]:.3g} m <= 0 (folded onto its base): "
                                    "its weight (h0 / h)^p is undefined and Eq. (2.48) is singular there")
    return np.maximum(1.0, (h0 / h) ** exponent)


def _check_weights(weights: np.ndarray | None, n: int) -> np.ndarray | None:
    if weights is None:
        return None
    w = np.asarray(weights, float)
    if w.shape != (n,):
        raise ParameterError(f"weights must hold one weight per segment, shape ({n},), got {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ParameterError(f"weights must be finite and positive, got {w!r}")
    return w


def velocity_gram(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float) -> np.ndarray:
    """``J_v J_v^T = sum_i J_v,i J_v,i^T`` (3 x 3): J_v has full row rank when it is positive definite."""
    inverse, M = _blocks(p, R, radii, alpha, frames_from_base(p, R))
    X = np.linalg.solve(inverse.transpose(0, 2, 1), M.transpose(0, 2, 1))
    return np.einsum("nki,nkj->ij", X, X)


def _solve_error(G: np.ndarray, error: np.ndarray) -> np.ndarray:
    eig = np.linalg.eigvalsh(G)
    if not eig[0] > RANK_TOLERANCE * max(eig[-1], np.finfo(float).tiny):
        raise SingularJacobianError(
            f"J_v has lost full row rank (eigenvalues of J_v J_v^T: {eig}); Eq. (2.56) does not hold here"
        )
    return np.linalg.solve(G, error)


def joint_rates(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float, target: np.ndarray,
                gain: float, tip: np.ndarray | None = None, weights: np.ndarray | None = None) -> Step:
    """Eq. (2.54) for the whole arm in O(N): the least-norm leg rates ``-K J_v^+ E``.

    ``tip`` is the measured tip pose ``G T_N`` (assumption 3); the other frames follow
    from it by Eq. (2.52). Without it, the tip is computed by Eq. (2.45). With ``weights``
    (N,), one positive weight per segment, the weighted least norm of the module docstring:
    ``-K W^{-1} J_v^T (J_v W^{-1} J_v^T)^{-1} E``, still O(N); all ones give Eq. (2.54).
    """
    require_positive("gain K", gain)
    w = _check_weights(weights, np.asarray(p).shape[0])
    if tip is None:
        tip = frames_from_base(p, R)[-1]
    frames = frames_from_tip(tip, p, R)
    error = tip[:3, 3] - np.asarray(target, float)                      # Eq. (2.53)
    inverse, M = _blocks(p, R, radii, alpha, frames)
    X = np.linalg.solve(inverse.transpose(0, 2, 1), M.transpose(0, 2, 1))  # J_v,i^T = J_i^T M_i^T (N, 6, 3)
    if w is None:
        G = np.einsum("nki,nkj->ij", X, X)                              # J_v J_v^T
        y = _solve_error(G, error)
        rates = -gain * (X @ y)                                         # Eq. (2.54)
    else:
        Xw = X / w[:, None, None]                                       # W^{-1} J_v^T, block by block
        G = np.einsum("nki,nkj->ij", X, Xw)                             # J_v W^{-1} J_v^T
        y = _solve_error(G, error)
        rates = -gain * (Xw @ y)                                        # weighted least norm (errata)
    twists = np.linalg.solve(inverse, rates[..., None])[..., 0]         # xi_i = J_i Q_dot_i
    return Step(rates, twists, error, frames)


def robot_jacobian_dense(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float,
                         frames: np.ndarray) -> np.ndarray:
    """Eq. (2.50) as a dense 6 x 6N matrix, block by block in a Python loop (baseline)."""
    n = p.shape[0]
    inverse = inverse_jacobians(p, R, radii, alpha)
    tip = frames[-1, :3, 3]
    J = np.zeros((6, 6 * n))
    for i in range(n):
        J_i = np.linalg.inv(inverse[i])                                  # Eq. (2.48)
        rot = frames[i, :3, :3]
        ad = np.zeros((6, 6))                                            # Eq. (2.49), about the tip
        ad[:3, :3] = rot
        ad[:3, 3:] = hat(frames[i + 1, :3, 3] - tip) @ rot
        ad[3:, 3:] = rot
        J[:, 6 * i: 6 * i + 6] = ad @ J_i
    return J


def joint_rates_dense(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float, target: np.ndarray,
                      gain: float, weights: np.ndarray | None = None) -> np.ndarray:
    """Baseline Eq. (2.54): dense J_robot (Eq. 2.50), ``numpy.linalg.pinv`` of its upper half; (N, 6).

    With ``weights`` the weighted least norm by the substitution ``Q_dot = W^{-1/2} u``:
    ``-K W^{-1/2} pinv(J_v W^{-1/2}) E``, the least-norm u of the scaled Jacobian (a second route)."""
    require_positive("gain K", gain)
    w = _check_weights(weights, np.asarray(p).shape[0])
    frames = frames_from_base(p, R)
    J = robot_jacobian_dense(p, R, radii, alpha, frames)
    error = frames[-1, :3, 3] - np.asarray(target, float)
    if w is None:
        return (-gain * np.linalg.pinv(J[:3]) @ error).reshape(-1, 6)
    scale = np.repeat(1.0 / np.sqrt(w), 6)                               # W^{-1/2}
    return (-gain * scale * (np.linalg.pinv(J[:3] * scale[None, :]) @ error)).reshape(-1, 6)
