"""What the Sec. 3.4 runs show beyond the claims, in words (for the report)."""

from __future__ import annotations

from pathlib import Path

from mamp.nmpc_cbf.figures import LAYOUTS, VARIANTS, VARIANTS_OF
from mamp.repro import paths
from mamp.repro.results import load_result

ANIMATIONS = {layout: f"anim_nmpc_cbf_{layout}" for layout in LAYOUTS}   # figures/<name>.gif


def animation_file(layout: str, root: Path | None = None) -> Path:
    return paths.figure_file(ANIMATIONS[layout], "gif", root)


def observations(results_dir: Path) -> str:
    lines = ["### Animations", ""]
    for layout, title in LAYOUTS.items():
        lines.append(f"- {title}, CBC beta = 0.1 with obstacles: [figures/{ANIMATIONS[layout]}.gif]"
                     f"(../figures/{ANIMATIONS[layout]}.gif)")
    lines += ["", "### The runs in numbers", "",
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
