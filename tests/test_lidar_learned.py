"""The simulated LiDAR, the training data of Eq. (3.100)-(3.101) and the learned barrier (torch and CasADi)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc.learned import (
    BarrierLearner,
    LearnedBarrierCbc,
    MlpLayout,
    SamplingSpec,
    field_gradient,
    glorot_weights,
    label_eq_3_101,
    label_field,
    label_nearest_return,
    mlp_functions,
    mlp_numpy,
    sample_distances,
    sample_positions,
    scan_returns,
    training_set,
)
from mamp.repro.errors import ParameterError
from mamp.robots.lidar import LidarSpec, ray_distances, scan

TEXT = MlpLayout((32, 32, 16, 16, 8))      # Sec. 3.5.2
SCRIPT = MlpLayout((32, 32, 16, 8))        # the author's script


# --------------------------------------------------------------------------- LiDAR

def test_a_ray_towards_a_circle_reads_the_distance_to_its_near_side():
    d = ray_distances(np.zeros(2), np.array([1.0, 0.0]), np.array([[1.0, 0.0]]), np.array([0.25]), 5.0)
    assert d == pytest.approx(0.75, abs=1e-12)


def test_a_ray_away_from_or_past_a_circle_reads_the_range():
    centres, radii = np.array([[1.0, 0.0]]), np.array([0.25])
    assert ray_distances(np.zeros(2), np.array([-1.0, 0.0]), centres, radii, 5.0) == 5.0   # behind the sensor
    assert ray_distances(np.zeros(2), np.array([0.0, 1.0]), centres, radii, 5.0) == 5.0    # passes beside it
    assert ray_distances(np.zeros(2), np.array([1.0, 0.0]), centres, radii, 0.5) == 0.5    # beyond the range


def test_the_nearest_of_several_circles_is_seen_and_a_sensor_inside_reads_zero():
    centres, radii = np.array([[2.0, 0.0], [1.0, 0.0]]), np.array([0.3, 0.1])
    assert ray_distances(np.zeros(2), np.array([1.0, 0.0]), centres, radii, 5.0) == pytest.approx(0.9)
    assert ray_distances(np.array([1.0, 0.05]), np.array([1.0, 0.0]), centres, radii, 5.0) == 0.0


@settings(max_examples=60, deadline=None)
@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(-np.pi, np.pi), st.floats(0.05, 1.0))
def test_every_return_lies_on_a_circle_and_the_segment_before_it_is_free(cx, cy, theta, r):
    """Property: a hit point is on the circle's boundary; no point of the ray before it is inside the circle."""
    centre = np.array([[cx, cy]])
    if np.hypot(cx, cy) <= r:
        return
    spec = LidarSpec(36, 4.0)
    s = scan(np.array([0.0, 0.0, theta]), spec, centre, np.array([r]))
    points = s.directions * s.ranges[:, None]
    hit = s.hits
    np.testing.assert_allclose(np.linalg.norm(points[hit] - centre, axis=1), r, atol=1e-9)
    before = s.directions[:, None, :] * (s.ranges[:, None, None] * np.linspace(0, 0.999, 50)[None, :, None])
    assert np.all(np.linalg.norm(before - centre, axis=-1) >= r - 1e-9)


def test_rays_turn_with_the_heading_and_noise_needs_a_generator():
    spec = LidarSpec(4, 3.0)
    s = scan(np.array([0.0, 0.0, np.pi / 2]), spec, np.array([[0.0, 1.0]]), np.array([0.2]))
    assert s.ranges[0] == pytest.approx(0.8)          # ray 0 points along the heading (+y)
    assert np.all(s.ranges[1:] == 3.0)
    with pytest.raises(ParameterError, match="rng"):
        scan(np.zeros(3), LidarSpec(4, 3.0, 0.01), np.array([[0.0, 1.0]]), np.array([0.2]))
    noisy = scan(np.zeros(3), LidarSpec(8, 3.0, 0.01), np.array([[1.0, 0.0]]), np.array([0.2]),
                 np.random.default_rng(0))
    assert noisy.ranges[0] != pytest.approx(0.8, abs=1e-6) and abs(noisy.ranges[0] - 0.8) < 0.06
    assert np.all(noisy.ranges[~noisy.hits] == 3.0)


@pytest.mark.parametrize("kwargs, message", [
    ({"n_rays": 0, "range_m": 1.0}, "n_rays"),
    ({"n_rays": 8, "range_m": 0.0}, "range_m"),
    ({"n_rays": 8, "range_m": 1.0, "noise_std_m": -0.1}, "noise_std_m"),
])
def test_bad_lidar_parameters_are_named(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        LidarSpec(**kwargs)


# --------------------------------------------------------------------------- data

def test_samples_of_eq_3_100_lie_on_the_rays_at_d_max_s_over_s():
    spec = LidarSpec(8, 1.5)
    s = scan(np.array([0.3, -0.2, 0.7]), spec, np.zeros((0, 2)), np.zeros(0))
    d = sample_distances(1.5, 50)
    assert d[0] == pytest.approx(0.03) and d[-1] == pytest.approx(1.5)
    x = sample_positions(s, d)
    rel = x - s.pose[:2]
    np.testing.assert_allclose(np.linalg.norm(rel, axis=-1), np.broadcast_to(d, (8, 50)), atol=1e-12)
    angles = np.arctan2(rel[..., 1], rel[..., 0])
    expected = (0.7 + spec.angles + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(angles, np.broadcast_to(expected[:, None], (8, 50)), atol=1e-12)


def test_labels_of_eq_3_101_are_negative_exactly_in_the_band_of_half_width_delta():
    d = sample_distances(1.5, 50)
    h = label_eq_3_101(d, np.array([0.9]), 0.2)[0]
    np.testing.assert_array_equal(h < 0, np.abs(d - 0.9) < 0.2)
    assert h.min() == pytest.approx(-0.2, abs=0.03 + 1e-12)


def test_band_sampling_keeps_only_samples_near_returns_with_the_script_label():
    s = scan(np.zeros(3), LidarSpec(36, 1.5), np.array([[1.0, 0.0]]), np.array([0.2]))
    x, h = training_set(s, SamplingSpec(50, 0.15, label="script", sampling="band", band_half_width_m=0.3))
    assert len(x) > 0 and np.all(x[:, 0] > 0)            # only rays that see the obstacle
    assert np.all(np.abs(h + 0.15) <= 0.3 + 1e-9)         # d_lidar - d within the band
    np.testing.assert_allclose(h, label_field(x, np.zeros(2), np.array([[1.0, 0.0]]), np.array([0.2]), 1.5, 0.15,
                                              "script"), atol=1e-9)
    full_x, _ = training_set(s, SamplingSpec(50, 0.2))
    assert len(full_x) == 36 * 50


def test_a_sample_beside_an_obstacle_on_a_ray_that_misses_it_is_safe_by_eq_3_101_and_unsafe_by_the_nearest_return():
    """Eq. 3.101 has no sideways margin: the sample of ray 0 at 0.99 m lies 5 cm below a circle that ray 0 misses,
    so its label is |0.99 - d_max| - delta > 0; its distance to the nearest return is 5 cm plus a chord, below delta."""
    centres, radii = np.array([[1.0, 0.25]]), np.array([0.2])
    s = scan(np.zeros(3), LidarSpec(72, 1.5), centres, radii)
    assert not s.hits[0]
    x101, h101 = training_set(s, SamplingSpec(50, 0.2))
    xnr, hnr = training_set(s, SamplingSpec(50, 0.2, label="nearest_return"))
    np.testing.assert_array_equal(x101, xnr)
    at = np.argmin(np.linalg.norm(xnr - [1.0, 0.0], axis=1))
    assert abs(xnr[at, 1]) < 1e-12 and h101[at] == pytest.approx(abs(xnr[at, 0] - 1.5) - 0.2) and h101[at] > 0 > hnr[at]
    gap = np.linalg.norm(xnr[at] - centres[0]) - radii[0]
    assert gap - 0.2 <= hnr[at] <= gap - 0.2 + 1.5 * np.deg2rad(5)


@given(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(0.05, 0.5))
@settings(max_examples=40, deadline=None)
def test_the_nearest_return_label_is_the_distance_to_the_nearest_return_minus_delta_capped(px, py, delta):
    centres, radii = np.array([[0.6, 0.2], [-0.4, -0.7]]), np.array([0.2, 0.25])
    s = scan(np.array([0.0, 0.0, 0.3]), LidarSpec(36, 1.5), centres, radii)
    returns = scan_returns(s)
    assert len(returns) and np.allclose(np.abs(np.linalg.norm(returns[:, None] - centres, axis=2) - radii).min(axis=1), 0,
                                        atol=1e-9)
    h = label_nearest_return(np.array([px, py]), returns, 1.5, delta)
    assert h == pytest.approx(min(np.linalg.norm(returns - [px, py], axis=1).min() - delta, 1.5 - delta))
    assert label_nearest_return(np.array([px, py]), np.zeros((0, 2)), 1.5, delta) == pytest.approx(1.5 - delta)


def test_the_nearest_return_field_of_dense_rays_lies_at_or_below_the_scan_s_labels_and_within_a_chord():
    """label_field's rays (every 0.5 degrees) include the scan's 36 (every 10 degrees at heading 0): its returns are
    a superset, so its labels are at most the scan's, and at most a chord 2 d_max sin(5 deg) lower."""
    centres, radii = np.array([[0.8, 0.3], [-0.5, -0.9]]), np.array([0.2, 0.3])
    s = scan(np.zeros(3), LidarSpec(36, 1.5), centres, radii)
    x, h = training_set(s, SamplingSpec(50, 0.2, label="nearest_return"))
    field = label_field(x, s.pose, centres, radii, 1.5, 0.2, "nearest_return")
    assert np.all(field <= h + 1e-9) and np.all(h - field <= 2 * 1.5 * np.sin(np.deg2rad(5)))


def test_delta_not_below_the_range_is_rejected():
    s = scan(np.zeros(3), LidarSpec(8, 0.2), np.zeros((0, 2)), np.zeros(0))
    with pytest.raises(ParameterError, match="delta_m"):
        training_set(s, SamplingSpec(10, 0.2))


def test_the_label_field_equals_the_labels_on_the_sample_grid():
    centres, radii = np.array([[0.8, 0.3], [-0.5, -0.9]]), np.array([0.2, 0.3])
    s = scan(np.array([0.1, 0.0, 0.4]), LidarSpec(24, 1.5), centres, radii)
    x, h = training_set(s, SamplingSpec(50, 0.2))
    np.testing.assert_allclose(label_field(x, s.pose, centres, radii, 1.5, 0.2), h, atol=1e-9)


# --------------------------------------------------------------------------- the network

@pytest.mark.parametrize("layout", [TEXT, SCRIPT], ids=["text", "script"])
def test_casadi_network_equals_torch_in_value_and_gradient(layout):
    """The NLP's expression of the network against torch's forward pass and autograd, at random points."""
    learner = BarrierLearner(layout, 0.01, None, seed=3)
    rng = np.random.default_rng(0)
    learner.fit(rng.uniform(-2, 2, (200, 2)), rng.uniform(-0.2, 1.3, 200), epochs=5)   # weights off their start
    points = rng.uniform(-3, 3, (100, 2))
    value, grad = learner.value_and_gradient(points)
    h_fn, g_fn = mlp_functions(layout)
    w = learner.weights()
    hc = np.array(h_fn.map(len(points))(points.T, w)).ravel()
    gc = np.array(g_fn.map(len(points))(points.T, w)).T
    np.testing.assert_allclose(hc, value, rtol=0, atol=1e-12)
    np.testing.assert_allclose(gc, grad, rtol=0, atol=1e-12)
    hn, gn = mlp_numpy(layout, w, points)
    np.testing.assert_allclose(hn, value, atol=1e-12)
    np.testing.assert_allclose(gn, grad, atol=1e-12)


def test_float32_training_gives_the_same_network_to_float32_precision():
    learner = BarrierLearner(TEXT, 0.01, None, seed=1, dtype="float32")
    rng = np.random.default_rng(2)
    learner.fit(rng.uniform(-2, 2, (100, 2)), rng.uniform(-0.2, 1.3, 100), epochs=3)
    points = rng.uniform(-2, 2, (50, 2))
    value, grad = learner.value_and_gradient(points)
    hn, gn = mlp_numpy(TEXT, learner.weights(), points)
    np.testing.assert_allclose(hn, value, atol=1e-5)
    np.testing.assert_allclose(gn, grad, atol=1e-5)


def test_weights_round_trip_and_the_start_is_seeded():
    a, b = BarrierLearner(TEXT, 0.01, None, seed=5), BarrierLearner(TEXT, 0.01, None, seed=5)
    np.testing.assert_array_equal(a.weights(), b.weights())
    np.testing.assert_array_equal(a.weights(), glorot_weights(TEXT, 5))
    assert a.weights().size == TEXT.n_weights == 2 * 32 + 32 + 32 * 32 + 32 + 32 * 16 + 16 + 16 * 16 + 16 + 16 * 8 + 8 + 8 + 1
    w = np.random.default_rng(0).normal(size=TEXT.n_weights)
    a.set_weights(w)
    np.testing.assert_array_equal(a.weights(), w)


def test_training_is_deterministic_and_warm_started():
    rng = np.random.default_rng(4)
    x, h = rng.uniform(-1, 1, (300, 2)), rng.uniform(-0.2, 1.0, 300)
    runs = []
    for _ in range(2):
        learner = BarrierLearner(TEXT, 0.01, 64, seed=0)
        learner.fit(x, h, 10)
        learner.fit(x, h, 10)
        runs.append(learner.weights())
    np.testing.assert_array_equal(runs[0], runs[1])
    # two calls of 10 epochs continue each other (weights, Adam moments, shuffling): one call of 20
    once = BarrierLearner(TEXT, 0.01, 64, seed=0)
    once.fit(x, h, 20)
    np.testing.assert_array_equal(once.weights(), runs[0])
    assert not np.array_equal(runs[0], glorot_weights(TEXT, 0))


def test_a_trained_network_approximates_a_scan_s_labels():
    centres, radii = np.array([[0.8, 0.0]]), np.array([0.2])
    s = scan(np.zeros(3), LidarSpec(36, 1.5), centres, radii)
    x, h = training_set(s, SamplingSpec(50, 0.2))
    learner = BarrierLearner(TEXT, 0.01, None, seed=0)
    learner.fit(x, h, 400)
    value, _ = learner.value_and_gradient(x)
    assert np.sqrt(np.mean((value - h) ** 2)) < 0.1
    # in front of the obstacle the learned barrier falls towards it (its gradient points away from it)
    _, grad = learner.value_and_gradient(np.array([[0.4, 0.0]]))
    assert grad[0, 0] < 0


@pytest.mark.parametrize("kwargs, message", [
    ({"hidden": (32, 16), "n_inputs": 3}, "n_inputs"),
    ({"hidden": ()}, "hidden"),
    ({"hidden": (32, 0)}, "hidden"),
])
def test_bad_network_layouts_are_named(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        MlpLayout(**kwargs)


def test_the_cbc_piece_rejects_a_non_positive_beta_and_several_agents():
    piece = LearnedBarrierCbc(TEXT)
    w = glorot_weights(TEXT, 0)
    with pytest.raises(ParameterError, match="beta"):
        piece.check({"beta": np.array([0.0]), "mlp_weights": w})
    with pytest.raises(ParameterError, match="mlp_weights"):
        piece.check({"beta": np.array([0.1]), "mlp_weights": w[:-1]})
    with pytest.raises(ParameterError, match="form"):
        LearnedBarrierCbc(TEXT, form="implicit")
    assert piece.parameters(1, 10) == {"beta": (1, 1), "mlp_weights": (TEXT.n_weights, 1)}


def test_field_gradient_of_a_linear_field():
    g = field_gradient(lambda p: 2 * p[..., 0] - 3 * p[..., 1], np.zeros((4, 2)))
    np.testing.assert_allclose(g, np.tile([2.0, -3.0], (4, 1)), atol=1e-8)
