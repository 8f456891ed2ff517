"""The decentralized regulator, Eq. (2.3)-(2.6), and the closed loop of Lemma 2.1.2."""

import inspect

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.consensus.controller import (
    robot_rates,
    robot_rates_fast,
    segment_rate,
    state_derivative,
    tracking_target_index,
)
from mamp.consensus.graph import chain_neighbours, laplacian
from mamp.consensus.model import ChainState, global_chords, rotation_z, segment_map, tip_position
from mamp.repro.errors import ParameterError


def random_state(seed: int, n: int) -> ChainState:
    rng = np.random.default_rng(seed)
    chords = np.column_stack([rng.uniform(0.2, 1.5, n), rng.uniform(-0.5, 0.5, n), np.zeros(n)])
    return ChainState(chords, rng.uniform(-np.pi, np.pi, n))


states = st.builds(random_state, st.integers(0, 10_000), st.integers(2, 9))
gains = st.floats(0.01, 5.0)
targets = st.tuples(st.floats(-3, 3), st.floats(-3, 3)).map(lambda p: np.array([p[0], p[1], 0.0]))


def test_segment_law_sees_only_local_data():
    """Remark 2.1.1 made structural: the per-segment law has no access to the whole robot."""
    assert list(inspect.signature(segment_rate).parameters) == ["local_chord", "messages", "gain", "leader"]


@given(states, targets, gains, st.data())
def test_follower_rates_ignore_non_neighbours(state, target, gain, data):
    n = state.n_segments
    neighbours = chain_neighbours(n)
    rates = robot_rates(state, neighbours, target, gain)
    far = data.draw(st.integers(0, n - 1))
    chords = state.local_chords.copy()
    thetas = state.thetas.copy()
    chords[far, :2] += 0.3
    thetas[far] += 0.7
    perturbed = robot_rates(ChainState(chords, thetas), neighbours, target, gain)
    for i in range(n - 1):  # followers; the leader also reads the global tip error
        if far != i and far not in neighbours[i]:
            np.testing.assert_array_equal(perturbed[i], rates[i])


@given(states, targets, gains)
def test_vectorized_rates_equal_the_per_segment_law(state, target, gain):
    lap = laplacian(chain_neighbours(state.n_segments))
    np.testing.assert_allclose(
        robot_rates_fast(state, lap, target, gain), robot_rates(state, chain_neighbours(state.n_segments), target, gain),
        atol=1e-12,
    )


@given(states, targets, gains)
def test_global_chords_follow_the_consensus_protocol_eq_2_16(state, target, gain):
    """Gp_i' = GR_i G_i q_i' (Eq. 2.14) equals -sum_j (Gp_i - Gp_j) + GR_i B_i E (Eq. 2.16)."""
    n = state.n_segments
    rates = robot_rates(state, chain_neighbours(n), target, gain)
    chords = global_chords(state)
    error = tip_position(state) - target
    lap = laplacian(chain_neighbours(n))
    expected = -lap @ chords
    expected[-1] += -gain * error
    for i in range(n):
        got = rotation_z(state.thetas[i]) @ segment_map(state.local_chords[i]) @ rates[i]
        np.testing.assert_allclose(got, expected[i], atol=1e-10)


@given(states, targets, gains)
def test_tip_velocity_is_minus_k_e_eq_2_23(state, target, gain):
    rates = robot_rates(state, chain_neighbours(state.n_segments), target, gain)
    tip_velocity = sum(
        rotation_z(state.thetas[i]) @ segment_map(state.local_chords[i]) @ rates[i] for i in range(state.n_segments)
    )
    np.testing.assert_allclose(tip_velocity, -gain * (tip_position(state) - target), atol=1e-10)


def test_followers_in_consensus_do_not_move():
    chords = np.tile([0.5, 0.1, 0.0], (4, 1))
    state = ChainState(chords, np.zeros(4))
    rates = robot_rates(state, chain_neighbours(4), np.array([5.0, 0.0, 0.0]), 1.0)
    np.testing.assert_allclose(rates[:-1], 0.0, atol=1e-14)
    assert np.linalg.norm(rates[-1]) > 0


def test_planar_rates_have_no_out_of_plane_motion():
    state = random_state(3, 6)
    rates = robot_rates(state, chain_neighbours(6), np.array([1.0, 2.0, 0.0]), 0.5)
    np.testing.assert_allclose(rates[:, [2, 3, 4]], 0.0, atol=1e-12)
    chord_rates, frame_rates = state_derivative(rates)
    assert chord_rates.shape == (6, 3) and frame_rates.shape == (6,)


@pytest.mark.parametrize("gain", [0.0, -0.1, float("nan")])
def test_nonpositive_gain_is_rejected_by_name(gain):
    state = random_state(0, 3)
    with pytest.raises(ParameterError, match="gain K"):
        segment_rate(state.local_chords[0], [], gain)


def test_switching_rule_eq_2_8():
    targets = np.array([[0.0, 0.0], [1.0, 0.0]])
    assert tracking_target_index(np.array([0.5, 0.0]), targets, 0, 0.01) == 0
    assert tracking_target_index(np.array([0.005, 0.0]), targets, 0, 0.01) == 1
    assert tracking_target_index(np.array([1.0, 0.0]), targets, 1, 0.01) == 1
    with pytest.raises(ParameterError, match="gamma"):
        tracking_target_index(np.zeros(2), targets, 0, 0.0)


@given(states, targets, gains)
def test_benchmark_baseline_computes_the_same_law(state, target, gain):
    from mamp.consensus.benchmark import naive_rates

    neighbours = chain_neighbours(state.n_segments)
    np.testing.assert_allclose(naive_rates(state, neighbours, target, gain), robot_rates(state, neighbours, target, gain),
                               atol=1e-10)
