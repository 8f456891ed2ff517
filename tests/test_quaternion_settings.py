"""Bad input to the Sec. 3.2 scenarios gets a message that names the parameter."""

import copy

import pytest

from mamp.quaternion import run_avoidance, run_portrait, run_position
from mamp.repro.config import load_config, scenario_params
from mamp.repro.errors import ConfigError, ParameterError


@pytest.fixture(scope="module")
def config():
    return load_config()


def params(config, scenario, **changes):
    p = copy.deepcopy(scenario_params(config, "quaternion", scenario))
    p.update(changes)
    return p


def case(**changes):
    base = {"label": "x", "x_m": 1.0, "y_m": 1.0, "theta_deg": 0.0, "k_v": -0.1, "k_w": -0.5}
    base.update(changes)
    return base


@pytest.mark.parametrize(("changes", "pattern"), [
    ({"k_v": 0.0}, "k_v .* must be nonzero"),
    ({"k_v": -0.5, "k_w": -0.1}, "violate the ordering"),     # k_v < k_w < 0
    ({"k_v": 0.5, "k_w": 0.1}, "violate the ordering"),       # 0 < k_w < k_v
    ({"k_v": -0.1, "k_w": 0.5}, "violate the ordering"),      # mixed signs
    ({"x_m": 0.0, "y_m": 0.0}, "must not be the target"),
])
def test_bad_position_cases_are_rejected(config, changes, pattern):
    with pytest.raises(ParameterError, match=pattern):
        run_position(params(config, "fig_3_14", cases=[case(**changes)]))


def test_bad_portrait_gains_and_grid_are_rejected(config):
    with pytest.raises(ParameterError, match="k_v must be nonzero"):
        run_portrait(params(config, "portrait_negative", k_v=0.0))
    with pytest.raises(ParameterError, match="beta0_over_pi"):
        run_portrait(params(config, "portrait_negative", beta0_over_pi=[1.0]))


def test_initial_position_inside_an_obstacle_is_rejected(config):
    with pytest.raises(ParameterError, match=r"starts\[0\] .* inside obstacle 3"):
        run_avoidance(params(config, "fig_3_15_nav", starts=[[3.1, 0.1, 0.0]]))


def test_initial_position_outside_the_boundary_is_rejected(config):
    with pytest.raises(ParameterError, match="outside the domain boundary"):
        run_avoidance(params(config, "fig_3_15_nav", starts=[[4.6, 0.0, 0.0]]))


def test_theorem_gain_relation_is_enforced_when_asked(config):
    with pytest.raises(ParameterError, match="Theorem 3.2.7 requires"):
        run_avoidance(params(config, "fig_3_15_nav", k_w=-1.5))


def test_positive_gains_are_rejected_for_obstacle_avoidance(config):
    with pytest.raises(ParameterError, match="needs k_v < 0"):
        run_avoidance(params(config, "fig_3_15_nav", k_v=0.5, k_w=1.0))


def test_navigation_function_needs_a_boundary(config):
    p = params(config, "fig_3_15_nav")
    p["field"] = dict(p["field"], boundary_radius_m=None)
    with pytest.raises(ParameterError, match="boundary_radius_m"):
        run_avoidance(p)


def test_obstacle_on_the_target_is_rejected(config):
    p = params(config, "fig_3_15_art")
    p["field"] = dict(p["field"], obstacles=[[0.1, 0.0, 0.3]])
    with pytest.raises(ParameterError, match="contains the target"):
        run_avoidance(p)


def test_unknown_parameter_is_rejected(config):
    p = params(config, "fig_3_14")
    p["gian"] = 1.0
    with pytest.raises(ConfigError, match="gian"):
        run_position(p)
