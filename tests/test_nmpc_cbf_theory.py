"""Sec. 3.4: why the continuous-form CBC with beta = 0.1-0.2 (1/s) cannot track these trajectories.

The evidence of the nmpc_cbf claims that fail with an explanation. Along any motion with dh/dt >= -beta h,
h(t) >= h(0) exp(-beta t) (Gronwall); from the design alone (desired trajectories, starts, obstacles; no
solver, no NMPC) this bounds the robots' tracking error from below (below).
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mamp.nmpc_cbf.settings import TrackSettings, track_from_params
from mamp.repro.config import load_config

SCENARIOS = load_config()["nmpc_cbf"]["scenarios"]

# What the continuous CBC allows, from the design alone (no solver): a lower bound on the tracking error.
# 
# Along any motion that satisfies the continuous CBC ``dh/dt >= -beta h`` (Eq. 3.84 with gamma(h) = beta h),
# Gronwall's inequality gives ``h(t) >= h(0) exp(-beta t)`` for every barrier of Eq. (3.87) and (3.89). A robot i
# and an obstacle j then stay at least ``rho_ij(t) = sqrt(R_ij^2 + h_ij(0) exp(-beta t))`` apart (R_ij = r_i +
# r_obs,j), so robot i's position error from its desired position is at least ``rho_ij(t) - |p_d,i(t) - z_j|``;
# two robots stay ``sigma_ik(t) = sqrt((r_i + r_k)^2 + h_ik(0) exp(-beta t))`` apart, so the larger of their two
# errors is at least ``(sigma_ik(t) - |p_d,i(t) - p_d,k(t)|) / 2``. With beta = 0.1-0.2 1/s a barrier can shrink by
# at most a factor exp(-beta T) over a run of T seconds: desired positions that come closer to an obstacle or to
# each other than that cannot be tracked. (The NMPC imposes the CBC at the samples; between samples the bound holds
# to first order in Ts.)


def tracking_error_lower_bound(s: TrackSettings, beta: float, t: np.ndarray) -> np.ndarray:
    """The largest robot's position error is at least this at times t (T,), under the continuous CBC at beta."""
    t = np.asarray(t, dtype=float)
    xd, _ = s.desired(t)
    p0, pd = s.starts[:, :2], xd[..., :2]
    r = s.robot_radius_m
    decay = np.exp(-beta * t)
    bound = np.zeros_like(t)
    m = s.n_robots
    for i in range(m):
        for k in range(i + 1, m):
            reach = 2 * r
            h0 = float(np.sum((p0[i] - p0[k]) ** 2) - reach ** 2)
            sigma = np.sqrt(reach ** 2 + h0 * decay)
            bound = np.maximum(bound, (sigma - np.linalg.norm(pd[:, i] - pd[:, k], axis=1)) / 2)
        for x, y, r_obs in s.obstacles:
            reach = r + r_obs
            z = np.array([x, y])
            h0 = float(np.sum((p0[i] - z) ** 2) - reach ** 2)
            rho = np.sqrt(reach ** 2 + h0 * decay)
            bound = np.maximum(bound, rho - np.linalg.norm(pd[:, i] - z, axis=1))
    return bound


def window_bound(s: TrackSettings, beta: float, samples: int = 201) -> float:
    """The bound's largest value over the last settle_window_s of the run (a lower bound of the returns metric)."""
    t = np.linspace(s.duration_s - s.settle_window_s, s.duration_s, samples)
    return float(tracking_error_lower_bound(s, beta, t).max())


TOLERANCE_M = 0.05          # the returns claims' band (tracking_tolerance_m)
END_TOLERANCE_M = 0.1       # the no_deadlock claims' band (end_tolerance_m)


def test_the_fastest_radial_approach_meets_the_gronwall_bound():
    """A robot heading straight at an obstacle as fast as dh/dt = -beta h allows: h(t) = h(0) exp(-beta t), and the
    closest distance the bound allows is reached exactly (the bound is tight)."""
    beta, reach, d0 = 0.1, 0.31, 1.0
    sol = solve_ivp(lambda t, d: [-beta * (d[0] ** 2 - reach ** 2) / (2 * d[0])], (0, 18), [d0], rtol=1e-10,
                    atol=1e-12, dense_output=True)
    t = np.linspace(0, 18, 50)
    d = sol.sol(t)[0]
    np.testing.assert_allclose(d ** 2 - reach ** 2, (d0 ** 2 - reach ** 2) * np.exp(-beta * t), rtol=1e-7)
    # after the whole 18-s run at beta = 0.1 such a robot is still 0.44 m from touching (clearance)
    assert d[-1] - reach == pytest.approx(np.sqrt(reach ** 2 + (d0 ** 2 - reach ** 2) * np.exp(-1.8)) - reach)
    assert d[-1] - reach > 0.1


def _bound(run: str, window: bool) -> float:
    s = track_from_params(SCENARIOS[run])
    if window:
        return window_bound(s, s.beta)
    return float(tracking_error_lower_bound(s, s.beta, np.array([s.duration_s]))[0])


# the runs whose returns (window) or no_deadlock (end) claim the bound rules out: filled from the design below
RETURNS_RULED_OUT = [name for name in ("cross_free_cbc01", "cross_obs_cbc01", "cross_obs_cbc02", "merge_free_cbc01",
                                       "merge_obs_cbc01", "merge_obs_cbc02", "change_free_cbc01", "change_obs_cbc01",
                                       "change_obs_cbc02")
                     if _bound(name, True) > TOLERANCE_M]


@pytest.mark.parametrize("run", RETURNS_RULED_OUT)
def test_continuous_cbc_rules_out_the_return_to_the_trajectory(run):
    """From the design alone: the last second's tracking error of some robot is at least the bound, above 5 cm."""
    assert _bound(run, True) > TOLERANCE_M


def test_continuous_cbc_bound_vanishes_without_the_conflict():
    """The bound is a property of the conflicts: a lone robot on its path (no one else, no obstacle) has none."""
    p = {**SCENARIOS["cross_free_cbc01"]}
    p["paths"], p["start_lateral_m"] = p["paths"][:1], p["start_lateral_m"][:1]
    s = track_from_params(p)
    assert tracking_error_lower_bound(s, 0.1, np.linspace(0, s.duration_s, 50)).max() == 0.0


END_RULED_OUT = [name for name in ("cross_free_cbc01", "cross_obs_cbc01", "cross_obs_cbc02", "merge_free_cbc01",
                                   "merge_obs_cbc01", "merge_obs_cbc02", "change_free_cbc01", "change_obs_cbc01",
                                   "change_obs_cbc02")
                 if _bound(name, False) > END_TOLERANCE_M]


@pytest.mark.parametrize("run", END_RULED_OUT)
def test_continuous_cbc_rules_out_reaching_the_end_of_the_path(run):
    """From the design alone: at the end of the run some robot is farther than 0.1 m from its desired position."""
    assert _bound(run, False) > END_TOLERANCE_M


def _lone_robot(lateral: float, duration: float):
    """Robot 1 of Lane Merging alone (no other robot, no obstacle), started ``lateral`` m beside its straight
    desired trajectory, with Sec. 3.4.3's Q, R, Ts, Np: the tracking NMPC with no constraint active."""
    from mamp.nmpc_cbf.simulation import simulate_track

    p = {**SCENARIOS["merge_free_cbc01"]}
    p.update(paths=p["paths"][:1], start_lateral_m=[lateral], path_duration_s=duration, obstacles=[])
    return simulate_track(track_from_params(p))


def test_a_lone_robot_returns_to_its_trajectory_only_slowly():
    """The mechanism behind every failing returns/no_deadlock claim: with Q = diag(2, 2, 0.5), R = diag(0.5, 0.05),
    Np = 30, Ts = 0.05 s the NMPC closes a sideways offset with a time constant of about 15 s (a sideways step
    needs a heading error, weighted 0.5, against a position error weighted 2 over a 1.5-s horizon). Displaced by one
    robot radius (0.16 m, passing a tangent obstacle), a robot is still farther than 5 cm off 5 s later; from the
    0.35 m of the merging lanes, still farther than 0.1 m after the whole 18-s run. No CBC is involved."""
    one_radius = _lone_robot(0.16, 5.0)
    e = one_radius.arrays["tracking_error"][:, 0]
    assert e[-1] > TOLERANCE_M and np.all(np.diff(e) <= 1e-3)        # monotone and slow, not an oscillation
    merging = _lone_robot(0.35, 18.0).arrays["tracking_error"][:, 0]
    assert merging[-1] > END_TOLERANCE_M
    # about exponential: the error's logarithm falls by at most 1 per 10 s
    rate = np.log(merging[0] / merging[-1]) / 18.0
    assert 0.0 < rate < 0.1


def test_every_gronwall_known_failure_is_backed_by_the_bound():
    """Each claim explained by the Gronwall bound names a run whose bound from the design is at least the claim's
    expected minimum (so the explanation cannot outlive a change of the design)."""
    from mamp.repro.claims import load_claims

    tests = {"test_continuous_cbc_rules_out_the_return_to_the_trajectory": True,
             "test_continuous_cbc_rules_out_reaching_the_end_of_the_path": False}
    checked = 0
    for claim in load_claims():
        name = claim.evidence.partition("::")[2]
        if claim.study != "nmpc_cbf" or name not in tests:
            continue
        run = claim.id.split(".")[1]
        assert _bound(run, tests[name]) >= claim.expected.low, claim.id
        assert run in (RETURNS_RULED_OUT if tests[name] else END_RULED_OUT), claim.id
        checked += 1
    assert checked >= 5
