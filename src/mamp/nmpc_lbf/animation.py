"""Animation of a Sec. 3.5 run (GIF): robots, obstacles, each robot's LiDAR rays and its learned zero level set.

``python -m mamp.nmpc_lbf.animation <scenario> <out.gif> [--results DIR]`` draws one frame per saved
snapshot of the networks (every ``snapshot_every`` steps) from ``results/nmpc_lbf/<scenario>``. What the run
did is drawn (issue 29): a disc in contact with a robot or an obstacle is filled red and labelled, a robot
short of its goal that moved less than STALL_MOVE_M over STALL_WINDOW_S is labelled "stalled", and the title,
a held last frame and the report's link text give the outcome (robots at their goals, the closest approach).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from mamp.nmpc.learned import mlp_numpy
from mamp.nmpc_lbf.figures import layout_of, obstacle_centres_at
from mamp.repro import outcomes, paths
from mamp.repro.outcomes import contact_words
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import PALETTE, agent_names, data_limits, new_figure

GRID = 70          # points per axis for each robot's zero level set (chosen)
FPS = 8            # frames per second of the GIF (chosen)
END_HOLD_FRAMES = 16   # the last frame, with the outcome, shown 2 s
STALL_WINDOW_S = 2.0   # chosen: "stalled" = short of its goal and moved less than 2 cm in the last 2 s
STALL_MOVE_M = 0.02
RADIUS_M = 0.105       # the robot disc when the run's provenance does not give it (the config's robot_radius_m)


def outcome(metrics: dict, n_robots: int) -> str:
    """The run's outcome in words: robots at their goals (the stop test), the closest approach, contact."""
    reached = int(metrics.get("robots_reached", 0))
    return (f"{reached}/{n_robots} at their goals (within {float(metrics['goal_tolerance_m']):g} m), "
            f"{contact_words(float(metrics['min_clearance_m']))}")


def robot_radius(result: SimulationResult) -> float:
    params = result.provenance.get("params", {}) if result.provenance else {}
    return float(params.get("robot_radius_m", RADIUS_M))


def stalled_at(states: np.ndarray, active: np.ndarray, t: np.ndarray, k: int) -> np.ndarray:
    """Per robot at step k: still active (short of its goal) and moved less than STALL_MOVE_M in STALL_WINDOW_S."""
    j = int(np.searchsorted(t, t[k] - STALL_WINDOW_S))
    if t[k] - t[j] < STALL_WINDOW_S - 1e-9:
        return np.zeros(states.shape[1], dtype=bool)
    moved = np.linalg.norm(states[k, :, :2] - states[j, :, :2], axis=1)
    still = outcomes.stalled(moved, np.full(len(moved), STALL_MOVE_M), 1.0)
    return still & active[min(k, len(active) - 1)]


def frame_steps(result: SimulationResult) -> np.ndarray:
    """The steps drawn: every saved snapshot of the networks that lies inside the run."""
    steps = np.asarray(result.arrays["snapshot_steps"], dtype=int)
    return steps[steps < result.arrays["active"].shape[0]]


def animate(result: SimulationResult, out: Path, title: str = "") -> int:
    """Write the GIF; returns the number of frames."""
    a, m = result.arrays, result.metrics
    layout = layout_of(result)
    states, goals, obstacles, angles = a["states"], a["goals"], a["obstacles"], a["angles"]
    n = states.shape[1]
    names = agent_names(n)
    d_max = float(m["lidar_range_m"])
    steps = frame_steps(result)
    fig, ax = new_figure(figsize=(5.6, 5.6))
    x0, x1 = data_limits(states[..., 0].ravel(), goals[:, 0], obstacles[:, 0], margin=0.25)
    y0, y1 = data_limits(states[..., 1].ravel(), goals[:, 1], obstacles[:, 1], margin=0.25)
    span = max(x1 - x0, y1 - y0) / 2
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    ax.set_xlim(cx - span, cx + span)
    ax.set_ylim(cy - span, cy + span)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    handles = [Line2D([], [], color=PALETTE[i], label=names[i]) for i in range(n)] + [
        Line2D([], [], color="k", lw=0.9, label="learned zero level (h_hat = 0)"),
        Line2D([], [], color="0.5", lw=0.5, label="LiDAR rays"),
        Line2D([], [], marker="*", color="0.5", mec="k", ls="none", label="goal")]
    ax.legend(handles=handles, fontsize=6.5, loc="upper left", ncol=2)
    radius = robot_radius(result)
    summary = outcome(m, n)
    banner = ax.text(0.5, 0.5, "", transform=ax.transAxes, ha="center", va="center", fontsize=8,
                     bbox={"fc": "white", "ec": "0.3", "alpha": 0.9})
    for i in range(n):
        ax.plot(*goals[i, :2], marker="*", ms=11, color=PALETTE[i], mec="k", mew=0.5, ls="none")
    dynamic = []

    def draw(frame: int):
        for artist in dynamic:
            artist.remove()
        dynamic.clear()
        k = int(steps[frame])
        t = float(a["t"][k])
        centres = obstacle_centres_at(obstacles, t)
        for (x, y), r in zip(centres, obstacles[:, 2]):
            dynamic.append(ax.add_patch(Circle((x, y), r, fc="0.6", ec="0.3", lw=0.8)))
        hit = outcomes.in_contact(states[k, :, :2], radius, centres, obstacles[:, 2])
        slow = stalled_at(states, a["active"], a["t"], k)
        for i in range(n):
            c = PALETTE[i]
            p = states[k, i]
            dynamic.append(ax.plot(states[:k + 1, i, 0], states[:k + 1, i, 1], color=c, lw=1.2)[0])
            dynamic.append(ax.add_patch(Circle(p[:2], radius, fc="#b2182b" if hit[i] else "none", ec=c, lw=1.2)))
            flag = " ".join(w for w, on in (("contact", hit[i]), ("stalled", slow[i])) if on)
            if flag:
                dynamic.append(ax.text(p[0], p[1] + radius, flag, color="#b2182b", fontsize=6.5, ha="center",
                                       va="bottom"))
            if not a["active"][k, i]:
                continue
            world = p[2] + angles
            ends = p[:2] + a["ranges"][k, i][:, None] * np.column_stack([np.cos(world), np.sin(world)])
            for e in ends[::2]:
                dynamic.append(ax.plot([p[0], e[0]], [p[1], e[1]], color=c, lw=0.3, alpha=0.3)[0])
            g = np.linspace(-d_max, d_max, GRID)
            gx, gy = np.meshgrid(g + p[0], g + p[1])
            h, _ = mlp_numpy(layout, a["snapshots"][frame, i], np.column_stack([gx.ravel(), gy.ravel()]))
            h = np.where(np.hypot(gx - p[0], gy - p[1]).ravel() <= d_max, h, np.nan).reshape(gx.shape)
            if np.nanmin(h) < 0 < np.nanmax(h):
                cs = ax.contour(gx, gy, h, levels=[0.0], colors=[c], linewidths=0.9)
                dynamic.append(cs)
        ax.set_title(f"{title}  t = {t:.2f} s\nresult: {summary}", fontsize=8)
        banner.set_text(f"end: {summary}" if frame == len(steps) - 1 else "")
        return dynamic

    frames = np.concatenate([np.arange(len(steps)), np.full(END_HOLD_FRAMES, len(steps) - 1)])
    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    out.parent.mkdir(parents=True, exist_ok=True)
    anim.save(out, writer=PillowWriter(fps=FPS), dpi=80)
    return len(steps)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("out", type=Path)
    parser.add_argument("--results", type=Path, default=None, help="results root (default results/)")
    args = parser.parse_args(argv)
    folder = (args.results / "nmpc_lbf" / args.scenario) if args.results else paths.scenario_dir("nmpc_lbf",
                                                                                                   args.scenario)
    frames = animate(load_result(folder, trajectory=False), args.out, f"NMPC-LBF {args.scenario}")
    print(f"wrote {args.out} ({frames} frames)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
