"""Run the octopus arm's controller (Sec. 2.2, :mod:`mamp.octopus`) in one's own closed loop.

The 20-segment arm of Sec. 2.2.3 (:func:`vertical_arm`, primary reading of alpha) follows a
reference of this example's own, a wavy circle above the arm's start that moves with time, not
one of the five of Eq. (2.63)-(2.67). Two closed loops are integrated here with scipy:

- Eq. (2.54) with the target updated at every step (:func:`moving_target_loop` without velocity):
  the tip lags the moving target by about |p_d'| / K, since Eq. (2.56) assumes a fixed target;
- the same with the reference's velocity as feed-forward (not in the text): the error then decays
  as E(t) = E(0) exp(-K t), Eq. (2.56)/(2.60) for a moving target.

Then the same curve, read as t in [0, 1], goes through the paper's switching tracker (Eq. 2.58,
:func:`simulate_tracking` with ``curve=``).

    python examples/octopus_closed_loop.py          # a summary
    python examples/octopus_closed_loop.py --json   # the summary as one JSON line (the test reads it)
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

import numpy as np
from scipy.integrate import solve_ivp

from mamp.octopus import TrackingSettings, collapse_margin, moving_target_loop, simulate_tracking, vertical_arm
from mamp.repro.errors import ParameterError

PERIOD_S, RADIUS_M, HEIGHT_M, WAVE_M = 4.0, 0.3, 5.0, 0.1   # this example's reference (chosen)
OMEGA = 2 * np.pi / PERIOD_S


def wavy_circle(t: np.ndarray | float) -> np.ndarray:
    """The reference at time t [s]: a circle of 0.3 m about the arm's initial tip (0, 0, 5 m), z waving by 0.1 m."""
    t = np.asarray(t, float)
    return np.stack([RADIUS_M * np.cos(OMEGA * t), RADIUS_M * np.sin(OMEGA * t),
                     HEIGHT_M + WAVE_M * np.sin(2 * OMEGA * t)], axis=-1)


def wavy_circle_velocity(t: np.ndarray | float) -> np.ndarray:
    """d/dt :func:`wavy_circle` [m/s]."""
    t = np.asarray(t, float)
    return np.stack([-RADIUS_M * OMEGA * np.sin(OMEGA * t), RADIUS_M * OMEGA * np.cos(OMEGA * t),
                     2 * OMEGA * WAVE_M * np.cos(2 * OMEGA * t)], axis=-1)


def own_loop(gain: float, feedforward: bool, samples: int = 201) -> dict[str, float]:
    """Integrate Eq. (2.54) along :func:`wavy_circle` for one period; tip errors against the prediction."""
    arm, y0 = vertical_arm()                                   # Sec. 2.2.3: N = 20, 5 m, alpha = 0.095
    rhs = moving_target_loop(arm, wavy_circle, gain, wavy_circle_velocity if feedforward else None)
    t = np.linspace(0.0, PERIOD_S, samples)
    sol = solve_ivp(rhs, (0.0, PERIOD_S), y0, method="DOP853", t_eval=t, rtol=1e-8, atol=1e-10)
    error = np.array([np.linalg.norm(arm.tip(sol.y[:, k])[:3, 3] - wavy_circle(tk)) for k, tk in enumerate(sol.t)])
    settled = sol.t >= 10.0 / gain                              # after ten time constants
    # the tracking error alone does not show a segment folded through its base (Eq. 2.48 singular there)
    margin = min(collapse_margin(arm.unpack(sol.y[:, k])[0], arm.initial_axial) for k in range(len(sol.t)))
    return {"integrated": bool(sol.success), "initial_error_m": float(error[0]), "collapse_margin_min": margin,
            "settled_error_max_m": float(error[settled].max()),
            "deviation_from_exp_decay_max_m": float(np.abs(error - error[0] * np.exp(-gain * sol.t)).max())}


def switching(gain: float) -> dict[str, object]:
    """The paper's tracker (Eq. 2.58) along the same curve, t in [0, 1] spanning one period."""
    settings = TrackingSettings(trajectory="line", n_segments=20, base_radius_m=0.25, initial_length_m=5.0,
                                alpha=0.095, alpha_reading="arm_taper", gain=gain, n_points=21, gamma_m=0.05,
                                max_dwell_factor=3.0, samples_per_interval=4, snapshot_count=2, rmse_step_m=0.005,
                                integrator={"rtol": 1e-8, "atol": 1e-10})  # `trajectory` is replaced by the curve

    def wavy_circle_unit(s: np.ndarray) -> np.ndarray:
        return wavy_circle(PERIOD_S * np.asarray(s, float))

    metrics = simulate_tracking(settings, curve=wavy_circle_unit).metrics
    keys = ("trajectory", "points_reached", "all_points_reached", "rmse_cm", "closed_loop_max_rel_deviation",
            "volume_max_rel_deviation")
    return {key: metrics[key] for key in keys} | {"n_points": settings.n_points, "gamma_m": settings.gamma_m}


def run(gain: float = 20.0) -> dict[str, object]:
    speed = np.linalg.norm(wavy_circle_velocity(np.linspace(0.0, PERIOD_S, 2001)), axis=1).max()
    return {"gain_per_s": gain, "max_reference_speed_mps": float(speed), "predicted_lag_m": float(speed / gain),
            "without_feedforward": own_loop(gain, feedforward=False),
            "with_feedforward": own_loop(gain, feedforward=True),
            "switching_eq_2_58": switching(gain)}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--gain", type=float, default=20.0, help="controller gain K [1/s] (Sec. 2.2.3: 20)")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    args = parser.parse_args(argv)
    try:
        summary = run(args.gain)
    except ParameterError as error:
        print(f"octopus_closed_loop.py: error: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(summary))
        return 0
    print(f"K = {args.gain:g} 1/s; the reference moves at up to {summary['max_reference_speed_mps']:.3f} m/s, "
          f"so a lag of about {summary['predicted_lag_m'] * 100:.2f} cm is expected without feed-forward")
    for name in ("without_feedforward", "with_feedforward"):
        loop = summary[name]
        print(f"{name:>20}: error {loop['initial_error_m']:.3f} m at t = 0, at most "
              f"{loop['settled_error_max_m'] * 100:.4f} cm after 10/K; |E - E0 exp(-Kt)| <= "
              f"{loop['deviation_from_exp_decay_max_m'] * 100:.4f} cm; "
              f"no segment collapsed: {loop['collapse_margin_min'] > 0}")
    sw = summary["switching_eq_2_58"]
    print(f"{'switching (Eq. 2.58)':>20}: {sw['points_reached']} of {sw['n_points']} points reached, "
          f"RMSE {sw['rmse_cm']:.3f} cm (gamma = {sw['gamma_m'] * 100:g} cm), "
          f"volumes kept to {sw['volume_max_rel_deviation']:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
