"""The author's Sec. 3.5 script replayed (mamp.nmpc_lbf.author): each defect switch, the script's sampler test for
test, the tanh output layer, the odometry heading and the order of operations; and the evidence of the causes that
rest on the author's code (``@pytest.mark.evidence("author_code")``)."""

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc.learned import (BarrierLearner, MlpLayout, glorot_weights, label_field, linspace_ray_angles,
                               mlp_casadi, mlp_numpy, script_training_set)
from mamp.nmpc_lbf import author as A
from mamp.repro.config import load_config
from mamp.repro.errors import ParameterError
from mamp.robots.lidar import LidarSpec, scan
from mamp.robots.unicycle import wrap_angle

SCENARIOS = load_config()["nmpc_lbf"]["scenarios"]
D_MAX, B = 1.5, 0.15

ranges_strategy = st.lists(st.floats(0.0, D_MAX), min_size=2, max_size=12)


def _sample(ranges, **switches):
    ranges = np.asarray(ranges, dtype=float)
    angles = 2 * np.pi * np.arange(ranges.size) / ranges.size
    return script_training_set(np.zeros(3), ranges, angles, D_MAX, 50, B, **switches)


# --------------------------------------------------------------------------- the sampler's switches

@settings(max_examples=60, deadline=None)
@given(ranges_strategy)
def test_the_script_s_safe_test_labels_nothing_safe(ranges):
    """``Ds < d - b and Ds > d + b`` has no solution: no sample is safe, every label lies in (-2b, 0)."""
    out = _sample(ranges)
    assert not out.safe.any()
    assert np.all(out.h < 0) and np.all(out.h > -2 * B)
    np.testing.assert_allclose(out.h, np.minimum(ranges, D_MAX)[out.ray] - B - out.distance)


@settings(max_examples=60, deadline=None)
@given(ranges_strategy)
def test_with_the_safe_test_fixed_samples_off_the_band_are_labelled_safe(ranges):
    """``either_side``: every grid sample outside [d - b, d + b] passes the safe test, those beyond the return
    included (labelled d - b - Ds, below -2b there), those before it positive; the band is unchanged."""
    fixed, published = _sample(ranges, safe_test="either_side"), _sample(ranges)
    d = np.asarray(ranges)[fixed.ray]
    beyond = fixed.safe & (fixed.distance > d + B)
    before = fixed.safe & (fixed.distance < d - B)
    assert np.all(fixed.safe == (beyond | before))
    assert np.all(fixed.h[before] > 0) and np.all(fixed.h[beyond] < -2 * B)
    assert (~fixed.safe).sum() == len(published.h)
    grid = np.linspace(0, D_MAX, 50)
    expected_beyond = sum(int(np.sum(grid > r + B)) for r in ranges)
    assert beyond.sum() == expected_beyond


def test_a_ray_beyond_its_band_is_labelled_safe_only_with_the_fix():
    """One ray returning at 0.5 m: as published no sample beyond 0.65 m; fixed, the samples out to d_max are."""
    published, fixed = _sample([0.5, 0.5]), _sample([0.5, 0.5], safe_test="either_side")
    assert published.distance.max() < 0.65 and not published.safe.any()
    assert fixed.safe[fixed.distance > 0.65].all() and fixed.distance.max() == pytest.approx(D_MAX)


def test_empty_rays_make_a_ring_of_unsafe_labels_at_the_edge_of_the_range():
    """An empty ray reads d_max: its kept samples lie in (d_max - b, d_max], labels in (-b, 0]; dropped, none."""
    ring = _sample([D_MAX, D_MAX, D_MAX])
    assert ring.distance.min() > D_MAX - B and ring.distance.max() == pytest.approx(D_MAX)
    assert np.all(ring.h <= 0) and np.all(ring.h > -B)
    assert _sample([D_MAX, D_MAX, D_MAX], empty_rays="dropped").h.size == 0
    mixed = _sample([0.6, D_MAX], empty_rays="dropped")
    assert set(mixed.ray) == {0}


def test_linspace_counts_angle_zero_twice():
    """linspace(0, 2 pi, 72): 72 angles, 71 directions, spacing 2 pi / 71; the sensor's 72 are all distinct."""
    angles = linspace_ray_angles(72)
    assert angles.size == 72 and angles[0] == 0.0 and angles[-1] == pytest.approx(2 * np.pi)
    np.testing.assert_allclose(np.diff(angles), 2 * np.pi / 71)
    directions = np.round(np.column_stack([np.cos(angles), np.sin(angles)]), 9)
    assert len(np.unique(directions, axis=0)) == 71
    sensor = LidarSpec(72, D_MAX).angles
    assert len(np.unique(np.round(np.column_stack([np.cos(sensor), np.sin(sensor)]), 9), axis=0)) == 72
    assert np.max(np.abs(angles - sensor)) == pytest.approx(2 * np.pi * 71 / (71 * 72))    # 5 degrees at r = 71


def test_the_ray_angle_switch_places_samples_along_the_chosen_angles():
    ranges = np.full(8, 0.8)
    scan_angles = 2 * np.pi * np.arange(8) / 8
    for option, angles in (("linspace", linspace_ray_angles(8)), ("scan", scan_angles)):
        out = script_training_set(np.array([0.3, -0.2, 0.4]), ranges, scan_angles, D_MAX, 50, B, ray_angles=option)
        rel = out.x - np.array([0.3, -0.2])
        np.testing.assert_allclose(np.arctan2(rel[:, 1], rel[:, 0]), wrap_angle(0.4 + angles[out.ray]), atol=1e-9)


@pytest.mark.parametrize("changes, message", [
    ({"safe_test": "nand"}, "safe_test must be one of"),
    ({"empty_rays": "ignored"}, "empty_rays must be one of"),
    ({"ray_angles": "uniform"}, "ray_angles must be one of"),
])
def test_a_bad_switch_is_named(changes, message):
    with pytest.raises(ParameterError, match=message):
        _sample([0.5, 0.5], **changes)


# --------------------------------------------------------------------------- network, weights, heading

@settings(max_examples=25, deadline=None)
@given(st.integers(0, 1000), st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3)), min_size=1, max_size=5))
def test_a_tanh_output_layer_agrees_in_numpy_casadi_and_torch(seed, points):
    """Eq. 3.102 as printed (tanh on the output node too, the script's last Dense): |h_hat| < 1 everywhere."""
    layout = MlpLayout((8, 4), output="tanh")
    w = glorot_weights(layout, seed)
    w[-1] = 3.0                                            # a large output bias: an affine head would exceed 1
    p = np.array(points)
    h, grad = mlp_numpy(layout, w, p)
    assert np.all(np.abs(h) < 1)
    x, ws = ca.SX.sym("x", 2), ca.SX.sym("w", layout.n_weights)
    f = ca.Function("f", [x, ws], [mlp_casadi(layout, x, ws), ca.gradient(mlp_casadi(layout, x, ws), x)])
    for row, hv, gv in zip(p, h, grad):
        value, gradient = f(row, w)
        assert float(value) == pytest.approx(hv, abs=1e-12)
        np.testing.assert_allclose(np.asarray(gradient).ravel(), gv, atol=1e-12)
    learner = BarrierLearner(layout, 0.01, None, seed)
    learner.set_weights(w)
    th, tg = learner.value_and_gradient(p)
    np.testing.assert_allclose(th, h, atol=1e-12)
    np.testing.assert_allclose(tg, grad, atol=1e-12)


def test_the_terminal_weight_switch():
    """As published the QF line writes Q: Q = diag(5, 5, 0.05), QF = 0 (no terminal piece); fixed, both as meant."""
    s = A.author_lbf_from_params(SCENARIOS["author_sc1"])
    q, qf = A.effective_weights(s)
    np.testing.assert_array_equal(np.diag(q), [5.0, 5.0, 0.05])
    assert not qf.any()
    fixed = A.author_lbf_from_params({**SCENARIOS["author_sc1"], "terminal_weight": "fixed"})
    q, qf = A.effective_weights(fixed)
    np.testing.assert_array_equal(np.diag(q), [2.5, 2.5, 0.05])
    np.testing.assert_array_equal(np.diag(qf), [5.0, 5.0, 0.05])


@settings(max_examples=200, deadline=None)
@given(st.floats(-20, 20))
def test_the_script_s_heading_is_the_wrapped_heading(theta):
    """2 arcsin(q_z) of the quaternion with q_w >= 0 is the heading wrapped to [-pi, pi]."""
    pose = A.measured_pose(np.array([0.1, 0.2, theta]), "arcsin")
    assert -np.pi - 1e-9 <= pose[2] <= np.pi + 1e-9
    assert np.cos(pose[2]) == pytest.approx(np.cos(theta), abs=1e-6)
    assert np.sin(pose[2]) == pytest.approx(np.sin(theta), abs=1e-6)
    assert A.measured_pose(np.array([0.1, 0.2, theta]), "continuous")[2] == theta


def test_author_sc1_keeps_every_switch_at_the_script_and_sc1_s_problem():
    p = SCENARIOS["author_sc1"]
    assert (p["safe_test"], p["empty_rays"], p["ray_angles"], p["terminal_weight"], p["state_delay"], p["heading"],
            p["on_failure"], p["guess"], p["output"], p["hessian"]) == (
        "as_published", "at_range", "linspace", "as_published", "previous", "arcsin", "iterate", "script", "tanh",
        "exact")
    assert (p["ts_s"], p["horizon"], p["cbc_steps"], p["beta"], p["margin_m"], p["lidar_rays"]) == (
        0.05, 20, 10, 0.1, 0.15, 72)
    assert p["r_diag"] == [0.05, 0.05] and p["hidden"] == [32, 32, 16, 8]
    sc1 = SCENARIOS["sc1"]
    assert p["starts"] == sc1["starts"] and p["goals"] == sc1["goals"] and p["obstacles"] == sc1["obstacles"]


def test_the_script_s_nlp_uses_the_standard_unicycle_and_the_cbc_on_the_first_half():
    s = A.author_lbf_from_params(SCENARIOS["author_sc1"])
    nlp = A.script_nlp(s)
    assert nlp.spec.dynamics.name.startswith("Euler unicycle")
    (piece,) = nlp.spec.constraints
    assert piece.steps == 10 and piece.layout.output == "tanh"
    assert len(nlp.spec.costs) == 1                        # QF = 0: no terminal piece
    assert nlp.config.on_failure == "iterate" and nlp.config.guess == "script"
    assert "hessian_approximation" not in nlp.config.ipopt and nlp.config.ipopt["max_iter"] == 100


# --------------------------------------------------------------------------- the order of operations

def _tiny(**changes):
    params = {**SCENARIOS["author_sc1"], "horizon": 3, "cbc_steps": 1, "hidden": [4], "lidar_rays": 12,
              "initial_samples": 10, "n_samples": 10, "initial_epochs": 1, "epochs_per_step": 1, "max_duration_s": 0.15,
              "heldout_points": 5, "substeps": 1, **changes}
    return A.author_lbf_from_params(params)


@pytest.mark.parametrize("delay", ["previous", "current"])
def test_each_solve_starts_from_the_pose_read_after_the_previous_solve(monkeypatch, delay):
    """The script sets x0 = Xr after the solve: solve k starts from loop k-1's pose (the first from the start);
    ``state_delay="current"`` starts it from loop k's pose, which the samples already use."""
    from mamp.nmpc.solver import NmpcController
    starts = []
    real = NmpcController.solve

    def recording(self, x0, parameters):
        starts.append(np.asarray(x0, dtype=float).ravel().copy())
        return real(self, x0, parameters)
    monkeypatch.setattr(NmpcController, "solve", recording)
    s = _tiny(state_delay=delay)
    result = A.run_author(s)
    states = result.arrays["states"][:, 0]
    assert len(starts) == 3
    expected = [states[0], states[0], states[1]] if delay == "previous" else [states[0], states[1], states[2]]
    for got, want in zip(starts, expected):
        np.testing.assert_allclose(got[:2], want[:2])


def test_the_script_s_stop_test_reads_the_heading():
    """||Xr - x_s|| < 0.1 on the 3-vector: at the goal position with the heading 0.2 rad off, the robot does not stop;
    with the heading on the goal's, it stops at once and publishes zero."""
    goal = [0.0, 0.0, 0.0]
    off = A.run_author(_tiny(starts=[[0.02, 0.0, 0.2]], goals=[goal], max_duration_s=0.05))
    assert np.isnan(off.arrays["stop_at"][0])
    on = A.run_author(_tiny(starts=[[0.02, 0.0, 0.01]], goals=[goal], max_duration_s=0.05))
    assert on.arrays["stop_at"][0] == 0.0 and not np.any(on.arrays["inputs"])


# --------------------------------------------------------------------------- evidence: the author's logic itself

def _sc1_start_scan(sensor_xy=None):
    s = A.author_lbf_from_params(SCENARIOS["author_sc1"])
    obstacles = s.obstacle_array
    pose = np.array(s.starts[0]) if sensor_xy is None else np.array([*sensor_xy, s.starts[0][2]])
    return s, pose, scan(pose, s.lidar, obstacles[:, :2], obstacles[:, 2])


@pytest.fixture(scope="module")
def script_network():
    """The script's first step on sc1's start, its own logic: its sampler (the loop's ns = 50, linspace grid and
    angles, as-published tests, empty rays at d_max), its 2-32-32-16-8-1 tanh network (Glorot start, float32,
    Adam lr 0.01 with Keras' epsilon, full batch) for its 5000 + 30 epochs. No saved run is read."""
    s, pose, sc = _sc1_start_scan()
    smp = script_training_set(pose, sc.ranges, sc.angles, s.lidar_range_m, s.n_samples, s.margin_m)
    learner = BarrierLearner(s.layout, s.learning_rate, None, s.seed, s.dtype, s.adam_epsilon)
    learner.fit(smp.x, smp.h, s.initial_epochs + s.epochs_per_step)
    return s, pose, smp, learner.weights()


def _heldout_errors(s, pose, weights, label, delta, n=2000, seed=7):
    obstacles = s.obstacle_array
    rng = np.random.default_rng(seed)
    angle, rho = rng.uniform(0, 2 * np.pi, n), rng.uniform(0, s.lidar_range_m, n)
    points = pose[:2] + rho[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    truth = label_field(points, pose, obstacles[:, :2], obstacles[:, 2], s.lidar_range_m, delta, label)
    error = truth - mlp_numpy(s.layout, weights, points)[0]
    return float(np.abs(error).max()), float(np.sqrt(np.mean(error ** 2)))


@pytest.mark.evidence("author_code")
def test_the_author_s_learned_barrier_is_far_from_the_true_one(script_network):
    """nmpc_lbf.sc1.sigma_h and .rmse_h on the author's own code: its network, trained by its logic on sc1's start
    scan, misses the true barrier (Eq. 3.101 with delta = 0.2 m, and its own label d_lidar - b - rho as a field)
    by more than delta at its worst and delta / 2 in RMS on held-out points of the sensing disc. Its labels lie
    in (-0.3, 0] only, while either field rises to about d_max - delta off the returns, and both jump across
    every shadow edge."""
    s, pose, smp, weights = script_network
    assert smp.h.max() <= 0 and smp.h.min() > -2 * s.margin_m
    for label, delta in (("eq_3_101", s.delta_m), ("script", s.margin_m)):
        sigma, rms = _heldout_errors(s, pose, weights, label, delta)
        assert sigma > 0.2 and rms > 0.1, (label, sigma, rms)


def test_the_script_s_heading_wraps_at_sc1_s_goal_heading():
    """sc1's goal heading is pi, the edge of 2 arcsin(q_z): a plant heading just past pi reads as -pi + e, and the
    script's cost sees a heading error of 2 pi - e, which it removes by turning a full circle."""
    s = A.author_lbf_from_params(SCENARIOS["author_sc1"])
    goal = np.array(s.goals[0])
    measured = A.measured_pose(np.array([1.0, 0.0, np.pi + 0.1]), "arcsin")
    assert measured[2] == pytest.approx(-np.pi + 0.1)
    assert goal[2] - measured[2] == pytest.approx(2 * np.pi - 0.1)


def test_sc1_s_start_scan_has_63_empty_rays_and_59_from_0p15_m_ahead():
    """The first scan of the replay (72 rays, 1.5 m, from sc1's start) has 63 empty rays; the hand replay's 59 is
    what the same sensor reads from (1.6, 0.45), 0.15 m (sc1's offset a) ahead of sc1's start along its heading."""
    s, _, sc = _sc1_start_scan()
    assert int(np.sum(sc.ranges >= s.lidar_range_m)) == 63
    _, _, ahead = _sc1_start_scan((1.6, 0.45))
    assert int(np.sum(ahead.ranges >= s.lidar_range_m)) == 59
