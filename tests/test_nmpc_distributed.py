"""Distributed NMPC (mamp.nmpc.distributed): structure, equivalence, safety where it holds and where it does not."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import mamp.nmpc.solver as solver_module
from mamp.nmpc import (EULER_UNICYCLE, EXACT_UNICYCLE, NmpcController, OcpSpec, QuadraticCost, reference_config,
                       run_closed_loop)
from mamp.nmpc.distributed import (COMMIT_TOLERANCE_M, DistributedConfig, DistributedNmpc, NeighbourDistance,
                                   StallDetour, critical_path, intersample_separation, plan_neighbours, reach_slack,
                                   reach_radius, run_distributed)
from mamp.repro.errors import ParameterError
from mamp.robots.unicycle import step_exact

TS, N, V, W = 0.2, 12, 0.22, 2.84


def robot_spec(dynamics=EXACT_UNICYCLE, horizon=N, **changes):
    base = dict(n_agents=1, horizon=horizon, dt=TS,
                costs=(QuadraticCost(np.diag([1.0, 5.0, 0.1]), np.diag([0.5, 0.05])),), dynamics=dynamics,
                state_lower=(-10.0, -10.0, -np.inf), state_upper=(10.0, 10.0, np.inf),
                input_lower=(-V, -W), input_upper=(V, W))
    return OcpSpec(**{**base, **changes})


def run(starts, goals, config, dynamics=EXACT_UNICYCLE, steps=40, horizon=N):
    ctl = DistributedNmpc(len(starts), robot_spec(dynamics, horizon), config, reference_config())
    log = run_distributed(ctl, np.array(starts, dtype=float), [{"x_ref": np.array(g, dtype=float)} for g in goals],
                          steps)
    return ctl, log


def min_distance_between_samples(states, inputs, substeps=40):
    """Smallest distance of any pair, recomputed from the plant (exact unicycle) at substeps of every Ts."""
    best = np.inf
    for k in range(inputs.shape[0]):
        for s in range(substeps + 1):
            x = step_exact(states[k], inputs[k], TS * s / substeps) if s else states[k]
            p = x[:, :2]
            i, j = np.triu_indices(len(p), 1)
            best = min(best, float(np.linalg.norm(p[i] - p[j], axis=1).min()))
    return best


FACE = ([[-0.17, 0.0, 0.0], [0.17, 0.0, np.pi]], [[1.5, 0.0, 0.0], [-1.5, 0.0, np.pi]])   # 0.34 m apart, facing
SWAP = ([[-1.0, -0.1, 0.0], [1.0, 0.1, np.pi]], [[1.0, -0.1, 0.0], [-1.0, 0.1, np.pi]])    # lines 0.2 m apart


# ---- structure ----

def test_the_nlp_is_built_once_and_never_per_step(monkeypatch):
    calls = {"build": 0, "nlpsol": 0}
    real_build, real_nlpsol = solver_module.build, solver_module.ca.nlpsol

    def counting_build(spec):
        calls["build"] += 1
        return real_build(spec)

    def counting_nlpsol(*args, **kwargs):
        calls["nlpsol"] += 1
        return real_nlpsol(*args, **kwargs)

    monkeypatch.setattr(solver_module, "build", counting_build)
    monkeypatch.setattr(solver_module.ca, "nlpsol", counting_nlpsol)
    starts = [[-1.0, 0.0, 0.0], [1.0, 0.05, np.pi], [0.0, -1.0, np.pi / 2]]
    goals = [[1.0, 0.0, 0.0], [-1.0, 0.05, np.pi], [0.0, 1.0, np.pi / 2]]
    ctl, log = run(starts, goals, DistributedConfig(0.3, "jacobi", 2), steps=15)
    built = dict(calls)
    assert built["build"] == 1                               # one NLP for the team (every robot's has one structure)
    assert len(ctl.controllers) == 2 and all(len(row) == 3 for row in ctl.controllers)
    assert len({id(c) for row in ctl.controllers for c in row}) == 6          # a warm-start state per robot and round
    assert len({id(c.solver) for row in ctl.controllers for c in row}) == 1   # on the shared solver
    assert log.neighbours.min() < log.neighbours.max()       # the neighbour sets changed during the run ...
    run_distributed(ctl, np.array(starts), [{"x_ref": np.array(g)} for g in goals], 5)
    assert calls == built                                    # ... and nothing was built after construction


def test_a_robot_sees_neighbours_predicted_positions_not_their_goals(monkeypatch):
    starts = [[-0.3, 0.0, 0.0], [0.3, 0.1, np.pi], [0.0, 0.5, -np.pi / 2]]
    seen = []
    real_solve = NmpcController.solve

    def spy(self, x0, parameters):
        seen.append({k: np.array(v, dtype=float) for k, v in parameters.items()})
        return real_solve(self, x0, parameters)

    monkeypatch.setattr(NmpcController, "solve", spy)
    records = []
    for goals in ([[1.0, 0.0, 0.0], [-1.0, 0.1, np.pi], [0.0, -1.0, -np.pi / 2]],
                  [[1.0, 0.0, 0.0], [-2.0, 1.5, 0.0], [2.0, -2.0, 1.0]]):     # others' goals changed, robot 1's kept
        ctl = DistributedNmpc(3, robot_spec(), DistributedConfig(0.3), reference_config())
        seen.clear()
        ctl.step(np.array(starts), [{"x_ref": np.array(g)} for g in goals])
        records.append(seen[0])
    first, second = records
    assert set(first) == {"x_ref", "neighbour_positions", "neighbour_active", "separation"}
    assert first["neighbour_positions"].shape == (2 * 2, N)
    for key in first:
        np.testing.assert_array_equal(first[key], second[key])       # robot 1's problem does not see their goals
    # the neighbour rows hold the others' predicted positions (at the first step: holding at their starts)
    np.testing.assert_allclose(first["neighbour_positions"][0], starts[1][0])
    np.testing.assert_allclose(first["neighbour_positions"][3], starts[2][1])
    np.testing.assert_array_equal(first["neighbour_active"].ravel(), [1.0, 1.0])


def test_the_neighbour_piece_declares_its_parameters_and_masks_empty_slots():
    piece = NeighbourDistance(3)
    assert piece.parameters(1, 7) == {"neighbour_positions": (6, 7), "neighbour_active": (3, 1), "separation": (1, 1)}
    ctl = DistributedNmpc(2, robot_spec(), DistributedConfig(0.3), reference_config())
    assert ctl.template.transcription.lbg.size == 3 * (N + 1) + 1 * N     # model rows, then K = 1 slot per step


def test_equivalence_with_the_centralized_solve_for_one_robot():
    start, goal = np.array([[0.0, 0.0, 0.0]]), np.array([1.0, 0.5, 1.5708])
    spec = robot_spec()
    central = run_closed_loop(NmpcController(spec, reference_config()), start, {"x_ref": goal}, 40, plant="exact")
    _, dist = run(start.tolist(), [goal.tolist()], DistributedConfig(0.3), steps=40)
    np.testing.assert_allclose(dist.states, central.states, atol=1e-9)
    np.testing.assert_allclose(dist.inputs, central.inputs, atol=1e-9)
    assert not dist.fallback.any() and central.success.all()


# ---- safety where the argument holds ----

@pytest.mark.parametrize("coordination, rounds", [("sequential", 1), ("jacobi", 1)])
def test_two_robots_swap_without_collision_between_samples(coordination, rounds):
    ctl, log = run(*SWAP, DistributedConfig(0.3, coordination, rounds), steps=80)
    assert min_distance_between_samples(log.states, log.inputs) >= 0.3           # d_min at every instant
    assert np.linalg.norm(log.states[-1, :, :2] - np.array(SWAP[1])[:, :2], axis=1).max() < 0.1
    assert log.planned_min_distance.min() >= ctl.separation - COMMIT_TOLERANCE_M


def test_jacobi_rounds_that_do_not_converge_stay_safe_but_can_stall():
    """Three rounds on the head-on swap: each round answers the other's last round, the plans oscillate, the
    commit test keeps the shifted plans (safe), and the pair stops in front of each other (no liveness)."""
    _, log = run(*SWAP, DistributedConfig(0.3, "jacobi", 3), steps=80)
    assert min_distance_between_samples(log.states, log.inputs) >= 0.3
    assert log.fallback.any()
    assert np.linalg.norm(log.states[-1, :, :2] - np.array(SWAP[1])[:, :2], axis=1).min() > 0.5   # stuck half-way


def test_four_robots_crossing_keep_d_min_between_samples():
    starts = [[-1.2, 0.0, 0.0], [1.2, 0.05, np.pi], [0.05, -1.2, np.pi / 2], [0.0, 1.2, -np.pi / 2]]
    goals = [[1.2, 0.0, 0.0], [-1.2, 0.05, np.pi], [0.05, 1.2, np.pi / 2], [0.0, -1.2, -np.pi / 2]]
    _, log = run(starts, goals, DistributedConfig(0.3, "jacobi", 1), steps=60)
    assert min_distance_between_samples(log.states, log.inputs) >= 0.3


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1.0, 1.0), min_size=10, max_size=10))
def test_between_samples_the_distance_stays_above_the_bound(values):
    """Two exact unicycles with held inputs: min_t |r(t)| >= sqrt(d^2 - (v Ts)^2) - Ts^2 v w / 4 (d: the smaller end)."""
    x = np.array([[0.0, 0.0, np.pi * values[0]], [0.35 * values[1], 0.35 * values[2], np.pi * values[3]]])
    u = np.array([[V * values[4], W * values[5]], [V * values[6], W * values[7]]])
    ends = [x, step_exact(x, u, TS)]
    d = min(float(np.linalg.norm(e[0, :2] - e[1, :2])) for e in ends)
    if d <= V * TS:
        return
    bound = np.sqrt(d**2 - (V * TS) ** 2) - TS**2 * V * W / 4
    path = [x] + [step_exact(x, u, TS * s / 200) for s in range(1, 201)]
    assert min(float(np.linalg.norm(p[0, :2] - p[1, :2])) for p in path) >= bound - 1e-12


def test_the_planned_separation_covers_the_motion_between_samples():
    d = intersample_separation(0.3, TS, V, W)
    assert np.sqrt((d - COMMIT_TOLERANCE_M) ** 2 - (V * TS) ** 2) - TS**2 * V * W / 4 >= 0.3 - 1e-6
    assert 0.3 < d < 0.32


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000))
def test_reach_sets_are_sound(seed):
    """A robot whose plan it cannot reach (slack >= 0) keeps D from it whatever it does; a reachable one is near."""
    rng = np.random.default_rng(seed)
    d = intersample_separation(0.3, TS, V, W)
    plans = np.zeros((2, N + 1, 3))
    plans[1, 0] = [*rng.uniform(-2.0, 2.0, 2), rng.uniform(-np.pi, np.pi)]
    for k in range(N):
        plans[1, k + 1] = step_exact(plans[1, k], np.array([V * rng.uniform(-1, 1), W * rng.uniform(-1, 1)]), TS)
    me = np.array([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
    slack = reach_slack(me, plans, d, V, TS)[1]
    neighbours, dropped = plan_neighbours(0, me, plans, d, V, TS, 5)
    assert (1 in neighbours) == (slack < 0) and dropped == 0
    if slack < 0:
        assert np.linalg.norm(plans[1, 0, :2]) < reach_radius(d, V, N, TS)
    else:
        for _ in range(20):
            x = me.copy()
            for k in range(N):
                x = step_exact(x, np.array([V * rng.uniform(-1, 1), W * rng.uniform(-1, 1)]), TS)
                assert np.linalg.norm(x[:2] - plans[1, k + 1, :2]) >= d - 1e-12


def test_critical_path_of_a_priority_sweep():
    times = np.array([1.0, 2.0, 4.0, 8.0])
    assert critical_path([0, 1, 2, 3], [[], [], [], []], times) == 8.0               # nobody waits
    assert critical_path([0, 1, 2, 3], [[1], [0, 2], [1, 3], [2]], times) == 15.0    # a chain: the sum
    assert critical_path([0, 1, 2, 3], [[3], [], [], [0]], times) == 9.0              # robot 4 waits for robot 1


# ---- where the argument does not hold (constructed cases) ----

def test_naive_jacobi_without_the_commit_test_collides_and_the_commit_test_prevents_it():
    """Two robots 0.34 m apart facing each other: each plans against the other holding still and closes in."""
    _, naive = run(*FACE, DistributedConfig(0.3, "jacobi", 1, commit_check=False), steps=6)
    assert min_distance_between_samples(naive.states, naive.inputs) < 0.3 - 0.01   # both moved in: a collision
    for config in (DistributedConfig(0.3, "jacobi", 1), DistributedConfig(0.3, "jacobi", 3), DistributedConfig(0.3)):
        _, log = run(*FACE, config, steps=6)
        assert min_distance_between_samples(log.states, log.inputs) >= 0.3


def test_rows_at_the_bare_d_min_keep_the_samples_but_not_the_motion_between_them():
    _, log = run(*SWAP, DistributedConfig(0.3, intersample_margin=False), steps=80)
    samples = float(np.linalg.norm(log.states[:, 0, :2] - log.states[:, 1, :2], axis=1).min())
    assert samples >= 0.3 - COMMIT_TOLERANCE_M
    assert min_distance_between_samples(log.states, log.inputs) < 0.3 - 1e-3


def test_a_prediction_model_that_is_not_the_plant_breaks_the_invariant():
    """Euler prediction (Eq. 3.57) against the exact plant: the robots leave their committed plans."""
    _, exact = run(*SWAP, DistributedConfig(0.3, intersample_margin=False), steps=80)
    _, euler = run(*SWAP, DistributedConfig(0.3, intersample_margin=False), dynamics=EULER_UNICYCLE, steps=80)
    def samples(log):
        return float(np.linalg.norm(log.states[:, 0, :2] - log.states[:, 1, :2], axis=1).min())
    assert samples(exact) >= 0.3 - COMMIT_TOLERANCE_M     # prediction = plant: the samples keep the rows' distance
    assert samples(euler) < 0.3 - 1e-3                    # Euler prediction: the plant leaves the plans and d_min


def test_the_stall_detour_aims_to_the_right_of_a_stalled_robot_only():
    goals = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
    detour = StallDetour(goals, window=2, hold=3, distance=0.5, tolerance=0.1)
    still = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, np.pi / 2]])
    moving = still.copy()
    refs = [detour(k, still if k < 3 else still) for k in range(4)]
    np.testing.assert_allclose(refs[0][0]["x_ref"], goals[0])
    np.testing.assert_allclose(refs[3][0]["x_ref"][:2], [0.0, -0.5], atol=1e-12)   # right of +x is -y
    np.testing.assert_allclose(refs[3][1]["x_ref"][:2], [0.5, 0.0], atol=1e-12)    # right of +y is +x
    detour.reset()
    for k in range(4):
        moving = moving + np.array([[0.1, 0.0, 0.0], [0.0, 0.1, 0.0]])
        out = detour(k, moving)
    np.testing.assert_allclose(out[0]["x_ref"], goals[0])                         # progressing: no detour
    assert detour.detours == 0


# ---- bad input ----

@pytest.mark.parametrize("kwargs, message", [
    ({"coordination": "gossip"}, "coordination must be one of"),
    ({"coordination": "jacobi", "rounds": -1}, "rounds must be an integer >= 1"),
    ({"coordination": "jacobi", "rounds": 0}, "rounds must be an integer >= 1"),
    ({"rounds": 2}, "rounds must be 1 for sequential"),
    ({"d_min": 0.0}, "d_min must be a positive"),
    ({"d_min": -0.3}, "d_min must be a positive"),
    ({"max_neighbours": -1}, "max_neighbours must be an integer >= 0"),
])
def test_bad_configuration_is_rejected_by_name(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        DistributedConfig(**{"d_min": 0.3, **kwargs})


def test_bad_problems_are_rejected_before_any_solve():
    with pytest.raises(ParameterError, match="n_agents = 1"):
        DistributedNmpc(2, robot_spec(n_agents=2), DistributedConfig(0.3))
    with pytest.raises(ParameterError, match="finite input bounds"):
        DistributedNmpc(2, robot_spec(input_lower=None, input_upper=None), DistributedConfig(0.3))
    ctl = DistributedNmpc(2, robot_spec(), DistributedConfig(0.3), reference_config())
    with pytest.raises(ParameterError, match="no feasible start: robots 1 and 2 start 0.305 m apart"):
        run_distributed(ctl, np.array([[0.0, 0.0, 0.0], [0.305, 0.0, 0.0]]), [{"x_ref": np.zeros(3)}] * 2, 3)
    with pytest.raises(ParameterError, match="one mapping per robot"):
        run_distributed(ctl, np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), [{"x_ref": np.zeros(3)}], 3)
    with pytest.raises(ParameterError, match="neighbour_active must hold 0 or 1"):
        ctl.template.transcription.parameter_vector({
            "x0": np.zeros(3), "x_ref": np.zeros(3), "neighbour_positions": np.zeros((2, N)),
            "neighbour_active": np.array([[0.5]]), "separation": np.array([0.3])})
    with pytest.raises(ParameterError, match="separation must be a finite distance > 0"):
        ctl.template.transcription.parameter_vector({
            "x0": np.zeros(3), "x_ref": np.zeros(3), "neighbour_positions": np.zeros((2, N)),
            "neighbour_active": np.array([[1.0]]), "separation": np.array([0.0])})


def test_the_swap_with_fatrop_per_robot_keeps_d_min_and_reaches():
    """The robot NLP also runs on the engine's FATROP configuration (the scenarios' choice)."""
    from mamp.nmpc.solver import fatrop_config
    ctl = DistributedNmpc(2, robot_spec(), DistributedConfig(0.3, "jacobi", 1), fatrop_config())
    log = run_distributed(ctl, np.array(SWAP[0]), [{"x_ref": np.array(g)} for g in SWAP[1]], 80)
    assert min_distance_between_samples(log.states, log.inputs) >= 0.3
    assert np.linalg.norm(log.states[-1, :, :2] - np.array(SWAP[1])[:, :2], axis=1).max() < 0.1
