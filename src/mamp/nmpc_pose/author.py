"""Replays of the author's Sec. 3.3 scripts (``fourth_scenario.py``, ``fifth_scenario.py``, ``sixth_scenario.py``).

The scripts (GitHub asalimil/Nonlinear-MPC-for-collision-free-and-deadlock-free-navigation-of-multiple-
nonholonomic-mobile-robots, ``AllScripts/``) are ROS 1 nodes: they read odometry, solve the NLP with CasADi and
IPOPT, and publish velocity commands. A replay keeps their numbers and their logic and swaps only the ROS I/O
for the engine's exact unicycle plant, integrated over the script's Ts. What a script does, in its order:

1. the NLP: Euler model (Eq. 3.57), cost ``sum_{k=0}^{N-1} ||X(k) - X_ref||_Q^2 + ||U(k)||_R^2`` (Eq. 3.67) with
   Q = diag(1, 5, 0.1), R = diag(0.5, 0.05) per robot (Eq. 3.79), X(0) = the measured state, bounds ``|x|, |y| <= 10``,
   ``|v| <= 0.22``, ``|w| <= 2.84``, and the squared pair distances >= d_min^2 on ``X[:, k]`` for k = 0..N-1;
2. IPOPT with Algorithm 1's options (max_iter 2000, acceptable_tol 1e-8, acceptable_obj_change_tol 1e-6),
   primal guess only; the first guess is the start repeated with zero inputs;
3. while ``||x0 - xs|| > delta``: solve, take U(0) of ``sol['x']`` whatever IPOPT's status, read the odometry
   (heading ``2 arcsin(qz)``), publish U(0); the next guess is the solution shifted: inputs U(1..N-1), U(N-1)
   and states X(1..N), X(N-1).

Every deviation of a script from the text (Eq. 3.69) or from this engine is a switch of :class:`AuthorSettings`
whose default is the script's behaviour:

- ``distance_stages``: ``current`` (script: rows on X(0)..X(N-1), so a measured pair inside d_min makes the NLP
  infeasible at once and X(N) is free) or ``next`` (Eq. 3.69: rows on x(k+1), X(1)..X(N));
- ``heading``: ``arcsin`` (script: the odometry heading 2 arcsin(qz), in [-pi, pi] for a quaternion with
  qw >= 0, compared with the goal heading unwrapped, in the cost and in the stop test) or ``continuous``
  (the plant's heading, as our runs measure it);
- ``on_failure``: ``iterate`` (script: a failed solve's iterate is applied) or ``fallback`` (the engine: the
  last successful plan's next input);
- ``guess``: ``script`` (X(0) of the guess is the previous X(1), the tail X(N-1)) or ``measured`` (Algorithm 3
  as the engine reads it: X(0) = measured state, the tail X(N)).

Not replayed, with the reason: ``time.sleep(T)`` is commented out in every script, so the ROS loop runs as
fast as IPOPT returns and reads the odometry before it publishes; a replay has no wall clock, so one loop is
one Ts of plant time and the measurement is taken after the step. The scripts' constant rows ``3.5 >= d_min^2``
(M of them, no variable in them), the interleaved row order and the ``+-10`` bound on X(0) (= the measured
state, inside it) do not change the NLP's solution.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.nmpc import (ClosedLoopLog, NmpcController, OcpSpec, PairwiseDistance, QuadraticCost, reference_config,
                       run_closed_loop)
from mamp.nmpc.ocp import DISTANCE_STAGES, EULER_UNICYCLE
from mamp.nmpc_pose.settings import PoseSettings, pose_from_params
from mamp.nmpc_pose.simulation import nmpc_parameters, pose_metrics, run_pose, state_error_norm, trajectory_table
from mamp.repro import progress
from mamp.repro.author import ComparisonRow, ReplayPairing, ScriptDefect
from mamp.repro.errors import ConfigError, ParameterError
from mamp.repro.results import SimulationResult
from mamp.robots.unicycle import wrap_angle

HEADINGS = ("arcsin", "continuous")
ON_FAILURE = ("iterate", "fallback")
GUESSES = ("script", "measured")
AUTHOR_KEYS = ("script", "distance_stages", "heading", "on_failure", "guess", "compare_reference")


@dataclass(frozen=True)
class AuthorSettings:
    """One replayed script: its problem (``problem``, the script's numbers) and its defects as switches."""

    script: str                      # the replayed file, e.g. "AllScripts/fourth_scenario.py"
    problem: PoseSettings            # starts x0, goals xs, T, N, Q, R, bounds, dmin, delta of the script
    distance_stages: str = "current"   # script: rows on X(0)..X(N-1); "next": Eq. 3.69's x(k+1)
    heading: str = "arcsin"            # script: 2 arcsin(qz) in [-pi, pi], compared unwrapped; "continuous"
    on_failure: str = "iterate"        # script: apply the failed iterate; "fallback": the engine's fallback
    guess: str = "script"              # script: shifted guess X(1..N), X(N-1); "measured": Algorithm 3 (engine)
    compare_reference: bool = True     # also run our reference configuration (run_pose) on the same problem

    def __post_init__(self) -> None:
        for name, value, allowed in (("distance_stages", self.distance_stages, DISTANCE_STAGES),
                                     ("heading", self.heading, HEADINGS), ("on_failure", self.on_failure, ON_FAILURE),
                                     ("guess", self.guess, GUESSES)):
            if value not in allowed:
                raise ParameterError(f"{name} must be one of {allowed}, got {value!r}")
        p = self.problem
        if p.solver != "reference" or p.shooting != "multiple" or p.prediction != "euler":
            raise ParameterError("a script replay solves the multiple-shooting NLP with the Euler model and "
                                 f"Algorithm 1's IPOPT options: solver reference, shooting multiple, prediction "
                                 f"euler, got {p.solver}, {p.shooting}, {p.prediction}")
        if (p.terminal_weight, p.soft_distance_weight, p.stall_window_s, p.d_min_margin_m) != (0, 0, 0, 0):
            raise ParameterError("the scripts have no terminal cost, soft rows, stall detector or d_min margin: "
                                 "terminal_weight, soft_distance_weight, stall_window_s, d_min_margin_m must be 0")
        if not isinstance(self.compare_reference, bool):
            raise ParameterError(f"compare_reference must be true or false, got {self.compare_reference!r}")


def author_from_params(params: Mapping[str, Any]) -> AuthorSettings:
    """The flat config entry: every pose key of the script's problem plus the switches (AUTHOR_KEYS)."""
    params = dict(params)
    params.pop("kind", None)
    missing = sorted(set(AUTHOR_KEYS) - set(params))
    if missing:
        raise ConfigError(f"missing parameter(s) {missing} for AuthorSettings")
    switches = {key: params.pop(key) for key in AUTHOR_KEYS}
    return AuthorSettings(problem=pose_from_params(params), **switches)


def odometry_heading(theta: np.ndarray) -> np.ndarray:
    """The scripts' heading ``2 arcsin(qz)`` of the odometry quaternion of a yaw ``theta``.

    With the quaternion in its usual form (qw = cos(theta'/2) >= 0 for theta' = theta wrapped to (-pi, pi],
    qz = sin(theta'/2)) this is theta wrapped to [-pi, pi]: a heading that turns past +-pi jumps by 2 pi.
    """
    wrapped = wrap_angle(np.asarray(theta, dtype=float))
    return 2.0 * np.arcsin(np.sin(wrapped / 2.0))


def measure_odometry(state: np.ndarray) -> np.ndarray:
    """The measured poses (m, 3) the scripts read: positions as they are, heading by :func:`odometry_heading`."""
    out = np.array(state, dtype=float)
    out[:, 2] = odometry_heading(out[:, 2])
    return out


def script_spec(s: AuthorSettings) -> OcpSpec:
    """The scripts' NLP in the engine's pieces (see the module docstring, item 1)."""
    p = s.problem
    constraints = (PairwiseDistance(stages=s.distance_stages),) if p.n_robots > 1 else ()
    return OcpSpec(
        n_agents=p.n_robots, horizon=p.horizon, dt=p.ts_s,
        costs=(QuadraticCost(np.diag(p.q_diag), np.diag(p.r_diag)),), constraints=constraints,
        state_lower=(-p.xy_bound_m, -p.xy_bound_m, -np.inf), state_upper=(p.xy_bound_m, p.xy_bound_m, np.inf),
        input_lower=(-p.v_max_mps, -p.w_max_radps), input_upper=(p.v_max_mps, p.w_max_radps),
        shooting="multiple", dynamics=EULER_UNICYCLE,
    )


def script_controller(s: AuthorSettings) -> NmpcController:
    """IPOPT with Algorithm 1's options (the scripts' ``opts``), the scripts' failure handling and guess."""
    config = dataclasses.replace(reference_config(), name="script", on_failure=s.on_failure, guess=s.guess)
    return NmpcController(script_spec(s), config)


def run_script(s: AuthorSettings, max_steps: int | None = None) -> ClosedLoopLog:
    """The script's while loop against the exact plant: stop when ``||x0 - xs|| <= delta`` (measured) or at the cap.

    Its stop test reads the measured state (with ``heading = arcsin`` the odometry heading), as the script's
    ``LA.norm(x0 - xs) > delta`` does.
    """
    p = s.problem
    controller = script_controller(s)
    goals = np.array(p.goals)
    parameters = nmpc_parameters(p)
    measure = measure_odometry if s.heading == "arcsin" else None

    def stop(measured: np.ndarray) -> bool:
        return bool(state_error_norm(measured[None], goals)[0] <= p.stop_state_norm)

    steps = max_steps or p.max_steps
    with progress.track("script steps", steps, bounded=True) as tracker:

        def parameters_at(k: int) -> dict[str, np.ndarray]:
            tracker.at(k)
            return parameters

        return run_closed_loop(controller, np.array(p.starts), parameters_at, steps, plant=p.plant, stop=stop,
                               noise_std=p.odometry_noise_std, seed=p.seed, measure=measure)


def wrapped_cost(p: PoseSettings, log: ClosedLoopLog) -> float:
    """Eq. (3.67)'s stage cost summed along the plant, heading errors wrapped to (-pi, pi] (a pose, not a count of
    turns: a run whose robot spun a full turn pays for the turning, not for a 2 pi label)."""
    e = log.states[:-1] - np.array(p.goals)
    e[..., 2] = wrap_angle(e[..., 2])
    return float(np.sum(e ** 2 * np.array(p.q_diag)) + np.sum(log.inputs ** 2 * np.array(p.r_diag)))


def full_turns(p: PoseSettings, log: ClosedLoopLog) -> int:
    """Robots whose plant heading ends more than pi from the goal heading counted continuously (a spin)."""
    return int(np.sum(np.abs(log.states[-1, :, 2] - np.array(p.goals)[:, 2]) > np.pi))


def failures_measured_inside(p: PoseSettings, log: ClosedLoopLog) -> int:
    """Failed steps at which a measured pair was inside d_min (the infeasible X(0) rows of ``current``)."""
    m = p.n_robots
    if m < 2:
        return 0
    i, j = np.triu_indices(m, 1)
    measured = log.measured[:len(log.success)]
    gaps = np.linalg.norm(measured[:, i, :2] - measured[:, j, :2], axis=2).min(axis=1)
    return int(np.sum(~log.success & (gaps < p.d_min_m)))


def position_difference(a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance between the same robot in two runs (T, m, 3), the shorter run held at its last pose."""
    length = max(len(a), len(b))
    pad = [np.concatenate([x, np.repeat(x[-1:], length - len(x), axis=0)]) for x in (a, b)]
    return float(np.linalg.norm(pad[0][..., :2] - pad[1][..., :2], axis=2).max())


def simulate_author(s: AuthorSettings) -> SimulationResult:
    """One replayed script; with ``compare_reference`` also our reference configuration on the same problem."""
    p = s.problem
    start = time.process_time()
    log = run_script(s)
    script_cpu = time.process_time() - start
    metrics, arrays = pose_metrics(p, log)
    script_norm = state_error_norm(log.measured, np.array(p.goals))      # the script's own ||x0 - xs||
    metrics.update({
        "script_stop_norm_min": float(script_norm.min()), "script_stop_norm_final": float(script_norm[-1]),
        "closed_loop_cost": wrapped_cost(p, log), "full_turns": full_turns(p, log),
        "failures_measured_inside_dmin": failures_measured_inside(p, log),
        "cpu_time_script_run_s": script_cpu,
    })
    arrays["measured"] = log.measured
    if s.compare_reference:
        ref = run_pose(p)
        ref_metrics, _ = pose_metrics(p, ref)
        ref_cost = wrapped_cost(p, ref)
        metrics.update({
            "reference_failures": ref_metrics["failures"], "reference_closed_loop_cost": ref_cost,
            "reference_time_to_goal_s": ref_metrics["time_to_goal_s"],
            "reference_min_state_error_norm": ref_metrics["min_state_error_norm"],
            "reference_max_final_position_error_m": ref_metrics["max_final_position_error_m"],
            "reference_full_turns": full_turns(p, ref),
            "max_position_difference_m": position_difference(log.states, ref.states),
            "cost_ratio": metrics["closed_loop_cost"] / ref_cost,
            "time_to_goal_difference_s": abs(metrics["time_to_goal_s"] - ref_metrics["time_to_goal_s"]),
            "cpu_ratio_median": metrics["cpu_time_median_s"] / ref_metrics["cpu_time_median_s"],
        })
        arrays["reference_states"] = ref.states
    return SimulationResult(arrays, metrics, trajectory_table(log))


# ---- the scripts' defects, and what the report sets beside each replay (issue 27; mamp.repro.author) ----

#: Every way the three scripts depart from the dissertation, with the switch of :class:`AuthorSettings` that keeps it.
SCRIPT_DEFECTS: tuple[ScriptDefect, ...] = (
    ScriptDefect(
        "distance_stages", value="current",
        script="the squared pair distances >= d_min^2 built from st = X[:, k], k = 0..N-1: on X(0), which the first "
               "row fixes to the measured state, and not on X(N)",
        text="Eq. 3.69: the rows on the predicted states x(k+1), X(1)..X(N)",
        effect="A measured pair inside d_min (the exact plant ends a few mm closer than the Euler prediction) makes "
               "the NLP infeasible at once, and X(N) is free: most of the scripts' failed solves start there (claims "
               "nmpc_pose.author_fourth.failures_from_stage0_rows, nmpc_pose.author_fifth.failures_from_stage0_rows, "
               "nmpc_pose.author_sixth.failures_from_stage0_rows: failures_measured_inside_dmin over failures)."),
    ScriptDefect(
        "heading", value="arcsin",
        script="th = 2 arcsin(qz) of the odometry quaternion (the yaw wrapped to [-pi, pi]), compared unwrapped with "
               "the goal heading in the NLP's X(0) and in the stop test ||x0 - xs||",
        text="Algorithm 1 compares the measured state with X_ref; the text says nothing on wrapping (ours: the "
             "plant's continuous heading)",
        effect="A robot whose heading passes +-pi is seen 2 pi from its goal and turns a full turn back "
               "(author_fourth:full_turns; tests/test_nmpc_pose_author.py::"
               "test_unwrapped_comparison_plans_a_full_turn_past_pi), arriving later (claim "
               "nmpc_pose.author_fourth.same_time_to_goal)."),
    ScriptDefect(
        "on_failure", value="iterate",
        script="u = sol['x'] applied whatever IPOPT's status (the status is never read)",
        text="Algorithm 1 applies the optimal U*(0) and says nothing of a failed solve (ours: the last successful "
             "plan's next input, fallback)",
        effect="Each failed solve (claims nmpc_pose.author_fourth.failed_solves, nmpc_pose.author_fifth.failed_solves, "
               "nmpc_pose.author_sixth.failed_solves: failures) applies an iterate that need not keep the distance "
               "rows, and the next step starts from it."),
    ScriptDefect(
        "guess", value="script",
        script="X0 = [X0[1:], X0[N-1:N]]: the previous X(1) as the guess of X(0) and X(N-1) as the last state",
        text="Algorithm 3 as we read it (errata): the previous solution shifted, X(0) = the measured state, the "
             "tail X(N)",
        effect="Only IPOPT's start: where it converges to the same local optimum nothing changes; with every switch "
               "off a replay is our reference run (tests/test_nmpc_pose_author.py::"
               "test_every_switch_off_is_our_reference_configuration)."),
)

#: Replayed scenario -> the text's method on the same problem and the repair.
REPLAYS: dict[str, ReplayPairing] = {
    # config: "the square swap (= sc1_sim's problem)"; sc1_sim_terminal repairs nmpc_pose.sc1_plateau (repaired_by),
    # the stop test the script misses too (reading row author_code, nmpc_pose.author_fourth.stop_test_not_met)
    "author_fourth": ReplayPairing(
        ours="sc1_sim", repair="sc1_sim_terminal",
        why="sc1_sim: the same problem (config: fourth_scenario.py's numbers are sc1_sim's). sc1_sim_terminal: the "
            "repair of nmpc_pose.sc1_plateau, the stop test neither run meets (nmpc_pose.author_fourth."
            "stop_test_not_met)."),
    # the script's own starts and goals are not Fig. 3.26's (errata), so no scenario of ours has this problem: the
    # ours column is the replay's own run of our reference configuration on it (compare_reference)
    "author_fifth": ReplayPairing(
        ours=None, repair=None,
        why="No scenario of ours has fifth_scenario.py's starts and goals (not Fig. 3.26's, errata): ours is the "
            "replay's own run of our reference configuration on them (compare_reference). No repair registered."),
    # T = 0.3 s, where Table 3.1 (sc3_sim) has 0.35 s: ours is the replay's own reference run on the script's problem
    # (nmpc_pose.author_sixth.reference_no_failures); sc3_sim_soft is that claim's repair (repaired_by), at 0.35 s
    "author_sixth": ReplayPairing(
        ours=None, repair="sc3_sim_soft",
        why="sixth_scenario.py runs at T = 0.3 s where Table 3.1 (sc3_sim) has 0.35 s (errata): ours is the "
            "replay's own run of our reference configuration on the script's problem (claim "
            "nmpc_pose.author_sixth.reference_no_failures). sc3_sim_soft: that claim's repair, the same hexagon at "
            "Ts = 0.35 s (soft distance rows)."),
    # config: "our run of this problem is sc1_np25"; sc1_np25_terminal repairs nmpc_pose.sc1_np25.reached, whose
    # reading row author_code this replay is
    "author_fourth_np25": ReplayPairing(
        ours="sc1_np25", repair="sc1_np25_terminal",
        why="sc1_np25: the same problem (config: N = 25, everything else sc1_sim's). sc1_np25_terminal: the repair "
            "of nmpc_pose.sc1_np25.reached, whose reading row author_code this replay is."),
    # config: "our run of this problem is sc2_sim"; sc2_sim_terminal repairs nmpc_pose.sc2_sim.reached, whose
    # reading row author_code this replay is
    "author_fifth_sc2": ReplayPairing(
        ours="sc2_sim", repair="sc2_sim_terminal",
        why="sc2_sim: the same problem (config: Fig. 3.26's goals, our V start, d_min 0.2). sc2_sim_terminal: the "
            "repair of nmpc_pose.sc2_sim.reached, whose reading row author_code this replay is."),
}

#: Where the table's rows are: pose_metrics and simulate_author's additions (reference_*: our run in the replay's job).
COMPARISON_ROWS: tuple[ComparisonRow, ...] = (
    ComparisonRow("final error", "largest final distance of a robot from its goal position [m]",
                  replay="max_final_position_error_m", ours="max_final_position_error_m",
                  reference="reference_max_final_position_error_m"),
    ComparisonRow("closest pair", "smallest distance between two robots, between samples (plant arcs) [m]",
                  replay="min_pairwise_distance_continuous_m", ours="min_pairwise_distance_continuous_m"),
    ComparisonRow("cost", "Eq. 3.67's stage cost summed along the plant, headings wrapped",
                  replay="closed_loop_cost", ours="closed_loop_cost", reference="reference_closed_loop_cost"),
    ComparisonRow("failed solves", "IPOPT returns without success",
                  replay="failures", ours="failures", reference="reference_failures"),
    ComparisonRow("CPU ratio", "median CPU time per solve after the first, over ours",
                  replay="cpu_ratio_median", ours="cpu_time_median_s", ratio=True),
    ComparisonRow("time to goal", "every robot within the goal tolerance for good [s]",
                  replay="time_to_goal_s", ours="time_to_goal_s", reference="reference_time_to_goal_s"),
)
