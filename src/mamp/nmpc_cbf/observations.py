"""What the Sec. 3.4 runs show beyond the claims, in words (for the report)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mamp.nmpc_cbf.figures import LAYOUTS, PRIMARY, VARIANTS, VARIANTS_OF
from mamp.repro import paths
from mamp.repro.outcomes import COLLISION_TOLERANCE_M, contact_words
from mamp.repro.results import load_result


ANIMATIONS = {layout: f"anim_nmpc_cbf_{layout}" for layout in LAYOUTS}   # figures/<name>.gif


def animation_file(layout: str, root: Path | None = None) -> Path:
    return paths.figure_file(ANIMATIONS[layout], "gif", root)


def outcome(metrics: dict, x: np.ndarray, xd: np.ndarray) -> str:
    """The run's outcome in words: robots at their path's end (within the end tolerance), the closest approach."""
    end = np.linalg.norm(x[-1, :, :2] - xd[-1, :, :2], axis=1)
    tol = float(metrics["end_tolerance_m"])
    reached = int(np.sum(end <= tol))
    return (f"{reached}/{len(end)} at their path's end (within {tol:g} m; worst {end.max():.2f} m off), "
            f"{contact_words(float(metrics['min_clearance_m']))}")


def observations(results_dir: Path) -> str:
    lines = ["### Animations", ""]
    for layout, title in LAYOUTS.items():
        folder = results_dir / "nmpc_cbf" / f"{layout}_{PRIMARY}"
        result = ""
        if (folder / "data.npz").is_file():
            r = load_result(folder, trajectory=False)
            result = f" (result: {outcome(r.metrics, r.arrays['states'], r.arrays['desired_states'])})"
        lines.append(f"- {title}, CBC beta = 0.1 with obstacles{result}: [figures/{ANIMATIONS[layout]}.gif]"
                     f"(../figures/{ANIMATIONS[layout]}.gif)")
    lines += ["", "### What the runs show", ""]
    speeds = []
    for layout, title in LAYOUTS.items():
        for variant in VARIANTS_OF[layout]:
            folder = results_dir / "nmpc_cbf" / f"{layout}_{variant}"
            if (folder / "data.npz").is_file():
                r = load_result(folder, trajectory=False)
                speeds.append((title, VARIANTS[variant][0], float(r.arrays["inputs"][..., 0].mean()),
                               float(r.arrays["desired_inputs"][..., 0].mean())))
    if speeds:
        lines.append("Mean applied linear velocity against the desired one (m/s): " + "; ".join(
            f"{title}, {label}: {v:.3f} of {vd:.3f}" for title, label, v, vd in speeds) + ".")
        lines.append("")
    runs = [load_result(results_dir / "nmpc_cbf" / f"{layout}_{variant}", trajectory=False).metrics
            for layout in LAYOUTS for variant in VARIANTS_OF[layout]
            if (results_dir / "nmpc_cbf" / f"{layout}_{variant}" / "metrics.json").is_file()]
    if runs:
        safe = sum(m["min_clearance_m"] >= -COLLISION_TOLERANCE_M for m in runs)
        returned = sum(m["max_tracking_error_window_m"] <= m["tracking_tolerance_m"] for m in runs)
        cbc = [m for m in runs if m["constraint"] == "cbc"]
        held = sum(m["cbc_residual_imposed_min"] >= -1e-4 if m["form"] == "continuous" else
                   m["cbc_residual_imposed_min"] >= -5e-3 for m in cbc)
        lines.append(f"{safe} of {len(runs)} runs are collision-free within the 2-mm tolerance; the CBCs hold "
                     f"where they were imposed in {held} of {len(cbc)} CBC runs; {returned} of {len(runs)} runs end "
                     f"with every robot within its tracking tolerance over the last second.")
    lines += ["", "Why the robots end behind (40-s runs, issue 27): without obstacles they return, slowly: the "
              "tracking loop with the section's Q, R, Np and Ts closes a sideways offset with a time constant of "
              "about 16 s (the linearized loop in tests/test_nmpc_cbf_theory.py), so Intersection Cross needs more "
              "than 40 s for its last robot (the 100-s runs are the repair). With obstacles the robots stall in front "
              "of them under both CBC forms, under the plain distance rows and at Np = 100: under the continuous CBC a "
              "robot may approach an obstacle only as fast as dh/dt >= -beta h allows, and the local NMPC plans no "
              "detour until it is close (a lone robot with one obstacle passes after about 33 s). Between samples the "
              "CBC is not imposed, and a robot that turns towards a barrier with its row active violates it by up to "
              "Ts (2 s^2 + 2 omega d s); the clearances stay within 2 mm.",
              "", "### The runs in numbers", "",
              "| scenario | variant | min robot-robot clearance [cm] | min robot-obstacle clearance [cm] | "
              "max tracking error [m] | error in the last second [m] | reaches every path end |",
              "|---|---|---|---|---|---|---|"]
    for layout, title in LAYOUTS.items():
        for variant in VARIANTS_OF[layout]:
            label = VARIANTS[variant][0]
            folder = results_dir / "nmpc_cbf" / f"{layout}_{variant}"
            if not (folder / "metrics.json").is_file():
                lines.append(f"| {title} | {label} | not run | | | | |")
                continue
            m = load_result(folder, trajectory=False).metrics
            obstacle = m.get("min_obstacle_clearance_m")
            lines.append(f"| {title} | {label} | {100 * m['min_robot_clearance_m']:.1f} | "
                         f"{'' if obstacle is None else f'{100 * obstacle:.1f}'} | {m['max_tracking_error_m']:.2f} | "
                         f"{m['max_tracking_error_window_m']:.3f} | {'yes' if m['all_reached_end'] else 'no'} |")
    return "\n".join(lines)
