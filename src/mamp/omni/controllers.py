"""The two tracking laws of Sec. 3.1.2, as gains on the stacked error ``[e; e']``.

Classical (Eq. 3.9-3.11): ``u = -(K e' + Lambda e) + x_r''``; H-infinity (Eq. 3.14):
``u = -K_Hinf [e; e'] + x_r''``. Both are ``u = -G [e; e'] + F x_r''`` with a 3 x 6 gain
``G`` and the feedforward ``F = I`` (as printed) or ``F = M`` (the reading that makes
Eq. 3.12 exact for any mass).
"""

from __future__ import annotations

import numpy as np

from mamp.repro.errors import ParameterError


def tracking_errors(pose: np.ndarray, twist: np.ndarray, pose_ref: np.ndarray, twist_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``e = x1 - x_r``, ``e' = x2 - x_r'``, Eq. (3.11)."""
    return np.asarray(pose) - pose_ref, np.asarray(twist) - twist_ref


def control(gain: np.ndarray, error: np.ndarray, error_rate: np.ndarray, accel_ref: np.ndarray,
            feedforward: np.ndarray) -> np.ndarray:
    """``u = -G [e; e'] + F x_r''`` (Eq. 3.9-3.10 and 3.14)."""
    gain = np.asarray(gain, dtype=float)
    if gain.shape != (3, 6):
        raise ParameterError(f"gain must be 3 x 6, got shape {gain.shape}")
    stacked = np.concatenate([error, error_rate], axis=-1)
    return -stacked @ gain.T + accel_ref @ np.asarray(feedforward).T


def feedforward_matrix(kind: str, mass_matrix: np.ndarray) -> np.ndarray:
    """``I`` for the printed law, ``M`` for the mass-corrected one."""
    if kind == "printed":
        return np.eye(3)
    if kind == "mass":
        return np.asarray(mass_matrix, dtype=float)
    raise ParameterError(f"feedforward must be 'printed' or 'mass', got {kind!r}")
