"""What the Sec. 2.2 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.results import load_result

TRAJECTORIES = ("line", "ellipse", "sinusoid", "reach", "fetch")


def observations(results_dir: Path) -> str:
    base = results_dir / "octopus"
    runs = {name: load_result(base / name, trajectory=False) for name in TRAJECTORIES}
    lines = ["", "**Observations beyond the claims.**", ""]
    lines.append("| trajectory | RMSE vs curve [cm] | RMSE vs polyline of P [cm] | % of 5 m | duration [s] | "
                 "length range [m] | max bending [deg] | max segment torsion [deg] | segment 1 length range [m] |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for name, r in runs.items():
        m, a = r.metrics, r.arrays
        lines.append(
            f"| {name} | {m['rmse_cm']:.3f} | {m['rmse_polyline_cm']:.3f} | {m['rmse_percent_of_length']:.3f} | "
            f"{m['total_time_s']:.2f} | {a['total_length'].min():.2f}-{a['total_length'].max():.2f} | "
            f"{m['bending_max_deg']:.1f} | {m['twist_max_deg']:.3g} | "
            f"{a['lengths'][:, 0].min():.3f}-{a['lengths'][:, 0].max():.3f} |")
    timing = load_result(base / "timing", trajectory=False).metrics
    sweep = load_result(base / "segment_sweep", trajectory=False).metrics
    lines += [
        "",
        "- Largest relative torsion of any segment per run: "
        + ", ".join(f"{name} {r.metrics['twist_max_deg']:.3g} deg" for name, r in runs.items()) + ".",
        "- Runs that stopped: "
        + ("; ".join(f"{name}: {r.metrics['singular']}" for name, r in runs.items() if r.metrics["singular"] != "none")
           or "none")
        + ". The least-norm leg rates of Eq. (2.54) put axial motion where it costs least leg rate: in the flat base "
        "segments (1.2 cm tall, 25 cm wide), whose legs are nearly horizontal. Shortening from the vertical start "
        "therefore flattens segment 1 within a millisecond. With a milder taper (0.7) or none, every reference reaches "
        "all 21 points (table_2_taper).",
        "- On the runs that finish, the total length never falls below its initial 5 m: the arm bends or folds rather "
        "than shortens.",
        f"- Timing: {timing['fast_ms_at_30']:.3f} ms per step at N = 30 against the paper's 192.66 ms "
        f"({timing['speedup_vs_paper_at_30']:.0f} x), {timing['fast_ms_at_1000']:.2f} ms at N = 1000, "
        f"log-log slope {timing['loglog_slope_fast_n_ge_100']:.2f} for N >= 100; the dense baseline takes "
        f"{timing['dense_ms_at_1000']:.1f} ms at N = 1000 ({timing['speedup_vs_dense_at_1000']:.1f} x slower).",
        f"- Segment sweep: smallest N from which tracking is effective on all five references: "
        f"{sweep['smallest_effective_n']} (table_2_rmse_segments).",
    ]
    return "\n".join(lines) + "\n"
