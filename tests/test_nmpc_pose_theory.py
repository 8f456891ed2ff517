"""Sec. 3.3: the mechanisms behind the nmpc_pose claims that fail (evidence of their known_failure entries).

Each test rebuilds the situation from the scenario's configuration and the engine (never from the
pipeline's results) and shows the mechanism directly: the optimal control problem of Eq. (3.69)
solved at the pose where a run ends, the one-step error of the Euler prediction (Eq. 3.57) against
the exact plant, the measured state the controller sees.
"""

import dataclasses

import casadi as ca
import numpy as np
import pytest

from mamp.nmpc_pose.settings import pose_from_params
from mamp.nmpc_pose.simulation import controller_for, nmpc_parameters, simulate_pose
from mamp.nmpc import PREDICTION_MODELS, run_closed_loop
from mamp.repro.config import load_config
from mamp.robots.unicycle import step_euler, step_exact

SCENARIOS = load_config()["nmpc_pose"]["scenarios"]


def settings_for(name: str, **changes):
    return pose_from_params({**SCENARIOS[name], **changes})


def solve_from(controller, x0: np.ndarray, params: dict, xg: np.ndarray, ug: np.ndarray):
    """One solve of the transcribed Eq. (3.69) from a given initial guess: (objective, status, X, U)."""
    t = controller.transcription
    p = t.parameter_vector({"x0": np.asarray(x0).ravel(), **params})
    out = controller.cold_solver(x0=t.pack_guess(xg, ug), p=p, lbx=t.lbw, ubx=t.ubw, lbg=t.lbg, ubg=t.ubg)
    X, U = (np.asarray(v) for v in t.unpack(out["x"], p))
    return float(out["f"]), controller.cold_solver.stats()["return_status"], X, U


def euler_rollout(x0: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """States (nx, N+1) of one robot under inputs (nu, N) with the prediction model."""
    xs = [np.asarray(x0, dtype=float)]
    for k in range(u.shape[1]):
        xs.append(step_euler(xs[-1], u[:, k], dt))
    return np.array(xs).T


# ---------------------------------------------------------------- reached: m1, m3, sc2_sim

def lateral_offset_pose(goal: np.ndarray, offset: float) -> np.ndarray:
    """The goal pose moved sideways (perpendicular to the goal heading) by ``offset``."""
    th = goal[2]
    return goal + np.array([-np.sin(th) * offset, np.cos(th) * offset, 0.0])


def correcting_guesses(s, x0: np.ndarray, seed: int = 0) -> list[np.ndarray]:
    """Input sequences that turn by +-90 deg, drive forwards or backwards and turn back, and random ones."""
    n, v, w = s.horizon, s.v_max_mps, s.w_max_radps
    guesses = [np.zeros((2, n))]
    for sign in (1, -1):
        for turn_steps in (3, 5, 8):
            rate = sign * min(w, 0.5 * np.pi / (turn_steps * s.ts_s))
            for direction in (1, -1):
                u = np.zeros((2, n))
                u[1, :turn_steps] = rate
                u[0, turn_steps:turn_steps + 10] = direction * v
                u[1, turn_steps + 10:2 * turn_steps + 10] = -rate
                guesses.append(u)
    rng = np.random.default_rng(seed)
    guesses += [np.vstack([rng.uniform(-v, v, n), rng.uniform(-w, w, n)]) for _ in range(8)]
    return guesses


@pytest.mark.parametrize("scenario, robot, offset", [
    ("m1", 0, 0.229),        # the offsets the runs end with (paper/claims.yaml reasons)
    ("m3", 1, 0.253),
    ("sc2_sim", 1, 0.131),
    ("m1", 0, 0.35),         # and a larger one: the set of such equilibria is wide
])
def test_lateral_offset_at_the_goal_heading_is_an_equilibrium(scenario, robot, offset):
    """With Q = diag(1, 5, 0.1), R = diag(0.5, 0.05) and no terminal cost (Eq. 3.67, 3.79), a robot at its
    goal heading (+-pi/2 here) that is displaced sideways by more than the 0.1-m tolerance stays there:
    the optimal first input is ~0, and no correcting manoeuvre IPOPT finds (turn, drive, turn back, both
    ways, or random starts) is cheaper over the horizon than staying (N ||e||^2_Q)."""
    goal = np.array(SCENARIOS[scenario]["goals"][robot], dtype=float)
    x0 = lateral_offset_pose(goal, offset)
    s = settings_for(scenario, starts=[x0.tolist()], goals=[goal.tolist()])
    controller = controller_for(s, solver="reference")
    params = nmpc_parameters(s)
    e = x0 - goal
    stay = s.horizon * float(e @ np.diag(s.q_diag) @ e)
    results = [solve_from(controller, x0, params, euler_rollout(x0, u, s.ts_s), u)
               for u in correcting_guesses(s, x0)]
    assert all(status == "Solve_Succeeded" for _, status, _, _ in results)
    best = min(results, key=lambda r: r[0])
    assert best[0] >= stay * (1 - 1e-4)    # (headings like -1.57 are not exactly -pi/2: a tiny trim remains)
    assert np.abs(best[3][:, 0]).max() < 1e-3           # the optimal first input is ~0: the robot stays
    assert np.hypot(*e[:2]) > s.goal_position_tolerance_m


def test_a_larger_offset_is_corrected():
    """The same check finds a cheaper correcting manoeuvre once the offset is large (0.6 m, m1's
    settings): the trade between the x error and the turning cost, not the search, sets the plateau."""
    goal = np.array(SCENARIOS["m1"]["goals"][0], dtype=float)
    x0 = lateral_offset_pose(goal, 0.6)
    s = settings_for("m1", starts=[x0.tolist()], goals=[goal.tolist()])
    controller = controller_for(s, solver="reference")
    e = x0 - goal
    stay = s.horizon * float(e @ np.diag(s.q_diag) @ e)
    best = min(solve_from(controller, x0, nmpc_parameters(s), euler_rollout(x0, u, s.ts_s), u)[0]
               for u in correcting_guesses(s, x0))
    assert best < 0.97 * stay


# ---------------------------------------------------------------- min distance: sc3_sim (Ts = 0.35 s)

def converging_pair_step(s, gap: float) -> tuple[float, float]:
    """Two robots side by side ``gap`` apart, both at v_max turning towards each other at w_max for one Ts:
    (distance the Euler model of Eq. 3.57 predicts, distance the exact plant reaches)."""
    a, b = np.array([0.0, 0.0, 0.0]), np.array([0.0, gap, 0.0])
    ua, ub = np.array([s.v_max_mps, s.w_max_radps]), np.array([s.v_max_mps, -s.w_max_radps])
    predicted = np.linalg.norm(step_euler(a, ua, s.ts_s)[:2] - step_euler(b, ub, s.ts_s)[:2])
    actual = np.linalg.norm(step_exact(a, ua, s.ts_s)[:2] - step_exact(b, ub, s.ts_s)[:2])
    return float(predicted), float(actual)


def test_euler_prediction_misses_the_exact_plant_by_more_than_the_band_at_ts_0_35():
    """Eq. 3.68 is imposed on Euler predictions. At sc3_sim's Ts = 0.35 s and the input bounds, one step
    of the exact unicycle lands ~3.7 cm from the Euler point per robot (v w Ts^2 / 2 = 3.8 cm to first
    order), so a pair the NMPC places exactly at d_min can end 7 cm inside it, seven times the band's
    1 cm; at Ts = 0.1 s (the case of the band's 3-mm estimate) it stays within the band."""
    s = settings_for("sc3_sim")
    a, u = np.array([0.0, 0.0, 0.0]), np.array([s.v_max_mps, s.w_max_radps])
    per_robot = np.linalg.norm(step_exact(a, u, s.ts_s)[:2] - step_euler(a, u, s.ts_s)[:2])
    assert per_robot == pytest.approx(s.v_max_mps * s.w_max_radps * s.ts_s ** 2 / 2, rel=0.1)
    predicted, actual = converging_pair_step(s, s.d_min_m)
    assert predicted == pytest.approx(s.d_min_m)            # the NMPC's constraint holds, with no margin
    assert actual < s.d_min_m - 0.05                        # the plant is 5+ cm inside d_min
    fine = settings_for("sc1_sim")                          # Ts = 0.1 s: the band's case
    predicted, actual = converging_pair_step(fine, fine.d_min_m)
    assert actual > fine.d_min_m - 0.01


def test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it():
    """The scale sweep (Ts = 0.2 s, the Burger's bounds): a converging pair the Euler model places at d_min ends
    more than the 1-cm collision tolerance inside it (v w Ts^2 / 2 = 1.25 cm per robot), while the exact
    prediction model (the repair reading rti_exact_p50) predicts the plant's own step, so the same pair ends at
    d_min to rounding."""
    s = pose_from_params(SCENARIOS["scale"]["base"])
    predicted, actual = converging_pair_step(s, s.d_min_m)
    assert predicted == pytest.approx(s.d_min_m)
    assert actual < s.d_min_m - 0.01
    a, b = np.array([0.0, 0.0, 0.0]), np.array([0.0, s.d_min_m, 0.0])
    ua, ub = np.array([s.v_max_mps, s.w_max_radps]), np.array([s.v_max_mps, -s.w_max_radps])
    x, u = ca.SX.sym("x", 3), ca.SX.sym("u", 2)
    model = ca.Function("model", [x, u], [PREDICTION_MODELS["exact"].step(x, u, s.ts_s)])
    pa, pb = (np.asarray(model(x0, u0)).ravel()[:2] for x0, u0 in ((a, ua), (b, ub)))
    assert np.linalg.norm(pa - pb) == pytest.approx(actual, abs=1e-9)


def test_euler_prediction_alone_can_break_the_band_in_experiment_scenario_3():
    """sc3_exp (Ts = 0.3 s, |v| <= 0.15 m/s, |w| <= 1.5 rad/s): the same converging pair ends 2 cm inside
    d_min, twice the band, before any odometry noise; Scenarios 1-2 of the experiment (Ts = 0.1 s) do not."""
    s = settings_for("sc3_exp")
    assert converging_pair_step(s, s.d_min_m)[1] < s.d_min_m - 0.015
    for name in ("sc1_exp", "sc2_exp"):
        other = settings_for(name)
        assert converging_pair_step(other, other.d_min_m)[1] > other.d_min_m - 0.01


# ---------------------------------------------------------------- min distance: experiment conditions (noise)

@pytest.mark.parametrize("noisy", [False, True])
def test_odometry_noise_moves_the_plant_inside_d_min(noisy):
    """The controller keeps the *measured* positions d_min apart (Algorithm 2 measures, Eq. 3.68 constrains
    the measurement). Two robots pressed head-on against each other (straight motion, so no Euler
    mismatch) with d_min = 0.4 m: noise free the plant stays at d_min; with the experiment runs' odometry
    noise (5 mm, 5 mm, 0.01 rad) the true distance drops more than 1 cm below d_min."""
    noise = SCENARIOS["sc1_exp"]["odometry_noise_std"] if noisy else [0.0, 0.0, 0.0]
    s = settings_for("deadlock1_short", d_min_m=0.4, max_duration_s=10.0, odometry_noise_std=noise)
    margin = simulate_pose(s).metrics["min_pairwise_distance_m"] - s.d_min_m
    if noisy:
        assert margin < -0.01
    else:
        assert margin > -1e-4


# ---------------------------------------------------------------- solver failures: sc3_sim

def k1_escape_margin(x: np.ndarray, ts: float, v_max: float, d_min: float) -> float:
    """Largest min pairwise distance minus d_min reachable at k = 1 (positions move along the measured
    headings only, Eq. 3.57), searched over v in {-v_max, 0, v_max}^m: a lower bound on the true optimum."""
    import itertools

    heading = np.column_stack([np.cos(x[:, 2]), np.sin(x[:, 2])])
    i, j = np.triu_indices(len(x), 1)
    best = -np.inf
    for v in itertools.product((-v_max, 0.0, v_max), repeat=len(x)):
        p = x[:, :2] + ts * np.array(v)[:, None] * heading
        best = max(best, float(np.linalg.norm(p[i] - p[j], axis=1).min()))
    return best - d_min


def test_infeasible_report_in_sc3_sim_is_a_false_alarm_of_the_warm_start():
    """sc3_sim's first failed step (k = 8): the exact plant has put a pair 5 mm inside d_min. IPOPT, warm
    started with the shifted previous plan (Algorithm 3), returns Infeasible_Problem_Detected, but the
    problem is feasible: one step can open every pair to d_min + 6 cm (and staying still afterwards keeps
    all later constraints), and IPOPT started from rest solves it."""
    s = settings_for("sc3_sim")
    controller = controller_for(s)
    params = nmpc_parameters(s)
    log = run_closed_loop(controller, np.array(s.starts), params, 8, plant=s.plant)
    assert log.success.all()
    x = log.states[-1]
    i, j = np.triu_indices(s.n_robots, 1)
    assert np.linalg.norm(x[i, :2] - x[j, :2], axis=1).min() < s.d_min_m     # model mismatch: inside d_min
    assert k1_escape_margin(x, s.ts_s, s.v_max_mps, s.d_min_m) > 0.03        # but the OCP is feasible
    warm = controller.solve(x, params)
    assert warm.status == "Infeasible_Problem_Detected"
    n = s.horizon
    rest = np.tile(x.reshape(-1, 1), (1, n + 1))
    _, status, X, _ = solve_from(controller, x, params, rest, np.zeros((2 * s.n_robots, n)))
    assert status == "Solve_Succeeded"
    p1 = X[:, 1].reshape(s.n_robots, 3)[:, :2]
    assert np.linalg.norm(p1[i] - p1[j], axis=1).min() >= s.d_min_m - 1e-6


# ---------------------------------------------------------------- reached: sc1_exp, sc3_exp (deadlock)

# The plant poses the experiment-condition runs end in (rounded to 1 cm, 0.01 rad): sc1_exp's robots 1
# and 2 face each other 0.4 m apart on the bottom edge, sc3_exp's robots 1, 3 and 4, 6 likewise on y = +-0.4.
DEADLOCKED = {
    "sc1_exp": [[-0.19, -0.74, -0.79], [0.19, -0.67, -2.36], [0.66, 0.72, 0.78], [-0.65, 0.72, 2.35]],
    "sc3_exp": [[0.2, -0.43, -2.63], [0.04, -0.8, -1.58], [-0.19, -0.37, -0.53], [-0.2, 0.42, 0.52],
                [-0.04, 0.8, 1.58], [0.21, 0.37, 2.62]],
}


@pytest.mark.parametrize("scenario", sorted(DEADLOCKED))
def test_experiment_deadlock_is_a_local_minimum_with_a_cheaper_way_out(scenario):
    """At d_min = 0.4 m the swap ends in head-on pairs 0.4 m apart. From rest (what the shifted warm start
    of Algorithm 3 is once the robots have stopped) IPOPT returns the stalled plan, with the
    robots still ~0.9 m from their goals at the horizon's end. Started instead from straight lines to the
    goals, IPOPT finds a feasible plan (every Eq. 3.68 row holds) that passes, with a much lower cost: the
    arena is large enough, the stall is a local minimum of the non-convex NLP, not a defect."""
    x = np.array(DEADLOCKED[scenario])
    s = settings_for(scenario, odometry_noise_std=[0.0, 0.0, 0.0])
    controller = controller_for(s)
    params = nmpc_parameters(s)
    goals = np.array(s.goals)
    m, n = s.n_robots, s.horizon
    stall_cost, status, X, U = solve_from(controller, x, params, np.tile(x.reshape(-1, 1), (1, n + 1)),
                                          np.zeros((2 * m, n)))
    assert status == "Solve_Succeeded"
    end_error = np.linalg.norm((X[:, -1] - goals.ravel()).reshape(m, 3)[:, :2], axis=1)
    assert end_error.max() > 0.8                     # the plan from rest keeps the pairs stalled
    tau = np.linspace(0.0, 1.0, n + 1)
    straight = np.zeros((3 * m, n + 1))
    for r in range(m):
        straight[3 * r:3 * r + 2] = x[r, :2, None] + (goals[r, :2] - x[r, :2])[:, None] * tau
        straight[3 * r + 2] = x[r, 2]
    way_out_cost, status, X, _ = solve_from(controller, x, params, straight, np.zeros((2 * m, n)))
    assert status == "Solve_Succeeded"
    positions = X.reshape(m, 3, n + 1)[:, :2]
    i, j = np.triu_indices(m, 1)
    assert np.linalg.norm(positions[i] - positions[j], axis=1)[:, 1:].min() >= s.d_min_m - 1e-6
    assert np.linalg.norm((X[:, -1] - goals.ravel()).reshape(m, 3)[:, :2], axis=1).max() < 0.3
    assert way_out_cost < 0.8 * stall_cost


# ---------------------------------------------------------------- deadlock 3 with Np = 3

@pytest.mark.parametrize("offset", [0.02, 0.0])
def test_parked_robot_gives_way_along_its_heading_only_with_the_offset(offset):
    """Deadlock type 3 at contact (robot 1 d_min to the left of robot 2, which is parked at its goal
    facing +y). With the scenario's 2-cm offset the contact normal has a y component, so robot 2 backing
    along its own heading opens the gap to first order while robot 1 advances: a descent direction that
    needs no turning, which even the Np = 3 horizon sees (robot 2 backs off, the cost drops below staying).
    Without the offset that motion opens the gap only to second order and the Np = 3 plan stays put."""
    base = SCENARIOS["deadlock3_short"]
    s = settings_for("deadlock3_short", starts=[[-1.0, offset, 0.0], base["starts"][1]],
                     goals=[[1.0, offset, 0.0], base["goals"][1]])
    x = np.array([[-np.sqrt(s.d_min_m ** 2 - offset ** 2), offset, 0.0], s.goals[1]])
    controller = controller_for(s)
    sol = controller.solve(x, nmpc_parameters(s))
    assert sol.success
    e = (x - np.array(s.goals)).ravel()
    stay = s.horizon * float(e @ np.kron(np.eye(2), np.diag(s.q_diag)) @ e)
    v2 = sol.u[1, 0]
    if offset:
        assert v2 < -0.01                              # robot 2 backs away along its heading
        assert sol.objective < stay - 1e-4                # (the solver tolerance is 1e-8)
    else:
        assert abs(v2) < 1e-4 and abs(sol.u[0, 0]) < 1e-4
        assert sol.objective == pytest.approx(stay, rel=1e-6)


def test_retry_from_rest_turns_the_false_alarm_into_a_solved_step():
    """The tuned configuration's remedy for the false alarm above: the same step, solved once more from rest
    with cold duals (``retry_from_rest``), succeeds and keeps every pair d_min apart at k = 1; the
    reference configuration (Algorithm 3, no retry) still reports the infeasibility."""
    import dataclasses

    from mamp.nmpc.solver import NmpcController, reference_config
    from mamp.nmpc_pose.simulation import ocp_spec

    s = settings_for("sc3_sim")
    params = nmpc_parameters(s)
    reference = controller_for(s)
    log = run_closed_loop(reference, np.array(s.starts), params, 8, plant=s.plant)
    x = log.states[-1]
    assert reference.solve(x, params).status == "Infeasible_Problem_Detected"
    retrying = NmpcController(ocp_spec(s), dataclasses.replace(reference_config(), retry_from_rest=True))
    run_closed_loop(retrying, np.array(s.starts), params, 8, plant=s.plant)   # the same warm start history
    sol = retrying.solve(x, params)
    assert sol.retried and sol.success and not sol.fallback
    i, j = np.triu_indices(s.n_robots, 1)
    p1 = sol.X[1][:, :2]
    assert np.linalg.norm(p1[i] - p1[j], axis=1).min() >= s.d_min_m - 1e-6


# ---------------------------------------------------------------- stop test: sc1_sim (sc1_plateau)

def test_scenario_1_ends_at_a_fixed_point_of_the_nmpc_above_delta():
    """Noise free, Scenario 1 (the run of the pipeline: same settings, deterministic reference solver) never meets
    Algorithm 1's stop test delta = 0.05: the full-state error, recomputed from the plant states, stays above delta
    although the run moved from ~5.7 to below 0.2. Where the run ends the closed loop is at a fixed point of the
    NMPC: solved afresh from rest at that pose, the optimal first input is ~0 for every robot, and the plan's own
    error at the end of the horizon is still above delta (the NMPC does not plan to meet the stop test)."""
    from mamp.nmpc_pose.simulation import run_pose

    s = settings_for("sc1_sim")
    log = run_pose(s)
    goals = np.array(s.goals)
    error = np.sqrt(((log.states - goals) ** 2).sum(axis=(1, 2)))
    assert error[0] > 5.0 and error[-1] < 0.2                       # the run moved, to near the goals
    assert not log.stopped_by_test and error.min() > s.stop_state_norm
    last = log.states[-int(round(5.0 / s.ts_s)):]                    # the last 5 s: settled
    assert np.abs(last - last[-1]).max() < 2e-3
    x = log.states[-1]
    controller = controller_for(s)
    n, m = s.horizon, s.n_robots
    _, status, X, U = solve_from(controller, x, nmpc_parameters(s), np.tile(x.reshape(-1, 1), (1, n + 1)),
                                 np.zeros((2 * m, n)))
    assert status == "Solve_Succeeded"
    assert np.abs(U[:, 0]).max() < 1e-3                              # the optimal first input is ~0
    end = X[:, -1].reshape(m, 3)
    assert np.sqrt(((end - goals) ** 2).sum()) > s.stop_state_norm   # not even the plan meets delta
    assert np.linalg.norm(x[:, :2] - goals[:, :2], axis=1).max() <= s.goal_position_tolerance_m


# ---------------------------------------------------------------- reached: sc1_np25 (N_P = 25)

def test_scenario_1_with_np_25_ends_at_a_fixed_point_off_the_goals_that_a_longer_horizon_leaves():
    """Scenario 1 with N_P = 25 (the lower end of Sec. 3.3.5's range), run afresh: every robot ends more than the
    0.1-m tolerance from its goal, at its goal heading, at rest (the last 5 s move it by < 1e-6 m). There the
    Q-weighted position error has no component along the robot's heading (driving along it cannot lower the
    cost to first order), and the remaining error needs a turn: for robot 1 alone at that pose, no correcting
    manoeuvre IPOPT finds is cheaper over 25 steps than staying, and the optimal first input is ~0. Over the
    horizon of N_P = 110 (the upper end) the same pose is left: a manoeuvre cheaper than staying exists."""
    from mamp.nmpc_pose.simulation import run_pose

    s = settings_for("sc1_np25")
    log = run_pose(s)
    goals = np.array(s.goals)
    x = log.states[-1]
    offsets = np.hypot(*(x[:, :2] - goals[:, :2]).T)
    assert np.all(offsets > s.goal_position_tolerance_m)
    assert np.abs(x[:, 2] - goals[:, 2]).max() < 1e-6
    assert np.abs(log.states[-int(round(5.0 / s.ts_s)):] - x).max() < 1e-6
    q = np.array(s.q_diag[:2])
    for r in range(s.n_robots):
        heading = np.array([np.cos(x[r, 2]), np.sin(x[r, 2])])
        weighted = q * (x[r, :2] - goals[r, :2])
        assert abs(heading @ weighted) < 1e-3 * np.linalg.norm(weighted)
    robot, goal = x[0], goals[0]
    e = robot - goal
    for horizon, stays in ((25, True), (110, False)):
        single = settings_for("sc1_np25", starts=[robot.tolist()], goals=[goal.tolist()], horizon=horizon)
        controller = controller_for(single, solver="reference")
        stay = horizon * float(e @ np.diag(single.q_diag) @ e)
        results = [solve_from(controller, robot, nmpc_parameters(single), euler_rollout(robot, u, single.ts_s), u)
                   for u in correcting_guesses(single, robot)]
        best = min(results, key=lambda res: res[0])
        if stays:
            assert best[0] >= stay * (1 - 1e-4)
            assert np.abs(best[3][:, 0]).max() < 1e-3
        else:
            assert best[0] < stay * (1 - 1e-3)      # strictly cheaper, well beyond the solver's tolerance


# ---------------------------------------------------------------- scale sweep: the real-time iteration's repair reading

def scale_case(layout: str, m: int, seed: int, configuration: str, **changes):
    """One case of the scale sweep as the sweep builds it (its layout, seed and configuration)."""
    from mamp.nmpc_pose.settings import scale_from_params
    from mamp.nmpc_pose.simulation import SWAP_LAYOUTS
    sweep = scale_from_params(SCENARIOS["scale"])
    starts, goals = SWAP_LAYOUTS[layout](m, sweep.radius_m, seed)
    run = dataclasses.replace(sweep.base, starts=tuple(map(tuple, starts)), goals=tuple(map(tuple, goals)),
                              max_duration_s=sweep.max_duration_s, seed=seed)
    return dataclasses.replace(sweep.run_settings(configuration, run), **changes)


def test_one_real_time_iteration_is_feasible_to_first_order_only_where_ipopt_keeps_d_min():
    """rti_exact_p50 on the circle swap m = 4, seed 1: the exact prediction model is the plant, yet the plant pair
    ends more than 1 cm inside d_min. One Gauss-Newton step per sample satisfies the model rows only to first
    order: the plan's X(1) keeps d_min, the plant lands centimetres from it. IPOPT solving the same problem (same
    model and terminal cost, tuned options, no CPU cap that could bind) keeps d_min to rounding, and its plan's
    X(1) is the plant's next state. On circle m = 6, seed 3 the one-step iteration is still moving robots at the
    time cap while IPOPT has every robot within 5 cm of its goal."""
    from mamp.nmpc import pairwise_min_distance
    from mamp.nmpc_pose.simulation import run_pose
    s = scale_case("circle", 4, 1, "rti_exact_p50")
    assert (s.solver, s.prediction, s.terminal_weight) == ("rti", "exact", 50.0)
    log = run_pose(s)
    plant = np.array([pairwise_min_distance(x[None]) for x in log.states[1:]])
    plan = np.array([pairwise_min_distance(x[None]) for x in log.predicted_next])
    k = int(np.argmin(plant))
    assert plant[k] < s.d_min_m - 0.01                          # the plant: a collision by the sweep's predicate
    assert plan.min() >= s.d_min_m - 1e-3                       # the plan never leaves d_min ...
    gap = np.linalg.norm(log.predicted_next[k, :, :2] - log.states[k + 1, :, :2], axis=1).max()
    assert gap > 0.005                                          # ... the plant lands away from the plan's X(1)
    ipopt = run_pose(dataclasses.replace(s, solver="tuned"), cpu_fraction=50.0)
    assert pairwise_min_distance(ipopt.states) >= s.d_min_m - 1e-3
    assert np.abs(ipopt.predicted_next - ipopt.states[1:]).max() < 1e-6
    slow = scale_case("circle", 6, 3, "rti_exact_p50")
    one_step = run_pose(slow)
    goals = np.array(slow.goals)[:, :2]
    assert np.linalg.norm(one_step.states[-1, :, :2] - goals, axis=1).max() > slow.goal_position_tolerance_m
    assert np.linalg.norm(one_step.states[-1, :, :2] - one_step.states[-26, :, :2], axis=1).max() > 0.1   # still moving
    converged = run_pose(dataclasses.replace(slow, solver="tuned"), cpu_fraction=50.0)
    assert np.linalg.norm(converged.states[-1, :, :2] - goals, axis=1).max() < 0.05
