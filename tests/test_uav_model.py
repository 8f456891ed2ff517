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


# --- The level formation in R^3: Eq. (3.119) linearized at the planar equilibria of Eq. (3.127) -------------------
# A route independent of the scenario runs: the law alone (model.control), a target at rest, central differences.

GOAL = np.array([0.3, -0.2, 1.0])  # the target raised to the flight altitude (a target at rest: x_t' = x_t'' = 0)
JACOBIAN_STEP = 1e-6               # central differences: truncation ~1e-13, rounding <~1e-10 in the entries


def gains_of(scenario: str) -> Gains:
    from mamp.repro.config import load_config, scenario_params
    from mamp.uav.settings import gains_from

    params = scenario_params(load_config(), "uav", scenario)
    return gains_from(params["law"], params["gains"])


def closed_loop(state: np.ndarray, gains: Gains) -> np.ndarray:
    """Eq. (3.119) as a first-order system ``(x, x')' = (x', u / m)`` for the target at rest (Eq. 3.116, x_t'' = 0)."""
    n = state.size // 6
    x, v = state[:3 * n].reshape(n, 3), state[3 * n:].reshape(n, 3)
    return np.concatenate([v.ravel(), (control(x - GOAL, v, x, np.zeros(3), gains) / gains.m).ravel()])


def planar_equilibrium(n: int, gains: Gains) -> np.ndarray:
    """Eq. (3.127) in the plane z = GOAL_z: ``K1 e_i + K2 h_i = 0``, solved by Levenberg-Marquardt from a
    slightly irregular n-gon (the solution is unique up to a rotation about the vertical)."""
    from scipy.optimize import root

    angles = 2 * np.pi * np.arange(n) / n + 0.05 * np.sin(1.7 * np.arange(n))
    start = 0.7 * np.column_stack([np.cos(angles), np.sin(angles)])

    def lift(q: np.ndarray) -> np.ndarray:
        return np.column_stack([q.reshape(n, 2) + GOAL[:2], np.full(n, GOAL[2])])

    def residual(q: np.ndarray) -> np.ndarray:
        p = lift(q)
        return (gains.k1 * (p - GOAL) + gains.k2 * potential_gradient_sum(p, gains.a))[:, :2].ravel()

    solution = root(residual, start.ravel(), method="lm", options={"xtol": 1e-15, "ftol": 1e-15})
    p = lift(solution.x)
    assert np.max(np.abs(gains.k1 * (p - GOAL) + gains.k2 * potential_gradient_sum(p, gains.a))) < 1e-12
    return p


def jacobian(p: np.ndarray, gains: Gains) -> np.ndarray:
    """d(closed loop)/d(x, x') at rest at positions p (6n x 6n), by central differences."""
    x0 = np.concatenate([p.ravel(), np.zeros(p.size)])
    columns = []
    for j in range(x0.size):
        dx = np.zeros_like(x0)
        dx[j] = JACOBIAN_STEP
        columns.append((closed_loop(x0 + dx, gains) - closed_loop(x0 - dx, gains)) / (2 * JACOBIAN_STEP))
    return np.column_stack(columns)


def rotations(p: np.ndarray) -> np.ndarray:
    """The three rigid rotations about the centre, ``(omega x (x_i - c), 0)`` (columns, 6n x 3): equilibria of
    Eq. (3.127) are invariant under them (V depends on distances, e_i on the offset from the centre only)."""
    arm = p - p.mean(axis=0)
    return np.column_stack([np.concatenate([np.cross(w, arm).ravel(), np.zeros(p.size)]) for w in np.eye(3)])


def z_rows(n: int) -> np.ndarray:
    """Indices of the z-components of the positions and of the velocities in the state."""
    return np.concatenate([3 * np.arange(n) + 2, 3 * n + 3 * np.arange(n) + 2])


@pytest.mark.parametrize("scenario", ["matlab_2", "script_gains_circle"])
def test_level_square_of_four_uavs_is_a_saddle_out_of_the_plane(scenario):
    """The level formation of four UAVs (a square, Eq. 3.127) is unstable in R^3: Eq. (3.119) linearized there
    has one real eigenvalue > 0, its eigenvector is purely vertical and alternates around the square (the
    mode that tips the square into a tetrahedron); in the plane only the neutral rotation is left.

    Closed form of that eigenvalue: for z = (1, -1, 1, -1) the vertical stiffness is ``k1 + 4 k2 w(s)``
    with ``w(r) = (1 - a / r^2) / r`` (Eq. 3.118) at the side s, negative because the square's sides are
    shorter than sqrt(a); ``m mu^2 + k1 lam mu + k1 + 4 k2 w(s) = 0`` gives the growth rate mu.
    """
    gains = gains_of(scenario)
    p = planar_equilibrium(4, gains)
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)[np.triu_indices(4, 1)]
    side = np.sort(d)[0]
    assert np.allclose(np.sort(d), [side] * 4 + [side * np.sqrt(2)] * 2, rtol=1e-9)   # a square
    jac = jacobian(p, gains)
    assert np.max(np.abs(jac @ rotations(p))) < 1e-8
    values, vectors = np.linalg.eig(jac)
    unstable = np.nonzero(values.real > 1e-9)[0]
    assert unstable.size == 1
    mu = values[unstable[0]]
    assert abs(mu.imag) < 1e-9 and mu.real > 0.1
    stiffness = gains.k1 + 4 * gains.k2 * (1 - gains.a / side**2) / side
    predicted = (-gains.k1 * gains.lam + np.sqrt((gains.k1 * gains.lam) ** 2 - 4 * gains.m * stiffness)) / (2 * gains.m)
    assert mu.real == pytest.approx(predicted, rel=1e-6)
    v = np.real(vectors[:, unstable[0]])
    v = v / np.max(np.abs(v))
    assert np.max(np.abs(np.delete(v, z_rows(4)))) < 1e-9                    # no x-y component: out of the plane
    z = v[3 * np.arange(4) + 2]
    order = np.argsort(np.arctan2(*(p[:, :2] - GOAL[:2]).T[::-1]))           # around the square
    assert np.allclose(np.abs(z), np.abs(z[0]), rtol=1e-6) and np.all(z[order] * np.roll(z[order], 1) < 0)
    if scenario == "matlab_2":
        assert mu.real == pytest.approx(0.92527, abs=1e-5)


@pytest.mark.parametrize("scenario", ["matlab_2", "script_gains_circle"])
def test_level_triangle_of_three_uavs_has_only_neutral_rotations(scenario):
    """The level equilateral triangle (Eq. 3.127, N = 3) is not a saddle: no eigenvalue of the linearized
    Eq. (3.119) has a real part > 1e-9, and the three at zero are the rigid rotations (tilting the triangle
    is another equilibrium: its vertical stiffness ``k1 + 3 k2 w(s)`` is exactly 0 by Eq. 3.127)."""
    gains = gains_of(scenario)
    p = planar_equilibrium(3, gains)
    jac = jacobian(p, gains)
    values = np.linalg.eigvals(jac)
    assert np.max(values.real) < 1e-9
    assert np.sum(np.abs(values) < 1e-9) == 3
    assert np.max(np.abs(jac @ rotations(p))) < 1e-8
    side = np.linalg.norm(p[0] - p[1])
    assert gains.k1 + 3 * gains.k2 * (1 - gains.a / side**2) / side == pytest.approx(0.0, abs=1e-12)
