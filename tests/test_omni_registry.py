"""Sec. 3.1: the mathematics behind the omni claims, checked by routes independent of the code they back."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.omni import lmi
from mamp.omni.model import mass_matrix, tracking_realization
from mamp.omni.simulation import dc_bound_ratio

EQ_3_20 = np.array([[5.01, 0, 0, 12.33, 0, 0], [0, 5.01, 0, 0, 12.33, 0], [0, 0, 35.31, 0, 0, 39.54]])


def dc_gain(sys, k_hinf: np.ndarray) -> np.ndarray:
    """T(0) of Eq. 3.15 from the realization, by solving the closed loop at s = 0."""
    a_cl = sys.a - sys.b2 @ k_hinf
    c_cl = sys.c1 - sys.d12 @ k_hinf
    return c_cl @ np.linalg.solve(-a_cl, sys.b1) + sys.d11


def dc_bound(k_hinf: np.ndarray) -> float:
    """a/2 + sqrt(1 + a^2/4), a = 1 / sigma_min(K_p): sigma_max of [[I, [K_p^-1; 0]], [0, -I]]."""
    a = 1.0 / np.linalg.svd(k_hinf[:, :3], compute_uv=False).min()
    return a / 2 + np.sqrt(1 + a * a / 4)


positive = st.floats(0.2, 50.0)


@settings(max_examples=40, deadline=None)
@given(st.tuples(positive, positive, positive), st.tuples(positive, positive, positive), st.floats(0.5, 5.0),
       st.integers(0, 1000))
def test_dc_gain_of_the_literal_channels_has_the_closed_form_norm(kp, kd, mass, seed):
    """For any stabilizing gain (diagonal plus a small coupling) sigma_max(T(0)) = a/2 + sqrt(1 + a^2/4)."""
    rng = np.random.default_rng(seed)
    k = np.hstack([np.diag(kp), np.diag(kd)]) + 0.05 * min(kp + kd) * rng.normal(size=(3, 6))
    sys = tracking_realization(mass_matrix(mass, 0.1))
    if np.linalg.eigvals(sys.a - sys.b2 @ k).real.max() >= 0:
        return
    t0 = dc_gain(sys, k)
    # at s = 0 the control cancels the disturbance and the pose error is -K_p^-1 d, whatever the mass
    np.testing.assert_allclose(t0[6:, 6:9], -np.eye(3), atol=1e-9)
    np.testing.assert_allclose(t0[:3, 6:9], -np.linalg.inv(k[:, :3]), atol=1e-9)
    assert np.linalg.svd(t0, compute_uv=False)[0] == pytest.approx(dc_bound(k), rel=1e-9)
    a_cl, b, c, d = lmi.closed_loop(sys, -k)
    assert lmi.hinf_norm_sweep(a_cl, b, c, d) >= dc_bound(k) * (1 - 1e-9)


def test_the_bound_inverts_to_the_gain_needed_for_a_level():
    """||T|| <= gamma forces sigma_min(K_p) >= gamma / (gamma^2 - 1): the ratio of the claim is 1 at equality."""
    for gamma in (1.5, 1.01, 1 + 1e-6):
        sigma = gamma / (gamma**2 - 1)
        k = np.hstack([sigma * np.eye(3), np.eye(3)])
        assert dc_bound(k) == pytest.approx(gamma, rel=1e-9)
        assert dc_bound_ratio(k, gamma) == pytest.approx(1.0, rel=1e-9)


def test_eq_3_20_cannot_be_the_literal_optimum():
    """Eq. 3.20's pose gain 5.01 alone puts its norm at >= 1.105 in the literal channels, while gamma* -> 1."""
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    a_cl, b, c, d = lmi.closed_loop(sys, -EQ_3_20)
    norm = lmi.hinf_norm_sweep(a_cl, b, c, d)
    assert dc_bound(EQ_3_20) == pytest.approx(1 / (2 * 5.01) + np.sqrt(1 + (1 / 5.01) ** 2 / 4), rel=1e-12)
    assert norm >= dc_bound(EQ_3_20) * (1 - 1e-12) and dc_bound(EQ_3_20) > 1.10
    optimum = lmi.minimum_gamma(sys)
    assert optimum.gamma < 1.001 < norm
    # the solver's near-optimal design needs (and has) pose gains of at least gamma / (gamma^2 - 1)
    needed = optimum.gamma / (optimum.gamma**2 - 1)
    assert needed > 500
    assert np.linalg.svd(-optimum.gain[:, :3], compute_uv=False).min() >= 0.99 * needed
