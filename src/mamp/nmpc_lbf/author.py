"""Replay of the author's Sec. 3.5 script ``src/nmpc_lbf.py`` (GitHub asalimil/NMPC-LBF) without ROS and Keras.

The script is a ROS 1 node (Python 2, Keras/TensorFlow, CasADi) for one TurtleBot3. A replay keeps its numbers,
its logic and its order of operations and swaps only the ROS I/O (the engine's exact unicycle plant, integrated
over the script's T, and the simulated LiDAR :mod:`mamp.robots.lidar`) and Keras (torch,
:class:`mamp.nmpc.learned.BarrierLearner`). What the script does, in its order:

1. before the loop: samples of the first scan with ``ns = 200`` per ray (:func:`~mamp.nmpc.learned.
   script_training_set`: grid ``linspace(0, d_max, ns)``, ray angles ``linspace(0, 2 pi, 72)``, label
   ``d_lidar - b - d`` with b = 0.15 m), 5000 full-batch Adam epochs (lr 0.01, MSE) of a 2-32-32-16-8-1 network
   with tanh on every node, the output included (Keras' Glorot-uniform start, zero biases, float32);
2. the NLP, built once: standard unicycle (lc = 0) with Euler steps of T = 0.05 s, N = 20, multiple shooting,
   cost ``sum_{k=0}^{N-1} ||X(k) - x_s||_Q^2 + ||U(k)||_R^2 + ||X(N) - x_s||_QF^2`` with R = diag(0.05, 0.05),
   the CBC ``grad h_hat(X(k)) . [v cos theta, v sin theta] + 0.1 h_hat(X(k)) >= 0`` (Eq. 3.98 with
   gamma(h) = beta h, h_hat at the axle point X(k)[0:2]) on k = 0..N/2 - 1 only, ``|x|, |y| <= 10``,
   ``|theta| <= 2 pi``, ``|v| <= 0.2``, ``|w| <= 0.75``, IPOPT with max_iter 100, acceptable_tol 1e-8,
   acceptable_obj_change_tol 1e-6 and its exact Hessian (the script sets no Hessian option);
3. each loop: samples of the current scan at the current odometry pose with ``ns = 50``, 30 epochs from the
   current weights (Adam's moments carried), the NLP solved from ``x0`` with the new weights, U(0) of
   ``sol['x']`` taken whatever IPOPT's status, ``x0 = Xr`` (the pose read *after* the solve, so the next solve
   starts from this loop's pose), the guess shifted (U(1..N-1), U(N-1); X(1..N), X(N-1)), U(0) published; then
   the stop test ``||Xr - x_s|| < 0.1`` on the 3-vector (heading included), after which zero is published.

Every defect of the script is a switch of :class:`AuthorLbfSettings` whose default is the script's behaviour:

- ``safe_test``: ``as_published`` (``d < d_lidar - b and d > d_lidar + b``, never true: every label lies in
  (-2b, 0)) or ``either_side`` (``or``: the samples off the band enter, before and beyond the return);
- ``empty_rays``: ``at_range`` (an empty ray reads d_max, so its band is a ring of unsafe labels at
  d_max - b .. d_max) or ``dropped`` (no samples from an empty ray);
- ``ray_angles``: ``linspace`` (``linspace(0, 2 pi, 72)`` counts 0 and 2 pi twice; ray r is placed at
  2 pi r / 71 while the sensor cast it at 2 pi r / 72) or ``scan`` (the sensor's own angles);
- ``terminal_weight``: ``as_published`` (the lines meant for QF write ``Q[0,0] = 5; Q[1,1] = 5; Q[2,2] = 0.05``:
  Q = diag(5, 5, 0.05) and QF = 0) or ``fixed`` (Q = ``q_diag`` = diag(2.5, 2.5, 0.05), QF = ``qf_diag``);
- ``state_delay``: ``previous`` (each solve starts from the pose read after the previous solve, one loop old)
  or ``current`` (the pose of this loop, which the samples already use);
- ``heading``: ``arcsin`` (2 arcsin(q_z) of the odometry quaternion, q_w >= 0: the heading wrapped to
  [-pi, pi], compared with the goal heading unwrapped) or ``continuous`` (the plant's heading);
- ``on_failure``, ``guess``: the engine's switches (:class:`mamp.nmpc.solver.SolverConfig`), ``iterate`` and
  ``script`` as the script does.

Not replayed, with the reason: ``time.sleep(T)`` is commented out, so the ROS loop runs as fast as it computes;
a replay has no wall clock, so one loop is one T of plant time. The script's goal list (five goals) is replaced by
the scenario's one goal; the run ends at the script's stop test or at the cap. The scenario's start is the
script's ``x0`` (the initial condition) and the first odometry pose. The robot's disc (for the clearance, which
the script never computes) is centred on the axle point the script controls.
"""

from __future__ import annotations

import copy
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost, SolverConfig
from mamp.nmpc.learned import (DTYPES, EMPTY_RAYS, OUTPUTS, RAY_ANGLES, SAFE_TESTS, BarrierLearner,
                               LearnedBarrierCbc, MlpLayout, label_field, linspace_ray_angles, mlp_numpy,
                               script_training_set)
from mamp.nmpc.ocp import EULER_UNICYCLE, TerminalCost
from mamp.nmpc.solver import GUESSES, ON_FAILURE
from mamp.nmpc_lbf.simulation import circles_seen_by, clearance_between_samples, clearances
from mamp.repro.author import ComparisonRow, ReplayPairing, ScriptDefect
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.repro.params import from_params, moving_obstacles, start_and_goal_poses, weight_diagonal
from mamp.repro.results import SimulationResult
from mamp.robots.lidar import LidarSpec
from mamp.robots.lidar import scan as lidar_scan
from mamp.robots.unicycle import heading_quaternion, step_exact

TERMINAL_WEIGHTS = ("as_published", "fixed")
STATE_DELAYS = ("previous", "current")
HEADINGS = ("arcsin", "continuous")
HESSIANS = ("exact", "limited-memory")



@dataclass(frozen=True)
class AuthorLbfSettings:
    """The replayed script on one scenario: its numbers, and its defects as switches (defaults: the script)."""

    script: str                      # the replayed file: "src/nmpc_lbf.py"
    starts: tuple                    # the script's x0 and first odometry pose, per robot (axle pose)
    goals: tuple                     # x_s per robot (the script's goal list replaced by one goal)
    obstacles: tuple                 # [x, y, r, vx, vy] (the world; the script's is Gazebo's)
    robot_radius_m: float            # the disc judged for clearance, about the axle point (the script has none)
    ts_s: float                      # T = 0.05
    horizon: int                     # N = 20
    cbc_steps: int                   # M = N / 2 = 10
    beta: float                      # 0.1 in "cbc = ... + 0.1*h"
    q_diag: tuple                    # the Q line: diag(2.5, 2.5, 0.05)
    qf_diag: tuple                   # the line meant for QF: diag(5, 5, 0.05)
    r_diag: tuple                    # R = diag(0.05, 0.05)
    terminal_weight: str             # "as_published": Q = the QF line's numbers, QF = 0; "fixed"
    v_max_mps: float                 # 0.2
    w_max_radps: float               # 0.75
    xy_bound_m: float                # 10
    theta_bound_rad: float           # 2 pi
    lidar_rays: int                  # numRays = 72
    lidar_range_m: float             # d_max = 1.5
    margin_m: float                  # bound = 0.15
    initial_samples: int             # ns = 200 before the loop
    n_samples: int                   # ns = 50 in the loop
    safe_test: str                   # "as_published" (never true) or "either_side"
    empty_rays: str                  # "at_range" (inf -> d_max) or "dropped"
    ray_angles: str                  # "linspace" (0 and 2 pi both) or "scan"
    hidden: tuple                    # 32-32-16-8
    output: str                      # "tanh" (the script's last Dense) or "affine"
    learning_rate: float             # Adam(lr=0.01)
    adam_epsilon: float              # Keras' 1e-7
    initial_epochs: int              # 5000
    epochs_per_step: int             # 30
    dtype: str                       # Keras' float32
    ipopt_max_iter: int              # 100
    hessian: str                     # "exact" (IPOPT's default; the script sets none)
    on_failure: str                  # "iterate": sol['x'] applied whatever the status
    guess: str                       # "script": X(1..N), X(N-1)
    state_delay: str                 # "previous": x0 = Xr read after the solve
    heading: str                     # "arcsin": 2 asin(q_z)
    stop_tolerance: float            # ||Xr - x_s|| < 0.1 (3-vector)
    goal_tolerance_m: float          # Algorithm 6's e_ref on the position (our time-to-goal metric)
    max_duration_s: float            # cap (chosen)
    seed: int
    substeps: int                    # clearance recomputed this many times per T
    heldout_points: int              # held-out points per step for the learned barrier's error
    delta_m: float                   # delta of Eq. 3.101 for the error against the text's field (0.2)

    def __post_init__(self) -> None:
        starts, goals = start_and_goal_poses(self.starts, self.goals)
        object.__setattr__(self, "starts", starts)
        object.__setattr__(self, "goals", goals)
        object.__setattr__(self, "obstacles", moving_obstacles(self.obstacles))
        for name in ("robot_radius_m", "ts_s", "beta", "v_max_mps", "w_max_radps", "xy_bound_m", "theta_bound_rad",
                     "lidar_range_m", "margin_m", "learning_rate", "adam_epsilon", "stop_tolerance",
                     "goal_tolerance_m", "max_duration_s", "delta_m"):
            require_positive(name, getattr(self, name))
        for name, low in (("horizon", 1), ("cbc_steps", 1), ("lidar_rays", 2), ("initial_samples", 2),
                          ("n_samples", 2), ("initial_epochs", 0), ("epochs_per_step", 1), ("ipopt_max_iter", 1),
                          ("seed", 0), ("substeps", 1), ("heldout_points", 1)):
            require_int_at_least(name, getattr(self, name), low)
        if self.cbc_steps > self.horizon:
            raise ParameterError(f"cbc_steps = {self.cbc_steps} exceeds the horizon {self.horizon}")
        object.__setattr__(self, "q_diag", weight_diagonal("q_diag", self.q_diag, 3, False))
        object.__setattr__(self, "qf_diag", weight_diagonal("qf_diag", self.qf_diag, 3, False))
        object.__setattr__(self, "r_diag", weight_diagonal("r_diag", self.r_diag, 2, True))
        object.__setattr__(self, "hidden", tuple(int(h) for h in self.hidden))
        for name, allowed in (("terminal_weight", TERMINAL_WEIGHTS), ("safe_test", SAFE_TESTS),
                              ("empty_rays", EMPTY_RAYS), ("ray_angles", RAY_ANGLES), ("output", OUTPUTS),
                              ("dtype", DTYPES), ("hessian", HESSIANS), ("on_failure", ON_FAILURE),
                              ("guess", GUESSES), ("state_delay", STATE_DELAYS), ("heading", HEADINGS)):
            if getattr(self, name) not in allowed:
                raise ParameterError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        MlpLayout(self.hidden, output=self.output)

    @property
    def layout(self) -> MlpLayout:
        return MlpLayout(self.hidden, output=self.output)

    @property
    def lidar(self) -> LidarSpec:
        return LidarSpec(self.lidar_rays, self.lidar_range_m, 0.0)

    @property
    def max_steps(self) -> int:
        return int(round(self.max_duration_s / self.ts_s))

    @property
    def obstacle_array(self) -> np.ndarray:
        return np.array(self.obstacles, dtype=float).reshape(-1, 5)


def author_lbf_from_params(params: Mapping[str, Any]) -> AuthorLbfSettings:
    return from_params(AuthorLbfSettings, dict(params))


def effective_weights(s: AuthorLbfSettings) -> tuple[np.ndarray, np.ndarray]:
    """Q and QF of the NLP (the cost of Eq. 3.96 with a terminal term).

    The script: ``Q = zeros; Q[0,0] = 2.5; Q[1,1] = 2.5; Q[2,2] = 0.05`` then ``QF = zeros; Q[0,0] = 5;
    Q[1,1] = 5; Q[2,2] = 0.05``: the second line writes Q, so Q = diag(5, 5, 0.05) and QF = 0
    (``terminal_weight="as_published"``); ``"fixed"`` gives Q = ``q_diag`` and QF = ``qf_diag``.
    """
    if s.terminal_weight == "as_published":
        return np.diag(s.qf_diag), np.zeros((3, 3))
    return np.diag(s.q_diag), np.diag(s.qf_diag)


def measured_pose(state: np.ndarray, heading: str) -> np.ndarray:
    """The odometry pose the script reads: ``[x, y, 2 arcsin(q_z)]`` with the quaternion of the heading taken
    with q_w >= 0 (``heading="arcsin"``: the heading wrapped to [-pi, pi]), or the plant's own heading."""
    state = np.asarray(state, dtype=float).reshape(3)
    if heading == "continuous":
        return state.copy()
    qz, qw = heading_quaternion(state[2])
    if qw < 0:
        qz = -qz
    return np.array([state[0], state[1], 2.0 * np.arcsin(np.clip(qz, -1.0, 1.0))])


def script_nlp(s: AuthorLbfSettings) -> NmpcController:
    """The script's NLP, built once: Euler unicycle, N, the cost with Q/QF as the script leaves them, the CBC on
    k = 0..M-1 with a tanh output, the bounds, and its IPOPT options (exact Hessian unless switched)."""
    q, qf = effective_weights(s)
    costs = [QuadraticCost(q, np.diag(s.r_diag))]
    if np.any(qf):
        costs.append(TerminalCost(qf))
    spec = OcpSpec(
        n_agents=1, horizon=s.horizon, dt=s.ts_s, costs=tuple(costs),
        constraints=(LearnedBarrierCbc(s.layout, steps=s.cbc_steps, form="continuous"),),
        dynamics=EULER_UNICYCLE,
        state_lower=(-s.xy_bound_m, -s.xy_bound_m, -s.theta_bound_rad),
        state_upper=(s.xy_bound_m, s.xy_bound_m, s.theta_bound_rad),
        input_lower=(-s.v_max_mps, -s.w_max_radps), input_upper=(s.v_max_mps, s.w_max_radps),
    )
    ipopt = {"max_iter": s.ipopt_max_iter, "acceptable_tol": 1e-8, "acceptable_obj_change_tol": 1e-6}
    if s.hessian != "exact":
        ipopt["hessian_approximation"] = s.hessian
    return NmpcController(spec, SolverConfig("author_lbf", ipopt, on_failure=s.on_failure, guess=s.guess))


def _samples(s: AuthorLbfSettings, pose: np.ndarray, sc, n_samples: int):
    return script_training_set(pose, sc.ranges, sc.angles, s.lidar_range_m, n_samples, s.margin_m,
                               s.safe_test, s.empty_rays, s.ray_angles)


def heldout_errors(s: AuthorLbfSettings, weights: np.ndarray, pose: np.ndarray, centres: np.ndarray,
                   radii: np.ndarray, rng: np.random.Generator) -> tuple[float, float, float, float]:
    """Max and RMS of (field - h_hat) on held-out points of the sensing disc (Eq. 3.106): against the script's
    own label as a field (``d_lidar - b - rho``) and against Eq. 3.101's (``|rho - d_lidar| - delta``)."""
    angle = rng.uniform(0, 2 * np.pi, s.heldout_points)
    rho = rng.uniform(0, s.lidar_range_m, s.heldout_points)
    points = pose[:2] + rho[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    h_hat, _ = mlp_numpy(s.layout, weights, points)
    own = label_field(points, pose, centres, radii, s.lidar_range_m, s.margin_m, "script") - h_hat
    text = label_field(points, pose, centres, radii, s.lidar_range_m, s.delta_m, "eq_3_101") - h_hat
    return (float(np.abs(own).max()), float(np.sqrt(np.mean(own ** 2))),
            float(np.abs(text).max()), float(np.sqrt(np.mean(text ** 2))))


def run_author(s: AuthorLbfSettings) -> SimulationResult:
    """The script on every robot of the scenario (one node per robot, each with its own scan and odometry)."""
    m, K, obstacles = len(s.starts), s.max_steps, s.obstacle_array
    base = script_nlp(s)
    nlps = [copy.copy(base) for _ in range(m)]
    for nlp in nlps:
        nlp.reset()
    learners = [BarrierLearner(s.layout, s.learning_rate, None, s.seed + 1000 * i, s.dtype, s.adam_epsilon)
                for i in range(m)]
    heldout = [np.random.default_rng([s.seed, 2, i]) for i in range(m)]
    goals = np.array(s.goals)
    x = np.array(s.starts, dtype=float)                 # plant (axle) poses
    x0 = np.array([measured_pose(p, s.heading) for p in x])  # the script's x0: the initial condition
    done = np.zeros(m, dtype=bool)                      # the script's stop test has held
    stop_at, reached_at = np.full(m, np.nan), np.full(m, np.nan)
    states, inputs = [x.copy()], []
    rec = {k: np.full((K, m), np.nan) for k in ("success", "iterations", "solve_s", "train_s", "samples",
                                                "safe", "label_min", "label_max", "sigma", "rmse", "sigma101",
                                                "rmse101", "loss", "h_robot")}
    active = np.zeros((K, m), dtype=bool)
    first: dict[str, np.ndarray] = {}
    initial_train_s = np.zeros(m)
    for k in range(K):
        t = k * s.ts_s
        near = np.linalg.norm(x[:, :2] - goals[:, :2], axis=1) < s.goal_tolerance_m
        reached_at[near & np.isnan(reached_at)] = t
        if done.all():
            break
        u = np.zeros((m, 2))
        for i in np.flatnonzero(~done):
            centres, radii = circles_seen_by(i, obstacles, t, x, s.robot_radius_m)
            sc = lidar_scan(x[i], s.lidar, centres, radii)
            xr = measured_pose(x[i], s.heading)           # Xr (callback_odom)
            if k == 0:                                    # before the loop: ns = 200, 5000 epochs
                init = _samples(s, xr, sc, s.initial_samples)
                tic = time.perf_counter()
                learners[i].fit(init.x, init.h, s.initial_epochs)
                initial_train_s[i] = time.perf_counter() - tic
                if i == 0:
                    first = {"first_ranges": sc.ranges, "first_x": init.x, "first_h": init.h, "first_safe": init.safe,
                             "first_ray": init.ray, "first_distance": init.distance}
                rec_init = init
            smp = _samples(s, xr, sc, s.n_samples)        # the loop: ns = 50, 30 epochs
            tic = time.perf_counter()
            loss = learners[i].fit(smp.x, smp.h, s.epochs_per_step)
            rec["train_s"][k, i] = time.perf_counter() - tic
            weights = learners[i].weights()
            start = x0[i] if s.state_delay == "previous" else xr
            sol = nlps[i].solve(start[None], {"x_ref": goals[i], "beta": np.array([s.beta]), "mlp_weights": weights})
            u[i] = sol.u[0]
            x0[i] = xr                                    # x0 = Xr, after the solve
            labels = np.concatenate([smp.h, rec_init.h]) if k == 0 else smp.h
            safe = int(smp.safe.sum() + (rec_init.safe.sum() if k == 0 else 0))
            errs = heldout_errors(s, weights, x[i], centres, radii, heldout[i])
            h_robot = float(mlp_numpy(s.layout, weights, x[i][None, :2])[0][0])   # h_hat at the robot (the CBC's k = 0)
            for key, value in (("success", sol.success), ("iterations", sol.iterations),
                               ("solve_s", sol.solve_time_s), ("samples", len(smp.h)), ("safe", safe),
                               ("label_min", labels.min() if labels.size else np.nan),
                               ("label_max", labels.max() if labels.size else np.nan), ("sigma", errs[0]),
                               ("rmse", errs[1]), ("sigma101", errs[2]), ("rmse101", errs[3]), ("loss", loss),
                               ("h_robot", h_robot)):
                rec[key][k, i] = value
            active[k, i] = True
            if np.linalg.norm(xr - goals[i]) < s.stop_tolerance:   # the script's stop test, then zero published
                done[i], stop_at[i], u[i] = True, t, 0.0
        inputs.append(u)
        x = step_exact(x, u, s.ts_s)
        states.append(x.copy())
    else:
        near = np.linalg.norm(x[:, :2] - goals[:, :2], axis=1) < s.goal_tolerance_m
        reached_at[near & np.isnan(reached_at)] = K * s.ts_s
    n = len(inputs)
    states_a = np.stack(states)
    inputs_a = np.stack(inputs) if n else np.zeros((0, m, 2))
    act = active[:n]
    rec = {key: value[:n] for key, value in rec.items()}
    obs, rr = clearance_between_samples(states_a, inputs_a, obstacles, s.ts_s, s.robot_radius_m, step_exact,
                                        s.substeps)
    metrics = author_metrics(s, states_a, reached_at, stop_at, obs, rr, act, rec, first, initial_train_s)
    arrays = {"t": np.arange(len(states_a)) * s.ts_s, "states": states_a, "inputs": inputs_a, "active": act,
              "reached_at": reached_at, "stop_at": stop_at, "clearance_obstacle": obs, "clearance_robot": rr,
              "goals": goals, "starts": np.array(s.starts), "obstacles": obstacles,
              **{f"step_{key}": value for key, value in rec.items()}, **first}
    return SimulationResult(arrays, metrics, trajectory_table(arrays["t"], states_a))


def _finite(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def author_metrics(s: AuthorLbfSettings, states: np.ndarray, reached_at: np.ndarray, stop_at: np.ndarray,
                   obs: np.ndarray, rr: np.ndarray, active: np.ndarray, rec: Mapping[str, np.ndarray],
                   first: Mapping[str, np.ndarray], initial_train_s: np.ndarray) -> dict:
    """The replay's numbers: goal, clearance between samples, the script's labels and its weights, solver."""
    goals = np.array(s.goals)
    final = np.linalg.norm(states[-1, :, :2] - goals[:, :2], axis=1)
    min_obs = float(obs.min()) if obs.size else float("inf")
    min_rr = float(rr.min()) if rr.size else float("inf")
    q, qf = effective_weights(s)
    placed = linspace_ray_angles(s.lidar_rays) if s.ray_angles == "linspace" else s.lidar.angles
    directions = len(np.unique(np.round(np.column_stack([np.cos(placed), np.sin(placed)]), 9), axis=0))
    empty = first["first_ranges"] >= s.lidar_range_m
    ring = np.isin(first["first_ray"], np.flatnonzero(empty))
    a = active
    duration = float((len(states) - 1) * s.ts_s)

    def stat(fn, key):
        v = rec[key][a]
        v = v[np.isfinite(v)]
        return float(fn(v)) if v.size else float("nan")
    return {
        "script": s.script, "n_robots": len(s.starts), "lidar_rays": s.lidar_rays, "margin_m": s.margin_m,
        "safe_test": s.safe_test, "empty_rays": s.empty_rays, "ray_angles": s.ray_angles,
        "terminal_weight": s.terminal_weight, "state_delay": s.state_delay, "heading": s.heading,
        "hidden": "-".join(str(h) for h in (2, *s.hidden, 1)), "output": s.output,
        "all_reached": bool(np.all(np.isfinite(reached_at))),
        # never reached (or never stopped): the run's duration, so the number stays finite; all_reached says which
        "time_to_goal_s": float(np.nanmax(reached_at)) if np.all(np.isfinite(reached_at)) else duration,
        "script_stop_time_s": float(np.nanmax(stop_at)) if np.all(np.isfinite(stop_at)) else duration,
        "script_stopped": bool(np.all(np.isfinite(stop_at))),
        "max_final_distance_m": float(final.max()),
        "min_clearance_m": _finite(min(min_obs, min_rr)),
        "min_obstacle_clearance_m": _finite(min_obs), "min_robot_clearance_m": _finite(min_rr),
        "collision": bool(min(min_obs, min_rr) < 0),
        "duration_s": duration,
        "heading_turned_rad": float(np.abs(np.diff(states[:, :, 2], axis=0)).sum(axis=0).max()) if len(states) > 1
        else 0.0,
        "h_hat_at_robot_max": stat(np.max, "h_robot"), "h_hat_at_robot_median": stat(np.median, "h_robot"),
        "steps": int(a.sum()),
        "failures": int(np.sum(a & (rec["success"] == 0))),
        "iterations_median": stat(np.median, "iterations"),
        "solve_time_median_s": stat(np.median, "solve_s"),
        "train_time_median_s": stat(np.median, "train_s"),
        "initial_training_s": float(initial_train_s.max()),
        "first_scan_rays": int(empty.size), "first_scan_empty_rays": int(empty.sum()),
        "ring_inner_m": _finite(first["first_distance"][ring].min()) if ring.any() else None,
        "ring_outer_m": _finite(first["first_distance"][ring].max()) if ring.any() else None,
        "ray_directions": int(directions),
        "label_min": stat(np.min, "label_min"), "label_max": stat(np.max, "label_max"),
        "safe_samples": int(np.nansum(rec["safe"][a])),
        "samples_median": stat(np.median, "samples"),
        "stage_q_xy": float(q[0, 0]), "stage_q_theta": float(q[2, 2]), "terminal_q_max": float(np.abs(qf).max()),
        "sigma_h_median_m": stat(np.median, "sigma"), "rmse_h_median_m": stat(np.median, "rmse"),
        "eq101_sigma_h_median_m": stat(np.median, "sigma101"), "eq101_rmse_h_median_m": stat(np.median, "rmse101"),
    }


def trajectory_table(t: np.ndarray, states: np.ndarray) -> pd.DataFrame:
    m = states.shape[1]
    return pd.DataFrame({"t": np.repeat(t, m), "agent": np.tile([f"robot_{i + 1}" for i in range(m)], len(t)),
                         "x": states[:, :, 0].ravel(), "y": states[:, :, 1].ravel(), "theta": states[:, :, 2].ravel()})


def simulate_author(s: AuthorLbfSettings) -> SimulationResult:
    return run_author(s)


# ---- the script's defects, and what the report sets beside the replay (issue 27; mamp.repro.author) ----

#: Every defect of the script, with the switch of :class:`AuthorLbfSettings` whose registered value is the script's.
SCRIPT_DEFECTS: tuple[ScriptDefect, ...] = (
    ScriptDefect(
        "safe_test", value="as_published",
        script="a sample is safe when Ds < d - b and Ds > d + b: never true for b > 0",
        text="Eq. 3.100-3.101 and Algorithm 7: every sample of every ray, each labelled by its distance from the "
             "return (switch value either_side: the samples off the band enter)",
        effect="No sample is ever labelled safe (claim nmpc_lbf.author_sc1.no_safe_sample: author_sc1:safe_samples) "
               "and every label lies in (-2b, 0] (claim nmpc_lbf.author_sc1.labels_in_band): the network's zero "
               "level is not a learned boundary."),
    ScriptDefect(
        "empty_rays", value="at_range",
        script="an empty ray reads d_max, so its band is a ring of unsafe labels at d_max - b .. d_max",
        text="Eq. 3.101 with the clipped range reads an empty ray as d_max too (errata: the unsafe ring at the "
             "edge of the range); the text does not say to drop it",
        effect="Unsafe labels all round the robot at the edge of its range (claim nmpc_lbf.author_sc1.unsafe_ring; "
               "author_sc1:first_scan_empty_rays of the first scan's rays are empty)."),
    ScriptDefect(
        "ray_angles", value="linspace",
        script="Angles = linspace(0, 2 pi, 72): 0 and 2 pi both, so ray r is placed at 2 pi r / 71 while the sensor "
               "cast it at 2 pi r / 72",
        text="the scan's own ray angles (the text gives no R)",
        effect="Fewer directions than rays (claim nmpc_lbf.author_sc1.ray_directions: author_sc1:ray_directions); "
               "a sample is placed further off its ray the higher its index."),
    ScriptDefect(
        "terminal_weight", value="as_published",
        script="the lines meant for QF write Q[0,0] = 5; Q[1,1] = 5; Q[2,2] = 0.05: Q = diag(5, 5, 0.05) and QF "
               "stays 0, where its Q line says diag(2.5, 2.5, 0.05)",
        text="Eq. 3.96 with Sec. 3.5.2's Q = diag(5, 5, 0.05) and no terminal term",
        effect="The NLP has the text's stage weight and no terminal weight, not the script's intended ones (claims "
               "nmpc_lbf.author_sc1.stage_weight_overwritten: author_sc1:stage_q_xy, "
               "nmpc_lbf.author_sc1.terminal_weight_zero: author_sc1:terminal_q_max)."),
    ScriptDefect(
        "state_delay", value="previous",
        script="x0 = Xr after the solve: each solve starts from the pose read after the previous solve, one loop "
               "old, while the samples use this loop's pose",
        text="Eq. 3.105 predicts from the robot's current state",
        effect="Every plan starts one T behind the robot (tests/test_nmpc_lbf_author.py::"
               "test_each_solve_starts_from_the_pose_read_after_the_previous_solve); not run apart."),
    ScriptDefect(
        "heading", value="arcsin",
        script="thr = 2 arcsin(qz) (the heading wrapped to [-pi, pi] for q_w >= 0), compared unwrapped with the goal "
               "heading in the cost and the stop test",
        text="the text says nothing on wrapping (ours: the plant's continuous heading)",
        effect="At sc1's goal heading pi the read heading jumps by 2 pi and the cost asks for a full turn: the "
               "replay does not reach the goal within its cap (claim nmpc_lbf.author_sc1.time_to_goal: "
               "author_sc1:all_reached, author_sc1:heading_turned_rad)."),
    ScriptDefect(
        "on_failure", value="iterate",
        script="U(0) of sol['x'] applied whatever IPOPT's status",
        text="no rule for a failed solve (ours: the engine's fallback, the last successful plan's next input)",
        effect="Only where a solve fails (author_sc1:failures)."),
    ScriptDefect(
        "guess", value="script",
        script="X0 = [X(1..N), X(N-1)], u0 = [U(1..N-1), U(N-1)]: the previous solution shifted, X(0)'s guess the "
               "previous X(1)",
        text="no warm start stated (ours: the shift with X(0) = the measured state)",
        effect="Only IPOPT's start; with max_iter 100 it can move where a solve stops. Not run apart."),
)

#: Replayed scenario -> the text's method on the same problem and the repair.
REPLAYS: dict[str, ReplayPairing] = {
    # config: author_sc1 is "replayed on Scenario 1": sc1's start, goal and obstacles, where sc1 runs the text's
    # method (Eq. 3.105, Eq. 3.101's label). sc1_script_label takes some of the script's choices but is not a repair
    # of its defects; no registered run switches them off, so no repair.
    "author_sc1": ReplayPairing(
        ours="sc1", repair=None,
        why="sc1: the text's method (Eq. 3.105 with Eq. 3.101's label) from the same start to the same goal among "
            "the same obstacles. No registered run switches the script's defects off (sc1_script_label takes some "
            "of its choices, not its fixes), so no repair."),
}

#: Where the table's rows are: author_metrics and run_metrics (nmpc_lbf.simulation).
COMPARISON_ROWS: tuple[ComparisonRow, ...] = (
    ComparisonRow("final error", "distance of the robot from its goal position at the end [m]",
                  replay="max_final_distance_m", ours="max_final_distance_m"),
    ComparisonRow("closest approach", "smallest clearance to an obstacle or a robot, between samples [m]",
                  replay="min_clearance_m", ours="min_clearance_m"),
    ComparisonRow("cost", "", absent="not recorded by the study"),
    ComparisonRow("failed solves", "IPOPT returns without success",
                  replay="failures", ours="failures"),
    ComparisonRow("CPU ratio", "", absent="not recorded: the study times its solves in wall time (next row)"),
    ComparisonRow("solve-time ratio", "median wall time of an NLP solve, over ours",
                  ours="solve_time_median_s", ratio=True),
    ComparisonRow("reached", "the robot came within e_ref of its goal", replay="all_reached", ours="all_reached"),
    ComparisonRow("time to goal", "first time within e_ref of the goal [s] (never: the replay gives its duration, "
                  "ours nan)", replay="time_to_goal_s", ours="time_to_goal_s"),
)
