"""Figures 3.56, 3.57, 3.59, 3.60 and the Lyapunov and failure-sweep figures, from saved results.

Each function takes saved results (scenario -> result) and returns the figure and a table
of exactly what it plots.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.markers import MarkerStyle
from matplotlib.transforms import Affine2D

from mamp.repro.results import SimulationResult
from mamp.repro.style import PALETTE, new_figure

SCENARIOS = ("matlab_1", "matlab_2", "gazebo_1", "gazebo_2")
# centroid errors below 1e-11 m are integration rounding (rtol 1e-11 on metre-sized states): drawn at this floor
CENTROID_FLOOR_M = 1e-11


SAFETY_DISTANCE_M = 0.1  # the safety distance chosen in the claims (about a Crazyflie 2.1's 92 mm size)
MARGIN = 0.05  # fraction of the data range added on each side of a data-driven axis limit


def _padded(low: float, high: float, margin: float = MARGIN) -> tuple[float, float]:
    """Axis limits from the data range, widened by ``margin`` of it on each side."""
    pad = margin * (high - low) if high > low else max(abs(high), 1.0) * margin
    return low - pad, high + pad


def _heading_marker(theta_rad: float) -> MarkerStyle:
    """A triangle pointing along the heading ``theta_rad`` (0 = +x, pi/2 = +y)."""
    return MarkerStyle(">", transform=Affine2D().rotate_deg(float(np.degrees(theta_rad))))


def _target_start(ax, result: SimulationResult) -> None:
    """The target's start: a black triangle pointing where the target leaves (its initial heading)."""
    start = result.arrays["target_pos"][0, :2]
    ax.plot(*start, color="k", ls="none", marker=_heading_marker(result.arrays["target_theta"][0]), ms=9, zorder=5,
            label="target start (pointing along its heading)")


def _failure_circle(ax, x: float, y: float, label: str) -> None:
    """The caption's small black circle, filled white and drawn on top so it stands out on the black target path."""
    ax.plot(x, y, "o", mfc="white", mec="k", ms=9, mew=2.0, zorder=6, label=label)
    ax.plot(x, y, "o", color="k", ms=2.5, zorder=7)


def _xy_panel(ax, result: SimulationResult) -> pd.DataFrame:
    """Target and UAV paths in the x-y plane; failures as small black circles."""
    t, pos, target = result.arrays["t"], result.arrays["pos"], result.arrays["target_pos"]
    ax.plot(target[:, 0], target[:, 1], color="k", lw=2.2, label="target (WMR)")
    _target_start(ax, result)
    frames = [pd.DataFrame({"agent": "target", "t_s": t, "x_m": target[:, 0], "y_m": target[:, 1]})]
    failed = {int(u) - 1: k for k, u in enumerate(result.arrays["failure_uavs"])}
    for i in range(pos.shape[1]):
        colour = PALETTE[(i + 1) % len(PALETTE)]
        ax.plot(pos[:, i, 0], pos[:, i, 1], color=colour, lw=1.1, label=f"UAV {i + 1}")
        ax.plot(*pos[0, i, :2], "s", color=colour, ms=5, mfc="none")
        if i not in failed:
            ax.plot(*pos[-1, i, :2], "o", color=colour, ms=5)
        frames.append(pd.DataFrame({"agent": f"uav_{i + 1}", "t_s": t, "x_m": pos[:, i, 0], "y_m": pos[:, i, 1]}))
    for i, k in failed.items():
        x, y = result.arrays["failure_positions"][k, :2]
        _failure_circle(ax, x, y, f"UAV {i + 1} fails (t = {result.arrays['failure_times'][k]:g} s)")
    ax.plot([], [], "s", color="0.4", mfc="none", ms=5, label="start (ground)")
    ax.plot([], [], "o", color="0.4", ms=5, label="end")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return pd.concat(frames, ignore_index=True)


def _centroid_panel(ax, result: SimulationResult) -> pd.DataFrame:
    """The centroid of the flying UAVs (Eq. 3.129) against the target, from the end of take-off."""
    t, c, target = result.arrays["t"], result.arrays["centroid"], result.arrays["target_pos"]
    takeoff = result.metrics["takeoff_s"]
    keep = t >= takeoff
    ax.plot(target[:, 0], target[:, 1], color="k", lw=2.2, label="target (WMR), whole run")
    _target_start(ax, result)
    ax.plot(c[keep, 0], c[keep, 1], color=PALETTE[1], lw=1.1, ls="--", label=f"centre of the UAVs, from t = {takeoff:g} s")
    first = int(np.argmax(keep))
    ax.plot(*target[first, :2], "D", color="k", mfc="white", ms=6, zorder=6,
            label=f"target at t = {takeoff:g} s (take-off ends, tracking starts)")
    ax.plot(*c[first, :2], "D", color=PALETTE[1], mfc="white", ms=6, zorder=6, label=f"centre at t = {takeoff:g} s")
    for k, t_f in enumerate(result.arrays["failure_times"]):
        at = int(np.argmin(np.abs(t - t_f)))
        _failure_circle(ax, *c[at, :2], f"failure, back within {result.metrics['reconvergence_tolerance_m'] * 100:g} cm "
                                        f"after {result.arrays['reconvergence_times'][k]:.1f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="best")
    return pd.DataFrame({"t_s": t, "target_x_m": target[:, 0], "target_y_m": target[:, 1],
                         "centroid_x_m": np.where(keep, c[:, 0], np.nan), "centroid_y_m": np.where(keep, c[:, 1], np.nan)})


def xy_figure(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    fig, ax = new_figure(figsize=(7.4, 5.0))
    return fig, _xy_panel(ax, result)


def two_panel_figure(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    fig, (ax_a, ax_b) = new_figure(ncols=2, figsize=(12.0, 4.8))
    paths = _xy_panel(ax_a, result)
    centre = _centroid_panel(ax_b, result)
    ax_a.set_title("(a) target and UAV trajectories", fontsize=9)
    ax_b.set_title("(b) target and centre of the UAV formation", fontsize=9)
    paths["panel"], centre["panel"] = "a", "b"
    return fig, pd.concat([paths, centre], ignore_index=True)


def fig_3_56(results) -> tuple[Figure, pd.DataFrame]:
    return xy_figure(results["matlab_1"])


def fig_3_57(results) -> tuple[Figure, pd.DataFrame]:
    return xy_figure(results["matlab_2"])


def fig_3_59(results) -> tuple[Figure, pd.DataFrame]:
    return two_panel_figure(results["gazebo_1"])


def fig_3_60(results) -> tuple[Figure, pd.DataFrame]:
    return two_panel_figure(results["gazebo_2"])


def fig_3_lyapunov(results) -> tuple[Figure, pd.DataFrame]:
    """H (Eq. 3.122) and the centroid error (Eq. 3.129) over time, failures marked."""
    fig, (ax_h, ax_c) = new_figure(ncols=2, figsize=(12.5, 4.0))
    frames = []
    for k, name in enumerate(SCENARIOS):
        r = results[name]
        t, h, c = r.arrays["t"], r.arrays["H"], r.arrays["centroid_error"]
        colour, dash = PALETTE[k], "-" if name.startswith("matlab") else "--"
        ax_h.plot(t, h, color=colour, ls=dash, label=name)
        keep = t >= r.metrics["takeoff_s"]
        ax_c.semilogy(t[keep], np.maximum(c[keep], CENTROID_FLOOR_M), color=colour, ls=dash, label=name)
        for t_f in r.arrays["failure_times"]:
            ax_h.axvline(t_f, color=colour, ls=":", lw=1)
            ax_c.axvline(t_f, color=colour, ls=":", lw=1)
        frames.append(pd.DataFrame({"scenario": name, "t_s": t, "H": h, "centroid_error_m": c,
                                    "centroid_error_plotted_m": np.where(keep, np.maximum(c, CENTROID_FLOOR_M), np.nan)}))
    tolerance = results[SCENARIOS[0]].metrics["reconvergence_tolerance_m"]
    ax_c.axhline(tolerance, color="0.4", ls=":", lw=1.2, label=f"reconvergence tolerance {100 * tolerance:g} cm")
    ax_c.axhline(CENTROID_FLOOR_M, color="0.6", ls="-", lw=0.8,
                 label=f"floor {CENTROID_FLOOR_M:g} m: smaller errors (rounding) drawn here")
    ax_h.set_xlabel("time t [s]")
    ax_h.set_ylabel("H (Eq. 3.122) [J with m = 1]")
    ax_h.set_yscale("log")
    ax_h.set_title("H during tracking; dotted: UAV failure", fontsize=9)
    ax_c.set_ylim(CENTROID_FLOOR_M / 3, None)
    ax_c.set_xlabel("time t [s]")
    ax_c.set_ylabel(r"centroid error $\|\frac{1}{N}\sum_i e_i\|$ [m]")
    ax_h.legend(fontsize=8)
    ax_c.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig, pd.concat(frames, ignore_index=True)


def sweep_table(results) -> pd.DataFrame:
    a = results["failure_sweep"].arrays
    columns = ("n_uavs", "failures", "seed", "failure_times_s", "reconvergence_max_s", "min_distance_m",
               "min_distance_after_first_failure_m", "distance_bound_m", "H_max_increase_rel", "velocity_error_final_mps")
    return pd.DataFrame({c: a[c] for c in columns})


def table_3_failure_sweep(results) -> pd.DataFrame:
    return sweep_table(results)


def fig_3_failure_sweep(results) -> tuple[Figure, pd.DataFrame]:
    """Reconvergence time and minimum distance against the number of failed UAVs."""
    table = sweep_table(results)
    fig, (ax_r, ax_d) = new_figure(ncols=2, figsize=(10.0, 4.0))
    for k, n in enumerate(sorted(set(table["n_uavs"]))):
        rows = table[table["n_uavs"] == n]
        # N side by side, and the seeds of one N a little apart, so that equal values stay visible
        jitter = (k - 1) * 0.12 + (rows["seed"] - rows["seed"].mean()) * 0.03
        ax_r.plot(rows["failures"] + jitter, rows["reconvergence_max_s"], "o", color=PALETTE[k], mfc="none",
                  label=f"N = {n}")
        ax_d.plot(rows["failures"] + jitter, rows["min_distance_m"], "o", color=PALETTE[k], mfc="none", label=f"N = {n}")
    ax_d.axhline(SAFETY_DISTANCE_M, color="k", ls="--", lw=1, label=f"safety distance {SAFETY_DISTANCE_M:g} m")
    ax_r.set_xlabel("number of failed UAVs")
    ax_r.set_ylabel("longest reconvergence of the centroid to 2 cm [s]")
    ax_d.set_xlabel("number of failed UAVs")
    ax_d.set_ylabel("minimum pairwise distance [m]")
    # from 0 (a time and a distance) to the data's maximum plus the margin, so no point sits on the edge
    ax_r.set_ylim(0.0, _padded(0.0, float(table["reconvergence_max_s"].max()))[1])
    ax_d.set_ylim(0.0, _padded(0.0, float(max(table["min_distance_m"].max(), SAFETY_DISTANCE_M)))[1])
    for ax in (ax_r, ax_d):
        ax.set_xticks(sorted(set(table["failures"])))
        ax.set_xlim(*_padded(float(table["failures"].min()) - 0.2, float(table["failures"].max()) + 0.2))
        ax.legend(fontsize=8, loc="lower right")
    return fig, table
