"""Sec. 2.2.2 controller: the O(N) least-norm step against the dense pinv baseline (Eq. 2.50, 2.54)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.octopus.controller import _solve_error, joint_rates, joint_rates_dense, robot_jacobian_dense
from mamp.octopus.model import SingularJacobianError, frames_from_base, initial_arm, isovolumetric_radius, rotation_exp
from mamp.repro.errors import ParameterError


def arm(n: int, seed: int, bend: float = 0.3, reading: str = "per_segment"):
    rng = np.random.default_rng(seed)
    lengths, _, alpha, volumes = initial_arm(n, 0.25, 5.0, 0.095, reading)
    w = rng.normal(size=(n, 3)) * bend
    R = rotation_exp(w)
    p = lengths[:, None] * (rotation_exp(w / 2) @ np.array([0.0, 0.0, 1.0]))
    radii = isovolumetric_radius(volumes, np.linalg.norm(p, axis=1), alpha)
    target = frames_from_base(p, R)[-1][:3, 3] + rng.normal(size=3)
    return p, R, radii, alpha, target


@settings(max_examples=30, deadline=None)
@given(n=st.integers(1, 25), seed=st.integers(0, 10_000), reading=st.sampled_from(["per_segment", "arm_taper"]))
def test_fast_step_equals_dense_pinv(n, seed, reading):
    p, R, radii, alpha, target = arm(n, seed, reading=reading)
    fast = joint_rates(p, R, radii, alpha, target, 20.0).rates
    dense = joint_rates_dense(p, R, radii, alpha, target, 20.0)
    np.testing.assert_allclose(fast, dense, atol=1e-10 * np.abs(dense).max())


@pytest.mark.parametrize("n", [1, 3, 20])
def test_closed_loop_is_minus_k_e(n):
    """Eq. (2.55)-(2.56): J_v Q_dot = -K E when J_v has full row rank; Q_dot lies in J_v's row space."""
    p, R, radii, alpha, target = arm(n, 7)
    step = joint_rates(p, R, radii, alpha, target, 20.0)
    J = robot_jacobian_dense(p, R, radii, alpha, frames_from_base(p, R))
    q = step.rates.ravel()
    np.testing.assert_allclose(J[:3] @ q, -20.0 * step.error, atol=1e-10)
    residual = q - J[:3].T @ np.linalg.lstsq(J[:3].T, q, rcond=None)[0]
    assert np.linalg.norm(residual) < 1e-10 * np.linalg.norm(q)  # least norm: no null-space component


def test_twists_move_the_tip_at_minus_k_e():
    """The segment twists xi_i = J_i Q_dot_i, applied to the poses, move the tip by -K E dt."""
    p, R, radii, alpha, target = arm(6, 3)
    step = joint_rates(p, R, radii, alpha, target, 20.0)
    h = 1e-6 / np.abs(step.twists).max()

    def tip(sign: float) -> np.ndarray:
        xi = sign * h * step.twists
        return frames_from_base(p + xi[:, :3], rotation_exp(xi[:, 3:]) @ R)[-1][:3, 3]

    velocity = (tip(1.0) - tip(-1.0)) / (2 * h)  # central difference
    np.testing.assert_allclose(velocity, -20.0 * step.error, rtol=1e-6, atol=1e-8)


def test_rank_deficient_jv_is_reported():
    with pytest.raises(SingularJacobianError, match="full row rank"):
        _solve_error(np.diag([1.0, 1.0, 0.0]), np.ones(3))


def test_singular_segment_is_reported_by_the_controller():
    p, R, radii, alpha, target = arm(3, 1)
    p[1] = [0.05, 0.0, 0.0]  # segment 2 flat on its base: every leg in the base plane
    R[1] = np.eye(3)
    with pytest.raises(SingularJacobianError, match="segment 2"):
        joint_rates(p, R, radii, alpha, target, 20.0)


@pytest.mark.parametrize("gain", [0.0, -1.0])
def test_non_positive_gain_is_rejected(gain):
    p, R, radii, alpha, target = arm(2, 0)
    with pytest.raises(ParameterError, match="gain"):
        joint_rates(p, R, radii, alpha, target, gain)


# --- the weighted least-norm resolution (issue 26; errata: a documented alternative to Eq. 2.54) ---

from mamp.octopus.controller import REDUNDANCY, limit_weights, require_redundancy  # noqa: E402


@settings(max_examples=30, deadline=None)
@given(n=st.integers(1, 20), seed=st.integers(0, 10_000), reading=st.sampled_from(["per_segment", "arm_taper"]))
def test_unit_weights_are_eq_2_54(n, seed, reading):
    """With every w_i = 1 the weighted least norm is Eq. (2.54), in the O(N) step and in the dense baseline."""
    p, R, radii, alpha, target = arm(n, seed, reading=reading)
    plain = joint_rates(p, R, radii, alpha, target, 20.0).rates
    ones = joint_rates(p, R, radii, alpha, target, 20.0, weights=np.ones(n)).rates
    np.testing.assert_allclose(ones, plain, rtol=0, atol=1e-12 * np.abs(plain).max())
    dense = joint_rates_dense(p, R, radii, alpha, target, 20.0, weights=np.ones(n))
    np.testing.assert_allclose(dense, plain, atol=1e-10 * np.abs(plain).max())


@settings(max_examples=40, deadline=None)
@given(n=st.integers(1, 20), seed=st.integers(0, 10_000),
       log_w=st.lists(st.floats(0.0, 12.0), min_size=20, max_size=20))
def test_weighted_rates_satisfy_the_tip_velocity_equation_exactly(n, seed, log_w):
    """J_v Q_dot = -K E (Eq. 2.55) for any weights when J_v has full row rank: the tip moves as under Eq. (2.54)
    (so Eq. 2.56 and the chord path of Eq. 2.60 hold), checked against the dense Jacobian of Eq. (2.50); and the
    O(N) step equals the dense scaled-pinv route, W^{-1/2} pinv(J_v W^{-1/2})."""
    p, R, radii, alpha, target = arm(n, seed)
    w = np.exp(np.asarray(log_w[:n]))                     # weights from 1 to e^12
    step = joint_rates(p, R, radii, alpha, target, 20.0, weights=w)
    J = robot_jacobian_dense(p, R, radii, alpha, frames_from_base(p, R))
    np.testing.assert_allclose(J[:3] @ step.rates.ravel(), -20.0 * step.error, atol=1e-9 * np.linalg.norm(step.error))
    dense = joint_rates_dense(p, R, radii, alpha, target, 20.0, weights=w)
    np.testing.assert_allclose(step.rates, dense, atol=1e-8 * np.abs(dense).max())


@settings(max_examples=30, deadline=None)
@given(n=st.integers(2, 20), seed=st.integers(0, 10_000), heavy=st.integers(0, 19), log_w=st.floats(0.5, 8.0))
def test_weighted_rates_minimise_the_weighted_norm_and_spare_the_heavy_segment(n, seed, heavy, log_w):
    """Among all rates with J_v Q_dot = -K E, the weighted ones have the least sum_i w_i ||Q_dot_i||^2 (any null-space
    step raises it), and raising one segment's weight lowers that segment's share of the motion."""
    p, R, radii, alpha, target = arm(n, seed)
    heavy %= n
    w = np.ones(n)
    w[heavy] = np.exp(log_w)
    rates = joint_rates(p, R, radii, alpha, target, 20.0, weights=w).rates
    plain = joint_rates(p, R, radii, alpha, target, 20.0).rates
    J = robot_jacobian_dense(p, R, radii, alpha, frames_from_base(p, R))[:3]
    null = np.linalg.svd(J)[2][3:]                          # rows spanning the null space of J_v
    cost = lambda q: float(np.sum(np.repeat(w, 6) * q.ravel() ** 2))  # noqa: E731
    rng = np.random.default_rng(seed)
    for _ in range(5):
        other = rates.ravel() + 1e-3 * np.abs(rates).max() * (rng.normal(size=null.shape[0]) @ null)
        assert cost(other) > cost(rates)
    assert np.linalg.norm(rates[heavy]) <= np.linalg.norm(plain[heavy]) * (1 + 1e-9)


@settings(max_examples=50, deadline=None)
@given(h0=st.floats(1e-3, 10.0), fractions=st.lists(st.floats(1e-3, 3.0), min_size=2, max_size=2),
       exponent=st.floats(0.5, 8.0))
def test_limit_weights_grow_as_the_height_falls(h0, fractions, exponent):
    """w = max(1, (h0 / h)^p): 1 at or above the initial height, (h0 / h)^p below it, larger for a lower segment."""
    lo, hi = sorted(fractions)
    w = limit_weights(np.array([lo * h0, hi * h0]), np.array([h0, h0]), exponent)
    assert w[0] >= w[1] >= 1.0
    assert w[0] == pytest.approx(max(1.0, lo ** -exponent), rel=1e-9)
    if lo < hi < 1.0:
        assert w[0] > w[1] > 1.0
    if lo >= 1.0:
        assert w[0] == w[1] == 1.0


def test_limit_weights_of_the_audit_are_the_fourth_power():
    np.testing.assert_allclose(limit_weights(np.array([0.5, 1.0, 2.0, 0.1]), np.ones(4)), [16.0, 1.0, 1.0, 1e4])


@pytest.mark.parametrize("heights, initial, exponent, error, match", [
    (np.array([1.0, 0.0]), np.ones(2), 4.0, SingularJacobianError, "segment 2 has height"),
    (np.array([1.0, -0.2]), np.ones(2), 4.0, SingularJacobianError, "folded onto its base"),
    (np.array([1.0, 1.0]), np.array([1.0, 0.0]), 4.0, ParameterError, "initial_heights must be positive"),
    (np.array([1.0, np.nan]), np.ones(2), 4.0, ParameterError, "finite"),
    (np.ones(3), np.ones(2), 4.0, ParameterError, r"two \(N,\) arrays"),
    (np.ones(2), np.ones(2), 0.0, ParameterError, "exponent"),
])
def test_limit_weights_reject_bad_input(heights, initial, exponent, error, match):
    with pytest.raises(error, match=match):
        limit_weights(heights, initial, exponent)


@pytest.mark.parametrize("weights, match", [
    (np.ones(2), r"shape \(3,\)"), (np.array([1.0, 0.0, 1.0]), "positive"), (np.array([1.0, np.inf, 1.0]), "finite"),
])
def test_bad_weights_are_rejected_by_both_routes(weights, match):
    p, R, radii, alpha, target = arm(3, 2)
    for route in (joint_rates, joint_rates_dense):
        with pytest.raises(ParameterError, match=match):
            route(p, R, radii, alpha, target, 20.0, weights=weights)


def test_unknown_redundancy_is_rejected():
    assert require_redundancy("least_norm") == "least_norm" and "weighted_least_norm" in REDUNDANCY
    with pytest.raises(ParameterError, match="redundancy"):
        require_redundancy("damped")
