"""The cycle over which Figs 3.4 and 3.6 take their maxima (Sec. 3.1.3).

The text: "the maximum values of ||e(t)||_2 and ||e'(t)||_2 over one complete cycle of
the robot around the reference trajectory after the robot's initial transient behavior
as it approached this trajectory". The text gives no criterion for the end of the
transient; we state one (errata), fixed before any run was looked at under it:

- the run is cut into whole reference cycles ``C_k = [k T, (k+1) T]`` (``T = 2 pi`` s for
  both references, Eq. 3.17-3.18), counted from t = 0;
- ``M_k(s)`` is the maximum of the error norm ``s`` over ``C_k``;
- the transient is over at the first ``k >= 1`` at which, for *both* plotted norms (pose
  and twist), ``M_k >= (1 - f) M_{k-1}``: the per-cycle maximum has stopped decreasing by
  more than the fraction ``f`` per cycle; the window is that cycle ``C_k``.

The same criterion is applied to every run (each controller, each reading) on its own
error norms. A run in which no cycle satisfies it has no window (an error, never a
fallback to some other cycle).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from mamp.repro.errors import ParameterError


def cycle_maxima(t: np.ndarray, signal: np.ndarray, period: float) -> np.ndarray:
    """``M_k``: the maximum of ``signal`` over each whole cycle ``[k T, (k+1) T]`` inside ``t``."""
    t = np.asarray(t, dtype=float)
    signal = np.asarray(signal, dtype=float)
    if t.shape != signal.shape:
        raise ParameterError(f"t and signal must have the same shape, got {t.shape} and {signal.shape}")
    if not period > 0:
        raise ParameterError(f"period must be positive, got {period}")
    slack = 1e-9 * period
    count = int(np.floor((t[-1] - t[0] + slack) / period))
    out = np.empty(count)
    for k in range(count):
        mask = (t >= t[0] + k * period - slack) & (t <= t[0] + (k + 1) * period + slack)
        out[k] = signal[mask].max()
    return out


def settled_cycle(t: np.ndarray, signals: Sequence[np.ndarray], period: float, fraction: float) -> int:
    """The first cycle ``k >= 1`` at which every signal has ``M_k >= (1 - fraction) M_{k-1}``.

    Raises ``ValueError`` when no whole cycle of the run satisfies the criterion.
    """
    if not 0 < fraction < 1:
        raise ParameterError(f"settle fraction must lie in (0, 1), got {fraction}")
    if not signals:
        raise ParameterError("settled_cycle needs at least one signal")
    maxima = np.array([cycle_maxima(t, s, period) for s in signals])   # (signals, cycles)
    for k in range(1, maxima.shape[1]):
        if np.all(maxima[:, k] >= (1 - fraction) * maxima[:, k - 1]):
            return k
    raise ValueError(f"no whole cycle of the run ends the transient (per-cycle maxima {maxima.round(4).tolist()},"
                     f" fraction {fraction})")


def cycle_mask(t: np.ndarray, k: int, period: float) -> np.ndarray:
    """The samples of cycle ``C_k = [t0 + k T, t0 + (k+1) T]``."""
    t = np.asarray(t, dtype=float)
    slack = 1e-9 * period
    return (t >= t[0] + k * period - slack) & (t <= t[0] + (k + 1) * period + slack)
