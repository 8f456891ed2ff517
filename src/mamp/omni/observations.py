"""What the Sec. 3.1 runs show beyond the claims (Markdown for the report)."""

from __future__ import annotations

from pathlib import Path

from mamp.repro.results import load_metrics


def observations(results_dir: Path) -> str:
    lmi = load_metrics(results_dir / "omni" / "lmi")
    readings = load_metrics(results_dir / "omni" / "readings")
    circle = load_metrics(results_dir / "omni" / "circle")
    bowtie = load_metrics(results_dir / "omni" / "bowtie")
    wheels = load_metrics(results_dir / "omni" / "wheels")
    keys = ("circle_classical_pose", "circle_classical_twist", "circle_hinf_eq_3_20_pose", "circle_hinf_eq_3_20_twist",
            "bowtie_classical_pose", "bowtie_classical_twist", "bowtie_hinf_eq_3_20_pose", "bowtie_hinf_eq_3_20_twist")
    nearest = "\n".join(
        f"  - {k}: primary {readings[k + '_primary']:.3f}, spread [{readings[k + '_min']:.3f}, {readings[k + '_max']:.3f}],"
        f" nearest {readings[k + '_nearest']:.3f} ({readings[k + '_nearest_reading']})" for k in keys)
    return f"""
**Observations beyond the claims.**

- LMI: taken literally, min gamma = {lmi['literal_gamma']:.7f} with ||K|| = {lmi['literal_gain_norm']:.3g} and
  min eig(P) = {lmi['literal_p_min_eigenvalue']:.2g} (P at its floor): the optimum is not attained. Backed off to
  gamma = {lmi['backed_gamma']:.4f}, the smallest gain has ||K|| = {lmi['backed_gain_norm']:.3g} (its heading gains are
  large because I = m d^2 / 2 is small). Eq. 3.20's gain has closed-loop norm {lmi['eq_3_20_norm_literal']:.4f} in the
  literal channels, {100 * (lmi['eq_3_20_over_literal_gamma'] - 1):.1f} % above gamma*: consistent with a suboptimal
  design of that level, not with the optimum of Eq. 3.16; its structure (heading gains 7 and 3 times the position
  gains) points to a design with I different from m that the text does not give.
- Readings (mass, feedforward, initial state, error signal, window; primary = {readings['primary_reading']}):
{nearest}
  - Best single reading for all eight numbers: {readings['best_single_reading']}, worst relative error
    {100 * readings['best_single_reading_worst_rel_error']:.0f} %.
- Primary reading, maxima over each run's settled cycle (circle classical from
  {circle['classical_window_start_s']:.2f} s, Eq. 3.20 from {circle['hinf_eq_3_20_window_start_s']:.2f} s; bowtie
  classical from {bowtie['classical_window_start_s']:.2f} s, Eq. 3.20 from {bowtie['hinf_eq_3_20_window_start_s']:.2f} s): circle classical {circle['classical_pose_max']:.3f} m /
  {circle['classical_twist_max']:.3f} m/s, Eq. 3.20 {circle['hinf_eq_3_20_pose_max']:.3f} m /
  {circle['hinf_eq_3_20_twist_max']:.3f} m/s, our gain {circle['hinf_own_pose_max']:.3f} m / {circle['hinf_own_twist_max']:.3f} m/s;
  bowtie classical {bowtie['classical_pose_max']:.3f} m / {bowtie['classical_twist_max']:.3f} m/s, Eq. 3.20
  {bowtie['hinf_eq_3_20_pose_max']:.3f} m / {bowtie['hinf_eq_3_20_twist_max']:.3f} m/s, our gain
  {bowtie['hinf_own_pose_max']:.3f} m / {bowtie['hinf_own_twist_max']:.3f} m/s.
- Measured errors (Eq. 3.10-3.11) over the on-trajectory window (the first whole cycle after the noise-free approach
  stays under the 0.180-m pose-noise bound of Eq. 3.19; circle classical from
  {circle['classical_window_start_s_measured_on_trajectory']:.2f} s, Eq. 3.20 from
  {circle['hinf_eq_3_20_window_start_s_measured_on_trajectory']:.2f} s; bowtie from
  {bowtie['classical_window_start_s_measured_on_trajectory']:.2f} s and
  {bowtie['hinf_eq_3_20_window_start_s_measured_on_trajectory']:.2f} s): circle classical
  {circle['classical_pose_max_measured_on_trajectory']:.3f} m / {circle['classical_twist_max_measured_on_trajectory']:.3f} m/s,
  Eq. 3.20 {circle['hinf_eq_3_20_pose_max_measured_on_trajectory']:.3f} m /
  {circle['hinf_eq_3_20_twist_max_measured_on_trajectory']:.3f} m/s; bowtie classical
  {bowtie['classical_pose_max_measured_on_trajectory']:.3f} m / {bowtie['classical_twist_max_measured_on_trajectory']:.3f} m/s,
  Eq. 3.20 {bowtie['hinf_eq_3_20_pose_max_measured_on_trajectory']:.3f} m /
  {bowtie['hinf_eq_3_20_twist_max_measured_on_trajectory']:.3f} m/s (the readings rows "measured" of the claims).
- With M = I and the printed feedforward the reference drops out of the error dynamics: past the transient both
  references give the same steady state (the Eq. 3.20 twist maxima {circle['hinf_eq_3_20_twist_max']:.3f} and
  {bowtie['hinf_eq_3_20_twist_max']:.3f} m/s). The Eq. 3.20 loop passes the measurement noise of Eq. 3.19 to the true
  state, the slow classical loop (poles -0.125 +- 0.70j) filters it but keeps its transient to about 35 s on the circle.
- Wheel-level pipeline: largest difference from the direct simulation {wheels['max_abs_difference']:.2g};
  odometry drift {wheels['classical_odometry_drift_max']:.2g} m.
"""
