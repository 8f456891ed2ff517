"""Figures 2.4-2.9 and the K-versus-lambda2 and RMSE-versus-spacing figures.

Each function takes saved results (scenario -> result) and returns the figure and a
table of exactly what it plots. Lengths are plotted in cm, as in the dissertation.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from mamp.repro.results import SimulationResult
from mamp.repro.style import (
    PALETTE,
    draw_claim_points,
    draw_failed_claims,
    failed_claim_marks,
    freeze_layout,
    new_figure,
    paper_marks,
    paper_text,
    paper_value,
    place_clear_labels,
    with_marks,
)

CM = 100.0
STUDY = "consensus"
ASU_RMSE, ASU_RMSE_PERCENT = "consensus.asu_rmse", "consensus.asu_rmse_percent"   # Fig. 2.9's numbers (claims)
FIFTH_LINK = "consensus.fifth_link_large_elongation"   # Fig. 2.8: "the fifth link undergoes a large elongation"
SETTLED_REL = 1e-3  # Fig. 2.8 (b) ends 25 % after the last time a link is more than 0.1 % off its final length
GAMMA_CM = 0.01  # Sec. 2.1.4: gamma = 0.01 cm "in all simulations" (the asu_spacing results do not store it)
ROUNDING_REL = 0.01  # Fig. 2.6's floor: below it the integrated error departs from Eq. 2.26 by more than 1 %
SLOW, FAST = "regulation_slow", "regulation_fast"
GAIN_COLOURS = {SLOW: "#d62728", FAST: "#2ca02c"}  # red and green, as in Fig. 2.6


def _polyline_samples(polyline: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` (or closer) along a polyline (n, 2), vertices included."""
    out = [polyline[:1]]
    for a, b in zip(polyline[:-1], polyline[1:]):
        count = max(int(np.ceil(np.linalg.norm(b - a) / step)), 1)
        out.append(a + (b - a) * np.linspace(0, 1, count + 1)[1:, None])
    return np.vstack(out)


def link_lengths(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    """Figs 2.4 / 2.5: length of each prismatic joint over time, final value dashed."""
    t = result.arrays["t"]
    lengths = result.arrays["lengths"] * CM
    final = result.metrics["final_link_length_m"] * CM
    fig, ax = new_figure()
    for i in range(lengths.shape[1]):
        ax.plot(t, lengths[:, i], color=PALETTE[i], label=f"link {i + 1}")
    ax.axhline(final, color="k", ls="--", lw=1, label=r"$\|p_d\|/N$ (Eq. 2.33)")
    entry = result.metrics["gamma_entry_time_s"]
    ax.axvline(entry, color="0.4", ls=":", lw=1, label=r"tip enters $\mathcal{B}_\gamma$")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"prismatic length $\|{}^G p_i\|$ [cm]")
    ax.set_title(f"K = {result.metrics['gain']:g}, $\\lambda_2$ = {result.metrics['lambda2']:.3f}")
    ax.legend(ncol=2, fontsize=8)
    data = pd.DataFrame({"t_s": t, **{f"link_{i + 1}_cm": lengths[:, i] for i in range(lengths.shape[1])}})
    return fig, data


def fig_2_4(results) -> tuple[Figure, pd.DataFrame]:
    return link_lengths(results[SLOW])


def fig_2_5(results) -> tuple[Figure, pd.DataFrame]:
    return link_lengths(results[FAST])


def fig_2_6(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.6: ||E(t)|| for both gains, log scale, with Eq. 2.26 dashed."""
    fig, ax = new_figure()
    frames = []
    runs = {name: (results[name].arrays["t"], results[name].arrays["tip_error"] * CM,
                   results[name].arrays["tip_error_predicted"] * CM) for name in (SLOW, FAST)}
    floor = rounding_floor([(error, predicted) for _, error, predicted in runs.values()])
    for name, (t, error, predicted) in runs.items():
        r = results[name]
        keep = error >= floor
        ax.semilogy(t[keep], error[keep], color=GAIN_COLOURS[name], label=f"K = {r.metrics['gain']:g}")
        ax.semilogy(t[keep], predicted[keep], color="k", ls="--", lw=0.8)
        frames.append(pd.DataFrame({"gain": r.metrics["gain"], "t_s": t, "error_cm": error, "eq_2_26_cm": predicted,
                                    "plotted": keep}))
    ax.plot([], [], color="k", ls="--", lw=0.8, label=r"$\|E_0\| e^{-Kt}$ (Eq. 2.26)")
    gamma = results[SLOW].metrics["gamma_m"]
    ax.axhline(gamma * CM, color="0.4", ls=":", lw=1, label=f"$\\gamma$ = {gamma * CM:g} cm")
    ax.axhline(floor, color="0.7", lw=0.8, label=f"floor {floor:.0e} cm: below, integration rounding")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"tracking error $\|E(t)\|_2$ [cm]")
    top = max(float(error.max()) for _, error, _ in runs.values())
    ax.set_ylim(floor / 2, top * 2)
    ax.legend(fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


def rounding_floor(runs: list[tuple[np.ndarray, np.ndarray]], rel: float = ROUNDING_REL) -> float:
    """The smallest error (a power of ten) down to which every run still follows its closed form within ``rel``.

    Below it the integrated error is rounding, not dynamics: Fig. 2.6 draws the runs down to this floor.
    A run that never departs (it ends first) does not set the floor; if none departs, the smallest error does.
    """
    lows = []   # per run that departs: the smallest error before it departs
    for error, predicted in runs:
        off = np.abs(error - predicted) > rel * predicted
        if off.any():
            first_off = int(np.argmax(off))
            lows.append(float(error[:first_off].min()) if first_off else float(error[0]))
    low = max(lows) if lows else min(float(error.min()) for error, _ in runs)
    return float(10 ** np.ceil(np.log10(low)))


def _snapshots_panel(ax, result: SimulationResult, highlight: int | None = None):
    """The robot's links at the snapshot times (intermediate in grey); with ``highlight`` (a link index) that
    link drawn over every snapshot in its colour of Figs 2.4-2.5, so that its length change shows.

    Returns the plotted data and the placement of the time labels, to call once everything else of the figure
    is drawn (the labels are sized from the axes' final scale)."""
    joints = result.arrays["joints"] * CM
    index = result.arrays["snapshot_index"]
    t = result.arrays["t"]
    target = result.arrays["target"] * CM
    rows = []
    labelled: list[np.ndarray] = []
    texts: list[str] = []
    for k, i in enumerate(index):
        first, last = k == 0, k == len(index) - 1
        colour = "k" if first else (PALETTE[0] if last else "0.65")
        label = "initial" if first else ("final" if last else ("intermediate" if k == 1 else None))
        ax.plot(joints[i, :, 0], joints[i, :, 1], "-o", color=colour, ms=3, lw=1.4 if first or last else 1, label=label)
        if highlight is not None:
            link = joints[i, highlight:highlight + 2, :2]
            ax.plot(link[:, 0], link[:, 1], "-", color=PALETTE[highlight], lw=3.0 if first or last else 2.0,
                    alpha=1.0 if first or last else 0.6, solid_capstyle="butt", zorder=3,
                    label=f"link {highlight + 1} (its length: panel b)" if k == 0 else None)
        tip = joints[i, -1, :2]
        if all(np.linalg.norm(tip - other) > 0.12 for other in labelled):  # one label per 0.12 cm of tip positions
            labelled.append(tip)
            texts.append(f"{t[i]:.3g} s")
        for j, point in enumerate(joints[i]):
            rows.append({"t_s": t[i], "joint": j, "x_cm": point[0], "y_cm": point[1]})
    ax.plot(*target[:2], "*", color=PALETTE[1], ms=12, label=r"target $p_d$")
    ax.plot(0, 0, "ks", ms=6, label="base")
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("y [cm]")
    ax.legend(fontsize=8, loc="upper left")
    drawn = [joints[i, :, :2] for i in index]
    obstacles = np.vstack([_polyline_samples(line, 0.02) for line in drawn] + [target[None, :2], np.zeros((1, 2))])
    return pd.DataFrame(rows), lambda: place_clear_labels(ax, np.array(labelled), texts, obstacles)


def configuration_snapshots(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.7 (and panel (a) of Fig. 2.8): the robot's links at the snapshot times; intermediate in grey."""
    fig, ax = new_figure(figsize=(5.6, 4.6))
    data, place_time_labels = _snapshots_panel(ax, result)
    ax.set_title(f"K = {result.metrics['gain']:g}")
    place_time_labels()
    return fig, data


def fig_2_7(results) -> tuple[Figure, pd.DataFrame]:
    return configuration_snapshots(results[SLOW])


def _settled_until(t: np.ndarray, lengths: np.ndarray, rel: float = SETTLED_REL) -> float:
    """25 % past the last time any length is more than ``rel`` off its final value (the whole run if never settled)."""
    off = np.abs(lengths / lengths[-1] - 1.0).max(axis=1) > rel
    last = float(t[np.flatnonzero(off)[-1]]) if off.any() else float(t[0])
    return float(min(t[-1], max(1.25 * last, t[min(1, len(t) - 1)])))


def fig_2_8(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.8 (K = 0.764): (a) the configurations with link 5 drawn over each, (b) every link's length change from
    its initial length until the lengths settle, link 5 bold, its extreme written and the failed claim marked."""
    r = results[FAST]
    t, lengths = r.arrays["t"], r.arrays["lengths"] * CM
    n = lengths.shape[1]
    fifth = n - 1
    fig, (ax, bx) = new_figure(ncols=2, figsize=(11.0, 4.9), width_ratios=(1.0, 1.1))
    snaps, place_time_labels = _snapshots_panel(ax, r, highlight=fifth)
    ax.set_title(f"(a) K = {r.metrics['gain']:g}: configurations; link {n} in colour", fontsize=9)
    until = _settled_until(t, lengths)
    keep = t <= until + 1e-12
    change = 100.0 * (lengths / lengths[0] - 1.0)
    for i in range(n):
        bold = i == fifth
        bx.plot(t[keep], change[keep, i], color=PALETTE[i], lw=2.4 if bold else 1.1, label=f"link {i + 1}",
                zorder=4 if bold else 3)
    final = 100.0 * (r.metrics["final_link_length_m"] * CM / lengths[0] - 1.0)
    bx.axhline(0.0, color="0.3", ls=":", lw=1.0, label="initial length (1 cm each)")
    bx.axhline(final.mean(), color="k", ls="--", lw=1.0,
               label=rf"final length $\|p_d\|/N$ = {r.metrics['final_link_length_m'] * CM:.3g} cm (Eq. 2.33)")
    k_min, k_max = int(np.argmin(lengths[:, fifth])), int(np.argmax(lengths[:, fifth]))
    grows = lengths[k_max, fifth] > lengths[0, fifth] * (1 + 1e-6)
    words = (f"link {n}: {lengths[0, fifth]:.3g} cm at t = 0, shortest {lengths[k_min, fifth]:.3g} cm "
             f"({change[k_min, fifth]:+.0f} %) at t = {t[k_min]:.2g} s;\n"
             + (f"longest {lengths[k_max, fifth]:.3g} cm ({change[k_max, fifth]:+.1f} %)" if grows
                else "it never grows beyond its initial length: it contracts"))
    bx.annotate(words, (t[k_min], change[k_min, fifth]), xytext=(0.97, 0.40), textcoords="axes fraction",
                ha="right", va="center", fontsize=7.5, color=PALETTE[fifth],
                bbox={"boxstyle": "round,pad=0.3", "fc": "w", "ec": PALETTE[fifth], "lw": 0.6},
                arrowprops={"arrowstyle": "-", "color": PALETTE[fifth], "lw": 0.8})
    bx.set_xlim(float(t[0]), until)
    bx.set_xlabel("time t [s]")
    bx.set_ylabel(r"length change from the initial length [%]")
    bx.set_title(f"(b) link lengths until they settle (Fig. 2.5 shows the whole {t[-1]:g} s)", fontsize=9)
    bx.legend(fontsize=7, loc="lower right", ncol=2)
    marks = failed_claim_marks(STUDY, {FAST: r}, where={FIFTH_LINK: (float(t[k_min]), float(change[k_min, fifth]), "b")})
    draw_claim_points(bx, marks, "b")
    draw_failed_claims(fig, marks, ncol=1)
    freeze_layout(fig)      # the labels are sized from the final scale: no layout pass may change it after them
    place_time_labels()
    snaps["panel"] = "a"
    series = pd.DataFrame({"panel": "b", "t_s": np.repeat(t[keep], n), "link": np.tile(np.arange(1, n + 1), keep.sum()),
                           "length_cm": lengths[keep].ravel(), "change_percent": change[keep].ravel()})
    return fig, with_marks(pd.concat([snaps, series], ignore_index=True), marks)


def fig_2_9(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.9: the 15-link robot's tip through the points of "ASU", with snapshots."""
    r = results["asu"]
    a = r.arrays
    fig, ax = new_figure(figsize=(7.4, 6.2))
    for name in ("A", "S", "U"):
        outline = a[f"outline_{name}"] * CM
        ax.plot(outline[:, 0], outline[:, 1], color=PALETTE[3], lw=4, alpha=0.35,
                label="reference letters" if name == "A" else None)
    snapshots = a["snapshot_joints"] * CM
    for k, joints in enumerate(snapshots):
        ax.plot(joints[:, 0], joints[:, 1], "-o", color="0.6", ms=2, lw=0.8, label="configurations" if k == 0 else None)
    tip = a["tip"] * CM
    labels = a["point_labels"]
    index = a["target_index"]
    on_letter = (labels[index] != "transit") & (labels[index] == labels[np.maximum(index - 1, 0)]) & (index > 0)
    ax.plot(np.where(on_letter, tip[:, 0], np.nan), np.where(on_letter, tip[:, 1], np.nan), color=PALETTE[0], lw=1.0,
            label="tip path on the letters")
    ax.plot(np.where(~on_letter, tip[:, 0], np.nan), np.where(~on_letter, tip[:, 1], np.nan), color=PALETTE[0], lw=0.8,
            ls="--", alpha=0.7, label="tip path: approach and transits")
    points = a["points"] * CM
    ax.plot(points[:, 0], points[:, 1], ".", color="k", ms=1.5, label="points of $\\mathcal{P}$")
    ax.plot(0, 0, "ks", ms=6, label="base")
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("y [cm]")
    ax.set_title(f"N = 15, K = 0.25, average RMSE = {r.metrics['rmse_mean_cm']:.4f} cm ({paper_text(ASU_RMSE)}), "
                 f"{r.metrics['rmse_mean_percent_of_length']:.3f} % of the length ({paper_text(ASU_RMSE_PERCENT)})",
                 fontsize=9)
    fig.legend(*ax.get_legend_handles_labels(), fontsize=8, loc="outside lower center", ncol=3)  # clear of the arm
    marks = failed_claim_marks(STUDY, {"asu": r})
    draw_failed_claims(fig, marks, ncol=1)
    freeze_layout(fig)      # the labels are sized from the final scale: no layout pass may change it after them
    drawn = [a[f"outline_{name}"] * CM for name in ("A", "S", "U")] + [j[:, :2] for j in snapshots]
    obstacles = np.vstack([_polyline_samples(line, 0.05) for line in drawn] + [tip[::5, :2], points[:, :2]])
    place_clear_labels(ax, snapshots[:, -1, :2], [f"{time:.0f} s" for time in a["snapshot_times"]], obstacles)
    data = pd.DataFrame({"t_s": a["t"], "tip_x_cm": tip[:, 0], "tip_y_cm": tip[:, 1], "target_index": a["target_index"]})
    return fig, with_marks(data, marks + paper_marks((ASU_RMSE, ASU_RMSE_PERCENT), {"asu": r}, STUDY))


def _log_limits(values, margin_decades: float = 0.15) -> tuple[float, float]:
    """Log-axis limits from the positive data, widened by ``margin_decades`` on each side."""
    positive = np.asarray(values, float)
    positive = positive[np.isfinite(positive) & (positive > 0)]
    low, high = np.log10(positive.min()), np.log10(positive.max())
    return 10 ** (low - margin_decades), 10 ** (high + margin_decades)


SAME_RATE_REL = 0.01  # rates of all N within 1 % of each other at every K / lambda2 are said to coincide


def _spread_over_n(a, key: str) -> float:
    """The largest relative spread over N of a fitted rate / lambda2 at one K / lambda2."""
    spreads = []
    for ratio in np.unique(a["gain_ratio"]):
        at = a["gain_ratio"] == ratio
        values = a[key][at] / a["lambda2"][at]
        spreads.append(float(np.ptp(values) / np.mean(values)))
    return max(spreads)


def fig_2_rates(results) -> tuple[Figure, pd.DataFrame]:
    """Fitted decay rates over K / lambda2: tip error at K, disagreement at min(K, lambda2).

    (a) One marker size per N (largest for the smallest N), so rates that coincide across N stay
    visible as concentric rings. (b) One colour per K / lambda2 from a sequential map with a colour bar
    (12 curves: a categorical palette would repeat).
    """
    a = results["rate_sweep"].arrays
    fig, (ax, bx) = new_figure(ncols=2, figsize=(11, 4.4))
    ratio = np.geomspace(a["gain_ratio"].min(), a["gain_ratio"].max(), 200)
    ax.loglog(ratio, ratio, "k-", lw=0.8, label=r"$K/\lambda_2$ (Eq. 2.26)")
    ax.loglog(ratio, np.minimum(ratio, 1), "k--", lw=0.8, label=r"$\min(K,\lambda_2)/\lambda_2$ (Eq. 2.28)")
    sizes = np.linspace(11, 4, len(np.unique(a["n_segments"])))
    for k, n in enumerate(np.unique(a["n_segments"])):
        sel = a["n_segments"] == n
        ax.loglog(a["gain_ratio"][sel], a["tip_rate"][sel] / a["lambda2"][sel], "o", ms=sizes[k], mfc="none", mew=1.2,
                  color=PALETTE[k], label=f"tip, N = {n}")
        ax.loglog(a["gain_ratio"][sel], a["dispersion_rate"][sel] / a["lambda2"][sel], "s", ms=0.8 * sizes[k],
                  mfc="none", mew=1.0, color=PALETTE[k], label=f"disagreement, N = {n}")
    shown = np.concatenate([a["tip_rate"] / a["lambda2"], a["dispersion_rate"] / a["lambda2"], ratio])
    ax.set_xlim(*_log_limits(ratio, 0.1))
    ax.set_ylim(*_log_limits(shown))
    ax.set_xlabel(r"$K / \lambda_2(L)$ [-]")
    ax.set_ylabel(r"fitted decay rate $/ \lambda_2(L)$ [-]")
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    spread = max(_spread_over_n(a, "tip_rate"), _spread_over_n(a, "dispersion_rate"))
    counts = ", ".join(str(n) for n in np.unique(a["n_segments"]))
    ax.set_title(f"(a) decay rates: N = {counts} within {100 * spread:.2g} % (concentric rings)"
                 if spread < SAME_RATE_REL else "(a) decay rates", fontsize=10)
    sel = np.flatnonzero(a["n_segments"] == 5)
    norm = LogNorm(a["gain_ratio"][sel].min(), a["gain_ratio"][sel].max())
    cmap = colormaps["viridis"]
    curves = []
    for i in sel:
        scale = min(a["gain"][i], a["lambda2"][i])
        ls = "-" if a["gain_ratio"][i] < 1 else "--"
        bx.semilogy(a["time"][i] * scale, a["dispersion_normalized"][i], color=cmap(norm(a["gain_ratio"][i])), lw=1, ls=ls)
        curves.append(a["dispersion_normalized"][i])
    bx.set_ylim(*_log_limits(np.concatenate(curves), 0.3))
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=bx, pad=0.02)
    bar.set_label(r"$K / \lambda_2$ [-] (solid: $K < \lambda_2$, dashed: $K > \lambda_2$)", fontsize=8)
    bx.set_xlabel(r"$t \cdot \min(K, \lambda_2)$ [-]")
    bx.set_ylabel("disagreement / initial value [-]")
    bx.set_title("(b) disagreement, N = 5", fontsize=10)
    data = pd.DataFrame({key: a[key] for key in ("n_segments", "gain_ratio", "gain", "lambda2", "tip_rate",
                                                  "dispersion_rate", "predicted_dispersion_rate")})
    return fig, data


def fig_2_rmse_spacing(results) -> tuple[Figure, pd.DataFrame]:
    """ASU average RMSE against the spacing of the points of P, three definitions."""
    a = results["asu_spacing"].arrays
    spacing = a["spacing_m"] * CM
    fig, ax = new_figure()
    ax.loglog(spacing, a["rmse_mean_cm"], "o-", color=PALETTE[0], label="arc-length samples vs outline (primary)")
    ax.loglog(spacing, a["rmse_time_mean_cm"], "s--", color=PALETTE[2], label="time samples vs outline")
    ax.loglog(spacing, a["rmse_polyline_mean_cm"], "^:", color=PALETTE[4], label="arc-length samples vs polyline of P")
    ax.axhline(paper_value(ASU_RMSE), color=PALETTE[1], lw=1, label=paper_text(ASU_RMSE).replace("paper", "paper:"))
    ax.axhline(GAMMA_CM, color="0.4", ls=":", lw=1, label=f"$\\gamma$ = {GAMMA_CM:g} cm")
    ax.set_xlabel("largest spacing of the points of P [cm]")
    ax.set_ylabel("average RMSE [cm]")
    # the legend goes below the axes so that it covers neither the curves nor the reference lines
    fig.legend(*ax.get_legend_handles_labels(), fontsize=8, loc="outside lower center", ncol=2)
    data = pd.DataFrame({"spacing_cm": spacing, "rmse_cm": a["rmse_mean_cm"], "rmse_time_cm": a["rmse_time_mean_cm"],
                         "rmse_polyline_cm": a["rmse_polyline_mean_cm"]})
    return fig, data


def table_2_rates(results) -> pd.DataFrame:
    a = results["rate_sweep"].arrays
    return pd.DataFrame({
        "N": a["n_segments"], "K/lambda2": a["gain_ratio"], "K [1/s]": a["gain"], "lambda2 [1/s]": a["lambda2"],
        "tip rate [1/s]": a["tip_rate"], "tip rel. error": a["tip_rate_rel_error"],
        "disagreement rate [1/s]": a["dispersion_rate"], "min(K, lambda2) [1/s]": a["predicted_dispersion_rate"],
        "disagreement rel. error": a["dispersion_rate_rel_error"],
    })


def table_2_rmse_spacing(results) -> pd.DataFrame:
    a = results["asu_spacing"].arrays
    return pd.DataFrame({
        "spacing [cm]": a["spacing_m"] * CM, "points": a["n_points"].astype(int), "duration [s]": a["total_time_s"],
        "RMSE [cm]": a["rmse_mean_cm"], "RMSE, time samples [cm]": a["rmse_time_mean_cm"],
        "RMSE vs polyline [cm]": a["rmse_polyline_mean_cm"], "RMSE [% of 15 cm]": a["rmse_mean_cm"] / 15 * 100,
    })


def table_2_overshoot_region(results) -> pd.DataFrame:
    """One row per K / lambda2: per start, the overshooting links and the largest overshoot (% of the final length)."""
    r = results["overshoot_sweep"]
    a = r.arrays
    starts = np.unique(a["start"])
    rows = []
    for ratio in np.unique(a["gain_ratio"]):
        row: dict[str, object] = {"K/lambda2": ratio, "K [1/s]": ratio * r.metrics["lambda2"]}
        at = a["gain_ratio"] == ratio
        for s in starts:
            k = np.nonzero(at & (a["start"] == s))[0][0]
            count = int(a["overshooting_links"][k])
            row[f"start {s}"] = (f"{count} (link {a['overshoot_max_link'][k]}: {100 * a['overshoot_max_rel'][k]:.2g} %)"
                                 if count else "0")
        row["runs overshooting"] = int(np.sum(a["overshooting_links"][at] > 0))
        rows.append(row)
    summary = {"K/lambda2": "no overshoot up to", "K [1/s]": ""}
    for s, value in zip(starts, a["holds_up_to_ratio"]):
        summary[f"start {s}"] = f"{value:g}" if value > 0 else "none (overshoots at every K)"
    summary["runs overshooting"] = ""
    rows.append(summary)
    return pd.DataFrame(rows)
