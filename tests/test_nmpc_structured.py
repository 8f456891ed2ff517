"""Structure-exploiting solvers, soft rows and the stall detector of the NMPC engine (mamp.nmpc)."""

import numpy as np
import pytest

from mamp.nmpc import (EULER_UNICYCLE, EXACT_UNICYCLE, NmpcController, OcpSpec, PairwiseDistance, QuadraticCost,
                       RobotRobotCbc, SolverConfig, StallPolicy, build, fatrop_config, offset_unicycle,
                       pairwise_min_distance_continuous, reference_config, rti_config, run_closed_loop, stage_layout)
from mamp.nmpc.structured import GaussNewtonSqp
from mamp.repro.errors import ParameterError

Q, R = np.diag([1.0, 5.0, 0.1]), np.diag([0.5, 0.05])   # Eq. (3.79)
HEAD_ON = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, np.pi]])
HEAD_ON_GOALS = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, np.pi]])
CROSS = np.array([[-1.0, 0.05, 0.0], [0.05, -1.0, np.pi / 2]])
CROSS_GOALS = np.array([[1.0, 0.05, 0.0], [0.05, 1.0, np.pi / 2]])


def spec(m=2, horizon=20, dt=0.2, soft=0.0, dynamics=EULER_UNICYCLE, constraints=None):
    pieces = (PairwiseDistance(soft),) if constraints is None else constraints
    return OcpSpec(m, horizon, dt, (QuadraticCost(Q, R),), pieces, dynamics=dynamics,
                   state_lower=(-10, -10, -np.inf), state_upper=(10, 10, np.inf),
                   input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))


def test_stage_layout_orders_variables_and_rows_by_stage():
    t = build(spec(3, horizon=6))
    layout = stage_layout(t)
    assert sorted(layout.w_order.tolist()) == list(range(t.lbw.size))                 # a permutation
    rows = sorted(layout.g_order.tolist() + layout.init_rows.tolist())
    assert rows == list(range(t.lbg.size))                                              # every row once
    assert layout.nx == [9] * 7 and layout.nu == [6] * 6 + [0]
    assert layout.ng == [0] + [3] * 6               # the 3 pair rows of X(k), k = 1..N, in stage k
    assert sum(layout.nx) + sum(layout.nu) == t.lbw.size


def test_a_row_across_two_stages_is_refused_with_a_clear_error():
    discrete = spec(2, horizon=5, dynamics=offset_unicycle(0.05), constraints=(RobotRobotCbc("discrete"),))
    with pytest.raises(ParameterError, match="involves stages"):
        stage_layout(build(discrete))
    with pytest.raises(ParameterError, match="soft rows"):
        stage_layout(build(spec(2, horizon=5, soft=10.0)))


def _one_step(config, problem=None):
    controller = NmpcController(problem or spec(2), config)
    params = {"x_ref": CROSS_GOALS.ravel(), "d_min": 0.3}
    transcription = controller.transcription
    solver = controller.solver
    guess = transcription.pack_guess(np.tile(CROSS.ravel()[:, None], (1, 21)), np.zeros((4, 20)))
    p = transcription.parameter_vector({"x0": CROSS.ravel(), **params})
    out = solver(x0=guess, p=p, lbx=transcription.lbw, ubx=transcription.ubw, lbg=transcription.lbg,
                 ubg=transcription.ubg)
    return out, solver.stats(), transcription.unpack(out["x"], p)


def test_converged_gauss_newton_sqp_and_fatrop_reach_ipopts_optimum():
    """The same NLP solved three ways from rest: the same objective and the same first input."""
    ref, ref_stats, (_, u_ref) = _one_step(reference_config())
    assert ref_stats["success"]
    # Gauss-Newton converges linearly (the dynamics' curvature is left out): a Levenberg-Marquardt damping
    for config in (rti_config("hpipm", max_iter=400, tol=1e-8, require_convergence=True, regularization=0.1),
                   fatrop_config()):
        out, stats, (_, u) = _one_step(config)
        assert stats["success"], (config.name, stats)
        assert float(out["f"]) == pytest.approx(float(ref["f"]), rel=1e-6)
        np.testing.assert_allclose(np.asarray(u)[:, 0], np.asarray(u_ref)[:, 0], atol=1e-3)


def test_real_time_iteration_swaps_two_robots_without_collision():
    controller = NmpcController(spec(2), rti_config("hpipm"))
    log = run_closed_loop(controller, CROSS, {"x_ref": CROSS_GOALS.ravel(), "d_min": 0.3}, 120)
    assert log.failures == 0
    assert set(log.status[1:]) <= {"Real_Time_Iteration", "Solve_Succeeded"} and (log.iterations[1:] == 1).all()
    assert pairwise_min_distance_continuous(log.states, log.inputs, 0.2) > 0.3 - 0.01   # Euler-plant gap only
    assert np.linalg.norm(log.states[-1, :, :2] - CROSS_GOALS[:, :2], axis=1).max() < 0.1


def test_every_step_reports_the_nonlinear_row_violation_it_leaves():
    """A converged IPOPT step leaves its rows to the tolerance; a real-time iteration (one QP on the
    linearization) leaves the linearization error, which the record shows; the closed loop keeps it per step."""
    params = {"x_ref": CROSS_GOALS.ravel(), "d_min": 0.3}
    ipopt = NmpcController(spec(2), reference_config())
    converged = [ipopt.solve(CROSS, params) for _ in range(2)][-1]
    assert converged.success and 0.0 <= converged.row_violation < 1e-6
    rti = NmpcController(spec(2), rti_config("hpipm"))
    log = run_closed_loop(rti, CROSS, params, 10)
    assert log.row_violation.shape == (10,) and np.all(log.row_violation >= 0.0)
    assert log.status[1] == "Real_Time_Iteration" and log.row_violation[1:].max() > 1e-6


def test_soft_rows_equal_the_hard_solution_when_it_is_feasible():
    hard, _, (_, u_hard) = _one_step(reference_config())
    controller = NmpcController(spec(2, soft=1e5), reference_config())
    t = controller.transcription
    step = controller.solve(CROSS, {"x_ref": CROSS_GOALS.ravel(), "d_min": 0.3})
    assert step.success and step.max_slack < 1e-7
    np.testing.assert_allclose(step.U[0], np.asarray(u_hard)[:, 0].reshape(2, 2), atol=1e-4)
    assert t.slack.stop - t.slack.start == 20                  # one slack per distance row


def test_soft_rows_never_report_infeasibility_and_report_the_slack():
    """Robots measured inside d_min with no way out in one step: hard rows fail, soft rows solve it."""
    inside = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, np.pi]])
    goals = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, np.pi]])
    params = {"x_ref": goals.ravel(), "d_min": 0.4}
    hard = NmpcController(spec(2), reference_config()).solve(inside, params)
    soft = NmpcController(spec(2, soft=1e5), reference_config()).solve(inside, params)
    assert not hard.success
    assert soft.success and soft.max_slack > 0


def test_the_stall_detector_resolves_a_head_on_deadlock():
    """Two robots head-on, d_min = 0.4 m: the shifted warm start keeps them stalled 0.4 m apart (Sec. 3.3.5);
    the detector re-plans from straight and detour guesses; with the exact prediction model no pair gets
    inside d_min, recomputed between samples from the plant."""
    params = {"x_ref": HEAD_ON_GOALS.ravel(), "d_min": 0.4}
    plain = run_closed_loop(NmpcController(spec(2), reference_config()), HEAD_ON, params, 150)
    stuck = np.linalg.norm(plain.states[-1, :, :2] - HEAD_ON_GOALS[:, :2], axis=1).max()
    assert stuck > 1.0                                                 # the deadlock is real
    guarded = NmpcController(spec(2, soft=1e5, dynamics=EXACT_UNICYCLE), reference_config(),
                             stall=StallPolicy(window_steps=10))
    log = run_closed_loop(guarded, HEAD_ON, params, 150)
    assert log.failures == 0 and any(log.replanned)
    assert np.linalg.norm(log.states[-1, :, :2] - HEAD_ON_GOALS[:, :2], axis=1).max() < 0.05
    assert pairwise_min_distance_continuous(log.states, log.inputs, 0.2) > 0.4 - 1e-3
    assert log.max_slack.max() < 1e-6


@pytest.mark.parametrize("make, message", [
    (lambda: SolverConfig(solver="acados"), "solver must be one of"),
    (lambda: SolverConfig(solver="sqp", sqp={"qp_solver": "gurobi"}), "qp_solver must be one of"),
    (lambda: SolverConfig(solver="sqp", sqp={"iterations": 3}), "unknown sqp option"),
    (lambda: SolverConfig(solver="sqp", warm_dual=True), "warm_dual is an IPOPT option"),
    (lambda: NmpcController(spec(2), rti_config(max_cpu_time_s=0.2)), "must be below Ts = 0.2 s"),
    (lambda: OcpSpec(2, 0, 0.2, (QuadraticCost(Q, R),)), "horizon"),
    (lambda: PairwiseDistance(-1.0), "soft_weight must be"),
    (lambda: StallPolicy(window_steps=1), "window_steps must be an integer >= 2"),
    (lambda: StallPolicy(detour_m=0.0), "detour_m must be a positive number"),
    (lambda: GaussNewtonSqp(build(spec(2, horizon=3)), max_iter=0), "max_iter must be a positive integer"),
])
def test_bad_solver_input_names_the_parameter(make, message):
    with pytest.raises(ParameterError, match=message):
        make()


def test_timing_scenarios_claim_the_whole_machine():
    """Scenario kinds that measure time run alone in the workflow (threads = all cores); the others take one."""
    from mamp.studies import scenario_threads
    assert scenario_threads("nmpc_pose", {"kind": "timing"}, 2) == 2
    assert scenario_threads("nmpc_pose", {"kind": "scale"}, 8) == 8
    assert scenario_threads("nmpc_pose", {"kind": "pose"}, 2) == 1
    assert scenario_threads("octopus", {"kind": "timing"}, 2) == 2
    assert scenario_threads("nmpc_pose", {"kind": "pose"}, 2, read_as_time=True) == 2  # a claim reads its time
    assert scenario_threads("nmpc_lbf", {"kind": "lbf"}, 2) == 2   # every run feeds the speed table
    rules = open("workflow/rules/common.smk").read()
    assert "threads: simulation_threads" in rules and "threads: workflow.cores" in rules


def test_a_failed_real_time_step_is_rescued_by_soft_rows_and_counted():
    """A pair measured inside d_min: the QP of the linearized step is infeasible; the rescue solves the step
    with soft rows (exact L1 penalty) and says so in the status; without it the step fails."""
    inside = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, np.pi]])
    params = {"x_ref": HEAD_ON_GOALS.ravel(), "d_min": 0.4}
    runs = {}
    for weight in (None, 1e5):
        controller = NmpcController(spec(2), rti_config("hpipm", rescue_soft_weight=weight))
        controller.solve(HEAD_ON, params)                      # a plan to warm-start from
        runs[weight] = controller.solve(inside, params)
    assert not runs[None].success
    assert runs[1e5].success and runs[1e5].status.startswith("Rescued_Soft") and runs[1e5].max_slack > 0
    with pytest.raises(ParameterError, match="rescue_soft_weight needs a constraint piece"):
        NmpcController(spec(2, constraints=()), rti_config(rescue_soft_weight=1e5))


def test_the_real_time_iterations_cost_gap_is_its_iteration_budget():
    """Evidence for nmpc_pose.rti_cost_*: on Scenario 1's first 150 steps (where the robots negotiate the
    centre), one Gauss-Newton QP per sample costs more than 1 % above the reference's closed loop, and a
    second QP per sample (sqp2) closes most of the gap: the gap is the RTI's budget, not the transcription."""
    import yaml
    from mamp.nmpc_pose.settings import pose_from_params
    from mamp.nmpc_pose.simulation import closed_loop_cost, run_pose
    with open("workflow/config/config.yaml") as f:
        s = pose_from_params(yaml.safe_load(f)["nmpc_pose"]["scenarios"]["sc1_sim"])
    cost = {c: closed_loop_cost(s, run_pose(s, solver=c, max_steps=150)) for c in ("reference", "rti", "sqp2")}
    rti, sqp2 = cost["rti"] / cost["reference"] - 1, cost["sqp2"] / cost["reference"] - 1
    assert rti > 0.01 and abs(sqp2) < 0.01 and rti > 5 * abs(sqp2)
