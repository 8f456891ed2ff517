"""Sec. 3.4: trajectory tracking by multiple nonholonomic robots with control barrier conditions.

Salimi Lafmejani, dissertation Sec. 3.4: the centralized NMPC of Eq. (3.93) (tracking loss
Eq. 3.92 on desired states and inputs, the modified unicycle of Eq. 3.94 (the consistent form
of Eq. 3.81) predicted by Euler, multiple shooting) with inter-robot (Eq. 3.86-3.87) and
robot-obstacle (Eq. 3.88-3.89) control barrier conditions, gamma(h) = beta h, run on the engine
:mod:`mamp.nmpc` against the exact modified-unicycle plant. Three scenarios of Sec. 3.4.3
(Intersection Cross, Lane Merging, Lane Changing; Figs 3.45-3.47), with and without three
static obstacles, with CBCs at beta = 0.1 and 0.2, the discrete-form CBC and the plain distance
constraint of Sec. 3.3.

Entry points: :func:`simulate_track`, :func:`simulate_layout` and ``STUDY``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.nmpc_cbf import figures
from mamp.nmpc_cbf.observations import observations
from mamp.nmpc_cbf.settings import track_from_params
from mamp.nmpc_cbf.simulation import simulate_layout, simulate_track
from mamp.repro.results import SimulationResult
from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

__all__ = ["STUDY", "simulate_layout", "simulate_track"]


def run_track(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_track(track_from_params(params))


def run_layout(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_layout(track_from_params(params))



ALL_TRACK_RUNS = figures.track_runs()

SUMMARY = (
    "The centralized NMPC of Eq. (3.93): four robots track desired trajectories (loss Eq. 3.92, Q = diag(2, 2, "
    "0.5), R = diag(0.5, 0.05), Ts = 0.05 s, Np = 30, v in [0, 0.2] m/s, omega in [-1.5, 1.5] rad/s) among three "
    "known static circular obstacles, with the inter-robot and robot-obstacle control barrier conditions of "
    "Eq. (3.86) and (3.88), gamma(h) = beta h. The robot model is the modified unicycle of a point a = 0.05 m "
    "(chosen) ahead of the wheel axle in its consistent form (Eq. 3.94; Eq. 3.81 puts a omega inside g and flips "
    "the sign of the y row, see the errata); the NMPC predicts with its Euler step, the plant is its exact "
    "solution. The CBC is imposed as the text writes it (continuous form: grad h . f + beta h >= 0 at each "
    "predicted step, beta in 1/s) and, as a documented alternative, in discrete form (h(k+1) - h(k) + beta h(k) "
    ">= 0, beta per step); the plain distance constraints of Sec. 3.3 replace the CBCs in a third variant. The "
    "desired trajectories (our design after Figs 3.45-3.47, in the config) are consistent with the model: the "
    "axle follows a lane path with its heading along the tangent, and the desired inputs are its speed and turn "
    "rate. Clearances and CBC residuals are recomputed from the plant, between samples too. Runs last 40 s "
    "(4-m paths, 25 s after the last designed conflict; issue 27), 100 s for the run-length repairs of the free "
    "layouts; both CBC forms on every layout, beta = 0.2 and the distance constraints with obstacles. Animations "
    "of the three scenarios (beta = 0.1, with obstacles) are separate targets, linked below, each with its outcome."
)

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="nmpc_cbf",
    section="3.4",
    title="Trajectory tracking control of multiple nonholonomic robots with collision and deadlock avoidance",
    summary=SUMMARY,
    observations=observations,
    kinds={"track": run_track, "layout": run_layout},
    timed_kinds=("track",),    # the tracking runs measure the solve times of the timing claims
    figures=(
        FigureSpec("fig_3_45", "Overhead View of the Initial Configurations and Desired Trajectories of the Robots "
                   "in an Intersection Cross Scenario with Obstacles (gray circles).", ("cross_layout",),
                   figures._overview("cross_layout", "Intersection Cross with obstacles"),
                   note="Our design after the caption and Sec. 3.4.3 (coordinates are not given)."),
        FigureSpec("fig_3_46", "Overhead View of the Initial Configurations and Desired Trajectories of the Robots "
                   "in a Lane Merging Scenario with Obstacles (Gray Circles).", ("merge_layout",),
                   figures._overview("merge_layout", "Lane Merging with obstacles"),
                   note="Our design: the robots start on two side lanes and merge onto the one line."),
        FigureSpec("fig_3_47", "Overhead View of the Initial Configurations and Desired Trajectories of the Robots "
                   "in a Lane Changing Scenario with Obstacles (Gray Circles).", ("change_layout",),
                   figures._overview("change_layout", "Lane Changing with obstacles"),
                   note="Our design: side-by-side robots swap lanes twice."),
        *(FigureSpec(f"fig_3_cbf_{layout}_paths", f"Not in the dissertation (videos only): {title}, the robots' "
                     "actual trajectories (plant) against the desired ones for every variant.",
                     figures.scenarios_of(layout), figures._paths(layout))
          for layout, title in figures.LAYOUTS.items()),
        *(FigureSpec(f"fig_3_cbf_{layout}_signals", f"Not in the dissertation (videos only): {title}, tracking "
                     "error, smallest robot-robot and robot-obstacle clearances (every variant) and the inputs over "
                     "time.", figures.scenarios_of(layout), figures._signals(layout))
          for layout, title in figures.LAYOUTS.items()),
        FigureSpec("fig_3_cbf_a_sweep", "Not in the dissertation (a is not given): Lane Changing with obstacles, "
                   "CBC beta = 0.1, against the offset a of Eq. (3.94).", figures.A_SWEEP, figures.a_sweep_figure),
    ),
    tables=(
        TableSpec("table_3_cbf_runs", "Every run of Sec. 3.4: constraint, clearances, CBC residual, tracking and "
                  "solver record", ALL_TRACK_RUNS, figures.runs_table),
        TableSpec("table_3_cbf_a_sweep", "The offset a of Eq. (3.94): Lane Changing with obstacles, CBC beta = 0.1",
                  figures.A_SWEEP, figures.a_sweep_table),
    ),
    benchmarks=(
        BenchmarkSpec("nmpc_cbf_timing", "NMPC-CBC solve time per step (wall, after the first solve) with its ratio "
                      "to Ts (from results/nmpc_cbf; beside tables/nmpc_timing of Sec. 3.3)",
                      figures.nmpc_cbf_timing_table),
    ),
    initial_state=('start_lateral_m',),  # perturbed under a numeric personality
)
