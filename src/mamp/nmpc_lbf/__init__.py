"""Sec. 3.5: decentralized NMPC with a barrier function learned online from LiDAR (NMPC-LBF).

Salimi Lafmejani, dissertation Sec. 3.5: every robot runs its own NMPC (Eq. 3.105: loss 3.96, the
modified unicycle 3.94, CBC 3.98 with gamma(h) = beta h) on a barrier that a tanh network
(Eq. 3.102-3.103) learns online from the robot's LiDAR (samples Eq. 3.100, labels Eq. 3.101,
Algorithms 6-7). Shared pieces: the LiDAR :mod:`mamp.robots.lidar`, the network and its CBC
:mod:`mamp.nmpc.learned`, the engine :mod:`mamp.nmpc`.

Entry points: :func:`simulate_lbf` and ``STUDY``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.nmpc_lbf import figures
from mamp.nmpc_lbf.author import author_lbf_from_params, simulate_author
from mamp.nmpc_lbf.observations import observations
from mamp.nmpc_lbf.settings import lbf_from_params
from mamp.nmpc_lbf.simulation import simulate_lbf
from mamp.repro.results import SimulationResult
from mamp.repro.study import BenchmarkSpec, FigureSpec, Study

__all__ = ["STUDY", "simulate_lbf"]


def run_lbf(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_lbf(lbf_from_params(params))


def run_author(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_author(author_lbf_from_params(params))


SUMMARY = (
    "Every robot runs its own NMPC (Eq. 3.105: loss 3.96 with Q = diag(5, 5, 0.05), R = diag(2, 0.5), the Euler "
    "modified unicycle 3.94 with a = 0.05 m, multiple shooting) with the CBC (3.98) on a barrier that a tanh network "
    "2-32-32-16-16-8-1 learns online (torch, Adam lr 0.01, 20 full-batch epochs per step from the previous weights) "
    "from its own LiDAR: 72 rays, d_max = 1.5 m, S = 50 samples per ray (Eq. 3.100), labels |d - d_lidar| - delta "
    "(Eq. 3.101, delta = 0.2 m). The network is a CasADi expression whose weights are NLP parameters, so the NLP is "
    "built once (Ts = 0.05 s, Np = 10, beta = 0.2). The controller receives only its scan and its odometry pose; the "
    "world (obstacles at constant velocity, the other robots' discs) is known only to the simulation, which judges "
    "every run on the truth: clearance between samples, the CBC along the applied inputs, the learned barrier's "
    "error on held-out points (Proposition 1's sigma_h) and condition (3.107). The runs of scenarios 1-3 hold a baseline: the "
    "same NMPC with the true barrier of Eq. 3.89 on the obstacles it is told. `sc1_script_label` is Scenario 1 with some "
    "of the author's published script's choices (2-32-32-16-8-1, label d_lidar - margin - d on a band around "
    "returns, Np = 20 with the CBC on the first 10 steps, 30 epochs per step after 5000); it is not the script: its "
    "band is +-0.3 m (the script's +-0.15 m), it keeps only rays with a return, and its output layer, R, beta, "
    "offset point and Hessian are ours. `author_sc1` replays the script itself (mamp.nmpc_lbf.author: standard "
    "unicycle, tanh output, the script's sample tests, Q and QF as it leaves them, exact Hessian; each defect a "
    "switch whose default is the script). Layouts of scenarios 2-4 are ours. "
    "`tables/lbf_timing.csv` splits the step time; animations of scenarios 2 and 3: "
    "`figures/anim_nmpc_lbf_sc2.gif`, `figures/anim_nmpc_lbf_sc3.gif`."
)

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="nmpc_lbf",
    section="3.5",
    title="Pose stabilization of multiple nonholonomic robots with static and dynamic obstacle avoidance (NMPC-LBF)",
    summary=SUMMARY,
    observations=observations,
    kinds={"lbf": run_lbf, "author": run_author},
    timed_kinds=("lbf",),      # every run feeds the per-step speed table (tables/lbf_timing) and its claims
    figures=(
        FigureSpec("fig_3_49", "An Illustration of Ground-Truth BF, h(x), and Approximation of BF by the DeepNN, "
                   "h_hat(x), on a Single Ray of LiDAR Along with a 2D Visualization of Safe and Unsafe Samples and a "
                   "Sample on the Boundary of Obstacle.", ("sc1",), figures.fig_3_49,
                   note="Scenario 1 at the first step, on the ray with the nearest return; the network after its "
                        "initial training and the first step's epochs."),
        FigureSpec("fig_3_51", "A Snapshot of the Simulation of Scenario 1 in Gazebo. The Robot Should Stabilize to "
                   "the Goal Pose at the Origin of the Global Frame.", ("sc1",),
                   figures.overhead("sc1", "Scenario 1: initial configuration, LiDAR scan and paths"),
                   note="Kinematic simulation (exact modified-unicycle plant), not Gazebo; the paths of NMPC-LBF and "
                        "of the true-barrier baseline are drawn over the initial configuration."),
        FigureSpec("fig_3_52", "A Snapshot for Simulated Scenario 2 in Gazebo. All Robots Should Stabilize to Their "
                   "Goal Poses while Avoiding Collisions with Other Robots and Static Obstacles.", ("sc2",),
                   figures.overhead("sc2", "Scenario 2: initial configuration, LiDAR scans and paths"),
                   note="Layout chosen (the text gives none)."),
        FigureSpec("fig_3_53", "Plots of Distance to Goal and Optimal Control Inputs of the Robot in Scenario 1.",
                   ("sc1",), figures.fig_3_53),
        FigureSpec("fig_3_54", "The Distance of Robots to Their Goal Poses in Scenario 2 Over Time.", ("sc2",),
                   figures.fig_3_54),
        FigureSpec("fig_3_lbf_field", "Not in the dissertation: the learned barrier and the ground truth (Eq. 3.101 "
                   "as a field of the plane) around the robot at three steps of Scenario 1, with their zero levels.",
                   ("sc1",), figures.fig_3_lbf_field),
        FigureSpec("fig_3_lbf_dynamic", "Not in the dissertation (videos only): clearance to a dynamic obstacle, "
                   "slow and crossing (Scenario 3) and fast along the robot's velocity (Scenario 4, the limitation "
                   "of Sec. 3.5.4).", ("sc3", "sc4"), figures.fig_3_lbf_dynamic),
        FigureSpec("fig_3_lbf_error", "Not in the dissertation: the learned barrier's held-out error per step "
                   "(Proposition 1's sigma_h and the RMS) and the right side of condition (3.107) against beta.",
                   ("sc1", "sc2", "sc1_script_label"), figures.fig_3_lbf_error),
    ),
    benchmarks=(
        BenchmarkSpec("lbf_timing", "NMPC-LBF per-step time: LiDAR and sampling, training, NLP solve, against Ts "
                      "(from results/nmpc_lbf)", figures.lbf_timing_table),
    ),
    initial_state=('starts',),  # perturbed under a numeric personality
)
