"""Animations of the Sec. 3.4 runs (the dissertation's videos): ``figures/anim_nmpc_cbf_<layout>.gif``.

``python -m mamp.nmpc_cbf.animation <layout> [--results ROOT]`` draws the run ``<layout>_obs_cbc01``
(CBC beta = 0.1, with obstacles) from its saved results: the robots' safety circles with their
heading, their trails, their desired positions (hollow dots) and the obstacles, one frame every
``FRAME_STEP_S`` of simulated time, written with matplotlib's PillowWriter. What the run did is drawn,
not implied by the title (issue 29): a robot in contact (an overlap beyond mamp.repro.outcomes.COLLISION_TOLERANCE_M) is filled
red, a stalled robot (it moved less than STALL_FRACTION of its desired trajectory's advance over the last
STALL_WINDOW_S) is marked "stalled", and the title and the held last frame give the outcome: how many robots
ended within the end tolerance of their path's end, and the closest approach.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from mamp.nmpc_cbf.figures import LAYOUTS, LIMIT_MARGIN, PRIMARY, VARIANTS, _colour, _obstacles
from mamp.nmpc_cbf.observations import animation_file, outcome
from mamp.repro import outcomes, paths
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import agent_names, data_limits, new_figure

FRAME_STEP_S = 1.0       # simulated time per frame (chosen: 41 frames for a 40-s run, CPU budget)
FPS = 4                  # frames per second of the GIF (chosen: four times real time)
DPI = 70
END_HOLD_FRAMES = 8      # the last frame, with the outcome, shown 2 s
STALL_WINDOW_S = 2.0     # chosen: "stalled" = moved less than STALL_FRACTION of the desired advance over 2 s
STALL_FRACTION = 0.2


def stalled(x: np.ndarray, xd: np.ndarray, t: np.ndarray, k: int, window_s: float = STALL_WINDOW_S,
            fraction: float = STALL_FRACTION) -> np.ndarray:
    """Per robot at sample k: moved less than ``fraction`` of its desired trajectory's advance over ``window_s``."""
    j = int(np.searchsorted(t, t[k] - window_s))
    if t[k] - t[j] < window_s - 1e-9:
        return np.zeros(x.shape[1], dtype=bool)
    return outcomes.stalled(np.linalg.norm(x[k, :, :2] - x[j, :, :2], axis=1),
                            np.linalg.norm(xd[k, :, :2] - xd[j, :, :2], axis=1), fraction)


def in_contact(x: np.ndarray, radius: float, obstacles: np.ndarray) -> np.ndarray:
    """Per robot at one sample ``x`` (m, 3): in contact with another robot or an obstacle ([x, y, r] rows)."""
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    return outcomes.in_contact(x[:, :2], radius, obstacles[:, :2], obstacles[:, 2])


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
    summary = outcome(result.metrics, x, xd)
    ax.set_title(f"{title}: {VARIANTS[PRIMARY][0]}\nresult: {summary}", fontsize=8)
    flags = [ax.text(0, 0, "", color="#b2182b", fontsize=6.5, ha="center", va="bottom") for _ in range(x.shape[1])]
    banner = ax.text(0.5, 0.5, "", transform=ax.transAxes, ha="center", va="center", fontsize=8,
                     bbox={"fc": "white", "ec": "0.3", "alpha": 0.9})
    handles = [Line2D([], [], color=_colour(i), lw=1.4, label=names[i]) for i in range(x.shape[1])]
    handles += [Line2D([], [], color="k", marker="o", mfc="none", ls="none", ms=5, label="desired position"),
                Line2D([], [], color="k", ls="--", lw=0.7, label="desired trajectory")]
    fig.legend(handles=handles, fontsize=6.5, loc="outside lower center", ncols=3)

    def draw(k: int):
        hit, slow = in_contact(x[k], radius, obstacles), stalled(x, xd, t, k)
        for i in range(x.shape[1]):
            p, th = x[k, i, :2], x[k, i, 2]
            bodies[i].center = (float(p[0]), float(p[1]))
            bodies[i].set_facecolor("#b2182b" if hit[i] else "none")
            headings[i].set_data([p[0], p[0] + radius * np.cos(th)], [p[1], p[1] + radius * np.sin(th)])
            trails[i].set_data(x[:k + 1, i, 0], x[:k + 1, i, 1])
            targets[i].set_data([xd[k, i, 0]], [xd[k, i, 1]])
            flags[i].set_position((float(p[0]), float(p[1] + radius)))
            flags[i].set_text(" ".join(w for w, on in (("contact", hit[i]), ("stalled", slow[i])) if on))
        clock.set_text(f"t = {t[k]:.2f} s")
        banner.set_text(f"end: {summary}" if k == len(t) - 1 else "")
        return [*bodies, *headings, *trails, *targets, *flags, clock, banner]

    frames = frame_indices(t)
    frames = np.concatenate([frames, np.full(END_HOLD_FRAMES, frames[-1])])
    out.parent.mkdir(parents=True, exist_ok=True)
    FuncAnimation(fig, draw, frames=frames, blit=False).save(out, writer=PillowWriter(fps=FPS), dpi=DPI)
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
