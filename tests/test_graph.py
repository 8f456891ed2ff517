"""The chain communication graph (Fig. 2.2b) and lambda_2."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.consensus.graph import algebraic_connectivity, chain_neighbours, laplacian
from mamp.repro.errors import ParameterError


def test_chain_neighbours_of_five_segments():
    assert chain_neighbours(5) == ((1,), (0, 2), (1, 3), (2, 4), (3,))


@given(st.integers(1, 40))
def test_laplacian_rows_sum_to_zero_and_it_is_symmetric(n):
    lap = laplacian(chain_neighbours(n))
    np.testing.assert_allclose(lap.sum(axis=1), 0.0)
    np.testing.assert_array_equal(lap, lap.T)


@given(st.integers(2, 60))
def test_lambda2_of_a_path_has_its_closed_form(n):
    assert algebraic_connectivity(n) == pytest.approx(2 * (1 - np.cos(np.pi / n)), abs=1e-12)


def test_lambda2_of_the_five_segment_robot_is_0_382():
    assert algebraic_connectivity(5) == pytest.approx(0.382, abs=5e-4)


def test_directed_graph_is_rejected():
    with pytest.raises(ValueError, match="not undirected"):
        laplacian(((1,), ()))


def test_zero_segments_is_rejected():
    with pytest.raises(ParameterError, match="n_segments"):
        chain_neighbours(0)
