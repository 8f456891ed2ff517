"""Reuse the NMPC engine (:mod:`mamp.nmpc`) on one's own problem: two unicycles swap places.

Two robots start at opposite corners of a square and must trade places while keeping a
minimum distance between them: the stage cost of Eq. (3.67), the distance constraint of
Eq. (3.68) and input bounds, predicted by the exact unicycle step (Eq. 3.56 under a zero-order
hold) and run against the same plant. Nothing here comes from a study's config: the numbers
are this example's own (the command-line options below).

The NLP's parameters (what changes between solves without a rebuild) are named by the cost
and constraint pieces; :func:`parameter_shapes` lists them from the built controller, so one
need not read ``mamp/nmpc/ocp.py`` to know what ``controller.solve`` expects.

    python examples/nmpc_swap.py            # prints the parameters and a summary
    python examples/nmpc_swap.py --json     # the summary as one JSON line (the test reads it)
    python examples/nmpc_swap.py --figure swap.png   # and the paths, drawn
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
    OcpSpec,
    PairwiseDistance,
    ParameterError,
    QuadraticCost,
    pairwise_min_distance,
    pairwise_min_distance_continuous,
    run_closed_loop,
)


def parameter_shapes(controller: NmpcController) -> dict[str, tuple[int, int]]:
    """Every parameter ``controller.solve`` takes besides the measured state, name -> (rows, cols).

    ``x0`` is the measured state (passed as the first argument of ``solve``); the others go in
    its mapping (here ``x_ref``, the stacked goal poses, and ``d_min``, the distance of Eq. 3.68).
    """
    return {name: shape for name, (_, shape) in controller.transcription.parameter_slices.items()}


def swap_problem(horizon: int, dt: float, v_max: float, w_max: float) -> OcpSpec:
    """Two unicycles, Eq. (3.67) with per-robot weights Q = diag(1, 1, 0.05), R = diag(0.1, 0.01), Eq. (3.68)."""
    return OcpSpec(
        n_agents=2, horizon=horizon, dt=dt,
        costs=(QuadraticCost(np.diag([1.0, 1.0, 0.05]), np.diag([0.1, 0.01])),),
        constraints=(PairwiseDistance(),),
        dynamics=EXACT_UNICYCLE,
        input_lower=(-v_max, -w_max), input_upper=(v_max, w_max),
    )


def run(horizon: int = 20, dt: float = 0.1, d_min: float = 0.4, v_max: float = 0.5, w_max: float = 2.0,
        max_steps: int = 120, tolerance: float = 0.05) -> dict[str, object]:
    """Solve the swap in closed loop; the summary the example prints."""
    starts = np.array([[-1.0, -1.0, np.pi / 4], [1.0, 1.05, -3 * np.pi / 4]])   # a slight offset breaks the symmetry
    goals = np.array([[1.0, 1.0, np.pi / 4], [-1.0, -1.0, -3 * np.pi / 4]])
    controller = NmpcController(swap_problem(horizon, dt, v_max, w_max))
    shapes = parameter_shapes(controller)
    parameters = {"x_ref": goals.ravel(), "d_min": np.array([d_min])}

    def arrived(measured: np.ndarray) -> bool:
        return bool(np.linalg.norm(measured[:, :2] - goals[:, :2], axis=1).max() < tolerance)

    log = run_closed_loop(controller, starts, parameters, max_steps, plant="exact", stop=arrived)
    final = np.linalg.norm(log.states[-1, :, :2] - goals[:, :2], axis=1)
    return {
        "parameters": {name: list(shape) for name, shape in shapes.items()},
        "steps": int(len(log.inputs)), "arrived": bool(log.stopped_by_test), "tolerance_m": tolerance,
        "final_position_error_m": [float(e) for e in final], "d_min_m": d_min,
        "min_distance_sampled_m": pairwise_min_distance(log.states),
        "min_distance_continuous_m": pairwise_min_distance_continuous(log.states, log.inputs, dt),
        "max_speed_mps": float(np.abs(log.inputs[..., 0]).max()), "v_max_mps": v_max,
        "solver_failures": log.failures,
        "_": {"states": log.states, "goals": goals, "d_min": d_min},
    }


def draw(summary: dict, path: Path) -> Path:
    """The two robots' paths, with a circle of diameter d_min at each end (overlapping circles: closer than d_min)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    data = summary["_"]
    x, goals, half = data["states"], data["goals"], data["d_min"] / 2
    fig, ax = plt.subplots(figsize=(4.8, 4.6), layout="constrained")
    for i in range(x.shape[1]):
        ax.plot(x[:, i, 0], x[:, i, 1], color=f"C{i}", lw=1.2, label=f"robot {i + 1}")
        ax.add_patch(Circle(x[0, i, :2], half, fc="none", ec=f"C{i}", lw=0.8, ls="--"))
        ax.add_patch(Circle(x[-1, i, :2], half, fc="none", ec=f"C{i}", lw=1.2))
        ax.plot(*goals[i, :2], "x", color=f"C{i}", ms=6)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    outcome = "both at their goals" if summary["arrived"] else "not both at their goals"
    ax.set_title(f"Two robots swap corners: {outcome} after {summary['steps']} steps;\nclosest "
                 f"{summary['min_distance_continuous_m']:.3f} m between samples (d_min = {data['d_min']} m)", fontsize=8)
    fig.legend(fontsize=7, loc="outside lower center", ncols=2)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--horizon", type=int, default=20, help="prediction horizon N (steps)")
    parser.add_argument("--dt", type=float, default=0.1, help="sampling time Ts [s]")
    parser.add_argument("--d-min", type=float, default=0.4, help="minimum distance between the robots [m]")
    parser.add_argument("--v-max", type=float, default=0.5, help="speed bound [m/s]")
    parser.add_argument("--max-steps", type=int, default=120, help="closed-loop steps at most")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    parser.add_argument("--figure", type=Path, default=None, help="draw the paths into this file")
    args = parser.parse_args(argv)
    try:
        summary = run(args.horizon, args.dt, args.d_min, args.v_max, max_steps=args.max_steps)
    except ParameterError as error:
        print(f"nmpc_swap.py: error: {error}", file=sys.stderr)
        return 2
    if args.figure is not None:
        draw(summary, args.figure)
    summary = {k: v for k, v in summary.items() if k != "_"}
    if args.json:
        print(json.dumps(summary))
        return 0
    print("parameters of controller.solve (name: rows x cols):")
    for name, (rows, cols) in summary["parameters"].items():
        print(f"  {name}: {rows} x {cols}")
    for key, value in summary.items():
        if key != "parameters":
            print(f"{key} = {value}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
