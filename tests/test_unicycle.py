"""The shared unicycle model, Eq. (3.23), and its integrators."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.robots import unicycle
from mamp.repro.errors import ParameterError

states = st.tuples(st.floats(-5, 5), st.floats(-5, 5), st.floats(-4, 4)).map(np.array)
controls = st.tuples(st.floats(-1, 1), st.floats(-3, 3)).map(np.array)


@given(states, controls, st.floats(0.001, 0.5))
def test_exact_step_matches_fine_rk4(state, control, dt):
    fine = state.copy()
    for _ in range(200):
        fine = unicycle.step_rk4(fine, control, dt / 200)
    np.testing.assert_allclose(unicycle.step_exact(state, control, dt), fine, atol=1e-10)


@given(states, st.floats(-1, 1), st.floats(0.01, 1.0))
def test_zero_turn_rate_is_a_straight_line(state, v, dt):
    out = unicycle.step_exact(state, np.array([v, 0.0]), dt)
    np.testing.assert_allclose(out[:2], state[:2] + v * dt * np.array([np.cos(state[2]), np.sin(state[2])]), atol=1e-12)
    assert out[2] == pytest.approx(state[2])


def test_a_full_circle_returns_home():
    state = np.array([1.0, 2.0, 0.3])
    out = unicycle.step_exact(state, np.array([0.5, 2 * np.pi]), 1.0)
    np.testing.assert_allclose(out, state + [0, 0, 2 * np.pi], atol=1e-12)


def test_euler_is_first_order_and_differs_from_the_plant():
    state, control, dt = np.zeros(3), np.array([1.0, 1.0]), 0.1
    np.testing.assert_allclose(unicycle.step_euler(state, control, dt), [0.1, 0.0, 0.1])
    assert np.linalg.norm(unicycle.step_exact(state, control, dt) - unicycle.step_euler(state, control, dt)) > 1e-3


def test_batches_of_robots():
    states = np.zeros((4, 3))
    controls = np.tile([1.0, 0.5], (4, 1))
    assert unicycle.step_exact(states, controls, 0.1).shape == (4, 3)


def test_closed_loop_simulation_shapes():
    t, x, u = unicycle.simulate(np.zeros(3), lambda t, s: np.array([0.1, 0.0]), 0.1, 10)
    assert t.shape == (11,) and x.shape == (11, 3) and u.shape == (10, 2)
    assert x[-1, 0] == pytest.approx(0.1)


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="state"):
        unicycle.rhs(np.zeros(2), np.zeros(2))
    with pytest.raises(ParameterError, match="control"):
        unicycle.rhs(np.zeros(3), np.zeros(3))
    with pytest.raises(ParameterError, match="dt"):
        unicycle.step_exact(np.zeros(3), np.zeros(2), 0.0)
    with pytest.raises(ParameterError, match="method"):
        unicycle.simulate(np.zeros(3), lambda t, s: np.zeros(2), 0.1, 3, method="verlet")


def test_wrap_and_quaternion():
    assert unicycle.wrap_angle(3 * np.pi) == pytest.approx(-np.pi)
    qz, qw = unicycle.heading_quaternion(np.pi / 2)
    assert qz == pytest.approx(np.sqrt(0.5)) and qw == pytest.approx(np.sqrt(0.5))
