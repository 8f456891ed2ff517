"""Sec. 3.6: velocity tracking of a ground target by multiple UAVs with collision avoidance.

Salimi Lafmejani et al. (2020), dissertation Sec. 3.6: double-integrator UAVs
(Eq. 3.114), the feedforward-PD law with the potential V = r + a / r (Eq. 3.115-3.118),
the Lyapunov analysis (Eq. 3.119-3.129, Appendix Eq. 3.130-3.135), the MATLAB and
Gazebo scenarios (Figs 3.56, 3.57, 3.59, 3.60) and UAV failure. The ground target is
the shared unicycle (:mod:`mamp.robots.unicycle`).

Entry points: :func:`control` (the law), :func:`lyapunov`, :func:`simulate_tracking`,
:func:`simulate_failure_sweep` and ``STUDY`` (what the workflow runs).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.repro.results import SimulationResult
from mamp.repro.study import FigureSpec, Study, TableSpec
from mamp.uav import figures
from mamp.uav.author import author_from_params, replay
from mamp.uav.model import GroundTarget, control, lyapunov, lyapunov_rate, potential, potential_gradient_sum
from mamp.uav.observations import observations
from mamp.uav.settings import Gains, sweep_from_params, tracking_from_params
from mamp.uav.simulation import simulate_failure_sweep, simulate_tracking

__all__ = ["STUDY", "Gains", "GroundTarget", "control", "lyapunov", "lyapunov_rate", "potential",
           "potential_gradient_sum", "simulate_tracking", "simulate_failure_sweep"]


def run_tracking(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_tracking(tracking_from_params(params))


def run_failure_sweep(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_failure_sweep(sweep_from_params(params))


def run_author_replay(params: Mapping[str, Any]) -> SimulationResult:
    """The author's published tracking script, replayed without ROS (:mod:`mamp.uav.author`)."""
    return replay(author_from_params(params))


SUMMARY = (
    "Double-integrator UAVs (Eq. 3.114) take off from arbitrary ground positions to 1 m and then track a "
    "unicycle ground robot driving a path with a small circle, under the law of Eq. 3.116-3.118 "
    "(feedforward PD on s_i = e_i + Lambda e_i' plus the gradient of V = r + a/r). The MATLAB scenarios "
    "(3 UAVs; 5 UAVs with a failure at 20 s) and the Gazebo scenarios (3 UAVs; 4 UAVs with a failure at "
    "30 s) are run with the same double-integrator simulation: Gazebo and the Crazyflie experiments are not "
    "reproducible here; the experiments' scenarios (one UAV for 20 s, three for 30 s, four for 40 s with a failure at 15 s) "
    "are drawn as simulated counterparts of Figs 3.58 and 3.61-3.63. A failed UAV falls to the ground and leaves the others' potential. The closed loop "
    "is integrated with DOP853 at rtol 1e-11, so H of Eq. 3.122 is checked against Eq. 3.123 on the "
    "trajectory, and the centroid against its exact linear dynamics (Eq. 3.128). Gains, mass, a, start "
    "positions and the target's plan are not given and are chosen (m = 1 as in the analysis; errata). The "
    "author's published script (m = 0.05, k3 = 0.02, a 0.25-m circle) is run as an alternative, and a sweep "
    "of 1 to N-2 failures at random times goes beyond the dissertation."
)

START = "The black triangle at the target's start points along its initial heading."
FAILURE = ("The failure is the caption's small black circle, filled white with a dot at the exact position so that "
           "it stands out on the black target path.")
CENTRE = ("Panel (b) draws the target's whole path, from the same start as (a); the centre of the UAVs is drawn from "
          "the end of take-off (t = 8 s, diamonds), when tracking starts: the target has then driven 0.8 m "
          "(0.1 m/s for 8 s), which is where the centre's curve begins.")

EXPERIMENT_NOTE = ("Simulated, not the experiment: the double-integrator simulation of Eq. 3.114 with the law of "
                   "Eq. 3.116-3.118 (the gains of the MATLAB scenarios, chosen), with the experiment's UAV count and "
                   "duration, a 4-s take-off to 0.5 m and a chosen target plan and ground starts; the Crazyflie "
                   "experiment (low-level position control, flow-deck state estimation, 5-Hz filtered logs) is not "
                   "reproduced (uav.experiment_* are not-computational).")
ONE_UAV = ("With one UAV there is no potential term: the UAV converges to the target raised to the flight altitude, "
           "which is the 'specific distance' it keeps.")
CENTRE_EXP = ("Panel (b) draws the centre of the flying UAVs from the end of take-off (t = 4 s, diamonds). A centre "
              "that does not end within the 2-cm reconvergence tolerance, and a pair of UAVs closer than the 0.1-m "
              "safety distance, would be marked (the legend lists the marks drawn).")

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="uav",
    section="3.6",
    title="Velocity tracking of a ground target by multiple UAVs with collision avoidance",
    summary=SUMMARY,
    observations=observations,
    kinds={"tracking": run_tracking, "failure_sweep": run_failure_sweep, "author_replay": run_author_replay},
    figures=(
        FigureSpec("fig_3_56", "Robot Trajectories During a MATLAB Simulation of Scenario 1.", ("matlab_1",),
                   figures.fig_3_56, note="Gains, start positions and the target's plan are chosen (errata). " + START),
        FigureSpec("fig_3_57", "Robot Trajectories During a MATLAB Simulation of Scenario 2. The Position at "
                   "which One UAV Fails is Indicated by a Small Black Circle.", ("matlab_2",), figures.fig_3_57,
                   note=START + " " + FAILURE),
        FigureSpec("fig_3_59", "Robot Trajectories During a Gazebo Simulation of Scenario 1. (a) View in x-y "
                   "Plane of the Target and UAV Trajectories; (b) View in x-y Plane of Trajectories of the Target "
                   "and Center of UAV Formation.", ("gazebo_1",), figures.fig_3_59,
                   note="Gazebo is not run: the double-integrator simulation with the Gazebo scenario's UAV count "
                        "and duration. " + START + " " + CENTRE),
        FigureSpec("fig_3_60", "Robot Trajectories During a Gazebo Simulation of Scenario 2. The Position at "
                   "which One UAV Fails is Indicated by a Small Black Circle. (a) Target and UAV trajectories; "
                   "(b) Target and Center of UAV Formation.", ("gazebo_2",), figures.fig_3_60,
                   note="Gazebo is not run: the double-integrator simulation with the Gazebo scenario's UAV count, "
                        "failure time and duration. " + START + " " + CENTRE + " " + FAILURE),
        FigureSpec("fig_3_58_sim", "Simulated counterpart of Fig. 3.58 (in the dissertation an experiment figure with "
                   "the caption of Fig. 3.61): Scenario 1: One UAV Tracking the Ground Mobile Target. Total Duration: 20 "
                   "seconds. (a) Positions of the target and the UAV against time; (b) the UAV's distance to the target.",
                   ("exp_one_uav",), figures.fig_3_58_sim, note=EXPERIMENT_NOTE + " " + ONE_UAV),
        FigureSpec("fig_3_61_sim", "Simulated counterpart of Fig. 3.61 (an experiment in the dissertation): Scenario 1: "
                   "One UAV Tracking the Ground Mobile Target. Total Duration: 20 Seconds. The start and end points of "
                   "the UAV and the target are pointed out.", ("exp_one_uav",), figures.fig_3_61_sim,
                   note=EXPERIMENT_NOTE + " " + ONE_UAV + " " + START),
        FigureSpec("fig_3_62_sim", "Simulated counterpart of Fig. 3.62 (an experiment in the dissertation): Robot "
                   "Trajectories During an Experimental Trial (Duration: 30 s) of Scenario 1. (a) Target and UAV "
                   "trajectories; (b) Target and Center of the UAVs.", ("exp_1",), figures.fig_3_62_sim,
                   note=EXPERIMENT_NOTE + " Three UAVs, 30 s. " + START + " " + CENTRE_EXP),
        FigureSpec("fig_3_63_sim", "Simulated counterpart of Fig. 3.63 (an experiment in the dissertation): Robot "
                   "trajectories during an experimental trial (duration: 40 s) of Scenario 2. The position at which one "
                   "UAV fails is indicated by a small black circle. (a) Target and UAV trajectories; (b) Target and "
                   "Center of the UAVs; (c, added) distance of the centre from the target.", ("exp_2",),
                   figures.fig_3_63_sim,
                   note=EXPERIMENT_NOTE + " Four UAVs, 40 s; UAV 2 lands at t = 15 s (the results text; the set-up text "
                        "says after 30 s, errata). " + START + " " + FAILURE + " The black arrows of the text point at "
                        "it. " + CENTRE_EXP),
        FigureSpec("fig_3_lyapunov", "Not in the dissertation: H of Eq. 3.122 (left) and the centroid error of "
                   "Eq. 3.129 (right) over the four scenarios; H falls on every failure-free interval and drops "
                   "when a failed UAV leaves the sum.", figures.SCENARIOS, figures.fig_3_lyapunov,
                   note="MATLAB scenarios solid, Gazebo-like dashed (matlab_1 and gazebo_1 nearly coincide). Centroid "
                        "errors below 1e-11 m, integration rounding at rtol 1e-11, are drawn at that floor (a grey "
                        "line); the CSV keeps the raw values."),
        FigureSpec("fig_3_failure_sweep", "Not in the dissertation: longest reconvergence time of the centroid "
                   "(to 2 cm) and minimum pairwise distance when 1 to N-2 UAVs fail at random times "
                   "(N = 4, 5, 6; 3 seeds).", ("failure_sweep",), figures.fig_3_failure_sweep,
                   note="Open circles, N side by side and seeds slightly apart so that equal values stay visible; "
                        "y-axes from 0 to 5 % above the largest value."),
    ),
    tables=(
        TableSpec("table_3_failure_sweep", "Failure sweep: reconvergence time and minimum distance",
                  ("failure_sweep",), figures.table_3_failure_sweep),
    ),
    initial_state=('initial_positions_m',),  # perturbed under a numeric personality
)
