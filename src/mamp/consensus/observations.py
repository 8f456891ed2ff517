"""What the Sec. 2.1 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.results import load_result


def observations(results_dir: Path) -> str:
    slow = load_result(results_dir / "consensus" / "regulation_slow", trajectory=False)
    fast = load_result(results_dir / "consensus" / "regulation_fast", trajectory=False)
    asu = load_result(results_dir / "consensus" / "asu", trajectory=False).metrics
    sweep_result = load_result(results_dir / "consensus" / "overshoot_sweep", trajectory=False)
    sweep = sweep_result.metrics
    clean = [f"{s} (up to K / lambda2 = {v:g})" for s, v in enumerate(sweep_result.arrays["holds_up_to_ratio"]) if v > 0]
    n = fast.arrays["lengths"].shape[1]
    overshooting = [i for i in range(1, n + 1) if fast.metrics[f"overshoot_link_{i}"] > fast.metrics["overshoot_tolerance"]]
    fifth = fast.arrays["lengths"][:, -1]
    motion = "contracts" if fifth.min() < fifth[0] - 1e-9 and fifth.max() <= fifth[0] + 1e-9 else "elongates"
    listed = ", ".join(f"{i} ({100 * fast.metrics[f'overshoot_link_{i}']:.2g} %)" for i in overshooting) or "none"
    return f"""
**Observations beyond the claims.**

- Overshoot means a link's length passes its final value p_d / N (by more than
  {fast.metrics['overshoot_tolerance']:g} of it). K = 0.0382: the largest overshoot is
  {100 * slow.metrics['overshoot_max_rel']:.2g} % ({slow.metrics['overshoot_count']} links); the former
  reading (excursion outside [initial, final]) gives {100 * slow.metrics['excursion_max_rel']:.1f} %.
- K = 0.764: the links that overshoot are {listed}. With our target the last link first *{motion}*
  (from {100 * fifth[0]:.2f} cm, within [{100 * fifth.min():.2f}, {100 * fifth.max():.2f}] cm).
- Over the sweep (K / lambda2 from 0.05 to 5, {sweep['starts']} starts), {sweep['overshooting_runs_below_lambda2']}
  of {sweep['runs_below_lambda2']} runs with K < lambda2 overshoot (largest
  {100 * sweep['overshoot_max_below_lambda2']:.2g} %), and {sweep['overshooting_runs_above_lambda2']} of
  {sweep['runs_above_lambda2']} with K > lambda2. Starts without overshoot at small K:
  {", ".join(clean) or "none"}; the others overshoot at every K (tables/table_2_overshoot_region).
- ASU: {asu['n_points']} points, {asu['total_time_s']:.0f} s, average RMSE {asu['rmse_mean_cm']:.4f} cm
  ({asu['rmse_mean_percent_of_length']:.3f} % of 15 cm) against the paper's 0.024 cm (0.16 %). The
  spacing table shows that our letters reach the paper's value at a spacing between 5 and 10 mm.
  Link lengths range over [{100 * asu['min_link_length_m']:.3g}, {100 * asu['max_link_length_m']:.3g}] cm
  during the run: Eq. (2.8) knows no joint limits, and the 0.2-cm lower limit used for the
  reachability check is crossed in a transient.
"""
