"""Simulations of Sec. 3.4: four robots track desired trajectories among known static obstacles.

The centralized NMPC of Eq. (3.93) on the engine :mod:`mamp.nmpc`: the tracking loss of
Eq. (3.92) (``QuadraticCost(reference="trajectory")``), the Euler modified unicycle of
Eq. (3.94) as the prediction model, multiple shooting, and either the CBCs of Eq. (3.86) and
(3.88) (continuous form, or the discrete form as an alternative) or the plain distance
constraints of Sec. 3.3 (Eq. 3.68 and its obstacle analogue). The plant is the exact
modified unicycle (:func:`mamp.robots.unicycle.offset_stepper`). Every safety number is
recomputed from the plant, between samples too. No file I/O.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from mamp.nmpc import (
    ClosedLoopLog,
    NmpcController,
    ObstacleCbc,
    OcpSpec,
    PairwiseDistance,
    QuadraticCost,
    RobotRobotCbc,
    offset_unicycle,
    reference_config,
    run_closed_loop,
    tuned_config,
)
from mamp.nmpc.obstacle_distance import ObstacleDistance
from mamp.nmpc_cbf.settings import TrackSettings
from mamp.repro.results import SimulationResult
from mamp.robots.unicycle import offset_rhs, offset_stepper


def constraint_pieces(s: TrackSettings) -> tuple:
    """Eq. (3.86) + (3.88) (CBCs) or Eq. (3.68) + its obstacle analogue (distance), as NMPC pieces."""
    n_obs = len(s.obstacles)
    if s.constraint == "cbc":
        pieces = (RobotRobotCbc(s.form),) + ((ObstacleCbc(n_obs, s.form),) if n_obs else ())
    else:
        pieces = (PairwiseDistance(),) + ((ObstacleDistance(n_obs),) if n_obs else ())
    return pieces


def ocp_spec(s: TrackSettings) -> OcpSpec:
    """Eq. (3.93): Q, R per robot (Q kron I_m, Sec. 3.4.3), state and input bounds, multiple shooting."""
    b = s.xy_bound_m
    return OcpSpec(
        n_agents=s.n_robots, horizon=s.horizon, dt=s.ts_s,
        costs=(QuadraticCost(np.diag(s.q_diag), np.diag(s.r_diag), reference="trajectory"),),
        constraints=constraint_pieces(s), dynamics=offset_unicycle(s.offset_a_m, s.prediction),
        state_lower=(-b, -b, -np.inf), state_upper=(b, b, np.inf),
        input_lower=(s.v_min_mps, -s.w_max_radps), input_upper=(s.v_max_mps, s.w_max_radps),
        shooting="multiple",
    )


def controller_for(s: TrackSettings) -> NmpcController:
    config = reference_config() if s.solver == "reference" else tuned_config(s.ts_s, s.cpu_fraction)
    return NmpcController(ocp_spec(s), config)


def plant_for(s: TrackSettings):
    return offset_stepper(s.offset_a_m, s.plant)


def static_parameters(s: TrackSettings) -> dict[str, np.ndarray]:
    """The NLP parameters that do not change over a run (Eq. 3.87, 3.89: radii, beta, obstacles)."""
    m, obs = s.n_robots, np.array(s.obstacles, dtype=float).reshape(-1, 3)
    params: dict[str, np.ndarray] = {"robot_radii": np.full((1, m), s.robot_radius_m)}
    if s.constraint == "cbc":
        params["beta"] = np.array([[s.beta]])
    else:
        params["d_min"] = np.array([[2 * s.robot_radius_m]])
        if not len(obs):
            params.pop("robot_radii")
    if len(obs):
        params["obstacle_centres"] = obs[:, :2].T.copy()
        params["obstacle_radii"] = obs[:, 2][None, :].copy()
        params["obstacle_velocities"] = np.zeros((2, len(obs)))    # static obstacles (Eq. 3.85 with zdot = 0)
    return params


def reference_window(xd: np.ndarray, ud: np.ndarray, k: int, horizon: int) -> dict[str, np.ndarray]:
    """x_ref (3m, N+1) and u_ref (2m, N) from step k: the desired trajectory over the horizon (Eq. 3.91-3.92)."""
    xr = xd[k:k + horizon + 1].reshape(horizon + 1, -1).T
    ur = ud[k:k + horizon].reshape(horizon, -1).T
    return {"x_ref": xr, "u_ref": ur}


def run_track(s: TrackSettings) -> ClosedLoopLog:
    """Algorithm 4 for one scenario: solve Eq. (3.93), apply U*(0), step the plant, shift."""
    controller = controller_for(s)
    t_all = np.arange(s.max_steps + s.horizon + 1) * s.ts_s
    xd, ud = s.desired(t_all)
    fixed = static_parameters(s)

    def parameters(k: int) -> dict[str, np.ndarray]:
        return {**reference_window(xd, ud, k, s.horizon), **fixed}

    return run_closed_loop(controller, s.starts, parameters, s.max_steps, plant=plant_for(s))


def dense_states(states: np.ndarray, inputs: np.ndarray, dt: float, substeps: int, plant) -> np.ndarray:
    """The plant between samples: each held input re-integrated in ``substeps`` pieces, (K S + 1, m, 3)."""
    out = [states[0]]
    for k in range(inputs.shape[0]):
        x = states[k]
        for _ in range(substeps):
            x = plant(x, inputs[k], dt / substeps)
            out.append(x)
    return np.stack(out)


def robot_clearance(states: np.ndarray, radius: float) -> np.ndarray:
    """Smallest ``||p_i - p_j|| - 2 r`` over pairs at each sample (T,): > 0 means no robot-robot collision."""
    p = states[..., :2]
    if p.shape[1] < 2:
        return np.full(p.shape[0], np.inf)
    i, j = np.triu_indices(p.shape[1], 1)
    return (np.linalg.norm(p[:, i] - p[:, j], axis=-1) - 2 * radius).min(axis=1)


def obstacle_clearance(states: np.ndarray, radius: float, obstacles: np.ndarray) -> np.ndarray:
    """Smallest ``||p_i - z_j|| - (r + r_obs,j)`` over robots and obstacles at each sample (T,) (inf: none)."""
    if not len(obstacles):
        return np.full(states.shape[0], np.inf)
    d = np.linalg.norm(states[:, :, None, :2] - obstacles[None, None, :, :2], axis=-1)
    return (d - radius - obstacles[None, None, :, 2]).min(axis=(1, 2))


def barrier_values(states: np.ndarray, radius: float, obstacles: np.ndarray) -> np.ndarray:
    """Every barrier h of Eq. (3.87) and (3.89) at each sample: (T, pairs + m s)."""
    p = states[..., :2]
    i, j = np.triu_indices(p.shape[1], 1)
    values = [np.sum((p[:, i] - p[:, j]) ** 2, axis=-1) - (2 * radius) ** 2]
    if len(obstacles):
        d2 = np.sum((p[:, :, None] - obstacles[None, None, :, :2]) ** 2, axis=-1)
        values.append((d2 - (radius + obstacles[None, None, :, 2]) ** 2).reshape(len(p), -1))
    return np.concatenate(values, axis=1)


def barrier_rates(states: np.ndarray, inputs: np.ndarray, radius: float, obstacles: np.ndarray,
                  a: float) -> np.ndarray:
    """dh/dt = grad h . f(x, u) of every barrier at the samples k = 0..K-1 with the applied inputs (Eq. 3.86, 3.88)."""
    return barrier_rates_at(states[:-1], inputs, obstacles, a)


def barrier_rates_at(x: np.ndarray, inputs: np.ndarray, obstacles: np.ndarray, a: float) -> np.ndarray:
    """dh/dt = grad h . f(x, u) of every barrier (Eq. 3.86, 3.88) at the states ``x`` (T, m, 3) with inputs (T, m, 2)."""
    p = x[..., :2]
    pdot = offset_rhs(x, inputs, a)[..., :2]
    i, j = np.triu_indices(p.shape[1], 1)
    rates = [2 * np.sum((p[:, i] - p[:, j]) * (pdot[:, i] - pdot[:, j]), axis=-1)]
    if len(obstacles):
        rel = p[:, :, None] - obstacles[None, None, :, :2]
        rates.append((2 * np.sum(rel * pdot[:, :, None], axis=-1)).reshape(len(p), -1))
    return np.concatenate(rates, axis=1)


def cbc_residuals(states: np.ndarray, inputs: np.ndarray, radius: float, obstacles: np.ndarray, a: float,
                  beta: float) -> dict[str, np.ndarray]:
    """The CBC along the applied solution, recomputed from the plant (K, rows), in both forms.

    continuous (Eq. 3.84): ``grad h . f(x(k), u(k)) + beta h(x(k))``;
    discrete: ``h(x(k+1)) - h(x(k)) + beta h(x(k))``, x(k+1) the plant's next state.
    """
    h = barrier_values(states, radius, obstacles)
    return {"continuous": barrier_rates(states, inputs, radius, obstacles, a) + beta * h[:-1],
            "discrete": h[1:] - h[:-1] + beta * h[:-1]}


def cbc_residuals_between_samples(dense: np.ndarray, inputs: np.ndarray, substeps: int, radius: float,
                                  obstacles: np.ndarray, a: float, beta: float) -> dict[str, np.ndarray]:
    """The CBC along the plant's trajectory between samples, each input held over its interval (K S, rows).

    ``dense`` is :func:`dense_states` (K S + 1 points, S = ``substeps``). Continuous form (Eq. 3.84, the
    condition whose hold along the continuous-time plant makes the safe set forward invariant):
    ``grad h . f(x(t), u(k)) + beta h(x(t))`` at t = t_k + j Ts / S, j = 0..S-1. Discrete form, read between
    samples as a geometric decay: ``h(x(t)) - (1 - beta)^(j/S) h(x(k))`` at j = 1..S (at j = S it is the
    discrete residual of :func:`cbc_residuals`).
    """
    K, S = inputs.shape[0], substeps
    held = np.repeat(inputs, S, axis=0)
    h = barrier_values(dense, radius, obstacles)
    continuous = barrier_rates_at(dense[:-1], held, obstacles, a) + beta * h[:-1]
    at_sample = np.repeat(h[:-1:S][:K], S, axis=0)
    decay = (1.0 - beta) ** (np.tile(np.arange(1, S + 1), K) / S)
    discrete = h[1:] - decay[:, None] * at_sample
    return {"continuous": continuous, "discrete": discrete}


def tracking_error(states: np.ndarray, desired: np.ndarray) -> np.ndarray:
    """Position error ``||p_i - p_d,i||`` (T, m) (Eq. 3.92's E_X, position rows)."""
    return np.linalg.norm(states[..., :2] - desired[..., :2], axis=-1)


def settle_time(t: np.ndarray, error: np.ndarray, tolerance: float) -> float:
    """First time after which every robot stays within ``tolerance`` of its desired position (NaN if never)."""
    inside = (error <= tolerance).all(axis=1)
    if not inside[-1]:
        return float("nan")
    outside = np.flatnonzero(~inside)
    return float(t[outside[-1] + 1]) if outside.size else float(t[0])


def solve_time_metrics(log: ClosedLoopLog, ts: float) -> dict[str, float]:
    """Wall time per step after the first (the offline cold start), and its ratio to Ts."""
    times = log.solve_time_s
    after = times[1:] if times.size > 1 else times
    cpu = log.cpu_time_s[1:] if log.cpu_time_s is not None and log.cpu_time_s.size > 1 else after
    return {
        "solve_time_first_s": float(times[0]), "solve_time_median_s": float(np.median(after)),
        "solve_time_p95_s": float(np.percentile(after, 95)), "solve_time_max_s": float(after.max()),
        "solve_time_median_over_ts": float(np.median(after) / ts), "solve_time_max_over_ts": float(after.max() / ts),
        "cpu_time_median_s": float(np.median(cpu)), "cpu_time_max_s": float(cpu.max()),
        "iterations_median": float(np.median(log.iterations)), "iterations_max": int(log.iterations.max()),
        "failures": log.failures, "fallback_steps": int(log.fallback.sum()),
        "failure_statuses": ", ".join(sorted(set(log.status[~log.success].tolist()))), "steps": int(times.size),
    }


def track_metrics(s: TrackSettings, log: ClosedLoopLog) -> tuple[dict, dict]:
    """Safety, CBC, tracking and timing metrics, all recomputed from the plant trajectory."""
    obstacles = np.array(s.obstacles, dtype=float).reshape(-1, 3)
    t, states, u = log.t, log.states, log.inputs
    xd, ud = s.desired(t)
    dense = dense_states(states, u, s.ts_s, s.substeps, plant_for(s))
    r = s.robot_radius_m
    rr_dense, ro_dense = robot_clearance(dense, r), obstacle_clearance(dense, r, obstacles)
    # per sample interval: the smallest clearance over the interval [t_k, t_k+1] (K + 1 entries, last = sample)
    S = s.substeps
    per_step = lambda c: np.append(np.minimum.reduceat(c[:-1], np.arange(0, len(c) - 1, S)), c[-1])  # noqa: E731
    rr_t, ro_t = per_step(rr_dense), per_step(ro_dense)
    residual = cbc_residuals(states, u, r, obstacles, s.offset_a_m, s.beta)
    between = cbc_residuals_between_samples(dense, u, S, r, obstacles, s.offset_a_m, s.beta)
    if residual["continuous"].shape[1] == 0:      # one robot, no obstacle: no barrier at all
        residual = {form: np.full((len(u), 1), np.inf) for form in residual}
        between = {form: np.full((len(u) * S, 1), np.inf) for form in between}
    error = tracking_error(states, xd)
    window = t >= t[-1] - s.settle_window_s - 1e-9
    end = np.linalg.norm(states[-1, :, :2] - xd[-1, :, :2], axis=1)
    excess = max(0.0, float(u[..., 0].max() - s.v_max_mps), float(s.v_min_mps - u[..., 0].min()),
                 float(np.abs(u[..., 1]).max() - s.w_max_radps))
    metrics = {
        "layout": s.layout, "n_robots": s.n_robots, "n_obstacles": len(obstacles), "constraint": s.constraint,
        "form": s.form, "beta": s.beta, "offset_a_m": s.offset_a_m, "robot_radius_m": r, "ts_s": s.ts_s,
        "horizon": s.horizon, "duration_s": float(t[-1]),
        "min_robot_clearance_m": float(rr_dense.min()),
        "min_robot_clearance_samples_m": float(robot_clearance(states, r).min()),
        "min_clearance_m": float(min(rr_dense.min(), ro_dense.min())),
        "max_tracking_error_m": float(error.max()),
        "max_tracking_error_window_m": float(error[window].max()),
        "settle_window_s": s.settle_window_s, "tracking_tolerance_m": s.tracking_tolerance_m,
        "settle_time_s": settle_time(t, error, s.tracking_tolerance_m),
        "max_end_distance_m": float(end.max()), "end_tolerance_m": s.end_tolerance_m,
        "all_reached_end": bool(end.max() <= s.end_tolerance_m),
        "mean_tracking_error_m": float(error.mean()),
        "input_bound_excess": excess, "min_v_mps": float(u[..., 0].min()),
        "state_bound_ok": bool(np.abs(dense[..., :2]).max() <= s.xy_bound_m + 1e-6),
        "model_mismatch_max_m": float(np.linalg.norm(log.predicted_next[:, :, :2] - states[1:, :, :2], axis=2).max()),
        **solve_time_metrics(log, s.ts_s),
    }
    if len(obstacles):
        metrics["min_obstacle_clearance_m"] = float(ro_dense.min())
        metrics["min_obstacle_clearance_samples_m"] = float(obstacle_clearance(states, r, obstacles).min())
    for form in ("continuous", "discrete"):
        metrics[f"cbc_residual_{form}_min"] = float(residual[form].min())
    imposed = residual[s.form] if s.constraint == "cbc" else residual["continuous"]
    metrics["cbc_residual_imposed_min"] = float(imposed.min())
    # the steps whose input came from this step's solve: only there was the CBC imposed at the plant state
    solved = ~log.fallback
    metrics["cbc_residual_imposed_min_solved"] = float(imposed[solved].min()) if solved.any() else float("nan")
    # between samples (issue 27): the plant under the held input, not the NLP's own k = 0 row
    form = s.form if s.constraint == "cbc" else "continuous"
    for name, values in between.items():
        metrics[f"cbc_residual_between_samples_{name}_min"] = float(values.min())
    metrics["cbc_residual_between_samples_min"] = float(between[form].min())
    solved_dense = np.repeat(solved, S)
    metrics["cbc_residual_between_samples_min_solved"] = (float(between[form][solved_dense].min())
                                                          if solved.any() else float("nan"))
    arrays = {
        "t": t, "states": states, "inputs": u, "desired_states": xd, "desired_inputs": ud, "obstacles": obstacles,
        "tracking_error": error, "robot_clearance": rr_t, "obstacle_clearance": ro_t,
        "cbc_residual_continuous": residual["continuous"].min(axis=1),
        "cbc_residual_discrete": residual["discrete"].min(axis=1),
        "cbc_residual_between_samples": between[form].min(axis=1).reshape(len(u), S).min(axis=1),  # per interval
        "solve_time_s": log.solve_time_s, "cpu_time_s": log.cpu_time_s, "iterations": log.iterations,
        "success": log.success, "fallback": log.fallback, "status": log.status,
        "robot_radius": np.array([r]), "offset_a": np.array([s.offset_a_m]),
    }
    return metrics, arrays


def trajectory_table(log: ClosedLoopLog) -> pd.DataFrame:
    t, states = log.t, log.states
    m = states.shape[1]
    return pd.DataFrame({
        "t": np.repeat(t, m), "agent": np.tile([f"robot_{i + 1}" for i in range(m)], len(t)),
        "x": states[:, :, 0].ravel(), "y": states[:, :, 1].ravel(), "theta": states[:, :, 2].ravel(),
    })


def simulate_track(s: TrackSettings) -> SimulationResult:
    """One scenario of Sec. 3.4.3 (Figs 3.45-3.47, the videos)."""
    log = run_track(s)
    metrics, arrays = track_metrics(s, log)
    return SimulationResult(arrays, metrics, trajectory_table(log))


LAYOUT_STEP_S = 0.05   # sampling of the desired trajectories in the layout runs (chosen: = Ts)
FD_STEP_S = 1e-5       # step of the central difference that checks Eq. (3.94) on the design (error ~ h^2)


def path_cuts(xd: np.ndarray, obstacles: np.ndarray) -> np.ndarray:
    """Per robot, how many obstacles its desired path enters (closest approach below r_obs), (m,)."""
    if not len(obstacles):
        return np.zeros(xd.shape[1], dtype=int)
    d = np.linalg.norm(xd[:, :, None, :2] - obstacles[None, None, :, :2], axis=-1).min(axis=0)
    return (d < obstacles[None, :, 2]).sum(axis=1)


def simulate_layout(s: TrackSettings) -> SimulationResult:
    """The scenario's design only (Figs 3.45-3.47): desired trajectories, starts, obstacles; no solver.

    Metrics check the design against the text: the desired trajectories satisfy Eq. (3.94), how many
    paths cut an obstacle, how close the paths come to the obstacles and to each other if followed.
    """
    t = np.arange(int(round(s.duration_s / LAYOUT_STEP_S)) + 1) * LAYOUT_STEP_S
    xd, ud = s.desired(t)
    obstacles = np.array(s.obstacles, dtype=float).reshape(-1, 3)
    r = s.robot_radius_m
    moving = t < s.path_duration_s
    # Eq. (3.94) along the design: a central difference of x_d (step FD_STEP_S) against f(x_d, u_d), while moving
    inside = (t > FD_STEP_S) & (t < s.path_duration_s - FD_STEP_S)
    plus, _ = s.desired(t[inside] + FD_STEP_S)
    minus, _ = s.desired(t[inside] - FD_STEP_S)
    residual = np.abs((plus - minus) / (2 * FD_STEP_S) - offset_rhs(xd[inside], ud[inside], s.offset_a_m))
    cuts = path_cuts(xd, obstacles)
    if len(obstacles):
        d = np.linalg.norm(xd[:, :, None, :2] - obstacles[None, None, :, :2], axis=-1)
        path_gap = d.min(axis=0) - obstacles[None, :, 2]          # (m, s): closest approach minus r_obs
        tangent_gap = float(np.abs(path_gap).min(axis=0).max())  # every obstacle touched by some path
    else:
        path_gap, tangent_gap = np.zeros((xd.shape[1], 0)), float("nan")
    metrics = {
        "layout": s.layout, "n_robots": s.n_robots, "n_obstacles": len(obstacles), "offset_a_m": s.offset_a_m,
        "model_residual_max": float(residual.max()),
        "desired_v_max_mps": float(ud[..., 0].max()), "desired_v_min_mps": float(ud[..., 0].min()),
        "desired_w_max_radps": float(np.abs(ud[..., 1]).max()),
        "paths_cutting_an_obstacle": int(np.sum(cuts > 0)),
        "obstacles_tangent_max_gap_m": tangent_gap,
        "desired_min_robot_clearance_m": float(robot_clearance(xd, r).min()),
        "start_min_robot_clearance_m": float(robot_clearance(s.starts[None], r).min()),
        "lane_changes_per_robot_min": int(min(len(p.changes) for p in s.paths)),
        "desired_collinear_max_offset_m": float(np.abs(xd[moving][..., 1] - xd[moving][..., 1].mean()).max()),
    }
    if len(obstacles):
        metrics["start_min_obstacle_clearance_m"] = float(obstacle_clearance(s.starts[None], r, obstacles).min())
        metrics["end_min_obstacle_clearance_m"] = float(obstacle_clearance(xd[-1:], r, obstacles).min())
    arrays = {"t": t, "desired_states": xd, "desired_inputs": ud, "starts": s.starts, "obstacles": obstacles,
              "robot_radius": np.array([r]), "path_gap": path_gap, "cuts": cuts}
    table = pd.DataFrame({"t": np.repeat(t, s.n_robots),
                          "agent": np.tile([f"robot_{i + 1}" for i in range(s.n_robots)], len(t)),
                          "x": xd[:, :, 0].ravel(), "y": xd[:, :, 1].ravel(), "theta": xd[:, :, 2].ravel()})
    return SimulationResult(arrays, metrics, table)
