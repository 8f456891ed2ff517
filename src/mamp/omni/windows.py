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

The on-trajectory window (issue 26), stated and coded before any run was looked at under it: the
text's transient is the robot's approach ("after the robot's initial transient behavior as it
approached this trajectory"), so the window is the first whole cycle after the robot is on the
trajectory, and "on the trajectory" has a threshold taken from the text, not from a run:

- the approach is the response of the noise- and disturbance-free closed loop to the initial offset,
  ``E_0(t) = exp(A_cl t) E(0)`` with ``E(0) = X(0) - X_r(0)`` and the run's own ``A_cl = A - B_p G``
  (Eq. 3.5, 3.9-3.12, 3.14-3.15: its gain and mass; the reference and the inputs of Eq. 3.19 do not
  enter, so the window cannot depend on the noisy run it is applied to);
- the robot is on the trajectory from the time ``t_on`` after which the pose part of ``E_0(t)`` stays at
  or below ``sqrt(0.15^2 + 0.1^2) = 0.180 m``, the largest the pose noise of Eq. 3.19 can be
  (:func:`mamp.omni.model.pose_noise_bound`): from then on what is left of the approach is smaller
  than what the robot's pose sensors cannot resolve; "stays" because an oscillating approach can dip
  under the threshold before it is over;
- the window is the first whole reference cycle ``C_k = [k T, (k+1) T]`` with ``k T >= t_on``, the same
  cycle for the pose and the twist norm and for the true and the measured errors of one run.

A run whose approach is not below the threshold by the end, or leaves no whole cycle after ``t_on``,
has no window (an error, never a fallback). When this was written the settled windows of the
primary runs (cycle 6 classical, cycle 2 Eq. 3.20 on the circle) and the audit's per-cycle facts
(cycle 3 of the classical circle has 0.619 m) were known; this criterion's windows were not.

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
from scipy.linalg import expm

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


def offset_response(a_cl: np.ndarray, offset: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``E_0(t) = exp(A_cl t) E(0)`` on the uniform grid ``t`` (rows), exact up to rounding.

    The approach of the robot to its reference without noise and disturbance (Eq. 3.12 and 3.15
    with ``w = 0``); ``t`` must start at 0 and be uniformly spaced.
    """
    a_cl = np.asarray(a_cl, dtype=float)
    offset = np.asarray(offset, dtype=float)
    t = np.asarray(t, dtype=float)
    if a_cl.ndim != 2 or a_cl.shape[0] != a_cl.shape[1] or offset.shape != (a_cl.shape[0],):
        raise ParameterError(f"a_cl must be square and offset match it, got {a_cl.shape} and {offset.shape}")
    if t.ndim != 1 or t.size < 2 or t[0] != 0.0:
        raise ParameterError("t must be a grid of at least two samples starting at 0")
    steps = np.diff(t)
    if not np.allclose(steps, steps[0], rtol=1e-9, atol=0.0) or not steps[0] > 0:
        raise ParameterError("t must be uniformly spaced and increasing")
    phi = expm(a_cl * steps[0])
    out = np.empty((t.size, offset.size))
    out[0] = offset
    for k in range(t.size - 1):
        out[k + 1] = phi @ out[k]
    return out


def on_trajectory_time(t: np.ndarray, distance: np.ndarray, threshold: float) -> float:
    """``t_on``: the first sample after which ``distance`` stays ``<= threshold`` (0 if it always is).

    Raises ``ValueError`` when the last sample is still above the threshold (the robot is never on
    the trajectory within the run).
    """
    t = np.asarray(t, dtype=float)
    distance = np.asarray(distance, dtype=float)
    if t.shape != distance.shape or t.ndim != 1 or t.size == 0:
        raise ParameterError(f"t and distance must be 1-d of the same shape, got {t.shape} and {distance.shape}")
    if not threshold > 0:
        raise ParameterError(f"on-trajectory threshold must be positive, got {threshold}")
    if not np.all(np.isfinite(distance)):
        raise ParameterError("distance must be finite")
    above = np.flatnonzero(distance > threshold)
    if above.size == 0:
        return float(t[0])
    if above[-1] == t.size - 1:
        raise ValueError(f"the approach is still above {threshold:.3g} at the end of the run ({t[-1]:.3g} s):"
                         " the robot is never on the trajectory")
    return float(t[above[-1] + 1])


def first_cycle_from(t: np.ndarray, start_s: float, period: float) -> int:
    """The first whole cycle ``C_k = [t0 + k T, t0 + (k+1) T]`` of the run that starts at or after ``start_s``.

    Raises ``ValueError`` when no whole cycle of the run starts there.
    """
    t = np.asarray(t, dtype=float)
    if not period > 0:
        raise ParameterError(f"period must be positive, got {period}")
    slack = 1e-9 * period
    k = max(0, int(np.ceil((start_s - t[0] - slack) / period)))
    if t[0] + (k + 1) * period > t[-1] + slack:
        raise ValueError(f"no whole cycle of the run (to {t[-1]:.3g} s) starts at or after {start_s:.3g} s")
    return k


def on_trajectory_cycle(t: np.ndarray, a_cl: np.ndarray, offset: np.ndarray, threshold: float,
                        period: float) -> int:
    """The on-trajectory window: the first whole cycle after the approach ``exp(A_cl t) E(0)`` has a pose
    part (its first three entries) at or below ``threshold`` for good (module docstring, issue 26)."""
    approach = offset_response(a_cl, offset, t)
    t_on = on_trajectory_time(t, np.linalg.norm(approach[:, :3], axis=1), threshold)
    return first_cycle_from(t, t_on, period)
