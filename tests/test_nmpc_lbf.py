"""Sec. 3.5 study (NMPC-LBF): decentralization, determinism, the CBC in the NLP, safety recomputed from the
trajectories, Proposition 1's proof checked on numbers, and bad input."""

import dataclasses
import inspect

import casadi as ca
import numpy as np
import pytest

from mamp.nmpc.learned import LearnedBarrierCbc, field_gradient, glorot_weights, label_field, mlp_numpy
from mamp.nmpc.ocp import build
from mamp.nmpc_lbf.controller import ControllerSettings, LbfController, controller_settings, ocp_spec
from mamp.nmpc_lbf.settings import lbf_from_params
from mamp.nmpc_lbf.simulation import clearances, learned_cbc_between_samples, simulate_lbf
from mamp.repro.config import load_config
from mamp.repro.errors import ParameterError
from mamp.robots.lidar import scan
from mamp.robots.unicycle import offset_rhs, offset_stepper

SCENARIOS = load_config()["nmpc_lbf"]["scenarios"]


def quick(name="sc1", **changes):
    """A scenario cut to a few steps with a small scan (seconds of CPU)."""
    params = {**SCENARIOS[name], "max_duration_s": 0.4, "lidar_rays": 24, "n_samples": 20, "initial_epochs": 30,
              "heldout_points": 40, **changes}
    return lbf_from_params(params)


@pytest.mark.parametrize("name", [n for n, p in SCENARIOS.items() if p["kind"] == "lbf"])
def test_every_scenario_builds_its_settings(name):
    s = lbf_from_params(SCENARIOS[name])
    assert s.n_robots == len(SCENARIOS[name]["goals"])


def test_scenario_1_uses_the_six_obstacle_ring_of_sec_3_2():
    obstacles = np.array(SCENARIOS["sc1"]["obstacles"])
    assert len(obstacles) == 6
    np.testing.assert_allclose(np.hypot(obstacles[:, 0], obstacles[:, 1]), 1.2, atol=1e-4)
    np.testing.assert_allclose(obstacles[:, 2], 0.2)
    assert np.all(obstacles[:, 3:] == 0)
    assert SCENARIOS["sc1"]["goals"][0][:2] == [0.0, 0.0]


def test_scenario_4_obstacle_moves_along_the_robot_faster_than_v_max():
    p = SCENARIOS["sc4"]
    start, goal, obstacle = np.array(p["starts"][0]), np.array(p["goals"][0]), np.array(p["obstacles"][0])
    heading = (goal[:2] - start[:2]) / np.linalg.norm(goal[:2] - start[:2])
    velocity = obstacle[3:5]
    assert np.linalg.norm(velocity) > p["v_max_mps"]
    assert velocity @ heading == pytest.approx(np.linalg.norm(velocity))     # aligned with the robot's way
    assert (start[:2] - obstacle[:2]) @ heading > 0                           # coming from behind


# --------------------------------------------------------------------------- decentralization

def test_a_controller_is_given_nothing_of_the_world():
    """Structural: the controller's settings hold no obstacle, start or other robot; a step takes scan and pose."""
    fields = {f.name for f in dataclasses.fields(ControllerSettings)}
    assert not fields & {"obstacles", "starts", "goals", "n_robots", "robot_radius_m"}
    assert list(inspect.signature(LbfController.step).parameters) == ["self", "scan", "pose"]
    assert list(inspect.signature(LbfController.__init__).parameters) == ["self", "settings", "goal", "seed", "nlp"]


def test_what_the_lidar_cannot_see_does_not_change_a_robot_s_inputs():
    """Two worlds that differ only beyond the LiDAR's range (and behind an obstacle) give the same inputs."""
    s = quick()
    c = controller_settings(s)
    near = np.array([[1.0392, 0.6, 0.2], [0.0, 1.2, 0.2]])
    far = np.vstack([near, [[-2.8, -2.8, 0.3], [-0.3, 0.55, 0.05]]])   # out of range; hidden behind obstacle 1
    runs = []
    for world in (near, far):
        robot = LbfController(c, np.array(s.goals[0]), seed=0)
        x, us = np.array(s.starts[0]), []
        for _ in range(4):
            rec = robot.step(scan(x, c.lidar, world[:, :2], world[:, 2]), x)
            us.append(rec.u)
            x = x + s.ts_s * offset_rhs(x, rec.u, s.offset_m)
        runs.append(np.array(us))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_two_robots_learn_their_own_networks():
    """In a multi-robot run every robot has its own weights (no shared learner)."""
    s = quick("sc2", max_duration_s=0.2)
    result = simulate_lbf(s)
    w = result.arrays["snapshots"][0]
    assert w.shape[0] == 4
    assert not np.array_equal(w[0], w[1])


# --------------------------------------------------------------------------- determinism and the NLP

def test_two_runs_give_identical_trajectories():
    """Seeded, single-threaded training and a deterministic solver: the same plant trajectory, bit for bit."""
    s = quick(max_duration_s=0.3, baseline=False)
    a, b = simulate_lbf(s), simulate_lbf(s)
    np.testing.assert_array_equal(a.arrays["states"], b.arrays["states"])
    np.testing.assert_array_equal(a.arrays["snapshots"], b.arrays["snapshots"])


def test_the_nlp_s_cbc_rows_are_grad_h_hat_f_plus_beta_h_hat():
    """The CBC rows of the built NLP equal Eq. 3.105 evaluated by NumPy at arbitrary states, inputs and weights."""
    s = quick()
    c = controller_settings(s)
    spec = ocp_spec(c, LearnedBarrierCbc(c.layout))
    t = build(spec)
    g = ca.Function("g", [t.nlp["x"], t.nlp["p"]], [t.nlp["g"]])
    rng = np.random.default_rng(1)
    X = rng.uniform(-1, 1, (3, spec.horizon + 1))
    U = rng.uniform(-0.2, 0.2, (2, spec.horizon))
    weights = glorot_weights(c.layout, 3) + rng.normal(0, 0.1, c.layout.n_weights)
    beta = 0.15
    p = t.parameter_vector({"x0": X[:, 0], "x_ref": np.zeros(3), "beta": np.array([beta]), "mlp_weights": weights})
    rows = np.asarray(g(t.pack_guess(X, U), p)).ravel()[-spec.horizon:]
    h, grad = mlp_numpy(c.layout, weights, X[:2, :-1].T)
    f = offset_rhs(X[:, :-1].T, U.T, s.offset_m)[:, :2]
    np.testing.assert_allclose(rows, np.sum(grad * f, axis=1) + beta * h, rtol=1e-10, atol=1e-12)


# --------------------------------------------------------------------------- safety recomputed

@pytest.fixture(scope="module")
def short_run():
    s = quick(max_duration_s=1.0)
    return s, simulate_lbf(s)


def test_clearance_recomputed_from_the_trajectory_table(short_run):
    s, result = short_run
    traj = result.trajectory
    obstacles = s.obstacle_array
    worst = min(clearances(group[["x", "y"]].to_numpy(), obstacles, t, s.robot_radius_m)[0]
                for t, group in traj.groupby("t"))
    assert worst == pytest.approx(result.metrics["min_clearance_at_samples_m"], abs=1e-12)
    assert result.metrics["min_clearance_m"] <= worst + 1e-12       # between samples is never above at samples


def test_the_learned_cbc_metric_is_the_network_at_the_measured_pose(short_run):
    s, result = short_run
    a = result.arrays
    k = int(a["snapshot_steps"][-1])
    pose, u = a["states"][k, 0], a["inputs"][k, 0]
    h, grad = mlp_numpy(s.layout, a["snapshots"][-1, 0], pose[None, :2])
    value = grad[0] @ offset_rhs(pose, u, s.offset_m)[:2] + s.beta * h[0]
    assert value == pytest.approx(a["cbc_applied"][k, 0], abs=1e-12)


def test_a_stopped_robot_stays_where_it_stopped():
    s = quick(goals=[[1.70, 0.45, 3.14159]], max_duration_s=1.0, baseline=False)   # starts 5 cm from its goal
    result = simulate_lbf(s)
    assert result.metrics["all_reached"] and result.metrics["steps"] == 0
    np.testing.assert_array_equal(result.arrays["states"][-1], result.arrays["states"][0])


# --------------------------------------------------------------------------- Proposition 1 (Sec. 3.5.4)

@pytest.mark.evidence("closed_form")
def test_condition_3_107_does_not_give_3_112():
    """The step (3.110)-(3.112) of the proof fails on plain numbers: (3.107) holds and (3.112) does not.

    With e_grad^T f = -||e_grad|| ||f|| (the error points against the motion), |e_h| = sigma_h and e_h > 0,
    (3.107) reads beta <= ||e_grad|| ||f|| / sigma_h, while (3.112) needs ||e_grad|| ||f|| <= beta e_h, i.e.
    beta >= ||e_grad|| ||f|| / sigma_h: both hold only at equality.
    """
    e_grad, f, e_h = np.array([-0.3, 0.0]), np.array([0.2, 0.0]), 0.5
    sigma_h = abs(e_h)
    beta = 0.5 * np.linalg.norm(e_grad) * np.linalg.norm(f) / sigma_h
    assert beta <= np.linalg.norm(e_grad) * np.linalg.norm(f) / sigma_h          # (3.107)
    assert e_grad @ f + beta * e_h < 0                                             # (3.112) fails



@pytest.mark.evidence("closed_form")
def test_proposition_1_has_a_counterexample():
    """(3.107) and the learned CBC hold, |e_h| <= sigma_h, and the true CBC (3.98) fails: h = h_hat + e_h and
    grad h = grad h_hat + e_grad (Eq. 3.106), the robot moving with f towards the obstacle the network misses."""
    f = np.array([0.2, 0.0])
    h_hat, grad_hat = 0.1, np.array([0.1, 0.0])           # the network: safe and rising along f
    e_h, e_grad = -0.05, np.array([-0.5, 0.0])            # the truth: closer and falling along f
    sigma_h, beta = 0.05, 0.2
    assert abs(e_h) <= sigma_h
    assert beta <= np.linalg.norm(e_grad) * np.linalg.norm(f) / sigma_h          # (3.107): 0.2 <= 2
    assert grad_hat @ f + beta * h_hat >= 0                                        # learned CBC
    assert (grad_hat + e_grad) @ f + beta * (h_hat + e_h) < 0                      # true CBC fails


def test_cauchy_schwarz_runs_against_the_second_inequality_of_3_110():
    """(3.110) claims ||e_grad|| ||f|| / sigma_h <= |e_grad^T f| / |e_h|; with |e_h| = sigma_h it needs
    ||e_grad|| ||f|| <= |e_grad^T f|, the reverse of Cauchy-Schwarz (strict unless e_grad and f are parallel)."""
    rng = np.random.default_rng(0)
    e_grad, f = rng.normal(size=(200, 2)), rng.normal(size=(200, 2))
    lhs = np.linalg.norm(e_grad, axis=1) * np.linalg.norm(f, axis=1)
    rhs = np.abs(np.sum(e_grad * f, axis=1))
    assert np.all(lhs >= rhs - 1e-12) and np.mean(lhs > rhs + 1e-9) > 0.99


def test_eq_3_101_marks_the_end_of_every_empty_ray_unsafe():
    """A ray without a return reads d_max, so Eq. 3.101 puts an unsafe band at the edge of the range (errata)."""
    origin = np.zeros(3)
    ring = np.array([[1.45, 0.0], [0.0, 1.45], [-0.5, 0.0], [0.0, 0.2]])
    h = label_field(ring[:2], origin, np.zeros((0, 2)), np.zeros(0), 1.5, 0.2)
    assert np.all(h < 0)                                # 5 cm inside the range, no obstacle anywhere
    assert np.all(label_field(ring[2:], origin, np.zeros((0, 2)), np.zeros(0), 1.5, 0.2) > 0)


# --------------------------------------------------------------------------- bad input

@pytest.mark.parametrize("changes, message", [
    ({"lidar_rays": 0}, "lidar_rays"),
    ({"lidar_range_m": 0.2}, "delta_m"),
    ({"goals": [[1.0392, 0.6, 0.0]]}, "inside obstacle"),
    ({"beta": 0.0}, "beta"),
    ({"beta": -0.1}, "beta"),
    ({"hidden": []}, "hidden"),
    ({"delta_m": 0.1}, "robot_radius_m"),
    ({"starts": [[1.0, 0.5, 0.0]]}, "inside obstacle"),
    ({"label": "squared"}, "label"),
])
def test_bad_input_is_named_before_the_loop(changes, message):
    with pytest.raises(ParameterError, match=message):
        lbf_from_params({**SCENARIOS["sc1"], **changes})


def test_eq_3_101_jumps_across_an_obstacle_s_silhouette():
    """Across the edge of an obstacle's shadow the label field jumps from |d - d_obs| - delta to |d - d_max| -
    delta, so a continuous network's largest error near the edge is at least half the jump: above delta."""
    origin = np.zeros(3)
    centre, radius, d_max, delta = np.array([[0.8, 0.0]]), np.array([0.2]), 1.5, 0.2
    edge = np.arcsin(0.2 / 0.8)                           # the tangent ray's angle
    rho = 0.3                                             # a point in front of the obstacle, on either side of the edge
    inside = rho * np.array([[np.cos(edge - 1e-6), np.sin(edge - 1e-6)]])
    outside = rho * np.array([[np.cos(edge + 1e-6), np.sin(edge + 1e-6)]])
    jump = float(label_field(outside, origin, centre, radius, d_max, delta)[0]
                 - label_field(inside, origin, centre, radius, d_max, delta)[0])
    assert jump / 2 > delta                               # so sigma_h = max |e_h| > delta near every silhouette
    assert jump == pytest.approx((d_max - rho) - (np.sqrt(0.8 ** 2 - 0.2 ** 2) - rho), abs=1e-3)


def test_eq_3_101_learned_at_the_sensor_does_not_see_a_near_obstacle():
    """The mechanism of the collisions of scenarios 2-3: Eq. 3.101's labels meet at the sensor, where the rays to
    a near obstacle (labels < 0 within delta of it) alternate with empty rays (labels near d_max - delta). Trained
    as configured (36 rays, S = 50, 500 + 20 full-batch epochs), the network's value at the robot and one step
    towards an obstacle 0.1 m away (inside the unsafe band) is positive, while the truth on that ray is negative:
    the CBC at X(0) and X(1) allows approaching, so the plan does not hold the robot off the surface.

    The predicate is the sign the CBC reads (learned > 0 where the truth is < -0.09), for five initialisations:
    the value itself moves with the CPU's kernels (seed 0: 0.174 at X(1) with AVX2 kernels, above 0.2 with
    AVX-512), its sign does not (seeds 0-4: 0.17 to 1.0 at X(1) on AVX2)."""
    p = SCENARIOS["sc2"]
    s = lbf_from_params(p)
    c = controller_settings(s)
    centre, radius = np.array([[0.1 + 0.12, 0.0]]), np.array([0.12])           # surface 0.1 m ahead
    sc = scan(np.zeros(3), c.lidar, centre, radius)
    from mamp.nmpc.learned import BarrierLearner, training_set
    x, h = training_set(sc, c.sampling)
    step = s.v_max_mps * s.ts_s                         # X(1) at full speed: 1 cm towards the obstacle
    towards = np.array([[1e-6, 0.0], [step, 0.0]])
    truth = label_field(towards, np.zeros(3), centre, radius, c.lidar.range_m, c.delta_m)
    assert np.all(truth < -0.09)                        # Eq. 3.101 on the obstacle's ray: unsafe
    for seed in range(5):
        learner = BarrierLearner(c.layout, c.learning_rate, c.batch_size, seed=seed, dtype=c.dtype)
        learner.fit(x, h, c.initial_epochs + c.epochs_per_step)
        learned, _ = learner.value_and_gradient(towards)
        assert np.all(learned > 0.0), (seed, learned)   # the learned barrier at X(0) and X(1): safe


@pytest.mark.evidence("closed_form")
@pytest.mark.parametrize("offset", [0.13, 0.17, 0.2, 0.22])
def test_the_exact_eq_3_101_field_lets_a_disc_robot_pass_obliquely_into_an_obstacle_from_a_safe_start(offset):
    """Eq. 3.101 makes a sample unsafe only on a ray that returns: it has no sideways margin. A robot (disc of
    0.105 m about its sensor, as configured) drives straight at v_max on a line passing ``offset`` from the centre
    of sc2's obstacle (radius 0.12 m): the line misses the obstacle (offset > 0.12) but not the robot's disc
    (offset < 0.225), so the run ends in contact. It starts 1 m away, clear. At every step before contact, the
    exact, noise-free field of the scan from the robot's pose (no learning at all) is positive at every predicted
    point of Sec. 3.5.2's horizon, and the CBC of Eq. 3.98 with that exact field holds along the plan at beta (the
    points lie on the ray straight ahead, which returns nothing): the method's barrier permits the collision.
    Scenarios 2-3's robots meet their obstacles this way (Eq. 3.101's failure, not the network's). The nearest-return
    label (the repair, beyond the dissertation) is negative on that plan before contact."""
    s = lbf_from_params(SCENARIOS["sc2"])
    c = controller_settings(s)
    centre, radius = np.array([[0.0, 0.0]]), np.array([0.12])
    contact = s.robot_radius_m + radius[0]
    v, dt = s.v_max_mps, s.ts_s
    x_start = -1.0
    assert np.hypot(x_start, offset) > contact                                  # a safe start
    positions = np.column_stack([np.arange(x_start, 0.0 + 1e-9, v * dt), np.full(int(round(-x_start / (v * dt))) + 1, offset)])
    before = np.hypot(positions[:, 0], offset) > contact
    assert not before[-1] and before[0]                                          # the straight run ends in contact
    for p in positions[before]:
        pose = np.array([p[0], p[1], 0.0])
        plan = p + np.arange(1, s.horizon + 1)[:, None] * np.array([v * dt, 0.0])

        def field(points, pose=pose):
            return label_field(points, pose, centre, radius, c.lidar.range_m, c.delta_m)

        h = field(plan)
        assert np.all(h > 0.2), (p, h.min())                                    # safe by Eq. 3.101, everywhere ahead
        cbc = field_gradient(field, plan) @ np.array([v, 0.0]) + s.beta * h      # Eq. 3.98, f = (v, 0)
        assert np.all(cbc >= 0), (p, cbc.min())
    last = np.array([*positions[before][-1], 0.0])                                # the repair's field sees it
    nearest = label_field(last[:2] + np.arange(1, s.horizon + 1)[:, None] * np.array([v * dt, 0.0]), last, centre,
                          radius, c.lidar.range_m, c.delta_m, "nearest_return")
    assert nearest.min() < 0


def test_the_configured_network_cannot_fit_eq_3_101_to_delta_over_2_rms():
    """The RMS error of a network trained as configured (500 + 20 epochs on one scan of scenario 1's start) on
    held-out points of Eq. 3.101's field exceeds delta / 2: the field's jumps at every shadow edge and its kinks at
    every return are wider than the 36 rays resolve and sharper than the tanh network follows."""
    s = lbf_from_params(SCENARIOS["sc1"])
    c = controller_settings(s)
    obstacles = s.obstacle_array
    pose = np.array(s.starts[0])
    sc = scan(pose, c.lidar, obstacles[:, :2], obstacles[:, 2])
    from mamp.nmpc.learned import BarrierLearner, training_set
    x, h = training_set(sc, c.sampling)
    learner = BarrierLearner(c.layout, c.learning_rate, c.batch_size, seed=0, dtype=c.dtype)
    learner.fit(x, h, c.initial_epochs + c.epochs_per_step)
    rng = np.random.default_rng(5)
    angle, rho = rng.uniform(0, 2 * np.pi, 2000), rng.uniform(0, c.lidar.range_m, 2000)
    points = pose[:2] + rho[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    truth = label_field(points, pose, obstacles[:, :2], obstacles[:, 2], c.lidar.range_m, c.delta_m)
    learned, _ = learner.value_and_gradient(points)
    train_rms = np.sqrt(np.mean((learner.value_and_gradient(x)[0] - h) ** 2))
    rms = np.sqrt(np.mean((learned - truth) ** 2))
    assert rms > c.delta_m / 2 > train_rms / 2          # held out: above delta / 2, worse than on the samples


def test_a_failed_solve_applies_the_previous_plan_whatever_the_new_cbc():
    """The engine's fallback (a failed or capped solve applies the previous plan's next input) is not checked
    against the new network's CBC: with a network that is -1 everywhere (the CBC row is -beta < 0, infeasible)
    the step fails, applies the old plan's input and violates the new CBC by beta."""
    from mamp.nmpc_lbf.controller import learned_nlp
    s = quick()
    c = controller_settings(s)
    nlp = learned_nlp(c)
    x0 = np.array(s.starts[0])
    good = glorot_weights(c.layout, 0)
    first = nlp.solve(x0[None], {"x_ref": np.zeros(3), "beta": np.array([c.beta]), "mlp_weights": good})
    assert first.success
    unsafe = np.zeros(c.layout.n_weights)
    unsafe[-1] = -1.0                                   # the output bias: h_hat = -1, grad h_hat = 0 everywhere
    second = nlp.solve(x0[None], {"x_ref": np.zeros(3), "beta": np.array([c.beta]), "mlp_weights": unsafe})
    assert not second.success and second.fallback
    np.testing.assert_allclose(second.u[0], first.U[1, 0])
    h, grad = mlp_numpy(c.layout, unsafe, x0[None, :2])
    assert grad[0] @ offset_rhs(x0, second.u[0], s.offset_m)[:2] + c.beta * h[0] == pytest.approx(-c.beta)


def test_the_nlp_is_built_once_per_run_not_per_step(monkeypatch):
    """The network's weights are NLP parameters: one build for the learned NLP (shared by the robots, each with its
    own warm start) and one for the baseline, however many steps and robots."""
    import mamp.nmpc_lbf.controller as controller
    builds = []
    real = controller.NmpcController

    def counting(*args, **kwargs):
        builds.append(1)
        return real(*args, **kwargs)
    monkeypatch.setattr(controller, "NmpcController", counting)
    result = simulate_lbf(quick("sc2", max_duration_s=0.25))
    assert result.metrics["steps"] == 4 * 5
    assert len(builds) == 2


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_learned_cbc_between_samples_starts_at_the_nlps_row_and_follows_the_plant(seed):
    """With one piece (S = 1) it is the k = 0 row, grad h_hat . f + beta h_hat at X(0); with S pieces it is the
    smallest value at the plant's poses under the held input, each recomputed here by hand."""
    s = quick()
    weights = glorot_weights(s.layout, seed)
    pose, u = np.array([0.3, -0.2, 0.7]), np.array([0.15, 0.8])
    stepper = offset_stepper(s.offset_m, s.plant)
    h0, g0 = mlp_numpy(s.layout, weights, pose[None, :2])
    row = float(g0[0] @ offset_rhs(pose, u, s.offset_m)[:2] + s.beta * h0[0])
    assert learned_cbc_between_samples(dataclasses.replace(s, substeps=1), weights, pose, u, stepper) == \
        pytest.approx(row, abs=1e-12)
    values, x = [row], pose[None].copy()
    for _ in range(s.substeps - 1):
        x = stepper(x, u[None], s.ts_s / s.substeps)
        h, g = mlp_numpy(s.layout, weights, x[:, :2])
        values.append(float(g[0] @ offset_rhs(x[0], u, s.offset_m)[:2] + s.beta * h[0]))
    assert learned_cbc_between_samples(s, weights, pose, u, stepper) == pytest.approx(min(values), abs=1e-12)


def test_baseline_curves_that_coincide_are_drawn_once_and_labelled_for_every_robot_they_cover():
    from mamp.nmpc_lbf.figures import coincident_groups

    t = np.linspace(0, 1, 50)
    curves = np.column_stack([t, t + 2e-4, 1 - t, 1 - t, t ** 2])
    assert coincident_groups(curves, 1e-3) == [(0, (0, 1)), (2, (2, 3)), (4, (4,))]
    assert coincident_groups(curves, 1e-5) == [(0, (0,)), (1, (1,)), (2, (2, 3)), (4, (4,))]


@pytest.mark.evidence("closed_form")
def test_eq_3_101_jumps_between_neighbouring_rays_at_the_sensor_so_a_fitted_barrier_is_steep_where_the_robot_is():
    """Why the learned CBC fails between samples on solved steps (scenario 2): at the sensor, where the robot is, the
    labels of a ray that returns at D (|rho - D| - delta, about D - delta) and of its empty neighbour (d_max - rho -
    delta) differ by about d_max - D. At rho = 1 cm (one step at v_max) neighbouring rays are rho 2 pi / R = 1.7 mm
    apart, so a barrier within sigma of the labels on both rays changes by at least d_max - D - 2 sigma across 1.7 mm:
    its gradient there exceeds 400 for sc2's obstacle 0.3 m away, and grad h . f at 0.2 m/s exceeds 80 m/s, far beyond
    beta h <= beta (d_max - delta) = 0.26. The CBC the NLP imposes at the sample (k = 0) says nothing about the rest
    of the interval, and a held input sweeps the robot across such rays."""
    s = lbf_from_params(SCENARIOS["sc2"])
    c = controller_settings(s)
    d_max, delta, n_rays = c.lidar.range_m, c.delta_m, c.lidar.n_rays
    centre, radius = np.array([[0.3 + 0.12, 0.0]]), np.array([0.12])          # surface 0.3 m ahead on ray 0
    sc = scan(np.zeros(3), c.lidar, centre, radius)
    empty = int(np.flatnonzero(~sc.hits)[0])
    hit = empty - 1                                                              # the last ray that returns
    rho = s.v_max_mps * s.ts_s                                                   # one step: 1 cm
    directions = sc.directions
    points = rho * directions[[hit, empty]]
    h = label_field(points, np.zeros(3), centre, radius, d_max, delta)
    jump = float(h[1] - h[0])
    assert sc.hits[hit] and jump == pytest.approx(d_max - sc.ranges[hit], abs=1e-9)        # d_max - D
    spacing = float(np.linalg.norm(points[1] - points[0]))
    assert spacing <= rho * 2 * np.pi / n_rays + 1e-12
    sigma = 0.1                                                                  # a barrier 0.1-close to the labels
    gradient = (jump - 2 * sigma) / spacing
    assert gradient > 400 and gradient * s.v_max_mps > 80 > s.beta * (d_max - delta)
