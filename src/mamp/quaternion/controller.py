"""The quaternion-based position controller and its obstacle-avoiding variant (Sec. 3.2.1).

Every law takes the sensor measurements ``x, y, q_z, q_w`` (Remark 3.2.3): the heading
enters only through ``sin(theta) = 2 q_z q_w`` and ``cos(theta) = q_w^2 - q_z^2``, and the
polar angle only through ``cos(alpha) = x / rho`` and ``sin(alpha) = y / rho``. No angle is
ever computed (no ``atan2``), so the inputs are continuous in the heading across +-pi.
The functions are plain NumPy expressions: scalars or arrays of robots alike.
"""

from __future__ import annotations

import numpy as np


def heading_trig(q_z, q_w):
    """``(sin(theta), cos(theta)) = (2 q_z q_w, q_w^2 - q_z^2)`` from Eq. (3.25)."""
    return 2.0 * q_z * q_w, q_w * q_w - q_z * q_z


def sin_heading_error(x, y, q_z, q_w):
    """``sin(theta - alpha) = sin(theta) x / rho - cos(theta) y / rho``, Eq. (3.29)-(3.30)."""
    s, c = heading_trig(q_z, q_w)
    return (s * x - c * y) / np.hypot(x, y)


def position_control(x, y, q_z, q_w, k_v, k_w):
    """Eq. (3.29)-(3.30): ``v = k_v ||x||``, ``omega = 2 k_w q_z q_w cos(alpha) - k_w (q_w^2 - q_z^2) sin(alpha)``.

    Returns ``(v, omega)`` in m/s and rad/s for the position ``(x, y)`` [m] and the heading
    quaternion ``(q_z, q_w)``. Undefined at the target itself (rho = 0).
    """
    rho = np.hypot(x, y)
    cos_alpha, sin_alpha = x / rho, y / rho
    v = k_v * rho
    omega = 2.0 * k_w * q_z * q_w * cos_alpha - k_w * (q_w * q_w - q_z * q_z) * sin_alpha
    return v, omega


def avoidance_control(x, y, q_z, q_w, grad_x, grad_y, k_v, k_w):
    """Eq. (3.44) as printed: ``v = k_v mu``, ``omega = k_w (mu / rho) sin(theta - alpha)``, ``mu = ||grad phi||``.

    ``alpha`` is the polar angle of the position, as in Eq. (3.27) and the proof of
    Theorem 3.2.7 (the "polar" reading; see :func:`avoidance_control_gradient`).
    """
    mu = np.hypot(grad_x, grad_y)
    s, c = heading_trig(q_z, q_w)
    rho2 = x * x + y * y
    return k_v * mu, k_w * mu * (s * x - c * y) / rho2


def avoidance_control_gradient(x, y, q_z, q_w, grad_x, grad_y, k_v, k_w):
    """Eq. (3.44) with ``alpha`` read as the direction of ``grad phi`` (the "gradient" reading, errata).

    ``v = k_v mu``, ``omega = k_w (mu / rho) sin(theta - alpha_grad)`` with
    ``sin(theta - alpha_grad) = (sin(theta) g_x - cos(theta) g_y) / mu``. For
    ``phi = ||x||^2 / 2`` both readings equal Eq. (3.28).
    """
    mu = np.hypot(grad_x, grad_y)
    s, c = heading_trig(q_z, q_w)
    rho = np.hypot(x, y)
    return k_v * mu, k_w * (s * grad_x - c * grad_y) / rho


def reduced_rhs(rho, beta, k_v, k_w):
    """The reduced closed loop, Eq. (3.32)-(3.33): ``(k_v rho cos(beta), (k_w - k_v) sin(beta))``."""
    return k_v * rho * np.cos(beta), (k_w - k_v) * np.sin(beta)


def polar_closed_loop_rhs(rho, alpha, theta, k_v, k_w):
    """The closed loop in polar coordinates, Eq. (3.31)."""
    beta = theta - alpha
    return k_v * rho * np.cos(beta), k_v * np.sin(beta), k_w * np.sin(beta)
