"""Four unicycles cross a square to its opposite corners around an obstacle in its middle (the NMPC engine).

A multi-robot problem with an obstacle, written with the engine's pieces only (:mod:`mamp.nmpc`): the stage
cost of Eq. (3.67) towards each robot's goal, the inter-robot distance rows of Eq. (3.68), the robot-obstacle
rows of the same form (:class:`~mamp.nmpc.ObstacleDistance`), input bounds, the exact unicycle step as the
prediction, and the same plant. The numbers are this example's own (the options below), not a study's.

Every safety number is recomputed from the plant between samples (the held inputs integrated in ten pieces),
not read from the solver. A bad number (a negative radius, an obstacle over a start) is refused with a
one-line error naming it.

    python examples/obstacle_swap.py                       # a summary
    python examples/obstacle_swap.py --json                # the summary as one JSON line (the tests read it)
    python examples/obstacle_swap.py --figure swap.png     # and the paths, drawn
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from mamp.nmpc import (
    EXACT_UNICYCLE,
    NmpcController,
    ObstacleDistance,
    OcpSpec,
    PairwiseDistance,
    ParameterError,
    QuadraticCost,
    run_closed_loop,
)
from mamp.robots.unicycle import step_exact

SUBSTEPS = 10   # the plant re-integrated between samples for the clearances


def corners(half_width: float) -> tuple[np.ndarray, np.ndarray]:
    """Starts at the corners of a square, each robot's goal the opposite corner, headings towards the goal."""
    c = half_width * np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    c[0] += [0.0, 0.03]                       # a slight offset breaks the four-fold symmetry
    goals = -c
    heading = np.arctan2(goals[:, 1] - c[:, 1], goals[:, 0] - c[:, 0])
    return np.column_stack([c, heading]), np.column_stack([goals, heading])


def swap_problem(n_robots: int, horizon: int, dt: float, v_max: float, w_max: float) -> OcpSpec:
    """Eq. (3.67) with Q = diag(1, 1, 0.05), R = diag(0.1, 0.01) per robot, Eq. (3.68) and one circular obstacle."""
    return OcpSpec(
        n_agents=n_robots, horizon=horizon, dt=dt,
        costs=(QuadraticCost(np.diag([1.0, 1.0, 0.05]), np.diag([0.1, 0.01])),),
        constraints=(PairwiseDistance(), ObstacleDistance(1)),
        dynamics=EXACT_UNICYCLE,
        input_lower=(-v_max, -w_max), input_upper=(v_max, w_max),
    )


def between_samples(states: np.ndarray, inputs: np.ndarray, dt: float) -> np.ndarray:
    """The plant's poses between samples, each held input integrated in SUBSTEPS pieces: (K SUBSTEPS + 1, m, 3)."""
    out = [states[0]]
    for k in range(len(inputs)):
        x = states[k]
        for _ in range(SUBSTEPS):
            x = step_exact(x, inputs[k], dt / SUBSTEPS)
            out.append(x)
    return np.stack(out)


def clearances(poses: np.ndarray, radius: float, centre: np.ndarray, obstacle_radius: float) -> tuple[float, float]:
    """Smallest robot-robot and robot-obstacle surface gaps over the poses (T, m, 3) [m]."""
    p = poses[..., :2]
    i, j = np.triu_indices(p.shape[1], 1)
    robots = float((np.linalg.norm(p[:, i] - p[:, j], axis=-1) - 2 * radius).min())
    obstacle = float((np.linalg.norm(p - centre, axis=-1) - radius - obstacle_radius).min())
    return robots, obstacle


def check(half_width: float, radius: float, obstacle_radius: float, horizon: int, dt: float) -> None:
    """Refuse numbers that make no problem: ParameterError naming the first bad one."""
    for name, value in (("half_width", half_width), ("radius", radius), ("obstacle_radius", obstacle_radius),
                        ("dt", dt)):
        if not (np.isfinite(value) and value > 0):
            raise ParameterError(f"{name} must be a positive number, got {value}")
    if horizon < 1:
        raise ParameterError(f"horizon must be at least 1, got {horizon}")
    if np.sqrt(2) * half_width <= radius + obstacle_radius:
        raise ParameterError(f"obstacle_radius = {obstacle_radius} m covers the starts: the corners lie "
                             f"{np.sqrt(2) * half_width:.2f} m from it, closer than radius + obstacle_radius")


def run(half_width: float = 1.0, radius: float = 0.15, obstacle_radius: float = 0.3, horizon: int = 25,
        dt: float = 0.1, v_max: float = 0.4, w_max: float = 2.0, max_steps: int = 200,
        tolerance: float = 0.05) -> dict[str, object]:
    """Solve the four-robot crossing in closed loop; the summary the example prints (arrays under ``_``)."""
    check(half_width, radius, obstacle_radius, horizon, dt)
    starts, goals = corners(half_width)
    centre = np.zeros(2)
    controller = NmpcController(swap_problem(len(starts), horizon, dt, v_max, w_max))
    parameters = {"x_ref": goals.ravel(), "d_min": np.array([2 * radius]),
                  "robot_radii": np.full((1, len(starts)), radius), "obstacle_centres": centre[:, None],
                  "obstacle_radii": np.array([[obstacle_radius]]), "obstacle_velocities": np.zeros((2, 1))}

    def arrived(measured: np.ndarray) -> bool:
        return bool(np.linalg.norm(measured[:, :2] - goals[:, :2], axis=1).max() < tolerance)

    log = run_closed_loop(controller, starts, parameters, max_steps, plant="exact", stop=arrived)
    dense = between_samples(log.states, log.inputs, dt)
    robots, obstacle = clearances(dense, radius, centre, obstacle_radius)
    final = np.linalg.norm(log.states[-1, :, :2] - goals[:, :2], axis=1)
    return {
        "robots": len(starts), "steps": int(len(log.inputs)), "arrived": bool(log.stopped_by_test),
        "time_s": float(len(log.inputs) * dt), "tolerance_m": tolerance,
        "final_position_error_max_m": float(final.max()),
        "min_robot_clearance_m": robots, "min_obstacle_clearance_m": obstacle,
        "max_speed_mps": float(np.abs(log.inputs[..., 0]).max()), "v_max_mps": v_max,
        "solver_failures": int(log.failures),
        "_": {"states": log.states, "goals": goals, "radius": radius, "obstacle_radius": obstacle_radius},
    }


def draw(summary: dict, path: Path) -> Path:
    """The robots' paths, their discs at the start and the end, the obstacle: ``path`` (PNG or PDF)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    data = summary["_"]
    x, goals, r = data["states"], data["goals"], data["radius"]
    fig, ax = plt.subplots(figsize=(5.2, 5.0), layout="constrained")
    ax.add_patch(Circle((0.0, 0.0), data["obstacle_radius"], fc="0.8", ec="0.3", label="obstacle"))
    for i in range(x.shape[1]):
        colour = f"C{i}"
        ax.plot(x[:, i, 0], x[:, i, 1], color=colour, lw=1.2, label=f"robot {i + 1}")
        ax.add_patch(Circle(x[0, i, :2], r, fc="none", ec=colour, lw=0.8, ls="--"))
        ax.add_patch(Circle(x[-1, i, :2], r, fc="none", ec=colour, lw=1.2))
        ax.plot(*goals[i, :2], "x", color=colour, ms=6)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    outcome = f"all at their goals in {summary['time_s']:.1f} s" if summary["arrived"] else "not all at their goals"
    ax.set_title(f"{summary['robots']} robots around an obstacle: {outcome};\nclosest pair "
                 f"{100 * summary['min_robot_clearance_m']:.1f} cm apart; robot-obstacle gap "
                 f"{1000 * summary['min_obstacle_clearance_m']:.2f} mm between samples", fontsize=8)
    fig.legend(fontsize=7, loc="outside lower center", ncols=5)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--half-width", type=float, default=1.0, help="half the side of the square [m]")
    parser.add_argument("--radius", type=float, default=0.15, help="each robot's disc [m]")
    parser.add_argument("--obstacle-radius", type=float, default=0.3, help="the obstacle's radius [m]")
    parser.add_argument("--horizon", type=int, default=25, help="prediction horizon N (steps)")
    parser.add_argument("--dt", type=float, default=0.1, help="sampling time Ts [s]")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    parser.add_argument("--figure", type=Path, default=None, help="draw the paths into this file")
    args = parser.parse_args(argv)
    try:
        summary = run(args.half_width, args.radius, args.obstacle_radius, args.horizon, args.dt)
    except ParameterError as error:
        print(f"obstacle_swap.py: error: {error}", file=sys.stderr)
        return 2
    if args.figure is not None:
        draw(summary, args.figure)
    shown = {k: v for k, v in summary.items() if k != "_"}
    if args.json:
        print(json.dumps(shown))
        return 0
    for key, value in shown.items():
        print(f"{key} = {value}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
