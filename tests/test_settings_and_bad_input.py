"""Bad input gets a message that names the parameter (Sec. 2.1 scenarios)."""

import copy

import numpy as np
import pytest

from mamp.consensus import run_regulation, run_tracking
from mamp.repro.config import load_config, scenario_params
from mamp.repro.errors import ConfigError, ParameterError


@pytest.fixture(scope="module")
def config():
    return load_config()


def regulation(config, **changes):
    params = scenario_params(config, "consensus", "regulation_fast")
    params.update(changes)
    return params


@pytest.mark.parametrize(("changes", "pattern"), [
    ({"gain": 0.0}, "gain K"),
    ({"gain": -1.0}, "gain K"),
    ({"n_segments": 0}, "n_segments"),
    ({"gamma_m": 0.0}, "gamma_m"),
    ({"gamma_m": -1e-4}, "gamma_m"),
    ({"target_m": [1.0, 0.0]}, "target_m .* unreachable"),
    ({"target_m": [0.001, 0.0]}, "target_m .* unreachable"),
    ({"initial_lengths_m": [0.01, 0.01]}, "initial_lengths_m"),
])
def test_bad_regulation_parameters_are_rejected(config, changes, pattern):
    with pytest.raises(ParameterError, match=pattern):
        run_regulation(regulation(config, **changes))


def test_unknown_parameter_is_rejected(config):
    params = regulation(config)
    params["gian"] = 1.0
    with pytest.raises(ConfigError, match="gian"):
        run_regulation(params)


def test_spacing_not_above_gamma_is_rejected(config):
    params = scenario_params(config, "consensus", "asu")
    params["spacing_m"] = params["gamma_m"]
    with pytest.raises(ParameterError, match="spacing_m"):
        run_tracking(params)


def test_unreachable_letter_point_is_rejected(config):
    params = scenario_params(config, "consensus", "asu")
    params["letters"] = copy.deepcopy(params["letters"])
    params["letters"]["origin_m"] = [1.0, 1.0]
    with pytest.raises(ParameterError, match="ASU point 0 .* unreachable"):
        run_tracking(params)


def test_small_regulation_runs_and_converges(config):
    """A short three-segment run: the tip error decays at K from the joint-space model."""
    params = regulation(config, n_segments=3, initial_lengths_m=[0.01] * 3, initial_directions_deg=[0, 30, 60],
                        target_m=[0.02, 0.01], duration_s=20.0, samples=401, snapshot_times_s=[0.0, 20.0])
    result = run_regulation(params)
    assert result.metrics["tip_error_max_rel_deviation"] < 1e-8
    assert result.metrics["tip_error_rate_rel_error"] < 1e-6
    assert result.metrics["lambda2"] == pytest.approx(1.0)
    assert set(result.trajectory.columns) == {"t", "agent", "x", "y", "theta"}
    assert np.all(np.diff(result.arrays["tip_error"]) < 0)
