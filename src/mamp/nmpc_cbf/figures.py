"""Figures and tables of Sec. 3.4 from saved results (no solver runs here).

Figs 3.45-3.47 are the overhead views of the three scenarios (initial configurations,
desired trajectories, obstacles), drawn from the ``layout`` runs (desired trajectories only).
The outcomes, which the dissertation shows only in videos, are drawn per scenario: the
actual against the desired paths for every variant, and over time the tracking error, the
smallest robot-robot and robot-obstacle clearances (0 = the safety radius) and the inputs.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from mamp.repro.results import SimulationResult
from mamp.repro.style import (
    NOT_REACHED,
    PALETTE,
    VIOLATION,
    Mark,
    agent_names,
    data_limits,
    draw_marks,
    draw_note,
    goal_misses,
    mark_legend_handles,
    new_figure,
    robot_colour,
    with_marks,
)

LAYOUTS = {"cross": "Intersection Cross", "merge": "Lane Merging", "change": "Lane Changing"}
VARIANTS = {  # suffix -> legend label, line style
    "free_cbc01": ("no obstacles, CBC beta = 0.1", "-"),
    "free_dcbc01": ("no obstacles, CBC beta = 0.1 (discrete form)", (0, (5, 1))),
    "obs_cbc01": ("CBC beta = 0.1 (continuous)", "-"),
    "obs_cbc02": ("CBC beta = 0.2 (continuous)", "--"),
    "obs_dcbc01": ("CBC beta = 0.1 (discrete form)", "-."),
    "obs_dist": ("distance constraint (Sec. 3.3)", ":"),
}
PRIMARY = "obs_cbc01"
# the variants run by default per scenario: both CBC forms with and without obstacles, beta = 0.2 and the
# distance constraints with obstacles (issue 27)
VARIANTS_OF = {layout: ("free_cbc01", "free_dcbc01", "obs_cbc01", "obs_cbc02", "obs_dcbc01", "obs_dist")
               for layout in ("cross", "merge", "change")}
VARIANT_COLOURS = {"free_cbc01": "#7f7f7f", "free_dcbc01": "#3f3f3f", "obs_cbc01": "#1f77b4", "obs_cbc02": "#ff7f0e",
                   "obs_dcbc01": "#2ca02c", "obs_dist": "#d62728"}
A_SWEEP = ("change_obs_cbc01_a002", "change_obs_cbc01", "change_obs_cbc01_a015")   # a = 0.02, 0.05, 0.15 m
# (a = 0.1 m runs on demand: mamp run nmpc_cbf change_obs_cbc01 --set offset_a_m=0.1; CPU budget)
LIMIT_MARGIN = 0.04              # axis limits: the data's span plus 4 % on each side (chosen)
TIME_DOTS_S = 2.0                # dots on the desired trajectories every 2 s (when a robot should be where)
CLEARANCE_FLOOR_M = -0.02        # clearance axes start here: a violation shows below the 0 line
VIOLATION_TOLERANCE_M = 0.002    # marked when the clearance is below -2 mm: the no_collision claims' tolerance
                                 # (Euler prediction against the exact plant, 1 mm per pair and step, and between samples)


def _colour(i: int) -> str:
    return robot_colour(i)       # robot i: the one robot palette of mamp.repro.style (same colours as before)


def scenarios_of(layout: str) -> tuple[str, ...]:
    return tuple(f"{layout}_{v}" for v in VARIANTS_OF[layout])


def _obstacles(ax, obstacles: np.ndarray, radius: float) -> None:
    for x, y, r in np.asarray(obstacles).reshape(-1, 3):
        ax.add_patch(Circle((x, y), r, fc="0.6", ec="0.3", lw=0.8, zorder=1))
        ax.add_patch(Circle((x, y), r + radius, fc="none", ec="0.5", ls=":", lw=0.8, zorder=1))


def _robot(ax, pose: np.ndarray, radius: float, colour: str, label: str | None = None) -> None:
    ax.add_patch(Circle(pose[:2], radius, fc="none", ec=colour, lw=1.2, zorder=3))
    ax.annotate("", xy=(pose[0] + radius * np.cos(pose[2]), pose[1] + radius * np.sin(pose[2])), xytext=pose[:2],
                arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.2}, zorder=4)
    if label:
        ax.text(pose[0], pose[1] - 1.15 * radius, label, fontsize=7.5, ha="center", va="top", color=colour, zorder=4)


def overview(result: SimulationResult, title: str) -> tuple[Figure, pd.DataFrame]:
    """Figs 3.45-3.47: initial configurations (circle: safety radius, arrow: heading), desired trajectories
    (dashed, dots every TIME_DOTS_S s), obstacles (grey) and their safety margin (dotted: r_obs + r)."""
    a = result.arrays
    xd, t, starts = a["desired_states"], a["t"], a["starts"]
    radius, obstacles = float(a["robot_radius"][0]), a["obstacles"]
    fig, ax = new_figure(figsize=(6.4, 5.4))
    names = agent_names(xd.shape[1])
    dots = np.isclose(np.mod(t + 1e-9, TIME_DOTS_S), 0.0, atol=1e-6)
    frames = []
    for i in range(xd.shape[1]):
        ax.plot(xd[:, i, 0], xd[:, i, 1], "--", color=_colour(i), lw=1.3)
        ax.plot(xd[dots, i, 0], xd[dots, i, 1], "o", color=_colour(i), ms=3.5)
        _robot(ax, starts[i], radius, _colour(i), names[i])
        frames.append(pd.DataFrame({"series": f"{names[i]} desired", "t": t, "x": xd[:, i, 0], "y": xd[:, i, 1],
                                    "theta": xd[:, i, 2]}))
        frames.append(pd.DataFrame({"series": f"{names[i]} start", "t": [0.0], "x": [starts[i, 0]],
                                    "y": [starts[i, 1]], "theta": [starts[i, 2]]}))
    _obstacles(ax, obstacles, radius)
    for j, (x, y, r) in enumerate(np.asarray(obstacles).reshape(-1, 3)):
        frames.append(pd.DataFrame({"series": f"obstacle {j + 1}", "t": [np.nan], "x": [x], "y": [y], "r": [r]}))
    xs = [xd[..., 0], starts[:, 0] - radius, starts[:, 0] + radius]
    ys = [xd[..., 1], starts[:, 1] - 1.6 * radius, starts[:, 1] + radius]
    for x, y, r in np.asarray(obstacles).reshape(-1, 3):
        xs += [np.array([x - r - radius, x + r + radius])]
        ys += [np.array([y - r - radius, y + r + radius])]
    ax.set_xlim(*data_limits(*xs, margin=LIMIT_MARGIN))
    ax.set_ylim(*data_limits(*ys, margin=LIMIT_MARGIN))
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=10)
    handles = [Line2D([], [], color=_colour(i), ls="--", marker="o", ms=3.5, label=f"{names[i]} desired trajectory")
               for i in range(xd.shape[1])]
    handles += [Line2D([], [], color="k", marker="o", mfc="none", ls="none", ms=9,
                       label=f"initial configuration (safety radius r = {radius:g} m, arrow: heading)"),
                Patch(fc="0.6", ec="0.3", label="obstacle"),
                Line2D([], [], color="0.5", ls=":", label="obstacle + r (the barrier's boundary)"),
                Line2D([], [], color="k", marker="o", ls="none", ms=3.5, label=f"desired position every {TIME_DOTS_S:g} s")]
    fig.legend(handles=handles, loc="outside lower center", ncols=2, fontsize=7.5)
    return fig, with_marks(pd.concat(frames, ignore_index=True), [])


def _overview(scenario: str, title: str):
    return lambda results: overview(results[scenario], title)


def _end_marks(result: SimulationResult, panel: str) -> list[Mark]:
    """Robots that end farther than the end tolerance from the end of their path."""
    a, m = result.arrays, result.metrics
    marks = goal_misses(a["states"][-1, :, :2], a["desired_states"][-1, :, :2], m["end_tolerance_m"],
                        float(a["t"][-1]), panel=panel)
    return [Mark(mk.kind, mk.label.replace("from goal", "from its path's end"), mk.x, mk.y, mk.t_s, mk.value,
                 mk.unit, mk.who, mk.panel, mk.segment) for mk in marks]


def _clearance_marks(result: SimulationResult, panel: str) -> list[Mark]:
    """The worst sample of a negative robot-robot or robot-obstacle clearance (a collision), at its time."""
    a = result.arrays
    marks = []
    for key, what in (("robot_clearance", "robot-robot"), ("obstacle_clearance", "robot-obstacle")):
        c = a[key]
        if np.isfinite(c).any() and np.nanmin(c) < -VIOLATION_TOLERANCE_M:
            k = int(np.nanargmin(c))
            marks.append(Mark(VIOLATION, f"{what} clearance {c[k] * 100:.1f} cm at {a['t'][k]:.2f} s", float(a["t"][k]),
                              float(c[k]), float(a["t"][k]), float(c[k]), "m", what, panel))
    return marks


def paths_figure(results, layout: str) -> tuple[Figure, pd.DataFrame]:
    """Actual (solid) against desired (dashed) trajectories of every variant of one scenario, one panel each."""
    rows = (len(VARIANTS_OF[layout]) + 2) // 2          # one panel per variant and one for the legend
    fig, axes = new_figure(ncols=2, nrows=rows, figsize=(12.5, 3.5 * rows))
    axes = np.ravel(axes)
    frames, marks, spans = [], [], []
    names: list[str] = []
    for ax, variant in zip(axes, VARIANTS_OF[layout]):
        r = results[f"{layout}_{variant}"]
        a, m = r.arrays, r.metrics
        x, xd, radius = a["states"], a["desired_states"], float(a["robot_radius"][0])
        names = agent_names(x.shape[1])
        for i in range(x.shape[1]):
            ax.plot(xd[:, i, 0], xd[:, i, 1], "--", color=_colour(i), lw=0.9, alpha=0.8)
            ax.plot(x[:, i, 0], x[:, i, 1], "-", color=_colour(i), lw=1.5)
            ax.add_patch(Circle(x[-1, i, :2], radius, fc="none", ec=_colour(i), lw=0.8))
            frames.append(pd.DataFrame({"scenario": f"{layout}_{variant}", "series": names[i], "t": a["t"],
                                        "x": x[:, i, 0], "y": x[:, i, 1], "x_desired": xd[:, i, 0],
                                        "y_desired": xd[:, i, 1]}))
        _obstacles(ax, a["obstacles"], radius)
        found = _end_marks(r, f"{layout}_{variant}")
        draw_marks(ax, found, labels=False)
        marks += found
        note = (f"min clearance {m['min_clearance_m'] * 100:.1f} cm, max tracking error {m['max_tracking_error_m']:.2f} m"
                f"\nlast {m['settle_window_s']:g} s: {m['max_tracking_error_window_m']:.3f} m; "
                + ("every robot reaches its path's end" if m["all_reached_end"] else
                   f"{len(found)} robot(s) short of the end (X)"))
        draw_note(ax, note)
        ax.set_title(VARIANTS[variant][0], fontsize=9)
        ax.set_aspect("equal", adjustable="box")
        obs = np.asarray(a["obstacles"]).reshape(-1, 3)
        xs = [x[..., 0] - radius, x[..., 0] + radius, xd[..., 0], obs[:, 0] - obs[:, 2], obs[:, 0] + obs[:, 2]]
        ys = [x[..., 1] - radius, x[..., 1] + radius, xd[..., 1], obs[:, 1] - obs[:, 2], obs[:, 1] + obs[:, 2]]
        spans.append((*data_limits(*xs, margin=LIMIT_MARGIN), *data_limits(*ys, margin=LIMIT_MARGIN)))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    x0 = min(s[0] for s in spans)
    x1 = max(s[1] for s in spans)
    y0 = min(s[2] for s in spans)
    y1 = max(s[3] for s in spans)
    shown = len(VARIANTS_OF[layout])
    for ax in axes[:shown]:
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1 + 0.3 * (y1 - y0))      # room for the note
    for ax in axes[shown + 1:]:
        ax.axis("off")
    legend_ax = axes[shown]
    legend_ax.axis("off")
    handles = [Line2D([], [], color=_colour(i), lw=1.5, label=names[i]) for i in range(len(names))]
    handles += [Line2D([], [], color="k", ls="-", label="actual (plant)"),
                Line2D([], [], color="k", ls="--", lw=0.9, label="desired"),
                Line2D([], [], color="k", marker="o", mfc="none", ls="none", ms=9, label="final pose (safety radius)"),
                Patch(fc="0.6", ec="0.3", label="obstacle"),
                Line2D([], [], color="0.5", ls=":", label="obstacle + r")]
    handles += mark_legend_handles([mk.kind for mk in marks])
    legend_ax.legend(handles=handles, loc="center", fontsize=8)
    fig.suptitle(f"{LAYOUTS[layout]}: actual against desired trajectories", fontsize=11)
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


def _paths(layout: str):
    return lambda results: paths_figure(results, layout)


def signals_figure(results, layout: str) -> tuple[Figure, pd.DataFrame]:
    """Over time: (a) the tracking error of each robot (primary run), (b) the smallest robot-robot and
    (c) robot-obstacle clearance of every variant (between samples; 0 = the safety radius), (d, e) the inputs."""
    fig, axes = new_figure(nrows=5, figsize=(8.0, 12.5), sharex=True)
    primary = results[f"{layout}_{PRIMARY}"]
    a = primary.arrays
    t, names = a["t"], agent_names(a["states"].shape[1])
    frames, marks = [], []
    for i in range(len(names)):
        axes[0].plot(t, a["tracking_error"][:, i], color=_colour(i), label=names[i])
        frames.append(pd.DataFrame({"panel": "a", "series": f"{names[i]} tracking error", "t": t,
                                    "value": a["tracking_error"][:, i]}))
    axes[0].axhline(primary.metrics["tracking_tolerance_m"], color="k", lw=0.8, ls=":",
                    label=f"tolerance {primary.metrics['tracking_tolerance_m']:g} m")
    axes[0].set_ylabel("position error [m]")
    axes[0].set_title(f"(a) tracking error, {VARIANTS[PRIMARY][0]}", fontsize=9)
    axes[0].legend(fontsize=7, ncols=3)
    for panel, ax, key, what in (("b", axes[1], "robot_clearance", "robot-robot"),
                                 ("c", axes[2], "obstacle_clearance", "robot-obstacle")):
        lows = []
        for variant in VARIANTS_OF[layout]:
            label, ls = VARIANTS[variant]
            r = results[f"{layout}_{variant}"]
            c = r.arrays[key]
            if not np.isfinite(c).any():
                continue
            ax.plot(r.arrays["t"], c, ls=ls, color=VARIANT_COLOURS[variant], label=label)
            lows.append(np.nanmin(c))
            frames.append(pd.DataFrame({"panel": panel, "series": f"{label}: {what} clearance", "t": r.arrays["t"],
                                        "value": c}))
            found = [mk for mk in _clearance_marks(r, f"{layout}_{variant}") if mk.who == what]
            draw_marks(ax, found, labels=False)
            marks += found
        ax.axhline(0.0, color="k", lw=1.0, label="0: at the safety radius (diamond: below -2 mm)")
        top = max(0.05, min(0.6, float(np.nanmax([np.nanpercentile(results[f'{layout}_{v}'].arrays[key], 90)
                                                   for v in VARIANTS_OF[layout]
                                                   if np.isfinite(results[f'{layout}_{v}'].arrays[key]).any()]))))
        ax.set_ylim(min(CLEARANCE_FLOOR_M, min(lows) * 1.2 if lows else 0.0), top)
        ax.set_ylabel("clearance [m]")
        ax.set_title(f"({panel}) smallest {what} clearance (distance - radii), between samples", fontsize=9)
        ax.legend(fontsize=6.5, ncols=2, loc="upper right")
    for panel, ax, j, unit in (("d", axes[3], 0, "v [m/s]"), ("e", axes[4], 1, "omega [rad/s]")):
        u = a["inputs"]
        for i in range(len(names)):
            ax.step(t[:-1], u[:, i, j], where="post", color=_colour(i), lw=1.0, label=names[i])
            frames.append(pd.DataFrame({"panel": panel, "series": f"{names[i]} {unit.split()[0]}", "t": t[:-1],
                                        "value": u[:, i, j]}))
        lo, hi = (0.0, 0.2) if j == 0 else (-1.5, 1.5)
        bound = a["input_bounds"][j] if "input_bounds" in a else (lo, hi)
        for b in bound:
            ax.axhline(b, color="k", lw=0.8, ls=":")
        ax.set_ylabel(unit)
        ax.set_title(f"({panel}) applied {'linear' if j == 0 else 'angular'} velocity, {VARIANTS[PRIMARY][0]} "
                     "(dotted: bounds)", fontsize=9)
        ax.legend(fontsize=7, ncols=4)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(float(t[0]), float(t[-1]))
    fig.suptitle(f"{LAYOUTS[layout]}: tracking, clearances and inputs over time", fontsize=11)
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


def _signals(layout: str):
    return lambda results: signals_figure(results, layout)


RUN_COLUMNS = {  # metric -> column of the runs table
    "min_robot_clearance_m": "min robot-robot clearance [m]",
    "min_obstacle_clearance_m": "min robot-obstacle clearance [m]",
    "cbc_residual_imposed_min": "min CBC residual (imposed form)",
    "max_tracking_error_m": "max tracking error [m]",
    "max_tracking_error_window_m": "tracking error, last window [m]",
    "settle_time_s": "back within tolerance from [s]",
    "max_end_distance_m": "max distance from path end [m]",
    "solve_time_median_s": "median solve [s]",
    "solve_time_max_s": "max solve [s]",
    "failures": "solver failures",
}


def runs_table(results) -> pd.DataFrame:
    """Every run: what it imposes, its clearances, CBC residual, tracking and solver record."""
    rows = []
    for name, r in results.items():
        m = r.metrics
        row = {"scenario": name, "layout": m["layout"], "obstacles": m["n_obstacles"], "constraint": m["constraint"],
               "form": m["form"] if m["constraint"] == "cbc" else "", "beta": m["beta"] if m["constraint"] == "cbc"
               else np.nan, "a [m]": m["offset_a_m"]}
        for key, column in RUN_COLUMNS.items():
            row[column] = m.get(key, np.nan)
        rows.append(row)
    return pd.DataFrame(rows)


def a_sweep_table(results) -> pd.DataFrame:
    """How the outcome moves with the offset a of Eq. (3.94) (Lane Changing with obstacles, CBC beta = 0.1)."""
    table = runs_table({name: results[name] for name in A_SWEEP})
    extra = []
    for name in A_SWEEP:
        a = results[name].arrays
        extra.append({"max |omega| [rad/s]": float(np.abs(a["inputs"][..., 1]).max()),
                      "mean |omega| [rad/s]": float(np.abs(a["inputs"][..., 1]).mean())})
    return pd.concat([table, pd.DataFrame(extra)], axis=1).sort_values("a [m]").reset_index(drop=True)


def a_sweep_figure(results) -> tuple[Figure, pd.DataFrame]:
    """Clearance, tracking error and solve time against a (Lane Changing with obstacles, CBC beta = 0.1)."""
    table = a_sweep_table(results)
    fig, axes = new_figure(ncols=3, figsize=(12.0, 3.8))
    a = table["a [m]"].to_numpy()
    panels = ((axes[0], ("min robot-robot clearance [m]", "min robot-obstacle clearance [m]"), "clearance [m]"),
              (axes[1], ("max tracking error [m]", "tracking error, last window [m]"), "position error [m]"),
              (axes[2], ("median solve [s]", "max solve [s]"), "solve time [s]"))
    for ax, columns, ylabel in panels:
        for column, marker in zip(columns, ("o", "s")):
            ax.plot(a, table[column], marker=marker, label=column.split(" [")[0])
        ax.set_xlabel("offset a [m]")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
    axes[0].axhline(0.0, color="k", lw=0.8, label="0: at the safety radius")
    axes[0].legend(fontsize=7)
    axes[2].axhline(float(results[A_SWEEP[0]].metrics["ts_s"]), color="k", lw=0.8, ls=":", label="Ts")
    axes[2].legend(fontsize=7)
    fig.suptitle("Lane Changing with obstacles, CBC beta = 0.1: results against the offset a of Eq. (3.94)",
                 fontsize=10)
    return fig, with_marks(table, [])


def timing_table(results) -> pd.DataFrame:
    """Per-step solve time (wall, after the first solve) of every run: median, p95, max, and ratios to Ts."""
    rows = []
    for name, r in results.items():
        m = r.metrics
        ts = m["ts_s"]
        rows.append({"scenario": name, "m": m["n_robots"], "obstacles": m["n_obstacles"],
                     "constraint": m["constraint"] + (f" ({m['form']})" if m["constraint"] == "cbc" else ""),
                     "Ts [s]": ts, "Np": m["horizon"], "steps": m["steps"],
                     "median [ms]": 1e3 * m["solve_time_median_s"], "p95 [ms]": 1e3 * m["solve_time_p95_s"],
                     "max [ms]": 1e3 * m["solve_time_max_s"], "median / Ts": m["solve_time_median_s"] / ts,
                     "p95 / Ts": m["solve_time_p95_s"] / ts, "max / Ts": m["solve_time_max_s"] / ts,
                     "CPU median [ms]": 1e3 * m["cpu_time_median_s"], "failures": m["failures"],
                     "failure statuses": m["failure_statuses"]})
    return pd.DataFrame(rows)


def track_runs() -> tuple[str, ...]:
    """Every tracking run: the three layouts' variants, then the a sweep's other runs."""
    runs = tuple(f"{layout}_{variant}" for layout in LAYOUTS for variant in VARIANTS_OF[layout])
    return runs + tuple(n for n in A_SWEEP if n not in runs)


def nmpc_cbf_timing_table() -> pd.DataFrame:
    """``tables/nmpc_cbf_timing.csv``: the solve times of every saved tracking run (results/nmpc_cbf)."""
    from mamp.repro import paths
    from mamp.repro.results import load_result

    return timing_table({name: load_result(paths.scenario_dir("nmpc_cbf", name), trajectory=False)
                         for name in track_runs()})
