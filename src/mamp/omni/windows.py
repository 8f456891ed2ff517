"""The cycle over which Figs 3.4 and 3.6 take their maxima (Sec. 3.1.3).

The text: "the maximum values of ||e(t)||_2 and ||e'(t)||_2 over one complete cycle of
the robot around the reference trajectory after the robot's initial transient behavior
as it approached this trajectory". The text gives no criterion for the end of the
transient; we state one (errata), fixed before any run was looked at under it:

- the run is cut into whole reference cycles ``C_k = [k T, (k+1) T]`` (``T = 2 pi`` s for
  both references, Eq. 3.17-3.18), counted from t = 0;
- ``M_k(s)`` is the maximum of the error norm ``s`` over ``C_k``;
- the transient of a norm ``s`` is over at its first cycle ``k_s >= 1`` with
  ``M_k(s) >= (1 - f) M_{k-1}(s)``: its per-cycle maximum has stopped decreasing by more
  than the fraction ``f`` per cycle;
- the window is the cycle ``C_k`` with ``k = max(k_pose, k_twist)``: the first whole cycle
  in which both plotted norms are past their transient.

The same criterion is applied to every run (each controller, each reading) on its own
error norms. A run in which a norm never stops decreasing has no window (an error, never
a fallback to some other cycle).

A first version (commit 93c228e) required both norms to pass the test at the *same* k. The
steady state is not cycle-periodic (the disturbance of Eq. 3.19 has periods 2T and 4T),
so after both transients the per-cycle maxima still move by more than 5 % from one cycle to
the next, and that version left the classical circle run without a window (pose past its
transient at k = 5, twist at k = 6, pose maximum 15 % lower in cycle 6 than in 5). Each
norm's transient ends once; later steady-state movement is not transient (errata).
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


def end_of_transient(maxima: np.ndarray, fraction: float) -> int:
    """The first ``k >= 1`` with ``maxima[k] >= (1 - fraction) maxima[k-1]``; ValueError if none."""
    if not 0 < fraction < 1:
        raise ParameterError(f"settle fraction must lie in (0, 1), got {fraction}")
    for k in range(1, len(maxima)):
        if maxima[k] >= (1 - fraction) * maxima[k - 1]:
            return k
    raise ValueError(f"the per-cycle maxima {np.round(maxima, 4).tolist()} never stop decreasing by more than"
                     f" {fraction:.0%} per cycle: no whole cycle of the run ends the transient")


def settled_cycle(t: np.ndarray, signals: Sequence[np.ndarray], period: float, fraction: float) -> int:
    """``max_s k_s``: the first whole cycle in which every signal is past its own transient.

    Raises ``ValueError`` when some signal's per-cycle maxima never stop decreasing.
    """
    if not 0 < fraction < 1:
        raise ParameterError(f"settle fraction must lie in (0, 1), got {fraction}")
    if not signals:
        raise ParameterError("settled_cycle needs at least one signal")
    return max(end_of_transient(cycle_maxima(t, s, period), fraction) for s in signals)


def cycle_mask(t: np.ndarray, k: int, period: float) -> np.ndarray:
    """The samples of cycle ``C_k = [t0 + k T, t0 + (k+1) T]``."""
    t = np.asarray(t, dtype=float)
    slack = 1e-9 * period
    return (t >= t[0] + k * period - slack) & (t <= t[0] + (k + 1) * period + slack)
