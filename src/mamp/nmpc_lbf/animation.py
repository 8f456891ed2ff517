"""Animation of a Sec. 3.5 run (GIF): robots, obstacles, each robot's LiDAR rays and its learned zero level set.

``python -m mamp.nmpc_lbf.animation <scenario> <out.gif> [--results DIR]`` draws one frame per saved
snapshot of the networks (every ``snapshot_every`` steps) from ``results/nmpc_lbf/<scenario>``.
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
from mamp.repro import paths
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import PALETTE, agent_names, data_limits, new_figure

GRID = 70          # points per axis for each robot's zero level set (chosen)
FPS = 8            # frames per second of the GIF (chosen)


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
    for i in range(n):
        ax.plot(*goals[i, :2], marker="*", ms=11, color=PALETTE[i], mec="k", mew=0.5, ls="none")
    dynamic = []

    def draw(frame: int):
        for artist in dynamic:
            artist.remove()
        dynamic.clear()
        k = int(steps[frame])
        t = float(a["t"][k])
        for (x, y), r in zip(obstacle_centres_at(obstacles, t), obstacles[:, 2]):
            dynamic.append(ax.add_patch(Circle((x, y), r, fc="0.6", ec="0.3", lw=0.8)))
        for i in range(n):
            c = PALETTE[i]
            p = states[k, i]
            dynamic.append(ax.plot(states[:k + 1, i, 0], states[:k + 1, i, 1], color=c, lw=1.2)[0])
            dynamic.append(ax.add_patch(Circle(p[:2], 0.105, fc="none", ec=c, lw=1.2)))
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
        ax.set_title(f"{title}  t = {t:.2f} s", fontsize=9)
        return dynamic

    anim = FuncAnimation(fig, draw, frames=len(steps), blit=False)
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
