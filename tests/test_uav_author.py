"""The author's published tracking script, replayed without ROS (mamp.uav.author): its switches, its law against
Eq. 3.116-3.118, its centroid lag against the closed form of its discrete loop, and bad input."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.repro.config import load_config, scenario_params
from mamp.repro.errors import ConfigError, ParameterError
from mamp.uav.author import (
    AuthorScript,
    author_from_params,
    centroid_lag_closed_form,
    replay,
    script_control,
    script_gradients,
    script_pairs,
)
from mamp.uav.model import control, potential_gradient_sum
from mamp.uav.settings import Gains


def published() -> AuthorScript:
    return author_from_params(scenario_params(load_config(), "uav", "author_five_fail_one"))


def test_the_pairs_are_tested_in_the_scripts_order():
    assert script_pairs(5) == [(0, 1), (0, 2), (1, 2), (0, 3), (0, 4), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)]
    assert script_pairs(3) == [(0, 1), (0, 2), (1, 2)]


def test_only_the_first_far_pair_loses_its_term():
    """Pairs 12 and 13 are both farther than sqrt(p) = 1 m: the script's if/elif chain drops 12 alone."""
    x = np.array([[0.0, 0.0, 1.0], [3.0, 0.0, 1.0], [0.0, 2.0, 1.0]])
    full = script_gradients(x, 1.0, "a", "none")
    dropped = script_gradients(x, 1.0, "a", "first_far_pair")
    term_12 = (1 - 1.0 / 9.0) * (x[0] - x[1]) / 3.0
    np.testing.assert_allclose(dropped[0], full[0] - term_12, atol=1e-15)
    np.testing.assert_allclose(dropped[1], full[1] + term_12, atol=1e-15)
    np.testing.assert_allclose(dropped[2], full[2], atol=1e-15)   # pair 13 is far too, and keeps its term
    close = np.array([[0.0, 0.0, 1.0], [0.5, 0.0, 1.0], [0.0, 0.5, 1.0]])
    np.testing.assert_array_equal(script_gradients(close, 1.0, "a", "first_far_pair"),
                                  script_gradients(close, 1.0, "a", "none"))


def test_the_scripts_weight_is_eq_3_118_only_at_a_equal_one():
    x = np.array([[0.0, 0.0, 1.0], [0.7, 0.2, 1.0], [-0.3, 0.6, 1.0]])
    np.testing.assert_allclose(script_gradients(x, 1.0, "sqrt_a", "none"), potential_gradient_sum(x, 1.0), atol=1e-15)
    np.testing.assert_allclose(script_gradients(x, 0.25, "a", "none"), potential_gradient_sum(x, 0.25), atol=1e-15)
    assert not np.allclose(script_gradients(x, 0.25, "sqrt_a", "none"), potential_gradient_sum(x, 0.25))


coordinates = st.floats(-3.0, 3.0, allow_nan=False)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(coordinates, coordinates, coordinates), min_size=2, max_size=6, unique=True),
       st.sampled_from(["sqrt_a", "a"]), st.sampled_from(["first_far_pair", "none"]))
def test_the_pair_terms_cancel_in_the_centroid(points, weight, drop):
    """Each pair enters both UAVs with opposite signs, also when dropped: the gradients sum to zero, so the
    centroid follows the linear loop whatever the formation (the closed form's premise)."""
    x = np.array(points)
    gaps = np.linalg.norm(x[:, None] - x[None], axis=-1) + np.eye(len(x))
    if gaps.min() < 1e-2:
        return
    assert np.allclose(script_gradients(x, 0.8, weight, drop).sum(axis=0), 0.0, atol=1e-9 * (1 + 1 / gaps.min() ** 2))


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_the_scripts_law_is_eq_3_116_with_every_pair_kept(seed):
    rng = np.random.default_rng(seed)
    gains = published().gains
    x = rng.uniform(-2, 2, size=(4, 3))
    e, e_dot, acc = rng.normal(size=(4, 3)), rng.normal(size=(4, 3)), rng.normal(size=3)
    ours = control(e, e_dot, x, acc, Gains.from_script(gains.m, gains.k1, gains.k2, gains.k3, gains.a))
    np.testing.assert_allclose(script_control(e, e_dot, x, acc, gains, "a", "none"), ours, atol=1e-12)


def test_the_published_pacing_covers_a_tenth_of_the_wall_time():
    """Five 0.1-s sleeps per 0.05-s step: the loop stops after 50 s of wall time with 5 s of model time."""
    script = published()
    assert script.steps == 101
    result = replay(script)
    assert result.metrics["model_time_s"] == pytest.approx(5.05)
    assert result.metrics["wall_time_s"] == pytest.approx(50.5)
    assert result.metrics["centroid_lag_closed_form_m"] is None   # no closed form when the target runs ahead


@pytest.mark.parametrize("integration", ["unit_mass", "mass"])
def test_the_real_time_replay_settles_on_the_closed_form_lag(integration):
    """Target read in real time: the centroid's lag on the circle is the steady state of the discrete loop; the
    unit-mass model (the script) lags by about 4 cm, the mass model (Eq. 3.114) by under 1 mm."""
    script = author_from_params({**scenario_params(load_config(), "uav", "author_five_real_time"),
                                 "integration": integration})
    result = replay(script)
    expected = centroid_lag_closed_form(script)
    assert result.metrics["centroid_lag_final_m"] == pytest.approx(expected, rel=1e-5)
    if integration == "unit_mass":   # the continuous loop's lag (1 - m) w^2 R / |k1 - w^2 + i k2 w|, 0.0408 m
        w, radius, m = 0.4, 0.25, script.gains.m
        assert expected == pytest.approx((1 - m) * w**2 * radius / abs(1 - w**2 + 1j * w), rel=0.05)
        assert 0.03 < expected < 0.05
    else:                            # exact feedforward: only the Euler step's error is left
        assert expected < 1e-3


@pytest.mark.parametrize(("change", "pattern"), [
    ({"integration": "rk4"}, "integration must be one of"),
    ({"pair_drop": "all"}, "pair_drop must be one of"),
    ({"dt_s": 0.0}, "dt_s must be a positive"),
    ({"initial_positions_m": [[0.0, 0.0]]}, "two or more"),
])
def test_bad_replay_settings_are_named(change, pattern):
    params = {**scenario_params(load_config(), "uav", "author_five_fail_one"), **change}
    with pytest.raises(ParameterError, match=pattern):
        author_from_params(params)
    with pytest.raises(ConfigError, match="unknown parameter"):
        author_from_params({**params, "sleep_s": 0.1})
