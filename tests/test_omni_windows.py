"""The end-of-transient criteria of the Sec. 3.1.3 maxima (mamp.omni.windows) and the measured-error metric."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import expm

from mamp.omni.model import noise, pose_noise_bound
from mamp.omni.simulation import error_norms, window_mask, window_maxima
from mamp.omni.windows import (
    cycle_mask,
    cycle_maxima,
    first_cycle_from,
    offset_response,
    on_trajectory_cycle,
    on_trajectory_time,
    settled_cycle,
)
from mamp.repro.errors import ParameterError

T = 2 * np.pi
t = np.arange(0.0, 50.0 + 0.0025, 0.005)


def periodic_with_decay(levels: list[float]) -> np.ndarray:
    """A signal whose maximum over cycle k is levels[k] (a bump in the middle of each cycle)."""
    k = np.minimum((t // T).astype(int), len(levels) - 1)
    phase = (t % T) / T
    return np.asarray(levels)[k] * np.exp(-((phase - 0.5) / 0.05) ** 2)


def test_cycle_maxima_are_the_per_cycle_peaks():
    levels = [3.0, 1.0, 0.7, 0.69, 0.68, 0.7, 0.71, 0.7]
    maxima = cycle_maxima(t, periodic_with_decay(levels), T)
    assert maxima.size == 7                      # 50 s holds 7 whole cycles of 2 pi s
    np.testing.assert_allclose(maxima, levels[:7], rtol=1e-4)  # peaks sampled every 5 ms


def test_the_window_is_the_first_cycle_that_no_longer_drops_by_more_than_the_fraction():
    levels = [3.0, 1.0, 0.7, 0.69, 0.68, 0.7, 0.71, 0.7]
    pose = periodic_with_decay(levels)
    # 3 -> 1 (-67 %), 1 -> 0.7 (-30 %), 0.7 -> 0.69 (-1.4 %): the window is cycle 3
    assert settled_cycle(t, [pose], T, 0.05) == 3
    # a stricter fraction (1 %): -1.4 % and -1.5 % are still transient, 0.68 -> 0.7 (a rise) is not
    assert settled_cycle(t, [pose], T, 0.01) == 5
    mask = window_mask(t, "settled", T, (pose, pose), 0.05)
    assert t[mask][0] == pytest.approx(3 * T, abs=0.005) and t[mask][-1] == pytest.approx(4 * T, abs=0.005)


def test_both_norms_must_have_settled():
    pose = periodic_with_decay([3.0, 1.0, 0.99, 0.99, 0.99, 0.99, 0.99, 0.99])
    twist = periodic_with_decay([2.0, 1.5, 1.0, 0.8, 0.79, 0.79, 0.79, 0.79])
    assert settled_cycle(t, [pose], T, 0.05) == 2
    assert settled_cycle(t, [twist], T, 0.05) == 4
    assert settled_cycle(t, [pose, twist], T, 0.05) == 4


def test_each_norm_ends_its_transient_once():
    """Steady-state movement after a norm's transient (the slow disturbance) does not restart it."""
    pose = periodic_with_decay([3.0, 1.0, 0.6, 0.62, 0.5, 0.45, 0.4, 0.4])   # past its transient at k = 3
    twist = periodic_with_decay([2.0, 1.0, 0.5, 0.3, 0.2, 0.2, 0.18, 0.18])  # past its transient at k = 5
    assert settled_cycle(t, [pose, twist], T, 0.05) == 5


def test_a_start_without_transient_settles_at_the_first_comparison():
    flat = periodic_with_decay([0.5] * 8)
    assert settled_cycle(t, [flat], T, 0.05) == 1


def test_a_run_that_keeps_decaying_has_no_window():
    decaying = periodic_with_decay([0.8 ** k for k in range(8)])     # -20 % every cycle
    with pytest.raises(ValueError, match="no whole cycle"):
        settled_cycle(t, [decaying], T, 0.05)
    with pytest.raises(ValueError, match="no whole cycle"):
        settled_cycle(t, [periodic_with_decay([0.5] * 8), decaying], T, 0.05)
    found = window_maxima(t, decaying, decaying, "settled", T, 0.05)
    assert all(np.isnan(v) for v in found.values())


@given(st.integers(1, 5), st.floats(0.01, 0.2))
def test_settled_cycle_satisfies_the_criterion_and_no_earlier_cycle_does(k0, fraction):
    levels = [4.0 * (1 - 2 * fraction) ** min(k, k0) for k in range(8)]  # drops by 2 f until cycle k0, then flat
    signal = periodic_with_decay(levels)
    k = settled_cycle(t, [signal], T, fraction)
    maxima = cycle_maxima(t, signal, T)
    assert maxima[k] >= (1 - fraction) * maxima[k - 1]
    assert all(maxima[j] < (1 - fraction) * maxima[j - 1] for j in range(1, k))
    assert k == k0 + 1


def test_cycle_mask_spans_one_period():
    mask = cycle_mask(t, 2, T)
    assert t[mask][-1] - t[mask][0] == pytest.approx(T, abs=0.0101)  # within two samples


@pytest.mark.parametrize("fraction", [0.0, 1.0, -0.1])
def test_bad_fraction_is_named(fraction):
    with pytest.raises(ParameterError, match="settle fraction"):
        settled_cycle(t, [np.ones_like(t)], T, fraction)


# ---------------------------------------------------------------- the on-trajectory window (issue 26)


def decaying_oscillation(amplitude: float, sigma: float, omega: float) -> np.ndarray:
    """``|A e^{-sigma t} cos(omega t)|``: an approach that dips to zero every half period before it is over."""
    return np.abs(amplitude * np.exp(-sigma * t) * np.cos(omega * t))


@settings(max_examples=60, deadline=None)
@given(st.floats(0.5, 5.0), st.floats(0.1, 1.0), st.floats(0.3, 3.0), st.floats(0.05, 0.4))
def test_the_on_trajectory_cycle_starts_after_the_approach_is_below_the_threshold_for_good(amplitude, sigma, omega,
                                                                                           threshold):
    distance = decaying_oscillation(amplitude, sigma, omega)
    t_on = on_trajectory_time(t, distance, threshold)
    below = distance <= threshold
    first_entry = t[np.argmax(below)]
    assert t_on >= first_entry                                   # after the error first enters the threshold
    assert np.all(below[t >= t_on])                              # and stays there
    if t_on > 0:
        assert distance[np.searchsorted(t, t_on) - 1] > threshold  # t_on is the earliest such time
    try:
        k = first_cycle_from(t, t_on, T)
    except ValueError:
        assert (np.ceil(t_on / T - 1e-9) + 1) * T > t[-1]        # no whole cycle of [0, 50 s] starts after t_on
        return
    assert k * T >= t_on - 1e-9 and (k == 0 or (k - 1) * T < t_on)  # the first whole cycle from t_on on
    mask = cycle_mask(t, k, T)
    assert np.all(distance[mask] <= threshold)


def test_the_on_trajectory_time_of_a_known_envelope():
    """|3 e^{-t/8}| <= 0.18 from t = 8 ln(3 / 0.18) = 22.5 s on: window cycle 4 (from 8 pi = 25.1 s)."""
    distance = 3.0 * np.exp(-t / 8.0)
    t_on = on_trajectory_time(t, distance, 0.18)
    assert t_on == pytest.approx(8.0 * np.log(3.0 / 0.18), abs=0.006)
    assert first_cycle_from(t, t_on, T) == 4
    assert on_trajectory_time(t, np.full_like(t, 0.1), 0.18) == 0.0   # on the trajectory from the start
    assert first_cycle_from(t, 0.0, T) == 0


def test_the_approach_is_the_matrix_exponential_of_the_closed_loop():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(6, 6)) - 4.0 * np.eye(6)
    x0 = rng.normal(size=6)
    response = offset_response(a, x0, t)
    for k in (0, 1, 200, 4000, t.size - 1):
        np.testing.assert_allclose(response[k], expm(a * t[k]) @ x0, rtol=1e-9, atol=1e-12)


def test_the_on_trajectory_cycle_of_the_classical_loop_from_the_origin():
    """Classical loop of Sec. 3.1.3 (M = I): the approach from 3.6 m decays with exp(-t/8) (poles -0.125 +- 0.70j),
    so it is under 0.18 m for good between 8 ln(3.6 / 0.18) - 2 pi and 8 ln(1.2 x 3.6 / 0.18) s."""
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    bp = np.vstack([np.zeros((3, 3)), np.eye(3)])
    a_cl = a - bp @ np.hstack([0.5 * np.eye(3), 0.25 * np.eye(3)])
    offset = -np.array([3.0, 2.0, 0.0, 0.0, 1.0, 0.0])          # at rest at the origin, circle start of Eq. 3.17
    approach = np.linalg.norm(offset_response(a_cl, offset, t)[:, :3], axis=1)
    t_on = on_trajectory_time(t, approach, pose_noise_bound())
    assert 8 * np.log(3.6 / 0.18) - 2 * np.pi < t_on < 8 * np.log(1.2 * 3.6 / 0.18)
    assert on_trajectory_cycle(t, a_cl, offset, pose_noise_bound(), T) == first_cycle_from(t, t_on, T)


def test_the_pose_noise_bound_is_the_amplitude_bound_of_eq_3_19():
    assert pose_noise_bound() == pytest.approx(np.hypot(0.15, 0.1), rel=1e-15)
    n = noise(t)
    assert np.linalg.norm(n[:, :3], axis=1).max() <= pose_noise_bound()
    np.testing.assert_allclose(n, np.stack([0.15 * np.sin(2 * t), 0.1 * np.sin(3 * t), 0 * t, 0.25 * np.sin(4 * t),
                                            0.25 * np.sin(2 * t), 0 * t], -1), atol=0)


def test_on_trajectory_bad_input_is_named():
    with pytest.raises(ParameterError, match="threshold"):
        on_trajectory_time(t, np.zeros_like(t), 0.0)
    with pytest.raises(ParameterError, match="same shape"):
        on_trajectory_time(t, np.zeros(3), 0.1)
    with pytest.raises(ParameterError, match="finite"):
        on_trajectory_time(t, np.full_like(t, np.nan), 0.1)
    with pytest.raises(ValueError, match="never on the trajectory"):
        on_trajectory_time(t, np.ones_like(t), 0.1)
    with pytest.raises(ValueError, match="no whole cycle"):
        first_cycle_from(t, 45.0, T)
    with pytest.raises(ParameterError, match="period"):
        first_cycle_from(t, 1.0, 0.0)
    with pytest.raises(ParameterError, match="starting at 0"):
        offset_response(-np.eye(6), np.ones(6), t + 1.0)
    with pytest.raises(ParameterError, match="uniformly"):
        offset_response(-np.eye(6), np.ones(6), np.array([0.0, 1.0, 3.0]))
    with pytest.raises(ParameterError, match="square"):
        offset_response(-np.eye(6), np.ones(5), t)
    with pytest.raises(ParameterError, match="approach"):
        window_mask(t, "on_trajectory", T, (t, t), 0.05)
    with pytest.raises(ParameterError, match="approach"):
        window_maxima(t, t, t, "on_trajectory", T, 0.05)


def test_an_unstable_approach_has_no_window():
    found = window_maxima(t, t, t, "on_trajectory", T, 0.05, (0.1 * np.eye(6), np.ones(6)))
    assert all(np.isnan(v) for v in found.values())


# ---------------------------------------------------------------- the measured-error metric (Eq. 3.10-3.11)
states = st.integers(0, 10_000)


@settings(max_examples=40, deadline=None)
@given(states)
def test_measured_errors_equal_the_true_ones_without_noise(seed):
    rng = np.random.default_rng(seed)
    run = {"x": rng.normal(size=(50, 6)), "x_ref": rng.normal(size=(50, 6)), "noise": np.zeros((50, 6))}
    for true, measured in zip(error_norms(run, "true"), error_norms(run, "measured")):
        np.testing.assert_array_equal(true, measured)


@settings(max_examples=40, deadline=None)
@given(states)
def test_measured_errors_differ_from_the_true_ones_by_at_most_the_noise(seed):
    """||X + n - X_r|| and ||X - X_r|| differ by at most ||n|| (pose and twist parts apart), and by exactly it when
    the state is on the reference."""
    rng = np.random.default_rng(seed)
    run = {"x": rng.normal(size=(50, 6)), "x_ref": rng.normal(size=(50, 6)), "noise": rng.normal(size=(50, 6))}
    (pose_t, twist_t), (pose_m, twist_m) = error_norms(run, "true"), error_norms(run, "measured")
    assert np.all(np.abs(pose_m - pose_t) <= np.linalg.norm(run["noise"][:, :3], axis=1) + 1e-12)
    assert np.all(np.abs(twist_m - twist_t) <= np.linalg.norm(run["noise"][:, 3:], axis=1) + 1e-12)
    on_reference = dict(run, x=run["x_ref"])
    np.testing.assert_allclose(error_norms(on_reference, "measured")[0], np.linalg.norm(run["noise"][:, :3], axis=1))


def test_unknown_error_signal_is_named():
    run = {"x": np.zeros((2, 6)), "x_ref": np.zeros((2, 6)), "noise": np.zeros((2, 6))}
    with pytest.raises(ParameterError, match="error signal"):
        error_norms(run, "noisy")
