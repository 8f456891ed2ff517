"""Sec. 3.2 controllers: Eq. (3.29)-(3.30) from x, y, q_z, q_w only, Eq. (3.44), the reduced system."""

import ast
import inspect

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.quaternion import controller
from mamp.quaternion.controller import (
    avoidance_control,
    avoidance_control_gradient,
    polar_closed_loop_rhs,
    position_control,
    reduced_rhs,
)
from mamp.robots import unicycle

coord = st.floats(-5, 5).filter(lambda v: abs(v) > 1e-3)
angle = st.floats(-10, 10)
gain = st.floats(0.05, 2.0)


def test_no_angle_is_ever_computed_in_the_controller_module():
    """Structural: the controller module calls no inverse trigonometric function."""
    tree = ast.parse(inspect.getsource(controller))
    names = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    names |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    forbidden = {"atan", "atan2", "arctan", "arctan2", "angle", "arcsin", "arccos", "asin", "acos"}
    assert not names & forbidden, names & forbidden


def test_the_laws_take_only_the_measurements():
    assert list(inspect.signature(position_control).parameters) == ["x", "y", "q_z", "q_w", "k_v", "k_w"]
    assert list(inspect.signature(avoidance_control).parameters)[:4] == ["x", "y", "q_z", "q_w"]


@given(coord, coord, angle, gain, gain)
def test_quaternion_form_equals_eq_3_28(x, y, theta, a, b):
    """Eq. (3.30) = Eq. (3.28): v = k_v rho, omega = k_w sin(theta - alpha)."""
    k_v, k_w = -a, -a - b
    q_z, q_w = unicycle.heading_quaternion(theta)
    v, omega = position_control(x, y, q_z, q_w, k_v, k_w)
    assert v == pytest.approx(k_v * np.hypot(x, y), rel=1e-12)
    assert omega == pytest.approx(k_w * np.sin(theta - np.arctan2(y, x)), abs=1e-10)


@given(coord, coord, angle)
def test_both_quaternions_of_a_heading_give_the_same_input(x, y, theta):
    q_z, q_w = unicycle.heading_quaternion(theta)
    np.testing.assert_allclose(position_control(x, y, q_z, q_w, -0.5, -1.5),
                               position_control(x, y, -q_z, -q_w, -0.5, -1.5), atol=1e-12)


@given(coord, coord, st.floats(1e-9, 1e-4))
def test_input_is_continuous_across_plus_minus_pi(x, y, eps):
    """Heading pi - eps and pi + eps (measured as -pi + eps) give nearly the same omega."""
    below = position_control(x, y, *unicycle.heading_quaternion(np.pi - eps), -0.5, -1.5)[1]
    above = position_control(x, y, *unicycle.heading_quaternion(unicycle.wrap_angle(np.pi + eps)), -0.5, -1.5)[1]
    assert abs(below - above) <= 1.5 * 2 * eps * 1.01 + 1e-12


@given(coord, coord, angle, gain)
def test_avoidance_law_with_a_quadratic_field_is_the_position_law(x, y, theta, a):
    """For phi = ||x||^2 / 2 (grad = x, mu = rho) both readings of Eq. (3.44) equal Eq. (3.28)."""
    k_v, k_w = -a, -2 * a
    q = unicycle.heading_quaternion(theta)
    expected = position_control(x, y, *q, k_v, k_w)
    np.testing.assert_allclose(avoidance_control(x, y, *q, x, y, k_v, k_w), expected, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(avoidance_control_gradient(x, y, *q, x, y, k_v, k_w), expected, rtol=1e-10, atol=1e-12)


@given(coord, coord, angle, gain, gain)
def test_closed_loop_in_polar_coordinates_is_eq_3_31_and_3_32(x, y, theta, a, b):
    """The unicycle under Eq. (3.29) has rho' = k_v rho cos(beta), alpha' = k_v sin(beta), theta' = k_w sin(beta)."""
    k_v, k_w = a, a + b
    state = np.array([x, y, theta])
    v, omega = position_control(x, y, *unicycle.heading_quaternion(theta), k_v, k_w)
    dx, dy, dth = unicycle.rhs(state, np.array([v, omega]))
    rho, alpha = np.hypot(x, y), np.arctan2(y, x)
    d_rho = (x * dx + y * dy) / rho
    d_alpha = (x * dy - y * dx) / rho**2
    np.testing.assert_allclose([d_rho, d_alpha, dth], polar_closed_loop_rhs(rho, alpha, theta, k_v, k_w), atol=1e-9)
    np.testing.assert_allclose(d_rho, reduced_rhs(rho, theta - alpha, k_v, k_w)[0], atol=1e-9)
    np.testing.assert_allclose(dth - d_alpha, reduced_rhs(rho, theta - alpha, k_v, k_w)[1], atol=1e-9)


def test_arrays_of_robots():
    x, y, th = np.array([1.0, -2.0, 0.5]), np.array([0.5, 1.0, -3.0]), np.array([0.1, 2.0, -2.5])
    v, omega = position_control(x, y, *unicycle.heading_quaternion(th), 0.1, 0.5)
    assert v.shape == omega.shape == (3,)
