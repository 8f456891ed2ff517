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
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence

import numpy as np

from mamp.nmpc import (
    EXACT_UNICYCLE,
    NmpcController,
    OcpSpec,
    PairwiseDistance,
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
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--horizon", type=int, default=20, help="prediction horizon N (steps)")
    parser.add_argument("--dt", type=float, default=0.1, help="sampling time Ts [s]")
    parser.add_argument("--d-min", type=float, default=0.4, help="minimum distance between the robots [m]")
    parser.add_argument("--v-max", type=float, default=0.5, help="speed bound [m/s]")
    parser.add_argument("--max-steps", type=int, default=120, help="closed-loop steps at most")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    args = parser.parse_args(argv)
    summary = run(args.horizon, args.dt, args.d_min, args.v_max, max_steps=args.max_steps)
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
