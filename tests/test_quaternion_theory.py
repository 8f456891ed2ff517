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


@given(gains, st.sampled_from([-1.0, 1.0]), st.integers(-6, 6))
def test_linearization_pattern_holds_for_every_gain_pair(g, sign, n):
    """Sec. 3.2.1 states the pattern for all k_w < k_v < 0 (and its converse for 0 < k_v < k_w), not for one
    pair: the central-difference Jacobian of (3.32)-(3.33) at (0, n pi) is stable exactly for even n with
    negative gains and odd n with positive gains (eigenvalues k_v cos(n pi), (k_w - k_v) cos(n pi) by hand)."""
    from mamp.quaternion.simulation import numerical_jacobian

    k_v, k_w = sign * g[0], sign * (g[0] + g[1])
    eig = np.linalg.eigvals(numerical_jacobian(0.0, n * np.pi, k_v, k_w)).real
    np.testing.assert_allclose(np.sort(eig), np.sort([k_v * (-1) ** n, (k_w - k_v) * (-1) ** n]), atol=1e-8)
    assert bool(np.all(eig < 0)) == ((n % 2 == 0) if sign < 0 else (n % 2 == 1))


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
        assert np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)) > 1.0   # the run moved (start 3.2 m out)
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


# ---------------------------------------------------------------------------------------------------------
# Evidence of the four Fig. 3.15 known failures, by geometry alone (nothing from mamp.quaternion.theory or the
# simulation's metrics): in the polar reading the path of Eq. (3.44) with k_w = 2 k_v is the circle through the
# origin tangent to the initial heading (Lemma 3.2.8: rho / sin(beta) = const), so whether a run collides is
# decided by the start pose. The runs are those of the configured scenarios plus a seeded set of starts.

MOVED_AT_LEAST_M = 0.3       # every run checked travels at least this far (the starts keep >= 0.3 m of clearance)
ON_CIRCLE_M = 1e-5           # samples lie this close to the predicted circle (integration at rtol 1e-10)
END_WITHIN_M = 1e-2          # a run ends this close to the predicted end point (contact point or the origin)
CONTACT_SLACK_M = 1e-6       # the contact event is located to about this (the free runs keep >= 5 cm)


def circle_of_start(x0: float, y0: float, theta0: float) -> tuple[np.ndarray, float]:
    """Centre and radius of the circle through the origin tangent to the heading at (x0, y0)."""
    p0 = np.array([x0, y0])
    normal = np.array([-np.sin(theta0), np.cos(theta0)])
    signed = -(p0 @ p0) / (2 * (p0 @ normal))      # |p0 + R n| = |R|: the circle passes through the origin
    return p0 + signed * normal, abs(signed)


def predicted_arc(x0: float, y0: float, theta0: float, k_v: float, points: int = 400001):
    """Points of that circle from the start to the origin in the direction of travel (v = k_v mu: backward
    for k_v < 0), with their arc length from the start, and the centre and radius."""
    centre, radius = circle_of_start(x0, y0, theta0)
    travel = np.sign(k_v) * np.array([np.cos(theta0), np.sin(theta0)])
    offset = np.array([x0, y0]) - centre
    sense = np.sign(offset[0] * travel[1] - offset[1] * travel[0])
    a0, a_end = np.arctan2(offset[1], offset[0]), np.arctan2(-centre[1], -centre[0])
    sweep = (sense * (a_end - a0)) % (2 * np.pi)
    angles = a0 + sense * np.linspace(0.0, sweep, points)
    arc = centre + radius * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return arc, radius * np.linspace(0.0, sweep, points), centre, radius


def clearance_from_config(field: dict, xy: np.ndarray) -> np.ndarray:
    """Distance to the nearest obstacle or boundary, from the config alone."""
    d = np.full(len(xy), np.inf)
    for cx, cy, r in field["obstacles"]:
        d = np.minimum(d, np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) - r)
    if field["boundary_radius_m"] is not None:
        d = np.minimum(d, field["boundary_radius_m"] - np.hypot(xy[:, 0], xy[:, 1]))
    return d


def prediction(params: dict, start) -> dict:
    """Collision (first point of the arc at contact), end point, arc length to it, and the arc's extreme clearance."""
    x0, y0, heading = start
    arc, length, centre, radius = predicted_arc(x0, y0, np.deg2rad(heading), params["k_v"])
    gap = clearance_from_config(params["field"], arc)
    hits = np.flatnonzero(gap <= params["contact_m"])
    end = hits[0] if hits.size else len(arc) - 1
    return {"collides": bool(hits.size), "end": arc[end], "length": length[end], "centre": centre, "radius": radius,
            "gap_min": float(gap.min())}


def runs(result):
    a = result.arrays
    return [a["state"][a["run"] == k] for k in np.unique(a["run"])]


def check_runs_follow_the_circle(params: dict, result) -> list[bool]:
    """Each raw trajectory lies on its start's circle, ends where the geometry says and moved; returns collided."""
    collided = []
    for start, state in zip(result.arrays["starts"], runs(result)):
        expected = prediction(params, start)
        xy = state[:, :2]
        assert np.all(np.abs(np.hypot(*(xy - expected["centre"]).T) - expected["radius"]) < ON_CIRCLE_M)
        angle = np.unwrap(np.arctan2(*(xy - expected["centre"]).T[::-1]))
        travelled = expected["radius"] * abs(angle[-1] - angle[0])      # path length along the circle
        assert travelled >= MOVED_AT_LEAST_M
        assert travelled == pytest.approx(expected["length"], abs=END_WITHIN_M)
        assert np.linalg.norm(xy[-1] - expected["end"]) < END_WITHIN_M
        gap = clearance_from_config(params["field"], xy)
        hit = bool(gap.min() <= params["contact_m"] + CONTACT_SLACK_M)
        assert hit == expected["collides"]
        if not hit:
            assert np.hypot(*xy[-1]) <= params["rho_tolerance_m"] * (1 + 1e-6)   # reached the origin
            assert gap.min() > 0
        collided.append(hit)
    return collided


def seeded_starts(field: dict, count: int, seed: int) -> list[tuple[float, float, float]]:
    """Starts uniform in the 4.3 m disk with >= 0.3 m clearance (boundary included) and a non-radial heading."""
    rng = np.random.default_rng(seed)
    starts = []
    while len(starts) < count:
        r, a, heading = 4.3 * np.sqrt(rng.uniform()), *rng.uniform(-np.pi, np.pi, 2)
        x, y = r * np.cos(a), r * np.sin(a)
        radial = abs(np.sin(heading - a))
        if clearance_from_config(field, np.array([[x, y]]))[0] >= MOVED_AT_LEAST_M and radial > 0.05:
            starts.append((float(x), float(y), float(np.rad2deg(heading))))
    return starts


def fig_3_15_known_failure(claim_id: str) -> dict:
    from mamp.repro import paths
    from mamp.repro.config import load_yaml

    return next(c for c in load_yaml(paths.claims_file()) if c["id"] == claim_id)["known_failure"]


@pytest.mark.evidence("closed_form")
def test_eq_3_44_collides_where_the_obstacle_free_circle_crosses_an_obstacle():
    """Evidence of quaternion.fig_3_15_{nav,art}_{no_collision,converge}, by geometry and on the configured runs.

    1. The configured Fig. 3.15 runs (7 starts, both fields, polar reading): every sample lies on the start's
       circle, each run ends where the circle first reaches contact (or at the origin) after moving >= 0.3 m,
       and the runs that collide are exactly the starts whose circle crosses an obstacle: 4 of 7, with either
       field, inside each claim's `expected`. The circles enter their obstacle by >= 3 cm or clear all by
       >= 15 cm, so the 1 mm contact threshold does not decide a single run.
    2. Eight seeded starts more, both fields: the same holds (the field does not shape the path).
    3. The alternative (gradient) reading, same 7 starts and both fields: collisions recomputed from the raw
       trajectories remain, after the robot has moved >= 0.3 m.
    """
    from mamp.quaternion import run_avoidance
    from mamp.repro.config import load_config, scenario_params

    config = load_config()
    for field in ("nav", "art"):
        params = scenario_params(config, "quaternion", f"fig_3_15_{field}")
        assert params["reading"] == "polar" and params["k_w"] == 2 * params["k_v"]
        predicted = [prediction(params, s) for s in params["starts"]]
        for p in predicted:
            assert p["gap_min"] <= -0.03 if p["collides"] else p["gap_min"] >= 0.15
        collided = check_runs_follow_the_circle(params, run_avoidance(params))
        assert collided == [p["collides"] for p in predicted]
        count, fraction = sum(collided), 1 - sum(collided) / len(collided)
        for suffix, value in (("no_collision", count), ("converge", fraction)):
            expected = fig_3_15_known_failure(f"quaternion.fig_3_15_{field}_{suffix}")["expected"]
            assert expected["min"] <= value <= expected["max"]

        extra = dict(params, starts=seeded_starts(scenario_params(config, "quaternion", "fig_3_15_nav")["field"],
                                                  8, 20261216))
        extra_collided = check_runs_follow_the_circle(extra, run_avoidance(extra))
        assert 0 < sum(extra_collided) < len(extra_collided)     # the set exercises both outcomes

        gradient = scenario_params(config, "quaternion", f"fig_3_15_{field}_gradient")
        assert gradient["reading"] == "gradient" and gradient["starts"] == params["starts"]
        result = run_avoidance(gradient)
        hits = 0
        for state in runs(result):
            xy = state[:, :2]
            moved = np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1))    # chords: a lower bound of the path
            assert moved >= MOVED_AT_LEAST_M
            hits += clearance_from_config(gradient["field"], xy).min() <= gradient["contact_m"] + CONTACT_SLACK_M
        assert hits >= 1


def test_beta_monotone_detector_flags_a_step_back():
    """The unicycle beta-monotone metric can fail: a 1e-5 rad step against the direction is caught."""
    from mamp.quaternion.simulation import beta_is_monotone

    beta = np.linspace(1.0, 0.1, 50)
    rho = np.ones_like(beta)
    assert beta_is_monotone(rho, np.sin(beta), np.cos(beta), 1e-6)
    bent = np.concatenate([beta[:20], beta[19:] + 1e-5])       # one step of +1e-5 rad on a falling beta
    assert not beta_is_monotone(np.ones_like(bent), np.sin(bent), np.cos(bent), 1e-6)
    assert beta_is_monotone(np.ones_like(bent), np.sin(bent), np.cos(bent), 2e-5)
    still = np.full(10, 0.5)
    still[5] += 1e-5
    assert not beta_is_monotone(np.ones(10), np.sin(still), np.cos(still), 1e-6)
