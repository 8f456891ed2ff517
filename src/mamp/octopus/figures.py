"""Figures 2.12-2.15, Table 2.1, the timing figure and the RMSE-against-N table (Sec. 2.2.3).

Each function takes saved results (scenario -> result) and returns the figure and a
table of exactly what it plots. Lengths in metres, as in the dissertation's figures.
"""

from __future__ import annotations

from contextlib import contextmanager

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from mamp.repro.results import SimulationResult
from mamp.repro.style import (
    PALETTE,
    STYLE,
    draw_claim_points,
    draw_failed_claims,
    failed_claim_marks,
    new_figure,
    paper_marks,
    paper_text,
    with_marks,
)

STUDY = "octopus"

XYZ_COLOURS = (PALETTE[0], PALETTE[1], PALETTE[2])
STILL_FRACTION = 0.01  # snapshots whose joints moved less than 1 % of the arm's reach are said to coincide


def _snapshots(ax, result: SimulationResult, title: str) -> pd.DataFrame:
    """3D panel: initial and final configurations, paler intermediate ones, the reference in red dashes."""
    a = result.arrays
    origins, times = a["snapshot_origins"], a["t"][a["snapshot_index"]]
    count = len(origins)
    rows = []
    for k, chain in enumerate(origins):
        first, last = k == 0, k == count - 1
        if first or last:
            colour, alpha, width = ("k" if first else PALETTE[0]), 1.0, 2.2
        else:
            colour, alpha, width = PALETTE[0], 0.15 + 0.35 * k / count, 1.4
        label = "initial" if first else ("final" if last else ("intermediate" if k == 1 else None))
        ax.plot(chain[:, 0], chain[:, 1], chain[:, 2], "-o", color=colour, alpha=alpha, lw=width, ms=2.0, label=label)
        for j, point in enumerate(chain):
            rows.append({"t_s": times[k], "joint": j, "x_m": point[0], "y_m": point[1], "z_m": point[2]})
    moved = float(np.max(np.linalg.norm(origins[-1] - origins[0], axis=1)))
    if moved < STILL_FRACTION * float(np.max(np.linalg.norm(origins[0], axis=1))):
        # a run that stopped at once: its configurations coincide, which is the failure, not a drawing fault
        ax.text2D(0.02, 0.74, f"configurations coincide:\nthe arm moved {1e3 * moved:.2g} mm before it stopped",
                  transform=ax.transAxes, fontsize=7, color="0.2", bbox={"fc": "white", "ec": "none", "alpha": 0.85})
    ref = a["reference"]
    ax.plot(ref[:, 0], ref[:, 1], ref[:, 2], "--", color="red", lw=1.4, label="reference")
    if np.linalg.norm(ref[0] - ref[-1]) < 1e-6 * np.ptp(ref):  # a closed curve (the ellipse)
        ax.text(*ref[0], "  start = end", color="red", fontsize=8)
    else:
        ax.text(*ref[0], "  start", color="red", fontsize=8)
        ax.text(*ref[-1], "  end", color="red", fontsize=8)
    ax.scatter([0], [0], [0], color="k", marker="s", s=18)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    _equal_3d(ax, np.vstack([origins.reshape(-1, 3), ref]))
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    return pd.DataFrame(rows)


def _equal_3d(ax, points: np.ndarray) -> None:
    centre = (points.max(axis=0) + points.min(axis=0)) / 2
    half = (points.max(axis=0) - points.min(axis=0)).max() / 2
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))


def _time_evolution(ax, result: SimulationResult) -> pd.DataFrame:
    """Desired (the 21 points of P as dots, at the time the tip enters their ball) and tracked x, y, z."""
    a = result.arrays
    t, tip = a["t"], a["tip"]
    points, switch = a["points"], a["switch_times"][1:]
    reached = min(len(points), len(switch))
    scale, unit = (1e3, "ms") if t[-1] < 0.01 else (1.0, "s")   # a run that stopped at once: milliseconds
    for c, name in enumerate("xyz"):
        ax.plot(scale * t, tip[:, c], "--", color=XYZ_COLOURS[c], lw=1.4, label=f"${name}_{{tip}}$")
        ax.plot(scale * switch[:reached], points[:reached, c], "o", color=XYZ_COLOURS[c], ms=4,
                label=f"desired ${name}$")
    ax.set_xlabel(f"time t [{unit}]")
    ax.set_ylabel("position [m]")
    ax.legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.13))   # under the axes, off the curves
    return pd.DataFrame({"t_s": t, "x_tip_m": tip[:, 0], "y_tip_m": tip[:, 1], "z_tip_m": tip[:, 2]})


def rmse_claim(scenario: str) -> str:
    """The claim of the RMSE a caption states for a trajectory (Figs 2.12-2.15), e.g. octopus.rmse_line_cm."""
    return f"octopus.rmse_{scenario}_cm"


def _title(result: SimulationResult, scenario: str) -> str:
    m = result.metrics
    title = (f"{m['trajectory']}: N = {m['n_segments']}, average RMSE = {m['rmse_cm']:.3f} cm "
             f"({paper_text(rmse_claim(scenario))})")
    if m["singular"] != "none":
        segment = m["singular"].split("segment ")[1].split(" ")[0] if "segment " in m["singular"] else "?"
        title += f"\nSTOPPED after {m['points_reached']} of 21 points: segment {segment} collapsed (Eq. 2.48 singular)"
    return title


@contextmanager
def _styled():
    with plt.rc_context(STYLE):
        yield


def _claims(fig: Figure, results, data: pd.DataFrame) -> pd.DataFrame:
    """The figure's failed claims listed above the panels and, with the paper's RMSEs beside ours, in its data."""
    marks = failed_claim_marks(STUDY, results)
    draw_failed_claims(fig, marks)
    return with_marks(data, marks + paper_marks([rmse_claim(name) for name in results], results, STUDY))


def single_trajectory(result: SimulationResult, scenario: str) -> tuple[Figure, pd.DataFrame]:
    """Figs 2.12-2.14: (a) snapshots in 3D, (b) desired and tracked x, y, z over time; the paper's RMSE beside ours."""
    fig = new_figure(figsize=(10.5, 4.9))[0]
    fig.clf()
    with _styled():
        ax = fig.add_subplot(1, 2, 1, projection="3d")
        bx = fig.add_subplot(1, 2, 2)
    snaps = _snapshots(ax, result, "(a) " + _title(result, scenario))
    series = _time_evolution(bx, result)
    bx.set_title("(b) desired and tracked tip position", fontsize=9)
    snaps["panel"], series["panel"] = "a", "b"
    return fig, _claims(fig, {scenario: result}, pd.concat([snaps, series], ignore_index=True))


def fig_2_12(results) -> tuple[Figure, pd.DataFrame]:
    return single_trajectory(results["line"], "line")


def fig_2_13(results) -> tuple[Figure, pd.DataFrame]:
    return single_trajectory(results["ellipse"], "ellipse")


def fig_2_14(results) -> tuple[Figure, pd.DataFrame]:
    return single_trajectory(results["sinusoid"], "sinusoid")


FIG_2_15_PANELS = {"reach": ("(a1)", "(b)"), "fetch": ("(a2)", "(c)")}   # the caption's (a) is both snapshot panels


def fig_2_15(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.15: (a1), (a2) snapshots for reaching and fetching (the caption's (a)), (b), (c) their time evolutions."""
    fig = new_figure(figsize=(10.5, 9.2))[0]
    fig.clf()
    frames = []
    for col, name in enumerate(("reach", "fetch")):
        snap_tag, time_tag = FIG_2_15_PANELS[name]
        with _styled():
            ax = fig.add_subplot(2, 2, 1 + col, projection="3d")
            bx = fig.add_subplot(2, 2, 3 + col)
        frame = _snapshots(ax, results[name], f"{snap_tag} {_title(results[name], name)}")
        frame["trajectory"], frame["panel"] = name, snap_tag.strip("()")
        frames.append(frame)
        frame = _time_evolution(bx, results[name])
        bx.set_title(f"{time_tag} {name}: desired and tracked tip position", fontsize=9)
        frame["trajectory"], frame["panel"] = name, time_tag.strip("()")
        frames.append(frame)
    return fig, _claims(fig, {name: results[name] for name in ("reach", "fetch")}, pd.concat(frames, ignore_index=True))


TORSION_FLOOR_DEG = 1e-3  # torsions below 1e-3 deg are rounding (down to 1e-14 deg): drawn at this floor
SAME_LENGTH_REL = 0.01  # first and last segment lengths within 1 % of each other are reported as coinciding


def fig_2_motions(results) -> tuple[Figure, pd.DataFrame]:
    """Not in the dissertation: the four octopus motions along each trajectory, panels (a)-(d).

    Colours name the trajectories (one legend below the panels); in (d) solid is segment N and
    dotted segment 1. Torsions below ``TORSION_FLOOR_DEG`` are drawn at that floor (the CSV keeps the
    raw values next to the plotted ones).
    """
    fig, axes = new_figure(ncols=2, nrows=2, figsize=(10, 7.0))
    rows = []
    names = ("line", "ellipse", "sinusoid", "reach", "fetch")
    spread = 0.0
    for k, name in enumerate(names):
        r = results[name]
        a = r.arrays
        t = a["t"]
        colour = PALETTE[k]
        total = a["total_length"]
        label = name if r.metrics["singular"] == "none" else f"{name} (stopped at t = {1e3 * t[-1]:.2g} ms)"
        axes[0, 0].plot(t, total, color=colour, label=label)
        axes[0, 1].plot(t, a["bending_deg"], color=colour)
        twist = np.degrees(np.abs(a["twist"]).max(axis=1))
        shown = np.maximum(twist, TORSION_FLOOR_DEG)
        axes[1, 0].plot(t, shown, color=colour)
        first, last = a["lengths"][:, 0], a["lengths"][:, -1]
        spread = max(spread, float(np.max(np.abs(first - last) / np.maximum(last, 1e-300))))
        axes[1, 1].plot(t, last, color=colour)
        axes[1, 1].plot(t, first, color=colour, ls=":", lw=2.2)
        rows.append(pd.DataFrame({"trajectory": name, "t_s": t, "total_length_m": total, "bending_deg": a["bending_deg"],
                                  "max_twist_deg": twist, "max_twist_plotted_deg": shown,
                                  "length_segment_1_m": first, "length_segment_N_m": last}))
    initial = results["line"].metrics["initial_length_m"]
    axes[0, 0].axhline(initial, color="0.4", ls=":", lw=1, label=f"initial length {initial:g} m")
    axes[1, 0].axhline(TORSION_FLOOR_DEG, color="0.6", lw=0.8,
                       label=f"floor {TORSION_FLOOR_DEG:g} deg: smaller torsions (rounding) drawn here")
    axes[1, 0].legend(fontsize=7, loc="lower right")
    axes[1, 1].plot([], [], color="0.3", label="segment N")
    axes[1, 1].plot([], [], color="0.3", ls=":", lw=2.2, label="segment 1")
    # where the two lengths coincide (a uniform arm), the dotted line hides the solid one: say so
    same = f"segments 1 and N coincide within {100 * spread:.2g} %" if spread < SAME_LENGTH_REL else None
    axes[1, 1].legend(fontsize=7, loc="lower right", title=same, title_fontsize=7)
    titles = ("(a) total length", "(b) bending", "(c) largest segment torsion", "(d) first and last segment lengths")
    for ax, title in zip(axes.ravel(), titles):
        ax.set_title(title, fontsize=9, loc="left")
        ax.set_xlabel("time t [s]")
    axes[0, 0].set_ylabel("total length [m]")
    axes[0, 1].set_ylabel("base-to-tip normal angle [deg]")
    axes[1, 0].set_ylabel("largest segment torsion [deg]")
    axes[1, 0].set_yscale("log")
    axes[1, 1].set_ylabel(r"segment length $\|p_i\|$ [m]")
    axes[1, 1].set_yscale("log")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=6, fontsize=8)
    return fig, pd.concat(rows, ignore_index=True)


def timing_frame(result: SimulationResult) -> pd.DataFrame:
    a = result.arrays
    return pd.DataFrame({
        "N": a["N"].astype(int), "paper [ms]": a["paper_ms"], "ours, median [ms]": a["fast_median_ms"],
        "ours, q25 [ms]": a["fast_q25_ms"], "ours, q75 [ms]": a["fast_q75_ms"],
        "dense pinv baseline, median [ms]": a["dense_median_ms"],
        "paper / ours": a["paper_ms"] / a["fast_median_ms"], "baseline / ours": a["dense_median_ms"] / a["fast_median_ms"],
        "samples": a["samples"].astype(int), "calls per sample": a["calls_per_sample"].astype(int),
    })


def table_2_1(results) -> pd.DataFrame:
    """Table 2.1: controller time per step against N, the paper's, ours and the dense baseline."""
    return timing_frame(results["timing"])


def fig_2_timing(results) -> tuple[Figure, pd.DataFrame]:
    """Not in the dissertation: time per controller step against N on log axes."""
    frame = timing_frame(results["timing"])
    a = results["timing"].arrays
    fig, ax = new_figure()
    n = frame["N"].to_numpy()
    ax.loglog(n, a["fast_median_ms"], "o-", color=PALETTE[0], label="ours: O(N) least-norm solve (median; band: 25-75 %)")
    ax.fill_between(n, a["fast_q25_ms"], a["fast_q75_ms"], color=PALETTE[0], alpha=0.25)
    ax.loglog(n, a["dense_median_ms"], "s--", color=PALETTE[3], label="baseline: dense 6 x 6N Jacobian + pinv (median; band: 25-75 %)")
    ax.fill_between(n, a["dense_q25_ms"], a["dense_q75_ms"], color=PALETTE[3], alpha=0.25)
    paper = ~np.isnan(a["paper_ms"])
    ax.loglog(n[paper], a["paper_ms"][paper], "^", color=PALETTE[1], label="paper, Table 2.1 (MATLAB, i7-8750H)")
    ref = a["fast_median_ms"][-1] * n / n[-1]
    ax.loglog(n, ref, "k:", lw=0.8, label=r"$\propto N$")
    # the claims octopus.table_2_1_n<N> compare the baseline's shape (one factor to the paper's geometric mean)
    m = results["timing"].metrics
    table_n = [int(k) for k in n[paper] if f"dense_shape_ms_at_{int(k)}" in m]
    shape = np.array([m[f"dense_shape_ms_at_{k}"] for k in table_n], float)
    if table_n:
        ax.loglog(table_n, shape, "s", mfc="none", mec=PALETTE[3], ms=8, mew=1.2, ls="none",
                  label="baseline scaled by one factor to the paper's geometric mean (claims octopus.table_2_1_n*)")
    where = {f"octopus.table_2_1_n{k}": (float(k), float(v), "") for k, v in zip(table_n, shape)}
    marks = failed_claim_marks(STUDY, results, where=where)
    draw_claim_points(ax, marks)
    ax.set_xlabel("number of segments N")
    ax.set_ylabel("time per controller step [ms]")
    fig.set_size_inches(7.6, 6.4)
    fig.legend(*ax.get_legend_handles_labels(), fontsize=7, loc="outside lower center", ncol=1)  # clear of the data
    draw_failed_claims(fig, marks, ncol=1)
    return fig, with_marks(frame, marks)


def sweep_frame(result: SimulationResult) -> pd.DataFrame:
    a = result.arrays
    return pd.DataFrame({
        "N": a["N"].astype(int), "alpha reading": a["alpha_reading"], "alpha (config)": a["alpha_value"],
        "alpha per segment": a["alpha_per_segment"], "trajectory": a["trajectory"], "RMSE [cm]": a["rmse_cm"],
        "RMSE [% of 5 m]": a["rmse_percent"], "points reached": a["points_reached"].astype(int),
        "late switches": a["switch_failures"].astype(int), "singular J": a["singular"].astype(bool),
        "min axial extent [m]": a["min_axial_extent_m"], "max torsion [deg]": a["twist_max_deg"],
        "effective": a["effective"].astype(bool),
    })


def table_2_rmse_segments(results) -> pd.DataFrame:
    """RMSE against N for every reference, and whether tracking was effective."""
    return sweep_frame(results["segment_sweep"])


def table_2_alpha_readings(results) -> pd.DataFrame:
    """The five references at N = 20 under the readings of alpha: per segment (primary) and arm tapers."""
    return sweep_frame(results["alpha_readings"])
