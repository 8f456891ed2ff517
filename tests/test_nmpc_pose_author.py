"""The replays of the author's Sec. 3.3 scripts (mamp.nmpc_pose.author) and the engine pieces they added."""

from __future__ import annotations

import dataclasses

import casadi as ca
import numpy as np
import pytest

from mamp.nmpc import (NmpcController, OcpSpec, PairwiseDistance, QuadraticCost, SolverConfig, build,
                       reference_config, run_closed_loop)
from mamp.nmpc_pose.author import (AuthorSettings, author_from_params, failures_measured_inside, full_turns,
                                   measure_odometry, odometry_heading, position_difference, run_script,
                                   script_controller)
from mamp.nmpc_pose.settings import pose_from_params
from mamp.nmpc_pose.simulation import nmpc_parameters, run_pose
from mamp.repro.config import load_config
from mamp.repro.errors import ParameterError

SCENARIOS = load_config()["nmpc_pose"]["scenarios"]
Q, R = np.diag([1.0, 5.0, 0.1]), np.diag([0.5, 0.05])


def author(name: str = "author_fourth", **changes) -> AuthorSettings:
    return author_from_params({**SCENARIOS[name], **changes})


def pair_spec(stages: str, horizon: int = 5) -> OcpSpec:
    return OcpSpec(2, horizon, 0.1, (QuadraticCost(Q, R),), (PairwiseDistance(stages=stages),),
                   state_lower=(-10, -10, -np.inf), state_upper=(10, 10, np.inf),
                   input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))


INSIDE = np.array([[0.0, 0.0, np.pi], [0.28, 0.0, 0.0]])     # a measured pair 0.28 m apart, d_min = 0.3
PARAMS = {"x_ref": np.array([-1.0, 0.0, np.pi, 1.0, 0.0, 0.0]), "d_min": np.array([0.3])}


# ---------------------------------------------------------------- engine: the distance rows' stages

@pytest.mark.parametrize("stages, first", [("next", 1), ("current", 0)])
def test_distance_rows_sit_on_the_stages_they_name(stages, first):
    """Eq. (3.69) puts the rows on X(1)..X(N); the scripts on X(0)..X(N-1): the rows' Jacobian touches exactly
    those states' positions (N blocks of one pair either way)."""
    t = build(pair_spec(stages, horizon=4))
    n_model = 6 * 5                                                   # X(0) = x0 and N model rows
    jac = ca.Function("j", [t.nlp["x"], t.nlp["p"]], [ca.jacobian(t.nlp["g"], t.nlp["x"])])
    rng = np.random.default_rng(0)
    dense = np.asarray(jac(rng.normal(size=t.lbw.size), rng.normal(size=t.n_parameters)))[n_model:]
    assert t.n_distance_rows == dense.shape[0] == 4
    stage_of_column = np.arange(6 * 5) // 6                           # X is stored stage by stage
    for row, k in zip(dense, range(first, first + 4)):
        touched = np.flatnonzero(row[:30])
        assert set(stage_of_column[touched]) == {k}


def test_current_stage_rows_make_a_measured_pair_inside_d_min_infeasible():
    """With the rows on the fixed X(0) = measured state (the scripts), a measured pair inside d_min is an
    infeasible NLP, whatever the inputs; with Eq. (3.69)'s rows on X(1).. one step backing apart (2 x 2.2 cm)
    clears d_min."""
    statuses = {}
    for stages in ("current", "next"):
        controller = NmpcController(pair_spec(stages), reference_config())
        sol = controller.solve(INSIDE, PARAMS)
        statuses[stages] = (sol.success, sol.status)
    assert statuses["current"][0] is False and "Infeasible" in statuses["current"][1]
    assert statuses["next"] == (True, "Solve_Succeeded")


def test_distance_stages_must_be_named():
    with pytest.raises(ParameterError, match="stages must be one of"):
        PairwiseDistance(stages="all")


# ---------------------------------------------------------------- engine: failed iterate and the scripts' guess

@pytest.mark.parametrize("on_failure", ["iterate", "fallback"])
def test_a_failed_solve_applies_its_iterate_only_when_asked(on_failure):
    """The scripts apply U(0) of whatever IPOPT returned; the engine's fallback applies the last plan's next input,
    zero before any plan."""
    config = dataclasses.replace(reference_config(), on_failure=on_failure)
    sol = NmpcController(pair_spec("current"), config).solve(INSIDE, PARAMS)
    assert not sol.success
    if on_failure == "iterate":
        assert not sol.fallback and np.abs(sol.u).max() > 1e-3
        assert np.allclose(sol.u, sol.U[0])
    else:
        assert sol.fallback and np.all(sol.u == 0)


def test_script_guess_shifts_the_states_and_keeps_x1_as_x0():
    """fourth_scenario.py: X0 = [X0[1:], X0[N-1:N]] -- the guess is X(1), ..., X(N), X(N-1), and X(0) is not set
    to the measurement; Algorithm 3 as the engine reads it sets X(0) = measured and repeats X(N)."""
    start = np.array([[-1.0, 0.0, 0.0], [1.0, 0.5, np.pi]])
    guesses = {}
    for guess in ("script", "measured"):
        controller = NmpcController(pair_spec("next"), dataclasses.replace(reference_config(), guess=guess))
        sol = controller.solve(start, PARAMS)
        moved = start + 0.01
        t = controller.transcription
        w = controller._initial_guess(moved.ravel())
        X, _ = (np.asarray(v) for v in t.unpack(w, t.parameter_vector({"x0": moved.ravel(), **PARAMS})))
        plan = sol.X.reshape(6, 6)                                    # (N+1, m nx) -> stacked (m nx) per stage
        guesses[guess] = (X, plan)
    X, plan = guesses["script"]
    n = 5
    assert np.allclose(X[:, :n].T, plan[1:])                          # X(1..N) in slots 0..N-1
    assert np.allclose(X[:, n], plan[n - 1])                          # the tail repeats X(N-1)
    X, plan = guesses["measured"]
    assert np.allclose(X[:, 0], (start + 0.01).ravel())
    assert np.allclose(X[:, n], plan[n])


@pytest.mark.parametrize("changes, message", [
    ({"on_failure": "skip"}, "on_failure must be one of"),
    ({"guess": "cold"}, "guess must be one of"),
    ({"guess": "script", "model_tail": True}, "excludes model_tail"),
])
def test_solver_config_rejects_unknown_replay_options(changes, message):
    with pytest.raises(ParameterError, match=message):
        SolverConfig(**changes)


# ---------------------------------------------------------------- the odometry heading

def test_odometry_heading_is_the_wrapped_yaw():
    """2 arcsin(qz) of the quaternion (qw >= 0) of a yaw is that yaw wrapped to [-pi, pi]: past +-pi it jumps 2 pi."""
    theta = np.array([0.0, 1.0, -2.0, np.pi - 1e-9, np.pi + 0.3, -np.pi - 0.3, 2 * np.pi + 0.5])
    expected = np.array([0.0, 1.0, -2.0, np.pi - 1e-9, -np.pi + 0.3, np.pi - 0.3, 0.5])
    assert np.allclose(odometry_heading(theta), expected, atol=1e-12)
    state = np.array([[0.3, -0.2, np.pi + 0.3]])
    assert np.allclose(measure_odometry(state), [[0.3, -0.2, -np.pi + 0.3]])


@pytest.mark.parametrize("heading, turn", [("arcsin", 2 * np.pi - 0.3), ("continuous", -0.3)])
def test_unwrapped_comparison_plans_a_full_turn_past_pi(heading, turn):
    """A robot just past +pi (plant yaw pi + 0.2) with goal heading pi - 0.1: read as 2 arcsin(qz) (-pi + 0.2) and
    compared unwrapped, the scripts' NLP plans to turn by +(2 pi - 0.3), a full turn; the continuous heading turns
    back by 0.3. (A 10-s horizon, so the plan can complete the turn at |w| <= 2.84.)"""
    s = author("author_fourth", starts=[[0.0, 0.0, np.pi + 0.2]], goals=[[0.0, 0.0, np.pi - 0.1]], horizon=100,
               heading=heading)
    measured = measure_odometry(np.array(s.problem.starts)) if heading == "arcsin" else np.array(s.problem.starts)
    sol = script_controller(s).solve(measured, nmpc_parameters(s.problem))
    assert sol.success
    planned = sol.X[-1, 0, 2] - sol.X[0, 0, 2]
    assert planned == pytest.approx(turn, abs=0.02)


def test_full_turns_counts_robots_that_end_a_turn_away_from_the_goal_heading():
    s = author("author_fourth")
    log = run_script(s, max_steps=2)
    assert full_turns(s.problem, log) == 0
    spun = dataclasses.replace(log, states=log.states + np.array([0.0, 0.0, 2 * np.pi]) * (np.arange(4) == 1)[:, None])
    assert full_turns(s.problem, spun) == 1


def test_measure_hook_is_what_the_controller_and_the_stop_test_read():
    """run_closed_loop logs the measured state as ``measure`` returns it; the plant keeps its own heading."""
    s = author("author_fourth", starts=[[0.0, 0.0, np.pi - 0.01]], goals=[[0.5, 0.5, np.pi - 0.01]], horizon=5)
    controller = script_controller(s)
    log = run_closed_loop(controller, np.array(s.problem.starts), nmpc_parameters(s.problem), 1,
                          measure=lambda y: y + np.array([0.0, 0.0, 1.0]))
    assert log.measured[0, 0, 2] == pytest.approx(np.pi + 0.99)
    assert log.states[0, 0, 2] == pytest.approx(np.pi - 0.01)


# ---------------------------------------------------------------- the replay against our reference

def test_every_switch_off_is_our_reference_configuration():
    """With Eq. (3.69)'s stages, the plant's heading, the engine's fallback and Algorithm 3's guess the replay is
    run_pose on the same problem: the same plant trajectory (a short run of Scenario 1)."""
    s = author("author_fourth", distance_stages="next", heading="continuous", on_failure="fallback",
               guess="measured")
    ours = run_pose(s.problem, max_steps=8)
    replay = run_script(s, max_steps=8)
    assert np.abs(replay.states - ours.states).max() < 1e-12


def test_the_script_agrees_with_our_reference_on_the_first_steps_of_scenario_1():
    """The default (every defect on) on Scenario 1's first 2 s: no pair near d_min yet and no heading past +-pi, so
    the stage-0 rows are inactive and the scripts' guess only starts IPOPT elsewhere: the same optimum to within
    IPOPT's tolerance (the plant positions within 1e-4 m). Robot 1 starts 5 cm off the square: the exact square is
    symmetric, and which of its mirror-image plans the first (cold) solve picks is decided by rounding (measured:
    the odometry heading's last-bit difference from the plant's flips it, 6.7 cm apart after 2 s)."""
    s = author("author_fourth")
    starts = np.array(s.problem.starts)
    starts[0, 1] += 0.05
    s = author("author_fourth", starts=starts.tolist())
    ours = run_pose(s.problem, max_steps=20)
    replay = run_script(s, max_steps=20)
    assert replay.success.all() and ours.success.all()
    assert position_difference(replay.states, ours.states) < 1e-4
    assert failures_measured_inside(s.problem, replay) == 0


def test_replay_settings_reject_what_the_scripts_do_not_have():
    with pytest.raises(ParameterError, match="terminal cost"):
        author("author_fourth", terminal_weight=50.0)
    with pytest.raises(ParameterError, match="solver reference"):
        author("author_fourth", solver="tuned")
    with pytest.raises(ParameterError, match="heading must be one of"):
        author("author_fourth", heading="wrapped")


def test_position_difference_holds_the_shorter_run_at_its_last_pose():
    a = np.zeros((3, 2, 3))
    b = np.zeros((5, 2, 3))
    b[4, 1, :2] = [0.3, 0.4]
    assert position_difference(a, b) == pytest.approx(0.5)


# ---------------------------------------------------------------- evidence: the author's own logic (no saved run)

def goal_offset_pose(goal: np.ndarray, along: float, side: float) -> list[float]:
    """The goal pose moved ``along`` its heading and ``side`` to its left, the heading kept."""
    c, s = np.cos(goal[2]), np.sin(goal[2])
    return [goal[0] + along * c - side * s, goal[1] + along * s + side * c, goal[2]]


@pytest.mark.evidence("author_code")
@pytest.mark.parametrize("scenario, along, side, rests_within", [
    ("author_fourth", -0.029, 0.043, True),      # fourth_scenario.py (N = 50): inside the 0.1-m tolerance
    ("author_fourth_np25", -0.064, 0.096, False),  # the same script with N = 25: outside it
])
def test_the_scripts_loop_rests_off_the_goals_and_never_meets_its_stop_test(scenario, along, side, rests_within):
    """The author's fourth_scenario.py logic (its NLP, guess, failure handling and odometry heading, no saved run):
    its four robots each at the goal heading, a few cm short of the goal and to one side (each robot to the side
    its run approaches from, alternating), stay where they are: over 3 s no robot moves 1 mm, because without a
    terminal cost (Eq. 3.67) the Q-weighted error has no component along the heading and correcting the rest needs
    a turn that costs more over the horizon than the offset. So the script's own test ||x0 - xs|| > delta = 0.05
    holds for ever (sqrt(4) x 5 cm = 0.10 with N = 50), and with N = 25 the robots rest more than 0.1 m off."""
    base = author(scenario)
    goals = np.array(base.problem.goals)
    signs = (-1, 1, 1, -1)
    starts = [goal_offset_pose(g, along, sign * side) for g, sign in zip(goals, signs)]
    s = author(scenario, starts=starts)
    log = run_script(s, max_steps=30)
    norm = np.sqrt(((log.measured - goals) ** 2).sum(axis=(1, 2)))
    assert not log.stopped_by_test and norm.min() > s.problem.stop_state_norm
    assert np.abs(log.states - log.states[0]).max() < 1e-3
    offsets = np.linalg.norm(log.states[-1, :, :2] - goals[:, :2], axis=1)
    if rests_within:
        assert offsets.max() < s.problem.goal_position_tolerance_m
    else:
        assert offsets.min() > s.problem.goal_position_tolerance_m


def test_our_reference_reports_on_the_hexagon_at_ts_0_3_are_false_alarms_of_the_warm_start():
    """On sixth_scenario.py's problem (Ts = 0.3 s) our reference configuration fails its first steps with
    Infeasible_Problem_Detected once the exact plant has put a pair inside d_min, yet each such step, solved
    afresh from rest, succeeds: the NLP is feasible (Eq. 3.69's rows start at X(1)), the report is a local
    infeasibility of IPOPT from the shifted guess, the mechanism of sc3_sim at Ts = 0.35 s."""
    s = author("author_sixth").problem
    log = run_pose(s, max_steps=16)
    failed = np.flatnonzero(~log.success)
    assert failed.size >= 1
    assert set(log.status[failed]) == {"Infeasible_Problem_Detected"}
    from mamp.nmpc_pose.simulation import controller_for
    for k in failed:
        fresh = controller_for(s).solve(log.measured[k], nmpc_parameters(s))
        assert fresh.success
