"""Closed-loop runs of Sec. 3.6: take-off, tracking by Eq. (3.116), UAV failures, and the sweep.

The plant is the double integrator of Eq. (3.114), integrated with DOP853 at tight
tolerances between breakpoints (end of take-off, failures, turn-rate changes of the
target), so that H of Eq. (3.122) can be checked against Eq. (3.123) on the trajectory.
The dissipated energy ``D = int sum_i e_i' Lambda K1 e_i' dt`` is integrated alongside,
so ``H(t) + D(t) = H(t0)`` is checked too. A failed UAV is no longer controlled: it falls
under gravity to the ground, keeping its horizontal velocity until it lands, and drops
out of the others' potential (Sec. 3.6.3).

Altitudes (``altitude_mode``): the UAVs take off together, so they share z and z'; the plane
z_i = z is invariant under Eq. (3.119) (z_i - z_j = 0 makes h_i's z-component vanish,
Eq. 3.118), and the exact solution stays level. ``level`` integrates that solution: per UAV
the x-y position and velocity, plus one common altitude and vertical velocity whose
acceleration is the mean of the law's z-accelerations (Eq. 3.128's centroid row in z).
``free`` integrates every UAV's z (Eq. 3.116 in R^3); there the level formation of four or
more UAVs is a saddle (an out-of-plane mode grows, tests/test_uav_model.py), so rounding that
differs between array positions (SIMD lanes, BLAS kernels: CPU-dependent) tips it out of the
plane. The outputs have the same shape in both modes (positions (T, N, 3)).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.linalg import expm
from scipy.spatial import ConvexHull, QhullError

from mamp.repro.results import SimulationResult
from mamp.uav.model import GroundTarget, control, distance_lower_bound, lyapunov, pair_vectors
from mamp.uav.settings import Failure, SweepSettings, TrackingSettings

EPS = 1e-9


Accel = Callable[[float, np.ndarray, np.ndarray], tuple[np.ndarray, float]]


def pack_state(pos: np.ndarray, vel: np.ndarray, dissipated: float, mode: str) -> np.ndarray:
    """The integrated state of the double integrators of Eq. (3.114) and the dissipated energy D.

    ``free``: ``[x_i (k, 3), x_i' (k, 3), D]``. ``level``: ``[x-y of x_i (k, 2), of x_i' (k, 2), z, z', D]``
    with one common altitude z and vertical velocity z' -- the invariant plane of Eq. (3.119), so
    the UAVs must share them (else ValueError).
    """
    if mode == "free":
        return np.concatenate([pos.ravel(), vel.ravel(), [dissipated]])
    if np.ptp(pos[:, 2]) != 0.0 or np.ptp(vel[:, 2]) != 0.0:
        raise ValueError("altitude_mode level needs every UAV at one altitude and vertical velocity, got "
                         f"z = {pos[:, 2].tolist()}, z' = {vel[:, 2].tolist()}")
    return np.concatenate([pos[:, :2].ravel(), vel[:, :2].ravel(), [pos[0, 2], vel[0, 2], dissipated]])


def unpack_states(y: np.ndarray, k: int, mode: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inverse of :func:`pack_state` on one state (S,) or a series (T, S): positions and velocities
    (..., k, 3) and D (...). In ``level`` every UAV gets the common z and z'."""
    y = np.asarray(y, dtype=float)
    lead = y.shape[:-1]
    if mode == "free":
        return y[..., :3 * k].reshape(*lead, k, 3), y[..., 3 * k:6 * k].reshape(*lead, k, 3), y[..., -1]

    def lift(xy: np.ndarray, z: np.ndarray) -> np.ndarray:
        return np.concatenate([xy.reshape(*lead, k, 2), np.broadcast_to(z[..., None, None], (*lead, k, 1))], axis=-1)

    return lift(y[..., :2 * k], y[..., 4 * k]), lift(y[..., 2 * k:4 * k], y[..., 4 * k + 1]), y[..., 4 * k + 2]


def pack_rate(vel: np.ndarray, acc: np.ndarray, dissipation: float, mode: str) -> np.ndarray:
    """d/dt of :func:`pack_state` from the velocities and accelerations (k, 3) and dD/dt.

    ``level``: the common vertical acceleration is the mean of the UAVs' z-accelerations under
    the full law, which is the z-row of the centroid equation (Eq. 3.128, as sum_i h_i = 0); on
    the plane all of them are equal, and one value leaves rounding no way to split the altitudes.
    """
    if mode == "free":
        return np.concatenate([vel.ravel(), acc.ravel(), [dissipation]])
    return np.concatenate([vel[:, :2].ravel(), acc[:, :2].ravel(), [vel[0, 2], float(np.mean(acc[:, 2])), dissipation]])


def _rhs(accel: Accel, k: int, mode: str) -> Callable[[float, np.ndarray], np.ndarray]:
    """The ODE right-hand side of ``accel`` (t, x, x' -> x'', dD/dt) in the state layout of ``mode``."""

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        pos, vel, _ = unpack_states(y, k, mode)
        acc, dissipation = accel(t, pos, vel)
        return pack_rate(vel, acc, dissipation, mode)

    return rhs


def _takeoff_accel(settings: TrackingSettings) -> Accel:
    """Take-off: a vertical PD to the altitude with K1 and Lambda of Eq. (3.116); x-y held (chosen)."""
    g, h = settings.gains, settings.altitude_m

    def accel(_t: float, pos: np.ndarray, vel: np.ndarray) -> tuple[np.ndarray, float]:
        acc = np.zeros(pos.shape)
        acc[:, 2] = (-g.k1 * ((pos[:, 2] - h) + g.lam * vel[:, 2])) / g.m
        return acc, 0.0

    return accel


def _tracking_accel(settings: TrackingSettings, target: GroundTarget, segment: int) -> Accel:
    """Eq. (3.114) closed by Eq. (3.116) (that is Eq. 3.119), plus dD/dt = sum e' Lambda K1 e'."""
    g = settings.gains
    lift = np.array([0.0, 0.0, settings.altitude_m])

    def accel(t: float, pos: np.ndarray, vel: np.ndarray) -> tuple[np.ndarray, float]:
        p_t, v_t, a_t, _ = target.kinematics(t, segment)
        e, e_dot = pos - (p_t + lift), vel - v_t
        return control(e, e_dot, pos, a_t, g) / g.m, g.lam * g.k1 * float(np.sum(e_dot**2))

    return accel


def _solve(settings: TrackingSettings, target: GroundTarget, k: int, t0: float, t1: float, y: np.ndarray,
           t_eval: np.ndarray):
    """DOP853 on [t0, t1] (no breakpoint inside): take-off before ``takeoff_s``, tracking after."""
    mode = settings.altitude_mode
    tracking = t0 >= settings.takeoff_s - EPS
    accel = _tracking_accel(settings, target, target.segment(t0)) if tracking else _takeoff_accel(settings)
    sol = solve_ivp(_rhs(accel, k, mode), (t0, t1), y, method="DOP853", t_eval=t_eval,
                    rtol=settings.integrator.rtol, atol=settings.integrator.atol)
    if not sol.success:
        raise RuntimeError(f"integration failed on [{t0}, {t1}] s: {sol.message}")
    return sol


def propagate(settings: TrackingSettings, t0: float, t1: float, pos: np.ndarray,
              vel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The flying UAVs at ``pos``, ``vel`` (k, 3) at time t0 carried to t1 by Eq. (3.119) (tracking phase,
    no failure in between; stopping at the target's turn-rate changes), in ``settings.altitude_mode``.

    For what-if runs from a given state, such as a perturbed one (``level`` needs a level state).
    """
    if t0 < settings.takeoff_s - EPS or t1 <= t0:
        raise ValueError(f"propagate needs takeoff_s <= t0 < t1, got t0 = {t0}, t1 = {t1}")
    target = GroundTarget(settings.target)
    k, mode = len(pos), settings.altitude_mode
    y = pack_state(np.asarray(pos, dtype=float), np.asarray(vel, dtype=float), 0.0, mode)
    breaks = sorted({t0, t1, *[b for b in target.breakpoints(t1) if t0 < b < t1]})
    for a, b in zip(breaks[:-1], breaks[1:]):
        y = _solve(settings, target, k, a, b, y, np.array([a, b])).y[:, -1]
    p, v, _ = unpack_states(y, k, mode)
    return p.copy(), v.copy()


def _fall(p0: np.ndarray, v0: np.ndarray, tau: np.ndarray, gravity: float) -> np.ndarray:
    """A failed UAV: ballistic fall to z = 0, then at rest where it landed."""
    z0, vz = p0[2], v0[2]
    landing = (vz + np.sqrt(vz**2 + 2 * gravity * max(z0, 0.0))) / gravity
    s = np.minimum(tau, landing)[:, None]
    out = p0[None, :] + v0[None, :] * s
    out[:, 2] = np.maximum(z0 + vz * s[:, 0] - 0.5 * gravity * s[:, 0] ** 2, 0.0)
    return out


def centroid_closed_form(c0: np.ndarray, c0_dot: np.ndarray, tau: np.ndarray, settings: TrackingSettings) -> np.ndarray:
    """Centroid error from Eq. (3.121) summed over the UAVs (Eq. 3.128 with sum h_i = 0).

    ``m c'' + k1 lam c' + k1 c = 0`` for ``c = mean_i e_i``: a linear ODE, solved exactly.
    """
    g = settings.gains
    a = np.array([[0.0, 1.0], [-g.k1 / g.m, -g.k1 * g.lam / g.m]])
    return np.stack([(expm(a * s) @ np.stack([c0, c0_dot]))[0] for s in tau])


def enclosure_margin(points: np.ndarray, target: np.ndarray) -> float:
    """Signed distance of ``target`` (2,) to the boundary of the convex hull of ``points`` (k, 2); > 0 inside.

    For Sec. 3.6.3's "a fixed formation ... enclosing its position in the x-y plane". A hull
    without interior (fewer than 3 points, or collinear) encloses nothing: the margin is then
    minus the distance from the target to that hull (a segment or a point). Outside a proper
    hull the value is minus the largest violation of an edge line (the sign is what matters).
    """
    points = np.asarray(points, dtype=float)
    target = np.asarray(target, dtype=float)
    if len(points) >= 3:
        try:
            hull = ConvexHull(points)
        except QhullError:
            hull = None
        if hull is not None:
            # hull.equations rows are [unit outward normal, offset]: normal . x + offset <= 0 inside
            return float(-np.max(hull.equations[:, :2] @ target + hull.equations[:, 2]))
    centre = points.mean(axis=0)
    spread = points - centre
    direction = np.linalg.svd(spread)[2][0] if np.any(spread) else np.zeros(2)
    s = spread @ direction
    along = np.clip((target - centre) @ direction, s.min(), s.max())
    return -float(np.linalg.norm(target - (centre + along * direction)))


def _breakpoints(settings: TrackingSettings, target: GroundTarget) -> list[float]:
    points = {0.0, settings.takeoff_s, settings.duration_s, *[f.time_s for f in settings.failures]}
    points |= set(target.breakpoints(settings.duration_s))
    return sorted(points)


def _reconvergence(t: np.ndarray, err: np.ndarray, tol: float) -> float:
    """Time from t[0] until ``err`` stays below ``tol`` to the end of the window; NaN if it never does."""
    above = np.nonzero(err > tol)[0]
    if above.size == 0:
        return 0.0
    last = above[-1]
    return float("nan") if last == len(t) - 1 else float(t[last + 1] - t[0])


def simulate_tracking(settings: TrackingSettings) -> SimulationResult:
    """One scenario of Sec. 3.6.3 (Figs 3.56, 3.57, 3.59, 3.60)."""
    g, n, T = settings.gains, settings.n_uavs, settings.duration_s
    target = GroundTarget(settings.target)
    lift = np.array([0.0, 0.0, settings.altitude_m])
    steps = int(round(T / settings.sample_dt_s))
    grid = np.linspace(0.0, T, steps + 1)
    pos = np.full((grid.size, n, 3), np.nan)
    vel = np.full((grid.size, n, 3), np.nan)
    active = np.ones((grid.size, n), dtype=bool)
    ground = np.array([[x, y, 0.0] for x, y in settings.initial_positions_m])
    alive = list(range(n))
    mode = settings.altitude_mode
    y = pack_state(ground, np.zeros((n, 3)), 0.0, mode)
    fail_at = {f.time_s: f.uav - 1 for f in settings.failures}
    failed: dict[int, tuple[float, np.ndarray, np.ndarray]] = {}
    # per failure-free tracking interval: samples of t, H, D, e, e_dot (for Eq. 3.123 and 3.129)
    intervals: list[dict[str, list]] = []
    breaks = _breakpoints(settings, target)
    nfev = 0
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        k = len(alive)
        tracking = t0 >= settings.takeoff_s - EPS
        inside = np.nonzero((grid > t0 + EPS) & (grid < t1 - EPS))[0]
        t_eval = np.concatenate([[t0], grid[inside], [t1]])
        sol = _solve(settings, target, k, t0, t1, y, t_eval)
        nfev += sol.nfev
        p, v, dissipated = unpack_states(sol.y.T, k, mode)
        on_grid = np.concatenate([[np.isclose(grid, t0).any()], np.ones(inside.size, bool), [np.isclose(grid, t1).any()]])
        where = np.concatenate([[np.argmin(np.abs(grid - t0))], inside, [np.argmin(np.abs(grid - t1))]])
        pos[np.ix_(where[on_grid], alive)] = p[on_grid]
        vel[np.ix_(where[on_grid], alive)] = v[on_grid]
        if tracking:
            if not intervals or intervals[-1]["alive"] != alive:
                intervals.append({"alive": list(alive), "t": [], "H": [], "D": [], "e": [], "e_dot": [], "dist": []})
            current = intervals[-1]
            for j, t in enumerate(sol.t):
                p_t, v_t, _, _ = target.kinematics(t, target.segment(t0))
                e, e_dot = p[j] - (p_t + lift), v[j] - v_t
                current["t"].append(t)
                current["H"].append(lyapunov(e, e_dot, p[j], g))
                current["D"].append(dissipated[j])
                current["e"].append(e)
                current["e_dot"].append(e_dot)
                current["dist"].append(pair_vectors(p[j])[1].min())
        y = sol.y[:, -1]
        if t1 in fail_at:
            uav = fail_at[t1]
            slot = alive.index(uav)
            pk, vk, d = unpack_states(y, k, mode)
            failed[uav] = (t1, pk[slot].copy(), vk[slot].copy())
            alive.pop(slot)
            keep = [s for s in range(k) if s != slot]
            y = pack_state(pk[keep], vk[keep], float(d), mode)
    for uav, (t_f, p_f, v_f) in failed.items():
        after = grid > t_f + EPS
        pos[after, uav] = _fall(p_f, v_f, grid[after] - t_f, settings.gravity_mps2)
        vel[after, uav] = np.nan
        active[grid >= t_f - EPS, uav] = False
        at = np.argmin(np.abs(grid - t_f))
        if abs(grid[at] - t_f) < EPS:
            active[at, uav] = True
    return _result(settings, target, grid, pos, vel, active, intervals, failed, nfev)


def _interval_checks(settings: TrackingSettings, interval: dict) -> dict[str, float]:
    """Eq. (3.123) and (3.129) on one failure-free tracking interval, from the integrated samples."""
    g = settings.gains
    t = np.array(interval["t"])
    h = np.array(interval["H"])
    d = np.array(interval["D"]) - interval["D"][0]
    e, e_dot = np.array(interval["e"]), np.array(interval["e_dot"])
    h0 = h[0]
    increase = float(max(np.max(np.diff(h)), 0.0)) / h0
    balance = float(np.max(np.abs(h + d - h0))) / h0
    c, c_dot = e.mean(axis=1), e_dot.mean(axis=1)
    predicted = centroid_closed_form(c[0], c_dot[0], t - t[0], settings)
    # Eq. (3.122) as printed (kinetic term without m): differs from H when m != 1
    printed = h - 0.5 * (g.m - 1.0) * np.sum(e_dot**2, axis=(1, 2))
    # a lone UAV has no pair: no distance and no bound (Fig. 3.61 flies one UAV)
    bound = distance_lower_bound(h0, len(interval["alive"]), g) if len(interval["alive"]) > 1 else float("nan")
    return {
        "t0": float(t[0]), "t1": float(t[-1]), "H0": float(h0), "increase_rel": increase, "balance_rel": balance,
        "printed_increase_rel": float(max(np.max(np.diff(printed)), 0.0)) / printed[0],
        "centroid_dev": float(np.max(np.linalg.norm(c - predicted, axis=1))),
        "bound": bound, "min_dist": float(np.min(interval["dist"])),
        "H": h, "centroid_err": np.linalg.norm(c, axis=1), "centroid_pred": np.linalg.norm(predicted, axis=1), "t": t,
    }


def _defined(value: float) -> float | None:
    """A distance metric, or None where it is undefined (no pair of UAVs: the value is inf or NaN)."""
    value = float(value)
    return value if np.isfinite(value) else None


def _result(settings: TrackingSettings, target: GroundTarget, grid: np.ndarray, pos: np.ndarray, vel: np.ndarray,
            active: np.ndarray, intervals: list[dict], failed: dict, nfev: int) -> SimulationResult:
    g, n = settings.gains, settings.n_uavs
    lift = np.array([0.0, 0.0, settings.altitude_m])
    kin = [target.kinematics(t) for t in grid]
    tpos = np.array([k[0] for k in kin])
    tvel = np.array([k[1] for k in kin])
    theta = np.array([k[3] for k in kin])
    flying = np.where(active[:, :, None], pos, np.nan)
    centroid = np.nanmean(flying, axis=1)
    centroid_err = np.linalg.norm(centroid - (tpos + lift), axis=1)
    centroid_err_xy = np.linalg.norm(centroid[:, :2] - tpos[:, :2], axis=1)
    vel_err = np.linalg.norm(vel - tvel[:, None, :], axis=2)
    vel_err = np.where(active, vel_err, np.nan)
    all_dist = np.stack([pair_vectors(p)[1] for p in pos])
    both = active[:, :, None] & active[:, None, :]
    active_dist = np.where(both, all_dist, np.inf)
    tracking = grid >= settings.takeoff_s - EPS
    checks = [_interval_checks(settings, iv) for iv in intervals]
    final = grid >= settings.duration_s - settings.settle_window_s - EPS
    alive = np.nonzero(active[-1])[0]
    sub = all_dist[final][:, alive][:, :, alive]
    off = ~np.eye(alive.size, dtype=bool)
    drift = np.abs(sub[:, off] - sub[-1][off][None, :]) if alive.size > 1 else np.full(1, np.nan)
    failure_times = np.array([f.time_s for f in settings.failures])
    ends = list(failure_times[1:]) + [settings.duration_s]
    reconv, reconv_pred = [], []
    for t_f, t_end, chk in zip(failure_times, ends, checks[1:]):
        window = (grid >= t_f - EPS) & (grid <= t_end + EPS)
        reconv.append(_reconvergence(grid[window], centroid_err[window], settings.reconvergence_tolerance_m))
        reconv_pred.append(_reconvergence(chk["t"], chk["centroid_pred"], settings.reconvergence_tolerance_m))
    first = checks[0]
    first_end = (failure_times[0] if failure_times.size else settings.duration_s) + EPS
    initial_convergence = _reconvergence(grid[tracking & (grid <= first_end)],
                                         centroid_err[tracking & (grid <= first_end)],
                                         settings.reconvergence_tolerance_m)
    converged = grid >= settings.takeoff_s + initial_convergence - EPS
    margins = np.array([enclosure_margin(pos[k, active[k], :2], tpos[k, :2]) for k in np.nonzero(converged)[0]])
    paired = [c for c in checks if np.isfinite(c["bound"])]
    metrics = {
        "n_uavs": n, "n_failures": len(settings.failures), "n_flying_at_end": int(active[-1].sum()),
        "law": settings.law, "m": g.m, "k1": g.k1, "lam": g.lam, "k2": g.k2, "a": g.a,
        "duration_s": settings.duration_s, "takeoff_s": settings.takeoff_s, "altitude_m": settings.altitude_m,
        "velocity_error_final_mps": float(np.nanmax(vel_err[final])),
        "velocity_error_at_takeoff_end_mps": float(np.nanmax(vel_err[np.argmax(tracking)])),
        "distance_drift_final_m": _defined(np.max(drift)),
        "centroid_error_final_m": float(np.max(centroid_err[final])),
        "centroid_error_xy_final_m": float(np.max(centroid_err_xy[final])),
        "min_distance_m": _defined(np.min(all_dist)),
        "min_distance_active_m": _defined(np.min(active_dist)),
        "min_distance_time_s": float(grid[int(np.argmin(np.min(all_dist, axis=(1, 2))))]) if n > 1 else None,
        "formation_min_distance_final_m": _defined(np.min(active_dist[-1])),
        "min_distance_tracking_m": _defined(min(c["min_dist"] for c in checks)),
        "min_distance_after_first_failure_m": _defined(min(c["min_dist"] for c in checks[1:])) if checks[1:] else None,
        "distance_bound_m": float(min(c["bound"] for c in paired)) if paired else None,
        "distance_bound_holds": bool(all(c["min_dist"] >= c["bound"] for c in paired)) if paired else None,
        "H_max_increase_rel": float(max(c["increase_rel"] for c in checks)),
        "H_balance_max_rel": float(max(c["balance_rel"] for c in checks)),
        "H_printed_max_increase_rel": float(max(c["printed_increase_rel"] for c in checks)),
        "H_at_takeoff_end": first["H0"],
        "centroid_closed_form_max_dev_m": float(max(c["centroid_dev"] for c in checks)),
        "initial_convergence_time_s": initial_convergence,
        "target_enclosure_margin_m": float(margins.min()) if margins.size else float("nan"),
        "reconvergence_tolerance_m": settings.reconvergence_tolerance_m,
        "function_evaluations": nfev,
    }
    if reconv:
        metrics["reconvergence_time_s"] = reconv[0]
        metrics["reconvergence_time_predicted_s"] = reconv_pred[0]
        metrics["reconvergence_time_max_s"] = float(np.max(reconv)) if not np.isnan(reconv).any() else float("nan")
        metrics["all_reconverged"] = bool(not np.isnan(reconv).any())
    h_series = np.full(grid.size, np.nan)
    for c in checks:
        sel = (grid >= c["t0"] - EPS) & (grid <= c["t1"] + EPS)
        h_series[sel] = np.interp(grid[sel], c["t"], c["H"])
    arrays = {
        "t": grid, "pos": pos, "vel": vel, "active": active, "target_pos": tpos, "target_vel": tvel,
        "target_theta": theta, "centroid": centroid, "centroid_error": centroid_err,
        "centroid_error_xy": centroid_err_xy, "velocity_error": vel_err, "H": h_series,
        "failure_times": failure_times, "failure_uavs": np.array([f.uav for f in settings.failures], dtype=int),
        "failure_positions": np.array([failed[f.uav - 1][1] for f in settings.failures]).reshape(-1, 3),
        "reconvergence_times": np.array(reconv), "distance_bounds": np.array([c["bound"] for c in checks]),
        "interval_starts": np.array([c["t0"] for c in checks]),
    }
    return SimulationResult(arrays, metrics, trajectory_table(grid, pos, tpos, theta))


def trajectory_table(grid: np.ndarray, pos: np.ndarray, tpos: np.ndarray, theta: np.ndarray) -> pd.DataFrame:
    """Tidy ``t, agent, x, y, z, theta``: ``uav_1..`` (theta NaN) and ``target`` (its heading)."""
    frames = []
    for i in range(pos.shape[1]):
        frames.append(pd.DataFrame({"t": grid, "agent": f"uav_{i + 1}", "x": pos[:, i, 0], "y": pos[:, i, 1],
                                    "z": pos[:, i, 2], "theta": np.nan}))
    frames.append(pd.DataFrame({"t": grid, "agent": "target", "x": tpos[:, 0], "y": tpos[:, 1], "z": 0.0,
                                "theta": theta}))
    return pd.concat(frames, ignore_index=True)


def sweep_start_positions(rng: np.random.Generator, n: int, settings: SweepSettings) -> np.ndarray:
    """Ground positions uniform in the box, at least ``min_start_distance_m`` apart (rejection)."""
    points: list[np.ndarray] = []
    while len(points) < n:
        candidate = rng.uniform(-settings.start_box_m, settings.start_box_m, 2)
        if all(np.linalg.norm(candidate - p) >= settings.min_start_distance_m for p in points):
            points.append(candidate)
    return np.array(points)


def sweep_failures(rng: np.random.Generator, n: int, count: int, settings: SweepSettings) -> tuple[Failure, ...]:
    """``count`` distinct UAVs failing at sorted uniform times at least ``min_failure_gap_s`` apart."""
    low, high = settings.failure_window_s
    while True:
        times = np.sort(rng.uniform(low, high, count))
        if count == 1 or np.min(np.diff(times)) >= settings.min_failure_gap_s:
            break
    uavs = rng.choice(n, size=count, replace=False) + 1
    return tuple(Failure(int(u), float(t)) for u, t in zip(uavs, times))


def simulate_failure_sweep(settings: SweepSettings) -> SimulationResult:
    """Beyond the dissertation: 1 to N-2 failures at random times; reconvergence and minimum distance."""
    rows = []
    for n in settings.n_uavs:
        for count in range(1, n - 1):
            for seed in settings.seeds:
                rng = np.random.default_rng([seed, n, count])
                start = sweep_start_positions(rng, n, settings)
                failures = sweep_failures(rng, n, count, settings)
                run = simulate_tracking(dataclasses.replace(
                    settings.base, initial_positions_m=tuple(map(tuple, start)), failures=failures))
                m = run.metrics
                rows.append({
                    "n_uavs": n, "failures": count, "seed": seed,
                    "failure_times_s": " ".join(f"{f.time_s:.1f}" for f in failures),
                    "reconvergence_max_s": m["reconvergence_time_max_s"],
                    "min_distance_m": m["min_distance_m"],
                    "min_distance_tracking_m": m["min_distance_tracking_m"],
                    "min_distance_after_first_failure_m": m["min_distance_after_first_failure_m"],
                    "distance_bound_m": m["distance_bound_m"],
                    "H_max_increase_rel": m["H_max_increase_rel"],
                    "velocity_error_final_mps": m["velocity_error_final_mps"],
                    "centroid_error_final_m": m["centroid_error_final_m"],
                })
    table = pd.DataFrame(rows)
    arrays = {col: table[col].to_numpy() for col in table.columns if col != "failure_times_s"}
    arrays["failure_times_s"] = table["failure_times_s"].to_numpy().astype(str)
    reconv = table["reconvergence_max_s"].to_numpy(dtype=float)
    metrics = {
        "runs": len(table),
        "all_reconverged": bool(np.all(np.isfinite(reconv))),
        "reconvergence_max_s": float(np.nanmax(reconv)),
        "reconvergence_median_s": float(np.nanmedian(reconv)),
        "min_distance_m": float(table["min_distance_m"].min()),
        "min_distance_tracking_m": float(table["min_distance_tracking_m"].min()),
        "min_distance_after_failures_m": float(table["min_distance_after_first_failure_m"].min()),
        "distance_bound_holds": bool(np.all(table["min_distance_tracking_m"] >= table["distance_bound_m"])),
        "H_max_increase_rel": float(table["H_max_increase_rel"].max()),
        "velocity_error_final_mps": float(table["velocity_error_final_mps"].max()),
        "centroid_error_final_m": float(table["centroid_error_final_m"].max()),
        "failures_max": int(table["failures"].max()),
    }
    return SimulationResult(arrays, metrics)
