"""The world of Sec. 3.5's scenarios: robots, circles, LiDAR scans; NMPC-LBF and its baseline in the loop.

The world holds the truth (obstacles at constant velocity, every robot's plant state) and gives
each robot only its own scan and its own pose (:class:`~mamp.nmpc_lbf.controller.LbfController`).
After the run, everything is judged against the truth: clearance recomputed between samples,
the learned barrier's error on held-out points (Proposition 1's sigma_h), the CBC along the applied
inputs and along the plans, and condition (3.107). No file I/O.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from mamp.nmpc.learned import field_gradient, label_field, mlp_numpy
from mamp.nmpc_lbf.controller import (
    LbfController,
    TrueBarrierController,
    controller_settings,
    learned_nlp,
    true_barrier_nlp,
)
from mamp.nmpc_lbf.settings import LbfSettings
from mamp.repro.results import SimulationResult
from mamp.robots.lidar import scan as lidar_scan
from mamp.robots.unicycle import offset_rhs, offset_stepper

CBC_TOLERANCE = 1e-6      # IPOPT's constraint tolerance scale: a CBC value above -1e-6 holds


# --------------------------------------------------------------------------- the world's truth

def obstacle_centres(obstacles: np.ndarray, t: float) -> np.ndarray:
    """Centres (n, 2) at time t: ``z_j(t) = z_j + t zdot_j`` (constant velocity, as Eq. 3.85)."""
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 5)
    return obstacles[:, :2] + t * obstacles[:, 3:5]


def circles_seen_by(i: int, obstacles: np.ndarray, t: float, positions: np.ndarray,
                    robot_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Every circle robot i's LiDAR can hit at time t: the obstacles and the other robots' discs."""
    others = np.delete(np.asarray(positions, dtype=float)[:, :2], i, axis=0)
    centres = np.vstack([obstacle_centres(obstacles, t), others])
    radii = np.concatenate([np.asarray(obstacles, dtype=float).reshape(-1, 5)[:, 2], np.full(len(others), robot_radius)])
    return centres, radii


def clearances(positions: np.ndarray, obstacles: np.ndarray, t: float, robot_radius: float) -> tuple[float, float]:
    """Smallest robot-obstacle and robot-robot clearance [m] (surface to surface) at one instant."""
    p = np.asarray(positions, dtype=float)[:, :2]
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 5)
    obs = float("inf")
    if len(obstacles):
        d = np.linalg.norm(p[:, None, :] - obstacle_centres(obstacles, t)[None], axis=-1)
        obs = float((d - obstacles[None, :, 2] - robot_radius).min())
    rr = float("inf")
    if len(p) > 1:
        i, j = np.triu_indices(len(p), 1)
        rr = float((np.linalg.norm(p[i] - p[j], axis=1) - 2 * robot_radius).min())
    return obs, rr


def clearance_between_samples(states: np.ndarray, inputs: np.ndarray, obstacles: np.ndarray, ts: float,
                              robot_radius: float, stepper, substeps: int) -> tuple[np.ndarray, np.ndarray]:
    """Per step k, the smallest clearances over [t_k, t_k+1], each step re-integrated in ``substeps`` pieces.

    ``states`` (K+1, m, 3), ``inputs`` (K, m, 2) (a stopped robot holds zero input). Returns (K,) robot-obstacle
    and (K,) robot-robot minima.
    """
    K = inputs.shape[0]
    obs, rr = np.full(K, np.inf), np.full(K, np.inf)
    for k in range(K):
        x = states[k].copy()
        best_o, best_r = clearances(x, obstacles, k * ts, robot_radius)
        for j in range(1, substeps + 1):
            x = stepper(x, inputs[k], ts / substeps)
            o, r = clearances(x, obstacles, k * ts + j * ts / substeps, robot_radius)
            best_o, best_r = min(best_o, o), min(best_r, r)
        obs[k], rr[k] = best_o, best_r
    return obs, rr


# --------------------------------------------------------------------------- the learned barrier against the truth

@dataclass
class BarrierCheck:
    """Per step: held-out errors (Proposition 1) and the CBC / condition (3.107) along the plan."""

    sigma_h: float
    rmse_h: float
    grad_error_median: float
    cbc_applied: float                 # grad h_hat . f + beta h_hat at X(0) with the applied input
    cbc_between: float = float("nan")  # ... its smallest value along the plant over [t_k, t_k+1), the input held
    points: int = 0                    # predicted points k >= 1 checked
    cond_107: int = 0                  # ... where (3.107) holds
    cond_107_not_112: int = 0          # ... where (3.107) holds and (3.112) does not
    learned_ok_true_fails: int = 0     # ... where (3.107) and the learned CBC hold and the true CBC (3.98) fails
    true_cbc_fails: int = 0            # ... where the learned CBC holds and the true one fails
    ratio_107_median: float = float("nan")   # ||e_grad|| ||f|| / sigma_h over the points, median


def learned_cbc_between_samples(s: LbfSettings, weights: np.ndarray, pose: np.ndarray, u: np.ndarray,
                                stepper) -> float:
    """The learned CBC (Eq. 3.105) of one step along the plant between samples: ``grad h_hat . f + beta h_hat`` at
    t_k + j Ts / S, j = 0..S-1 (S = ``s.substeps``), the step's network and input held (the NLP imposes it at j = 0
    only)."""
    poses, x = [pose], pose[None].copy()
    for _ in range(1, s.substeps):
        x = stepper(x, u[None], s.ts_s / s.substeps)
        poses.append(x[0])
    poses = np.stack(poses)
    h, g = mlp_numpy(s.layout, weights, poses[:, :2])
    f = offset_rhs(poses, np.broadcast_to(u, (len(poses), 2)), s.offset_m)[:, :2]
    return float(np.min(np.sum(g * f, axis=1) + s.beta * h))


def check_barrier(s: LbfSettings, weights: np.ndarray, pose: np.ndarray, centres: np.ndarray, radii: np.ndarray,
                  plan_states: np.ndarray, plan_inputs: np.ndarray, u: np.ndarray,
                  rng: np.random.Generator, stepper=None) -> BarrierCheck:
    """The learned barrier of one step against the noise-free label field of the same scan origin."""
    layout, delta, d_max = s.layout, s.delta_m, s.lidar_range_m

    def truth(points: np.ndarray) -> np.ndarray:
        return label_field(points, pose, centres, radii, d_max, delta, s.label)

    angle = rng.uniform(0, 2 * np.pi, s.heldout_points)
    rho = rng.uniform(0, d_max, s.heldout_points)
    points = pose[:2] + rho[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    h_hat, g_hat = mlp_numpy(layout, weights, points)
    e_h = truth(points) - h_hat                                      # Eq. (3.106)
    e_g = field_gradient(truth, points) - g_hat
    sigma = float(np.abs(e_h).max())
    h0, g0 = mlp_numpy(layout, weights, pose[None, :2])
    f0 = offset_rhs(pose, u, s.offset_m)[:2]
    check = BarrierCheck(sigma, float(np.sqrt(np.mean(e_h ** 2))), float(np.median(np.linalg.norm(e_g, axis=1))),
                         float(g0[0] @ f0 + s.beta * h0[0]))
    if stepper is not None:
        check.cbc_between = learned_cbc_between_samples(s, weights, pose, u, stepper)
    steps = s.horizon if s.cbc_steps is None else min(s.cbc_steps, s.horizon)
    if steps < 2:
        return check
    xs, us = plan_states[1:steps], plan_inputs[1:steps]             # k >= 1: the truth is defined away from X(0)
    p = xs[:, :2]
    f = offset_rhs(xs, us, s.offset_m)[:, :2]
    hh, gh = mlp_numpy(layout, weights, p)
    ht, gt = truth(p), field_gradient(truth, p)
    eh, eg = ht - hh, gt - gh
    ratio = np.linalg.norm(eg, axis=1) * np.linalg.norm(f, axis=1) / sigma
    cond = s.beta <= ratio                                            # Eq. (3.107)
    ineq = np.sum(eg * f, axis=1) + s.beta * eh >= 0                  # Eq. (3.112)
    learned_ok = np.sum(gh * f, axis=1) + s.beta * hh >= -CBC_TOLERANCE
    true_ok = np.sum(gt * f, axis=1) + s.beta * ht >= -CBC_TOLERANCE  # Eq. (3.98) with the true h
    check.points = len(p)
    check.cond_107 = int(cond.sum())
    check.cond_107_not_112 = int((cond & ~ineq).sum())
    check.learned_ok_true_fails = int((cond & learned_ok & ~true_ok).sum())
    check.true_cbc_fails = int((learned_ok & ~true_ok).sum())
    check.ratio_107_median = float(np.median(ratio))
    return check


# --------------------------------------------------------------------------- the runs

@dataclass
class RunLog:
    """One closed loop of m robots: plant states, inputs and per-robot step records (NaN where stopped)."""

    t: np.ndarray
    states: np.ndarray                 # (K+1, m, 3)
    inputs: np.ndarray                 # (K, m, 2)
    active: np.ndarray                 # (K, m) the robot solved at step k (not yet at its goal)
    reached_at: np.ndarray             # (m,) time the stop test held (NaN: never)
    success: np.ndarray                # (K, m)
    fallback: np.ndarray
    iterations: np.ndarray
    sense_time_s: np.ndarray           # LiDAR ray casting + Algorithm 7 sampling (learned run)
    train_time_s: np.ndarray
    solve_time_s: np.ndarray
    extra: dict = field(default_factory=dict)


def mark_arrivals(states: np.ndarray, goals: np.ndarray, tolerance: float, t: float, done: np.ndarray,
                  reached_at: np.ndarray) -> None:
    """Algorithm 6's while test per robot: a robot not yet done whose position is within ``tolerance`` of its
    goal is done from time ``t`` on (``done`` and ``reached_at`` are updated in place)."""
    newly = ~done & (np.linalg.norm(states[:, :2] - goals[:, :2], axis=1) < tolerance)
    reached_at[newly] = t
    done |= newly


def _empty(K: int, m: int, fill=np.nan, dtype=float) -> np.ndarray:
    return np.full((K, m), fill, dtype=dtype)


def run_learned(s: LbfSettings) -> tuple[RunLog, dict]:
    """NMPC-LBF on every robot: each step, robot i gets its scan and its pose and returns its input."""
    c = controller_settings(s)
    m, K, obstacles = s.n_robots, s.max_steps, s.obstacle_array
    nlp = learned_nlp(c)                                     # built once; every robot owns a warm start on it
    robots = [LbfController(c, np.array(s.goals[i]), seed=s.seed + 1000 * i, nlp=nlp) for i in range(m)]
    noise = [np.random.default_rng([s.seed, 1, i]) for i in range(m)]
    heldout = [np.random.default_rng([s.seed, 2, i]) for i in range(m)]
    step = offset_stepper(s.offset_m, s.plant)
    x = np.array(s.starts, dtype=float)
    goals = np.array(s.goals)
    done = np.zeros(m, dtype=bool)
    reached_at = np.full(m, np.nan)
    states, inputs = [x.copy()], []
    active, success, fallback = _empty(K, m, False, bool), _empty(K, m, True, bool), _empty(K, m, False, bool)
    iterations, sense, train, solve = _empty(K, m), _empty(K, m), _empty(K, m), _empty(K, m)
    loss, n_samples, sigma, rmse, grad_err, cbc_applied, cbc_between = (_empty(K, m) for _ in range(7))
    ranges = np.full((K, m, s.lidar_rays), np.nan)
    plans = np.full((K, m, s.horizon + 1, 3), np.nan)
    n_w = s.layout.n_weights
    snap_steps = list(range(0, K, s.snapshot_every))
    snapshots = np.full((len(snap_steps), m, n_w), np.nan)
    totals = {"points": 0, "cond_107": 0, "cond_107_not_112": 0, "learned_ok_true_fails": 0, "true_cbc_fails": 0}
    ratio_107 = _empty(K, m)
    k_end = 0
    for k in range(K):
        t = k * s.ts_s
        mark_arrivals(x, goals, s.goal_tolerance_m, t, done, reached_at)   # Algorithm 6's while test
        if done.all():
            break
        u = np.zeros((m, 2))
        for i in np.flatnonzero(~done):
            t0 = time.perf_counter()
            centres, radii = circles_seen_by(i, obstacles, t, x, s.robot_radius_m)
            scan = lidar_scan(x[i], s.lidar, centres, radii, noise[i])
            cast = time.perf_counter() - t0
            rec = robots[i].step(scan, x[i])                  # the robot sees its scan and its pose only
            u[i] = rec.u
            active[k, i], success[k, i], fallback[k, i], iterations[k, i] = True, rec.success, rec.fallback, rec.iterations
            sense[k, i], train[k, i], solve[k, i] = cast + rec.sample_time_s, rec.train_time_s, rec.solve_time_s
            loss[k, i], n_samples[k, i] = rec.loss, rec.n_samples
            ranges[k, i], plans[k, i] = scan.ranges, rec.plan_states
            chk = check_barrier(s, rec.weights, x[i], centres, radii, rec.plan_states, rec.plan_inputs, rec.u,
                                heldout[i], step)
            sigma[k, i], rmse[k, i], grad_err[k, i], cbc_applied[k, i] = (chk.sigma_h, chk.rmse_h,
                                                                          chk.grad_error_median, chk.cbc_applied)
            cbc_between[k, i] = chk.cbc_between
            ratio_107[k, i] = chk.ratio_107_median
            for key in totals:
                totals[key] += getattr(chk, key)
            if k % s.snapshot_every == 0:
                snapshots[k // s.snapshot_every, i] = rec.weights
        inputs.append(u)
        x = step(x, u, s.ts_s)
        states.append(x.copy())
        k_end = k + 1
    else:
        mark_arrivals(x, goals, s.goal_tolerance_m, k_end * s.ts_s, done, reached_at)
    n = len(inputs)
    log = RunLog(np.arange(len(states)) * s.ts_s, np.stack(states),
                 np.stack(inputs) if n else np.zeros((0, m, 2)), active[:n], reached_at, success[:n], fallback[:n],
                 iterations[:n], sense[:n], train[:n], solve[:n])
    extra = {"loss": loss[:n], "n_samples": n_samples[:n], "sigma_h": sigma[:n], "rmse_h": rmse[:n],
             "grad_error": grad_err[:n], "cbc_applied": cbc_applied[:n], "cbc_between": cbc_between[:n],
             "ranges": ranges[:n], "plans": plans[:n],
             "ratio_107": ratio_107[:n], "snapshot_steps": np.array([k for k in snap_steps if k < max(n, 1)]),
             "initial_train_time_s": np.array([r.initial_train_time_s for r in robots])}
    extra["snapshots"] = snapshots[:len(extra["snapshot_steps"])]
    log.extra = extra
    return log, totals


def run_baseline(s: LbfSettings) -> RunLog:
    """The same NMPC with the true barrier of Eq. (3.89) on the circles around it, told (not sensed) every step.

    Robot i is told every obstacle (centre, radius, velocity) and the other robots' positions and
    velocities (their last input through Eq. 3.94): the setting of Sec. 3.4, with decentralized solves.
    """
    c = controller_settings(s)
    m, K, obstacles = s.n_robots, s.max_steps, s.obstacle_array
    n_circles = len(obstacles) + m - 1
    step = offset_stepper(s.offset_m, s.plant)
    if n_circles == 0:
        raise ValueError("the baseline needs at least one obstacle or a second robot")
    nlp = true_barrier_nlp(c, n_circles)
    robots = [TrueBarrierController(c, np.array(s.goals[i]), n_circles, nlp) for i in range(m)]
    x = np.array(s.starts, dtype=float)
    goals = np.array(s.goals)
    done = np.zeros(m, dtype=bool)
    reached_at = np.full(m, np.nan)
    u_last = np.zeros((m, 2))
    states, inputs = [x.copy()], []
    active, success, fallback = _empty(K, m, False, bool), _empty(K, m, True, bool), _empty(K, m, False, bool)
    iterations, solve = _empty(K, m), _empty(K, m)
    k_end = 0
    for k in range(K):
        t = k * s.ts_s
        mark_arrivals(x, goals, s.goal_tolerance_m, t, done, reached_at)
        if done.all():
            break
        u = np.zeros((m, 2))
        rates = offset_rhs(x, u_last, s.offset_m)[:, :2]
        for i in np.flatnonzero(~done):
            centres, radii = circles_seen_by(i, obstacles, t, x, s.robot_radius_m)
            velocities = np.vstack([obstacles[:, 3:5], np.delete(rates, i, axis=0)])
            if k == 0 or not active[:k, i].any():
                robots[i].nmpc.check_start(x[i], {**_baseline_values(c, robots[i].goal, centres, radii, velocities)})
            sol = robots[i].step(x[i], centres, radii, velocities)
            u[i] = sol.u[0]
            active[k, i], success[k, i], fallback[k, i], iterations[k, i] = True, sol.success, sol.fallback, sol.iterations
            solve[k, i] = sol.solve_time_s
        inputs.append(u)
        u_last = u
        x = step(x, u, s.ts_s)
        states.append(x.copy())
        k_end = k + 1
    else:
        mark_arrivals(x, goals, s.goal_tolerance_m, k_end * s.ts_s, done, reached_at)
    n = len(inputs)
    nan = np.full((n, m), np.nan)
    return RunLog(np.arange(len(states)) * s.ts_s, np.stack(states), np.stack(inputs) if n else np.zeros((0, m, 2)),
                  active[:n], reached_at, success[:n], fallback[:n], iterations[:n], nan, nan, solve[:n])


def _baseline_values(c, goal, centres, radii, velocities) -> dict:
    return {"x_ref": goal, "beta": np.array([c.beta]), "robot_radii": np.array([c.delta_m]),
            "obstacle_centres": np.asarray(centres).T, "obstacle_radii": np.asarray(radii).reshape(1, -1),
            "obstacle_velocities": np.asarray(velocities).T}


# --------------------------------------------------------------------------- metrics

def _after_first(values: np.ndarray, active: np.ndarray) -> np.ndarray:
    """Per-step values of the active steps after each robot's first (the cold start), flattened per robot."""
    out = []
    for i in range(values.shape[1]):
        idx = np.flatnonzero(active[:, i])
        out.append(values[idx[1:], i] if len(idx) > 1 else values[idx, i])
    return out


def _stat(fn, values) -> float:
    """``fn`` of the finite values, NaN when there are none (a run with no step)."""
    v = np.asarray(values, dtype=float).ravel()
    v = v[np.isfinite(v)]
    return float(fn(v)) if v.size else float("nan")


def run_metrics(s: LbfSettings, log: RunLog, prefix: str) -> tuple[dict, np.ndarray, np.ndarray]:
    """Goal, safety (between samples) and solver metrics of one run."""
    goals = np.array(s.goals)
    final = np.linalg.norm(log.states[-1, :, :2] - goals[:, :2], axis=1)
    reached = ~np.isnan(log.reached_at)
    stepper = offset_stepper(s.offset_m, s.plant)
    obs, rr = clearance_between_samples(log.states, log.inputs, s.obstacle_array, s.ts_s, s.robot_radius_m,
                                        stepper, s.substeps)
    at_samples = [clearances(log.states[k], s.obstacle_array, k * s.ts_s, s.robot_radius_m)
                  for k in range(len(log.states))]
    min_obs = float(obs.min()) if obs.size else float("inf")
    min_rr = float(rr.min()) if rr.size else float("inf")
    solve = _after_first(log.solve_time_s, log.active)
    finite = lambda v: float(v) if np.isfinite(v) else None  # noqa: E731  (JSON has no infinity)
    metrics = {
        f"{prefix}all_reached": bool(reached.all()),
        f"{prefix}robots_reached": int(reached.sum()),
        f"{prefix}max_final_distance_m": float(final.max()),
        f"{prefix}time_to_goal_s": float(np.nanmax(log.reached_at)) if reached.all() else float("nan"),
        f"{prefix}min_clearance_m": finite(min(min_obs, min_rr)),
        f"{prefix}min_obstacle_clearance_m": finite(min_obs),
        f"{prefix}min_robot_clearance_m": finite(min_rr),
        f"{prefix}min_clearance_at_samples_m": finite(min(min(a) for a in at_samples)),
        f"{prefix}collision": bool(min(min_obs, min_rr) < 0),
        f"{prefix}failures": int(np.sum(log.active & ~log.success)),
        f"{prefix}fallback_steps": int(np.sum(log.active & log.fallback)),
        f"{prefix}steps": int(log.active.sum()),
        f"{prefix}duration_s": float(log.t[-1]),
        f"{prefix}solve_time_median_s": _stat(np.median, np.concatenate(solve)),
        f"{prefix}max_abs_v_mps": float(np.abs(log.inputs[..., 0]).max()) if log.inputs.size else 0.0,
        f"{prefix}max_abs_w_radps": float(np.abs(log.inputs[..., 1]).max()) if log.inputs.size else 0.0,
    }
    return metrics, obs, rr


def timing_metrics(s: LbfSettings, log: RunLog) -> tuple[dict, pd.DataFrame]:
    """Per robot: median and p95 of LiDAR + sampling, training, solve and their sum, after the first step."""
    rows = []
    total = log.sense_time_s + log.train_time_s + log.solve_time_s
    for i in range(s.n_robots):
        idx = np.flatnonzero(log.active[:, i])[1:]
        row = {"robot": i + 1, "steps": len(idx), "Ts [ms]": 1e3 * s.ts_s,
               "initial training [s]": float(log.extra["initial_train_time_s"][i])}
        for name, values in (("LiDAR + sampling", log.sense_time_s), ("training", log.train_time_s),
                             ("NLP solve", log.solve_time_s), ("step", total)):
            v = values[idx, i]
            row[f"{name} median [ms]"] = 1e3 * _stat(np.median, v)
            row[f"{name} p95 [ms]"] = 1e3 * _stat(lambda x: np.percentile(x, 95), v)
        row["median step / Ts"] = row["step median [ms]"] / (1e3 * s.ts_s)
        row["p95 step / Ts"] = row["step p95 [ms]"] / (1e3 * s.ts_s)
        rows.append(row)
    table = pd.DataFrame(rows)
    metrics = {
        "step_median_over_ts": float(table["median step / Ts"].max()),     # the slowest robot
        "step_p95_over_ts": float(table["p95 step / Ts"].max()),
        "sense_median_s": 1e-3 * float(table["LiDAR + sampling median [ms]"].max()),
        "train_median_s": 1e-3 * float(table["training median [ms]"].max()),
        "solve_median_s": 1e-3 * float(table["NLP solve median [ms]"].max()),
        "step_median_s": 1e-3 * float(table["step median [ms]"].max()),
        "initial_training_s": float(table["initial training [s]"].max()),
    }
    return metrics, table


def simulate_lbf(s: LbfSettings) -> SimulationResult:
    """One scenario: NMPC-LBF on every robot and (optionally) the true-barrier baseline, judged on the truth."""
    log, totals = run_learned(s)
    metrics, obs, rr = run_metrics(s, log, "")
    timing, table = timing_metrics(s, log)
    ex = log.extra
    act = log.active
    cbc = ex["cbc_applied"][act]
    ok = log.success[act]
    metrics.update({
        "n_robots": s.n_robots, "ts_s": s.ts_s, "horizon": s.horizon, "beta": s.beta, "delta_m": s.delta_m,
        "goal_tolerance_m": s.goal_tolerance_m, "label": s.label, "sampling": s.sampling,
        "lidar_rays": s.lidar_rays, "lidar_range_m": s.lidar_range_m, "n_samples": s.n_samples,
        "hidden": "-".join(str(h) for h in (2, *s.hidden, 1)),
        "cbc_learned_min": _stat(np.min, cbc),
        "cbc_learned_min_solved": _stat(np.min, cbc[ok]),
        "cbc_learned_violations": int(np.sum(cbc < -CBC_TOLERANCE)),
        # between samples (issue 27): the plant under the held input, not the NLP's own k = 0 row
        "cbc_learned_between_samples_min": _stat(np.min, ex["cbc_between"][act]),
        "cbc_learned_between_samples_min_solved": _stat(np.min, ex["cbc_between"][act][ok]),
        "sigma_h_median_m": _stat(np.median, ex["sigma_h"][act]), "sigma_h_max_m": _stat(np.max, ex["sigma_h"][act]),
        "rmse_h_median_m": _stat(np.median, ex["rmse_h"][act]),
        "grad_error_median": _stat(np.median, ex["grad_error"][act]),
        "prop1_points": totals["points"], "cond_107_points": totals["cond_107"],
        "cond_107_fraction": totals["cond_107"] / totals["points"] if totals["points"] else float("nan"),
        "cond_107_not_112": totals["cond_107_not_112"],
        "prop1_counterexamples": totals["learned_ok_true_fails"],
        "true_cbc_fails_where_learned_holds": totals["true_cbc_fails"],
        **timing,
    })
    arrays = {"t": log.t, "states": log.states, "inputs": log.inputs, "active": log.active,
              "reached_at": log.reached_at, "success": log.success, "fallback": log.fallback,
              "iterations": log.iterations, "sense_time_s": log.sense_time_s, "train_time_s": log.train_time_s,
              "solve_time_s": log.solve_time_s, "clearance_obstacle": obs, "clearance_robot": rr,
              "goals": np.array(s.goals), "starts": np.array(s.starts), "obstacles": s.obstacle_array,
              "angles": s.lidar.angles, **{k: v for k, v in ex.items()},
              **{f"timing_{c}": table[c].to_numpy() for c in table.columns},
              "timing_columns": np.array(table.columns, dtype=str)}
    if s.baseline:
        base = run_baseline(s)
        bm, bobs, brr = run_metrics(s, base, "true_")
        metrics.update(bm)
        metrics["learning_delay_s"] = (metrics["time_to_goal_s"] - bm["true_time_to_goal_s"])
        arrays.update({"true_t": base.t, "true_states": base.states, "true_inputs": base.inputs,
                       "true_active": base.active, "true_reached_at": base.reached_at,
                       "true_clearance_obstacle": bobs, "true_clearance_robot": brr,
                       "true_solve_time_s": base.solve_time_s})
    return SimulationResult(arrays, metrics, trajectory_table(log))


def trajectory_table(log: RunLog) -> pd.DataFrame:
    t, states = log.t, log.states
    m = states.shape[1]
    return pd.DataFrame({"t": np.repeat(t, m), "agent": np.tile([f"robot_{i + 1}" for i in range(m)], len(t)),
                         "x": states[:, :, 0].ravel(), "y": states[:, :, 1].ravel(), "theta": states[:, :, 2].ravel()})
