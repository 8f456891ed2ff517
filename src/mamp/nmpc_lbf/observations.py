"""What the Sec. 3.5 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.outcomes import contact_words
from mamp.repro.results import load_metrics

RUNS = ("sc1", "sc2", "sc3", "sc4", "sc1_script_label")
ANIMATED = ("sc2", "sc3")


def _m(value) -> str:
    return "n/a" if value is None else f"{value:.3f} m"


def _s(value) -> str:
    """A time, or 'never' when the run did not get there (the metric is None)."""
    return "never" if value is None else f"{value:.1f} s"


def observations(results_dir: Path) -> str:
    base = results_dir / "nmpc_lbf"
    lines = ["**Observations beyond the claims.**", ""]
    for name in RUNS:
        m = load_metrics(base / name)
        line = (f"- {name} ({m['hidden']}, Np = {m['horizon']}, label {m['label']}, {m['sampling']} sampling): "
                f"{'all reached' if m['all_reached'] else 'NOT all reached'} (largest final distance "
                f"{_m(m['max_final_distance_m'])}, time to goal {_s(m['time_to_goal_s'])}); min clearance "
                f"{_m(m['min_clearance_m'])} (at the samples {_m(m['min_clearance_at_samples_m'])}); CBC min "
                f"{m['cbc_learned_min']:.2g} ({m['cbc_learned_violations']} steps below -1e-6, {m['failures']} failed "
                f"solves); sigma_h median {m['sigma_h_median_m']:.3f} m, RMS median {m['rmse_h_median_m']:.3f} m; "
                f"(3.107) holds at {m['cond_107_points']} of {m['prop1_points']} predicted points, (3.112) fails at "
                f"{m['cond_107_not_112']} of them, the true CBC fails at {m['prop1_counterexamples']}; step median "
                f"{1e3 * m['step_median_s']:.0f} ms = {m['step_median_over_ts']:.2f} Ts (training "
                f"{1e3 * m['train_median_s']:.0f} ms, solve {1e3 * m['solve_median_s']:.0f} ms).")
        if "true_all_reached" in m:
            line += (f" Baseline (true barrier, told the obstacles): {'reached' if m['true_all_reached'] else 'NOT reached'}"
                     f" (final {_m(m['true_max_final_distance_m'])}, time {_s(m['true_time_to_goal_s'])}), "
                     f"min clearance {_m(m['true_min_clearance_m'])}.")
        lines.append(line)
    for name in ANIMATED:
        result = ""
        if (base / name / "metrics.json").is_file():
            m = load_metrics(base / name)
            reached = int(m.get("robots_reached", 0))
            result = (f" (result: {reached}/{m.get('n_robots', reached)} at their goals, "
                      f"{contact_words(float(m['min_clearance_m']))})")
        lines.append(f"- Animation of {name} (robots, LiDAR rays, each robot's learned zero level){result}: "
                     f"[figures/anim_nmpc_lbf_{name}.gif](../figures/anim_nmpc_lbf_{name}.gif)")
    return "\n".join(lines) + "\n"
