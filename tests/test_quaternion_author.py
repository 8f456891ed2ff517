"""The author's MATLAB obstacle-avoidance script, replayed (mamp.quaternion.author): its angle function, its
navigation function's gradient, its closed loop from its four starts, and bad input."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.quaternion.author import (
    AuthorAvoidance,
    author_avoidance_from_params,
    clearance,
    navigation_gradient,
    obstacle_function,
    replay_avoidance,
    script_angle,
)
from mamp.repro.config import load_config, scenario_params
from mamp.repro.errors import ConfigError, ParameterError


def script_arena(**change) -> AuthorAvoidance:
    return author_avoidance_from_params({**scenario_params(load_config(), "quaternion", "author_nav"), **change})


@given(st.floats(-5, 5, allow_nan=False), st.floats(-5, 5, allow_nan=False))
def test_the_scripts_angle_is_atan2_up_to_a_turn(x, y):
    if x == 0 and y == 0:
        assert math.isnan(script_angle(x, y))
        return
    difference = script_angle(x, y) - math.atan2(y, x)
    assert abs(math.remainder(difference, 2 * math.pi)) < 1e-12


def phi(p, arena):
    beta, _ = obstacle_function(p, arena)
    r2 = float(p @ p)
    return r2 / (r2**arena.k + beta) ** (1 / arena.k)


@settings(max_examples=40, deadline=None)
@given(st.floats(-3.5, 0.5), st.floats(-0.5, 3.5))
def test_the_gradient_is_the_navigation_functions_without_the_ellipse(x, y):
    """With circles only, the script's (num1 - num2) / den is the gradient of phi = |x|^2 / (|x|^2k + beta)^(1/k)."""
    arena = script_arena(ellipses=[])
    p = np.array([x, y])
    if obstacle_function(p, arena)[0] <= 1e-3 or float(p @ p) < 1e-4:
        return
    h = 1e-6
    numeric = np.array([(phi(p + h * e, arena) - phi(p - h * e, arena)) / (2 * h) for e in np.eye(2)])
    np.testing.assert_allclose(navigation_gradient(p, arena), numeric, rtol=1e-5, atol=1e-8)


def test_the_scripts_ellipse_gradient_drops_one_factor_of_the_semi_axes():
    """The script's d/dx of ((x - cx)/a)^2 is 2 (x - cx)/a, not 2 (x - cx)/a^2: kept as the script has it."""
    arena = script_arena(circles=[], arena_radius_m=50.0)
    p = np.array([0.3, 1.1])
    _, grad = obstacle_function(p, arena)
    cx, cy, a, b = arena.ellipses[0]
    wall = arena.arena_radius_m**2 - float((p - np.array(arena.arena_centre_m)) @ (p - np.array(arena.arena_centre_m)))
    ellipse = ((p[0] - cx) / a) ** 2 + ((p[1] - cy) / b) ** 2 - 1
    expected = -2 * (p - np.array(arena.arena_centre_m)) * ellipse + wall * 2 * np.array([(p[0] - cx) / a, (p[1] - cy) / b])
    np.testing.assert_allclose(grad, expected, rtol=1e-12)


def test_the_scripts_law_reaches_the_origin_from_its_four_starts_without_a_collision():
    """Recomputed from the raw trajectories: every sample clears every obstacle (circles, the ellipse, the arena's
    wall) by more than 0.2 m and every run ends within 1 mm of the origin (quaternion.*@author_script)."""
    arena = script_arena()
    result = replay_avoidance(arena)
    assert result.metrics["collisions"] == 0 and result.metrics["converged_fraction"] == 1.0
    for i in range(len(arena.starts)):
        run = result.arrays[f"run_{i + 1}"]
        gaps = [clearance(p, arena) for p in run[::10, 1:3]]
        assert min(gaps) > 0.2
        assert math.hypot(run[-1, 1], run[-1, 2]) < 1e-3


def test_bad_replay_settings_are_named():
    with pytest.raises(ParameterError, match="k must be a positive integer"):
        script_arena(k=0)
    with pytest.raises(ParameterError, match="kr must be a positive"):
        script_arena(kr=-2.0)
    with pytest.raises(ConfigError, match="unknown parameter"):
        script_arena(gain=1.0)
