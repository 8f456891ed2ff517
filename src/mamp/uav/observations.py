"""What the Sec. 3.6 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.results import load_metrics


def observations(results_dir: Path) -> str:
    base = results_dir / "uav"
    m = {name: load_metrics(base / name) for name in ("matlab_1", "matlab_2", "gazebo_1", "gazebo_2",
                                                      "script_gains_circle", "failure_sweep", "author_five_fail_one",
                                                      "author_five_real_time")}
    lines = ["", "**Observations beyond the claims.**", ""]
    for name in ("matlab_1", "matlab_2", "gazebo_1", "gazebo_2"):
        r = m[name]
        extra = ""
        if "reconvergence_time_s" in r:
            extra = (f"; after the failure the centroid is back within 2 cm in {r['reconvergence_time_s']:.2f} s "
                     f"(closed form of Eq. 3.128: {r['reconvergence_time_predicted_s']:.2f} s)")
        lines.append(
            f"- {name}: {r['n_uavs']} UAVs; closest approach {r['min_distance_m']:.3f} m at t = "
            f"{r['min_distance_time_s']:.1f} s (the H-bound of Eq. 3.122 guarantees only {r['distance_bound_m']:.3f} m); "
            f"final formation's closest pair {r['formation_min_distance_final_m']:.3f} m; centroid within 2 cm "
            f"{r['initial_convergence_time_s']:.1f} s after take-off{extra}.")
    s = m["script_gains_circle"]
    lines += [
        f"- The published script's values (m = 0.05, k3 = 0.02) track the 0.25-m circle with a tighter formation "
        f"(final closest pair {s['formation_min_distance_final_m']:.3f} m against "
        f"{m['matlab_1']['formation_min_distance_final_m']:.3f} m for matlab_1). With m = 0.05, H of Eq. 3.122 as printed (kinetic term "
        f"without the mass) is *not* monotone: it rises by {100 * s['H_printed_max_increase_rel']:.0f} % of H(t0) "
        f"between samples, while the mass-weighted H falls as Eq. 3.123 says (largest rise "
        f"{s['H_max_increase_rel']:.1e}). The dissertation's 'm = 1 without loss of generality' hides this.",
    ]
    a, r = m["author_five_fail_one"], m["author_five_real_time"]
    lines += [
        f"- The author's five-UAV script, replayed without ROS (issue 27, `author_five_fail_one`): it integrates its own "
        f"unit-mass model (x' += u dt) while the feedforward uses m = 0.05, drops only the first pair farther than "
        f"sqrt(p) from the potential, and sleeps 0.5 s of wall time per 0.05-s model step, so in its 50 s of wall time "
        f"the model covers {a['model_time_s']:.2f} s while the ground robot drives on: the centroid ends "
        f"{a['centroid_lag_final_m']:.3f} m from the target (closest pair {a['min_pair_distance_m']:.3f} m). Paced in "
        f"real time (`author_five_real_time`) the same loop keeps a steady lag of {r['centroid_lag_last_period_max_m']:.4f} m "
        f"(the closed form of its discrete loop: {r['centroid_lag_closed_form_m']:.4f} m), against under 1 mm for the "
        "model of Eq. 3.114 (x' += u / m dt). As published, the script calls `update_params` before defining it and has "
        "no failure logic: no UAV fails in it.",
    ]
    w = m["failure_sweep"]
    lines += [
        f"- Failure sweep ({w['runs']} runs, up to {w['failures_max']} failures): longest reconvergence "
        f"{w['reconvergence_max_s']:.2f} s (median {w['reconvergence_median_s']:.2f} s), smallest distance "
        f"{w['min_distance_m']:.3f} m over the runs and {w['min_distance_after_failures_m']:.3f} m after the first "
        f"failure. Between failures the centroid obeys the linear ODE of Eq. 3.128, so "
        f"the reconvergence time is set by the centroid's jump at the failure and by k1, lam and m.",
        "- The take-off (vertical PD to 1 m, 8 s) is not part of the analysis; H is evaluated from its end.",
        "",
    ]
    return "\n".join(lines)
