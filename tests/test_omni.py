"""Sec. 3.1: model, wheel maps, controllers, LMI designs and their independent checks."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import expm

from mamp.omni import lmi
from mamp.omni.model import (
    Reference,
    mass_matrix,
    odometry_twist,
    plant_matrices,
    tracking_realization,
    weighted_error_realization,
    wheel_jacobian,
    wheel_torques,
    wrench_from_torques,
)
from mamp.omni.settings import Gains, Reading
from mamp.omni.simulation import foh_discretization, simulate_loop
from mamp.repro.errors import ParameterError

EQ_3_20 = np.array([[5.01, 0, 0, 12.33, 0, 0], [0, 5.01, 0, 0, 12.33, 0], [0, 0, 35.31, 0, 0, 39.54]])
vec3 = st.tuples(st.floats(-5, 5), st.floats(-5, 5), st.floats(-5, 5)).map(np.array)


@given(st.floats(-np.pi, np.pi), vec3, vec3)
def test_torque_map_is_power_consistent_with_odometry(phi, wrench, wheel_rates):
    """Eq. (3.22) is the transpose of Eq. (3.21): wheel power equals body power."""
    jac = wheel_jacobian(0.03, 0.1)
    torques = wheel_torques(phi, wrench, jac)
    twist = odometry_twist(phi, wheel_rates, jac)
    assert torques @ wheel_rates == pytest.approx(wrench @ twist, rel=1e-9, abs=1e-9)


@given(st.floats(-np.pi, np.pi), vec3)
def test_torques_produce_the_commanded_wrench(phi, wrench):
    jac = wheel_jacobian(0.03, 0.1)
    np.testing.assert_allclose(wrench_from_torques(phi, wheel_torques(phi, wrench, jac), jac), wrench, atol=1e-9)


def test_pure_rotation_of_the_wheels_spins_the_robot():
    jac = wheel_jacobian(0.03, 0.1)
    twist = odometry_twist(0.0, np.ones(3), jac)
    np.testing.assert_allclose(twist, [0.0, 0.0, -0.03 / 0.1], atol=1e-15)


def test_plant_is_a_double_integrator():
    a, b = plant_matrices(mass_matrix(2.0, 0.1))
    assert a.shape == (6, 6) and b.shape == (6, 3)
    np.testing.assert_allclose(b[3:], np.diag([0.5, 0.5, 1 / (0.5 * 2.0 * 0.01)]))
    assert np.allclose(np.linalg.matrix_power(a, 2), 0)


def test_classical_error_dynamics_eq_3_12():
    """With M = I, u = -(K e' + Lambda e) + x_r'' gives e'' + K e' + Lambda e = 0 (Eq. 3.12)."""
    a, b = plant_matrices(np.eye(3))
    gains = Gains(0.5, 0.25, tuple(map(tuple, EQ_3_20)))
    closed = a - b @ gains.classical()
    expected = np.roots([1.0, 0.25, 0.5])
    got = np.sort_complex(np.linalg.eigvals(closed))
    np.testing.assert_allclose(got, np.sort_complex(np.repeat(expected, 3)), atol=1e-6)


def test_first_order_hold_is_exact_for_linear_inputs():
    a, g, h = np.array([[-2.0]]), np.array([[3.0]]), 0.7
    phi, g0, g1 = foh_discretization(a, g, h)
    # x' = -2 x + 3 (w0 + s t / h) with w0 = 1, s = 0.5, from x0 = 0.4: integrate exactly via a 3x3 expm
    big = np.array([[-2.0, 3.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    exact = expm(big * h) @ np.array([0.4, 1.0, 0.5 / h])
    assert phi[0, 0] * 0.4 + g0[0, 0] * 1.0 + g1[0, 0] * 0.5 == pytest.approx(exact[0], rel=1e-12)


def test_references_are_consistent_eq_3_17_3_18():
    t = np.linspace(0, 7, 2001)
    for name in ("circle", "bowtie"):
        pose, twist, accel = Reference(name)(t)
        np.testing.assert_allclose(np.gradient(pose, t, axis=0)[5:-5], twist[5:-5], atol=1e-4)
        np.testing.assert_allclose(np.gradient(twist, t, axis=0)[5:-5], accel[5:-5], atol=1e-4)
    with pytest.raises(ParameterError, match="reference"):
        Reference("square")(t)


def test_norm_methods_agree_with_a_closed_form():
    # G(s) = 2 / (s + 4): ||G||_inf = 0.5
    a, b, c, d = np.array([[-4.0]]), np.array([[1.0]]), np.array([[2.0]]), np.zeros((1, 1))
    assert lmi.hinf_norm_sweep(a, b, c, d) == pytest.approx(0.5, rel=1e-9)
    assert lmi.hinf_norm_hamiltonian(a, b, c, d) == pytest.approx(0.5, rel=1e-8)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000))
def test_sweep_and_hamiltonian_agree_on_random_stable_systems(seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(4, 4))
    a -= (np.linalg.eigvals(a).real.max() + 0.5) * np.eye(4)
    b, c, d = rng.normal(size=(4, 2)), rng.normal(size=(3, 4)), 0.1 * rng.normal(size=(3, 2))
    assert lmi.hinf_norm_sweep(a, b, c, d) == pytest.approx(lmi.hinf_norm_hamiltonian(a, b, c, d), rel=1e-5)


def test_literal_problem_is_degenerate_and_backing_off_gives_finite_gains():
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    optimum = lmi.minimum_gamma(sys)
    assert 1.0 <= optimum.gamma < 1.001
    assert np.linalg.norm(optimum.gain, 2) > 1e3
    backed = lmi.bounded_gain(sys, 1.2 * optimum.gamma)
    assert backed.norm_sweep <= backed.gamma * (1 + 1e-6)
    assert backed.max_real_eigenvalue < 0
    assert np.linalg.norm(backed.gain, 2) < np.linalg.norm(optimum.gain, 2) / 100


def test_weighted_design_certifies_its_norm():
    sys = weighted_error_realization(mass_matrix(1.0, 0.1), 1.0, 0.3)
    design = lmi.minimum_gamma(sys)
    assert design.norm_sweep <= design.gamma * (1 + 1e-6)
    assert design.norm_sweep == pytest.approx(design.norm_hamiltonian, rel=1e-6)


def test_a_bound_below_the_optimum_is_reported_not_returned():
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    with pytest.raises(lmi.LMIError, match="no floor"):
        lmi.bounded_gain(sys, 0.9)


def test_unstable_or_indefinite_answers_are_errors():
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    with pytest.raises(lmi.LMIError, match="not positive definite"):
        lmi._accept("x", sys, 1.0, np.zeros((3, 6)), -np.eye(6), "optimal")
    with pytest.raises(lmi.LMIError, match="unstable"):
        lmi._accept("x", sys, 1.0, np.zeros((3, 6)), np.eye(6), "optimal")


@pytest.mark.parametrize(("call", "pattern"), [
    (lambda: mass_matrix(0.0, 0.1), "mass"),
    (lambda: mass_matrix(1.0, -0.1), "wheel_distance"),
    (lambda: Gains(-0.5, 0.25, tuple(map(tuple, EQ_3_20))), "Lambda"),
    (lambda: Gains(0.5, 0.0, tuple(map(tuple, EQ_3_20))), "twist gain K"),
    (lambda: Reading(-1.0, "printed", "origin"), "mass"),
    (lambda: Reading(1.0, "double", "origin"), "feedforward"),
    (lambda: plant_matrices(-np.eye(3)), "positive definite"),
])
def test_bad_input_is_named(call, pattern):
    with pytest.raises(ParameterError, match=pattern):
        call()


def test_noise_free_part_converges_for_eq_3_20():
    """Eq. 3.20's loop is stable: from the origin the circle's error shrinks to the noise floor."""
    run = simulate_loop(EQ_3_20, Reading(1.0, "printed", "origin"), 0.1, Reference("circle"), 30.0, 0.01)
    error = np.linalg.norm(run["x"][:, :3] - run["x_ref"][:, :3], axis=1)
    assert error[0] > 3.0 and error[-500:].max() < 0.4
