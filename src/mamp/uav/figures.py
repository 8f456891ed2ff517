"""Figures 3.56, 3.57, 3.59, 3.60 and the Lyapunov and failure-sweep figures, from saved results.

Each function takes saved results (scenario -> result) and returns the figure and a table
of exactly what it plots.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from mamp.repro.results import SimulationResult
from mamp.repro.style import PALETTE, new_figure

SCENARIOS = ("matlab_1", "matlab_2", "gazebo_1", "gazebo_2")


def _xy_panel(ax, result: SimulationResult) -> pd.DataFrame:
    """Target and UAV paths in the x-y plane; failures as small black circles."""
    t, pos, target = result.arrays["t"], result.arrays["pos"], result.arrays["target_pos"]
    ax.plot(target[:, 0], target[:, 1], color="k", lw=2.2, label="target (WMR)")
    ax.plot(*target[0, :2], "k>", ms=7)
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
        ax.plot(x, y, "o", mfc="none", mec="k", ms=8, mew=1.5,
                label=f"UAV {i + 1} fails (t = {result.arrays['failure_times'][k]:g} s)")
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
    keep = t >= result.metrics["takeoff_s"]
    ax.plot(target[keep, 0], target[keep, 1], color="k", lw=2.2, label="target (WMR)")
    ax.plot(c[keep, 0], c[keep, 1], color=PALETTE[1], lw=1.1, ls="--", label="centre of the UAVs")
    for k, t_f in enumerate(result.arrays["failure_times"]):
        at = int(np.argmin(np.abs(t - t_f)))
        ax.plot(*c[at, :2], "o", mfc="none", mec="k", ms=8, mew=1.5,
                label=f"failure, back within {result.metrics['reconvergence_tolerance_m'] * 100:g} cm after "
                      f"{result.arrays['reconvergence_times'][k]:.1f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="best")
    return pd.DataFrame({"t_s": t[keep], "target_x_m": target[keep, 0], "target_y_m": target[keep, 1],
                         "centroid_x_m": c[keep, 0], "centroid_y_m": c[keep, 1]})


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
    fig, (ax_h, ax_c) = new_figure(ncols=2, figsize=(10.0, 4.0))
    frames = []
    for k, name in enumerate(SCENARIOS):
        r = results[name]
        t, h, c = r.arrays["t"], r.arrays["H"], r.arrays["centroid_error"]
        colour = PALETTE[k]
        ax_h.plot(t, h, color=colour, label=name)
        keep = t >= r.metrics["takeoff_s"]
        ax_c.semilogy(t[keep], c[keep], color=colour, label=name)
        for t_f in r.arrays["failure_times"]:
            ax_h.axvline(t_f, color=colour, ls=":", lw=1)
            ax_c.axvline(t_f, color=colour, ls=":", lw=1)
        frames.append(pd.DataFrame({"scenario": name, "t_s": t, "H": h, "centroid_error_m": c}))
    ax_c.axhline(results[SCENARIOS[0]].metrics["reconvergence_tolerance_m"], color="0.4", ls="--", lw=1,
                 label="2 cm")
    ax_h.set_xlabel("time t [s]")
    ax_h.set_ylabel("H (Eq. 3.122) [J with m = 1]")
    ax_h.set_yscale("log")
    ax_h.set_title("H during tracking; dotted: UAV failure", fontsize=9)
    ax_c.set_ylim(1e-11, None)
    ax_c.set_xlabel("time t [s]")
    ax_c.set_ylabel(r"centroid error $\|\frac{1}{N}\sum_i e_i\|$ [m]")
    ax_h.legend(fontsize=8)
    ax_c.legend(fontsize=8)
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
        jitter = (k - 1) * 0.08
        ax_r.plot(rows["failures"] + jitter, rows["reconvergence_max_s"], "o", color=PALETTE[k], label=f"N = {n}")
        ax_d.plot(rows["failures"] + jitter, rows["min_distance_m"], "o", color=PALETTE[k], label=f"N = {n}")
    ax_d.axhline(0.1, color="k", ls="--", lw=1, label="safety distance 0.1 m")
    ax_r.set_xlabel("number of failed UAVs")
    ax_r.set_ylabel("longest reconvergence to 2 cm [s]")
    ax_d.set_xlabel("number of failed UAVs")
    ax_d.set_ylabel("minimum pairwise distance [m]")
    ax_d.set_ylim(0.0, None)
    ax_r.set_ylim(0.0, None)
    for ax in (ax_r, ax_d):
        ax.set_xticks(sorted(set(table["failures"])))
        ax.legend(fontsize=8)
    return fig, table
