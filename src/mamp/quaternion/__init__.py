"""Sec. 3.2: quaternion-based position stabilization of a nonholonomic robot with obstacle avoidance.

Salimi Lafmejani et al. (2020), dissertation Sec. 3.2: the unicycle (Eq. 3.23, shared in
:mod:`mamp.robots.unicycle`), the position controller computed from ``x, y, q_z, q_w``
(Eq. 3.28-3.30), its closed loop and reduced system (Eq. 3.31-3.43), and the obstacle-
avoiding law with a potential field (Eq. 3.44-3.54).

Entry points: :func:`position_control`, :func:`avoidance_control`, the fields of
:mod:`mamp.quaternion.fields`, and ``STUDY`` (what the workflow runs).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.quaternion import figures
from mamp.quaternion.author import author_avoidance_from_params, replay_avoidance
from mamp.quaternion.controller import avoidance_control, avoidance_control_gradient, position_control
from mamp.quaternion.observations import observations
from mamp.quaternion.settings import AvoidanceSettings, PortraitSettings, PositionSettings, from_params
from mamp.quaternion.simulation import simulate_avoidance, simulate_portrait, simulate_position
from mamp.repro.results import SimulationResult
from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

__all__ = ["STUDY", "position_control", "avoidance_control", "avoidance_control_gradient", "simulate_position",
           "simulate_portrait", "simulate_avoidance"]


def run_portrait(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_portrait(from_params(PortraitSettings, params))


def run_position(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_position(from_params(PositionSettings, params))


def run_author_avoidance(params: Mapping[str, Any]) -> SimulationResult:
    """The author's MATLAB obstacle-avoidance script, replayed (:mod:`mamp.quaternion.author`)."""
    return replay_avoidance(author_avoidance_from_params(params))


def run_avoidance(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_avoidance(from_params(AvoidanceSettings, params))


AVOIDANCE = ("fig_3_15_nav", "fig_3_15_art", "fig_3_15_nav_gradient", "fig_3_15_art_gradient", "fig_3_15_nav_ratio3",
             "fig_3_15_nav_ratio1p2", "sweep_nav_polar", "sweep_nav_gradient", "sweep_art_polar", "sweep_art_gradient",
             "fig_3_18_sim_nav", "fig_3_18_sim_art")

SUMMARY = (
    "The unicycle (Eq. 3.23) is driven by Eq. (3.29)-(3.30), computed from the measurements x, y, q_z, q_w "
    "only (no angle is ever computed), from 12 initial configurations (Fig. 3.14) and over a grid of the "
    "reduced system (3.32)-(3.33) (Fig. 3.13); the obstacle-avoiding law (3.44) runs with a Rimon-Koditschek "
    "navigation function and a Khatib attractive-repulsive field (Fig. 3.15) and in simulated counterparts of "
    "the experiments (Figs 3.16-3.19). Closed forms, invariants and clearances are recomputed from the "
    "integrated plant state. Obstacle layouts and initial configurations are not given: ours are chosen and "
    "listed in the config. **Finding:** in Eq. (3.44) both v and omega carry the factor mu = ||grad phi||, so "
    "mu only changes the speed along a path that the field does not shape: the path is that of the "
    "obstacle-free law, rho |sin beta|^(-k_v/(k_w-k_v)) = const (a circle through the origin for k_w = 2 k_v). "
    "Whether a run collides is decided by the initial configuration alone; the theorem's collision-avoidance "
    "claim does not hold in general (see the claims and observations)."
)

SAME_PATHS = ("The finding drawn in the figure's note: both fields give the same path from each start (the largest "
              "Hausdorff distance between the two polylines, in the note and the CSV column paths_apart_max_m, is "
              "below 1 cm), because mu = ||grad phi|| multiplies v and omega alike in Eq. (3.44); the field changes "
              "only the speed along the path (Fig. 3.19). Colour bars: the field's contour values.")

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="quaternion",
    section="3.2",
    title="Position stabilization of a nonholonomic robot with static obstacle avoidance",
    summary=SUMMARY,
    observations=observations,
    kinds={"portrait": run_portrait, "position": run_position, "avoidance": run_avoidance,
           "author_avoidance": run_author_avoidance},
    figures=(
        FigureSpec("fig_3_13", "The Phase Portrait of the Closed-Loop System when the (a) Negative and (b) "
                   "Positive Controller Gains are Used.", ("portrait_negative", "portrait_positive"), figures.fig_3_13,
                   note="Gains not given for Fig. 3.13: those of Fig. 3.14 (-0.1, -0.5 and 0.1, 0.5). Axes span the "
                   "trajectories and every equilibrium of the data, 4 % wider."),
        FigureSpec("fig_3_14", "Stabilization of a Simulated Nonholonomic WMR to the Origin from Different Initial "
                   "Configurations, Using Negative Controller Gains k_v = -0.1 and k_omega = -0.5 (1 to 6), and "
                   "Positive Controller Gains k_v = 0.1 and k_omega = 0.5 (7 to 12). The Robot's Heading at Each "
                   "Initial Configuration is Indicated by a Green Arrow.", ("fig_3_14",), figures.fig_3_14,
                   note="Initial configurations chosen (not given); cases 4, 6 (beta0 = 0, 2 pi) and 7, 10 "
                   "(beta0 = pi, -pi) are those of Remark 3.2.6."),
        FigureSpec("fig_3_15", "Stabilization of a simulated nonholonomic WMR to the origin from different initial "
                   "configurations, while avoiding collisions with obstacles, using our proposed controller with the "
                   "potential field phi defined as (a) a navigation function (Koditschek, 1987); (b) an "
                   "attractive-repulsive potential field (Khatib, 1985).", ("fig_3_15_nav", "fig_3_15_art"),
                   figures.fig_3_15,
                   note="Obstacle layout, gains (k_v = -0.5, k_w = 2 k_v) and the 7 starts (4 m from the origin, "
                   "beta0 = 45 deg) are chosen; Eq. (3.44) as printed (alpha = polar angle). Red crosses: collisions. " + SAME_PATHS),
        FigureSpec("fig_3_15_gradient", "Not in the dissertation: Fig. 3.15 with alpha in Eq. (3.44) read as the "
                   "direction of grad phi (the alternative reading, errata).",
                   ("fig_3_15_nav_gradient", "fig_3_15_art_gradient"), figures.fig_3_15_gradient),
        FigureSpec("fig_3_16_sim", "Simulated counterpart of Fig. 3.16 (an experiment in the dissertation): the "
                   "position controller with (a) negative gains, producing backward motion, and (b) positive gains, "
                   "producing forward motion. The robot's heading at its initial configuration is indicated by a "
                   "green arrow, and its trajectory is plotted as a yellow dashed line.", ("fig_3_16_sim",),
                   figures.fig_3_16_sim,
                   note="Simulated, not the experiment: gains from the caption, initial configurations chosen. Scenario 1 "
                   "in the caption's yellow dashes, scenario 2 in purple dash-dots."),
        FigureSpec("fig_3_17_sim", "Simulated counterpart of Fig. 3.17 (an experiment in the dissertation): time "
                   "evolution of rho, the robot's distance to the target position, in the runs of fig_3_16_sim.",
                   ("fig_3_16_sim",), figures.fig_3_17_sim, note="Simulated, not the experiment."),
        FigureSpec("fig_3_18_sim", "Simulated counterpart of Fig. 3.18 (an experiment in the dissertation): the "
                   "obstacle avoidance controller with phi defined as (a) a navigation function; (b) an "
                   "attractive-repulsive potential field, 6 obstacles, a 2.5 m boundary for (a).",
                   ("fig_3_18_sim_nav", "fig_3_18_sim_art"), figures.fig_3_18_sim,
                   note="Simulated, not the experiment: obstacle layout and starts chosen. " + SAME_PATHS),
        FigureSpec("fig_3_19_sim", "Simulated counterpart of Fig. 3.19 (an experiment in the dissertation): time "
                   "evolution of phi and ||grad phi||, phi = psi or phi = U, in the runs of fig_3_18_sim.",
                   ("fig_3_18_sim_nav", "fig_3_18_sim_art"), figures.fig_3_19_sim, note="Simulated, not the experiment."),
    ),
    tables=(
        TableSpec("table_3_avoidance", "Eq. (3.44): collisions and convergence by field, reading of alpha, gains "
                  "and starts (the sweeps use 30 seeded random starts)", AVOIDANCE, figures.table_3_avoidance),
    ),
    benchmarks=(
        BenchmarkSpec("bench_3_quaternion_controller", "Time per evaluation of Eq. (3.29)-(3.30) and Eq. (3.44)",
                      lambda: _controller_benchmark()),
    ),
    initial_state=('starts', 'rho0_m', 'beta0_over_pi'),  # perturbed under a numeric personality
)


def _controller_benchmark():
    from mamp.quaternion.benchmark import controller_benchmark

    return controller_benchmark()
