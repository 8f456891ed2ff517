"""Point-mass model of the three-wheeled omnidirectional robot and its LMI realization.

Sec. 3.1.1: ``M x'' = u`` (Eq. 3.1) with ``M = diag(m, m, I)``, ``I = m d^2 / 2``; the
state ``X = [x, y, phi, x', y', phi']`` (Eq. 3.2-3.5); the tracking realization with
``w = [r; d; n]`` (Eq. 3.6-3.8); references (Eq. 3.17-3.18), disturbance and noise
(Eq. 3.19); and the wheel-level maps (Eq. 3.21-3.22).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import ParameterError, require_positive


def mass_matrix(mass: float, wheel_distance: float) -> np.ndarray:
    """``M = diag(m, m, m d^2 / 2)``, Eq. (3.1) with the solid-cylinder inertia."""
    m = require_positive("mass", mass)
    d = require_positive("wheel_distance", wheel_distance)
    return np.diag([m, m, 0.5 * m * d * d])


def plant_matrices(mass_matrix_: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``A_p = [[0, I], [0, 0]]``, ``B_p = [0; M^-1]`` of Eq. (3.5) (6 x 6 and 6 x 3).

    Eq. (3.5) prints ``B_p = M^-1 [0; I]``, a 3 x 3 matrix times a 6 x 3 one; read as
    the 6 x 3 input matrix of ``x'' = M^-1 u``.
    """
    m = np.asarray(mass_matrix_, dtype=float)
    if m.shape != (3, 3) or np.any(np.linalg.eigvalsh(0.5 * (m + m.T)) <= 0):
        raise ParameterError(f"mass matrix must be 3 x 3 positive definite, got {m.tolist()}")
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    b = np.vstack([np.zeros((3, 3)), np.linalg.inv(m)])
    return a, b


@dataclass(frozen=True)
class Realization:
    """The 9-matrix realization of Eq. (3.8) (state feedback: C2, D21, D22 unused).

    ``w = [r (6); d (3); n (6)]``, ``z = [z1 = e = r - X (6); z2 = u (3)]``.
    """

    a: np.ndarray
    b1: np.ndarray
    b2: np.ndarray
    c1: np.ndarray
    d11: np.ndarray
    d12: np.ndarray


def tracking_realization(mass_matrix_: np.ndarray) -> Realization:
    """Eq. (3.7)-(3.8) with ``C_p = I``, ``D_p = 0``."""
    a, bp = plant_matrices(mass_matrix_)
    b1 = np.hstack([np.zeros((6, 6)), bp, np.zeros((6, 6))])
    c1 = np.vstack([-np.eye(6), np.zeros((3, 6))])
    d11 = np.zeros((9, 15))
    d11[:6, :6] = np.eye(6)
    d12 = np.vstack([np.zeros((6, 3)), np.eye(3)])
    return Realization(a, b1, bp, c1, d11, d12)


def weighted_error_realization(mass_matrix_: np.ndarray, error_weight: float, control_weight: float) -> Realization:
    """Error-coordinate realization, the weighted channels of the chapter's future work.

    With ``u = -K E + x_r''`` and ``E = [e; e']`` the error obeys ``E' = A E + B_p (u_fb + d)``
    (M = I; Eq. 3.11-3.12), so the reference drops out: ``w = d``,
    ``z = [W_e e; W_u u_fb]`` with scalar weights.
    """
    require_positive("error_weight", error_weight)
    require_positive("control_weight", control_weight)
    a, bp = plant_matrices(mass_matrix_)
    c1 = np.vstack([error_weight * np.eye(6), np.zeros((3, 6))])
    d11 = np.zeros((9, 3))
    d12 = np.vstack([np.zeros((6, 3)), control_weight * np.eye(3)])
    return Realization(a, bp, bp, c1, d11, d12)


@dataclass(frozen=True)
class Reference:
    """A reference trajectory: pose, twist and acceleration as functions of t (Eq. 3.17-3.18)."""

    name: str

    def __call__(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.asarray(t, dtype=float)
        zero = np.zeros_like(t)
        if self.name == "circle":  # Eq. (3.17)
            pose = np.stack([2 + np.cos(t), 2 + np.sin(t), zero], -1)
            twist = np.stack([-np.sin(t), np.cos(t), zero], -1)
            accel = np.stack([-np.cos(t), -np.sin(t), zero], -1)
        elif self.name == "bowtie":  # Eq. (3.18)
            pose = np.stack([0.5 * np.cos(t), 0.5 * np.sin(t) * np.cos(t), zero], -1)
            twist = np.stack([-0.5 * np.sin(t), 0.5 * np.cos(2 * t), zero], -1)
            accel = np.stack([-0.5 * np.cos(t), -np.sin(2 * t), zero], -1)
        else:
            raise ParameterError(f"reference must be 'circle' or 'bowtie', got {self.name!r}")
        return pose, twist, accel

    period_s: float = 2 * np.pi  # both references repeat every 2 pi s


def disturbance(t: np.ndarray) -> np.ndarray:
    """``d = [0.05 sin(t/2), 0.15 sin(t/4), 0]``, Eq. (3.19): a wrench on the actuators."""
    t = np.asarray(t, dtype=float)
    return np.stack([0.05 * np.sin(t / 2), 0.15 * np.sin(t / 4), np.zeros_like(t)], -1)


NOISE_TERMS = ((0.15, 2.0), (0.1, 3.0), (0.0, 0.0), (0.25, 4.0), (0.25, 2.0), (0.0, 0.0))
"""``(amplitude, rad/s)`` of each entry of ``n``, Eq. (3.19): ``n_i = a_i sin(w_i t)``."""


def noise(t: np.ndarray) -> np.ndarray:
    """``n``, Eq. (3.19): entries 1-3 on the measured pose, 4-6 on the measured twist."""
    t = np.asarray(t, dtype=float)
    return np.stack([amplitude * np.sin(rate * t) for amplitude, rate in NOISE_TERMS], -1)


def pose_noise_bound() -> float:
    """``sqrt(0.15^2 + 0.1^2 + 0^2) = 0.180 m``: the largest the pose noise of Eq. (3.19) can make ``||n_pose||``.

    Below it the robot's pose sensors cannot tell the robot's distance from the reference from zero: the
    threshold of "on the trajectory" (mamp.omni.windows.on_trajectory_cycle).
    """
    return float(np.sqrt(sum(amplitude**2 for amplitude, _ in NOISE_TERMS[:3])))


def rotation(phi: float) -> np.ndarray:
    """``R_{-phi}(z)`` of Eq. (3.21): body-frame vectors to the global frame."""
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def wheel_jacobian(wheel_radius: float, wheel_distance: float) -> np.ndarray:
    """Body twist from wheel rates, the 3 x 3 matrix of Eq. (3.21).

    Eq. (3.21) prints ``+r/3`` as the third entry of the first row; Eq. (3.22) is its
    transpose only with ``-r/3`` (wheels 120 degrees apart, symmetric), which we use
    (errata): ``[[2r/3, -r/3, -r/3], [0, -sqrt(3) r/3, sqrt(3) r/3], [-r/3d] * 3]``.
    """
    r = require_positive("wheel_radius", wheel_radius)
    d = require_positive("wheel_distance", wheel_distance)
    s3 = np.sqrt(3.0)
    return np.array([
        [2 * r / 3, -r / 3, -r / 3],
        [0.0, -s3 * r / 3, s3 * r / 3],
        [-r / (3 * d), -r / (3 * d), -r / (3 * d)],
    ])


def odometry_twist(phi: float, wheel_rates: np.ndarray, jacobian: np.ndarray) -> np.ndarray:
    """Global twist from the wheel rates, Eq. (3.21)."""
    return rotation(phi) @ jacobian @ np.asarray(wheel_rates, dtype=float)


def wheel_torques(phi: float, wrench_global: np.ndarray, jacobian: np.ndarray) -> np.ndarray:
    """Wheel torques that produce a global wrench, Eq. (3.22): ``T = J^T R_phi F``."""
    return jacobian.T @ rotation(phi).T @ np.asarray(wrench_global, dtype=float)


def wrench_from_torques(phi: float, torques: np.ndarray, jacobian: np.ndarray) -> np.ndarray:
    """The global wrench the wheels apply for given torques (the inverse of Eq. 3.22)."""
    return rotation(phi) @ np.linalg.solve(jacobian.T, np.asarray(torques, dtype=float))
