"""Figs 3.3-3.6 (with a third panel for our own LMI gain), the readings figure and tables."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from mamp.omni.simulation import CONTROLLERS
from mamp.repro.style import (
    PALETTE,
    data_limits,
    draw_claim_points,
    draw_failed_claims,
    equal_span_limits,
    failed_claim_marks,
    heading_marker,
    new_figure,
    paper_marks,
    paper_text,
    paper_value,
    top_limit,
    with_marks,
)

STUDY = "omni"

TITLES = {"classical": "(a) classical (Eq. 3.9)", "hinf_eq_3_20": "(b) H-infinity, Eq. 3.20 gain",
          "hinf_own": "(c) H-infinity, our LMI gain"}


def trajectories(result) -> tuple:
    """Figs 3.3 / 3.5: the robot's path against the reference, one panel per controller."""
    a = result.arrays
    fig, axes = new_figure(ncols=3, figsize=(12, 4.2))
    frames = []
    for ax, name in zip(axes, CONTROLLERS):
        x = a[f"{name}_x"]
        ax.plot(a["x_ref"][:, 0], a["x_ref"][:, 1], "r--", lw=1.2, label="reference")
        ax.plot(x[:, 0], x[:, 1], color=PALETTE[0], lw=1.0, label="robot")
        ax.plot(*x[0, :2], "ko", ms=4, label="start")
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(TITLES[name], fontsize=10)
        frames.append(pd.DataFrame({"controller": name, "t_s": a["t"], "x_m": x[:, 0], "y_m": x[:, 1],
                                    "x_ref_m": a["x_ref"][:, 0], "y_ref_m": a["x_ref"][:, 1]}))
    axes[0].legend(fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


MARGIN = 0.05  # fraction of the data range added above the data (limits from the data, never fixed)
INSET_RATIO = 2.5  # an inset zooms on the steady state when the transient peak exceeds 2.5 x its top
QUANTITIES = {"pose": "m", "twist": "m/s"}


def maximum_claim(reference: str, controller: str, quantity: str) -> str | None:
    """The claim of a maximum Sec. 3.1.3 states (Figs 3.4, 3.6), e.g. omni.circle_classical_pose; None for our gain."""
    return None if controller == "hinf_own" else f"omni.{reference}_{controller}_{quantity}"


def _maximum_text(m, reference: str, controller: str, quantity: str) -> str:
    """``0.36 m (paper 0.62 m)``: our maximum over the shaded cycle beside the paper's (registry), if it states one."""
    claim = maximum_claim(reference, controller, quantity)
    ours = f"{m[f'{controller}_{quantity}_max']:.2f} {QUANTITIES[quantity]}"
    return ours + (f" ({paper_text(claim)})" if claim else "")


def error_norms(result) -> tuple:
    """Figs 3.4 / 3.6: ||e|| [m] and ||e'|| [m/s] over 50 s, dashed at their maxima over each run's window (shaded).

    The y-axis holds every sample (start-up transient included). When the transient peak exceeds
    ``INSET_RATIO`` times the steady part (from the earliest window start on), each panel gets an
    inset of that part on its own scale, so the maxima of Sec. 3.1.3 stay readable.
    """
    a, m = result.arrays, result.metrics
    signal = m["error_signal"]
    fig, axes = new_figure(ncols=3, figsize=(12, 5.8), sharey=True)
    series = {name: (a[f"{name}_pose_error_{signal}"], a[f"{name}_twist_error_{signal}"]) for name in CONTROLLERS}
    t = a["t"]
    top = top_limit([np.nanmax(v) for pair in series.values() for v in pair])
    steady_from = min(m[f"{name}_window_start_s"] for name in CONTROLLERS)
    steady = t >= steady_from
    reference = m["reference"]
    papers = {(name, q): paper_value(claim) for name in CONTROLLERS for q in QUANTITIES
              if (claim := maximum_claim(reference, name, q))}
    steady_top = top_limit([np.nanmax(v[steady]) for pair in series.values() for v in pair]
                      + [m[f"{name}_{q}_max"] for name in CONTROLLERS for q in ("pose", "twist")]
                      + list(papers.values()))
    inset = top > INSET_RATIO * steady_top
    frames = []
    where, readable = {}, {}
    for ax, name in zip(axes, CONTROLLERS):
        pose, twist = series[name]
        ax.set_label(f"panel {name}")
        targets = [ax]
        if inset:
            ix = ax.inset_axes([0.36, 0.34, 0.62, 0.56])
            ix.set_label(f"inset {name}")
            ix.set_xlim(steady_from, t[-1])
            ix.set_ylim(0, steady_top)
            ix.tick_params(labelsize=7)
            ix.set_title(f"detail: t \u2265 {steady_from:.1f} s", fontsize=7, pad=2)
            ax.indicate_inset_zoom(ix, edgecolor="0.5")
            targets.append(ix)
        for target in targets:
            target.plot(t, pose, color="k", lw=1.0)
            target.plot(t, twist, color=PALETTE[0], lw=1.0)
            target.axhline(m[f"{name}_pose_max"], color="k", ls="--", lw=0.9)
            target.axhline(m[f"{name}_twist_max"], color=PALETTE[0], ls="--", lw=0.9)
            for q, colour in (("pose", "k"), ("twist", PALETTE[0])):
                if (name, q) in papers:   # the paper's maximum, dotted, in the colour of its norm
                    target.axhline(papers[name, q], color=colour, ls=":", lw=1.3)
            target.axvspan(m[f"{name}_window_start_s"], m[f"{name}_window_end_s"], color="0.88", zorder=0)
        cycle = (t >= m[f"{name}_window_start_s"]) & (t <= m[f"{name}_window_end_s"])
        for q, values in (("pose", pose), ("twist", twist)):
            if (claim := maximum_claim(reference, name, q)) and cycle.any():   # a failed maximum: crossed where it is
                k = np.flatnonzero(cycle)[int(np.nanargmax(values[cycle]))]
                where[claim] = (float(t[k]), float(m[f"{name}_{q}_max"]), name)
        ax.set_xlabel("time t [s]")
        ax.set_xlim(t[0], t[-1])
        ax.set_title(f"{TITLES[name]}\nmax over the shaded cycle:\n{_maximum_text(m, reference, name, 'pose')}, "
                     f"{_maximum_text(m, reference, name, 'twist')}", fontsize=9)
        readable[name] = targets[-1]      # where the maxima are readable: the inset, if any
        ax.set_ylim(0, top)
        frames.append(pd.DataFrame({"controller": name, "t_s": t, "pose_error_m": pose, "twist_error_m_s": twist}))
    axes[0].set_ylabel(f"error norm ({signal} state): $\\|e\\|$ [m], $\\|\\dot e\\|$ [m/s]")
    handles = [Line2D([], [], color="k", lw=1.0, label=r"$\|e(t)\|_2$ [m]"),
               Line2D([], [], color=PALETTE[0], lw=1.0, label=r"$\|\dot e(t)\|_2$ [m/s]"),
               Line2D([], [], color="0.3", ls="--", lw=0.9, label="maximum over the shaded cycle"),
               Line2D([], [], color="0.3", ls=":", lw=1.3,
                      label="the paper's maximum (Sec. 3.1.3), in the colour of its norm"),
               Patch(color="0.88", label="cycle of the maxima")]
    fig.legend(handles=handles, loc="outside lower center", ncol=5, fontsize=8)
    run = {reference: result}
    marks = failed_claim_marks(STUDY, run, where=where)
    for name in CONTROLLERS:
        draw_claim_points(readable[name], marks, name)
    draw_failed_claims(fig, marks, ncol=2)
    shown = [claim for claim in where]
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks + paper_marks(shown, run, STUDY))


def fig_3_3(results):
    return trajectories(results["circle"])


def fig_3_4(results):
    return error_norms(results["circle"])


def fig_3_5(results):
    return trajectories(results["bowtie"])


def fig_3_6(results):
    return error_norms(results["bowtie"])


PAPER_KEYS = ("circle_classical_pose", "circle_classical_twist", "circle_hinf_eq_3_20_pose", "circle_hinf_eq_3_20_twist",
              "bowtie_classical_pose", "bowtie_classical_twist", "bowtie_hinf_eq_3_20_pose", "bowtie_hinf_eq_3_20_twist")
PAPER_VALUES = (0.62, 0.27, 0.1, 0.2, 0.3, 0.18, 0.1, 0.22)  # Sec. 3.1.3, for the figure's red marks only


def fig_3_readings(results):
    """Every reading's maxima against the paper's eight numbers."""
    a = results["readings"].arrays
    m = results["readings"].metrics
    fig, ax = new_figure(figsize=(9, 4.4))
    rows = []
    for k, key in enumerate(PAPER_KEYS):
        values = a[key]
        jitter = np.linspace(-0.25, 0.25, len(values))
        ax.plot(k + jitter, values, "o", ms=3, color="0.55", label="readings" if k == 0 else None)
        ax.plot(k, m[f"{key}_primary"], "D", ms=7, mfc="none", color=PALETTE[0], label="primary reading" if k == 0 else None)
        ax.plot(k, PAPER_VALUES[k], "x", ms=10, mew=2, color=PALETTE[1], label="paper" if k == 0 else None)
        rows += [{"quantity": key, "value": v} for v in values]
    ax.set_xticks(range(len(PAPER_KEYS)))
    ax.set_xticklabels([k.replace("_eq_3_20", "").replace("_", "\n") for k in PAPER_KEYS], fontsize=7)
    ax.set_ylabel("maximum over one cycle [m or m/s]")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    return fig, pd.DataFrame(rows)


def table_3_lmi(results):
    a = results["lmi"].arrays
    return pd.DataFrame({key: a[key] for key in a})


def table_3_readings(results):
    a = results["readings"].arrays
    return pd.DataFrame({key: a[key] for key in a})


# --------------------------------------------------------------------------- simulated counterparts of Figs 3.9, 3.11
#
# Figs 3.9 and 3.11 are experiments (Sec. 3.1.4): the error norms over 25 s (circle) and 10 s (bowtie)
# with the classical and the Eq. 3.20 controllers. Their counterparts draw the simulations of Sec. 3.1.3
# (runs "circle" and "bowtie", the primary reading: start at rest at the origin, Eq. 3.19 disturbance
# and noise) over the same first 25 s and 10 s; the maxima the text states for the experiment are drawn
# as dotted lines, labelled as such, for comparison.

EXPERIMENT_CONTROLLERS = ("classical", "hinf_eq_3_20")
EXPERIMENT_TITLES = {"classical": "(a) classical full-state feedback (Eq. 3.9)",
                     "hinf_eq_3_20": "(b) full-state feedback H-infinity (Eq. 3.20 gain)"}
# Sec. 3.1.4, the maxima stated for the experiments (pose m, twist m/s); drawn as reference lines only
EXPERIMENT_MAXIMA = {"circle": {"classical": (0.4, 0.24), "hinf_eq_3_20": (0.11, 0.13)},
                     "bowtie": {"classical": (0.23, 0.12), "hinf_eq_3_20": (0.12, 0.07)}}
STATED = "#7f7f7f"


def experiment_error_norms(result, duration_s: float) -> tuple:
    """||e|| [m] and ||e'|| [m/s] of the simulated run over its first ``duration_s``, (a) classical and (b)
    Eq. 3.20, with the experiment's stated maxima dotted; a panel whose start-up transient is more than
    ``INSET_RATIO`` times its later part (t >= one reference period) gets an inset of that part."""
    a, m = result.arrays, result.metrics
    signal = m["error_signal"]
    reference = m["reference"]
    t_all = a["t"]
    keep = t_all <= duration_s + 1e-9
    t = t_all[keep]
    period = 2 * np.pi
    later = t >= period
    fig, axes = new_figure(ncols=2, figsize=(10.5, 4.4), sharey=True)
    series = {name: (a[f"{name}_pose_error_{signal}"][keep], a[f"{name}_twist_error_{signal}"][keep])
              for name in EXPERIMENT_CONTROLLERS}
    stated = EXPERIMENT_MAXIMA[reference]
    top = top_limit([np.nanmax(v) for pair in series.values() for v in pair] + [v for pair in stated.values() for v in pair])
    frames = []
    for ax, name in zip(axes, EXPERIMENT_CONTROLLERS):
        pose, twist = series[name]
        pose_stated, twist_stated = stated[name]
        ax.set_label(f"panel {name}")
        targets = [ax]
        detail_top = top_limit([np.nanmax(pose[later]), np.nanmax(twist[later]), pose_stated, twist_stated])
        if later.any() and top > INSET_RATIO * detail_top:
            ix = ax.inset_axes([0.36, 0.34, 0.62, 0.56])
            ix.set_label(f"inset {name}")
            ix.set_xlim(period, t[-1])
            ix.set_ylim(0, detail_top)
            ix.tick_params(labelsize=7)
            ix.set_title(f"detail: t \u2265 {period:.1f} s (after the first cycle)", fontsize=7, pad=2)
            ax.indicate_inset_zoom(ix, edgecolor="0.5")
            targets.append(ix)
        for target in targets:
            target.plot(t, pose, color="k", lw=1.0)
            target.plot(t, twist, color=PALETTE[0], lw=1.0)
            target.axhline(pose_stated, color="k", ls=":", lw=1.0)
            target.axhline(twist_stated, color=PALETTE[0], ls=":", lw=1.0)
        ax.set_xlabel("time t [s]")
        ax.set_xlim(t[0], t[-1])
        ax.set_ylim(0, top)
        ax.set_title(f"{EXPERIMENT_TITLES[name]}\nexperiment's stated maxima: {pose_stated:g} m, {twist_stated:g} m/s",
                     fontsize=9)
        frames.append(pd.DataFrame({"controller": name, "t_s": t, "pose_error_m": pose, "twist_error_m_s": twist,
                                    "experiment_pose_max_m": pose_stated, "experiment_twist_max_m_s": twist_stated}))
    axes[0].set_ylabel(f"simulated error norm ({signal} state): $\\|e\\|$ [m], $\\|\\dot e\\|$ [m/s]")
    handles = [Line2D([], [], color="k", lw=1.0, label=r"$\|e(t)\|_2$ [m] (simulated)"),
               Line2D([], [], color=PALETTE[0], lw=1.0, label=r"$\|\dot e(t)\|_2$ [m/s] (simulated)"),
               Line2D([], [], color="0.3", ls=":", lw=1.0,
                      label="maximum stated for the experiment (Sec. 3.1.4), in the colour of its norm")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


def fig_3_9_sim(results):
    return experiment_error_norms(results["circle"], 25.0)


def fig_3_11_sim(results):
    return experiment_error_norms(results["bowtie"], 10.0)


# --------------------------------------------------------------------------- simulated counterparts of Figs 3.8, 3.10
#
# Figs 3.8 and 3.10 are experiments (Sec. 3.1.4): "snapshots of the robot's trajectory over one full cycle of the
# circular and bowtie reference trajectories for both controllers". Their counterparts draw the same runs as
# Figs 3.9_sim and 3.11_sim (scenarios circle and bowtie, the primary reading) over the same first 25 s and 10 s
# (the durations of Figs 3.9 and 3.11): the whole path thin, the last whole reference cycle [k T, (k+1) T] inside
# that time bold, with snapshots of the robot's pose (a triangle along its heading) and a grey segment to the
# reference point of the same instant (the pose error).

PERIOD_S = 2 * np.pi      # Eq. 3.17-3.18: both references repeat every 2 pi s (the cycles of mamp.omni.windows)
SNAPSHOTS_PER_CYCLE = 8   # chosen: one snapshot every T/8 over the shown cycle


def shown_cycle(duration_s: float, period_s: float = PERIOD_S) -> tuple[float, float]:
    """The last whole reference cycle [k T, (k+1) T] that ends by ``duration_s`` (the first if none ends by it)."""
    k = max(int(np.floor(duration_s / period_s + 1e-9)) - 1, 0)
    return k * period_s, min((k + 1) * period_s, duration_s)


def experiment_trajectories(result, duration_s: float, experiment: str) -> tuple:
    """The robot's x-y path over the first ``duration_s`` against the reference, (a) classical and (b) Eq. 3.20;
    the last whole cycle in that time bold with pose snapshots (Figs 3.8 and 3.10 show one full cycle)."""
    a, m = result.arrays, result.metrics
    t = a["t"]
    keep = t <= duration_s + 1e-9
    start, end = shown_cycle(duration_s)
    cycle = keep & (t >= start - 1e-9) & (t <= end + 1e-9)
    snaps = np.flatnonzero(cycle)[np.linspace(0, cycle.sum() - 1, SNAPSHOTS_PER_CYCLE + 1).round().astype(int)[:-1]]
    ref = a["x_ref"]
    fig, axes = new_figure(ncols=2, figsize=(10.5, 5.4))
    frames, extent = [], []
    for ax, name in zip(axes, EXPERIMENT_CONTROLLERS):
        x = a[f"{name}_x"]
        ax.plot(ref[cycle, 0], ref[cycle, 1], "r--", lw=1.2, label="reference, one cycle (Eq. 3.17 / 3.18)")
        ax.plot(x[keep, 0], x[keep, 1], color=PALETTE[0], lw=0.7, alpha=0.6, label=f"robot, 0-{duration_s:g} s")
        ax.plot(x[cycle, 0], x[cycle, 1], color=PALETTE[0], lw=2.0,
                label=f"robot over the cycle {start:.1f}-{end:.1f} s (snapshots)")
        for k in snaps:
            ax.plot([x[k, 0], ref[k, 0]], [x[k, 1], ref[k, 1]], color="0.55", lw=0.8, zorder=3)
            ax.plot(x[k, 0], x[k, 1], ls="none", marker=heading_marker(x[k, 2]), ms=9, color=PALETTE[0],
                    mec="k", mew=0.6, zorder=5)
            ax.plot(ref[k, 0], ref[k, 1], "o", color="r", ms=3.5, zorder=4)
        ax.plot(*x[0, :2], "ko", ms=5, zorder=7, label="start (t = 0)")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        worst = float(np.max(np.hypot(*(x[cycle, :2] - ref[cycle, :2]).T)))
        ax.set_title(f"{EXPERIMENT_TITLES[name]}\nsimulated counterpart of Fig. {experiment} (an experiment), "
                     f"0-{duration_s:g} s\nlargest distance to the reference point over the bold cycle: {worst:.2f} m",
                     fontsize=9)
        extent.append(np.vstack([x[keep, :2], ref[keep, :2]]))
        frames.append(pd.DataFrame({"controller": name, "t_s": t[keep], "x_m": x[keep, 0], "y_m": x[keep, 1],
                                    "phi_rad": x[keep, 2], "x_ref_m": ref[keep, 0], "y_ref_m": ref[keep, 1],
                                    "in_cycle": cycle[keep], "snapshot": np.isin(np.flatnonzero(keep), snaps)}))
    points = np.vstack(extent)     # both panels on one equal-aspect scale, every plotted point inside
    (x0, x1, y0, y1), = equal_span_limits([(*data_limits(points[:, 0], margin=MARGIN),
                                            *data_limits(points[:, 1], margin=MARGIN))])
    for ax in axes:
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
    handles, labels = axes[0].get_legend_handles_labels()
    handles += [Line2D([], [], ls="none", marker=heading_marker(0.0), ms=9, color=PALETTE[0], mec="k", mew=0.6),
                Line2D([], [], color="0.55", lw=0.8, marker="o", mfc="r", mec="r", ms=3.5)]
    still = max(np.ptp(a[f"{name}_x"][keep, 2]) for name in EXPERIMENT_CONTROLLERS) < 1e-9
    labels += [f"robot's pose every T/{SNAPSHOTS_PER_CYCLE} over the cycle (triangle along its heading"
               + ("; phi stays 0: it translates)" if still else ")"),
               "its reference point at the same instant (grey: the position error)"]
    fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=7.5)
    marks = failed_claim_marks(STUDY, {m["reference"]: result})
    # the run's failed claims are its maxima over 50 s (Figs 3.4 / 3.6, where they are listed with their values)
    draw_failed_claims(fig, marks, listed_in=f"Fig. {'3.4' if m['reference'] == 'circle' else '3.6'}")
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


def fig_3_8_sim(results):
    return experiment_trajectories(results["circle"], 25.0, "3.8")


def fig_3_10_sim(results):
    return experiment_trajectories(results["bowtie"], 10.0, "3.10")
