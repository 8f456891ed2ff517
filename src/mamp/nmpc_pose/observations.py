"""What the Sec. 3.3 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.results import load_metrics

POSE = ("m1", "m2", "m3", "sc1_sim", "sc2_sim", "sc3_sim", "sc1_exp", "sc2_exp", "sc3_exp")


def _m(value) -> str:
    return "n/a (one robot)" if value is None else f"{value:.3f} m"


def observations(results_dir: Path) -> str:
    base = results_dir / "nmpc_pose"
    lines = ["**Observations beyond the claims.**", ""]
    for name in POSE:
        m = load_metrics(base / name)
        failed = f", failed steps {m['failures']} ({m['failure_statuses']})" if m["failures"] else ""
        lines.append(
            f"- {name}: {'all reached' if m['all_reached'] else 'NOT all reached'} (max final position error "
            f"{m['max_final_position_error_m']:.3f} m, final ||X - X_ref|| = {m['final_state_error_norm']:.3f}, "
            f"stop test {'met' if m['stop_test_met'] else 'not met'}); min distance "
            f"{_m(m['min_pairwise_distance_m'])} (between samples {_m(m['min_pairwise_distance_continuous_m'])}) "
            f"for d_min = {m['d_min_m']:g} m (Ts = {m['ts_s']:g} s){failed}.")
    t = load_metrics(base / "timing")
    configurations = [c for c in ("reference", "tuned", "rti", "sqp2") if f"sc1_sim_{c}_median_s" in t]
    for name in ("sc1_sim", "sc2_sim", "sc3_sim"):
        parts = [f"{c} {1e3 * t[f'{name}_{c}_median_s']:.1f} ms (x{t[f'{name}_{c}_median_speedup']:.2f}, max / Ts "
                 f"{t[f'{name}_{c}_max_over_ts']:.2f}, {t[f'{name}_{c}_failures']} failed, cost "
                 f"x{t[f'{name}_{c}_cost_ratio']:.4f})" for c in configurations]
        lines.append(f"- timing {name} (measured alone; median per step, speed-up and closed-loop cost against the "
                     "reference): "
                     + "; ".join(parts) + ".")
    sh = load_metrics(base / "shooting")
    lines.append(f"- shooting: median single / multiple = {sh['m2_median_ratio']:.1f} (m = 2) and "
                 f"{sh['sc1_sim_median_ratio']:.1f} (Scenario 1) on the same first steps.")
    lines.append("- Failed steps with status Infeasible_Problem_Detected follow a step on which the plant (or the noisy "
                 "measurement) has come closer than d_min. The problem is then usually still feasible (at sc3_sim's "
                 "first failure one step can open every pair beyond d_min again, and IPOPT started from rest solves "
                 "it): IPOPT reports a local infeasibility from the shifted warm start, because the k = 1 distance "
                 "rows move only along the measured headings. The fallback (the stale plan) can then push the pair "
                 "further inside d_min. The hard constraint of Eq. 3.69 is kept.")
    lines.append("- Offsets left at the end (m = 1, m = 3, Scenario 2): a robot at heading +-pi/2 displaced along x is at "
                 "an equilibrium of the NMPC without terminal cost (turning to correct costs more over the horizon). "
                 "The experiment-condition Scenarios 1 and 3 (d_min = 0.4 m) can end in head-on pairs 0.4 m apart: a "
                 "local minimum of the NLP kept by the warm start, with a cheaper way out that IPOPT finds from a "
                 "straight-line guess (tests/test_nmpc_pose_theory.py).")
    lines += scale_observations(load_metrics(base / "scale"))
    lines += distributed_observations(base)
    return "\n".join(lines) + "\n"


# ---- distributed NMPC (beyond the dissertation) ----

def distributed_observations(base: Path) -> list[str]:
    """One line per distributed scenario: per m, the median latency and the sum over robots, and the outcome."""
    lines = []
    for name in ("distributed_random", "distributed_circle"):
        d = load_metrics(base / name)
        per_m = "; ".join(f"m = {m}: {1e3 * d[f'm{m}_latency_median_s']:.1f} ms (sum over robots "
                          f"{1e3 * d[f'm{m}_sum_median_s']:.1f} ms)"
                          for m in sorted(int(k[1:].split("_")[0]) for k in d if k.endswith("_latency_median_s")))
        lines.append(
            f"- {name} ({d['coordination']}, {d['rounds']} round): median step latency {per_m}; worst case median / "
            f"p99 / max over Ts {d['all_latency_median_over_ts_max']:.3f} / {d['all_latency_p99_over_ts_max']:.3f} / "
            f"{d['all_latency_max_over_ts_max']:.3f} (from CPU times {d['all_cpu_latency_median_over_ts_max']:.3f} / "
            f"{d['all_cpu_latency_p99_over_ts_max']:.3f} / {d['all_cpu_latency_max_over_ts_max']:.3f}); all reached in "
            f"{d['all_all_reached_fraction']:.2f} of the cases (worst final error {d['all_max_final_position_error_m']:.3f} "
            f"m); {d['all_collisions']} collisions, min distance between samples "
            f"{d['all_min_distance_between_samples_m']:.4f} m for d_min = {d['d_min_m']:g} m.")
    return lines


def scale_observations(s: dict) -> list[str]:
    """One line per configuration of the scale sweep: the worst judged case of each target, success, collisions."""
    names = sorted({k[:-len("_median_over_ts_max")] for k in s if k.endswith("_median_over_ts_max")
                    and f"{k[:-len('_median_over_ts_max')]}_cases" in s and "_random_" not in k and "_circle_" not in k
                    and not k.startswith(("random_", "circle_"))})
    lines = [f"- scale: {s['cases']} swaps (random and on a circle) up to m = {s['largest_m']}, judged at m <= "
             f"{s['target_max_robots']}; median solve time ratio m = {s['largest_judged_m']} / smallest m (first "
             f"configuration) {s['median_ratio_largest_smallest']:.1f}."]
    for name in names:
        lines.append(f"  - {name}: {s[f'{name}_cases']} judged cases; worst median / p99 / max over Ts "
                     f"{s[f'{name}_median_over_ts_max']:.3f} / {s[f'{name}_p99_over_ts_max']:.3f} / "
                     f"{s[f'{name}_max_over_ts_max']:.3f} (targets 0.1 / 0.5 / < 1); successful "
                     f"{s[f'{name}_success_fraction']:.2f}, all reached {s[f'{name}_all_reached_fraction']:.2f} (worst "
                     f"final error {s[f'{name}_max_final_position_error_m']:.3f} m), {s[f'{name}_collisions']} cases "
                     f"with a pair closer than d_min - 1 cm between samples (closest "
                     f"{s[f'{name}_min_distance_continuous_m']:.4f} m).")
    return lines
