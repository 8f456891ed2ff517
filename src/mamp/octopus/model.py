"""Kinematics of the octopus-inspired arm of UPS Gough-Stewart segments (Sec. 2.2.1).

Segment ``i`` (``i = 1..N``) has its base in frame ``i-1`` (the end-effector of segment
``i-1``; frame 0 is the global frame G) and its end-effector pose ``(p_i, R_i)`` in that
frame. Lengths in metres. Arrays are stacked over segments: ``p`` is ``(N, 3)``, ``R``
is ``(N, 3, 3)``, ``radii`` (base radii ``r_ai``) is ``(N,)``.
"""

from __future__ import annotations

import math

import numpy as np

from mamp.repro.errors import MampError, ParameterError, require_int_at_least, require_positive

SQ3 = math.sqrt(3.0) / 2.0
# Eq. (2.41): unit-radius joint patterns, one column per leg k = 1..6.
BASE_PATTERN = np.array([
    [-SQ3, -SQ3, 0.0, 0.0, SQ3, SQ3],
    [0.5, 0.5, -1.0, -1.0, 0.5, 0.5],
    [0.0] * 6,
])
# Eq. (2.41) prints B with columns (90, 90, 210, 210, 330, 330) deg, which pairs leg 1 and
# leg 2 onto the same line (a singular platform). We shift its columns by one so that
# every base joint connects to its two neighbouring end-effector joints: the usual 3-3
# (octahedral) Gough-Stewart arrangement (errata).
END_PATTERN = np.array([
    [0.0, -SQ3, -SQ3, SQ3, SQ3, 0.0],
    [1.0, -0.5, -0.5, -0.5, -0.5, 1.0],
    [0.0] * 6,
])


class SingularJacobianError(MampError, ArithmeticError):
    """A segment Jacobian (Eq. 2.48) or J_v J_v^T (Eq. 2.54) is singular."""


def require_alpha(alpha: float) -> float:
    """Eq. (2.42): the radius ratio alpha = r_b / r_a must lie in (0, 1]."""
    value = require_positive("alpha", alpha)
    if value > 1.0:
        raise ParameterError(f"alpha = r_b / r_a must lie in (0, 1] (Eq. 2.42), got {alpha!r}")
    return value


def _positive_array(name: str, value: np.ndarray | float) -> np.ndarray:
    """``value`` as a float array, every entry positive, else a ParameterError naming ``name``."""
    array = np.asarray(value, float)
    if np.any(array <= 0):
        raise ParameterError(f"{name} must be positive, got min {array.min()!r}")
    return array


def segment_volume(length: np.ndarray | float, base_radius: np.ndarray | float, alpha: float) -> np.ndarray:
    """Eq. (2.43): frustum volume s_i = pi/3 ||p_i|| r_a^2 (1 + alpha + alpha^2)."""
    require_alpha(alpha)
    length = _positive_array("segment length ||p_i||", length)
    base_radius = _positive_array("segment base radius r_a", base_radius)
    return np.pi / 3.0 * length * base_radius**2 * (1.0 + alpha + alpha**2)


def isovolumetric_radius(volume: np.ndarray | float, length: np.ndarray | float, alpha: float) -> np.ndarray:
    """Eq. (2.44): the base radius that keeps the segment volume s_i at length ||p_i||."""
    require_alpha(alpha)
    volume = _positive_array("segment volume s_i", volume)
    length = _positive_array("segment length ||p_i||", length)
    return np.sqrt(3.0 * volume / (np.pi * length * (1.0 + alpha + alpha**2)))


ALPHA_READINGS = ("per_segment", "arm_taper")


def require_alpha_reading(reading: str) -> str:
    """The reading of Sec. 2.2.3's "alpha = 0.095" (errata): one of :data:`ALPHA_READINGS`."""
    if reading not in ALPHA_READINGS:
        raise ParameterError(f"alpha_reading must be one of {list(ALPHA_READINGS)}, got {reading!r}")
    return reading


def initial_arm(n_segments: int, base_radius: float, total_length: float, alpha_value: float,
                reading: str) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """The vertical initial arm of Sec. 2.2.3: ``(lengths, radii, alpha, volumes)``, all per segment.

    ``reading = "arm_taper"`` (reading row ``taper``, errata): ``alpha_value`` is the arm's tip / base radius,
    each segment has ``alpha = alpha_value ** (1/N)`` and base radius
    ``base_radius * alpha ** (i-1)`` (the platforms are shared, Eq. 2.41); the total volume is
    shared equally and Eq. (2.43) gives each length, so that the lengths sum to
    ``total_length`` and increase from base to tip (Sec. 2.2.3).

    ``reading = "per_segment"`` (the primary reading since issue 26, errata): Eq. (2.42) with every segment's own
    ``alpha = r_b,i / r_a,i = alpha_value``; the N segments are equal, ``total_length / N``
    long with base radius ``base_radius``, and each volume ``s_i`` follows from that
    geometry by Eq. (2.43). Consecutive segments share the platform's pose, not its radius.
    """
    n = require_int_at_least("n_segments N", n_segments, 1)
    require_positive("base_radius_m", base_radius)
    require_positive("initial_length_m", total_length)
    require_alpha(alpha_value)
    require_alpha_reading(reading)
    if reading == "per_segment":
        alpha = float(alpha_value)
        lengths = np.full(n, total_length / n)
        radii = np.full(n, float(base_radius))
        return lengths, radii, alpha, segment_volume(lengths, radii, alpha)
    alpha = alpha_value ** (1.0 / n)
    radii = base_radius * alpha ** np.arange(n)
    weights = 1.0 / radii**2
    lengths = total_length * weights / weights.sum()
    volume = float(segment_volume(lengths[0], radii[0], alpha))
    return lengths, radii, alpha, np.full(n, volume)


def joint_positions(radii: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (2.41): base joints ``a`` (N, 3, 6) in frame i-1, end-effector joints ``b`` in frame i."""
    radii = np.asarray(radii, float)
    return radii[:, None, None] * BASE_PATTERN, (alpha * radii)[:, None, None] * END_PATTERN


def leg_vectors(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (2.38)-(2.39) in frame i-1: ``l_k = p + R b_k - a_k`` (N, 3, 6), and ``R b_k``."""
    a, b = joint_positions(radii, alpha)
    rb = np.einsum("nij,njk->nik", R, b)
    return p[:, :, None] + rb - a, rb


def leg_lengths(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float) -> np.ndarray:
    """Eq. (2.40): the six longitudinal leg lengths of every segment (inverse kinematics), (N, 6)."""
    legs, _ = leg_vectors(p, R, radii, alpha)
    return np.linalg.norm(legs, axis=1)


def inverse_jacobians(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float) -> np.ndarray:
    """Eq. (2.48) before the inversion: rows ``[s_k^T, (R b_k x s_k)^T]``, shape (N, 6, 6).

    ``l_dot = J_i^{-1} xi_i`` for the twist ``xi_i = [v_i; omega_i]`` of the end-effector
    (velocity of its origin and angular velocity) relative to the base, in frame i-1.
    """
    legs, rb = leg_vectors(p, R, radii, alpha)
    s = legs / np.linalg.norm(legs, axis=1, keepdims=True)
    moment = cross3(rb, s)
    return np.concatenate([s, moment], axis=1).transpose(0, 2, 1)


def segment_jacobians(p: np.ndarray, R: np.ndarray, radii: np.ndarray, alpha: float) -> np.ndarray:
    """Eq. (2.48): ``J_i = [s_k, b_k x s_k]^{-T}`` (N, 6, 6), mapping leg rates to the twist."""
    inverse = inverse_jacobians(p, R, radii, alpha)
    check_segments_regular(inverse)
    return np.linalg.inv(inverse)


def cross3(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Cross products along axis 1 of (N, 3, K) arrays (faster than ``numpy.cross`` here)."""
    return np.stack([u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1], u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2],
                     u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]], axis=1)


def check_segments_regular(inverse: np.ndarray, min_ratio: float = 1e-12) -> None:
    """Raise :class:`SingularJacobianError` naming the first singular segment (Eq. 2.48).

    The test is Hadamard's ratio ``|det A| / prod_k ||row_k(A)||`` (1 for orthogonal
    rows, 0 for a singular matrix) of ``A = J_i^{-1} D^{-1}``, the columns scaled to unit
    norm so that the units of translation and rotation (and a segment's slenderness) do
    not count as singularity; cheap for a batch of 6 x 6 matrices.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        scaled = inverse / np.linalg.norm(inverse, axis=1, keepdims=True)
        ratio = np.abs(np.linalg.det(scaled)) / np.prod(np.linalg.norm(scaled, axis=2), axis=1)
    bad = np.flatnonzero(~np.isfinite(ratio) | (ratio < min_ratio))
    if bad.size:
        i = int(bad[0])
        raise SingularJacobianError(
            f"the Jacobian of segment {i + 1} (Eq. 2.48) is singular (Hadamard ratio {ratio[i]:.3g}): "
            "its legs no longer determine its pose"
        )


def transforms(p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Eq. (2.51): homogeneous matrices ``i-1 T_i`` (N, 4, 4)."""
    n = p.shape[0]
    T = np.zeros((n, 4, 4))
    T[:, :3, :3] = R
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    return T


def invert_transforms(T: np.ndarray) -> np.ndarray:
    """Inverses of rigid transforms: ``[R^T, -R^T p; 0, 1]``."""
    out = np.zeros_like(T)
    Rt = T[..., :3, :3].swapaxes(-1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def prefix_products(mats: np.ndarray) -> np.ndarray:
    """``P_i = M_1 M_2 ... M_i`` for all i, by a doubling scan (log2 N batched products)."""
    out = mats.copy()
    shift = 1
    while shift < len(out):
        out[shift:] = out[:-shift] @ out[shift:]
        shift *= 2
    return out


def frames_from_base(p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Eq. (2.45): global frames ``G T_0 .. G T_N`` (N+1, 4, 4) from the base (G T_0 = I)."""
    out = np.empty((p.shape[0] + 1, 4, 4))
    out[0] = np.eye(4)
    out[1:] = prefix_products(transforms(p, R))
    return out


def frames_from_tip(tip: np.ndarray, p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Eq. (2.52): ``G T_{i-1} = G T_i (i-1 T_i)^{-1}`` from the measured tip pose down to the base.

    The recursion is evaluated as ``G T_{i-1} = G T_N (T_N^{-1} ... T_i^{-1})``, the
    suffix products of the inverses, with the doubling scan; returns (N+1, 4, 4).
    """
    inverses = invert_transforms(transforms(p, R))[::-1]
    out = np.empty((p.shape[0] + 1, 4, 4))
    out[-1] = tip
    out[:-1] = (tip @ prefix_products(inverses))[::-1]
    return out


def frames_from_tip_loop(tip: np.ndarray, p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Eq. (2.52) as written, one segment at a time from the tip to the base (reference)."""
    local = transforms(p, R)
    out = np.empty((p.shape[0] + 1, 4, 4))
    out[-1] = tip
    for i in range(p.shape[0], 0, -1):
        out[i - 1] = out[i] @ np.linalg.inv(local[i - 1])
    return out


def hat(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices of the last axis (..., 3) -> (..., 3, 3)."""
    v = np.asarray(v, float)
    out = np.zeros(v.shape + (3,))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def rotation_exp(w: np.ndarray) -> np.ndarray:
    """Rodrigues' formula: exp(hat(w)) for rotation vectors (..., 3)."""
    w = np.asarray(w, float)
    angle = np.linalg.norm(w, axis=-1)[..., None, None]
    K = hat(w)
    small = angle < 1e-12
    safe = np.where(small, 1.0, angle)
    A = np.where(small, 1.0, np.sin(safe) / safe)
    B = np.where(small, 0.5, (1 - np.cos(safe)) / safe**2)
    return np.eye(3) + A * K + B * (K @ K)


def quaternion_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices from quaternions ``(w, x, y, z)`` (..., 4), normalised first."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def quaternion_rate(q: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """``q_dot = 1/2 [0, omega] (x) q`` for an angular velocity in the base frame (R_dot = hat(omega) R)."""
    w, v = q[..., :1], q[..., 1:]
    scalar = -np.sum(omega * v, axis=-1, keepdims=True)
    vector = w * omega + np.cross(omega, v)
    return 0.5 * np.concatenate([scalar, vector], axis=-1)


def twist_angles(q: np.ndarray) -> np.ndarray:
    """Relative torsion of each segment about its axis: the twist of the swing-twist
    decomposition of ``R_i`` about the local z axis, ``2 atan2(q_z, q_w)`` wrapped to (-pi, pi]."""
    angle = 2.0 * np.arctan2(q[..., 3], q[..., 0])
    return (angle + np.pi) % (2 * np.pi) - np.pi


def forward_kinematics(legs: np.ndarray, radius: float, alpha: float, p0: np.ndarray, R0: np.ndarray,
                       tol: float = 1e-13, max_iter: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """Numerical FK of one segment: the pose whose Eq. (2.40) leg lengths are ``legs``.

    Newton's method on the pose from the guess ``(p0, R0)``: the step is the twist
    ``xi = J_i (l - l(p, R))`` (Eq. 2.48). Raises when it does not converge.
    """
    p, R = np.array(p0, float), np.array(R0, float)
    radii = np.array([radius], float)
    for _ in range(max_iter):
        residual = legs - leg_lengths(p[None], R[None], radii, alpha)[0]
        if np.max(np.abs(residual)) < tol:
            return p, R
        xi = segment_jacobians(p[None], R[None], radii, alpha)[0] @ residual
        p = p + xi[:3]
        R = rotation_exp(xi[3:]) @ R
    raise MampError(f"forward kinematics did not converge in {max_iter} Newton steps (residual {residual})")
