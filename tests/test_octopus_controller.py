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
