"""What the Sec. 2.2 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mamp.octopus.simulation import chord_rmse_percent
from mamp.repro.results import load_result

TRAJECTORIES = ("line", "ellipse", "sinusoid", "reach", "fetch")


def rmse_spread_cm(arrays) -> float:
    """Largest range of the RMSE over the sweep's runs of one reference that reached every point."""
    ok = arrays["points_reached"] == arrays["points_reached"].max()
    spreads = [np.ptp(arrays["rmse_cm"][ok & (arrays["trajectory"] == name)]) for name in set(arrays["trajectory"][ok])]
    return float(max(spreads)) if spreads else float("nan")


def observations(results_dir: Path) -> str:
    base = results_dir / "octopus"
    runs = {name: load_result(base / name, trajectory=False) for name in TRAJECTORIES}
    lines = ["", "**Observations beyond the claims.**", ""]
    lines.append("| trajectory | RMSE vs curve [cm] | RMSE vs polyline of P [cm] | % of 5 m (polyline) | duration [s] | "
                 "length range [m] | max bending [deg] | max segment torsion [deg] | segment 1 length range [m] |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for name, r in runs.items():
        m, a = r.metrics, r.arrays
        lines.append(
            f"| {name} | {m['rmse_curve_cm']:.3f} | {m['rmse_polyline_cm']:.3f} | {m['rmse_polyline_percent_of_length']:.3f} | "
            f"{m['total_time_s']:.2f} | {a['total_length'].min():.2f}-{a['total_length'].max():.2f} | "
            f"{m['bending_max_deg']:.1f} | {m['twist_max_deg']:.3g} | "
            f"{a['lengths'][:, 0].min():.3f}-{a['lengths'][:, 0].max():.3f} |")
    timing = load_result(base / "timing", trajectory=False).metrics
    sweep = load_result(base / "segment_sweep", trajectory=False).metrics
    readings = load_result(base / "alpha_readings", trajectory=False).metrics
    sweep_arrays = load_result(base / "segment_sweep", trajectory=False).arrays
    spread = rmse_spread_cm(sweep_arrays)
    lines += [
        "",
        "- Largest relative torsion of any segment per run: "
        + ", ".join(f"{name} {r.metrics['twist_max_deg']:.3g} deg" for name, r in runs.items()) + ".",
        "- Runs that stopped: "
        + ("; ".join(f"{name}: {r.metrics['singular']}" for name, r in runs.items() if r.metrics["singular"] != "none")
           or "none") + ".",
        "- Largest shortening of the total length below its initial 5 m per run: "
        + ", ".join(f"{name} {100 * r.metrics['shortening_fraction']:.2f} %" for name, r in runs.items())
        + "; largest elongation: "
        + ", ".join(f"{name} {100 * r.metrics['elongation_fraction']:.1f} %" for name, r in runs.items())
        + ". The least-norm rates of Eq. (2.54) reach nearer points by bending and twisting rather than by "
        "shortening, so the total length hardly falls below 5 m (under the taper with plain Eq. 2.54, where the "
        "ellipse and reach runs stop, the fall is the collapse of the flat base segment; the weighted least norm "
        "shortens the taper by about 3 % there).",
        "- Readings of alpha (table_2_alpha_readings, N = 20, effective runs of 5): "
        + ", ".join(f"{key.removeprefix('effective_runs_').removesuffix('_n_20').replace('_', ' ')} {value}"
                    for key, value in readings.items() if key.startswith("effective_runs_") and key.endswith("_n_20"))
        + ". The primary reading is per segment (errata, issue 26); the whole-arm taper 0.095, whose base segments "
        "start 1.2 cm tall and 25 cm wide, is each claim's reading row taper (plain Eq. 2.54) and taper_wln (weighted "
        "least norm).",
        f"- Timing: {timing['fast_ms_at_30']:.3f} ms per step at N = 30 against the paper's 192.66 ms "
        f"({timing['speedup_vs_paper_at_30']:.0f} x), {timing['fast_ms_at_1000']:.2f} ms at N = 1000, "
        f"log-log slope {timing['loglog_slope_fast_n_ge_100']:.2f} for N >= 100; the dense baseline takes "
        f"{timing['dense_ms_at_1000']:.1f} ms at N = 1000 ({timing['speedup_vs_dense_at_1000']:.1f} x slower).",
        f"- The RMSE of each reference is the same for every N of the segment sweep (largest spread {spread:.2g} cm "
        "over N for one reference) and for every reading of alpha that reaches all points: by Eq. (2.56) the tip "
        "runs straight to each point of P, so the RMSE is set by the reference, m and gamma alone, not by the arm.",
        "- The chord path of Eq. (2.60) alone (no arm; switching_chord_path) gives the RMSE against the polyline "
        "of P in % of 5 m for gamma = 0.05 m / 0.01 m with m = 21: "
        + ", ".join(f"{name} {chord_rmse_percent(name, 21, 0.05):.3f} / {chord_rmse_percent(name, 21, 0.01):.3f}"
                    for name in TRAJECTORIES)
        + ". The switching radius and the number of points, not the arm, decide whether the text's 0.3 % holds.",
        f"- Segment sweep: largest N of the grid at which tracking is not effective on all five references: "
        f"{sweep['largest_ineffective_n']} (0: none; table_2_rmse_segments).",
        "- Commanded leg rates (Eq. 2.54, fixed radii of Eq. 2.48) against the time derivative of the Eq. 2.40 leg "
        "lengths with the radii of Eq. 2.44, largest relative difference per run: "
        + ", ".join(f"{name} {r.metrics['leg_rate_mismatch_max_rel']:.3g}" for name, r in runs.items())
        + " (errata; the tip and every tip claim are unaffected, no figure shows leg rates).",
    ]
    return "\n".join(lines) + "\n"
