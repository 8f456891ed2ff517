"""Compare two readings of an ambiguous parameter: Sec. 2.2.3's "alpha = 0.095" for the octopus arm.

The text sets "the ratio between the radii of each segment's base and end-effector" to 0.095 and
also says the segments share a volume and get longer from base to tip; no reading keeps every
sentence (paper/errata.yaml, octopus). This example takes a registered scenario from the
project's config (``octopus/ellipse`` by default, Fig. 2.13), changes only ``alpha_reading`` as
``mamp run --set`` would, runs the switching tracker (Eq. 2.58) under each reading and prints:

- ``arm_taper`` (primary): 0.095 is the whole arm's tip / base radius, alpha = 0.095^(1/N) per
  segment, lengths by Eq. (2.43) from 1.2 cm at the base to 1.06 m at the tip;
- ``per_segment`` (alternative): every segment's own ratio is 0.095, 20 equal 0.25 m segments.

    python examples/compare_readings.py                       # the table
    python examples/compare_readings.py --scenario line --json
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from mamp.octopus import simulate_tracking, tracking_from_params, vertical_arm
from mamp.repro.config import apply_overrides, load_config, scenario_params, validate_scenario
from mamp.repro.errors import MampError

READINGS = ("arm_taper", "per_segment")          # the primary reading first (errata)
# only the metrics are kept: fewer stored samples and a looser tolerance than the registered runs (seconds, not tens)
FAST = {"samples_per_interval": 4, "integrator.rtol": 1.0e-8, "integrator.atol": 1.0e-10}


def one_reading(params: dict, reading: str) -> dict[str, object]:
    """Geometry of the vertical arm and the tracking metrics under one reading of alpha."""
    params = apply_overrides(params, {"alpha_reading": reading, **FAST})
    validate_scenario("octopus", "compare_readings", params)
    settings = tracking_from_params(params)
    arm, _ = vertical_arm(settings.n_segments, settings.base_radius_m, settings.initial_length_m, settings.alpha,
                          reading)
    metrics = simulate_tracking(settings).metrics
    return {"reading": reading, "alpha_per_segment": arm.alpha,
            "base_segment_m": float(arm.initial_axial[0]), "tip_segment_m": float(arm.initial_axial[-1]),
            "total_length_m": float(arm.initial_axial.sum()),
            "points_reached": metrics["points_reached"], "n_points": settings.n_points,
            "rmse_cm": metrics["rmse_cm"], "min_axial_extent_m": metrics["min_axial_extent_m"],
            "singular": metrics["singular"]}


def run(scenario: str = "ellipse") -> dict[str, object]:
    params = scenario_params(load_config(), "octopus", scenario)
    if params.get("kind") != "tracking":
        raise SystemExit(f"octopus/{scenario} is not a tracking scenario")
    return {"scenario": scenario, "trajectory": params["trajectory"],
            "rows": [one_reading(params, reading) for reading in READINGS]}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default="ellipse", help="a tracking scenario of octopus (line, ellipse, ...)")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    args = parser.parse_args(argv)
    try:
        summary = run(args.scenario)
    except MampError as error:
        print(f"compare_readings.py: error: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(summary))
        return 0
    print(f"octopus/{summary['scenario']} ({summary['trajectory']}) under two readings of alpha = 0.095:")
    print(f"{'reading':<12} {'alpha/seg':>9} {'base seg':>9} {'tip seg':>8} {'reached':>8} {'RMSE':>9}  stopped")
    for row in summary["rows"]:
        stopped = "no" if row["singular"] == "none" else row["singular"].split(";")[0]
        print(f"{row['reading']:<12} {row['alpha_per_segment']:>9.3f} {row['base_segment_m'] * 100:>6.1f} cm "
              f"{row['tip_segment_m']:>6.2f} m {row['points_reached']:>4}/{row['n_points']:<3} "
              f"{row['rmse_cm']:>6.2f} cm  {stopped}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
