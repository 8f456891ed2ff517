"""Sec. 3.1: H-infinity versus classical trajectory tracking of a three-wheeled omnidirectional robot.

Dissertation Sec. 3.1: the point-mass model and LMI realization (Eq. 3.1-3.8), the
classical controller (Eq. 3.9-3.12), the H-infinity state feedback by the bounded real
lemma (Eq. 3.13-3.16), the simulations (Eq. 3.17-3.20) and the wheel-level maps of the
experiments (Eq. 3.21-3.22).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.omni import figures
from mamp.omni.lmi import bounded_gain, hinf_norm_hamiltonian, hinf_norm_sweep, minimum_gamma
from mamp.omni.observations import observations
from mamp.omni.settings import lmi_from_params, readings_from_params, tracking_from_params, wheel_from_params
from mamp.omni.simulation import simulate_lmi, simulate_readings, simulate_tracking, simulate_wheels
from mamp.repro.results import SimulationResult
from mamp.repro.study import FigureSpec, Study, TableSpec

__all__ = ["STUDY", "minimum_gamma", "bounded_gain", "hinf_norm_sweep", "hinf_norm_hamiltonian",
           "simulate_tracking", "simulate_readings"]


def run_tracking(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_tracking(tracking_from_params(params))


def run_lmi(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_lmi(lmi_from_params(params))


def run_readings(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_readings(readings_from_params(params))


def run_wheels(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_wheels(wheel_from_params(params))


THIRD_PANEL = "Panel (c), our own LMI gain (literal bounded real lemma backed off to 1.05 gamma*), is an addition."

ERROR_NORMS = (" Shaded: each run's cycle of the maxima (dashed), the first whole cycle after the per-cycle maxima "
               "stop decreasing by more than 5 %. The y-axis holds every sample, start-up transient included (5 % "
               "above the largest); where the transient is more than 2.5 times the steady part (the circle), an inset "
               "shows the steady part from the earliest shaded cycle on, on its own scale.")

EXPERIMENT_NOTE = ("Simulated, not the experiment: the first seconds of the Sec. 3.1.3 simulation (the run of Figs 3.3-3.6: "
                   "point mass, Eq. 3.19 disturbance and noise, primary reading with the robot at rest at the origin, "
                   "3.6 m from the circle's start and 0.5 m from the bowtie's), with the classical and Eq. 3.20 gains the experiment used. The robot "
                   "of Fig. 3.7, its wheel friction, odometry and start are not reproduced (omni.experiment_* are "
                   "not-computational). Dotted: the maxima the text states for the experiment, for comparison only. A panel "
                   "whose start-up transient is more than 2.5 times its later part gets an inset from the second cycle on.")

EXPERIMENT_NOTE_PATHS = (
    "Simulated, not the experiment: the runs of Figs 3.3-3.6 (and of 3.9_sim, 3.11_sim) over the first 25 s (circle) and "
    "10 s (bowtie), the durations of the experiments' error-norm figures 3.9 and 3.11; no new scenario. The text says the "
    "experiment figures show 'one full cycle' (Sec. 3.1.4): the last whole reference cycle [k T, (k+1) T], T = 2 pi s, "
    "that ends within that time is bold, with the robot's pose every T/8 (triangle along its heading) and a grey segment "
    "to the reference point of the same instant. For the bowtie that is the first cycle, start-up included (10 s hold "
    "one whole cycle). The failed claims of the run (its maxima) are named above the panels; Figs 3.4 / 3.6 give their "
    "values.")

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="omni",
    section="3.1",
    title="H-infinity versus classical trajectory tracking of a holonomic robot",
    summary=(
        "The omnidirectional robot as a point mass tracks a circle and a bowtie under the disturbance and noise of "
        "Eq. (3.19), with the classical controller and the H-infinity gain of Eq. (3.20), and with our own gain from "
        "the bounded real lemma. The mass, the initial state, the cycle of the maxima and whether the errors are true "
        "or measured are not given: the figures use the primary reading (m = 1 kg, printed feedforward, start at rest "
        "at the origin, true-state errors, maxima over the first whole cycle after the per-cycle maxima stop decreasing by "
        "more than 5 %) and the readings table runs all 64 readings (four windows since issue 26 added the on-trajectory one; "
        "the measured-error reading of Eq. 3.10-3.11 is judged beside each claim). The experiments' error-norm figures (3.9, 3.11) get "
        "simulated counterparts: the same runs over the experiments' 25 s and 10 s, beside the maxima stated for the "
        "experiments."
    ),
    observations=observations,
    kinds={"tracking": run_tracking, "lmi": run_lmi, "readings": run_readings, "wheel_level": run_wheels},
    figures=(
        FigureSpec("fig_3_3", "Trajectory of a Simulated Three-Wheeled Omnidirectional Robot that Tracks the Circular "
                   "Reference Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The Full-State "
                   "Feedback H-infinity-Optimal Controller.", ("circle",), figures.fig_3_3, note=THIRD_PANEL),
        FigureSpec("fig_3_4", "Norm of the Pose and Twist Errors Over 50 s of the Simulations in which the Robot Tracks "
                   "the Circular Reference Trajectory Using (a) The Classical Full-State Feedback Controller, (b) The "
                   "Full-State Feedback H-infinity-Optimal Controller.", ("circle",), figures.fig_3_4,
                   note=THIRD_PANEL + ERROR_NORMS),
        FigureSpec("fig_3_5", "Trajectory of a Simulated Three-Wheeled Omnidirectional Robot that Tracks the Bowtie "
                   "Reference Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The Full-State "
                   "Feedback H-infinity-Optimal Controller.", ("bowtie",), figures.fig_3_5, note=THIRD_PANEL),
        FigureSpec("fig_3_6", "Norm of the Pose and Twist Errors Over 50 s of the Simulations in which the Robot Tracks "
                   "the Bowtie Reference Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The "
                   "Full-State Feedback H-infinity-Optimal Controller.", ("bowtie",), figures.fig_3_6,
                   note=THIRD_PANEL + ERROR_NORMS),
        FigureSpec("fig_3_8_sim", "Simulated counterpart of Fig. 3.8 (an experiment in the dissertation): Snapshots "
                   "of the Trajectory of the Simulated Three-wheeled Omnidirectional Robot Tracking the Circular Reference "
                   "Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The Full-State Feedback "
                   "H-infinity-Optimal Controller, over the first 25 s (the duration of Fig. 3.9).", ("circle",),
                   figures.fig_3_8_sim, note=EXPERIMENT_NOTE_PATHS),
        FigureSpec("fig_3_9_sim", "Simulated counterpart of Fig. 3.9 (an experiment in the dissertation): Norm of the "
                   "Pose and Twist Errors Over 25 s of the Simulation in which the Robot Tracks the Circular Reference "
                   "Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The Full-State Feedback "
                   "H-infinity-Optimal Controller.", ("circle",), figures.fig_3_9_sim, note=EXPERIMENT_NOTE),
        FigureSpec("fig_3_10_sim", "Simulated counterpart of Fig. 3.10 (an experiment in the dissertation): Snapshots "
                   "of the Simulated Robot's Trajectory Tracking the Bowtie Reference Trajectory Using (a) The Classical "
                   "Full-State Feedback Controller; (b) the Full-State Feedback H-infinity-Optimal Controller, over the "
                   "first 10 s (the duration of Fig. 3.11).", ("bowtie",), figures.fig_3_10_sim,
                   note=EXPERIMENT_NOTE_PATHS),
        FigureSpec("fig_3_11_sim", "Simulated counterpart of Fig. 3.11 (an experiment in the dissertation): Norm of the "
                   "Pose and Twist Errors Over 10 s of the Simulation in which the Robot Tracks the Bowtie Reference "
                   "Trajectory Using (a) The Classical Full-State Feedback Controller; (b) The Full-State Feedback "
                   "H-infinity-Optimal Controller.", ("bowtie",), figures.fig_3_11_sim, note=EXPERIMENT_NOTE),
        FigureSpec("fig_3_readings", "Not in the dissertation: the eight maxima of Sec. 3.1.3 in every reading of the "
                   "grid (grey; a reading whose run has no settled window is missing), the primary reading (blue) and the "
                   "paper's values (red).", ("readings",),
                   figures.fig_3_readings),
    ),
    tables=(
        TableSpec("table_3_lmi", "H-infinity formulations: gamma, gains and independent norm checks", ("lmi",),
                  figures.table_3_lmi),
        TableSpec("table_3_readings", "Maxima over one cycle in every reading", ("readings",), figures.table_3_readings),
    ),
    initial_state=('initial_states',),  # perturbed under a numeric personality
)
