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


RUNS = ("cross_free_cbc01", "cross_obs_cbc01", "cross_obs_cbc02", "merge_free_cbc01", "merge_obs_cbc01",
        "merge_obs_cbc02", "change_free_cbc01", "change_obs_cbc01", "change_obs_cbc02")


@pytest.mark.parametrize("run", RUNS)
def test_the_40_s_runs_leave_the_gronwall_bound_no_hold_on_the_returns(run):
    """The 18-s runs of sessions 5-11 were too short: for 9 of these claims the bound alone (design, no solver)
    ruled the return or the path's end out. Since issue 27 the runs last 40 s and the bound vanishes at the end of
    every run: what fails now fails for another reason (the slow return of the loop, below, or a stall)."""
    assert _bound(run, True) <= 1e-9 and _bound(run, False) <= 1e-9


def test_the_18_s_design_was_ruled_out_by_the_bound():
    """The same bound on the former 18-s runs: several returns were impossible from the design alone."""
    ruled_out = []
    for run in RUNS:
        s = track_from_params({**SCENARIOS[run], "path_duration_s": 18.0})
        if window_bound(s, s.beta) > TOLERANCE_M:
            ruled_out.append(run)
    assert len(ruled_out) >= 5, ruled_out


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



def receding_lqr_time_constants(v_d: float, a: float, ts: float, horizon: int, q: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Time constants [s] of the tracking loop linearized about a straight desired trajectory, largest first.

    The error e = (e_x, e_y, e_theta) of the Euler modified unicycle (Eq. 3.94) about x_d = (v_d t, 0, 0),
    u_d = (v_d, 0): e(k+1) = A e(k) + B du(k) with A = I + Ts [[0,0,0],[0,0,v_d],[0,0,0]], B = Ts [[1,0],[0,a],[0,1]].
    The NMPC of Eq. (3.93) without active constraints is then the finite-horizon LQR of Eq. (3.92)'s weights
    (stage cost only, P_N = 0), applied in receding horizon: its first gain K_0 from the Riccati recursion. A
    separate code path from the NMPC (numpy only, no CasADi, no IPOPT)."""
    A = np.eye(3) + ts * np.array([[0.0, 0.0, 0.0], [0.0, 0.0, v_d], [0.0, 0.0, 0.0]])
    B = ts * np.array([[1.0, 0.0], [0.0, a], [0.0, 1.0]])
    P = np.zeros((3, 3))
    for _ in range(horizon):
        K = np.linalg.solve(r + B.T @ P @ B, B.T @ P @ A)
        P = q + A.T @ P @ (A - B @ K)
    K = np.linalg.solve(r + B.T @ P @ B, B.T @ P @ A)
    return np.sort(-ts / np.log(np.abs(np.linalg.eigvals(A - B @ K))))[::-1]


@pytest.mark.evidence("closed_form")
def test_the_text_s_tracking_loop_closes_a_sideways_offset_with_a_16_s_time_constant():
    """Sec. 3.4.3's Q = diag(2, 2, 0.5), R = diag(0.5, 0.05), Np = 30, Ts = 0.05 s, at v_d = 0.1 m/s and a = 0.05 m:
    the linearized loop's slowest mode (the sideways offset, through the heading) has tau = 15-17 s; the other two
    are below 1 s. A robot displaced d beside its trajectory is within the 5-cm tolerance only tau ln(d / 5 cm) later:
    30 s from the 0.35 m of the merging lanes, 19 s from a robot radius past an avoidance. The runs' returns claims
    need that long after their last conflict; faster desired speed, a larger a or a longer horizon shorten it."""
    q, r = np.diag([2.0, 2.0, 0.5]), np.diag([0.5, 0.05])
    tau = receding_lqr_time_constants(0.1, 0.05, 0.05, 30, q, r)
    assert 15.0 < tau[0] < 17.0 and tau[1] < 1.0
    assert tau[0] * np.log(0.35 / TOLERANCE_M) > 29.0
    assert receding_lqr_time_constants(0.15, 0.05, 0.05, 30, q, r)[0] < 0.6 * tau[0]     # faster desired speed
    assert receding_lqr_time_constants(0.1, 0.05, 0.05, 60, q, r)[0] < 0.6 * tau[0]      # longer horizon
    assert receding_lqr_time_constants(0.1, 0.15, 0.05, 30, q, r)[0] < 0.75 * tau[0]     # larger a


@pytest.mark.evidence("closed_form")
@pytest.mark.parametrize("omega", [0.8, 1.2, 1.5])
def test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle(omega):
    """Eq. (3.84) is imposed at the samples only. With the input held, the offset point's velocity turns at omega
    (p'' = omega J p'), so the residual r = 2 (p - z) . p' + beta h changes at the rate
    r' = 2 |p'|^2 + 2 omega (p - z) . J p' + 2 beta (p - z) . p': a robot passing an obstacle (velocity along the
    tangent) and turning towards it has r' < 0 as soon as |omega| d > |p'|. Started on the CBC's boundary (r = 0
    at the sample, as an active row leaves it) 0.35 m from the centre of Sec. 3.4.3's obstacle (radius 0.15 m,
    robot 0.16 m) at the text's bounds (v = 0.1 m/s, |omega| <= 1.5 rad/s), the exact plant's residual is below
    the claims' -1e-4 within the sample interval, by about r'(0) Ts / 2. The bound on the violation over one Ts,
    Ts (2 s^2 + 2 omega_max d s), with the relative speed s <= 0.43 m/s of two robots at the bounds and d <= 0.5 m
    while a barrier is active, is 0.05 m^2/s."""
    from mamp.nmpc_cbf.simulation import barrier_rates_at, barrier_values
    from mamp.robots.unicycle import offset_rhs, offset_stepper

    a, beta, ts, radius = 0.05, 0.1, 0.05, 0.16
    obstacle = np.array([[0.0, 0.0, 0.15]])
    d = 0.35
    # the robot at (0, -d), its point moving along +x (the tangent), turning left (towards the obstacle)
    v = 0.1
    theta = np.arctan2(-a * omega, v)               # heading so that p' = R(theta) [v, a omega] is along +x
    x = np.array([[[0.0, -d, theta]]])
    u = np.array([[[v, omega]]])
    assert abs(offset_rhs(x[0], u[0], a)[0, 1]) < 1e-12 and barrier_values(x, radius, obstacle)[0, 0] > 0
    # move the robot along the outward normal until the CBC is active: 2 (p - z) . p' + beta h = 0 needs an inward
    # velocity component; add it by tilting the heading a little and solve for r(0) = 0
    from scipy.optimize import brentq

    def residual_at_start(tilt: float) -> float:
        xs = np.array([[[0.0, -d, theta + tilt]]])
        return float(barrier_rates_at(xs, u, obstacle, a)[0, 0] + beta * barrier_values(xs, radius, obstacle)[0, 0])

    tilt = brentq(residual_at_start, 0.0, 1.0)
    x0 = np.array([0.0, -d, theta + tilt])
    step = offset_stepper(a, "exact")
    worst, state = 0.0, x0.copy()
    for _ in range(10):                              # the held input over one Ts, at Ts / 10
        state = step(state[None], u[0], ts / 10)[0]
        r = barrier_rates_at(state[None, None], u, obstacle, a)[0, 0] + beta * barrier_values(
            state[None, None], radius, obstacle)[0, 0]
        worst = min(worst, float(r))
    assert abs(residual_at_start(tilt)) < 1e-12      # on the boundary at the sample: the NLP row is met
    assert worst < -1e-4                             # below the band within the interval
    s_max, d_max = 0.43, 0.5
    assert -worst < ts * (2 * s_max ** 2 + 2 * 1.5 * d_max * s_max)


def _lone_robot_before_an_obstacle(duration: float, constraint: str = "cbc"):
    """Robot 2 of Intersection Cross alone with the obstacle its lane cuts (0.1 m off its centre), the text's
    Q, R, Np = 30, Ts, beta = 0.1 and our a = 0.05 m: no other robot, one barrier."""
    from mamp.nmpc_cbf.simulation import simulate_track

    p = {**SCENARIOS["cross_obs_cbc01"]}
    p.update(paths=p["paths"][1:2], start_lateral_m=[0.0], obstacles=[p["obstacles"][0]], path_duration_s=duration,
             constraint=constraint)
    return simulate_track(track_from_params(p))


def test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind():
    """The stall of the obstacle scenarios without any other robot: heading along its lane into an obstacle 0.4 m
    ahead (clearance), the robot may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the
    NMPC's 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s (no detour is planned that early) and falls
    behind its desired position by more than 0.5 m within 10 s. (At 40 s it has passed after about 33 s and is
    2 m behind; with Np = 100 it passes after 18 s, with a = 0.15 m after 14 s: measured with mamp run, issue 27.)"""
    r = _lone_robot_before_an_obstacle(10.0)
    v, e = r.arrays["inputs"][:, 0, 0], r.arrays["tracking_error"][:, 0]
    assert np.median(v) < 0.05 and e[-1] > 0.5
    assert r.metrics["min_clearance_m"] > 0.1                       # still well clear: held back, not blocked
