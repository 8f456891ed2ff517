"""Sec. 3.6 model: identities of Eq. (3.115)-(3.123) and the ground target."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from mamp.uav.model import (GroundTarget, control, distance_lower_bound, lyapunov, lyapunov_rate, potential,
                            potential_gradient_sum)
from mamp.uav.settings import Gains, TargetProfile

coords = st.floats(-3.0, 3.0, allow_nan=False)
gain = st.floats(0.05, 5.0)


def separated(points: np.ndarray, minimum: float = 0.2) -> bool:
    d = np.linalg.norm(points[:, None] - points[None], axis=-1)
    return bool(np.all(d[~np.eye(len(points), dtype=bool)] > minimum))


def positions(n: int):
    return arrays(float, (n, 3), elements=coords).filter(separated)


def total_potential(p: np.ndarray, a: float) -> float:
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)
    iu = np.triu_indices(len(p), 1)
    return float(np.sum(potential(d[iu], a)))


@settings(max_examples=40, deadline=None)
@given(positions(4), st.floats(0.1, 3.0))
def test_h_is_the_gradient_of_the_potential(p, a):
    """Eq. (3.118): h_i = grad_{x_i} sum_j V_ij, checked by central differences."""
    h = potential_gradient_sum(p, a)
    step = 1e-6
    numeric = np.zeros_like(p)
    for i in range(p.shape[0]):
        for k in range(3):
            dp = np.zeros_like(p)
            dp[i, k] = step
            numeric[i, k] = (total_potential(p + dp, a) - total_potential(p - dp, a)) / (2 * step)
    assert np.allclose(h, numeric, atol=1e-5)


@settings(max_examples=40, deadline=None)
@given(positions(5), st.floats(0.1, 3.0))
def test_potential_forces_cancel_in_the_sum(p, a):
    """Eq. (3.128): sum_i h_i = 0 (mutual forces cancel)."""
    assert np.allclose(potential_gradient_sum(p, a).sum(axis=0), 0.0, atol=1e-10)


def test_potential_repels_below_sqrt_a_and_attracts_above():
    for r, sign in ((0.5, -1.0), (2.0, 1.0)):
        p = np.array([[0.0, 0.0, 1.0], [r, 0.0, 1.0]])
        h = potential_gradient_sum(p, a=1.0)
        # -h is the force on UAV 1 (at the origin): towards UAV 2 above sqrt(a), away below
        assert np.sign(-h[0, 0]) == sign
    p = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    assert np.allclose(potential_gradient_sum(p, a=1.0), 0.0)


@settings(max_examples=30, deadline=None)
@given(positions(3), arrays(float, (3, 3), elements=coords), arrays(float, (3,), elements=coords),
       gain, gain, gain, st.floats(0.01, 2.0), st.floats(0.1, 2.0))
def test_script_law_is_eq_3116_with_mapped_gains(p, e_dot, acc, k1, k2, k3, m, a):
    """The script's m a_t - k1 e - k2 e' - k3 grad V equals Eq. (3.116) with lam = k2/k1, K2 = k3."""
    e = p - np.array([0.3, -0.2, 1.0])
    script = m * acc[None] - k1 * e - k2 * e_dot - k3 * potential_gradient_sum(p, a)
    law = control(e, e_dot, p, acc, Gains.from_script(m=m, k1=k1, k2=k2, k3=k3, a=a))
    assert np.allclose(law, script, atol=1e-10)


@settings(max_examples=40, deadline=None)
@given(positions(4), arrays(float, (4, 3), elements=coords), arrays(float, (3,), elements=coords),
       gain, gain, gain, st.floats(0.02, 3.0), st.floats(0.1, 2.0))
def test_lyapunov_derivative_is_eq_3123(p, v, acc_t, k1, lam, k2, m, a):
    """dH/dt along the closed loop of Eq. (3.119) equals -sum e' Lambda K1 e' (Eq. 3.123), any m.

    The error state (e, e') evolves by Eq. (3.121) whatever the target does; H is
    differentiated along that flow by central differences in time.
    """
    gains = Gains(m=m, k1=k1, lam=lam, k2=k2, a=a)
    x_t = np.array([0.5, 0.1, 1.0])
    v_t = np.array([0.2, 0.0, 0.0])
    e, e_dot = p - x_t, v - v_t
    u = control(e, e_dot, p, acc_t, gains)
    e_ddot = u / m - acc_t[None]
    dt = 1e-6

    def h_at(s: float) -> float:
        es = e + s * e_dot + 0.5 * s * s * e_ddot
        return lyapunov(es, e_dot + s * e_ddot, es + x_t, gains)

    numeric = (h_at(dt) - h_at(-dt)) / (2 * dt)
    assert numeric == pytest.approx(lyapunov_rate(e_dot, gains), rel=1e-4, abs=1e-5)


@settings(max_examples=30, deadline=None)
@given(positions(3), st.floats(0.2, 3.0), st.floats(0.1, 3.0))
def test_distance_bound_is_implied_by_h(p, k2, a):
    """r_ij >= the bound computed from H whenever H is evaluated at that state (Eq. 3.122)."""
    gains = Gains(m=1.0, k1=1.0, lam=1.0, k2=k2, a=a)
    h = lyapunov(p - p.mean(axis=0), np.zeros_like(p), p, gains)
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)
    assert d[~np.eye(3, dtype=bool)].min() >= distance_lower_bound(h, 3, gains) - 1e-12


PROFILE = TargetProfile(start=(0.5, -1.0, 30.0), speed_mps=0.2, segments=((5.0, 0.0), (10.0, 40.0), (3.0, -10.0)))


def test_target_kinematics_are_consistent():
    """Velocity and acceleration are the time derivatives of the unicycle's position."""
    target = GroundTarget(PROFILE)
    dt = 1e-5
    for t in (1.0, 7.3, 12.0, 16.5, 30.0):
        p, v, a, _ = target.kinematics(t)
        p1, v1, _, _ = target.kinematics(t + dt)
        p0, v0, _, _ = target.kinematics(t - dt)
        assert np.allclose((p1 - p0) / (2 * dt), v, atol=1e-8)
        assert np.allclose((v1 - v0) / (2 * dt), a, atol=1e-6)
        assert np.linalg.norm(v) == pytest.approx(0.2)


def test_target_drives_a_circle_of_radius_v_over_omega_and_is_continuous():
    target = GroundTarget(PROFILE)
    omega = np.deg2rad(40.0)
    ts = np.linspace(5.0, 15.0, 200)
    pts = np.array([target.kinematics(t)[0][:2] for t in ts])
    p5, v5, _, _ = target.kinematics(5.0)
    centre = p5[:2] + (0.2 / omega) * np.array([-v5[1], v5[0]]) / 0.2
    assert np.allclose(np.linalg.norm(pts - centre, axis=1), 0.2 / omega, atol=1e-12)
    for t in target.breakpoints(30.0):
        before = target.kinematics(t - 1e-9)
        after = target.kinematics(t)
        assert np.allclose(before[0], after[0], atol=1e-9) and np.allclose(before[1], after[1], atol=1e-9)
