"""Figures 3.13-3.15 and the simulated counterparts of the experiments (Figs 3.16-3.19).

Each function takes saved results (scenario -> result) and returns the figure and a table
of exactly what it plots. Lengths in m, angles in rad, times in s.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from mamp.quaternion.fields import AttractiveRepulsive, NavigationFunction, Obstacles
from mamp.repro.results import SimulationResult
from mamp.repro.style import PALETTE, draw_failed_claims, failed_claim_marks, new_figure, padded_limits, with_marks

STUDY = "quaternion"

MARGIN = 0.04  # fraction of the data range added on each side of a data-driven axis limit
GREEN = "#2ca02c"
DARK_GREEN = "#006400"
YELLOW = "#d4a017"
# the caption's yellow dashes for scenario 1; scenario 2 in purple dash-dots, so the two can be told apart
SCENARIO_STYLES = ((YELLOW, "--"), ("#9467bd", "-."))


def runs_of(result: SimulationResult) -> list[tuple[np.ndarray, np.ndarray]]:
    """The (t, state) of every run of a result."""
    a = result.arrays
    return [(a["t"][a["run"] == k], a["state"][a["run"] == k]) for k in np.unique(a["run"])]


def gain_panel_runs(result: SimulationResult, prefix: str):
    """The runs of one gain panel of fig_3_16_sim: (label, t, state, colour, dash) of every label with ``prefix``."""
    labels = [str(v) for v in result.arrays["labels"]]
    runs = runs_of(result)
    for k, label in enumerate(labels):
        if label.startswith(prefix):
            t, s = runs[k]
            yield (label, t, s, *scenario_style(label))


def heading_arrow(ax, state: np.ndarray, length: float) -> None:
    """A green arrow at the initial configuration, pointing along the heading."""
    x, y, th = state
    ax.annotate("", xy=(x + length * np.cos(th), y + length * np.sin(th)), xytext=(x, y),
                arrowprops={"arrowstyle": "-|>", "color": GREEN, "lw": 1.8})


def portrait_panel(ax, result: SimulationResult, title: str) -> pd.DataFrame:
    a = result.arrays
    rho, beta = a["rho"], a["beta"]
    for k in range(rho.shape[1]):
        ax.plot(rho[:, k], beta[:, k] / np.pi, color=PALETTE[0], lw=0.8, alpha=0.8)
        mid = np.searchsorted(-np.abs(beta[:, k] - a["target_beta"][k]), -0.5 * abs(beta[0, k] - a["target_beta"][k]))
        mid = min(max(mid, 1), rho.shape[0] - 1)
        ax.annotate("", xy=(rho[mid, k], beta[mid, k] / np.pi), xytext=(rho[mid - 1, k], beta[mid - 1, k] / np.pi),
                    arrowprops={"arrowstyle": "-|>", "color": PALETTE[0], "lw": 0.8})
    orders = a["equilibrium_order"]
    stable = a["equilibrium_stable"]
    ax.plot(np.zeros(stable.sum()), orders[stable], "o", color=GREEN, ms=8, label="stable equilibrium")
    ax.plot(np.zeros((~stable).sum()), orders[~stable], "o", mfc="none", mec=GREEN, ms=8, mew=1.5,
            label="unstable equilibrium")
    ax.plot(a["rho0"], a["beta0"] / np.pi, ".", color="k", ms=3, label="initial state")
    ax.plot([], [], color=PALETTE[0], lw=0.8, label="trajectory (arrow: direction of motion)")
    ax.set_xlabel(r"$\rho$ [m]")
    ax.set_ylabel(r"$\beta / \pi$")
    ax.set_title(title)
    ax.set_xlim(*padded_limits(0.0, float(np.nanmax(rho)), MARGIN))
    shown = np.concatenate([beta.ravel() / np.pi, orders])
    ax.set_ylim(*padded_limits(float(np.nanmin(shown)), float(np.nanmax(shown)), MARGIN))
    k_index = np.repeat(np.arange(rho.shape[1])[None, :], rho.shape[0], axis=0)
    return pd.DataFrame({"trajectory": k_index.ravel(), "t_s": np.repeat(a["t"], rho.shape[1]),
                         "rho_m": rho.ravel(), "beta_rad": beta.ravel()})


def fig_3_13(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.13: phase portraits of (3.32)-(3.33) for negative and positive gains."""
    fig, (ax, bx) = new_figure(ncols=2, figsize=(10, 5))
    frames = []
    for axis, name, tag in ((ax, "portrait_negative", "(a)"), (bx, "portrait_positive", "(b)")):
        r = results[name]
        title = f"{tag} $k_v$ = {r.metrics['k_v']:g}, $k_\\omega$ = {r.metrics['k_w']:g}"
        frame = portrait_panel(axis, r, title)
        frame.insert(0, "panel", tag)
        frames.append(frame)
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


def trajectories_panel(ax, result: SimulationResult, labels=None, colour="k", ls="-", arrow=0.4) -> pd.DataFrame:
    rows = []
    for k, (t, s) in enumerate(runs_of(result)):
        label = labels[k] if labels is not None else str(k + 1)
        ax.plot(s[:, 0], s[:, 1], color=colour, ls=ls, lw=1.2)
        heading_arrow(ax, s[0], arrow)
        ax.annotate(label, s[0, :2], xytext=(-10, 6), textcoords="offset points", fontsize=8)
        rows.append(pd.DataFrame({"run": label, "t_s": t, "x_m": s[:, 0], "y_m": s[:, 1], "theta_rad": s[:, 2]}))
    ax.plot(0, 0, "o", color=DARK_GREEN, ms=7, label="target (origin)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return pd.concat(rows, ignore_index=True)


def fig_3_14(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.14: 12 initial configurations stabilized to the origin; headings as green arrows."""
    r = results["fig_3_14"]
    fig, ax = new_figure(figsize=(6.4, 6.0))
    data = trajectories_panel(ax, r, labels=[str(v) for v in r.arrays["labels"]])
    ax.plot([], [], color="k", label="trajectory")
    ax.plot([], [], color=GREEN, lw=1.8, label="initial heading")
    ax.set_title("1-6: $k_v$ = -0.1, $k_\\omega$ = -0.5;  7-12: $k_v$ = 0.1, $k_\\omega$ = 0.5")
    ax.legend(fontsize=8, loc="lower left")
    return fig, data


def field_of(result: SimulationResult, kind: str, params: dict[str, float]):
    a = result.arrays
    obstacles = a["obstacles"]
    boundary = float(a["boundary_radius"])
    ob = Obstacles(obstacles[:, :2], obstacles[:, 2], None if np.isnan(boundary) else boundary)
    if kind == "navigation":
        return NavigationFunction(ob, params["kappa"])
    return AttractiveRepulsive(ob, params["attraction"], params["repulsion"], params["influence_m"])


def draw_world(ax, result: SimulationResult, contour_values=None, extent: float = 4.6) -> None:
    a = result.arrays
    for cx, cy, r in a["obstacles"]:
        ax.add_patch(Circle((cx, cy), r, color="0.45", alpha=0.85, zorder=2))
    boundary = float(a["boundary_radius"])
    if np.isfinite(boundary):
        ax.add_patch(Circle((0, 0), boundary, fill=False, color=PALETTE[0], lw=1.5, zorder=2))
    ax.set_xlim(-extent, extent)
    ax.set_ylim(-extent, extent)


def field_contours(ax, values: np.ndarray, grid: np.ndarray, log: bool):
    """Contours at quantiles of the field over the free space, so that every region shows lines."""
    shown = np.log10(np.clip(values, 1e-6, None)) if log else values
    levels = np.unique(np.nanquantile(shown, np.linspace(0.02, 0.98, 20)))
    return ax.contour(grid, grid, shown, levels=levels, cmap="viridis", linewidths=0.6, alpha=0.7, zorder=1)


# colour-bar labels of the contours: psi is dimensionless (Rimon-Koditschek), U = k_a rho^2 / 2 + ... in m^2/s
FIELD_LABELS = {"navigation": r"navigation function $\psi$ [-]",
                "attractive_repulsive": r"$\log_{10} U$, $U$ in m$^2$/s"}
SAME_PATH_M = 0.01  # paths closer than 1 cm (Hausdorff distance) are reported as the same path


def point_to_polyline(points: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distance [m] of each point (n, 2) to the polyline through ``line`` (m, 2), segment by segment."""
    if len(line) == 1:
        return np.linalg.norm(points - line[0], axis=1)
    a, b = line[:-1], line[1:]
    ab = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    ap = points[:, None, :] - a[None, :, :]
    u = np.clip(np.einsum("nmj,mj->nm", ap, ab) / length2, 0.0, 1.0)
    nearest = a[None, :, :] + u[..., None] * ab[None, :, :]
    return np.linalg.norm(points[:, None, :] - nearest, axis=2).min(axis=1)


def path_distance(p: np.ndarray, q: np.ndarray) -> float:
    """Symmetric Hausdorff distance [m] between two paths drawn as polylines (each an (n, 2) array of x, y):
    the farthest any sample of one lies from the polyline of the other."""
    return float(max(point_to_polyline(p, q).max(), point_to_polyline(q, p).max()))


def paths_apart(first: SimulationResult, second: SimulationResult) -> float:
    """The largest Hausdorff distance [m] between the paths of the same start under two fields."""
    pairs = zip(runs_of(first), runs_of(second))
    return max(path_distance(s[:, :2], u[:, :2]) for (_, s), (_, u) in pairs)


def avoidance_panel(ax, result: SimulationResult, title: str, field_kind: str, extent: float) -> pd.DataFrame:
    a = result.arrays
    grid = np.linspace(-extent, extent, 241)
    gx, gy = np.meshgrid(grid, grid)
    draw_world(ax, result, extent=extent)
    field = field_of(result, field_kind, FIELD_PARAMS[field_kind](result))
    with np.errstate(all="ignore"):
        phi, _, _ = field.value_and_gradient(gx, gy)
        free = field.obstacles.clearance(gx, gy) > 0
    contours = field_contours(ax, np.where(free, phi, np.nan), grid, log=field_kind != "navigation")
    bar = ax.figure.colorbar(contours, ax=ax, shrink=0.8, pad=0.02)
    bar.set_label(FIELD_LABELS[field_kind], fontsize=8)
    bar.ax.tick_params(labelsize=7)
    rows = []
    for k, (t, s) in enumerate(runs_of(result)):
        ax.plot(s[:, 0], s[:, 1], color="k", lw=1.2, zorder=3)
        heading_arrow(ax, s[0], 0.45)
        ax.annotate(str(k + 1), s[0, :2], xytext=(6, -10), textcoords="offset points", fontsize=8)
        if a["collided"][k]:
            ax.plot(*s[-1, :2], "x", color=PALETTE[1], ms=9, mew=2, zorder=4)
        rows.append(pd.DataFrame({"run": k + 1, "t_s": t, "x_m": s[:, 0], "y_m": s[:, 1], "theta_rad": s[:, 2],
                                  "collided": bool(a["collided"][k])}))
    ax.plot(0, 0, "o", color=DARK_GREEN, ms=7, zorder=4, label="target")
    ax.plot([], [], "x", color=PALETTE[1], ms=8, mew=2, label="collision (clearance 1 mm)")
    ax.plot([], [], color="k", lw=1.2, label="path (number: its start)")
    ax.plot([], [], color=GREEN, lw=1.8, label="initial heading")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=9)
    return pd.concat(rows, ignore_index=True)   # the legend goes under the panels (two_fields), off the contours


# the field parameters are not in the arrays; the figures redraw the field from these
FIELD_PARAMS = {
    "navigation": lambda r: {"kappa": float(r.arrays["kappa"])},
    "attractive_repulsive": lambda r: {"attraction": float(r.arrays["attraction"]),
                                       "repulsion": float(r.arrays["repulsion"]),
                                       "influence_m": float(r.arrays["influence_m"])},
}


def two_fields(results, nav: str, art: str, extent: float, suffix: str = "") -> tuple[Figure, pd.DataFrame]:
    fig, (ax, bx) = new_figure(ncols=2, figsize=(11, 5.6))
    frames = []
    for axis, name, kind, tag in ((ax, nav, "navigation", r"(a) $\varphi = \psi$, navigation function"),
                                  (bx, art, "attractive_repulsive", r"(b) $\varphi = U$, attractive-repulsive")):
        r = results[name]
        m = r.metrics
        title = (f"{tag}{suffix}\n$k_v$ = {m['k_v']:g}, $k_\\omega$ = {m['k_w']:g}: "
                 f"{m['converged_count']}/{m['runs']} converged, {m['collisions']} collisions")
        frame = avoidance_panel(axis, r, title, kind, extent)
        frame.insert(0, "field", kind)
        frames.append(frame)
    handles, labels = ax.get_legend_handles_labels()      # under the panels, above the note: off the contours
    fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.035), ncol=len(labels), fontsize=8)
    apart = paths_apart(results[nav], results[art])
    if apart < SAME_PATH_M:
        note = (f"Finding: every start follows the same path under both fields (apart by at most {1e3 * apart:.2g} mm): "
                r"in Eq. (3.44) $\mu = \|\nabla\varphi\|$ scales v and $\omega$ alike, so the field sets only the "
                "speed along the path.")
    else:
        note = f"The paths of the same start differ between the fields by up to {apart:.2f} m (Hausdorff distance)."
    fig.text(0.5, 0.0, note, ha="center", va="bottom", fontsize=8, wrap=True)
    fig.get_layout_engine().set(rect=(0, 0.09, 1, 0.91))   # room for the legend and the note below it
    data = pd.concat(frames, ignore_index=True)
    data["paths_apart_max_m"] = apart
    return fig, data


def fig_3_15(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.15: Eq. (3.44) with (a) the navigation function, (b) the attractive-repulsive field."""
    return two_fields(results, "fig_3_15_nav", "fig_3_15_art", 4.8)


def fig_3_15_gradient(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.15 redone with alpha read as the direction of grad phi (errata)."""
    return two_fields(results, "fig_3_15_nav_gradient", "fig_3_15_art_gradient", 4.8,
                      r" [$\alpha$ = direction of $\nabla\varphi$]")


GAIN_PANELS = (("a", "(a) $k_v$ = -0.5, $k_\\omega$ = -1.5 (backward)"), ("b", "(b) $k_v$ = 0.5, $k_\\omega$ = 1.5 (forward)"))


def scenario_style(label: str) -> tuple[str, str]:
    """Colour and dash of a run of fig_3_16_sim (label ``a1``, ``b2``: panel and scenario), the same in Figs 3.16_sim
    and 3.17_sim: scenario 1 the caption's yellow dashes, scenario 2 purple dash-dots."""
    return SCENARIO_STYLES[(int(label[1:]) - 1) % len(SCENARIO_STYLES)]


def _figure_legend_below(fig: Figure, axes, title: str = "") -> None:
    """One legend under the panels (each label once), so that none covers a path or a curve."""
    seen: dict[str, object] = {}
    for axis in axes:
        for handle, label in zip(*axis.get_legend_handles_labels()):
            seen.setdefault(label, handle)
    fig.legend(list(seen.values()), list(seen), loc="outside lower center", ncol=len(seen), fontsize=8,
               title=title.strip() or None, title_fontsize=8)


def fig_3_16_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Simulated counterpart of Fig. 3.16: (a) negative gains (backward), (b) positive (forward)."""
    r = results["fig_3_16_sim"]
    fig, axes = new_figure(ncols=2, figsize=(10, 4.8))
    frames = []
    for axis, (prefix, title) in zip(axes, GAIN_PANELS):
        for label, t, s, colour, dash in gain_panel_runs(r, prefix):
            axis.plot(s[:, 0], s[:, 1], color=colour, ls=dash, lw=2, label=f"scenario {label[1:]}")
            heading_arrow(axis, s[0], 0.3)
            axis.annotate(f"scenario {label[1:]}", s[0, :2], xytext=(5, 5), textcoords="offset points", fontsize=8)
            frames.append(pd.DataFrame({"run": label, "t_s": t, "x_m": s[:, 0], "y_m": s[:, 1], "theta_rad": s[:, 2]}))
        axis.plot(0, 0, "o", color=DARK_GREEN, ms=7, label="target")
        axis.set_aspect("equal")
        axis.set_xlabel("x [m]")
        axis.set_ylabel("y [m]")
        axis.set_title(title + " [simulated]", fontsize=9)
    axes[0].plot([], [], color=GREEN, lw=1.8, label="initial heading")
    _figure_legend_below(fig, axes)
    marks = failed_claim_marks(STUDY, {"fig_3_16_sim": r})
    draw_failed_claims(fig, marks)
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


def fig_3_17_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Simulated counterpart of Fig. 3.17: rho over time in the runs of fig_3_16_sim, in their colours there:
    (a) negative gains, (b) positive gains; scenario 1 yellow dashes, scenario 2 purple dash-dots."""
    r = results["fig_3_16_sim"]
    fig, axes = new_figure(ncols=2, figsize=(10, 4.4), sharey=True)
    frames = []
    for axis, (prefix, title) in zip(axes, GAIN_PANELS):
        for label, t, s, colour, dash in gain_panel_runs(r, prefix):
            rho = np.hypot(s[:, 0], s[:, 1])
            axis.plot(t, rho, color=colour, ls=dash, lw=2, label=f"scenario {label[1:]}")
            frames.append(pd.DataFrame({"run": label, "panel": prefix, "t_s": t, "rho_m": rho}))
        axis.set_xlabel("time t [s]")
        axis.set_title(title + "\nsimulated counterpart of Fig. 3.17 (an experiment)", fontsize=9)
    axes[0].set_ylabel(r"distance to target $\rho$ [m]")
    data = pd.concat(frames, ignore_index=True)
    for axis in axes:
        axis.set_xlim(0, float(data["t_s"].max()))   # the whole run (it was cut at 20 s of 40)
        axis.set_ylim(*padded_limits(0.0, float(data["rho_m"].max()), MARGIN))
    _figure_legend_below(fig, axes, " (colours and dashes as in fig_3_16_sim)")
    marks = failed_claim_marks(STUDY, {"fig_3_16_sim": r})
    draw_failed_claims(fig, marks)
    return fig, with_marks(data, marks)


def fig_3_18_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Simulated counterpart of Fig. 3.18: 6 obstacles, a 2.5 m boundary for the navigation function."""
    return two_fields(results, "fig_3_18_sim_nav", "fig_3_18_sim_art", 2.7, " [simulated]")


def fig_3_19_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Simulated counterpart of Fig. 3.19: phi and ||grad phi|| over time for both fields."""
    fig, axes = new_figure(ncols=2, nrows=2, figsize=(10, 6.4))
    frames = []
    for col, (name, tag, unit) in enumerate((("fig_3_18_sim_nav", r"$\varphi = \psi$", "1/m"),
                                             ("fig_3_18_sim_art", r"$\varphi = U$", "m/s"))):
        r = results[name]
        a = r.arrays
        for k in np.unique(a["run"]):
            sel = a["run"] == k
            axes[0, col].plot(a["t"][sel], a["phi"][sel], color=PALETTE[k], label=f"start {k + 1}")
            axes[1, col].plot(a["t"][sel], a["mu"][sel], color=PALETTE[k], label=f"start {k + 1}")
            frames.append(pd.DataFrame({"field": name, "run": k + 1, "t_s": a["t"][sel], "phi": a["phi"][sel],
                                        "grad_norm": a["mu"][sel]}))
        axes[0, col].set_title(f"{tag} [simulated]")
        axes[0, col].set_ylabel(r"$\varphi(\mathbf{x})$" + (" [-]" if unit == "1/m" else r" [m$^2$/s]"))
        axes[1, col].set_ylabel(r"$\|\nabla\varphi(\mathbf{x})\|$" + f" [{unit}]")
        axes[1, col].set_xlabel("time t [s]")
        axes[0, col].legend(fontsize=8)
    return fig, pd.concat(frames, ignore_index=True)


def table_3_avoidance(results) -> pd.DataFrame:
    """Collisions and convergence of Eq. (3.44) by field, reading of alpha, gains and starts."""
    rows = []
    for name, r in results.items():
        m = r.metrics
        rows.append({"scenario": name, "field": m["field"], "reading": m["reading"], "k_v": m["k_v"], "k_w": m["k_w"],
                     "k_w / k_v": m["gain_ratio_kw_over_kv"], "runs": m["runs"], "converged": m["converged_count"],
                     "collisions": m["collisions"], "invariant max rel. dev.": m["invariant_max_rel_deviation"],
                     "V max rel. increase": m["v_max_rel_increase"], "sin(beta) sign changes": m["sin_beta_sign_changes"]})
    return pd.DataFrame(rows)
