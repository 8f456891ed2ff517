"""The "ASU" reference: exact distances and the discretization of Eq. (2.7)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.consensus.letters import Arc, Line, asu_letters, discretize, distance_to_letter, target_points
from mamp.repro.errors import ParameterError

LETTERS = asu_letters(np.array([0.03, 0.04]), 0.04, 0.025, 0.02, 0.01, 0.4)


def test_line_distance():
    line = Line(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    np.testing.assert_allclose(line.distance(np.array([[0.5, 2.0], [-3.0, 4.0], [2.0, 0.0]])), [2.0, 5.0, 1.0])


def test_arc_distance_inside_and_outside_its_sweep():
    quarter = Arc(np.array([0.0, 0.0]), 1.0, 0.0, np.pi / 2)  # from (1, 0) to (0, 1), ccw
    points = np.array([[2.0, 2.0], [0.5, 0.0], [0.0, -1.0]])
    np.testing.assert_allclose(quarter.distance(points), [2 * np.sqrt(2) - 1, 0.5, np.sqrt(2)])
    clockwise = Arc(np.array([0.0, 0.0]), 1.0, np.pi / 2, -np.pi / 2)  # same arc, other direction
    np.testing.assert_allclose(clockwise.distance(points), quarter.distance(points))


@given(st.floats(0.0005, 0.01))
def test_discretized_points_lie_on_the_letters_and_respect_the_spacing(spacing):
    for pieces in LETTERS.values():
        points = discretize(pieces, spacing)
        np.testing.assert_allclose(distance_to_letter(points, pieces), 0.0, atol=1e-12)
        steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
        assert steps.max() <= spacing * (1 + 1e-9)
        for piece in pieces:  # every corner is a point
            assert np.min(np.linalg.norm(points - piece.end, axis=1)) < 1e-12


def test_points_are_labelled_by_letter_with_transits_between():
    points, labels = target_points(LETTERS, 0.002)
    assert len(points) == len(labels)
    assert labels[0] == "A" and labels[-1] == "U"
    assert set(labels) == {"A", "S", "U", "transit"}
    order = [label for i, label in enumerate(labels) if i == 0 or labels[i - 1] != label]
    assert order == ["A", "transit", "S", "transit", "U"]


def test_letter_sizes_are_validated():
    with pytest.raises(ParameterError, match="letters.height"):
        asu_letters(np.zeros(2), 0.0, 0.02, 0.02, 0.01, 0.4)
    with pytest.raises(ParameterError, match="spacing"):
        discretize(LETTERS["A"], -1.0)
