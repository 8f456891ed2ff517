"""Figures 2.4-2.9 and the K-versus-lambda2 and RMSE-versus-spacing figures.

Each function takes saved results (scenario -> result) and returns the figure and a
table of exactly what it plots. Lengths are plotted in cm, as in the dissertation.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from mamp.repro.results import SimulationResult
from mamp.repro.style import PALETTE, new_figure

CM = 100.0
SLOW, FAST = "regulation_slow", "regulation_fast"
GAIN_COLOURS = {SLOW: "#d62728", FAST: "#2ca02c"}  # red and green, as in Fig. 2.6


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
    for name in (SLOW, FAST):
        r = results[name]
        t, error, predicted = r.arrays["t"], r.arrays["tip_error"] * CM, r.arrays["tip_error_predicted"] * CM
        keep = error > 1e-9
        ax.semilogy(t[keep], error[keep], color=GAIN_COLOURS[name], label=f"K = {r.metrics['gain']:g}")
        ax.semilogy(t[keep], predicted[keep], color="k", ls="--", lw=0.8)
        frames.append(pd.DataFrame({"gain": r.metrics["gain"], "t_s": t, "error_cm": error, "eq_2_26_cm": predicted}))
    ax.plot([], [], color="k", ls="--", lw=0.8, label=r"$\|E_0\| e^{-Kt}$ (Eq. 2.26)")
    gamma = results[SLOW].metrics.get("gamma_m", 1e-4)
    ax.axhline(gamma * CM, color="0.4", ls=":", lw=1, label=r"$\gamma$ = 0.01 cm")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"tracking error $\|E(t)\|_2$ [cm]")
    ax.set_ylim(1e-6, None)
    ax.legend()
    return fig, pd.concat(frames, ignore_index=True)


def configuration_snapshots(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    """Figs 2.7 / 2.8: the robot's links at the snapshot times; intermediate in grey."""
    joints = result.arrays["joints"] * CM
    index = result.arrays["snapshot_index"]
    t = result.arrays["t"]
    target = result.arrays["target"] * CM
    fig, ax = new_figure(figsize=(5.6, 4.6))
    rows = []
    labelled: list[np.ndarray] = []
    for k, i in enumerate(index):
        first, last = k == 0, k == len(index) - 1
        colour = "k" if first else (PALETTE[0] if last else "0.65")
        label = "initial" if first else ("final" if last else ("intermediate" if k == 1 else None))
        ax.plot(joints[i, :, 0], joints[i, :, 1], "-o", color=colour, ms=3, lw=1.4 if first or last else 1, label=label)
        tip = joints[i, -1, :2]
        if all(np.linalg.norm(tip - other) > 0.12 for other in labelled):  # skip labels that would overlap
            ax.annotate(f"{t[i]:.3g} s", tip, fontsize=7, color="0.3", xytext=(3, 3), textcoords="offset points")
            labelled.append(tip)
        for j, point in enumerate(joints[i]):
            rows.append({"t_s": t[i], "joint": j, "x_cm": point[0], "y_cm": point[1]})
    ax.plot(*target[:2], "*", color=PALETTE[1], ms=12, label=r"target $p_d$")
    ax.plot(0, 0, "ks", ms=6, label="base")
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("y [cm]")
    ax.set_title(f"K = {result.metrics['gain']:g}")
    ax.legend(fontsize=8, loc="best")
    return fig, pd.DataFrame(rows)


def fig_2_7(results) -> tuple[Figure, pd.DataFrame]:
    return configuration_snapshots(results[SLOW])


def fig_2_8(results) -> tuple[Figure, pd.DataFrame]:
    return configuration_snapshots(results[FAST])


def fig_2_9(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 2.9: the 15-link robot's tip through the points of "ASU", with snapshots."""
    r = results["asu"]
    a = r.arrays
    fig, ax = new_figure(figsize=(7.0, 5.2))
    for name in ("A", "S", "U"):
        outline = a[f"outline_{name}"] * CM
        ax.plot(outline[:, 0], outline[:, 1], color=PALETTE[3], lw=4, alpha=0.35,
                label="reference letters" if name == "A" else None)
    for k, (time, joints) in enumerate(zip(a["snapshot_times"], a["snapshot_joints"] * CM)):
        ax.plot(joints[:, 0], joints[:, 1], "-o", color="0.6", ms=2, lw=0.8, label="configurations" if k == 0 else None)
        ax.annotate(f"{time:.0f} s", joints[-1, :2], fontsize=7, color="0.35", xytext=(3, -9), textcoords="offset points")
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
    ax.set_title(f"N = 15, K = 0.25, average RMSE = {r.metrics['rmse_mean_cm']:.4f} cm")
    ax.legend(fontsize=8, loc="lower right")
    data = pd.DataFrame({"t_s": a["t"], "tip_x_cm": tip[:, 0], "tip_y_cm": tip[:, 1], "target_index": a["target_index"]})
    return fig, data


def fig_2_rates(results) -> tuple[Figure, pd.DataFrame]:
    """Fitted decay rates over K / lambda2: tip error at K, disagreement at min(K, lambda2)."""
    a = results["rate_sweep"].arrays
    fig, (ax, bx) = new_figure(ncols=2, figsize=(10, 4.2))
    ratio = np.geomspace(a["gain_ratio"].min(), a["gain_ratio"].max(), 200)
    ax.loglog(ratio, ratio, "k-", lw=0.8, label=r"$K/\lambda_2$ (Eq. 2.26)")
    ax.loglog(ratio, np.minimum(ratio, 1), "k--", lw=0.8, label=r"$\min(K,\lambda_2)/\lambda_2$ (Eq. 2.28)")
    for k, n in enumerate(np.unique(a["n_segments"])):
        sel = a["n_segments"] == n
        ax.loglog(a["gain_ratio"][sel], a["tip_rate"][sel] / a["lambda2"][sel], "o", mfc="none", color=PALETTE[k], label=f"tip, N = {n}")
        ax.loglog(a["gain_ratio"][sel], a["dispersion_rate"][sel] / a["lambda2"][sel], "s", ms=4, color=PALETTE[k], label=f"disagreement, N = {n}")
    ax.set_xlabel(r"$K / \lambda_2(L)$")
    ax.set_ylabel(r"fitted decay rate $/ \lambda_2(L)$")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("(a) decay rates")
    sel = np.flatnonzero(a["n_segments"] == 5)
    for k, i in enumerate(sel):
        scale = min(a["gain"][i], a["lambda2"][i])
        bx.semilogy(a["time"][i] * scale, a["dispersion_normalized"][i], color=PALETTE[k % len(PALETTE)], lw=1,
                    label=f"K/$\\lambda_2$ = {a['gain_ratio'][i]:.2g}")
    bx.set_xlabel(r"$t \cdot \min(K, \lambda_2)$")
    bx.set_ylabel("disagreement / initial value")
    bx.set_ylim(1e-12, 10)
    bx.set_title("(b) disagreement, N = 5")
    bx.legend(fontsize=6, ncol=2)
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
    ax.axhline(0.024, color=PALETTE[1], lw=1, label="paper: 0.024 cm")
    ax.axhline(0.01, color="0.4", ls=":", lw=1, label=r"$\gamma$ = 0.01 cm")
    ax.set_xlabel("largest spacing of the points of P [cm]")
    ax.set_ylabel("average RMSE [cm]")
    ax.legend(fontsize=8)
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
