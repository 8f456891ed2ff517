"""Sec. 2.2: trajectory tracking control of a 3D octopus-inspired arm of Gough-Stewart segments.

Salimi Lafmejani et al. (2020), dissertation Sec. 2.2: each segment a 6-DoF UPS
Gough-Stewart platform (Eq. 2.38-2.41) with isovolumetric radii (Eq. 2.42-2.44), frames
from the tip to the base (Eq. 2.52), the robot Jacobian (Eq. 2.48-2.50), the
pseudo-inverse regulator (Eq. 2.54) and the switching tracker (Eq. 2.58), along five
references (Eq. 2.63-2.67); Table 2.1's controller timing.

Entry points: :func:`joint_rates` (the O(N) controller step), :func:`joint_rates_dense`
(the dense baseline), :func:`simulate_tracking` (Eq. 2.58 along a built-in reference or any
:data:`Curve`) and ``STUDY``. For one's own closed loop: :func:`vertical_arm` (an :class:`Arm`
and its initial state), :func:`closed_loop` (the right-hand side of Eq. 2.54 for a fixed target)
and :func:`moving_target_loop` (for a target that moves with time), integrated with
:func:`scipy.integrate.solve_ivp`; ``Arm.tip(y)[:3, 3]`` is the tip position (Eq. 2.45).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.octopus import figures
from mamp.octopus.controller import joint_rates, joint_rates_dense
from mamp.octopus.observations import observations
from mamp.octopus.settings import TimingSettings, TrackingSettings, from_params, sweep_from_params, tracking_from_params
from mamp.octopus.simulation import (
    Arm,
    Curve,
    RightHandSide,
    closed_loop,
    collapse_margin,
    initial_state,
    moving_target_loop,
    simulate_sweep,
    simulate_timing,
    simulate_tracking,
    tracking_rmse,
    vertical_arm,
)
from mamp.octopus.trajectories import REFERENCES, reference
from mamp.repro.results import SimulationResult
from mamp.repro.study import FigureSpec, Study, TableSpec

__all__ = ["STUDY", "joint_rates", "joint_rates_dense", "simulate_tracking", "simulate_sweep", "simulate_timing",
           "Arm", "Curve", "RightHandSide", "vertical_arm", "initial_state", "closed_loop", "moving_target_loop",
           "collapse_margin",
           "tracking_rmse", "reference", "REFERENCES", "TrackingSettings", "tracking_from_params"]


def run_tracking(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_tracking(tracking_from_params(params))


def run_sweep(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_sweep(sweep_from_params(params))


def run_timing(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_timing(from_params(TimingSettings, {k: (tuple(v) if isinstance(v, list) else v)
                                                        for k, v in params.items()}))


TRAJECTORIES = ("line", "ellipse", "sinusoid", "reach", "fetch")

SUMMARY = (
    "A 20-segment arm of 6-DoF Gough-Stewart platforms, 5 m long with a 0.25 m base radius, starts vertical. "
    "Primary reading of alpha = 0.095 (errata, issue 26, by the rule that definitions and figures outweigh a "
    "descriptive remark): Eq. 2.42's ratio r_b,i / r_a,i in each of 20 identical segments (Fig. 2.11), 0.25 m long "
    "each; every segment keeps its own volume by Eq. 2.44 along the run. The whole-arm taper (0.095 = tip / base "
    "radius of the arm, alpha = 0.095^(1/20) = 0.889 per segment, lengths 1.2 cm at the base to 1.06 m at the tip, as "
    "the text's remark on increasing lengths says) is run beside it on every claim, with plain Eq. 2.54 and with a "
    "limit-aware weighted least-norm resolution (weights max(1, (h0/h)^4), not in the text, errata). The arm "
    "tracks five references (Eq. 2.63-2.67) with the switching pseudo-inverse tracker (Eq. 2.58), K = 20, "
    "m = 21 points, gamma = 0.05 m; the RMSE is measured against the polyline of the 21 points the figures plot "
    "(the curve is the alternative). The simulation integrates every segment's pose under the twist that its "
    "Jacobian (Eq. 2.48) makes of the commanded leg rates; the tip and the frames are recomputed from the poses, "
    "the radii follow the isovolumetric rule (Eq. 2.44) and the leg lengths come from inverse kinematics "
    "(Eq. 2.40), so E' = -K E (Eq. 2.56) is checked, not assumed. The saved leg lengths are those of Eq. 2.40; "
    "the commanded rates are not their time derivative, since Eq. 2.48 holds the radii fixed (errata). Table 2.1's "
    "timing is measured for the text's method (dense 6 x 6N J_robot and pinv) and for an O(N) least-norm step, "
    "N = 10 to 1000; only the growth shape is compared with the paper's MATLAB times."
)

#: The study's declaration for the pipeline: its id, section, scenario kinds and runners, figures, tables and
#: benchmarks (a :class:`~mamp.repro.study.Study`, listed by :mod:`mamp.studies`).
STUDY = Study(
    id="octopus",
    section="2.2",
    title="Trajectory tracking control of 3D multi-segment manipulators",
    summary=SUMMARY,
    observations=observations,
    kinds={"tracking": run_tracking, "sweep": run_sweep, "timing": run_timing},
    timed_kinds=("timing",),
    figures=(
        FigureSpec("fig_2_12", "(a) Snapshots of the Simulated Hyper-Redundant Robot Tracking the Linear Trajectory "
                   "Eq. (2.63). Average Tracking RMSE = 0.032 cm. (b) Time Evolution of the Desired Position (x, y, z) "
                   "and Tracked Position (x_tip, y_tip, z_tip) of the Robot's Tip.", ("line",), figures.fig_2_12,
                   note="Our RMSE is in the panel title; the paper's unit is inconsistent with its text (errata)."),
        FigureSpec("fig_2_13", "(a) Snapshots of the Simulated Hyper-Redundant Robot Tracking the Elliptical Trajectory "
                   "(2.64). Average Tracking RMSE = 0.044 cm. (b) Time Evolution of the Desired Position (x, y, z) and "
                   "Tracked Position (x_tip, y_tip, z_tip) of the Robot's Tip.", ("ellipse",), figures.fig_2_13),
        FigureSpec("fig_2_14", "(a) Snapshots of the Simulated Robot Tracking the Sinusoidal Trajectory Eq. (2.65). "
                   "Average Tracking RMSE = 0.049 cm. (b) Time Evolution of the Desired Position (x, y, z) and Tracked "
                   "Position (x_tip, y_tip, z_tip) of the Robot's Tip.", ("sinusoid",), figures.fig_2_14),
        FigureSpec("fig_2_15", "(a) Snapshots of the Robot Tracking the Reaching and Fetching Reference Trajectories, "
                   "Eq. (2.66) and Eq. (2.67). Average Tracking RMSEs for Reaching and Fetching Are 0.051 cm and "
                   "0.057 cm, Respectively. (b), (c) Time Evolution of the Desired and Tracked Positions of the "
                   "Robot's Tip.", ("reach", "fetch"), figures.fig_2_15),
        FigureSpec("fig_2_motions", "Not in the dissertation: the four octopus motions along each trajectory (total "
                   "length, base-to-tip bending, largest segment torsion, first and last segment lengths ||p_i||; "
                   "segment lengths, not leg lengths or leg rates).",
                   TRAJECTORIES, figures.fig_2_motions,
                   note="Panels (a)-(d); one colour per trajectory (legend below), in (d) solid segment N and dotted "
                        "segment 1. The dotted line in (a) is the initial length. Torsions below 1e-3 deg are "
                        "rounding (the raw values reach 1e-14 deg) and are drawn at that floor (grey line); the CSV "
                        "keeps raw and plotted values. A run that stopped at a singular Jacobian lasts milliseconds "
                        "and shows as a point at t = 0 (its legend entry says when it stopped)."),
        FigureSpec("fig_2_timing", "Not in the dissertation: time per controller step against N (log axes), ours, "
                   "the dense pinv baseline and Table 2.1.", ("timing",), figures.fig_2_timing),
    ),
    tables=(
        TableSpec("table_2_1", "Table 2.1: calculation time of the controller per step (ms) against N: paper "
                  "(MATLAB, i7-8750H), ours (O(N) solve) and the dense pinv baseline, measured in one process",
                  ("timing",), figures.table_2_1),
        TableSpec("table_2_rmse_segments", "Tracking RMSE against the number of segments N (Sec. 2.2.3)",
                  ("segment_sweep",), figures.table_2_rmse_segments),
        TableSpec("table_2_alpha_readings", "Not in the dissertation: the five references at N = 20 under the "
                  "readings of alpha = 0.095: the whole-arm taper (tip / base radius of the arm = 0.095, the claims' "
                  "reading row taper; alpha per segment = taper^(1/N)), per segment (r_b,i / r_a,i = 0.095 for "
                  "every segment, identical segments, primary), and the tapers 0.358 = 0.95^20, 0.7 and 1 = no taper",
                  ("alpha_readings",), figures.table_2_alpha_readings),
    ),
    initial_state=('initial_length_m',),  # perturbed under a numeric personality
)
