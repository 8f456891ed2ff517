"""Sec. 3.3: pose stabilization of multiple nonholonomic robots with collision and deadlock avoidance.

Salimi Lafmejani and Berman, dissertation Sec. 3.3: the centralized NMPC of Eq. (3.69)
(Euler unicycle model Eq. 3.57, loss Eq. 3.67 with Q, R of Eq. 3.79, pairwise distance
constraints Eq. 3.68, multiple shooting, IPOPT with the options of Algorithm 1 and the warm
start of Algorithm 3), run on the engine :mod:`mamp.nmpc` against an exact unicycle plant.

Entry points: :func:`simulate_pose` and ``STUDY``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.nmpc_pose import figures
from mamp.nmpc_pose.author import author_from_params, simulate_author
from mamp.nmpc_pose.distributed import distributed_from_params, simulate_distributed
from mamp.nmpc_pose.observations import observations
from mamp.nmpc_pose.settings import pose_from_params, scale_from_params, shooting_from_params, timing_from_params
from mamp.nmpc_pose.simulation import simulate_pose, simulate_scale, simulate_shooting, simulate_timing
from mamp.repro.results import SimulationResult
from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

__all__ = ["STUDY", "simulate_author", "simulate_pose", "simulate_scale", "simulate_shooting", "simulate_timing"]


def run_pose(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_pose(pose_from_params(params))


def run_shooting(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_shooting(shooting_from_params(params))


def run_timing(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_timing(timing_from_params(params))


def run_scale(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_scale(scale_from_params(params))


def run_distributed(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_distributed(distributed_from_params(params))


def run_author(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_author(author_from_params(params))


SUMMARY = (
    "The centralized NMPC of Eq. (3.69) drives m unicycles to goal poses: multiple shooting, Euler prediction "
    "model (3.57), pairwise distance constraints (3.68), no terminal cost or constraint, IPOPT with the options "
    "of Algorithm 1 and the shifted warm start of Algorithm 3. The NLP is built once per scenario with the "
    "measured state, the goals and d_min as CasADi parameters (engine `mamp.nmpc`, shared with Sec. 3.4-3.5). "
    "The robots are an exact unicycle plant, so prediction and plant differ; the experiment-condition runs are "
    "such simulations with the experiments' Ts, Np, d_min, bounds and odometry noise. Scenarios 1-3 use the goal "
    "poses of Figs 3.24-3.29; the m = 1, 2, 3 runs (videos only) and the deadlock layouts of Fig. 3.42 are our "
    "designs. Safety numbers are recomputed from the plant states. `tables/nmpc_timing.csv` compares the "
    "reference configuration with a tuned one, three interleaved repeats in one process: shifted primal and "
    "dual warm start with the model-row multipliers recomputed by a backward costate sweep, IPOPT's adaptive "
    "barrier from mu_init = 1e-4 with the reference's tolerances and a CPU cap of Ts/2, and two structure-exploiting "
    "configurations: the Gauss-Newton SQP on the stage-ordered NLP with the Riccati-based QP solver HPIPM, one QP per "
    "sample (real-time iteration, rti) or two (sqp2), with an L1-merit line search (docs/nmpc-engine.md). "
    "Repair readings stand beside the literal rows where a failure is the engine's: a terminal cost P = 50 Q "
    "(the lateral-offset equilibria without terminal cost), soft distance rows with an exact L1 penalty (false "
    "infeasibility reports of the warm start), a stall detector that re-plans from straight and detour guesses (the "
    "head-on deadlocks at d_min = 0.4 m) and the exact prediction model (the Euler-plant distance margin); each literal "
    "row names its repair (repaired_by). The author's Sec. 3.3 scripts (fourth/fifth/sixth_scenario.py) are replayed "
    "against the same plant (scenarios author_*, `tables/table_3_author`): their numbers and logic, each defect a "
    "switch whose default is the script (distance rows on the fixed X(0), the unwrapped 2 arcsin(qz) heading, the "
    "failed iterate applied, the scripts' shifted guess); they are the second witness of the failed claims' causes."
)

SIM = "Gazebo Simulation"

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="nmpc_pose",
    section="3.3",
    title="Pose stabilization of multiple nonholonomic robots with collision and deadlock avoidance",
    summary=SUMMARY,
    observations=observations,
    kinds={"pose": run_pose, "shooting": run_shooting, "timing": run_timing, "scale": run_scale,
           "distributed": run_distributed, "author": run_author},
    timed_kinds=("timing", "scale", "shooting", "distributed"),
    figures=(
        FigureSpec("fig_3_24", "Snapshots of the Gazebo Simulation of Scenario 1. The robots' Goal Poses Are: "
                   "x_g1 = [1 -1 -0.785], x_g2 = [-1 -1 -2.356], x_g3 = [1 1 0.785], x_g4 = [-1 1 2.356].",
                   ("sc1_sim",), figures._snap("sc1_sim", "Scenario 1, simulation parameters"),
                   note="Kinematic simulation (exact unicycle plant), not Gazebo."),
        FigureSpec("fig_3_25", "Snapshots of the Experimental Run of Scenario 1. The Robots' Goal Poses Are: "
                   "x_g1 = [0.71 -0.71 -0.785], x_g2 = [0.71 0.71 -2.356], x_g3 = [-0.71 -0.71 0.785], "
                   "x_g4 = [0.71 -0.71 2.356].", ("sc1_exp",),
                   figures._snap("sc1_exp", "Scenario 1, experiment conditions (simulated)"),
                   note="Simulated with the experiment's parameters; the garbled goals read as the simulation's "
                        "layout scaled to +-0.71 m (errata)."),
        FigureSpec("fig_3_26", "Snapshots of the Gazebo Simulation of Scenario 2. The Robots' Goal Poses Are: "
                   "x_g1 = [1 0.5 0], x_g2 = [0 0.75 -1.57], x_g3 = [-0.5 -0.5 3.14], x_g4 = [-0.5 -0.75 0.785], "
                   "x_g5 = [0.75 -0.75 -0.785].", ("sc2_sim",),
                   figures._snap("sc2_sim", "Scenario 2, simulation parameters"), note="Start V chosen (errata)."),
        FigureSpec("fig_3_27", "Snapshots of the Experimental Run of Scenario 2. The Robots' Goal Poses Are: "
                   "x_g1 = [0.56 -0.71 0], x_g2 = [0.84 -0.36 0], x_g3 = [1.18 0 0], x_g4 = [0.84 0.36 0], "
                   "x_g5 = [0.56 0.71 0].", ("sc2_exp",),
                   figures._snap("sc2_exp", "Scenario 2, experiment conditions (simulated)"),
                   note="Simulated with the experiment's parameters; start V chosen."),
        FigureSpec("fig_3_28", "Snapshots of the Gazebo Simulation of Scenario 3. The Robots' Goal Poses Are: "
                   "x_g1 = [-0.866 -0.5 -2.618], x_g2 = [0 -1 -1.57], x_g3 = [0.866 -0.5 -0.523], "
                   "x_g4 = [0.866 0.5 0.523], x_g5 = [0 1 1.57], x_g6 = [-0.866 0.5 2.618].", ("sc3_sim",),
                   figures._snap("sc3_sim", "Scenario 3, simulation parameters")),
        FigureSpec("fig_3_29", "Snapshots of the Experimental Run of Scenario 3. The Robots' Goal Poses Are: "
                   "x_g1 = [-0.7 -0.4 -2.618], x_g2 = [0 -0.8 -1.57], x_g3 = [0.7 -0.4 -0.523], "
                   "x_g4 = [0.7 0.4 0.523], x_g5 = [0 0.8 1.57], x_g6 = [-0.7 0.4 2.618].", ("sc3_exp",),
                   figures._snap("sc3_exp", "Scenario 3, experiment conditions (simulated)")),
        FigureSpec("fig_3_30", "Optimal Robot Linear Velocities Over Time in the Simulation of Scenario 1",
                   ("sc1_sim",), figures._vel("sc1_sim", 0, "Scenario 1, simulation")),
        FigureSpec("fig_3_31", "Optimal Robot Linear Velocities Over Time During the Experimental Run of Scenario 1.",
                   ("sc1_exp",), figures._vel("sc1_exp", 0, "Scenario 1, experiment conditions (simulated)")),
        FigureSpec("fig_3_32", "Optimal Robot Angular Velocities Over Time in the Simulation of Scenario 1.",
                   ("sc1_sim",), figures._vel("sc1_sim", 1, "Scenario 1, simulation")),
        FigureSpec("fig_3_33", "Optimal Robot Angular Velocities Over Time During the Experimental Run of Scenario 1.",
                   ("sc1_exp",), figures._vel("sc1_exp", 1, "Scenario 1, experiment conditions (simulated)")),
        FigureSpec("fig_3_34", "Optimal Robot Linear Velocities Over Time in the Simulation of Scenario 2.",
                   ("sc2_sim",), figures._vel("sc2_sim", 0, "Scenario 2, simulation")),
        FigureSpec("fig_3_35", "Optimal Robot Linear Velocities Over Time During the Experimental Run of Scenario 2.",
                   ("sc2_exp",), figures._vel("sc2_exp", 0, "Scenario 2, experiment conditions (simulated)")),
        FigureSpec("fig_3_36", "Optimal Robot Angular Velocities Over Time in the Simulation of Scenario 2.",
                   ("sc2_sim",), figures._vel("sc2_sim", 1, "Scenario 2, simulation")),
        FigureSpec("fig_3_37", "Optimal Robot Angular Velocities Over Time During the Experimental Run of Scenario 2.",
                   ("sc2_exp",), figures._vel("sc2_exp", 1, "Scenario 2, experiment conditions (simulated)")),
        FigureSpec("fig_3_38", "Optimal Robot Linear Velocities Over Time in the Simulation of Scenario 3.",
                   ("sc3_sim",), figures._vel("sc3_sim", 0, "Scenario 3, simulation")),
        FigureSpec("fig_3_39", "Optimal Robot Linear Velocities Over Time During the Experimental Run of Scenario 3.",
                   ("sc3_exp",), figures._vel("sc3_exp", 0, "Scenario 3, experiment conditions (simulated)")),
        FigureSpec("fig_3_40", "Optimal Robot Angular Velocities Over Time in the Simulation of Scenario 3.",
                   ("sc3_sim",), figures._vel("sc3_sim", 1, "Scenario 3, simulation")),
        FigureSpec("fig_3_41", "Optimal Robot Angular Velocities Over Time During the Experimental Run of Scenario 3.",
                   ("sc3_exp",), figures._vel("sc3_exp", 1, "Scenario 3, experiment conditions (simulated)")),
        FigureSpec("fig_3_42", "Three Types of Deadlocks that Can Occur in Our Multi-Robot Navigation Scenarios. "
                   "Illustration is Based on Fig. 8 in (Wang et al., 2017).",
                   tuple(n for d in figures.DEADLOCKS for n in (d, f"{d}_short")), figures.fig_3_42,
                   note="Here as closed-loop runs of our layouts of the three types, with Np = 30 and Np = 3."),
        FigureSpec("fig_3_small", "Not in the dissertation (videos only): the m = 1, 2, 3 runs.", figures.SMALL,
                   figures.fig_3_small),
        FigureSpec("fig_3_plateau", "Not in the dissertation: the full-state error of Algorithm 1's stop test over "
                   "time; without a terminal cost it plateaus (Scenario 1: above the script's delta = 0.05).",
                   figures.PLATEAU, figures.fig_3_plateau),
        FigureSpec("fig_3_timing", "Not in the dissertation: per-step solve time, reference (Algorithm 1) versus "
                   "tuned configuration, with Ts / 2.", ("timing",), figures.fig_3_timing),
        FigureSpec("fig_3_scale", "Not in the dissertation: solve time per step against the number of robots on "
                   "random swaps and swaps on a circle, every solver configuration (worst seed's median and p99, "
                   "max), with Ts, Ts / 2 and Ts / 10.", ("scale",), figures.fig_3_scale,
                   note="rti_exact_p50: the real-time iteration with the exact prediction model and the terminal "
                        "cost P = 50 Q (the repair reading of scale_rti_success); m > 12 is reported only."),
        FigureSpec("fig_3_scale_distributed", "Not in the dissertation: step latency against the number of robots, "
                   "the centralized NMPC of Eq. (3.69) (scale study) against the distributed NMPC (one small NLP per "
                   "robot, neighbours' predicted trajectories as parameters), random and circle swaps.",
                   ("scale", *figures.DISTRIBUTED), figures.fig_3_scale_distributed,
                   note="Distributed latency: every robot on its own computer, one Jacobi round (the slowest robot's "
                        "solve); the sum over robots is one computer solving them all."),
    ),
    tables=(
        TableSpec("table_3_1", "Table 3.1: sampling time and prediction horizon per scenario (as used), with the "
                  "measured outcomes (solve times measured alone: tables/nmpc_timing)", figures.TABLE_3_1,
                  figures.table_3_1),
        TableSpec("table_3_author", "The author's Sec. 3.3 scripts (fourth/fifth/sixth_scenario.py) replayed against the "
                  "exact plant beside our reference configuration on the same problem: failed solves, final errors, "
                  "closest pair, cost, full turns and CPU ratio. Script defects kept (switches, default = the script): "
                  + figures.AUTHOR_DEFECTS, figures.AUTHOR, figures.table_3_author),
        TableSpec("table_3_shooting", "Multiple versus single shooting on the same closed-loop steps",
                  ("shooting",), figures.table_3_shooting),
        TableSpec("table_3_tuning", "Sec. 3.3.5, tuning Ts and N_P on Scenario 1 (simulation parameters): CPU time "
                  "per simulated second and per solve, IPOPT iterations, outcome", figures.TUNING,
                  figures.table_3_tuning),
        TableSpec("table_3_scale", "Swaps (random and on a circle) against m, per configuration: the worst seed's "
                  "median, p99 and max solve time over Ts with each target met or missed by how much (ratio to its "
                  "bound), success, collisions between samples and what explains a miss", ("scale",),
                  figures.table_3_scale),
        TableSpec("table_3_scale_distributed", "Distributed NMPC against m: step latency and its ratios to Ts, "
                  "reach and collisions between samples, and the ratio to the centralized median at the same m",
                  ("scale", *figures.DISTRIBUTED), figures.table_3_scale_distributed),
    ),
    benchmarks=(
        BenchmarkSpec("nmpc_timing", "NMPC solve time per step: reference (Algorithm 1) versus tuned configuration "
                      "(from results/nmpc_pose/timing)", figures.nmpc_timing_table),
    ),
    initial_state=('starts',),  # perturbed under a numeric personality
)
