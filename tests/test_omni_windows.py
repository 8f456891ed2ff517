"""The end-of-transient criterion of the Sec. 3.1.3 maxima (mamp.omni.windows)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.omni.simulation import window_mask, window_maxima
from mamp.omni.windows import cycle_mask, cycle_maxima, settled_cycle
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
