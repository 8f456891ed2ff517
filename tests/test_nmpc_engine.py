"""The shared NMPC engine (mamp.nmpc): closed-form cross-checks, structure and bad input."""

import casadi as ca
import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc import (
    EULER_UNICYCLE,
    NmpcController,
    ObstacleDistance,
    OcpSpec,
    PairwiseDistance,
    QuadraticCost,
    TerminalCost,
    build,
    linear_dynamics,
    pairwise_min_distance,
    reference_config,
    run_closed_loop,
    tuned_config,
)
from mamp.repro.errors import ParameterError
from mamp.robots import unicycle

Q = np.diag([1.0, 5.0, 0.1])   # Eq. (3.79)
R = np.diag([0.5, 0.05])
DT = 0.1
V_REF = 0.2


def linearized_unicycle() -> tuple[np.ndarray, np.ndarray]:
    """Jacobians of the engine's own Euler model (Eq. 3.57) along x = v_r t, y = 0, theta = 0."""
    x, u = ca.SX.sym("x", 3), ca.SX.sym("u", 2)
    f = EULER_UNICYCLE.step(x, u, DT)
    jac = ca.Function("linearize", [x, u], [ca.jacobian(f, x), ca.jacobian(f, u)])
    a, b = (np.asarray(m) for m in jac([0.0, 0.0, 0.0], [V_REF, 0.0]))
    return a, b


def test_linearization_is_controllable_and_as_expected():
    a, b = linearized_unicycle()
    np.testing.assert_allclose(a, [[1, 0, 0], [0, 1, V_REF * DT], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(b, [[DT, 0], [0, 0], [0, DT]], atol=1e-15)
    ctrb = np.hstack([b, a @ b, a @ a @ b])
    assert np.linalg.matrix_rank(ctrb) == 3


@pytest.mark.parametrize("horizon", [1, 5, 20])
@pytest.mark.parametrize("shooting", ["multiple", "single"])
def test_unconstrained_nmpc_with_dare_terminal_cost_is_the_lqr(horizon, shooting):
    """With P from the discrete Riccati equation as terminal cost, U*(0) = -K x for every N (Bellman)."""
    a, b = linearized_unicycle()
    p = scipy.linalg.solve_discrete_are(a, b, Q, R)
    k_lqr = np.linalg.solve(R + b.T @ p @ b, b.T @ p @ a)
    spec = OcpSpec(1, horizon, DT, (QuadraticCost(Q, R), TerminalCost(p)), dynamics=linear_dynamics(a, b),
                   shooting=shooting)
    controller = NmpcController(spec, reference_config())
    rng = np.random.default_rng(3)
    gains = []
    for column in np.eye(3):
        controller.reset()
        sol = controller.solve(column[None], {"x_ref": np.zeros(3)})
        assert sol.success
        gains.append(-sol.u[0])
    np.testing.assert_allclose(np.array(gains).T, k_lqr, atol=1e-7)
    x = rng.normal(size=3)
    controller.reset()
    np.testing.assert_allclose(controller.solve(x[None], {"x_ref": np.zeros(3)}).u[0], -k_lqr @ x, atol=1e-7)


def test_nonlinear_nmpc_matches_lqr_for_small_deviations():
    """The Euler-unicycle NMPC tracking a straight line gives the LQR input to first order."""
    a, b = linearized_unicycle()
    p = scipy.linalg.solve_discrete_are(a, b, Q, R)
    k_lqr = np.linalg.solve(R + b.T @ p @ b, b.T @ p @ a)
    n = 15
    spec = OcpSpec(1, n, DT, (QuadraticCost(Q, R, reference="trajectory"), TerminalCost(p, reference="trajectory")))
    controller = NmpcController(spec)
    xr = np.vstack([V_REF * DT * np.arange(n + 1), np.zeros(n + 1), np.zeros(n + 1)])
    ur = np.vstack([np.full(n, V_REF), np.zeros(n)])
    errors = []
    for eps in (1e-2, 1e-3):
        delta = eps * np.array([0.3, -1.0, 0.5])
        controller.reset()
        sol = controller.solve(delta[None], {"x_ref": xr, "u_ref": ur})
        errors.append(np.linalg.norm(sol.u[0] - ur[:, 0] + k_lqr @ delta))
    assert errors[1] < 1e-5
    assert errors[1] < errors[0] / 30   # second order: 10x smaller deviation, ~100x smaller error


def swap_spec(horizon=20, shooting="multiple", m=2):
    return OcpSpec(m, horizon, DT, (QuadraticCost(Q, R),), (PairwiseDistance(),), state_lower=(-10, -10, -np.inf),
                   state_upper=(10, 10, np.inf), input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84), shooting=shooting)


def test_plan_respects_bounds_distance_and_the_euler_model():
    spec = swap_spec()
    controller = NmpcController(spec)
    x0 = np.array([[-0.5, 0.05, 0.0], [0.5, -0.05, np.pi]])
    goal = np.array([[0.5, 0.05, 0.0], [-0.5, -0.05, np.pi]])
    sol = controller.solve(x0, {"x_ref": goal.ravel(), "d_min": 0.3})
    assert sol.success
    assert np.all(np.abs(sol.U[..., 0]) <= 0.22 + 1e-6) and np.all(np.abs(sol.U[..., 1]) <= 2.84 + 1e-6)
    assert pairwise_min_distance(sol.X[1:]) >= 0.3 - 1e-6
    np.testing.assert_allclose(sol.X[0], x0, atol=1e-9)
    for k in range(spec.horizon):
        np.testing.assert_allclose(sol.X[k + 1], unicycle.step_euler(sol.X[k], sol.U[k], DT), atol=1e-7)


def test_single_and_multiple_shooting_agree_on_the_first_input():
    x0 = np.array([[-0.5, 0.05, 0.0], [0.5, -0.05, np.pi]])
    goal = np.array([[0.5, 0.05, 0.0], [-0.5, -0.05, np.pi]])
    params = {"x_ref": goal.ravel(), "d_min": 0.3}
    a = NmpcController(swap_spec(10, "multiple")).solve(x0, params)
    b = NmpcController(swap_spec(10, "single")).solve(x0, params)
    assert a.success and b.success
    assert a.objective == pytest.approx(b.objective, rel=1e-5)


def test_the_nlp_is_built_once_and_parameters_change_the_answer():
    controller = NmpcController(swap_spec())
    solver = controller.solver
    x0 = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    first = controller.solve(x0, {"x_ref": np.array([1.0, 0, 0, 3.0, 0, 0]), "d_min": 0.3})
    controller.reset()
    second = controller.solve(x0, {"x_ref": np.array([-1.0, 0, 0, 3.0, 0, 0]), "d_min": 0.3})
    assert controller.solver is solver
    assert first.u[0, 0] > 0.1 and second.u[0, 0] < -0.1


def test_dual_shift_maps_have_the_right_size():
    t = build(swap_spec(8))
    assert t.w_shift.shape == t.lbw.shape and t.g_shift.shape == t.lbg.shape
    assert t.n_distance_rows == 8


def test_an_infeasible_start_is_refused_before_any_solve():
    """d_min larger than the robots' initial distance: run_closed_loop names the pair and d_min (Eq. 3.68)."""
    controller = NmpcController(swap_spec(5))
    x0 = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]])
    with pytest.raises(ParameterError, match=r"no feasible start: robots 1 and 2 start 0.3 m apart, inside d_min = 1"):
        run_closed_loop(controller, x0, {"x_ref": x0.ravel(), "d_min": 1.0}, 3)


def test_a_failed_solve_falls_back_and_is_counted():
    """Mid-run (no start check), an infeasible step fails without raising: the fallback is the safe stop."""
    controller = NmpcController(swap_spec(5))
    x0 = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]])
    steps = [controller.solve(x0, {"x_ref": x0.ravel(), "d_min": 1.0}) for _ in range(3)]
    assert not any(s.success for s in steps) and all(s.fallback for s in steps)
    np.testing.assert_allclose([s.u for s in steps], 0.0)   # no plan ever: the safe stop


def test_tuned_solver_warm_starts_the_duals():
    config = tuned_config(0.1)
    assert config.warm_dual and config.max_cpu_time_s == pytest.approx(0.05)
    assert config.options()["ipopt"]["warm_start_init_point"] == "yes"


def test_tuned_solver_keeps_the_reference_termination_test():
    """Faster, not looser: the tuned options contain Algorithm 1's and change no tolerance."""
    tuned, reference = tuned_config(0.1).options()["ipopt"], reference_config().options()["ipopt"]
    assert all(tuned[key] == value for key, value in reference.items())
    assert not any("tol" in key and key not in reference for key in tuned)
    assert "acceptable_iter" not in tuned


SWAP_X0 = np.array([[-0.6, 0.05, 0.0], [0.6, -0.05, np.pi]])
SWAP_PARAMS = {"x_ref": np.array([0.6, 0.05, 0.0, -0.6, -0.05, np.pi]), "d_min": 0.3}


def lagrangian_gradient(controller: NmpcController) -> ca.Function:
    t = controller.transcription
    w, p = t.nlp["x"], t.nlp["p"]
    lam_g, lam_x = ca.SX.sym("lam_g", t.lbg.size), ca.SX.sym("lam_x", t.lbw.size)
    grad = ca.gradient(t.nlp["f"] + ca.dot(lam_g, t.nlp["g"]) + ca.dot(lam_x, w), w)
    return ca.Function("grad_lagrangian", [w, p, lam_g, lam_x], [grad])


def test_shifted_duals_make_the_lagrangian_stationary_in_every_state():
    """The costate sweep: after one step, the shifted multipliers satisfy the state rows of the KKT system."""
    controller = NmpcController(swap_spec(15), tuned_config(DT))
    first = controller.solve(SWAP_X0, SWAP_PARAMS)
    assert first.success
    t, grad = controller.transcription, lagrangian_gradient(controller)
    x1 = unicycle.step_exact(SWAP_X0, first.u, DT).ravel()
    p = t.parameter_vector({"x0": x1, **SWAP_PARAMS})
    w = controller._initial_guess(x1)
    lam_x, lam_g = (v[idx] for v, idx in zip(controller._lam, (t.w_shift, t.g_shift)))
    swept = np.asarray(controller._initial_dual(w, p, lam_g, lam_x)).ravel()
    n_states = 6 * (15 + 1)
    plain = np.abs(np.asarray(grad(w, p, lam_g, lam_x)).ravel()[:n_states]).max()
    fixed = np.abs(np.asarray(grad(w, p, swept, lam_x)).ravel()[:n_states]).max()
    assert fixed < 1e-9 < 1e-3 < plain
    np.testing.assert_array_equal(swept[t.lbg.size - t.n_distance_rows:], lam_g[t.lbg.size - t.n_distance_rows:])


def test_tuned_guess_closes_the_horizon_with_the_model():
    controller = NmpcController(swap_spec(10), tuned_config(DT))
    sol = controller.solve(SWAP_X0, SWAP_PARAMS)
    x1 = sol.X[1]
    guess = controller._initial_guess(x1.ravel())
    n = 10
    xg = guess[:6 * (n + 1)].reshape(n + 1, 6)
    ug = guess[6 * (n + 1):].reshape(n, 4)
    np.testing.assert_allclose(xg[-1].reshape(2, 3), unicycle.step_euler(xg[-2].reshape(2, 3), ug[-1].reshape(2, 2),
                                                                         DT), atol=1e-12)


def test_tuned_and_reference_reach_the_same_optimum_with_fewer_iterations():
    """Same closed-loop steps: the same optimal objective per step, fewer IPOPT iterations in total (no timing)."""
    logs, objectives = {}, {}
    for name, config in (("reference", reference_config()), ("tuned", tuned_config(DT, cpu_fraction=100.0))):
        controller = NmpcController(swap_spec(20), config)
        objectives[name], iterations = [], []
        x = SWAP_X0.copy()
        for _ in range(25):
            sol = controller.solve(x, SWAP_PARAMS)
            assert sol.success
            objectives[name].append(sol.objective)
            iterations.append(sol.iterations)
            x = unicycle.step_exact(x, sol.u, DT)
        logs[name] = np.array(iterations)
    np.testing.assert_allclose(objectives["tuned"], objectives["reference"], rtol=1e-6)
    assert logs["tuned"][1:].sum() < 0.7 * logs["reference"][1:].sum()


def test_after_a_restoration_failure_the_duals_start_cold():
    """An infeasible step (d_min above the robots' distance) leaves unusable multipliers: the next solve
    starts them cold and succeeds again."""
    controller = NmpcController(swap_spec(10), tuned_config(DT, cpu_fraction=100.0))
    x0 = np.array([[-0.2, 0.0, 0.0], [0.2, 0.0, np.pi]])
    params = {"x_ref": x0.ravel(), "d_min": 0.3}
    assert controller.solve(x0, params).success
    failed = controller.solve(x0, {**params, "d_min": 1.0})
    assert not failed.success and failed.fallback
    assert not controller._duals_ok
    assert controller.solve(x0, params).success and controller._duals_ok


@settings(max_examples=10, deadline=None)
@given(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-3.0, 3.0))
def test_single_robot_plan_is_admissible_for_any_goal(gx, gy, heading):
    """For any goal the plan starts at the measured state and respects the input bounds (Def. 3.3.1)."""
    spec = OcpSpec(1, 15, DT, (QuadraticCost(Q, R),), input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))
    sol = NmpcController(spec).solve(np.zeros((1, 3)), {"x_ref": np.array([gx, gy, heading])})
    assert sol.success
    np.testing.assert_allclose(sol.X[0], 0.0, atol=1e-9)
    assert np.all(np.abs(sol.U[..., 0]) <= 0.22 + 1e-6) and np.all(np.abs(sol.U[..., 1]) <= 2.84 + 1e-6)
    # the optimal cost is no larger than that of standing still
    goal = np.array([gx, gy, heading])
    assert sol.objective <= spec.horizon * goal @ Q @ goal + 1e-8


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="shooting"):
        swap_spec(shooting="double")
    with pytest.raises(ParameterError, match="horizon"):
        OcpSpec(1, 0, DT, (QuadraticCost(Q, R),))
    with pytest.raises(ParameterError, match="input_lower"):
        OcpSpec(1, 5, DT, (QuadraticCost(Q, R),), input_lower=(-1.0,))
    with pytest.raises(ParameterError, match="R must be positive definite"):
        NmpcController(OcpSpec(1, 5, DT, (QuadraticCost(Q, np.diag([0.0, 1.0])),)))
    controller = NmpcController(swap_spec(5))
    with pytest.raises(ParameterError, match="missing NMPC parameter"):
        controller.solve(np.zeros((2, 3)), {"x_ref": np.zeros(6)})
    with pytest.raises(ParameterError, match="needs shape"):
        controller.solve(np.zeros((2, 3)), {"x_ref": np.zeros(5), "d_min": 0.3})
    with pytest.raises(ParameterError, match=r"unknown NMPC parameter 'd_minimum' \(did you mean 'd_min'\?\); "
                                             r"expected \['d_min', 'x0', 'x_ref'\]$"):
        controller.solve(np.zeros((2, 3)), {"x_ref": np.zeros(6), "d_min": 0.3, "d_minimum": 0.3})
    goal = np.zeros(6)
    goal[2] = np.nan
    with pytest.raises(ParameterError, match="'x_ref' must be finite, got 1 NaN"):
        controller.solve(np.zeros((2, 3)), {"x_ref": goal, "d_min": 0.3})
    with pytest.raises(ParameterError, match="'x0' must be finite"):
        controller.solve(np.full((2, 3), np.inf), {"x_ref": np.zeros(6), "d_min": 0.3})


OBSTACLE = {"x_ref": np.ones(3), "robot_radii": 0.1, "obstacle_radii": 0.1, "obstacle_velocities": np.zeros((2, 1))}


def test_a_misspelt_parameter_is_named_with_the_right_one():
    """A misspelt name is a one-line ParameterError naming it, the expected names and the closest one, from the
    closed loop's start check (once a bare KeyError) as from a solve."""
    controller = NmpcController(OcpSpec(1, 3, DT, (QuadraticCost(Q, R),), (ObstacleDistance(1),)))
    params = {**OBSTACLE, "obstacle_centers": np.full((2, 1), 2.0)}
    for run in (lambda: run_closed_loop(controller, np.zeros((1, 3)), params, 2),
                lambda: controller.solve(np.zeros((1, 3)), params)):
        with pytest.raises(ParameterError) as error:
            run()
        message = str(error.value)
        assert message.startswith("unknown NMPC parameter 'obstacle_centers' (did you mean 'obstacle_centres'?); "
                                  "missing ['obstacle_centres']; expected ['obstacle_centres', 'obstacle_radii', ")
        assert "\n" not in message


def test_a_missing_parameter_lists_the_expected_names():
    with pytest.raises(ParameterError,
                       match=r"^missing NMPC parameter\(s\) \['d_min'\]; expected \['d_min', 'x0', 'x_ref'\]$"):
        run_closed_loop(NmpcController(swap_spec(3)), np.zeros((2, 3)), {"x_ref": np.zeros(6)}, 2)


def test_a_nan_reference_stops_the_closed_loop_instead_of_counting_failures():
    """NaN in a reference is refused before the first solve, or at the step that brings it; never a failed step."""
    spec = OcpSpec(1, 4, DT, (QuadraticCost(Q, R, reference="trajectory"),))
    controller = NmpcController(spec)
    good = {"x_ref": np.zeros((3, 5)), "u_ref": np.zeros((2, 4))}
    bad = {**good, "x_ref": np.where(np.arange(15).reshape(3, 5) == 14, np.nan, 0.0)}
    solves = []
    controller.solve = lambda *args: solves.append(args) or pytest.fail("a solve ran on a NaN reference")
    with pytest.raises(ParameterError, match="'x_ref' must be finite, got 1 NaN"):
        run_closed_loop(controller, np.zeros((1, 3)), bad, 3)
    assert solves == []
    del controller.solve
    with pytest.raises(ParameterError, match="'u_ref' must be finite"):
        run_closed_loop(controller, np.zeros((1, 3)),
                        lambda k: good if k < 2 else {**good, "u_ref": np.full((2, 4), np.inf)}, 5)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(0.01, 10.0), min_size=1, max_size=6), st.integers(1, 3))
def test_a_weight_must_be_a_square_matrix(diagonal, extra):
    """Q, R and P are square matrices: a vector is refused with the np.diag call to write, never read as a diagonal."""
    vector = np.array(diagonal)
    n = vector.size
    for make in (lambda w: QuadraticCost(w, R), lambda w: QuadraticCost(Q, w), TerminalCost):
        with pytest.raises(ParameterError, match=r"must be a square matrix, got shape \(%d,\)" % n) as error:
            make(vector)
        assert str(error.value).endswith(f"; for a diagonal weight pass np.diag({vector.tolist()})")
        with pytest.raises(ParameterError, match=r"must be a square matrix, got shape \(%d, %d\)" % (n, n + extra)):
            make(np.ones((n, n + extra)))
    assert QuadraticCost(np.diag(vector), R).parameters(2, 5) == {"x_ref": (2 * n, 1)}
    assert TerminalCost(np.diag(vector)).parameters(1, 5) == {"x_ref": (n, 1)}


def test_a_square_weight_of_the_wrong_size_is_refused_at_build():
    with pytest.raises(ParameterError, match=r"Q must be 3 x 3, got shape \(2, 2\)"):
        build(OcpSpec(1, 3, DT, (QuadraticCost(np.eye(2), R),)))


# --- Mechanisms behind the timing claims of Sec. 3.3 (iteration counts, deterministic; nothing is timed) ---

def _scenario(name: str):
    from mamp.nmpc_pose.settings import timing_from_params
    from mamp.repro.config import load_config

    return timing_from_params(load_config()["nmpc_pose"]["scenarios"]["timing"]).cases[name]


def _iterations(name: str, solver: str, max_steps: int | None = None) -> np.ndarray:
    from mamp.nmpc_pose.simulation import run_pose

    log = run_pose(_scenario(name), solver=solver, max_steps=max_steps, cpu_fraction=1e3)   # no effective cap
    return log.iterations


def test_scenario_1_crossing_needs_more_iterations_than_half_a_sample_holds():
    """Where the four robots negotiate the centre (t = 4-6.5 s) the uncapped tuned solver needs >= 25 IPOPT
    iterations at some step (33 at k = 58); at the CPU cost per tuned iteration measured in the benchmark
    (tables/nmpc_timing.csv: about 2 ms, 1.9-2.3 ms), 25 iterations take longer than the cap Ts / 2 = 50 ms,
    so that step times out (realtime_sc1_sim, tuned_no_failures_sc1_sim)."""
    iterations = _iterations("sc1_sim", "tuned", max_steps=66)
    assert iterations[1:35].max() <= 12            # the warm start works on the approach ...
    assert iterations[40:66].max() >= 25           # ... but not where the solution changes its topology


def test_scenario_3_warm_start_saves_less_than_half_the_iterations():
    """At Ts = 0.35 s the robots move up to 7.7 cm per step: consecutive problems differ so much that the
    tuned solver's median iteration count stays above half the reference's. Each iteration solves the same
    KKT system (plus the adaptive-mu oracle), so the median time cannot halve (speedup_sc3_sim)."""
    reference, tuned = _iterations("sc3_sim", "reference"), _iterations("sc3_sim", "tuned")
    assert np.median(tuned[1:]) > 0.5 * np.median(reference[1:])


def test_exact_prediction_model_is_the_plant_step_and_euler_is_not():
    """EXACT_UNICYCLE integrates Eq. (3.56) over Ts with the inputs held, as the plant does; Euler (Eq. 3.57)
    differs by about v w Ts^2 / 2 in position."""
    import casadi as ca

    from mamp.nmpc.ocp import euler_unicycle_step, exact_unicycle_step
    from mamp.robots.unicycle import step_exact

    x, u = ca.SX.sym("x", 3), ca.SX.sym("u", 2)
    dt = 0.35
    exact = ca.Function("exact", [x, u], [exact_unicycle_step(x, u, dt)])
    euler = ca.Function("euler", [x, u], [euler_unicycle_step(x, u, dt)])
    rng = np.random.default_rng(4)
    for w in (0.0, 1e-9, -2.84, 1.3):
        x0, u0 = rng.uniform(-2.0, 2.0, 3), np.array([0.22, w])
        np.testing.assert_allclose(np.asarray(exact(x0, u0)).ravel(), step_exact(x0, u0, dt), atol=1e-12)
    x0, u0 = np.zeros(3), np.array([0.22, 2.84])
    gap = np.linalg.norm(np.asarray(exact(x0, u0)).ravel()[:2] - np.asarray(euler(x0, u0)).ravel()[:2])
    assert gap == pytest.approx(0.22 * 2.84 * dt**2 / 2, rel=0.1)
