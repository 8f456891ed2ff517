"""Bad input to the Sec. 3.6 scenarios gets a message that names the parameter."""

import copy

import pytest

from mamp.repro.config import load_config, scenario_params
from mamp.repro.errors import ConfigError, ParameterError
from mamp.uav import run_failure_sweep, run_tracking


@pytest.fixture(scope="module")
def config():
    return load_config()


def scenario(config, name="matlab_2", **changes):
    params = copy.deepcopy(scenario_params(config, "uav", name))
    params.update(changes)
    return params


@pytest.mark.parametrize(("gain", "value", "pattern"), [
    ("k1", 0.0, "gain k1"), ("k1", -1.0, "gain k1"), ("k2", 0.0, "gain k2"), ("lam", -0.5, "gain lambda"),
    ("m", 0.0, "mass m"), ("m", -1.0, "mass m"), ("a", 0.0, "potential constant a"),
])
def test_non_positive_gains_are_rejected(config, gain, value, pattern):
    params = scenario(config)
    params["gains"] = {**params["gains"], gain: value}
    with pytest.raises(ParameterError, match=pattern):
        run_tracking(params)


def test_non_positive_script_gain_is_rejected(config):
    params = scenario(config, "script_gains_circle")
    params["gains"] = {**params["gains"], "k3": 0.0}
    with pytest.raises(ParameterError, match="gain k3"):
        run_tracking(params)


def test_uavs_starting_at_the_same_position_are_rejected(config):
    params = scenario(config)
    params["initial_positions_m"] = [list(p) for p in params["initial_positions_m"]]
    params["initial_positions_m"][3] = list(params["initial_positions_m"][1])
    with pytest.raises(ParameterError, match="UAVs 2 and 4 start at the same position"):
        run_tracking(params)


@pytest.mark.parametrize(("time", "pattern"), [
    (-1.0, "outside the run"), (60.0, "outside the run"), (75.0, "outside the run"), (3.0, "take-off phase"),
])
def test_failure_time_outside_the_run_is_rejected(config, time, pattern):
    params = scenario(config, failures=[{"uav": 2, "time_s": time}])
    with pytest.raises(ParameterError, match=pattern):
        run_tracking(params)


def test_failure_of_an_unknown_or_repeated_uav_is_rejected(config):
    with pytest.raises(ParameterError, match="only 5 UAVs"):
        run_tracking(scenario(config, failures=[{"uav": 6, "time_s": 20.0}]))
    with pytest.raises(ParameterError, match="listed twice"):
        run_tracking(scenario(config, failures=[{"uav": 2, "time_s": 20.0}, {"uav": 2, "time_s": 30.0}]))


def test_unknown_parameter_is_rejected(config):
    params = scenario(config)
    params["altitdue_m"] = 1.0
    with pytest.raises(ConfigError, match="altitdue_m"):
        run_tracking(params)


def test_sweep_window_outside_the_tracking_phase_is_rejected(config):
    params = scenario(config, "failure_sweep", failure_window_s=[2.0, 50.0])
    with pytest.raises(ParameterError, match="failure_window_s"):
        run_failure_sweep(params)


def test_sweep_without_its_keys_is_rejected(config):
    params = scenario(config, "failure_sweep")
    del params["seeds"]
    with pytest.raises(ConfigError, match="seeds"):
        run_failure_sweep(params)
