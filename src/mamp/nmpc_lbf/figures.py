"""Figures and the speed table of Sec. 3.5 from saved results (no solver or training runs here)."""

from __future__ import annotations

import textwrap

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import Circle
from matplotlib.ticker import MaxNLocator

from mamp.nmpc.learned import MlpLayout, label_field, label_nearest_return, mlp_numpy, sample_distances
from mamp.repro import paths
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import (
    MARK_STYLE,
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
    set_data_limits,
    with_marks,
)

LIMIT_MARGIN = 0.05              # axis limits: the data's span plus 5 % on each side (chosen)
FIELD_GRID = 121                 # points per axis of the 2D barrier fields (chosen)
FIELD_FRACTIONS = (0.0, 0.35, 0.7)   # the field figure's snapshots, as fractions of the run (chosen)
OBSTACLE_COLOUR = "0.6"


def _colour(i: int) -> str:
    return robot_colour(i)       # robot i: the one robot palette of mamp.repro.style (same colours as before)


def layout_of(result: SimulationResult) -> MlpLayout:
    """The network's layout from the saved 'hidden' metric (e.g. '2-32-32-16-16-8-1')."""
    widths = [int(w) for w in str(result.metrics["hidden"]).split("-")]
    return MlpLayout(tuple(widths[1:-1]))


def obstacle_centres_at(obstacles: np.ndarray, t: float) -> np.ndarray:
    return obstacles[:, :2] + t * obstacles[:, 3:5]


def distance_to_goal(states: np.ndarray, goals: np.ndarray) -> np.ndarray:
    return np.linalg.norm(states[:, :, :2] - goals[None, :, :2], axis=2)


def collision_marks(result: SimulationResult, prefix: str = "", panel: str = "") -> list[Mark]:
    """A violation mark at the sample of the smallest clearance when it is negative (a collision)."""
    a, m = result.arrays, result.metrics
    states, obstacles = a[f"{prefix}states"], a["obstacles"]
    obs = a[f"{prefix}clearance_obstacle"]
    rr = a[f"{prefix}clearance_robot"]
    clear = np.minimum(obs, rr)
    if not clear.size or clear.min() >= 0:
        return []
    k = int(np.argmin(clear))
    t = float(a[f"{prefix}t"][k])
    centre = states[k, :, :2].mean(axis=0) if obs[k] > rr[k] else states[k, 0, :2]
    if obs[k] <= rr[k]:
        c = obstacle_centres_at(obstacles, t)
        d = np.linalg.norm(states[k, :, None, :2] - c[None], axis=-1) - obstacles[None, :, 2]
        i, j = np.unravel_index(int(np.argmin(d)), d.shape)
        centre = (states[k, i, :2] + c[j]) / 2
    who = "baseline" if prefix else "NMPC-LBF"
    return [Mark(VIOLATION, f"{who}: collision, clearance {clear[k]:.3f} m at {t:.2f} s", float(centre[0]),
                 float(centre[1]), t, float(clear[k]), "m", who, panel)]


def _draw_obstacles(ax, obstacles: np.ndarray, t: float, alpha: float = 1.0) -> None:
    for (x, y), r in zip(obstacle_centres_at(obstacles, t), obstacles[:, 2]):
        ax.add_patch(Circle((x, y), r, fc=OBSTACLE_COLOUR, ec="0.3", lw=0.8, alpha=alpha, zorder=2))


def _overhead(result: SimulationResult, title: str):
    """Initial configuration (robots, headings, first LiDAR scan, obstacles, goals) and the paths of both runs."""
    a, m = result.arrays, result.metrics
    states, goals, obstacles = a["states"], a["goals"], a["obstacles"]
    n = states.shape[1]
    names = agent_names(n)
    fig, ax = new_figure(figsize=(6.4, 5.6))
    rows = []
    _draw_obstacles(ax, obstacles, 0.0)
    moving = np.any(obstacles[:, 3:5] != 0, axis=1)
    t_end = float(a["t"][-1])
    for j in np.flatnonzero(moving):
        start, end = obstacles[j, :2], obstacles[j, :2] + t_end * obstacles[j, 3:5]
        ax.annotate("", end, start, arrowprops={"arrowstyle": "->", "color": "0.4", "lw": 1.0})
        rows.append({"series": f"obstacle {j + 1} path", "x": float(start[0]), "y": float(start[1])})
        rows.append({"series": f"obstacle {j + 1} path", "x": float(end[0]), "y": float(end[1])})
    angles = a["angles"]
    for i in range(n):
        c = _colour(i)
        p0 = states[0, i]
        ranges = a["ranges"][0, i]
        world = p0[2] + angles
        ends = p0[:2] + ranges[:, None] * np.column_stack([np.cos(world), np.sin(world)])
        for e, hit in zip(ends, ranges < float(m.get("lidar_range_m", np.inf))):
            ax.plot([p0[0], e[0]], [p0[1], e[1]], color=c, lw=0.7 if hit else 0.3, alpha=0.7 if hit else 0.15,
                    zorder=1)
        ax.plot(states[:, i, 0], states[:, i, 1], color=c, lw=1.5, label=f"{names[i]} NMPC-LBF", zorder=4)
        if "true_states" in a:
            ax.plot(a["true_states"][:, i, 0], a["true_states"][:, i, 1], color=c, lw=1.1, ls="--",
                    label=f"{names[i]} true-barrier baseline", zorder=3)
        ax.add_patch(Circle(p0[:2], 0.105, fc="none", ec=c, lw=1.2, zorder=5))
        ax.annotate("", p0[:2] + 0.18 * np.array([np.cos(p0[2]), np.sin(p0[2])]), p0[:2],
                    arrowprops={"arrowstyle": "->", "color": c, "lw": 1.4}, zorder=6)
        ax.plot(*goals[i, :2], marker="*", ms=12, color=c, mec="k", mew=0.6, ls="none", zorder=6)
        rows += [{"series": f"{names[i]} NMPC-LBF", "x": float(x), "y": float(y)} for x, y in states[:, i, :2]]
        if "true_states" in a:
            rows += [{"series": f"{names[i]} baseline", "x": float(x), "y": float(y)} for x, y in a["true_states"][:, i, :2]]
        rows.append({"series": f"{names[i]} goal", "x": float(goals[i, 0]), "y": float(goals[i, 1])})
        rows += [{"series": f"{names[i]} scan at t = 0", "x": float(x), "y": float(y)} for x, y in ends]
    marks = goal_misses(states[-1, :, :2], goals[:, :2], m["goal_tolerance_m"], t_end, names) + collision_marks(result)
    if "true_states" in a:
        marks += collision_marks(result, "true_")
    draw_marks(ax, marks, labels=False)   # the marks' texts go in the title: a label on the plane covers paths
    xs = [states[..., 0].ravel(), goals[:, 0], obstacles[:, 0] - obstacles[:, 2], obstacles[:, 0] + obstacles[:, 2]]
    ys = [states[..., 1].ravel(), goals[:, 1], obstacles[:, 1] - obstacles[:, 2], obstacles[:, 1] + obstacles[:, 2]]
    if "true_states" in a:
        xs.append(a["true_states"][..., 0].ravel())
        ys.append(a["true_states"][..., 1].ravel())
    x0, x1 = data_limits(*xs, margin=0.12)
    y0, y1 = data_limits(*ys, margin=0.12)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=5))
    found = [mk.label for mk in marks if mk.kind in MARK_STYLE]
    ax.set_title("\n".join([title] + textwrap.wrap("; ".join(found), 70)), fontsize=9 if not found else 8)
    if not marks:
        draw_note(ax, f"every robot within {m['goal_tolerance_m']:g} m of its goal; min clearance "
                      f"{m['min_clearance_m']:.3f} m (NMPC-LBF)", (0.02, 0.02 + 0.0))
    handles = ax.get_legend_handles_labels()[0] + [
        Line2D([], [], marker="*", ms=10, color="0.5", mec="k", ls="none", label="goal"),
        Line2D([], [], color="0.5", lw=0.7, label="LiDAR rays at t = 0 with a return (faint: none)"),
        Circle((0, 0), 1, fc=OBSTACLE_COLOUR, ec="0.3", label="obstacle at t = 0 (unknown to the robots)"),
    ] + mark_legend_handles({mk.kind for mk in marks})
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=7)
    return fig, with_marks(pd.DataFrame(rows), marks)


def overhead(scenario: str, title: str):
    def draw(results):
        return _overhead(results[scenario], title)
    return draw


def fig_3_53(results):
    """Scenario 1: distance to the goal and the optimal inputs over time (NMPC-LBF and the baseline)."""
    r = results["sc1"]
    a, m = r.arrays, r.metrics
    fig, axes = new_figure(1, 3, figsize=(6.4, 6.4), sharex=True)
    t, d = a["t"], distance_to_goal(a["states"], a["goals"])[:, 0]
    rows = [{"series": "distance NMPC-LBF", "t_s": float(x), "value": float(y)} for x, y in zip(t, d)]
    axes[0].plot(t, d, color=_colour(0), label="NMPC-LBF")
    ts, tinp = [t], [a["t"][:-1]]
    if "true_states" in a:
        tb, db = a["true_t"], distance_to_goal(a["true_states"], a["goals"])[:, 0]
        axes[0].plot(tb, db, color=_colour(1), ls="--", label="true-barrier baseline")
        rows += [{"series": "distance baseline", "t_s": float(x), "value": float(y)} for x, y in zip(tb, db)]
        ts.append(tb)
    axes[0].axhline(m["goal_tolerance_m"], color="k", lw=0.8, ls=":", label=f"e_ref = {m['goal_tolerance_m']:g} m")
    axes[0].set_ylabel("distance to goal [m]")
    for panel, (col, label, unit) in enumerate(((0, "v", "m/s"), (1, "ω", "rad/s")), start=1):
        u = a["inputs"][:, 0, col]
        axes[panel].step(a["t"][:-1], u, where="post", color=_colour(0), label="NMPC-LBF")
        rows += [{"series": f"{label} NMPC-LBF", "t_s": float(x), "value": float(y)} for x, y in zip(a["t"][:-1], u)]
        if "true_inputs" in a:
            ub = a["true_inputs"][:, 0, col]
            axes[panel].step(a["true_t"][:-1], ub, where="post", color=_colour(1), ls="--", label="baseline")
            rows += [{"series": f"{label} baseline", "t_s": float(x), "value": float(y)}
                     for x, y in zip(a["true_t"][:-1], ub)]
            tinp.append(a["true_t"][:-1])
        axes[panel].set_ylabel(f"{label} [{unit}]")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper right")
    axes[2].set_xlabel("t [s]")
    axes[0].set_xlim(*data_limits(*ts, margin=0.02))
    axes[0].set_title("Scenario 1: distance to the goal and optimal inputs", fontsize=9)
    return fig, pd.DataFrame(rows)


SAME_CURVE_M = 1e-3   # two curves closer than 1 mm everywhere are one curve on the page (chosen: below a line width)


def coincident_groups(curves: np.ndarray, tolerance: float) -> list[tuple[int, tuple[int, ...]]]:
    """Columns of ``curves`` (T, n) grouped where they agree within ``tolerance`` everywhere: (first, members)."""
    groups: list[tuple[int, tuple[int, ...]]] = []
    taken: set[int] = set()
    for i in range(curves.shape[1]):
        if i in taken:
            continue
        same = tuple(j for j in range(i, curves.shape[1])
                     if j not in taken and np.nanmax(np.abs(curves[:, j] - curves[:, i])) < tolerance)
        taken.update(same)
        groups.append((i, same))
    return groups


def fig_3_54(results):
    """Scenario 2: the four robots' distances to their goals (NMPC-LBF solid, baseline dashed)."""
    r = results["sc2"]
    a, m = r.arrays, r.metrics
    fig, ax = new_figure(figsize=(6.4, 4.0))
    d = distance_to_goal(a["states"], a["goals"])
    names = agent_names(d.shape[1])
    rows, ts = [], [a["t"]]
    for i in range(d.shape[1]):
        ax.plot(a["t"], d[:, i], color=_colour(i), label=f"{names[i]} NMPC-LBF")
        rows += [{"series": f"{names[i]} NMPC-LBF", "t_s": float(x), "distance_m": float(y)} for x, y in zip(a["t"], d[:, i])]
    if "true_states" in a:
        base = distance_to_goal(a["true_states"], a["goals"])
        for i, same in coincident_groups(base, SAME_CURVE_M):
            # a baseline curve that another robot's covers (a symmetric layout) is drawn once, labelled for both
            who = ", ".join(names[j] for j in same)
            ax.plot(a["true_t"], base[:, i], color=_colour(i), ls="--", lw=1.0,
                    label=f"{who} baseline" + (" (the same curve)" if len(same) > 1 else ""))
            for j in same:
                rows += [{"series": f"{names[j]} baseline", "t_s": float(x), "distance_m": float(y)}
                         for x, y in zip(a["true_t"], base[:, j])]
        ts.append(a["true_t"])
    ax.axhline(m["goal_tolerance_m"], color="k", lw=0.8, ls=":", label=f"e_ref = {m['goal_tolerance_m']:g} m")
    ax.set_xlim(*data_limits(*ts, margin=0.02))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("distance to goal [m]")
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    return fig, pd.DataFrame(rows)


def _ray_step(a) -> tuple[int, int]:
    """The first snapshot step and the ray that sees the nearest return there (Fig. 3.49's ray)."""
    k = int(a["snapshot_steps"][0])
    ranges = a["ranges"][k, 0]
    return k, int(np.argmin(ranges))


def fig_3_49(results):
    """The learned barrier against the ground truth along one ray (a), and the samples of that step (b)."""
    r = results["sc1"]
    a, m = r.arrays, r.metrics
    layout = layout_of(r)
    k, ray = _ray_step(a)
    pose = a["states"][k, 0]
    weights = a["snapshots"][0, 0]
    d_max, delta = float(m.get("lidar_range_m", 1.5)), float(m["delta_m"])
    world = pose[2] + a["angles"][ray]
    direction = np.array([np.cos(world), np.sin(world)])
    s = np.linspace(d_max / 300, d_max, 300)     # Eq. 3.101's field is not defined at the sensor itself
    points = pose[:2] + s[:, None] * direction
    obstacles = a["obstacles"]
    centres, radii = obstacle_centres_at(obstacles, float(a["t"][k])), obstacles[:, 2]
    truth = label_field(points, pose, centres, radii, d_max, delta, str(m["label"]))
    learned, _ = mlp_numpy(layout, weights, points)
    samples = sample_distances(d_max, int(m.get("n_samples", 50)))
    d_lidar = float(a["ranges"][k, 0, ray])
    fig, axes = new_figure(2, 1, figsize=(6.4, 3.4))
    ax = axes[0]
    ax.plot(s, truth, color="k", label="ground truth h (Eq. 3.101)")
    ax.plot(s, learned, color=_colour(0), label="learned h_hat")
    sample_h = label_field(pose[:2] + samples[:, None] * direction, pose, centres, radii, d_max, delta, str(m["label"]))
    ax.plot(samples, sample_h, "o", ms=2.5, color="0.4", label="training samples (Eq. 3.100)")
    ax.axvline(d_lidar, color=_colour(1), lw=0.9, ls="--", label=f"d_lidar = {d_lidar:.2f} m")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("distance along the ray [m]")
    ax.set_ylabel("barrier [m]")
    ax.legend(fontsize=6, loc="upper center")
    ax.set_title(f"(a) ray {ray + 1}, t = {a['t'][k]:.2f} s", fontsize=9)
    ax = axes[1]
    angles = pose[2] + a["angles"]
    ranges = a["ranges"][k, 0]
    pts = pose[:2] + samples[None, :, None] * np.stack([np.cos(angles), np.sin(angles)], -1)[:, None, :]
    if m["label"] == "eq_3_101":
        label = np.abs(samples[None, :] - ranges[:, None]) - delta
    elif m["label"] == "nearest_return":
        hit = ranges < d_max
        returns = pose[:2] + ranges[hit, None] * np.stack([np.cos(angles[hit]), np.sin(angles[hit])], -1)
        label = label_nearest_return(pts, returns, d_max, delta)
    else:
        label = ranges[:, None] - delta - samples[None, :]
    unsafe = label < 0
    ax.plot(pts[~unsafe][:, 0], pts[~unsafe][:, 1], ".", ms=1.2, color=_colour(2), label="safe samples (h >= 0)")
    ax.plot(pts[unsafe][:, 0], pts[unsafe][:, 1], ".", ms=1.6, color=_colour(1), label="unsafe samples (h < 0)")
    _draw_obstacles(ax, obstacles, float(a["t"][k]), alpha=0.6)
    ax.plot([pose[0], pose[0] + d_max * direction[0]], [pose[1], pose[1] + d_max * direction[1]], color="k", lw=1.0,
            label="the ray of (a)")
    ax.plot(*pose[:2], "o", color="k", ms=4, label="robot")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("(b) samples of the same step", fontsize=9)
    fig.legend(handles=axes[1].get_legend_handles_labels()[0], loc="outside lower right", ncol=2, fontsize=6.5)
    rows = ([{"series": "truth", "s_m": float(x), "h": float(y)} for x, y in zip(s, truth)]
            + [{"series": "learned", "s_m": float(x), "h": float(y)} for x, y in zip(s, learned)]
            + [{"series": "samples", "s_m": float(x), "h": float(y)} for x, y in zip(samples, sample_h)])
    return fig, pd.DataFrame(rows)


def _field_steps(a) -> list[int]:
    snaps = a["snapshot_steps"]
    return [int(np.clip(round(f * (len(snaps) - 1)), 0, len(snaps) - 1)) for f in FIELD_FRACTIONS]


def fig_3_lbf_field(results):
    """The learned barrier and the ground truth as 2D fields around the robot at three steps of scenario 1."""
    r = results["sc1"]
    a, m = r.arrays, r.metrics
    layout = layout_of(r)
    d_max, delta = float(m.get("lidar_range_m", 1.5)), float(m["delta_m"])
    obstacles = a["obstacles"]
    fig, axes = new_figure(3, 2, figsize=(6.4, 4.6))
    rows = []
    grid = np.linspace(-d_max, d_max, FIELD_GRID)
    gx, gy = np.meshgrid(grid, grid)
    levels = np.linspace(-0.6, 1.4, 21)
    for col, index in enumerate(_field_steps(a)):
        k = int(a["snapshot_steps"][index])
        pose = a["states"][k, 0]
        t = float(a["t"][k])
        pts = pose[:2] + np.column_stack([gx.ravel(), gy.ravel()])
        inside = np.hypot(gx.ravel(), gy.ravel()) <= d_max
        truth = label_field(pts, pose, obstacle_centres_at(obstacles, t), obstacles[:, 2], d_max, delta,
                            str(m["label"]))
        learned, _ = mlp_numpy(layout, a["snapshots"][index, 0], pts)
        for row, (values, name) in enumerate(((truth, "ground truth h"), (learned, "learned h_hat"))):
            ax = axes[row, col]
            field = np.where(inside, values, np.nan).reshape(gx.shape)
            cs = ax.contourf(pts[:, 0].reshape(gx.shape), pts[:, 1].reshape(gx.shape), field, levels=levels,
                             cmap="RdYlGn", extend="both")
            ax.contour(pts[:, 0].reshape(gx.shape), pts[:, 1].reshape(gx.shape), field, levels=[0.0], colors="k",
                       linewidths=0.8)
            for (x, y), rr in zip(obstacle_centres_at(obstacles, t), obstacles[:, 2]):
                ax.add_patch(Circle((x, y), rr, fc="none", ec="0.2", lw=0.8, ls="--"))
            ax.plot(*pose[:2], "o", color="k", ms=3)
            ax.set_xlim(pose[0] - d_max, pose[0] + d_max)
            ax.set_ylim(pose[1] - d_max, pose[1] + d_max)
            ax.set_aspect("equal")
            ax.set_title(f"{name}, t = {t:.1f} s", fontsize=7.5)
            ax.tick_params(labelsize=6)
            if row == 1:
                ax.set_xlabel("x [m]", fontsize=7)
            if col == 0:
                ax.set_ylabel("y [m]", fontsize=7)
            keep = inside & (np.arange(len(pts)) % 7 == 0)
            rows += [{"t_s": t, "series": name, "x": float(x), "y": float(y), "h": float(v)}
                     for (x, y), v in zip(pts[keep], values[keep])]
    bar = fig.colorbar(cs, ax=axes, shrink=0.8)
    bar.set_label("barrier [m]; black: zero level, dashed: true obstacles", fontsize=7)
    return fig, pd.DataFrame(rows)


def fig_3_lbf_dynamic(results):
    """Scenarios 3 and 4: clearance to the moving obstacle over time (NMPC-LBF and the baseline)."""
    fig, axes = new_figure(2, 1, figsize=(6.4, 4.4))
    rows, marks = [], []
    for ax, (name, title) in zip(axes, (("sc3", "(a) scenario 3: slow obstacle crossing"),
                                        ("sc4", "(b) scenario 4: fast obstacle from behind"))):
        r = results[name]
        a = r.arrays
        t = a["t"][:-1]
        ax.plot(t, a["clearance_obstacle"], color=_colour(0), label="NMPC-LBF")
        rows += [{"scenario": name, "series": "NMPC-LBF", "t_s": float(x), "clearance_m": float(y)}
                 for x, y in zip(t, a["clearance_obstacle"])]
        ys = [a["clearance_obstacle"]]
        if "true_states" in a:
            tb = a["true_t"][:-1]
            ax.plot(tb, a["true_clearance_obstacle"], color=_colour(1), ls="--", label="true-barrier baseline")
            rows += [{"scenario": name, "series": "baseline", "t_s": float(x), "clearance_m": float(y)}
                     for x, y in zip(tb, a["true_clearance_obstacle"])]
            ys.append(a["true_clearance_obstacle"])
        ax.axhline(0, color="k", lw=0.8, label="contact")
        ax.axhline(r.metrics["delta_m"] - 0.105, color="k", lw=0.6, ls=":", label="delta - robot radius")
        for prefix in ("", "true_"):
            if f"{prefix}clearance_obstacle" in a:
                c = a[f"{prefix}clearance_obstacle"]
                if c.size and c.min() < 0:
                    k = int(np.argmin(c))
                    tt = a[f"{prefix}t"][k]
                    who = "baseline" if prefix else "NMPC-LBF"
                    mk = Mark(VIOLATION, f"{who} collides at {tt:.1f} s", float(tt), float(c[k]), float(tt),
                              float(c[k]), "m", who, name)
                    marks.append(mk)
                    draw_marks(ax, [mk])
        set_data_limits(ax, [t], ys + [np.zeros(1)], margin=LIMIT_MARGIN)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("clearance [m]")
        ax.set_title(title, fontsize=8.5)
        drawn = [mk for mk in marks if mk.panel == name]
        handles = ax.get_legend_handles_labels()[0] + [
            Line2D([], [], label="collision, worst clearance:\n" + "\n".join(
                f"{mk.who} {mk.value:.3f} m at {mk.t_s:.1f} s" for mk in drawn),
                   **{k: v for k, v in MARK_STYLE[VIOLATION].items()})] if drawn else ax.get_legend_handles_labels()[0]
        ax.legend(handles=handles, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    return fig, with_marks(pd.DataFrame(rows), marks)


def fig_3_lbf_error(results):
    """Held-out approximation error per step (sigma_h, RMS) and the right side of Eq. (3.107) against beta."""
    fig, axes = new_figure(1, 2, figsize=(6.4, 4.6), sharex=False)
    rows = []
    for name, ls in (("sc1", "-"), ("sc2", "--"), ("sc1_script_label", ":")):
        if name not in results:
            continue
        a, m = results[name].arrays, results[name].metrics
        act = a["active"]
        for i in range(act.shape[1]):
            idx = np.flatnonzero(act[:, i])
            t = a["t"][idx]
            lab = f"{name} R#{i + 1}" if act.shape[1] > 1 else name
            axes[0].plot(t, a["sigma_h"][idx, i], color=_colour(i), ls=ls, lw=0.9, label=f"{lab} sigma_h")
            axes[0].plot(t, a["rmse_h"][idx, i], color=_colour(i), ls=ls, lw=0.6, alpha=0.6)
            axes[1].plot(t, a["ratio_107"][idx, i], color=_colour(i), ls=ls, lw=0.9, label=lab)
            rows += [{"scenario": name, "robot": i + 1, "t_s": float(x), "sigma_h": float(sh), "rmse_h": float(rm),
                      "ratio_107_median": float(q)}
                     for x, sh, rm, q in zip(t, a["sigma_h"][idx, i], a["rmse_h"][idx, i], a["ratio_107"][idx, i])]
        beta = m["beta"]
    axes[0].axhline(results["sc1"].metrics["delta_m"], color="k", lw=0.7, ls=":", label="delta")
    axes[0].set_ylabel("held-out error [m]\n(sigma_h thick, RMS thin)")
    axes[0].legend(fontsize=6, ncol=3, loc="upper right")
    axes[1].axhline(beta, color="k", lw=0.8, ls=":", label=f"beta = {beta:g}")
    axes[1].set_yscale("log")
    axes[1].set_ylabel("||e_grad|| ||f|| / sigma_h\n(median over the plan)")
    axes[1].set_xlabel("t [s]")
    axes[1].legend(fontsize=6, ncol=3, loc="lower right")
    return fig, pd.DataFrame(rows)


def speed_table(results) -> pd.DataFrame:
    """Per robot and scenario: median and p95 of LiDAR + sampling, training, NLP solve and the step, against Ts."""
    frames = []
    for name, r in results.items():
        a = r.arrays
        cols = [str(c) for c in a["timing_columns"]]
        frame = pd.DataFrame({c: a[f"timing_{c}"] for c in cols})
        frame.insert(0, "scenario", name)
        frame.insert(2, "network", r.metrics["hidden"])
        frame.insert(3, "Np", r.metrics["horizon"])
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


SPEED_SCENARIOS = ("sc1", "sc2", "sc3", "sc4", "sc1_script_label")


def lbf_timing_table() -> pd.DataFrame:
    """``tables/lbf_timing.csv``: the speed table from the saved runs (results/nmpc_lbf/<scenario>)."""
    return speed_table({name: load_result(paths.scenario_dir("nmpc_lbf", name), trajectory=False)
                        for name in SPEED_SCENARIOS})
