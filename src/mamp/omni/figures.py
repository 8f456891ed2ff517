"""Figs 3.3-3.6 (with a third panel for our own LMI gain), the readings figure and tables."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from mamp.omni.simulation import CONTROLLERS
from mamp.repro.style import PALETTE, new_figure, top_limit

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


def error_norms(result) -> tuple:
    """Figs 3.4 / 3.6: ||e|| [m] and ||e'|| [m/s] over 50 s, dashed at their maxima over each run's window (shaded).

    The y-axis holds every sample (start-up transient included). When the transient peak exceeds
    ``INSET_RATIO`` times the steady part (from the earliest window start on), each panel gets an
    inset of that part on its own scale, so the maxima of Sec. 3.1.3 stay readable.
    """
    a, m = result.arrays, result.metrics
    signal = m["error_signal"]
    fig, axes = new_figure(ncols=3, figsize=(12, 4.4), sharey=True)
    series = {name: (a[f"{name}_pose_error_{signal}"], a[f"{name}_twist_error_{signal}"]) for name in CONTROLLERS}
    t = a["t"]
    top = top_limit([np.nanmax(v) for pair in series.values() for v in pair])
    steady_from = min(m[f"{name}_window_start_s"] for name in CONTROLLERS)
    steady = t >= steady_from
    steady_top = top_limit([np.nanmax(v[steady]) for pair in series.values() for v in pair]
                      + [m[f"{name}_{q}_max"] for name in CONTROLLERS for q in ("pose", "twist")])
    inset = top > INSET_RATIO * steady_top
    frames = []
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
            target.axvspan(m[f"{name}_window_start_s"], m[f"{name}_window_end_s"], color="0.88", zorder=0)
        ax.set_xlabel("time t [s]")
        ax.set_xlim(t[0], t[-1])
        ax.set_title(f"{TITLES[name]}\nmax over the shaded cycle: {m[f'{name}_pose_max']:.2f} m, "
                     f"{m[f'{name}_twist_max']:.2f} m/s", fontsize=9)
        ax.set_ylim(0, top)
        frames.append(pd.DataFrame({"controller": name, "t_s": t, "pose_error_m": pose, "twist_error_m_s": twist}))
    axes[0].set_ylabel(f"error norm ({signal} state): $\\|e\\|$ [m], $\\|\\dot e\\|$ [m/s]")
    handles = [Line2D([], [], color="k", lw=1.0, label=r"$\|e(t)\|_2$ [m]"),
               Line2D([], [], color=PALETTE[0], lw=1.0, label=r"$\|\dot e(t)\|_2$ [m/s]"),
               Line2D([], [], color="0.3", ls="--", lw=0.9, label="maximum over the shaded cycle"),
               Patch(color="0.88", label="cycle of the maxima")]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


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
