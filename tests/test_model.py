"""The RPR model: Eq. (2.1), (2.2), (2.4), (2.10), (2.21)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.consensus.controller import pseudo_inverse_map
from mamp.consensus.model import (
    ChainState,
    arc_from_chord,
    chain_from_lengths_and_directions,
    chord_vector,
    generalized_coordinates,
    global_chords,
    joint_positions,
    segment_map,
    skew,
    tip_position,
)
from mamp.repro.errors import ParameterError

finite = st.floats(-2.0, 2.0, allow_nan=False)
vector3 = st.tuples(finite, finite, finite).map(np.array)


def test_straight_segment_chord_is_its_length():
    np.testing.assert_allclose(chord_vector(0.02, 0.0), [0.02, 0.0, 0.0])


def test_quarter_circle_chord():
    # alpha = pi/2: chord = L (2/pi) [1, 1, 0]
    np.testing.assert_allclose(chord_vector(1.0, np.pi / 2), [2 / np.pi, 2 / np.pi, 0.0])


@given(st.floats(1e-3, 1.0), st.floats(-3.0, 3.0))
def test_arc_parameters_invert_eq_2_1(length, alpha):
    recovered_length, recovered_alpha = arc_from_chord(chord_vector(length, alpha))
    assert recovered_length == pytest.approx(length, rel=1e-9)
    assert recovered_alpha == pytest.approx(alpha, abs=1e-9)


def test_chord_of_nonpositive_length_is_rejected():
    with pytest.raises(ParameterError, match="arc_length"):
        chord_vector(0.0, 0.1)


def test_generalized_coordinates_layout_eq_2_2():
    q = generalized_coordinates(np.array([1.0, 2.0, 0.0]), 0.3)
    np.testing.assert_array_equal(q, [1.0, 2.0, 0.0, 0.0, 0.0, 0.3])


@given(vector3, vector3)
def test_skew_is_the_cross_product(v, w):
    np.testing.assert_allclose(skew(v) @ w, np.cross(v, w), atol=1e-12)


@given(vector3)
def test_closed_form_pseudo_inverse_matches_numpy(p):
    np.testing.assert_allclose(pseudo_inverse_map(p), np.linalg.pinv(segment_map(p)), atol=1e-10)


@given(vector3)
def test_g_times_its_pseudo_inverse_is_identity(p):
    """The identity G_i G_i^+ = I used between Eq. (2.15) and (2.16)."""
    np.testing.assert_allclose(segment_map(p) @ pseudo_inverse_map(p), np.eye(3), atol=1e-10)


@given(finite, finite, finite, finite)
def test_pseudo_inverse_keeps_planar_commands_planar(px, py, vx, vy):
    """For p and v in the plane, q' has no z-translation and no x/y rotation."""
    qdot = pseudo_inverse_map(np.array([px, py, 0.0])) @ np.array([vx, vy, 0.0])
    np.testing.assert_allclose(qdot[[2, 3, 4]], 0.0, atol=1e-12)


def test_tip_is_the_sum_of_global_chords_eq_2_21():
    state = chain_from_lengths_and_directions(np.array([1.0, 2.0, 0.5]), np.array([0.0, np.pi / 2, np.pi]))
    np.testing.assert_allclose(tip_position(state), [0.5, 2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(joint_positions(state)[-1], tip_position(state))


def test_global_chord_rotates_local_chord_eq_2_10():
    state = ChainState(np.array([[1.0, 0.0, 0.0]]), np.array([np.pi / 2]))
    np.testing.assert_allclose(global_chords(state), [[0.0, 1.0, 0.0]], atol=1e-12)


def test_state_shape_errors_name_the_argument():
    with pytest.raises(ParameterError, match="local_chords"):
        ChainState(np.zeros((3, 2)), np.zeros(3))
    with pytest.raises(ParameterError, match="thetas"):
        ChainState(np.zeros((3, 3)), np.zeros(2))
    with pytest.raises(ParameterError, match="lengths must be positive"):
        chain_from_lengths_and_directions(np.array([1.0, -1.0]), np.zeros(2))
