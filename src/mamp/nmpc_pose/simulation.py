"""Simulations of Sec. 3.3: pose stabilization of m unicycles by the centralized NMPC of Eq. (3.69).

Each run builds the NLP once (:mod:`mamp.nmpc`), then runs Algorithms 1-3 against an
exact (or RK4) unicycle plant. Every safety number is recomputed from the plant states.
No file I/O.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from mamp.nmpc import (
    PREDICTION_MODELS,
    ClosedLoopLog,
    NmpcController,
    OcpSpec,
    PairwiseDistance,
    QuadraticCost,
    SolverConfig,
    StallPolicy,
    TerminalCost,
    pairwise_min_distance,
    pairwise_min_distance_continuous,
    reference_config,
    rti_config,
    run_closed_loop,
    tuned_config,
)
from mamp.nmpc_pose.settings import PoseSettings, ScaleSettings, ShootingSettings, TimingSettings
from mamp.repro import progress
from mamp.repro.errors import ParameterError
from mamp.repro.results import SimulationResult
from mamp.robots.unicycle import wrap_angle


def ocp_spec(s: PoseSettings, shooting: str | None = None) -> OcpSpec:
    """Eq. (3.69) for the settings: Q, R of Eq. (3.79) per robot, Eq. (3.68) when m > 1.

    Two readings beyond Eq. (3.69): ``terminal_weight > 0`` adds ``||X(N) - X_ref||^2_P`` with P = w Q per
    robot; ``soft_distance_weight > 0`` softens Eq. (3.68) with an exact L1 penalty (slacks reported).
    """
    constraints = (PairwiseDistance(s.soft_distance_weight),) if s.n_robots > 1 else ()
    costs = [QuadraticCost(np.diag(s.q_diag), np.diag(s.r_diag))]
    if s.terminal_weight > 0:
        costs.append(TerminalCost(np.kron(np.eye(s.n_robots), s.terminal_weight * np.diag(s.q_diag))))
    return OcpSpec(
        n_agents=s.n_robots, horizon=s.horizon, dt=s.ts_s,
        costs=tuple(costs), constraints=constraints,
        state_lower=(-s.xy_bound_m, -s.xy_bound_m, -np.inf), state_upper=(s.xy_bound_m, s.xy_bound_m, np.inf),
        input_lower=(-s.v_max_mps, -s.w_max_radps), input_upper=(s.v_max_mps, s.w_max_radps),
        shooting=shooting or s.shooting, dynamics=PREDICTION_MODELS[s.prediction],
    )


# the robust step's exact L1 weight: 70 x the largest distance-row multiplier along sc1_sim's reference run
# (1.4e3; sc2_sim: 147), the same as the soft_distance_weight of the sc3_sim_soft scenario
RESCUE_WEIGHT = 1.0e5


def solver_config(name: str, ts_s: float, cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> SolverConfig:
    """The named configurations: IPOPT with Algorithm 1's options (reference), tuned IPOPT, and the
    Gauss-Newton SQP with HPIPM on the stage-ordered NLP, one QP per sample (rti) or two (sqp2); a step
    whose QP fails is solved again by IPOPT with soft distance rows (the robust step, RESCUE_WEIGHT)."""
    if name == "reference":
        return reference_config()
    if name == "tuned":
        return tuned_config(ts_s, cpu_fraction, mu_init)
    if name == "rti":
        return rti_config("hpipm", 1, rescue_soft_weight=RESCUE_WEIGHT)
    if name == "sqp2":
        return rti_config("hpipm", 2, rescue_soft_weight=RESCUE_WEIGHT)
    raise ParameterError(f"unknown solver configuration {name!r}")


def controller_for(s: PoseSettings, solver: str | None = None, shooting: str | None = None,
                   cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> NmpcController:
    stall = StallPolicy(window_steps=max(2, int(round(s.stall_window_s / s.ts_s))), min_motion_m=s.stall_motion_m,
                        goal_tolerance_m=s.goal_position_tolerance_m) if s.stall_window_s > 0 else None
    return NmpcController(ocp_spec(s, shooting), solver_config(solver or s.solver, s.ts_s, cpu_fraction, mu_init),
                          stall=stall)


def nmpc_parameters(s: PoseSettings) -> dict[str, np.ndarray]:
    params = {"x_ref": np.array(s.goals).ravel()}
    if s.n_robots > 1:
        params["d_min"] = np.array([s.d_min_m + s.d_min_margin_m])   # Eq. 3.68 (tightened by the margin, if any)
    return params


def state_error_norm(states: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """``||X - X_ref||`` of Algorithm 1 over time (headings compared as given, unwrapped)."""
    return np.linalg.norm((states - goals).reshape(len(states), -1), axis=1)


def run_pose(s: PoseSettings, solver: str | None = None, shooting: str | None = None, max_steps: int | None = None,
             cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> ClosedLoopLog:
    """Algorithms 1-3 for one scenario; the loop ends by the stop test delta or at the time cap."""
    controller = controller_for(s, solver, shooting, cpu_fraction, mu_init)
    goals = np.array(s.goals)

    def stop(measured: np.ndarray) -> bool:
        return bool(state_error_norm(measured[None], goals)[0] < s.stop_state_norm)

    steps = max_steps or s.max_steps
    parameters = nmpc_parameters(s)
    with progress.track("closed-loop steps", steps, bounded=True) as tracker:   # on stderr under `mamp run`

        def parameters_at(k: int) -> dict[str, np.ndarray]:   # called before the solve of step k: k steps done
            tracker.at(k)
            return parameters

        return run_closed_loop(controller, np.array(s.starts), parameters_at, steps,
                               plant=s.plant, stop=stop, noise_std=s.odometry_noise_std, seed=s.seed)


def time_to_goal(t: np.ndarray, position_error: np.ndarray, tolerance: float) -> float:
    """First time after which every robot stays within ``tolerance`` of its goal (NaN if never)."""
    inside = (position_error <= tolerance).all(axis=1)
    if not inside[-1]:
        return float("nan")
    outside = np.flatnonzero(~inside)
    return float(t[outside[-1] + 1]) if outside.size else float(t[0])


def computational_cost(log: ClosedLoopLog) -> dict[str, float]:
    """The closed loop's computational cost (Sec. 3.3.5, tuning of Ts and N_P), steps after the first.

    The first solve is the offline cold start (the real-time claims leave it out too). Per simulated
    second: the CPU time of every solve after the first, summed, over the simulated duration (the load a
    controller solving Eq. 3.69 once per Ts puts on the computer), and the IPOPT iterations likewise (the
    machine-independent count). Per solve: the median CPU time.
    """
    cpu = log.cpu_time_s if log.cpu_time_s is not None else np.full(log.solve_time_s.shape, np.nan)
    after, iterations = (cpu[1:], log.iterations[1:]) if cpu.size > 1 else (cpu, log.iterations)
    # each step after the first covers one Ts of simulated time: t[1] .. t[K]
    duration = float(log.t[-1] - log.t[1]) if cpu.size > 1 else float(log.t[-1])   # the steps counted
    return {
        "cpu_time_total_s": float(after.sum()),
        "cpu_time_median_s": float(np.median(after)),
        "cpu_time_per_simulated_s": float(after.sum()) / duration,
        "iterations_total": int(iterations.sum()),
        "iterations_per_simulated_s": float(iterations.sum()) / duration,
    }


def solve_time_metrics(log: ClosedLoopLog, ts: float, prefix: str = "") -> dict[str, float]:
    times = log.solve_time_s
    after = times[1:] if times.size > 1 else times
    return {
        f"{prefix}solve_time_first_s": float(times[0]) if times.size else float("nan"),
        f"{prefix}solve_time_median_s": float(np.median(after)),
        f"{prefix}solve_time_p95_s": float(np.percentile(after, 95)),
        f"{prefix}solve_time_max_s": float(after.max()),
        f"{prefix}realtime_ratio_max": float(after.max() / ts),
        f"{prefix}iterations_median": float(np.median(log.iterations)),
        f"{prefix}iterations_max": int(log.iterations.max()),
        f"{prefix}failures": log.failures,
        f"{prefix}fallback_steps": int(log.fallback.sum()),
        f"{prefix}retried_steps": int(log.retried.sum()) if log.retried is not None else 0,
        f"{prefix}max_slack": float(log.max_slack.max()) if log.max_slack is not None and log.max_slack.size else 0.0,
        f"{prefix}replanned_steps": int(np.sum(log.replanned != "")) if log.replanned is not None else 0,
        f"{prefix}rescued_steps": int(sum(str(x).startswith("Rescued_Soft") for x in log.status)),
        f"{prefix}max_row_violation": (float(np.nanmax(log.row_violation)) if log.row_violation is not None
                                       and np.isfinite(log.row_violation).any() else float("nan")),
        f"{prefix}failure_statuses": ", ".join(sorted(set(log.status[~log.success].tolist()))),
        f"{prefix}steps": int(times.size),
    }


def trajectory_table(log: ClosedLoopLog) -> pd.DataFrame:
    t, states = log.t, log.states
    m = states.shape[1]
    return pd.DataFrame({
        "t": np.repeat(t, m), "agent": np.tile([f"robot_{i + 1}" for i in range(m)], len(t)),
        "x": states[:, :, 0].ravel(), "y": states[:, :, 1].ravel(), "theta": states[:, :, 2].ravel(),
    })


def pose_metrics(s: PoseSettings, log: ClosedLoopLog) -> tuple[dict, dict]:
    goals = np.array(s.goals)
    position_error = np.linalg.norm(log.states[:, :, :2] - goals[:, :2], axis=2)
    heading_error = np.abs(wrap_angle(log.states[:, :, 2] - goals[:, 2]))
    full = state_error_norm(log.states, goals)
    tol = s.goal_position_tolerance_m
    u = log.inputs
    excess = max(0.0, float(np.abs(u[..., 0]).max() - s.v_max_mps), float(np.abs(u[..., 1]).max() - s.w_max_radps))
    reached = bool(position_error[-1].max() <= tol)
    metrics = {
        "n_robots": s.n_robots, "ts_s": s.ts_s, "horizon": s.horizon, "d_min_m": s.d_min_m,
        "v_max_mps": s.v_max_mps, "w_max_radps": s.w_max_radps,
        "duration_s": float(log.t[-1]), "stop_test_met": log.stopped_by_test, "stop_state_norm": s.stop_state_norm,
        "final_state_error_norm": float(full[-1]), "min_state_error_norm": float(full.min()),
        "goal_position_tolerance_m": tol, "all_reached": reached, "deadlock": not reached,
        "max_final_position_error_m": float(position_error[-1].max()),
        "max_final_heading_error_rad": float(heading_error[-1].max()),
        "time_to_goal_s": time_to_goal(log.t, position_error, tol),
        "min_pairwise_distance_m": pairwise_min_distance(log.states),
        "min_pairwise_distance_continuous_m": pairwise_min_distance_continuous(log.states, log.inputs, s.ts_s),
        "max_abs_v_mps": float(np.abs(u[..., 0]).max()), "max_abs_w_radps": float(np.abs(u[..., 1]).max()),
        "input_bound_excess": excess,
        "state_bound_ok": bool(np.abs(log.states[:, :, :2]).max() <= s.xy_bound_m + 1e-6),
        "model_mismatch_max_m": float(np.linalg.norm(log.predicted_next[:, :, :2] - log.states[1:, :, :2], axis=2).max())
        if s.odometry_noise_std == (0.0, 0.0, 0.0) else float("nan"),
        **solve_time_metrics(log, s.ts_s),
        **computational_cost(log),
    }
    arrays = {
        "t": log.t, "states": log.states, "inputs": log.inputs, "goals": goals, "starts": np.array(s.starts),
        "solve_time_s": log.solve_time_s, "iterations": log.iterations, "success": log.success,
        "position_error": position_error, "state_error_norm": full, "status": log.status,
    }
    return metrics, arrays


def simulate_pose(s: PoseSettings) -> SimulationResult:
    """One scenario of Figs 3.24-3.41 / Fig. 3.42 / Table 3.1."""
    log = run_pose(s)
    metrics, arrays = pose_metrics(s, log)
    return SimulationResult(arrays, metrics, trajectory_table(log))


def simulate_shooting(settings: ShootingSettings) -> SimulationResult:
    """Multiple (Eq. 3.69) versus single shooting (Eq. 3.60-style) on the same first closed-loop steps."""
    metrics, rows = {}, []
    for name, s in progress.each("cases", settings.cases.items()):
        medians = {}
        for shooting in ("multiple", "single"):
            log = run_pose(s, solver="reference", shooting=shooting, max_steps=settings.steps)
            times = log.solve_time_s
            medians[shooting] = float(np.median(times))
            rows.append({"case": name, "shooting": shooting, "n_robots": s.n_robots, "horizon": s.horizon,
                         "steps": int(times.size), "median_s": medians[shooting], "max_s": float(times.max()),
                         "first_s": float(times[0]), "iterations_median": float(np.median(log.iterations)),
                         "failures": log.failures})
            metrics[f"{name}_{shooting}_median_s"] = medians[shooting]
            metrics[f"{name}_{shooting}_failures"] = log.failures
        metrics[f"{name}_median_ratio"] = medians["single"] / medians["multiple"]
    table = pd.DataFrame(rows)
    return SimulationResult({c: table[c].to_numpy() for c in table.columns}, metrics)


def closed_loop_cost(s: PoseSettings, log: ClosedLoopLog) -> float:
    """The stage cost of Eq. (3.67) summed along the plant trajectory (how good the closed loop is)."""
    e = log.states[:-1] - np.array(s.goals)
    u = log.inputs
    return float(np.sum(e ** 2 * np.array(s.q_diag)) + np.sum(u ** 2 * np.array(s.r_diag)))


def simulate_timing(settings: TimingSettings) -> SimulationResult:
    """Reference (Algorithm 1, primal warm start) versus the other configurations (tuned IPOPT: dual warm
    start, adaptive mu, CPU cap; rti / sqp2: Gauss-Newton SQP with HPIPM, one or two QPs per sample).

    The configurations run alternately in the same process, ``repeats`` times each; the
    per-step time is the median over the repeats (a shared machine preempts single solves, a
    step's own cost is the same in every repeat), and a step counts as failed when it fails in
    most repeats (the sum over all repeats is kept too). Wall and CPU time are both kept; the
    claims read wall time. The quality check compares the closed loops: the largest position
    difference of the tuned plant trajectory from the reference one and both closed-loop costs.
    """
    metrics, rows, per_step = {}, [], {}
    solvers = settings.configurations
    for name, s in progress.each("cases", settings.cases.items()):
        runs: dict[str, list[ClosedLoopLog]] = {solver: [] for solver in solvers}
        for _ in progress.each("repeats", range(settings.repeats)):
            for solver in solvers:
                runs[solver].append(run_pose(s, solver=solver, cpu_fraction=settings.cpu_fraction,
                                             mu_init=settings.mu_init))
        medians = {}
        for solver in solvers:
            logs = runs[solver]
            steps = min(len(r.solve_time_s) for r in logs)
            times = np.median(np.stack([r.solve_time_s[:steps] for r in logs]), axis=0)  # per step, over repeats
            cpu = np.median(np.stack([r.cpu_time_s[:steps] for r in logs]), axis=0)
            iterations = logs[0].iterations
            after, cpu_after = times[1:], cpu[1:]
            # every failed or timed-out step of every repeat counts (the claims' predicate: a step that hits
            # the CPU cap is a failure); the steps that fail in most repeats are listed apart
            failed = np.stack([~r.success[:steps] for r in logs])
            failures_majority = int(np.sum(failed.sum(axis=0) * 2 > len(logs)))
            failures = int(sum(r.failures for r in logs))
            medians[solver] = float(np.median(after))
            statuses = sorted({str(x) for r in logs for x in r.status[~r.success]})
            failed_steps = "; ".join(f"repeat {i + 1}: " + ", ".join(f"k={k} ({r.iterations[k]} it, {r.status[k]})"
                                                                   for k in np.flatnonzero(~r.success))
                                     for i, r in enumerate(logs) if r.failures)
            row = {"scenario": name, "configuration": solver, "m": s.n_robots, "Ts [s]": s.ts_s, "Np": s.horizon,
                   "steps": steps, "repeats": settings.repeats, "first [ms]": 1e3 * times[0],
                   "median [ms]": 1e3 * medians[solver], "p95 [ms]": 1e3 * float(np.percentile(after, 95)),
                   "max [ms]": 1e3 * float(after.max()), "CPU median [ms]": 1e3 * float(np.median(cpu_after)),
                   "CPU max [ms]": 1e3 * float(cpu_after.max()),
                   "iterations (median)": float(np.median(iterations[1:])),
                   "iterations (max)": int(iterations[1:].max()),
                   "CPU per iteration [ms]": 1e3 * float(cpu_after.sum() / max(int(iterations[1:steps].sum()), 1)),
                   "failures (sum over repeats)": failures, "steps failing in most repeats": failures_majority,
                   "retried from rest": int(sum(int(r.retried.sum()) for r in logs)),
                   "failure statuses": ", ".join(statuses),
                   "median / Ts": float(medians[solver] / s.ts_s),
                   "p95 / Ts": float(np.percentile(after, 95) / s.ts_s),
                   "max / Ts": float(after.max() / s.ts_s), "CPU max / Ts": float(cpu_after.max() / s.ts_s),
                   "closed-loop cost": closed_loop_cost(s, logs[0])}
            rows.append(row)
            per_step[f"{name}_{solver}_solve_time_s"] = times
            per_step[f"{name}_{solver}_cpu_time_s"] = cpu
            per_step[f"{name}_{solver}_iterations"] = iterations
            metrics[f"{name}_{solver}_median_s"] = medians[solver]
            metrics[f"{name}_{solver}_max_over_ts"] = row["max / Ts"]
            metrics[f"{name}_{solver}_cpu_max_over_ts"] = row["CPU max / Ts"]
            metrics[f"{name}_{solver}_failures"] = failures
            metrics[f"{name}_{solver}_steps_failing_in_most_repeats"] = failures_majority
            metrics[f"{name}_{solver}_failed_steps"] = failed_steps
            metrics[f"{name}_{solver}_iterations_max"] = row["iterations (max)"]
            metrics[f"{name}_{solver}_closed_loop_cost"] = row["closed-loop cost"]
            metrics[f"{name}_{solver}_all_reached"] = bool(pose_metrics(s, logs[0])[0]["all_reached"])
            metrics[f"{name}_{solver}_p95_over_ts"] = row["p95 [ms]"] / 1e3 / s.ts_s
            metrics[f"{name}_{solver}_median_over_ts"] = medians[solver] / s.ts_s
        reference_states = runs["reference"][0].states
        reference_cost = metrics[f"{name}_reference_closed_loop_cost"]
        for solver, row in zip(solvers, rows[-len(solvers):]):
            states = runs[solver][0].states
            n = min(len(reference_states), len(states))
            deviation = float(np.linalg.norm(reference_states[:n, :, :2] - states[:n, :, :2], axis=2).max())
            row["max position deviation from reference [m]"] = deviation
            row["median speed-up vs reference"] = medians["reference"] / medians[solver]
            row["closed-loop cost / reference"] = row["closed-loop cost"] / reference_cost
            metrics[f"{name}_{solver}_median_speedup"] = row["median speed-up vs reference"]
            metrics[f"{name}_{solver}_cost_ratio"] = row["closed-loop cost / reference"]
            metrics[f"{name}_{solver}_max_position_deviation_m"] = deviation
        if "tuned" in solvers:      # the names of the first timing claims (tuned against the reference)
            metrics[f"{name}_max_position_deviation_m"] = metrics[f"{name}_tuned_max_position_deviation_m"]
            metrics[f"{name}_median_speedup"] = metrics[f"{name}_tuned_median_speedup"]
            metrics[f"{name}_cpu_median_speedup"] = (float(np.median(per_step[f"{name}_reference_cpu_time_s"][1:]))
                                                     / float(np.median(per_step[f"{name}_tuned_cpu_time_s"][1:])))
    table = pd.DataFrame(rows)
    arrays = {f"table_{i}": table[c].to_numpy() for i, c in enumerate(table.columns)}
    arrays["table_columns"] = np.array(table.columns, dtype=str)
    metrics["cpu_fraction"] = settings.cpu_fraction
    metrics["repeats"] = settings.repeats
    return SimulationResult({**arrays, **per_step}, metrics)


def random_swap(m: int, radius: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Starts evenly on a circle (random rotation and jitter), goals antipodal, headings towards the goal."""
    rng = np.random.default_rng(seed)
    angles = rng.uniform(0, 2 * np.pi) + 2 * np.pi * np.arange(m) / m + rng.uniform(-0.2, 0.2, m) * np.pi / m
    starts = np.column_stack([radius * np.cos(angles), radius * np.sin(angles), wrap_angle(angles + np.pi)])
    goals = np.column_stack([-starts[:, 0], -starts[:, 1], starts[:, 2]])
    return starts, goals


def circle_swap(m: int, radius: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Starts evenly on a circle (a seeded rotation, no jitter), goals antipodal, headings towards the goal."""
    angles = np.random.default_rng(seed).uniform(0, 2 * np.pi) + 2 * np.pi * np.arange(m) / m
    starts = np.column_stack([radius * np.cos(angles), radius * np.sin(angles), wrap_angle(angles + np.pi)])
    return starts, np.column_stack([-starts[:, 0], -starts[:, 1], starts[:, 2]])


SWAP_LAYOUTS = {"random": random_swap, "circle": circle_swap}
COLLISION_TOLERANCE_M = 0.01   # a pair closer than d_min - 1 cm between samples is a collision (the study's
                               # min-distance tolerance: Euler prediction vs exact plant, 6 mm per pair at Ts = 0.1 s)


def scale_case(s: PoseSettings, log: ClosedLoopLog) -> dict:
    """One swap's row: solve-time percentiles over the steps after the first (the offline cold start) and their
    ratios to Ts, the outcome, and the distance of every pair recomputed from the plant between samples."""
    metrics, _ = pose_metrics(s, log)
    ts = s.ts_s
    after = log.solve_time_s[1:] if log.solve_time_s.size > 1 else log.solve_time_s
    between = metrics["min_pairwise_distance_continuous_m"]   # the plant re-integrated in 10 pieces per Ts
    collision = bool(between < s.d_min_m - COLLISION_TOLERANCE_M)
    median, p99, worst = float(np.median(after)), float(np.percentile(after, 99)), float(after.max())
    return {"median_s": median, "p95_s": float(np.percentile(after, 95)), "p99_s": p99, "max_s": worst,
            "first_s": metrics["solve_time_first_s"], "median_over_ts": median / ts, "p99_over_ts": p99 / ts,
            "max_over_ts": worst / ts, "failures": metrics["failures"], "all_reached": metrics["all_reached"],
            "max_final_position_error_m": metrics["max_final_position_error_m"],
            "min_distance_m": metrics["min_pairwise_distance_m"], "min_distance_continuous_m": between,
            "collision": collision, "success": bool(metrics["all_reached"] and metrics["failures"] == 0
                                                   and not collision),
            "time_to_goal_s": metrics["time_to_goal_s"],
            "timeouts": int(np.sum(log.status == "Maximum_CpuTime_Exceeded")),
            "infeasible": int(np.sum(log.status == "Infeasible_Problem_Detected")),
            "rescued_steps": int(sum(str(x).startswith("Rescued_Soft") for x in log.status)),
            "iterations_median": float(np.median(log.iterations[1:])),
            "steps_over_half_ts": int(np.sum(after > ts / 2)), "steps": int(log.solve_time_s.size),
            "variables": (5 * s.horizon + 3) * s.n_robots, "distance_rows": s.horizon * s.n_robots * (s.n_robots - 1) // 2}


def _scale_targets(part: pd.DataFrame, prefix: str) -> dict:
    """The issue's targets over a set of cases: the worst case of each ratio, the success fraction, collisions."""
    return {f"{prefix}cases": int(len(part)), f"{prefix}success_fraction": float(part["success"].mean()),
            f"{prefix}median_over_ts_max": float(part["median_over_ts"].max()),
            f"{prefix}p95_over_ts_max": float((part["p95_s"] / part["ts_s"]).max()),
            f"{prefix}p99_over_ts_max": float(part["p99_over_ts"].max()),
            f"{prefix}max_over_ts_max": float(part["max_over_ts"].max()),
            f"{prefix}collisions": int(part["collision"].sum()),
            f"{prefix}all_reached_fraction": float(part["all_reached"].mean()),
            f"{prefix}failed_steps_max": int(part["failures"].max()),
            f"{prefix}max_final_position_error_m": float(part["max_final_position_error_m"].max()),
            f"{prefix}min_distance_continuous_m": float(part["min_distance_continuous_m"].min())}


def simulate_scale(settings: ScaleSettings) -> SimulationResult:
    """The engine on swaps of m robots (random and circle layouts, several seeds), every configuration:
    per-step solve time against Ts, success and collisions between samples. The targets are judged over the
    cases with m <= target_max_robots (worst case of each ratio, never a sum); larger m are reported only."""
    rows = []
    for layout, m, seed, configuration in progress.each("runs", settings.cases()):
        starts, goals = SWAP_LAYOUTS[layout](m, settings.radius_m, seed)
        run = dataclasses.replace(settings.base, starts=tuple(map(tuple, starts)), goals=tuple(map(tuple, goals)),
                                  max_duration_s=settings.max_duration_s, seed=seed)
        s = settings.run_settings(configuration, run)
        log = run_pose(s, cpu_fraction=settings.cpu_fraction)
        rows.append({"layout": layout, "m": m, "seed": seed, "configuration": configuration, "ts_s": s.ts_s,
                     **scale_case(s, log)})
    table = pd.DataFrame(rows)
    ts = settings.base.ts_s
    judged = table[table["m"] <= settings.target_max_robots]
    first = judged[judged["configuration"] == settings.configurations[0]]
    by_m = first.groupby("m")["median_s"].median()
    nan = float("nan")   # a sweep with no judged case of the first configuration (a what-if run of large m only)
    metrics = {"cases": int(len(table)), "ts_s": ts, "cpu_cap_s": settings.cpu_fraction * ts,
               "target_max_robots": settings.target_max_robots, "full_sweep": settings.full_sweep,
               "d_min_m": settings.base.d_min_m, "goal_position_tolerance_m": settings.base.goal_position_tolerance_m,
               "collision_tolerance_m": COLLISION_TOLERANCE_M, "largest_m": int(table["m"].max()),
               "success_fraction": float(first["success"].mean()) if len(first) else nan,   # the literal rows
               "median_ratio_largest_smallest": float(by_m.iloc[-1] / by_m.iloc[0]) if len(by_m) else nan,
               "largest_judged_m": int(by_m.index[-1]) if len(by_m) else -1}
    for configuration, part in judged.groupby("configuration"):
        metrics.update(_scale_targets(part, f"{configuration}_"))
        for layout, sub in part.groupby("layout"):
            metrics.update(_scale_targets(sub, f"{configuration}_{layout}_"))
    for (configuration, m), part in table.groupby(["configuration", "m"]):
        metrics[f"{configuration}_m{m}_median_s"] = float(part["median_s"].median())
        metrics[f"{configuration}_m{m}_success_fraction"] = float(part["success"].mean())
    return SimulationResult({c: table[c].to_numpy() for c in table.columns}, metrics)
