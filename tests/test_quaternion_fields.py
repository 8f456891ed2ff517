"""Sec. 3.2 potential fields: analytic gradients against finite differences, boundary values."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.quaternion.fields import build_field
from mamp.quaternion.settings import FieldSettings

OBSTACLES = ((1.3, 0.75, 0.4), (-1.3, 0.75, 0.4), (0.0, -1.5, 0.4), (3.0, 0.0, 0.5))
NAV = FieldSettings("navigation", OBSTACLES, 4.5, 6.0, 1.0, 0.02, 0.5)
ART = FieldSettings("attractive_repulsive", OBSTACLES, None, 6.0, 1.0, 0.02, 0.5)
point = st.tuples(st.floats(-4.2, 4.2), st.floats(-4.2, 4.2))


def finite_difference(field, x, y, h=1e-6):
    fx = (field.value_and_gradient(x + h, y)[0] - field.value_and_gradient(x - h, y)[0]) / (2 * h)
    fy = (field.value_and_gradient(x, y + h)[0] - field.value_and_gradient(x, y - h)[0]) / (2 * h)
    return float(fx), float(fy)


@pytest.mark.parametrize("spec", [NAV, ART], ids=["navigation", "attractive_repulsive"])
@settings(max_examples=200, deadline=None)
@given(p=point)
def test_analytic_gradient_matches_finite_differences(spec, p):
    field = build_field(spec)
    x, y = p
    if field.obstacles.clearance(x, y) < 0.02 or np.hypot(x, y) > 4.3:
        return
    _, gx, gy = field.value_and_gradient(x, y)
    fx, fy = finite_difference(field, x, y)
    scale = max(1.0, abs(float(gx)), abs(float(gy)))
    assert float(gx) == pytest.approx(fx, abs=1e-6 * scale)
    assert float(gy) == pytest.approx(fy, abs=1e-6 * scale)


def test_navigation_function_is_zero_at_the_goal_and_one_on_every_boundary():
    field = build_field(NAV)
    assert float(field.value_and_gradient(0.0, 0.0)[0]) == 0.0
    angles = np.linspace(0, 2 * np.pi, 13)
    for cx, cy, r in OBSTACLES:
        psi = field.value_and_gradient(cx + r * np.cos(angles), cy + r * np.sin(angles))[0]
        np.testing.assert_allclose(psi, 1.0, atol=1e-12)
    np.testing.assert_allclose(field.value_and_gradient(4.5 * np.cos(angles), 4.5 * np.sin(angles))[0], 1.0, atol=1e-12)
    grid = np.linspace(-4, 4, 81)
    gx, gy = np.meshgrid(grid, grid)
    free = field.obstacles.clearance(gx, gy) > 1e-3
    with np.errstate(invalid="ignore"):  # psi is undefined inside the obstacles
        psi = field.value_and_gradient(gx, gy)[0][free]
    assert psi.min() >= 0 and psi.max() < 1


def test_attractive_repulsive_gradient_grows_without_bound_at_an_obstacle():
    field = build_field(ART)
    cx, cy, r = OBSTACLES[3]
    norms = [np.hypot(*field.value_and_gradient(cx - r - d, cy)[1:]) for d in (0.1, 0.01, 0.001)]
    assert norms[0] < norms[1] < norms[2] and norms[2] > 1e4
    far = field.value_and_gradient(-0.2, 3.5)
    np.testing.assert_allclose(far[1:], [-0.2, 3.5])  # outside every zone of influence: k_a x


def test_clearance_of_obstacles_and_boundary():
    field = build_field(NAV)
    assert float(field.obstacles.clearance(0.0, 0.0)) == pytest.approx(min(np.hypot(c[0], c[1]) - c[2] for c in OBSTACLES))
    assert float(field.obstacles.clearance(4.4, 0.0)) == pytest.approx(min(0.1, 1.4 - 0.5))
    assert float(build_field(ART).obstacles.clearance(100.0, 0.0)) > 90
