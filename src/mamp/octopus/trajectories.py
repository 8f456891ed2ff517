"""The five reference trajectories of Sec. 2.2.3, Eq. (2.63)-(2.67), for t in [0, 1] (metres)."""

from __future__ import annotations

import numpy as np

from mamp.repro.errors import ParameterError, require_int_at_least

TWO_PI = 2.0 * np.pi


def line(t: np.ndarray) -> np.ndarray:
    """Eq. (2.63): [3t - 0.5, 3t + 0.5, t + 6]."""
    return np.column_stack([3 * t - 0.5, 3 * t + 0.5, t + 6])


def ellipse(t: np.ndarray) -> np.ndarray:
    """Eq. (2.64): [cos 2 pi t, sin 2 pi t, 4 + sin 2 pi t]."""
    return np.column_stack([np.cos(TWO_PI * t), np.sin(TWO_PI * t), 4 + np.sin(TWO_PI * t)])


def sinusoid(t: np.ndarray) -> np.ndarray:
    """Eq. (2.65): [sin 2 pi t, -1 + 4t, 5 + e^t sin 2 pi t]."""
    return np.column_stack([np.sin(TWO_PI * t), -1 + 4 * t, 5 + np.exp(t) * np.sin(TWO_PI * t)])


def reach(t: np.ndarray) -> np.ndarray:
    """Eq. (2.66): [3 e^t - 5, 0.5 cos 2 pi t, 1 + 6t]."""
    return np.column_stack([3 * np.exp(t) - 5, 0.5 * np.cos(TWO_PI * t), 1 + 6 * t])


def fetch(t: np.ndarray) -> np.ndarray:
    """Eq. (2.67): [3 e^(1-t) - 2, 2 cos 2 pi (1-t), 2 + 6 (1-t)]."""
    s = 1 - t
    return np.column_stack([3 * np.exp(s) - 2, 2 * np.cos(TWO_PI * s), 2 + 6 * s])


#: The tip reference trajectories by name (config `trajectory`): name -> its function of normalized time (Eqs. 2.63-2.67).
REFERENCES = {"line": line, "ellipse": ellipse, "sinusoid": sinusoid, "reach": reach, "fetch": fetch}
EQUATIONS = {"line": "2.63", "ellipse": "2.64", "sinusoid": "2.65", "reach": "2.66", "fetch": "2.67"}


def reference(name: str, t: np.ndarray) -> np.ndarray:
    """The reference ``name`` at parameter values ``t`` in [0, 1], shape (len(t), 3)."""
    if name not in REFERENCES:
        raise ParameterError(f"trajectory must be one of {sorted(REFERENCES)}, got {name!r}")
    return REFERENCES[name](np.atleast_1d(np.asarray(t, float)))


def target_points(name: str, m: int) -> np.ndarray:
    """Eq. (2.57): the m points of P at t = 0, 1/(m-1), ..., 1 (start and end included)."""
    require_int_at_least("n_points m", m, 2)
    return reference(name, np.linspace(0.0, 1.0, m))
