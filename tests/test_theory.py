"""Closed forms of Sec. 2.1.3 against each other and against an ODE solver."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from mamp.consensus import theory
from mamp.consensus.graph import chain_neighbours, laplacian
from mamp.repro.errors import ParameterError


def linear_consensus(chords0, target, lap, gain, t):
    """Eq. (2.19) integrated directly, as an independent check of Eq. (2.28)."""
    n = chords0.shape[0]

    def rhs(_t, y):
        p = y.reshape(n, 3)
        dp = -lap @ p
        dp[-1] -= gain * (p.sum(axis=0) - target)
        return dp.ravel()

    sol = solve_ivp(rhs, (0, t[-1]), chords0.ravel(), t_eval=t, rtol=1e-11, atol=1e-13, method="DOP853")
    return sol.y.T.reshape(len(t), n, 3)


@given(st.integers(2, 7), st.floats(0.05, 3.0), st.integers(0, 1000))
def test_spectral_solution_matches_eq_2_19(n, gain, seed):
    rng = np.random.default_rng(seed)
    chords0 = np.column_stack([rng.normal(size=(n, 2)), np.zeros(n)])
    target = np.array([1.0, -0.5, 0.0])
    lap = laplacian(chain_neighbours(n))
    t = np.linspace(0, 8, 9)
    np.testing.assert_allclose(theory.consensus_solution(chords0, target, lap, gain, t),
                               linear_consensus(chords0, target, lap, gain, t), atol=1e-8)


def test_spectral_solution_at_a_gain_equal_to_an_eigenvalue():
    lap = laplacian(chain_neighbours(3))
    gain = float(np.sort(np.linalg.eigvalsh(lap))[1])  # K = lambda_2 exactly: the t exp(-K t) branch
    chords0 = np.array([[1.0, 0.2, 0], [0.8, 0.5, 0], [0.1, 1.0, 0]])
    t = np.linspace(0, 5, 6)
    target = np.array([2.0, 0.0, 0.0])
    np.testing.assert_allclose(theory.consensus_solution(chords0, target, lap, gain, t),
                               linear_consensus(chords0, target, lap, gain, t), atol=1e-8)


def test_limit_is_target_over_n_eq_2_33():
    lap = laplacian(chain_neighbours(4))
    chords0 = np.array([[1.0, 0, 0], [0, 1, 0], [-1, 0, 0], [0.5, 0.5, 0]])
    target = np.array([2.0, 1.0, 0.0])
    final = theory.consensus_solution(chords0, target, lap, 0.7, np.array([200.0]))[0]
    np.testing.assert_allclose(final, np.tile(theory.consensus_limit(target, 4), (4, 1)), atol=1e-12)


def test_dwell_time_eq_2_37():
    assert theory.dwell_time(0.01, 1.0, 0.5) == pytest.approx(np.log(100) / 0.5)
    assert theory.dwell_time(1.0, 1.0, 2.0) == 0.0
    with pytest.raises(ParameterError, match="gamma"):
        theory.dwell_time(2.0, 1.0, 1.0)
    with pytest.raises(ParameterError, match="gain K"):
        theory.dwell_time(0.1, 1.0, 0.0)


@given(st.floats(0.01, 10.0))
def test_fitted_rate_of_an_exponential_is_its_rate(rate):
    t = np.linspace(0, 20 / rate, 400)
    fitted, used = theory.fitted_decay_rate(t, 3.0 * np.exp(-rate * t), (1e-8, 1e-2))
    assert used >= 10
    assert fitted == pytest.approx(rate, rel=1e-9)


def test_fit_with_too_few_samples_is_nan():
    t = np.linspace(0, 1, 50)
    fitted, used = theory.fitted_decay_rate(t, np.exp(-t), (1e-8, 1e-6))
    assert np.isnan(fitted) and used == 0


def test_asymptotic_dispersion_rate_is_min_of_k_and_lambda2():
    assert theory.asymptotic_dispersion_rate(0.1, 0.38) == 0.1
    assert theory.asymptotic_dispersion_rate(2.0, 0.38) == 0.38
