"""What the Sec. 3.2 runs show beyond the claims, for the report (Markdown from saved results)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mamp.repro.results import load_result


def _metrics(results_dir: Path, scenario: str) -> dict:
    return load_result(results_dir / "quaternion" / scenario, trajectory=False).metrics


def _line(m: dict) -> str:
    return f"{m['converged_count']}/{m['runs']} converged, {m['collisions']} collisions"


def observations(results_dir: Path) -> str:
    pos = _metrics(results_dir, "fig_3_14")
    nav = load_result(results_dir / "quaternion" / "fig_3_15_nav", trajectory=False)
    art = load_result(results_dir / "quaternion" / "fig_3_15_art", trajectory=False)
    same = bool(np.array_equal(nav.arrays["collided"], art.arrays["collided"]))
    which = ", ".join(str(k + 1) for k in np.flatnonzero(nav.arrays["collided"])) or "none"
    sim_nav = _metrics(results_dir, "fig_3_18_sim_nav")
    m = {name: _metrics(results_dir, name) for name in (
        "fig_3_15_nav_gradient", "fig_3_15_art_gradient", "fig_3_15_nav_ratio3", "fig_3_15_nav_ratio1p2",
        "sweep_nav_polar", "sweep_nav_gradient", "sweep_art_polar", "sweep_art_gradient")}
    r3, r12 = m["fig_3_15_nav_ratio3"], m["fig_3_15_nav_ratio1p2"]
    return f"""
**Observations beyond the claims.**

- Eq. (3.42) as printed has no integration constant: at t = 0 it differs from rho0 by up to
  {100 * pos['rho_printed_form_max_rel_error_t0']:.0f} % in the Fig. 3.14 runs. With the constant
  (rho0 [zeta/(1+zeta)^2 / (zeta0/(1+zeta0)^2)]^(k_v/2k_beta)) it matches the simulation to
  {pos['rho_closed_form_max_rel_error']:.1e}.
- **The potential field does not shape the path of Eq. (3.44).** Both v and omega carry mu, so
  d rho / d beta = k_v rho cos(beta) / ((k_w - k_v) sin(beta)) is free of mu: the robot follows the
  obstacle-free path of Eq. (3.28), a circle through the origin when k_w = 2 k_v (Lemma 3.2.8), and the
  field only sets the speed along it. The same starts collide with both fields ({'yes' if same else 'NO'}:
  starts {which}), and the generalized invariant rho |sin beta|^(-k_v/(k_w-k_v)) holds to
  {max(nav.metrics['invariant_max_rel_deviation'], art.metrics['invariant_max_rel_deviation']):.1e}.
  Near an obstacle the growing gradient speeds the robot *into* it. The collision-avoidance part of
  Theorem 3.2.7 therefore holds only for starts whose obstacle-free path misses the obstacles; the
  bound on mu in Eq. (3.54) is circular (and inverted: Eq. 3.45 gives mu = rho0 beta' / (k_v sin beta0)).
- Consistently, phi is not descended: in the simulated Fig. 3.19 runs the navigation function first
  *rises* by up to {100 * sim_nav['phi_max_rel_rise']:.0f} % of its initial value before it falls.
- 30 seeded random starts in the free space (k_w = 2 k_v): navigation function
  {_line(m['sweep_nav_polar'])}; attractive-repulsive {_line(m['sweep_art_polar'])} (the navigation
  function's boundary at 4.5 m also counts as an obstacle, which the unbounded field lacks).
- Reading alpha in Eq. (3.44) as the direction of grad phi (errata) does not rescue it: Fig. 3.15 starts
  {_line(m['fig_3_15_nav_gradient'])} (navigation), {_line(m['fig_3_15_art_gradient'])} (attractive-
  repulsive); random starts {_line(m['sweep_nav_gradient'])} and {_line(m['sweep_art_gradient'])}.
  Its turning radius |v / omega| >= rho |k_v / k_w| (= rho / 2) is far larger than an obstacle's zone of influence.
- Theorem 3.2.7's k_w = 2 k_v violated: k_w = 3 k_v (the experiments' ratio) gives
  {_line(r3)}; k_w = 1.2 k_v gives {_line(r12)}. rho / sin(beta) is then not constant (deviation up to
  {r3['lemma_ratio_max_rel_deviation']:.2g} and {r12['lemma_ratio_max_rel_deviation']:.2g}), but
  rho |sin beta|^(-k_v/(k_w-k_v)) is (to {max(r3['invariant_max_rel_deviation'], r12['invariant_max_rel_deviation']):.1e}).
  dV/dt = mu k_v tan^2(beta/2) (cos beta + 2 (k_w/k_v - 1)) stays <= 0 whenever k_w / k_v >= 1.5
  (largest sampled increase of V: {r3['v_max_rel_increase']:.1e} V0 for the ratio 3); for the ratio 1.2 it
  turns positive only where cos(beta) < -0.4, which these starts (beta0 = 45 deg, beta monotone towards 0)
  never reach (largest increase {r12['v_max_rel_increase']:.1e} V0). So k_w = 2 k_v is sufficient, not
  necessary, for convergence; the collisions are the same story as above (paths differ with the ratio,
  not with the field).
"""
