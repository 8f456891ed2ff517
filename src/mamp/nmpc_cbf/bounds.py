"""What the continuous CBC allows, from the design alone (no solver): a lower bound on the tracking error.

Along any motion that satisfies the continuous CBC ``dh/dt >= -beta h`` (Eq. 3.84 with gamma(h) = beta h),
Gronwall's inequality gives ``h(t) >= h(0) exp(-beta t)`` for every barrier of Eq. (3.87) and (3.89). A robot i
and an obstacle j then stay at least ``rho_ij(t) = sqrt(R_ij^2 + h_ij(0) exp(-beta t))`` apart (R_ij = r_i +
r_obs,j), so robot i's position error from its desired position is at least ``rho_ij(t) - |p_d,i(t) - z_j|``;
two robots stay ``sigma_ik(t) = sqrt((r_i + r_k)^2 + h_ik(0) exp(-beta t))`` apart, so the larger of their two
errors is at least ``(sigma_ik(t) - |p_d,i(t) - p_d,k(t)|) / 2``. With beta = 0.1-0.2 1/s a barrier can shrink by
at most a factor exp(-beta T) over a run of T seconds: desired positions that come closer to an obstacle or to
each other than that cannot be tracked. (The NMPC imposes the CBC at the samples; between samples the bound holds
to first order in Ts.)
"""

from __future__ import annotations

import numpy as np

from mamp.nmpc_cbf.settings import TrackSettings


def tracking_error_lower_bound(s: TrackSettings, beta: float, t: np.ndarray) -> np.ndarray:
    """The largest robot's position error is at least this at times t (T,), under the continuous CBC at beta."""
    t = np.asarray(t, dtype=float)
    xd, _ = s.desired(t)
    p0, pd = s.starts[:, :2], xd[..., :2]
    r = s.robot_radius_m
    decay = np.exp(-beta * t)
    bound = np.zeros_like(t)
    m = s.n_robots
    for i in range(m):
        for k in range(i + 1, m):
            reach = 2 * r
            h0 = float(np.sum((p0[i] - p0[k]) ** 2) - reach ** 2)
            sigma = np.sqrt(reach ** 2 + h0 * decay)
            bound = np.maximum(bound, (sigma - np.linalg.norm(pd[:, i] - pd[:, k], axis=1)) / 2)
        for x, y, r_obs in s.obstacles:
            reach = r + r_obs
            z = np.array([x, y])
            h0 = float(np.sum((p0[i] - z) ** 2) - reach ** 2)
            rho = np.sqrt(reach ** 2 + h0 * decay)
            bound = np.maximum(bound, rho - np.linalg.norm(pd[:, i] - z, axis=1))
    return bound


def window_bound(s: TrackSettings, beta: float, samples: int = 201) -> float:
    """The bound's largest value over the last settle_window_s of the run (a lower bound of the returns metric)."""
    t = np.linspace(s.duration_s - s.settle_window_s, s.duration_s, samples)
    return float(tracking_error_lower_bound(s, beta, t).max())
