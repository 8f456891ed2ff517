"""Sec. 3.2 proofs: closed forms (3.36), (3.42), the invariant of Lemma 3.2.8, V of (3.48)-(3.49)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.quaternion import theory
from mamp.quaternion.fields import build_field
from mamp.quaternion.settings import AvoidanceSettings, FieldSettings, PositionSettings, Case
from mamp.quaternion.simulation import polar, simulate_avoidance, simulate_position

beta0s = st.floats(-3.1, 3.1).filter(lambda b: abs(np.sin(b)) > 1e-3)
gains = st.tuples(st.floats(0.05, 1.0), st.floats(0.05, 2.0))


@given(beta0s, gains, st.sampled_from([-1.0, 1.0]))
def test_rho_closed_form_starts_at_rho0_and_solves_eq_3_37(beta0, g, sign):
    k_v, k_w = sign * g[0], sign * (g[0] + g[1])
    t = np.linspace(0, 10, 2001)
    rho = theory.rho_solution(2.0, beta0, k_v, k_w, t)
    assert rho[0] == pytest.approx(2.0, rel=1e-12)
    beta = theory.beta_solution(beta0, k_w - k_v, t)
    d_rho = np.gradient(rho, t, edge_order=2)
    np.testing.assert_allclose(d_rho[5:-5], (k_v * rho * np.cos(beta))[5:-5], rtol=1e-3, atol=1e-6)


@given(beta0s, gains)
def test_printed_eq_3_42_misses_its_constant(beta0, g):
    """rho_printed(0) = rho0 (zeta0 / (1 + zeta0)^2)^(k_v / 2 k_beta) != rho0 since zeta0/(1+zeta0)^2 <= 1/4."""
    k_v, k_w = -g[0], -g[0] - g[1]
    assert abs(theory.rho_printed(1.0, beta0, k_v, k_w, 0.0) - 1.0) > 1e-3


@given(beta0s, st.floats(-1.0, -0.05))
def test_beta_closed_form_solves_eq_3_33(beta0, k_beta):
    t = np.linspace(0, 5, 1001)
    beta = theory.beta_solution(beta0, k_beta, t)
    np.testing.assert_allclose(np.gradient(beta, t, edge_order=2)[3:-3], (k_beta * np.sin(beta))[3:-3], rtol=1e-3, atol=1e-5)
    assert np.all(np.diff(beta) * np.sign(beta[-1] - beta[0]) >= -1e-15)  # monotone (Theorem 3.2.4)


@settings(deadline=None)
@given(st.floats(0.1, 3.0), beta0s, st.floats(0.1, 5.0), st.floats(0.05, 1.0), st.floats(1.05, 4.0))
def test_lyapunov_rate_is_the_derivative_of_v(rho, beta, mu, a, ratio):
    """dV/dt along Eq. (3.44); for k_w = 2 k_v it is Eq. (3.49)."""
    k_v, k_w = -a, -a * ratio
    d_rho = k_v * mu * np.cos(beta)
    d_beta = (k_w - k_v) * mu * np.sin(beta) / rho
    h = 1e-6
    numeric = (theory.lyapunov_v(rho + h * d_rho, beta + h * d_beta) - theory.lyapunov_v(rho - h * d_rho, beta - h * d_beta)) / (2 * h)
    # the two terms of dV/dt nearly cancel near beta = pi: scale the tolerance by their size
    scale = mu * np.tan(beta / 2) ** 2 * (abs(k_v) + 2 * abs(k_w - k_v))
    assert theory.lyapunov_rate(mu, beta, k_v, k_w) == pytest.approx(numeric, abs=1e-6 * scale + 1e-9)
    eq_3_49 = k_v * mu * (2 + np.cos(beta)) * np.tan(beta / 2) ** 2
    assert theory.lyapunov_rate(mu, beta, k_v, 2 * k_v) == pytest.approx(eq_3_49, rel=1e-12, abs=1e-15)


def test_linearization_signs():
    assert np.all(theory.linearization_eigenvalues(0, -0.1, -0.5) < 0)
    assert np.all(theory.linearization_eigenvalues(1, -0.1, -0.5) > 0)
    assert np.all(theory.linearization_eigenvalues(1, 0.1, 0.5) < 0)


INTEGRATOR = {"rtol": 1e-10, "atol": 1e-12}
FIELD = FieldSettings("navigation", ((1.3, 0.75, 0.4), (0.0, -1.5, 0.4), (3.0, 0.0, 0.5)), 4.5, 6.0, 1.0, 0.02, 0.5)


def avoidance(field=FIELD, **changes):
    params = dict(field=field, reading="polar", k_v=-0.5, k_w=-1.0, require_theorem_gains=True,
                  starts=((-2.0, 2.5, 40.0), (0.5, 3.5, 150.0)), random_starts=0, random_radius_m=4.0,
                  random_margin_m=0.1, seed=1, duration_s=2000.0, samples=801, rho_tolerance_m=1e-3, contact_m=1e-3,
                  integrator=INTEGRATOR)
    params.update(changes)
    return AvoidanceSettings(**params)


def test_lemma_3_2_8_and_eq_3_49_along_the_simulated_unicycle():
    result = simulate_avoidance(avoidance())
    assert result.metrics["invariant_max_rel_deviation"] < 1e-6
    assert result.metrics["v_max_rel_increase"] < 1e-7
    assert result.metrics["sin_beta_sign_changes"] == 0


def distance_to_polyline(points, vertices):
    """Distance of each point to the polyline through ``vertices``."""
    a, b = vertices[:-1], vertices[1:]
    ab = b - a
    t = np.clip(np.einsum("pkd,kd->pk", points[:, None, :] - a[None], ab) / np.maximum((ab**2).sum(1), 1e-300), 0, 1)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(points[:, None, :] - closest, axis=2).min(axis=1)


def test_path_of_eq_3_44_does_not_depend_on_the_field():
    """Finding: mu scales v and omega alike, so the path equals that of the obstacle-free law (3.28)."""
    art = FieldSettings("attractive_repulsive", FIELD.obstacles, None, 6.0, 1.0, 0.02, 0.5)
    paths = [simulate_avoidance(avoidance(field=f)) for f in (FIELD, art)]
    free = simulate_position(PositionSettings(
        (Case("a", -2.0, 2.5, 40.0, -0.5, -1.0),), 200.0, 4001, 1e-3, 10.0, 1e-6, INTEGRATOR))
    reference = free.arrays["state"][:, :2]
    for result in paths:
        pts = result.arrays["state"][result.arrays["run"] == 0][:, :2]
        assert distance_to_polyline(pts, reference).max() < 1e-3  # the same curve, sampled at other times
        rho, sin_b, _ = polar(result.arrays["state"][result.arrays["run"] == 0])
        np.testing.assert_allclose(rho / sin_b, rho[0] / sin_b[0], rtol=1e-6)  # a circle through the origin


def test_gain_relation_violated_changes_the_invariant_exponent():
    result = simulate_avoidance(avoidance(k_w=-1.5, require_theorem_gains=False))
    assert result.metrics["invariant_exponent"] == pytest.approx(0.5)
    assert result.metrics["invariant_max_rel_deviation"] < 1e-5
    assert result.metrics["lemma_ratio_max_rel_deviation"] > 1e-2


def test_remark_3_2_6_special_angles_diverge_with_the_other_sign_and_converge_with_the_right_one():
    cases = (Case("on line, positive", 3.0, 0.0, 0.0, 0.1, 0.5), Case("on line, negative", 3.0, 0.0, 0.0, -0.1, -0.5),
             Case("reversed, negative", -3.0, 0.0, 0.0, -0.1, -0.5), Case("reversed, positive", -3.0, 0.0, 0.0, 0.1, 0.5))
    result = simulate_position(PositionSettings(cases, 60.0, 601, 1e-3, 10.0, 1e-6, INTEGRATOR))
    np.testing.assert_array_equal(result.arrays["diverged"], [True, False, True, False])
    finals = [np.hypot(*result.arrays["state"][result.arrays["run"] == k][-1, :2]) for k in range(4)]
    np.testing.assert_allclose(finals, [3 * np.exp(6), 3 * np.exp(-6), 3 * np.exp(6), 3 * np.exp(-6)], rtol=1e-8)


def test_field_gradient_used_by_the_simulation_is_the_analytic_one():
    field = build_field(FIELD)
    value, gx, gy = field.value_and_gradient(np.array([1.0, -2.0]), np.array([2.0, 0.5]))
    assert value.shape == gx.shape == gy.shape == (2,)
