"""Animations of the Sec. 3.4 runs (the dissertation's videos): ``figures/anim_nmpc_cbf_<layout>.gif``.

``python -m mamp.nmpc_cbf.animation <layout> [--results ROOT]`` draws the run ``<layout>_obs_cbc01``
(CBC beta = 0.1, with obstacles) from its saved results: the robots' safety circles with their
heading, their trails, their desired positions (hollow dots) and the obstacles, one frame every
``FRAME_STEP_S`` of simulated time, written with matplotlib's PillowWriter.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from mamp.nmpc_cbf.figures import LAYOUTS, LIMIT_MARGIN, PRIMARY, VARIANTS, _colour, _obstacles
from mamp.nmpc_cbf.observations import animation_file
from mamp.repro import paths
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import agent_names, data_limits, new_figure

FRAME_STEP_S = 0.5       # simulated time per frame (chosen: 37 frames for an 18-s run, CPU budget)
FPS = 4                  # frames per second of the GIF (chosen: twice real time)
DPI = 70


def frame_indices(t: np.ndarray, step_s: float = FRAME_STEP_S) -> np.ndarray:
    """Sample indices one frame every ``step_s`` of simulated time, the last sample always included."""
    stride = max(1, int(round(step_s / float(t[1] - t[0])))) if len(t) > 1 else 1
    idx = np.arange(0, len(t), stride)
    return idx if idx[-1] == len(t) - 1 else np.append(idx, len(t) - 1)


def animate(result: SimulationResult, title: str, out: Path) -> Path:
    """Write the run as a GIF; returns the path."""
    a = result.arrays
    x, xd, t = a["states"], a["desired_states"], a["t"]
    radius = float(a["robot_radius"][0])
    names = agent_names(x.shape[1])
    fig, ax = new_figure(figsize=(6.4, 4.4))
    _obstacles(ax, a["obstacles"], radius)
    obstacles = np.asarray(a["obstacles"]).reshape(-1, 3)
    reach = obstacles[:, 2] + radius
    ax.set_xlim(*data_limits(x[..., 0] - radius, x[..., 0] + radius, xd[..., 0], obstacles[:, 0] - reach,
                             obstacles[:, 0] + reach, margin=LIMIT_MARGIN))
    ax.set_ylim(*data_limits(x[..., 1] - radius, x[..., 1] + radius, xd[..., 1], obstacles[:, 1] - reach,
                             obstacles[:, 1] + reach, margin=LIMIT_MARGIN))
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    for i in range(x.shape[1]):
        ax.plot(xd[:, i, 0], xd[:, i, 1], "--", color=_colour(i), lw=0.7, alpha=0.6)
    bodies = [ax.add_patch(Circle(x[0, i, :2], radius, fc="none", ec=_colour(i), lw=1.4)) for i in range(x.shape[1])]
    headings = [ax.plot([], [], color=_colour(i), lw=1.4)[0] for i in range(x.shape[1])]
    trails = [ax.plot([], [], color=_colour(i), lw=1.2)[0] for i in range(x.shape[1])]
    targets = [ax.plot([], [], "o", mfc="none", mec=_colour(i), ms=5)[0] for i in range(x.shape[1])]
    clock = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=8)
    ax.set_title(f"{title}: {VARIANTS[PRIMARY][0]}", fontsize=9)
    handles = [Line2D([], [], color=_colour(i), lw=1.4, label=names[i]) for i in range(x.shape[1])]
    handles += [Line2D([], [], color="k", marker="o", mfc="none", ls="none", ms=5, label="desired position"),
                Line2D([], [], color="k", ls="--", lw=0.7, label="desired trajectory")]
    fig.legend(handles=handles, fontsize=6.5, loc="outside lower center", ncols=3)

    def draw(k: int):
        for i in range(x.shape[1]):
            p, th = x[k, i, :2], x[k, i, 2]
            bodies[i].center = (float(p[0]), float(p[1]))
            headings[i].set_data([p[0], p[0] + radius * np.cos(th)], [p[1], p[1] + radius * np.sin(th)])
            trails[i].set_data(x[:k + 1, i, 0], x[:k + 1, i, 1])
            targets[i].set_data([xd[k, i, 0]], [xd[k, i, 1]])
        clock.set_text(f"t = {t[k]:.2f} s")
        return [*bodies, *headings, *trails, *targets, clock]

    out.parent.mkdir(parents=True, exist_ok=True)
    FuncAnimation(fig, draw, frames=frame_indices(t), blit=False).save(out, writer=PillowWriter(fps=FPS), dpi=DPI)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("layout", choices=sorted(LAYOUTS))
    parser.add_argument("--results", type=Path, default=None, help="results root (default: results/)")
    args = parser.parse_args(argv)
    root = args.results
    folder = (root / "nmpc_cbf" if root else paths.results_dir() / "nmpc_cbf") / f"{args.layout}_{PRIMARY}"
    out = animation_file(args.layout, root)
    print(animate(load_result(folder, trajectory=False), LAYOUTS[args.layout], out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
