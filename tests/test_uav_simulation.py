"""Sec. 3.6 closed loop: safety, Lyapunov decrease, centroid and failures, from the trajectories."""

import dataclasses

import numpy as np
import pandas as pd
import pytest

from mamp.repro.config import load_config, scenario_params
from mamp.repro.results import save_result
from mamp.uav import run_tracking
from mamp.uav.settings import tracking_from_params
from mamp.uav.simulation import centroid_closed_form, pack_state, propagate, unpack_states


@pytest.fixture(scope="module")
def config():
    return load_config()


@pytest.fixture(scope="module")
def failure_run(config, tmp_path_factory):
    """MATLAB scenario 2 (5 UAVs, one fails at 20 s), saved and read back as a user would."""
    params = scenario_params(config, "uav", "matlab_2")
    result = run_tracking(params)
    folder = tmp_path_factory.mktemp("matlab_2")
    save_result(result, folder)
    return params, result, pd.read_csv(folder / "trajectory.csv")


def test_trajectory_table_has_the_agents_and_columns(failure_run):
    _, _, table = failure_run
    assert list(table.columns) == ["t", "agent", "x", "y", "z", "theta"]
    assert set(table["agent"]) == {f"uav_{i}" for i in range(1, 6)} | {"target"}
    assert table.loc[table["agent"] != "target", "theta"].isna().all()
    assert table.loc[table["agent"] == "target", "theta"].notna().all()
    assert (table.loc[table["agent"] == "target", "z"] == 0.0).all()


def test_minimum_distance_recomputed_from_the_csv(failure_run):
    """No two UAVs (flying or failed) come closer than the safety distance, from trajectory.csv alone."""
    _, result, table = failure_run
    uavs = table[table["agent"] != "target"].pivot(index="t", columns="agent", values=["x", "y", "z"])
    names = sorted(set(uavs.columns.get_level_values(1)))
    pts = np.stack([uavs[[("x", n), ("y", n), ("z", n)]].to_numpy() for n in names], axis=1)
    d = np.linalg.norm(pts[:, :, None] - pts[:, None], axis=-1)
    iu = np.triu_indices(len(names), 1)
    smallest = d[:, iu[0], iu[1]].min()
    assert smallest == pytest.approx(result.metrics["min_distance_m"], rel=1e-8)
    assert smallest > 0.1


def test_failed_uav_falls_to_the_ground_and_the_rest_keep_altitude(failure_run):
    params, result, table = failure_run
    failed = f"uav_{params['failures'][0]['uav']}"
    t_f = params["failures"][0]["time_s"]
    track = table[table["agent"] == failed]
    late = track[track["t"] > t_f + 1.0]
    assert np.allclose(late["z"], 0.0)
    assert late["x"].nunique() == 1 and late["y"].nunique() == 1
    flying = table[(table["agent"] != failed) & (table["agent"] != "target") & (table["t"] > 40.0)]
    # altitude_mode level: one common altitude for the flying UAVs (not a rounding outcome: a single state),
    # approaching the altitude as the vertical row of Eq. 3.128, |z - h| <~ 1.2 exp(-k1 lam t / 2m) ~ 2e-9 m at
    # 40 s for the chosen gains; 1e-6 m leaves a wide margin and is far below a formation leaving the plane
    # (the free 3-D integration ends 0.32 m above and below: test_free_altitudes_leave_the_plane_...)
    assert flying.groupby("t")["z"].nunique().eq(1).all()
    assert np.allclose(flying["z"], params["altitude_m"], atol=1e-6)
    assert result.metrics["n_flying_at_end"] == 4


def test_h_never_increases_and_drops_at_the_failure(failure_run):
    """Eq. (3.123) on each failure-free interval; removing a UAV removes positive terms from H."""
    params, result, _ = failure_run
    t, h = result.arrays["t"], result.arrays["H"]
    t_f = params["failures"][0]["time_s"]
    for sel in ((t >= params["takeoff_s"]) & (t < t_f), t > t_f):
        assert np.all(np.diff(h[sel]) <= 1e-9 * h[sel][0])
    before = h[t < t_f][-1]
    after = h[t > t_f][0]
    assert after < before


def test_centroid_follows_its_closed_form_after_the_failure(config, failure_run):
    """Eq. (3.128): the centroid error of the flying UAVs obeys m c'' + k1 lam c' + k1 c = 0."""
    params, result, _ = failure_run
    settings = tracking_from_params(params)
    a = result.arrays
    t, active = a["t"], a["active"]
    lift = np.array([0.0, 0.0, params["altitude_m"]])
    t_f = params["failures"][0]["time_s"]
    sel = np.nonzero(t > t_f + 1e-9)[0]
    e = a["pos"][sel] - (a["target_pos"][sel] + lift)[:, None]
    e_dot = a["vel"][sel] - a["target_vel"][sel][:, None]
    flying = active[sel[0]]
    c = e[:, flying].mean(axis=1)
    c_dot = e_dot[:, flying].mean(axis=1)
    predicted = centroid_closed_form(c[0], c_dot[0], t[sel] - t[sel[0]], settings)
    assert np.max(np.linalg.norm(c - predicted, axis=1)) < 1e-7


def test_centroid_jumps_by_the_removed_uav_share(failure_run):
    """Dropping UAV f moves the centroid of the rest by (c - e_f) / (N - 1)."""
    params, result, _ = failure_run
    a = result.arrays
    t = a["t"]
    t_f = params["failures"][0]["time_s"]
    k = int(np.argmin(np.abs(t - t_f)))
    assert abs(t[k] - t_f) < 1e-9
    f = params["failures"][0]["uav"] - 1
    pos = a["pos"][k]
    rest = np.delete(pos, f, axis=0)
    n = pos.shape[0]
    assert np.allclose(rest.mean(axis=0) - pos.mean(axis=0), (pos.mean(axis=0) - pos[f]) / (n - 1), atol=1e-12)


def test_velocity_errors_and_distances_settle(failure_run):
    """Eq. (3.124)-(3.125) and (3.129) at the end of the run.

    On the level plane (altitude_mode level) the four flying UAVs converge to the square of Eq. 3.127, stable
    in the plane: what is left over the last 5 s is the transient of the target's last turn-rate change
    (42.7 s), about 1e-8 m/s and 5e-9 m here, on every CPU (the runs agree to ~3e-13 between CPU kernels,
    the integrator's tolerance level); 1e-6 is that transient with a margin of 100, and far below the
    2e-4 m/s of the 3-D integration tipping into a tetrahedron.
    """
    _, result, _ = failure_run
    m = result.metrics
    assert m["velocity_error_final_mps"] < 1e-6
    assert m["distance_drift_final_m"] < 1e-6
    assert m["centroid_error_final_m"] < 1e-6
    assert m["reconvergence_time_s"] == pytest.approx(m["reconvergence_time_predicted_s"], abs=0.04)


def test_uav_stay_on_the_ground_position_during_take_off(failure_run):
    params, result, _ = failure_run
    a = result.arrays
    take = a["t"] <= params["takeoff_s"]
    start = np.array(params["initial_positions_m"])
    assert np.allclose(a["pos"][take][:, :, :2], start[None], atol=1e-12)
    assert np.all(a["pos"][take][:, :, 2] >= -1e-12)


def test_script_law_with_m_not_1_breaks_printed_h_but_not_the_mass_weighted_h(config):
    """With m = 0.05, Eq. (3.122) as printed (no mass on e'.e') can rise; the mass-weighted H cannot."""
    params = scenario_params(config, "uav", "script_gains_circle")
    params["duration_s"] = 20.0
    params["settle_window_s"] = 2.0
    m = run_tracking(params).metrics
    assert m["H_max_increase_rel"] < 1e-8
    assert m["H_printed_max_increase_rel"] > 1e-3


@pytest.mark.parametrize(("scenario", "gain_ratio"), [("matlab_1", 1.0), ("script_gains_circle", 0.02)])
def test_three_uavs_settle_in_the_equilateral_triangle_of_eq_3127(config, scenario, gain_ratio):
    """Eq. (3.127) for N = 3: an equilateral triangle of side r around the target with
    k1 r / sqrt(3) = k2 sqrt(3) (a / r^2 - 1), i.e. r^3 + 3 (k2/k1) r^2 - 3 (k2/k1) a = 0 (a = 1)."""
    from mamp.uav.model import potential_gradient_sum
    from mamp.uav.settings import gains_from

    params = scenario_params(config, "uav", scenario)
    result = run_tracking(params)
    gains = gains_from(params["law"], params["gains"])
    assert gains.k2 / gains.k1 == pytest.approx(gain_ratio)
    roots = np.roots([1.0, 3 * gain_ratio, 0.0, -3 * gain_ratio * gains.a])
    side = float(max(r.real for r in roots if abs(r.imag) < 1e-12))
    p = result.arrays["pos"][-1]
    d = np.linalg.norm(p[:, None] - p[None], axis=-1)[np.triu_indices(3, 1)]
    assert np.allclose(d, side, atol=1e-6)
    e = p - (result.arrays["target_pos"][-1] + np.array([0.0, 0.0, params["altitude_m"]]))
    assert np.allclose(gains.k1 * e + gains.k2 * potential_gradient_sum(p, gains.a), 0.0, atol=1e-6)


def test_small_failure_sweep(config):
    from mamp.uav import run_failure_sweep

    params = scenario_params(config, "uav", "failure_sweep")
    params.update(n_uavs=[4], seeds=[0], duration_s=60.0, failure_window_s=[15.0, 40.0])
    result = run_failure_sweep(params)
    assert list(result.arrays["failures"]) == [1, 2]
    assert result.metrics["all_reconverged"]
    assert result.metrics["min_distance_m"] > 0.1
    for times in result.arrays["failure_times_s"]:
        t = np.array(times.split(), dtype=float)
        assert np.all((t >= 15.0) & (t <= 40.0)) and np.all(np.diff(t) >= params["min_failure_gap_s"])


def test_enclosure_margin_of_the_convex_hull():
    from mamp.uav.simulation import enclosure_margin

    triangle = np.array([[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]])
    assert enclosure_margin(triangle, np.array([0.5, 0.5])) == pytest.approx(0.5)
    assert enclosure_margin(triangle, np.array([3.0, 3.0])) < 0
    assert enclosure_margin(triangle, np.array([1.0, 0.0])) == pytest.approx(0.0, abs=1e-12)
    collinear = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    assert enclosure_margin(collinear, np.array([1.0, 0.5])) == pytest.approx(-0.5)
    assert enclosure_margin(collinear[:2], np.array([3.0, 0.0])) == pytest.approx(-2.0)


def _inside_some_triangle(points: np.ndarray, target: np.ndarray) -> bool:
    """Carathéodory: a point of the plane is in the convex hull of points iff it is in a triangle of three of them."""
    from itertools import combinations

    for i, j, k in combinations(range(len(points)), 3):
        a, b, c = points[i], points[j], points[k]
        m = np.column_stack([b - a, c - a])
        if abs(np.linalg.det(m)) < 1e-12:
            continue
        u, v = np.linalg.solve(m, target - a)
        if u > 0 and v > 0 and u + v < 1:
            return True
    return False


def test_target_inside_the_converged_formation_recomputed_from_the_csv(failure_run):
    """Sec. 3.6.3: the converged formation encloses the target (barycentric test of our own, from the csv)."""
    _, result, table = failure_run
    t_conv = result.metrics["takeoff_s"] + result.metrics["initial_convergence_time_s"]
    active = result.arrays["active"]
    grid = result.arrays["t"]
    checked = 0
    for k in np.nonzero((grid >= t_conv) & (grid < 20.0))[0][::25]:
        at = table[np.isclose(table["t"], grid[k])]
        uavs = at[at["agent"].str.startswith("uav")][["x", "y"]].to_numpy()[active[k]]
        target = at[at["agent"] == "target"][["x", "y"]].to_numpy()[0]
        assert _inside_some_triangle(uavs, target), grid[k]
        checked += 1
    assert checked > 5
    assert result.metrics["target_enclosure_margin_m"] > 0


def flying_state(result, t: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Time, positions and velocities of the flying UAVs at the first sample after t."""
    a = result.arrays
    k = int(np.nonzero(a["t"] > t + 1e-9)[0][0])
    flying = a["active"][k]
    return float(a["t"][k]), a["pos"][k][flying].copy(), a["vel"][k][flying].copy()


def test_level_mode_keeps_every_flying_uav_at_the_altitude(failure_run):
    """altitude_mode level: all flying UAVs share one altitude at every sample, within 1e-9 m of altitude_m
    over the last 5 s (the vertical centroid mode of Eq. 3.128 has decayed to ~1e-12 m by then)."""
    params, result, _ = failure_run
    assert params["altitude_mode"] == "level"
    a = result.arrays
    tracking = a["t"] >= params["takeoff_s"]
    z = np.where(a["active"], a["pos"][:, :, 2], np.nan)[tracking]
    assert np.all(np.nanmax(z, axis=1) == np.nanmin(z, axis=1))
    final = a["t"][tracking] >= params["duration_s"] - params["settle_window_s"]
    assert np.nanmax(np.abs(z[final] - params["altitude_m"])) < 1e-9


def test_free_altitudes_leave_the_plane_from_a_1e_9_m_perturbation(failure_run):
    """The saddle of Eq. (3.119) in R^3 (tests/test_uav_model.py) in the run: from the level state of the four
    flying UAVs just after the failure, raise one UAV by 1e-9 m and integrate every z (altitude_mode free).
    The perturbation grows at the linearized rate (0.925/s, from 1e-9 m to 0.1 m in ~20 s) and the formation
    leaves the plane by more than 0.1 m at the end of matlab_2; the level integration from the same
    unperturbed state stays level and reproduces the run."""
    params, result, _ = failure_run
    settings = tracking_from_params(params)
    t0, pos, vel = flying_state(result, params["failures"][0]["time_s"])
    end = params["duration_s"]
    level_pos, _ = propagate(settings, t0, end, pos, vel)
    assert np.ptp(level_pos[:, 2]) == 0.0
    assert np.allclose(level_pos, result.arrays["pos"][-1][result.arrays["active"][-1]], atol=1e-9)
    free = dataclasses.replace(settings, altitude_mode="free")
    pos[0, 2] += 1e-9
    free_pos, _ = propagate(free, t0, end, pos, vel)
    assert np.ptp(free_pos[:, 2]) > 0.1
    # growth of the z spread over [t0 + 6, t0 + 16] s, once the formation has reconverged in the plane and the
    # spread is the unstable mode's (still linear: 1e-7 to 1e-3 m): the eigenvalue of the square, 0.92527/s
    early, _ = propagate(free, t0, t0 + 6.0, pos, vel)
    late, _ = propagate(free, t0, t0 + 16.0, pos, vel)
    assert np.log(np.ptp(late[:, 2]) / np.ptp(early[:, 2])) / 10.0 == pytest.approx(0.925, abs=0.01)
    with pytest.raises(ValueError, match="altitude_mode level needs every UAV at one altitude"):
        propagate(settings, t0, end, pos, vel)


def test_level_and_free_agree_where_the_plane_is_not_a_saddle(config):
    """Three UAVs (the triangle has only neutral tilts, tests/test_uav_model.py): the level and the free 3-D
    integration are the same solution, to the integrator's tolerance (rtol 1e-11: 1e-9 m leaves a margin)."""
    params = scenario_params(config, "uav", "matlab_1")
    params["duration_s"] = 30.0
    level = run_tracking(params).arrays["pos"]
    free = run_tracking({**params, "altitude_mode": "free"}).arrays["pos"]
    assert np.max(np.abs(level - free)) < 1e-9


def test_state_layouts_round_trip():
    """pack_state / unpack_states: free keeps every z, level one common z and z' (Eq. 3.114's state)."""
    rng = np.random.default_rng(3)
    pos, vel = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    y = pack_state(pos, vel, 0.5, "free")
    back = unpack_states(y, 4, "free")
    assert np.array_equal(back[0], pos) and np.array_equal(back[1], vel) and back[2] == 0.5
    pos[:, 2], vel[:, 2] = 1.25, -0.5
    y = pack_state(pos, vel, 0.5, "level")
    assert y.size == 4 * 4 + 3
    back = unpack_states(np.stack([y, y]), 4, "level")
    assert np.array_equal(back[0][1], pos) and np.array_equal(back[1][1], vel) and np.all(back[2] == 0.5)
    pos[2, 2] += 1e-15
    with pytest.raises(ValueError, match="one altitude"):
        pack_state(pos, vel, 0.5, "level")


def test_unknown_altitude_mode_is_rejected(config):
    from mamp.repro.errors import ParameterError

    with pytest.raises(ParameterError, match="altitude_mode must be one of"):
        tracking_from_params({**scenario_params(config, "uav", "matlab_1"), "altitude_mode": "planar"})
