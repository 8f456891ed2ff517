"""The modified unicycle (Eq. 3.94) and the control barrier conditions (Eq. 3.84-3.89) of the engine."""

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc import (NmpcController, ObstacleCbc, OcpSpec, PairwiseDistance, QuadraticCost, RobotRobotCbc,
                       barrier_condition, build, offset_unicycle, reference_config, run_closed_loop)
from mamp.nmpc.barriers import obstacle_barrier
from mamp.repro.errors import ParameterError
from mamp.robots import unicycle

finite = st.floats(-3, 3, allow_nan=False)
A = 0.05


@settings(max_examples=50, deadline=None)
@given(x=finite, y=finite, th=finite, v=st.floats(-0.3, 0.3), w=st.floats(-2, 2), a=st.floats(0.01, 0.3))
def test_offset_rhs_is_the_velocity_of_the_point_ahead_of_the_axle(x, y, th, v, w, a):
    """Eq. (3.94): the exact step's derivative at dt -> 0 (central difference) is f(x, u)."""
    state, u, h = np.array([x, y, th]), np.array([v, w]), 1e-6
    plus = unicycle.step_offset_exact(state, u, h, a)
    minus = unicycle.step_offset_exact(plus, -u, h, a)     # back to the start: the model is reversible
    np.testing.assert_allclose(minus, state, atol=1e-9)
    np.testing.assert_allclose((plus - state) / h, unicycle.offset_rhs(state, u, a), atol=1e-5)


@settings(max_examples=30, deadline=None)
@given(th=finite, v=st.floats(-0.3, 0.3), w=st.floats(-3, 3), dt=st.floats(0.01, 0.5))
def test_offset_exact_step_matches_fine_rk4(th, v, w, dt):
    state, u = np.array([0.3, -0.2, th]), np.array([v, w])
    fine = state.copy()
    for _ in range(200):
        fine = unicycle.step_offset_rk4(fine, u, dt / 200, A)
    np.testing.assert_allclose(unicycle.step_offset_exact(state, u, dt, A), fine, atol=1e-9)
    np.testing.assert_allclose(unicycle.offset_stepper(A)(state, u, dt), fine, atol=1e-9)


@pytest.mark.parametrize("model, reference", [("euler", unicycle.step_offset_euler),
                                              ("exact", unicycle.step_offset_exact)])
def test_casadi_offset_models_match_numpy(model, reference):
    dyn = offset_unicycle(A, model)
    x, u = ca.SX.sym("x", 3), ca.SX.sym("u", 2)
    f = ca.Function("f", [x, u], [dyn.step(x, u, 0.05), dyn.rhs(x, u)])
    rng = np.random.default_rng(0)
    for _ in range(20):
        s, c = rng.normal(size=3), rng.normal(size=2)
        nxt, rate = (np.asarray(v).ravel() for v in f(s, c))
        np.testing.assert_allclose(nxt, reference(s, c, 0.05, A), atol=1e-12)
        np.testing.assert_allclose(rate, unicycle.offset_rhs(s, c, A), atol=1e-12)


def test_offset_point_makes_omega_appear_in_the_barrier_rate():
    """Relative degree 1 (Sec. 3.4.1): with a > 0, dh/dt depends on omega; at the axle (plain unicycle) it does not."""
    state, p_obs = np.array([0.0, 0.0, 0.0]), np.array([1.0, 0.5])
    rates = [2 * (state[:2] - p_obs) @ unicycle.offset_rhs(state, np.array([0.1, w]), A)[:2] for w in (-1, 1)]
    assert abs(rates[0] - rates[1]) > 1e-3
    plain = [2 * (state[:2] - p_obs) @ unicycle.rhs(state, np.array([0.1, w]))[:2] for w in (-1, 1)]
    assert plain[0] == pytest.approx(plain[1])


def _spec(m, pieces, horizon=10, dt=0.1, cost="goal"):
    return OcpSpec(m, horizon, dt, (QuadraticCost(np.diag([2, 2, 0.5]), np.diag([0.5, 0.05]), cost),),
                   pieces, dynamics=offset_unicycle(A), input_lower=(0.0, -1.5), input_upper=(0.2, 1.5))




@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), beta=st.floats(0.05, 0.9))
def test_robot_robot_rows_are_eq_3_86(seed, beta):
    """Every row equals 2 (p_i - p_j).(f_i - f_j) + beta h (continuous) or h(k+1) - (1 - beta) h(k) (discrete)."""
    rng = np.random.default_rng(seed)
    m, n, dt = 3, 3, 0.1
    X, U = rng.normal(size=(3 * m, n + 1)), rng.normal(size=(2 * m, n))
    radii = rng.uniform(0.05, 0.2, m)
    for form in ("continuous", "discrete"):
        t = build(_spec(m, (RobotRobotCbc(form),), n, dt))
        rows = ca.Function("g", [t.nlp["x"], t.nlp["p"]], [t.nlp["g"]])
        p = t.parameter_vector({"x0": X[:, 0], "x_ref": np.zeros(3 * m), "beta": beta, "robot_radii": radii})
        g = np.asarray(rows(t.pack_guess(X, U), p)).ravel()[-(n * 3):]
        expected = []
        for k in range(n):
            for i in range(m):
                for j in range(i + 1, m):
                    pi, pj = X[3 * i:3 * i + 2, k], X[3 * j:3 * j + 2, k]
                    h = np.sum((pi - pj) ** 2) - (radii[i] + radii[j]) ** 2
                    if form == "continuous":
                        fi = unicycle.offset_rhs(X[3 * i:3 * i + 3, k], U[2 * i:2 * i + 2, k], A)[:2]
                        fj = unicycle.offset_rhs(X[3 * j:3 * j + 3, k], U[2 * j:2 * j + 2, k], A)[:2]
                        expected.append(2 * (pi - pj) @ (fi - fj) + beta * h)
                    else:
                        qi, qj = X[3 * i:3 * i + 2, k + 1], X[3 * j:3 * j + 2, k + 1]
                        expected.append(np.sum((qi - qj) ** 2) - (radii[i] + radii[j]) ** 2 - (1 - beta) * h)
        np.testing.assert_allclose(g, expected, rtol=1e-10, atol=1e-10)


def test_obstacle_rows_are_eq_3_88_with_a_moving_obstacle():
    rng = np.random.default_rng(4)
    n, dt, beta = 3, 0.1, 0.15
    X, U = rng.normal(size=(3, n + 1)), rng.normal(size=(2, n))
    centre, vel, r, r_obs = np.array([[0.4], [-0.3]]), np.array([[0.2], [0.1]]), 0.1, 0.25
    t = build(_spec(1, (ObstacleCbc(1),), n, dt))
    rows = ca.Function("g", [t.nlp["x"], t.nlp["p"]], [t.nlp["g"]])
    p = t.parameter_vector({"x0": X[:, 0], "x_ref": np.zeros(3), "beta": beta, "robot_radii": [r],
                            "obstacle_centres": centre, "obstacle_radii": [r_obs], "obstacle_velocities": vel})
    g = np.asarray(rows(t.pack_guess(X, U), p)).ravel()[-n:]
    for k in range(n):
        z = centre[:, 0] + k * dt * vel[:, 0]
        h = obstacle_barrier(X[:2, k], z, r, r_obs)
        rate = 2 * (X[:2, k] - z) @ (unicycle.offset_rhs(X[:, k], U[:, k], A)[:2] - vel[:, 0])
        assert g[k] == pytest.approx(rate + beta * h, rel=1e-10, abs=1e-12)


def test_steps_limits_the_rows_to_the_first_predicted_steps():
    full = build(_spec(1, (ObstacleCbc(2),), 10))
    half = build(_spec(1, (ObstacleCbc(2, steps=5),), 10))
    assert full.lbg.size - half.lbg.size == 2 * 5


def test_barrier_condition_of_a_position_barrier_matches_the_obstacle_piece():
    """The generic helper (used by learned barriers) with h = ||p - z||^2 - r^2 equals ObstacleCbc's row."""
    t = build(_spec(1, (ObstacleCbc(1),), 3))
    from mamp.nmpc.ocp import Context
    X, U = ca.SX.sym("X", 3, 4), ca.SX.sym("U", 2, 3)
    ctx = Context(X, U, {}, 1, 3, 0.1, 3, 2, offset_unicycle(A))
    z = np.array([0.4, -0.3])
    row = barrier_condition(lambda q: ca.sumsqr(q - z) - 0.35 ** 2, ctx, 0, 1, 0.1)
    f = ca.Function("row", [X, U], [row])
    xs, us = np.random.default_rng(1).normal(size=(3, 4)), np.random.default_rng(2).normal(size=(2, 3))
    expected = 2 * (xs[:2, 1] - z) @ unicycle.offset_rhs(xs[:, 1], us[:, 1], A)[:2] + 0.1 * obstacle_barrier(
        xs[:2, 1], z, 0.1, 0.25)
    assert float(f(xs, us)) == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ParameterError, match="k must be in 0..2"):
        barrier_condition(lambda q: ca.sumsqr(q), ctx, 0, 3, 0.1)
    assert t.lbg.size > 0


def test_cbc_closed_loop_keeps_clear_of_an_obstacle_on_the_path_and_the_cbc_holds_along_the_plant():
    """A robot driven to a goal behind an obstacle: clearance recomputed between samples stays positive and the
    continuous CBC, evaluated on the plant states and applied inputs, is satisfied up to the model-plant gap."""
    beta, r, r_obs, centre = 0.2, 0.1, 0.2, np.array([0.8, 0.12])   # off the line: no head-on deadlock
    spec = _spec(1, (ObstacleCbc(1),), 30, 0.1)
    controller = NmpcController(spec, reference_config())
    plant = unicycle.offset_stepper(A)
    params = {"x_ref": [1.6, 0.0, 0.0], "beta": beta, "robot_radii": [r], "obstacle_centres": centre.reshape(2, 1),
              "obstacle_radii": [r_obs], "obstacle_velocities": np.zeros((2, 1))}
    log = run_closed_loop(controller, np.array([[0.0, 0.0, 0.0]]), params, 150, plant=plant)
    assert log.failures == 0
    fine = [log.states[0, 0]]
    for k in range(len(log.inputs)):
        x = log.states[k, 0]
        for _ in range(10):
            x = plant(x, log.inputs[k, 0], 0.01)
            fine.append(x)
    clearance = np.linalg.norm(np.array(fine)[:, :2] - centre, axis=1) - (r + r_obs)
    assert clearance.min() > 0
    assert log.states[-1, 0, 0] > centre[0] + r + r_obs       # it got past the obstacle (v >= 0: no reversing,
    # and without terminal cost a lateral offset of the goal remains: an equilibrium of the pose-regulation cost)
    assert np.array(fine)[:, 1].max() > 0.05 or np.array(fine)[:, 1].min() < -0.05   # it did swerve
    cbc = [2 * (log.states[k, 0, :2] - centre) @ unicycle.offset_rhs(log.states[k, 0], log.inputs[k, 0], A)[:2]
           + beta * obstacle_barrier(log.states[k, 0, :2], centre, r, r_obs) for k in range(len(log.inputs))]
    assert min(cbc) > -1e-6


@pytest.mark.parametrize("piece, values, message", [
    (ObstacleCbc(1), {"beta": 0.0}, "beta must be positive"),
    (ObstacleCbc(1), {"beta": -0.1}, "beta must be positive"),
    (ObstacleCbc(1, "discrete"), {"beta": 1.0}, "beta must be below 1"),
    (RobotRobotCbc("discrete"), {"beta": 1.5}, "beta must be below 1"),
    (ObstacleCbc(1), {"obstacle_centres": [[0.05], [0.0]]}, "obstacle 1 overlaps robot 1"),
    (ObstacleCbc(1), {"obstacle_radii": [-0.1]}, "obstacle_radii must be non-negative"),
    (RobotRobotCbc(), {"x0": [0, 0, 0, 0.15, 0, 0]}, "robots 1 and 2 start 0.15 m apart"),
    (RobotRobotCbc(), {"robot_radii": [0.1, 0.0]}, "robot_radii must be positive"),
    (PairwiseDistance(), {"x0": [0, 0, 0, 0.2, 0, 0]}, "no feasible start: robots 1 and 2"),
])
def test_bad_values_raise_before_any_solve(piece, values, message):
    spec = _spec(2, (piece,), 5)
    controller = NmpcController(spec, reference_config())
    base = {"x_ref": np.zeros(6), "beta": 0.1, "robot_radii": [0.1, 0.1], "obstacle_centres": [[1.0], [1.0]],
            "obstacle_radii": [0.2], "obstacle_velocities": [[0.0], [0.0]], "d_min": 0.3}
    needed = set(controller.transcription.parameter_slices) - {"x0"}
    params = {k: v for k, v in {**base, **values}.items() if k in needed}
    x0 = np.asarray(values.get("x0", [0, 0, 0, 1.0, -1.0, 0]), dtype=float).reshape(2, 3)
    with pytest.raises(ParameterError, match=message):
        run_closed_loop(controller, x0, params, 3, plant=unicycle.offset_stepper(A))


@pytest.mark.parametrize("make, message", [
    (lambda: RobotRobotCbc("exact"), "form must be one of"),
    (lambda: ObstacleCbc(0), "n_obstacles must be a positive integer"),
    (lambda: offset_unicycle(0.0), "a must be a positive"),
    (lambda: offset_unicycle(0.05, "rk4"), "model must be 'euler' or 'exact'"),
    (lambda: unicycle.offset_stepper(-0.1), "a must be a positive"),
    (lambda: unicycle.offset_stepper(0.1, "midpoint"), "method must be one of"),
])
def test_bad_construction_names_the_parameter(make, message):
    with pytest.raises(ParameterError, match=message):
        make()
