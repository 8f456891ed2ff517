"""Sec. 2.1: decentralized consensus control of a planar soft continuum robot.

Salimi Lafmejani et al. (2020e), dissertation Sec. 2.1: the rigid-link RPR model
(Eq. 2.1-2.2), the decentralized position regulator (Eq. 2.3-2.6), the switching
trajectory tracker (Eq. 2.7-2.9) and the convergence analysis (Eq. 2.10-2.37).

Entry points: :func:`simulate_regulation`, :func:`simulate_tracking`,
:func:`segment_rate` (the per-segment law) and ``STUDY`` (what the workflow runs).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.consensus import figures
from mamp.consensus.observations import observations
from mamp.consensus.controller import robot_rates, segment_rate
from mamp.consensus.settings import (
    OvershootSweepSettings,
    RateSweepSettings,
    RegulationSettings,
    from_params,
    spacing_study_from_params,
    tracking_from_params,
)
from mamp.consensus.simulation import (
    simulate_overshoot_sweep,
    simulate_rate_sweep,
    simulate_regulation,
    simulate_spacing_study,
    simulate_tracking,
)
from mamp.repro.results import SimulationResult
from mamp.repro.study import BenchmarkSpec, FigureSpec, Study, TableSpec

__all__ = ["STUDY", "robot_rates", "segment_rate", "simulate_regulation", "simulate_tracking",
           "simulate_rate_sweep", "simulate_spacing_study", "simulate_overshoot_sweep"]


def run_regulation(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_regulation(from_params(RegulationSettings, params))


def run_tracking(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_tracking(tracking_from_params(params))


def run_spacing_study(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_spacing_study(spacing_study_from_params(params))


def run_rate_sweep(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_rate_sweep(from_params(RateSweepSettings, params))


def run_overshoot_sweep(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_overshoot_sweep(from_params(OvershootSweepSettings, params))


REGULATION = ("regulation_slow", "regulation_fast")

SUMMARY = (
    "A 5-segment robot regulated to a point with K = 0.0382 < lambda2 = 0.382 and K = 0.764 > lambda2 "
    "(Figs 2.4-2.8), a 15-segment robot tracking \"ASU\" (Fig. 2.9), and the K-versus-lambda2 sweep. The "
    "simulation integrates each segment's joint state under the decentralized law of Eq. (2.3); the tip "
    "and the global vectors are recomputed from the joint state, so the consensus dynamics of Eq. (2.19) "
    "are checked, not assumed."
)

TIME_LABELS = ("Time labels are placed where they keep clear of the links, letters and other labels, with thin "
               "leader lines to the tips they name.")

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="consensus",
    section="2.1",
    title="Position stabilization and trajectory tracking of 2D multi-segment manipulators",
    summary=SUMMARY,
    observations=observations,
    kinds={
        "regulation": run_regulation,
        "tracking": run_tracking,
        "spacing_study": run_spacing_study,
        "rate_sweep": run_rate_sweep,
        "overshoot_sweep": run_overshoot_sweep,
    },
    figures=(
        FigureSpec("fig_2_4", "Length of Prismatic Joints Over Time for a Simulated 5-Link Serial Robot, "
                   "Equivalent to a 5-Segment Soft Continuum Robot, that is Controlled by the Position "
                   "Regulator (2.3) with Gain K = 0.0382.", ("regulation_slow",), figures.fig_2_4),
        FigureSpec("fig_2_5", "Length of Prismatic Joints Over Time for a Simulated 5-Link Serial Robot, "
                   "Equivalent to a 5-Segment Soft Continuum Robot, that is Controlled by the Position "
                   "Regulator (2.3) with Gain K = 0.764.", ("regulation_fast",), figures.fig_2_5,
                   note="The text calls Fig. 2.5 a snapshot figure; we follow the caption (errata)."),
        FigureSpec("fig_2_6", "Plots of Tracking Error ||E(t)||_2 Over Time During the Position Regulator "
                   "Simulations. The Gain K = 0.764 Results in Faster Convergence of the Robot's Tip to the "
                   "Target Point than the Gain K = 0.0382.", REGULATION, figures.fig_2_6,
                   note="Both runs are drawn down to a floor (grey line), the error below which the fast run departs "
                        "from Eq. 2.26 by more than 1 % (integration rounding); the slow run ends above it, at 400 s."),
        FigureSpec("fig_2_7", "Configuration Over Time of the Simulated 5-Link Robot when Controlled by the "
                   "Position Regulator (2.3) with Gain K = 0.0382. The Robot Reconfigures from its Initial "
                   "Configuration to Approach the Target Point with its Tip. Intermediate Configurations are "
                   "Shown in Gray.", ("regulation_slow",), figures.fig_2_7, note=TIME_LABELS),
        FigureSpec("fig_2_8", "Configuration Over Time of the Simulated 5-Link Robot when Controlled by the "
                   "Position Regulator (2.3) with Gain K = 0.764. The Robot Reconfigures from its Initial "
                   "Configuration to Approach the Target Point with its Tip. Intermediate Configurations are "
                   "Shown in Gray.", ("regulation_fast",), figures.fig_2_8, note=TIME_LABELS),
        FigureSpec("fig_2_9", "Configuration Over Time of a Simulated 15-Link Robot, Equivalent to a "
                   "15-Segment Soft Continuum Robot, when Controlled by the Trajectory Tracking Controller "
                   "(2.8) with Gain K = 0.25. The Robot Reconfigures such that its Tip Moves Between a Series "
                   "of Points Defined Along a Trajectory that Spells ASU. Intermediate Configurations and "
                   "Their Corresponding Times Are Shown in Gray. The Average RMSE of Tracking is 0.024 cm.",
                   ("asu",), figures.fig_2_9,
                   note="Letter shapes and point spacing are our design (errata). " + TIME_LABELS),
        FigureSpec("fig_2_rates", "Not in the dissertation: decay rates of the tip error and of the "
                   "disagreement of the segment vectors over K / lambda2 for N = 3, 5, 10, 20 (Eq. 2.26, 2.28).",
                   ("rate_sweep",), figures.fig_2_rates,
                   note="(a) one ring size per N (largest for N = 3), so rates that coincide across N show as concentric "
                        "rings; the title gives their largest spread when it is under 1 %. (b) one colour per K / lambda2 from a sequential map, read on the colour bar; "
                        "solid K < lambda2, dashed K > lambda2."),
        FigureSpec("fig_2_rmse_spacing", "Not in the dissertation: the ASU average RMSE against the spacing of "
                   "the points of P.", ("asu_spacing",), figures.fig_2_rmse_spacing,
                   note="The legend sits below the axes, clear of the curves and of the paper's 0.024 cm line."),
    ),
    tables=(
        TableSpec("table_2_rates", "Decay rates over K / lambda2 and N (Eq. 2.26, 2.28)", ("rate_sweep",),
                  figures.table_2_rates),
        TableSpec("table_2_overshoot_region", "Overshoot of the link lengths over K / lambda2 and six starts "
                  "(5 segments): where 'no overshoot for K < lambda2' holds", ("overshoot_sweep",),
                  figures.table_2_overshoot_region),
        TableSpec("table_2_rmse_spacing", "ASU RMSE versus point spacing", ("asu_spacing",),
                  figures.table_2_rmse_spacing),
    ),
    benchmarks=(
        BenchmarkSpec("bench_2_controller", "Time per evaluation of Eq. (2.3) for the whole robot",
                      lambda: _controller_benchmark()),
    ),
    initial_state=('initial_lengths_m', 'initial_directions_deg', 'initial_bend_deg'),  # perturbed under a numeric personality
)


def _controller_benchmark():
    from mamp.consensus.benchmark import controller_benchmark

    return controller_benchmark()
