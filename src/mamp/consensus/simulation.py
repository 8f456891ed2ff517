"""Simulations of Sec. 2.1.4: regulation (Figs 2.4-2.8), tracking (Fig. 2.9), sweeps.

The robot's joint state ``(ip_i, theta_i)`` is integrated under the decentralized
law of Eq. (2.3); the global chords, the tip and every metric are computed from that
joint state afterwards, so the linear consensus dynamics of Eq. (2.19) are an outcome of
the simulation, not its model. The functions take settings and return results; they do
no file I/O.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from mamp.consensus import theory
from mamp.consensus.controller import robot_rates_fast, state_derivative
from mamp.consensus.graph import algebraic_connectivity, chain_neighbours, laplacian
from mamp.consensus.letters import Line, asu_letters, dense_outline, distance_to_letter, target_points
from mamp.consensus.model import (
    ChainState,
    chain_from_lengths_and_directions,
    global_chords,
    joint_positions,
)
from mamp.consensus.settings import (
    OvershootSweepSettings,
    RateSweepSettings,
    RegulationSettings,
    SpacingStudySettings,
    TrackingSettings,
    check_reachable,
)
from mamp.repro import progress
from mamp.repro.errors import ParameterError
from mamp.repro.results import SimulationResult


def closed_loop(lap: np.ndarray, target: np.ndarray, gain: float) -> Callable[[float, np.ndarray], np.ndarray]:
    """Right-hand side ``y' = f(y)`` of the joint state under Eq. (2.3)."""
    target3 = np.array([target[0], target[1], 0.0])

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        state = ChainState.from_vector(y)
        chord_rates, frame_rates = state_derivative(robot_rates_fast(state, lap, target3, gain))
        return np.concatenate([chord_rates.ravel(), frame_rates])

    return rhs


def states_from_solution(y: np.ndarray) -> list[ChainState]:
    """Joint states from a solver's (4N, T) array."""
    return [ChainState.from_vector(column) for column in y.T]


def chord_history(y: np.ndarray) -> np.ndarray:
    """Global chords (T, N, 3) from a solver's (4N, T) array."""
    return np.stack([global_chords(s) for s in states_from_solution(y)])


def trajectory_table(t: np.ndarray, y: np.ndarray) -> pd.DataFrame:
    """Tidy ``t, agent, x, y, theta``: each segment's distal end and frame angle [m, rad]."""
    rows = []
    for tk, state in zip(t, states_from_solution(y)):
        ends = joint_positions(state)[1:]
        for i in range(state.n_segments):
            rows.append((tk, f"segment_{i + 1}", ends[i, 0], ends[i, 1], state.thetas[i]))
    return pd.DataFrame(rows, columns=["t", "agent", "x", "y", "theta"])


def overshoots(lengths: np.ndarray, final_length: float) -> np.ndarray:
    """Each link's overshoot: how far its length passes its final value, relative to the final.

    Overshoot in its control meaning (Sec. 2.1.4 gives no other basis): a link that starts
    above its final length ``||p_d|| / N`` (Eq. 2.33) overshoots when it drops below it, one
    that starts below when it rises above it; a link that converges from its own side
    (even after first moving away) has 0. ``lengths`` is (T, N), its first row the start.
    """
    side = np.sign(lengths[0] - final_length)
    beyond = side * (final_length - lengths)
    return beyond.clip(min=0.0).max(axis=0) / final_length


def excursions(lengths: np.ndarray, final_length: float) -> np.ndarray:
    """Each link's largest excursion outside [initial, final] length, relative to the final.

    The reading used before issue 16 (with a 5 % threshold); reported as an alternative only.
    """
    start = lengths[0]
    low = np.minimum(start, final_length)
    high = np.maximum(start, final_length)
    excursion = np.maximum(lengths - high, low - lengths).clip(min=0.0)
    return excursion.max(axis=0) / final_length


def elongations(lengths: np.ndarray) -> np.ndarray:
    """Each link's largest growth beyond its initial length, relative to the initial (0 if it never grows)."""
    return ((lengths - lengths[0]).clip(min=0.0).max(axis=0)) / lengths[0]


def length_change_spread(lengths: np.ndarray, final_length: float) -> float:
    """How differently the links change length: max over t of the spread of ``L_i(t) - L_i(0)``, over the final.

    Sec. 2.1.4 says the links "undergo similar changes in their lengths" for K < lambda2;
    0 when every link changes length by the same amount at every instant. ``lengths`` is (T, N).
    """
    change = lengths - lengths[0]
    return float(np.max(change.max(axis=1) - change.min(axis=1))) / final_length


def largest_elongation_link(lengths: np.ndarray, tolerance: float) -> int:
    """1-based index of the link that elongates most; 0 when none grows by more than ``tolerance``."""
    growth = elongations(lengths)
    return int(np.argmax(growth)) + 1 if growth.max() > tolerance else 0


def simulate_regulation(settings: RegulationSettings) -> SimulationResult:
    """Position regulation by Eq. (2.3) from the configured initial state (Figs 2.4-2.8)."""
    n, gain, gamma = settings.n_segments, settings.gain, settings.gamma_m
    target = np.asarray(settings.target_m, dtype=float)
    state0 = chain_from_lengths_and_directions(
        np.array(settings.initial_lengths_m), np.deg2rad(settings.initial_directions_deg)
    )
    lap = laplacian(chain_neighbours(n))
    target3 = np.array([*target, 0.0])

    def inside_gamma(_t: float, y: np.ndarray) -> float:
        return float(np.linalg.norm(global_chords(ChainState.from_vector(y)).sum(axis=0) - target3) - gamma)

    inside_gamma.direction = -1.0
    times = np.linspace(0.0, settings.duration_s, settings.samples)
    solution = solve_ivp(
        closed_loop(lap, target, gain), (0.0, settings.duration_s), state0.to_vector(),
        method="DOP853", t_eval=times, events=[inside_gamma],
        rtol=settings.integrator.rtol, atol=settings.integrator.atol,
    )
    if not solution.success:
        raise RuntimeError(f"integration failed: {solution.message}")
    chords = chord_history(solution.y)
    tip = chords.sum(axis=1)
    error = np.linalg.norm(tip - target3, axis=1)
    e0 = error[0]
    predicted_error = theory.tip_error_norm(e0, gain, times)
    predicted_chords = theory.consensus_solution(chords[0], target3, lap, gain, times)
    lengths = np.linalg.norm(chords, axis=2)
    final_length = float(np.linalg.norm(target)) / n
    overshoot = overshoots(lengths, final_length)
    excursion = excursions(lengths, final_length)
    elongation = elongations(lengths)
    disagreement = theory.dispersion(chords)
    dispersion_rate, dispersion_used = theory.fitted_decay_rate(times, disagreement, settings.rate_fit_window)
    limit = theory.consensus_limit(target3, n)
    before_gamma = predicted_error >= gamma
    entry_times = solution.t_events[0]
    entry_time = float(entry_times[0]) if entry_times.size else float("nan")
    predicted_entry = theory.dwell_time(gamma, e0, gain)
    tip_rate, _ = theory.fitted_decay_rate(times, error, (gamma / e0, 1.0))
    snapshot_index = [int(np.argmin(np.abs(times - ts))) for ts in settings.snapshot_times_s]
    joints = np.stack([joint_positions(s) for s in states_from_solution(solution.y)])
    lambda2 = algebraic_connectivity(n)
    metrics = {
        "lambda2": lambda2,
        "gain": gain,
        "gamma_m": gamma,
        "gain_over_lambda2": gain / lambda2,
        "tip_error_initial_m": e0,
        "tip_error_final_m": error[-1],
        "tip_error_max_rel_deviation": float(np.max(np.abs(error - predicted_error)[before_gamma] / predicted_error[before_gamma])),
        "tip_error_fitted_rate": tip_rate,
        "tip_error_rate_rel_error": abs(tip_rate - gain) / gain,
        "closed_form_max_rel_deviation": float(np.max(np.linalg.norm(chords - predicted_chords, axis=(1, 2))) / np.linalg.norm(chords[0])),
        "limit_max_rel_error": float(np.max(np.linalg.norm(chords[-1] - limit, axis=1)) / np.linalg.norm(limit)),
        "gamma_entry_time_s": entry_time,
        "gamma_entry_time_predicted_s": predicted_entry,
        "gamma_entry_time_rel_error": abs(entry_time - predicted_entry) / predicted_entry,
        "dispersion_fitted_rate": dispersion_rate,
        "dispersion_fit_samples": dispersion_used,
        "overshoot_tolerance": settings.overshoot_tolerance,
        "overshoot_count": int(np.sum(overshoot > settings.overshoot_tolerance)),
        "overshoot_max_rel": float(overshoot.max()),
        "excursion_threshold": settings.excursion_threshold,
        "excursion_count": int(np.sum(excursion > settings.excursion_threshold)),
        "excursion_max_rel": float(excursion.max()),
        "large_overshoot_threshold": settings.large_overshoot_threshold,
        "large_overshoot_count": int(np.sum(overshoot > settings.large_overshoot_threshold)),
        "length_change_spread_rel": length_change_spread(lengths, final_length),
        "leader_initial_length_rate_mps": float(theory.initial_length_rates(chords[0], target3, lap, gain)[-1]),
        "largest_elongation_link": largest_elongation_link(lengths, settings.overshoot_tolerance),
        "max_link_length_m": float(lengths.max()),
        "final_link_length_m": final_length,
    }
    for i in range(n):
        metrics[f"overshoot_link_{i + 1}"] = float(overshoot[i])
        metrics[f"excursion_link_{i + 1}"] = float(excursion[i])
        metrics[f"elongation_link_{i + 1}"] = float(elongation[i])
    arrays = {
        "t": times, "chords": chords, "tip": tip, "tip_error": error,
        "tip_error_predicted": predicted_error, "chords_predicted": predicted_chords,
        "lengths": lengths, "joints": joints, "target": target3, "snapshot_index": np.array(snapshot_index),
        "thetas": solution.y[3 * n :].T, "disagreement": disagreement,
    }
    return SimulationResult(arrays, metrics, trajectory_table(times, solution.y))


def arc_configuration(n_segments: int, total_length: float, total_bend: float) -> ChainState:
    """The chords of a constant-curvature arc from the base along +x (a soft robot at rest)."""
    half = total_bend / (2 * n_segments)
    chord = total_length / n_segments if half == 0 else total_length / n_segments * np.sin(half) / half
    directions = (np.arange(n_segments) + 0.5) * total_bend / n_segments
    return chain_from_lengths_and_directions(np.full(n_segments, chord), directions)


def arclength_resample(points: np.ndarray, step: float) -> np.ndarray:
    """Points along a polyline at equal arc-length steps (for an arc-length RMSE)."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] == 0:
        return points[:1]
    grid = np.arange(0.0, s[-1], step)
    return np.column_stack([np.interp(grid, s, points[:, k]) for k in range(points.shape[1])])


def simulate_tracking(settings: TrackingSettings) -> SimulationResult:
    """Switching tracker of Eq. (2.8) through the points of "ASU" (Fig. 2.9)."""
    n, gain, gamma = settings.n_segments, settings.gain, settings.gamma_m
    lt = settings.letters
    letters = asu_letters(np.array(lt.origin_m), lt.height_m, lt.width_a_m, lt.width_u_m, lt.gap_m, lt.crossbar_fraction)
    points, labels = target_points(letters, settings.spacing_m)
    for k, point in enumerate(points):
        check_reachable(f"ASU point {k}", point, n, settings.link_length_limits_m)
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if steps.min() <= 2 * gamma:
        raise ParameterError(
            f"two consecutive points of P are {steps.min():.3g} m apart, not more than 2 gamma = {2 * gamma:.3g} m"
        )
    lap = laplacian(chain_neighbours(n))
    state = arc_configuration(n, settings.total_length_m, np.deg2rad(settings.initial_bend_deg))
    y = state.to_vector()
    t_now = 0.0
    switch_times, switch_states, dwell, dwell_predicted, failures = [0.0], [y], [], [], 0
    sample_t, sample_y, sample_target = [], [], []
    uniform_tip, uniform_target = [], []
    m = settings.samples_per_interval
    for index, point in enumerate(points):
        tip = global_chords(ChainState.from_vector(y)).sum(axis=0)[:2]
        e_start = float(np.linalg.norm(tip - point))
        predicted = theory.dwell_time(gamma, e_start, gain)
        point3 = np.array([*point, 0.0])

        def inside(_t: float, yy: np.ndarray, point3: np.ndarray = point3) -> float:
            return float(np.linalg.norm(global_chords(ChainState.from_vector(yy)).sum(axis=0) - point3) - gamma)

        inside.terminal = True
        inside.direction = -1.0
        solution = solve_ivp(
            closed_loop(lap, point, gain), (t_now, t_now + settings.max_dwell_factor * predicted), y,
            method="DOP853", events=[inside], dense_output=True,
            rtol=settings.integrator.rtol, atol=settings.integrator.atol,
        )
        if solution.status == 1:
            t_end, y_end = float(solution.t_events[0][0]), solution.y_events[0][0]
        else:
            failures += 1
            t_end, y_end = float(solution.t[-1]), solution.y[:, -1]
        # samples roughly uniform in arc length along the exponential approach (Eq. 2.35)
        fraction = np.arange(m) / m
        tau = -np.log(1 - fraction * (1 - gamma / e_start)) / gain
        tau = tau[tau < t_end - t_now]
        sample_t.append(t_now + tau)
        sample_y.append(solution.sol(t_now + tau))
        sample_target += [index] * len(tau)
        grid = np.arange(np.ceil(t_now / settings.rmse_time_step_s), np.ceil(t_end / settings.rmse_time_step_s))
        grid = grid * settings.rmse_time_step_s
        grid = grid[(grid >= t_now) & (grid < t_end)]
        if grid.size:
            uniform_tip.append(chord_history(solution.sol(grid)).sum(axis=1)[:, :2])
            uniform_target += [index] * grid.size
        dwell.append(t_end - t_now)
        dwell_predicted.append(predicted)
        t_now, y = t_end, y_end
        switch_times.append(t_now)
        switch_states.append(y)
    sample_t.append(np.array([t_now]))
    sample_y.append(y[:, None])
    sample_target.append(len(points) - 1)
    t_all = np.concatenate(sample_t)
    y_all = np.hstack(sample_y)
    target_index = np.array(sample_target)
    chords = chord_history(y_all)
    tip = chords.sum(axis=1)[:, :2]
    lengths = np.linalg.norm(chords, axis=2)
    dwell = np.array(dwell)
    dwell_predicted = np.array(dwell_predicted)
    rmse = tracking_rmse(
        tip, target_index, np.vstack(uniform_tip), np.array(uniform_target), points, labels, letters,
        settings.gamma_m / 4,
    )
    switch_t = np.array(switch_times)
    snapshot_times = np.linspace(0.0, t_now, settings.snapshot_count)
    snap_joints = np.stack([joint_positions(ChainState.from_vector(_state_at(t, t_all, y_all))) for t in snapshot_times])
    metrics = {
        "n_points": len(points),
        "total_time_s": t_now,
        "switch_failures": failures,
        "dwell_max_rel_deviation": float(np.max(np.abs(dwell - dwell_predicted) / dwell_predicted)),
        "max_link_length_m": float(lengths.max()),
        "min_link_length_m": float(lengths.min()),
        "initial_length_m": settings.total_length_m,
        **rmse,
    }
    metrics["rmse_mean_percent_of_length"] = 100 * metrics["rmse_mean_m"] / settings.total_length_m
    arrays = {
        "t": t_all, "tip": tip, "target_index": target_index, "points": points,
        "point_labels": np.array(labels), "switch_times": switch_t, "dwell": dwell,
        "dwell_predicted": dwell_predicted, "snapshot_times": snapshot_times, "snapshot_joints": snap_joints,
        "lengths": lengths,
    }
    for name, pieces in letters.items():
        arrays[f"outline_{name}"] = dense_outline(pieces, settings.gamma_m)
    return SimulationResult(arrays, metrics, trajectory_table(t_all, y_all))


def _state_at(t: float, t_all: np.ndarray, y_all: np.ndarray) -> np.ndarray:
    """The stored joint state nearest in time to ``t``."""
    return y_all[:, int(np.argmin(np.abs(t_all - t)))]


def tracking_rmse(
    tip: np.ndarray,
    target_index: np.ndarray,
    tip_uniform_time: np.ndarray,
    target_index_uniform_time: np.ndarray,
    points: np.ndarray,
    labels: list[str],
    letters: dict,
    step: float,
) -> dict[str, float]:
    """RMSE of the tip's path against each letter, three ways; averages over the letters.

    A sample belongs to a letter when it moves between two consecutive points of that
    letter (the approach and the transits between letters are excluded).

    - ``rmse_mean_m`` (primary): samples uniform in arc length along the tip path,
      distance to the letter's exact outline;
    - ``rmse_time_mean_m``: samples uniform in time, same distance;
    - ``rmse_polyline_mean_m``: arc-length samples, distance to the polyline through the
      points of P (the discretized reference).
    """
    out: dict[str, float] = {}
    per_letter, per_letter_time, per_letter_poly = [], [], []
    label_arr = np.array(labels)

    def on(name: str, index: np.ndarray) -> np.ndarray:
        previous = np.maximum(index - 1, 0)
        return (label_arr[index] == name) & (label_arr[previous] == name) & (index > 0)

    for name, pieces in letters.items():
        path = tip[on(name, target_index)]
        resampled = arclength_resample(path, step)
        d_arc = distance_to_letter(resampled, pieces)
        letter_points = points[label_arr == name]
        polyline = [Line(a, b) for a, b in zip(letter_points[:-1], letter_points[1:])]
        d_poly = distance_to_letter(resampled, polyline)
        rmse = float(np.sqrt(np.mean(d_arc**2)))
        out[f"rmse_{name}_m"] = rmse
        per_letter.append(rmse)
        per_letter_poly.append(float(np.sqrt(np.mean(d_poly**2))))
        out[f"max_deviation_polyline_{name}_m"] = float(d_poly.max())
        timed = tip_uniform_time[on(name, target_index_uniform_time)]
        per_letter_time.append(float(np.sqrt(np.mean(distance_to_letter(timed, pieces) ** 2))))
    out["rmse_mean_m"] = float(np.mean(per_letter))
    out["rmse_mean_cm"] = 100 * out["rmse_mean_m"]
    out["rmse_time_mean_cm"] = 100 * float(np.mean(per_letter_time))
    out["rmse_polyline_mean_cm"] = 100 * float(np.mean(per_letter_poly))
    out["max_deviation_polyline_m"] = max(out[f"max_deviation_polyline_{k}_m"] for k in letters)
    return out


def simulate_spacing_study(settings: SpacingStudySettings) -> SimulationResult:
    """Fig. 2.9's tracking at every configured point spacing: how the RMSE depends on it."""
    keys = ("rmse_mean_cm", "rmse_time_mean_cm", "rmse_polyline_mean_cm", "n_points", "total_time_s",
            "dwell_max_rel_deviation", "switch_failures", "max_deviation_polyline_m")
    columns: dict[str, list[float]] = {key: [] for key in keys}
    for spacing in settings.spacings_m:
        run = simulate_tracking(dataclasses.replace(settings.tracking, spacing_m=spacing))
        for key in keys:
            columns[key].append(float(run.metrics[key]))
    spacings = np.array(settings.spacings_m, dtype=float)
    arrays = {"spacing_m": spacings, **{key: np.array(values) for key, values in columns.items()}}
    rmse = arrays["rmse_mean_cm"]
    order = np.argsort(spacings)
    metrics = {
        "spacing_count": len(spacings),
        "rmse_increases_with_spacing": bool(np.all(np.diff(rmse[order]) > 0)),
        "rmse_smallest_spacing_cm": float(rmse[order[0]]),
        "rmse_largest_spacing_cm": float(rmse[order[-1]]),
        "dwell_max_rel_deviation": float(np.max(arrays["dwell_max_rel_deviation"])),
        "switch_failures": int(np.sum(arrays["switch_failures"])),
    }
    for spacing, value in zip(spacings, rmse):
        metrics[f"rmse_cm_at_{spacing * 100:g}cm"] = float(value)
    return SimulationResult(arrays, metrics)


def _sweep_run(lap: np.ndarray, target: np.ndarray, gain: float, lambda2: float, state0: ChainState,
               settings: RateSweepSettings | OvershootSweepSettings, label: str) -> tuple[np.ndarray, object]:
    """One run of a K-versus-lambda2 sweep (Eq. 2.3 under Eq. 2.19), long enough for the slowest mode of
    Eq. 2.28 to decay by ``settings.horizon_decades`` decades; raises naming the run if integration fails."""
    horizon = settings.horizon_decades * np.log(10) / theory.asymptotic_dispersion_rate(gain, lambda2)
    times = np.linspace(0.0, horizon, settings.samples)
    solution = solve_ivp(
        closed_loop(lap, target, gain), (0.0, horizon), state0.to_vector(), method="DOP853",
        t_eval=times, rtol=settings.integrator.rtol, atol=settings.integrator.atol,
    )
    if not solution.success:
        raise RuntimeError(f"integration failed for {label}: {solution.message}")
    return times, solution


def sweep_initial_state(n_segments: int, settings: RateSweepSettings) -> ChainState:
    """A generic bent chain: seeded random link lengths and bends around the configured means."""
    rng = np.random.default_rng(settings.seed + n_segments)
    lengths = settings.segment_length_m * (1 + settings.length_variation * rng.uniform(-1, 1, n_segments))
    bends = np.deg2rad(settings.bend_per_segment_deg) * (1 + 0.5 * rng.uniform(-1, 1, n_segments))
    return chain_from_lengths_and_directions(lengths, np.cumsum(bends))


def simulate_rate_sweep(settings: RateSweepSettings) -> SimulationResult:
    """Decay rates of the tip error and the disagreement over K / lambda_2 and N.

    Eq. (2.26) predicts the tip error decays at exactly K; Eq. (2.28) that the
    disagreement of the global chords decays asymptotically at ``min(K, lambda_2)``.
    """
    rows = []
    tip_series, disp_series, time_series = [], [], []
    for n in progress.each("segment counts", settings.n_segments):   # on stderr under `mamp run`
        lambda2 = algebraic_connectivity(n)
        lap = laplacian(chain_neighbours(n))
        state0 = sweep_initial_state(n, settings)
        total = float(np.sum(np.linalg.norm(global_chords(state0), axis=1)))
        angle = np.deg2rad(settings.target_direction_deg)
        target = settings.target_fraction * total * np.array([np.cos(angle), np.sin(angle)])
        for ratio in progress.each("gain ratios", settings.gain_ratios()):
            gain = float(ratio * lambda2)
            slowest = theory.asymptotic_dispersion_rate(gain, lambda2)
            times, solution = _sweep_run(lap, target, gain, lambda2, state0, settings,
                                         f"N={n}, K/lambda2={ratio:.3g}")
            chords = chord_history(solution.y)
            error = np.linalg.norm(chords.sum(axis=1) - np.array([*target, 0.0]), axis=1)
            spread = theory.dispersion(chords)
            tip_rate, tip_used = theory.fitted_decay_rate(times, error, settings.fit_window)
            disp_rate, disp_used = theory.fitted_decay_rate(times, spread, settings.fit_window)
            rows.append((n, ratio, gain, lambda2, tip_rate, disp_rate, slowest, tip_used, disp_used))
            tip_series.append(error / error[0])
            disp_series.append(spread / spread[0])
            time_series.append(times)
    table = np.array(rows, dtype=float)
    tip_rel = np.abs(table[:, 4] - table[:, 2]) / table[:, 2]
    disp_rel = np.abs(table[:, 5] - table[:, 6]) / table[:, 6]
    arrays = {
        "n_segments": table[:, 0].astype(int), "gain_ratio": table[:, 1], "gain": table[:, 2],
        "lambda2": table[:, 3], "tip_rate": table[:, 4], "dispersion_rate": table[:, 5],
        "predicted_dispersion_rate": table[:, 6], "tip_fit_samples": table[:, 7].astype(int),
        "dispersion_fit_samples": table[:, 8].astype(int), "tip_rate_rel_error": tip_rel,
        "dispersion_rate_rel_error": disp_rel, "time": np.array(time_series),
        "tip_error_normalized": np.array(tip_series), "dispersion_normalized": np.array(disp_series),
    }
    metrics = {
        "runs": len(rows),
        "unfitted_runs": int(np.sum(np.isnan(table[:, 4]) | np.isnan(table[:, 5]))),
        "tip_rate_max_rel_error": float(np.nanmax(tip_rel)),
        "dispersion_rate_max_rel_error": float(np.nanmax(disp_rel)),
        "gain_ratio_min": float(table[:, 1].min()),
        "gain_ratio_max": float(table[:, 1].max()),
        "n_segments_min": int(table[:, 0].min()),
        "n_segments_max": int(table[:, 0].max()),
    }
    return SimulationResult(arrays, metrics)


def overshoot_sweep_starts(settings: OvershootSweepSettings) -> list[tuple[ChainState, np.ndarray]]:
    """Start 0 (the configured Fig. 2.4 start and target) and the seeded starts, each with its target."""
    n = settings.n_segments
    starts = [(
        chain_from_lengths_and_directions(np.array(settings.initial_lengths_m), np.deg2rad(settings.initial_directions_deg)),
        np.asarray(settings.target_m, dtype=float),
    )]
    rng = np.random.default_rng(settings.seed)
    while len(starts) < settings.random_starts + 1:
        lengths = settings.segment_length_m * (1 + settings.length_variation * rng.uniform(-1, 1, n))
        directions = np.cumsum(np.deg2rad(settings.bend_max_deg) * rng.uniform(-1, 1, n))
        state = chain_from_lengths_and_directions(lengths, directions)
        distance = rng.uniform(*settings.target_fraction) * float(lengths.sum())
        angle = rng.uniform(-np.pi, np.pi)
        target = distance * np.array([np.cos(angle), np.sin(angle)])
        low, high = settings.link_length_limits_m
        if n * low <= distance <= n * high:
            starts.append((state, target))
    return starts


def simulate_overshoot_sweep(settings: OvershootSweepSettings) -> SimulationResult:
    """Regulation by Eq. (2.3) over K / lambda_2 and several starts: which runs overshoot (Sec. 2.1.4).

    Every run lasts until the slowest mode, ``min(K, lambda_2)`` (Eq. 2.28), has decayed by
    ``horizon_decades`` decades, so a link still beyond its final value at the end is counted.
    """
    n = settings.n_segments
    lambda2 = algebraic_connectivity(n)
    lap = laplacian(chain_neighbours(n))
    rows, per_link, chords0_all, targets = [], [], [], []
    for start, (state0, target) in enumerate(progress.each("starts", overshoot_sweep_starts(settings))):
        final_length = float(np.linalg.norm(target)) / n
        for ratio in settings.gain_ratios:
            gain = float(ratio * lambda2)
            times, solution = _sweep_run(lap, target, gain, lambda2, state0, settings,
                                         f"start {start}, K/lambda2={ratio:.3g}")
            lengths = np.linalg.norm(chord_history(solution.y), axis=2)
            overshoot = overshoots(lengths, final_length)
            flagged = overshoot > settings.overshoot_tolerance
            rows.append((start, ratio, gain, int(flagged.sum()), float(overshoot.max()), int(np.argmax(overshoot)) + 1,
                         float(np.max(np.abs(lengths[-1] - final_length)) / final_length)))
            per_link.append(overshoot)
            chords0_all.append(global_chords(state0))
            targets.append(np.array([*target, 0.0]))
    table = np.array(rows, dtype=float)
    start_index, ratios, counts, largest = table[:, 0].astype(int), table[:, 1], table[:, 3], table[:, 4]
    below = ratios < 1.0
    holds_up_to = []
    for s in np.unique(start_index):
        mine = start_index == s
        bad = ratios[mine & (counts > 0)]
        clean = ratios[mine & (counts == 0) & (ratios < (bad.min() if bad.size else np.inf))]
        holds_up_to.append(float(clean.max()) if clean.size else 0.0)
    arrays = {
        "start": start_index, "gain_ratio": ratios, "gain": table[:, 2], "overshooting_links": counts.astype(int),
        "overshoot_max_rel": largest, "overshoot_max_link": table[:, 5].astype(int),
        "final_length_rel_error": table[:, 6], "overshoot_per_link": np.array(per_link),
        "initial_chords": np.array(chords0_all), "target": np.array(targets),
        "holds_up_to_ratio": np.array(holds_up_to),
    }
    metrics = {
        "runs": len(rows),
        "starts": int(start_index.max()) + 1,
        "lambda2": lambda2,
        "overshoot_tolerance": settings.overshoot_tolerance,
        "runs_below_lambda2": int(below.sum()),
        "overshooting_runs_below_lambda2": int(np.sum(below & (counts > 0))),
        "overshoot_max_below_lambda2": float(largest[below].max()) if below.any() else 0.0,
        "runs_above_lambda2": int((~below).sum()),
        "overshooting_runs_above_lambda2": int(np.sum(~below & (counts > 0))),
        "no_overshoot_up_to_ratio": float(min(holds_up_to)),
        "final_length_max_rel_error": float(table[:, 6].max()),
    }
    return SimulationResult(arrays, metrics)
