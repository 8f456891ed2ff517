"""Simulations of Sec. 2.2.3: the switching tracker along the five references, the N sweep,
and the controller timing of Table 2.1. Pure functions: settings in, SimulationResult out.

The state is each segment's end-effector pose in its base frame, ``(p_i, q_i)`` with a
unit quaternion ``q_i``. The controller (Eq. 2.54, or the weighted least norm of
:func:`mamp.octopus.controller.limit_weights` when ``redundancy`` says so) gives leg rates, each segment
Jacobian (Eq. 2.48) turns them into a twist ``xi_i = J_i Q_dot_i`` that moves the pose,
the base radius follows Eq. (2.44) and the leg lengths are recovered by Eq. (2.40).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.spatial import cKDTree

from mamp.octopus.controller import joint_rates, joint_rates_dense, limit_weights, require_redundancy, velocity_gram
from mamp.octopus.model import (
    SingularJacobianError,
    frames_from_base,
    initial_arm,
    isovolumetric_radius,
    leg_lengths,
    quaternion_rate,
    quaternion_to_matrix,
    rotation_exp,
    segment_volume,
    twist_angles,
)
from mamp.octopus.settings import SweepSettings, TimingSettings, TrackingSettings, with_segments
from mamp.octopus.trajectories import reference, target_points

Curve = Callable[[np.ndarray], np.ndarray]
"""A reference curve: parameter values t in [0, 1] (shape (k,)) to tip positions in metres (shape (k, 3)),
like the five of Eq. (2.63)-(2.67) in :mod:`mamp.octopus.trajectories`."""

RightHandSide = Callable[[float, np.ndarray], np.ndarray]
"""``f(t, y) -> dy/dt`` for :func:`scipy.integrate.solve_ivp`, on the state of :class:`Arm`."""
from mamp.repro import progress
from mamp.repro.bench import time_per_call
from mamp.repro.errors import ParameterError, require_positive
from mamp.repro.results import SimulationResult

CURVE_SAMPLES = 20001  # dense samples of the reference curve for the distance of the RMSE
COLLAPSE_FRACTION = 1e-3  # a segment whose axial extent falls below this fraction of its initial length has collapsed


def collapse_margin(p: np.ndarray, initial_axial: np.ndarray) -> float:
    """Smallest axial extent p_z / initial length minus the collapse fraction (< 0: collapsed).

    At ``p_z = 0`` every leg lies in the base plane and Eq. (2.48) is singular: the
    platform cannot resist motion along its axis.
    """
    return float(np.min(p[:, 2] / initial_axial) - COLLAPSE_FRACTION)


@dataclasses.dataclass(frozen=True)
class Arm:
    """The fixed data of one arm: per-segment volumes s_i (N,) and the radius ratio alpha (Eq. 2.42).

    The state ``y`` (7N,) stacks every segment's end-effector position ``p_i`` in its base frame (3N) and
    its orientation as a unit quaternion ``q_i`` (4N); :meth:`unpack` splits it, :meth:`tip` gives the
    tip's pose ``G T_N`` (4 x 4, Eq. 2.45).
    """

    n: int
    alpha: float
    volumes: np.ndarray
    initial_axial: np.ndarray

    def unpack(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions p (N, 3), normalised quaternions q (N, 4) and rotations R (N, 3, 3) of the state."""
        p = y[: 3 * self.n].reshape(self.n, 3)
        q = y[3 * self.n:].reshape(self.n, 4)
        return p, q / np.linalg.norm(q, axis=1, keepdims=True), quaternion_to_matrix(q)

    def radii(self, p: np.ndarray) -> np.ndarray:
        """Eq. (2.44): base radii keeping every segment's volume at s_i."""
        return isovolumetric_radius(self.volumes, np.linalg.norm(p, axis=1), self.alpha)

    def tip(self, y: np.ndarray) -> np.ndarray:
        """The tip's pose ``G T_N`` (4 x 4) by Eq. (2.45); its position is ``tip(y)[:3, 3]``."""
        p, _, R = self.unpack(y)
        return frames_from_base(p, R)[-1]


def vertical_arm(n_segments: int = 20, base_radius_m: float = 0.25, initial_length_m: float = 5.0,
                 alpha: float = 0.095, alpha_reading: str = "per_segment") -> tuple[Arm, np.ndarray]:
    """An arm standing vertical (Sec. 2.2.3's initial configuration) and its state vector.

    The defaults are Sec. 2.2.3's (20 segments, 0.25 m base radius, 5 m, alpha = 0.095) under the
    primary reading of alpha (``"per_segment"``: r_b,i / r_a,i = 0.095 in each of N identical
    segments, issue 26, errata; ``"arm_taper"`` is the alternative, whose lengths follow from equal
    volumes by Eq. (2.43) with the radii of Eq. (2.42)).
    """
    lengths, _, alpha_value, volumes = initial_arm(n_segments, base_radius_m, initial_length_m, alpha, alpha_reading)
    p = np.column_stack([np.zeros(n_segments), np.zeros(n_segments), lengths])
    q = np.tile([1.0, 0.0, 0.0, 0.0], (n_segments, 1))
    return Arm(n_segments, alpha_value, volumes, lengths), np.concatenate([p.ravel(), q.ravel()])


def initial_state(settings: TrackingSettings) -> tuple[Arm, np.ndarray]:
    """The vertical initial configuration (Sec. 2.2.3) as a state vector, under the settings' alpha reading."""
    return vertical_arm(settings.n_segments, settings.base_radius_m, settings.initial_length_m, settings.alpha,
                        settings.alpha_reading)


def resolution_weights(arm: Arm, p: np.ndarray, redundancy: str = "least_norm",
                       weight_exponent: float = 4.0) -> np.ndarray | None:
    """The segment weights of the redundancy resolution at positions p: None for Eq. (2.54) (``least_norm``),
    ``max(1, (h0 / h)^p)`` of each segment's height p_z against its initial height for ``weighted_least_norm``.

    The height is floored at the collapse threshold ``COLLAPSE_FRACTION h0``, where a run stops anyway (the
    collapse event): only an integrator's trial stage, which its error control then rejects, sees a state below
    it, and the right-hand side must be defined there (the weight saturates at ``COLLAPSE_FRACTION^-p``)."""
    if require_redundancy(redundancy) == "least_norm":
        return None
    return limit_weights(np.maximum(p[:, 2], COLLAPSE_FRACTION * arm.initial_axial), arm.initial_axial,
                         weight_exponent)


def closed_loop(arm: Arm, target: np.ndarray, gain: float, redundancy: str = "least_norm",
                weight_exponent: float = 4.0) -> RightHandSide:
    """Right-hand side: poses driven by the twists of Eq. (2.54)'s leg rates (Eq. 2.47-2.48), fixed ``target``.

    Each segment's twist ``xi_i = J_i Q_dot_i`` (Eq. 2.48) moves its pose; the base radii follow
    Eq. (2.44). With ``target`` fixed the tip error obeys Eq. (2.56), ``E' = -K E``. With
    ``redundancy="weighted_least_norm"`` the rates are the weighted least norm (errata), which keeps
    ``E' = -K E`` and moves only the split among the segments.
    """
    require_redundancy(redundancy)

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        p, q, R = arm.unpack(y)
        weights = resolution_weights(arm, p, redundancy, weight_exponent)
        step = joint_rates(p, R, arm.radii(p), arm.alpha, target, gain, weights=weights)
        return np.concatenate([step.twists[:, :3].ravel(), quaternion_rate(q, step.twists[:, 3:]).ravel()])

    return rhs


def moving_target_loop(arm: Arm, path: Callable[[float], np.ndarray], gain: float,
                       velocity: Callable[[float], np.ndarray] | None = None, redundancy: str = "least_norm",
                       weight_exponent: float = 4.0) -> RightHandSide:
    """Right-hand side of Eq. (2.54) with a target ``path(t)`` (metres) that moves with time t (seconds).

    Eq. (2.54)-(2.56) assume a fixed target (``p_d' = 0``). Without ``velocity`` the target is simply
    updated at every evaluation, and the tip lags a moving target by about ``|p_d'| / K``. With
    ``velocity(t) = p_d'(t)`` the leg rates get the feed-forward ``J_v^+ p_d'`` (not in the text):
    ``Q_dot = J_v^+ (p_d' - K E)``, which :func:`joint_rates` computes as Eq. (2.54) about the shifted
    target ``p_d + p_d' / K``, and then ``E' = -K E`` holds for the moving target too.
    """

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        target = np.asarray(path(t), float)
        if velocity is not None:
            target = target + np.asarray(velocity(t), float) / gain
        return closed_loop(arm, target, gain, redundancy, weight_exponent)(t, y)

    return rhs


def velocity_gram_min_ratio(arm: Arm, y: np.ndarray) -> float:
    """Smallest / largest eigenvalue of J_v J_v^T: full row rank of J_v when > 0."""
    p, _, R = arm.unpack(y)
    eig = np.linalg.eigvalsh(velocity_gram(p, R, arm.radii(p), arm.alpha))
    return float(eig[0] / eig[-1])


def leg_rates_commanded_and_geometric(arm: Arm, y: np.ndarray, target: np.ndarray, gain: float,
                                      relative_step: float = 1e-6, redundancy: str = "least_norm",
                                      weight_exponent: float = 4.0) -> tuple[np.ndarray, np.ndarray]:
    """The leg rates Eq. (2.54) commands, and the time derivative of Eq. (2.40)'s leg lengths along the motion.

    Eq. (2.48) treats the joint radii as fixed, while Eq. (2.44) changes each segment's radius with its length,
    so the two differ (errata). The derivative is a central difference of Eq. (2.40) along the integrated state
    rate, with the radii recomputed by Eq. (2.44) on both sides; the tip velocity is unaffected.
    """
    p, _, R = arm.unpack(y)
    weights = resolution_weights(arm, p, redundancy, weight_exponent)
    commanded = joint_rates(p, R, arm.radii(p), arm.alpha, target, gain, weights=weights).rates
    ydot = closed_loop(arm, target, gain, redundancy, weight_exponent)(0.0, y)
    h = relative_step / max(float(np.max(np.abs(ydot))), 1e-300)
    legs = []
    for sign in (1.0, -1.0):
        pp, _, RR = arm.unpack(y + sign * h * ydot)
        legs.append(leg_lengths(pp, RR, arm.radii(pp), arm.alpha))
    return commanded, (legs[0] - legs[1]) / (2 * h)


def leg_rate_mismatch(arm: Arm, y: np.ndarray, target: np.ndarray, gain: float, redundancy: str = "least_norm",
                      weight_exponent: float = 4.0) -> float:
    """||d/dt Eq. (2.40) legs - commanded Eq. (2.54) rates|| / ||commanded|| over all 6N legs (errata)."""
    commanded, geometric = leg_rates_commanded_and_geometric(arm, y, target, gain, redundancy=redundancy,
                                                             weight_exponent=weight_exponent)
    return float(np.linalg.norm(geometric - commanded) / np.linalg.norm(commanded))


def consecutive_length_ratio_min(lengths: np.ndarray) -> float:
    """Smallest ||p_(i+1)|| / ||p_i|| over the segments (and samples): > 1 when the lengths increase from
    base to tip (Sec. 2.2.3); 1 for equal segments; nan for a single segment."""
    lengths = np.atleast_2d(lengths)
    if lengths.shape[1] < 2:
        return float("nan")
    return float(np.min(lengths[:, 1:] / lengths[:, :-1]))


def arclength_resample(points: np.ndarray, step: float) -> np.ndarray:
    """Points along a polyline at equal arc-length steps (the end point included)."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    grid = np.append(np.arange(0.0, s[-1], step), s[-1])
    return np.column_stack([np.interp(grid, s, points[:, k]) for k in range(points.shape[1])])


def distance_to_polyline(samples: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Distance of each sample to the polyline through ``vertices``."""
    a, b = vertices[:-1], vertices[1:]
    ab = b - a
    rel = samples[:, None, :] - a[None]
    u = np.clip(np.einsum("sij,ij->si", rel, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    nearest = a[None] + u[..., None] * ab[None]
    return np.linalg.norm(samples[:, None, :] - nearest, axis=2).min(axis=1)


def curve_of(name_or_curve: str | Curve) -> Curve:
    """The reference curve: one of the five by name (Eq. 2.63-2.67) or any :data:`Curve` as it is."""
    if callable(name_or_curve):
        return name_or_curve
    return lambda t: reference(name_or_curve, t)


def tracking_rmse(tip_path: np.ndarray, name: str | Curve, points: np.ndarray, step: float) -> dict[str, float]:
    """RMSE of the tip path against the reference, sampled uniformly in arc length along the path.

    ``rmse_m``: distance to the exact curve of Eq. (2.63)-(2.67) (or the :data:`Curve` given);
    ``rmse_polyline_m``: distance to the polyline through the m points of P (the primary reading of the
    RMSE's reference, errata: Figs 2.12b-2.15c plot the 21 points); ``max_deviation_m`` is to the curve.
    """
    samples = arclength_resample(tip_path, step)
    curve = np.asarray(curve_of(name)(np.linspace(0.0, 1.0, CURVE_SAMPLES)), float)
    d_curve, _ = cKDTree(curve).query(samples)
    d_poly = distance_to_polyline(samples, points)
    return {"rmse_m": float(np.sqrt(np.mean(d_curve**2))), "rmse_polyline_m": float(np.sqrt(np.mean(d_poly**2))),
            "max_deviation_m": float(d_curve.max())}


def switching_chord_path(start: np.ndarray, points: np.ndarray, gamma: float) -> np.ndarray:
    """The tip path that Eq. (2.60) prescribes for the switching tracker of Eq. (2.58), from geometry alone.

    Between switches ``E(t) = E(t_i) e^(-K (t - t_i))``: the tip runs along the straight chord
    to point i and switches where it enters the ball B(p_i, gamma); a point whose ball already
    holds the tip is skipped. Returns the vertices [start, entry into B(p_1), ..., entry into B(p_m)];
    no arm, gain or alpha enters.
    """
    require_positive("gamma", gamma)
    vertices = [np.asarray(start, dtype=float)]
    for point in np.asarray(points, dtype=float):
        offset = vertices[-1] - point
        distance = float(np.linalg.norm(offset))
        if distance > gamma:
            vertices.append(point + gamma * offset / distance)
    return np.array(vertices)


def chord_rmse_percent(name: str, m: int, gamma: float, initial_length: float = 5.0, step: float = 0.005,
                       reference: str = "polyline") -> float:
    """RMSE of :func:`switching_chord_path` from the vertical start, in % of the initial length.

    Measured like :func:`tracking_rmse` on a run: from the entry into the first ball on, distance to the
    polyline of P (``reference="polyline"``, primary) or to the curve (``"curve"``).
    """
    points = target_points(name, m)
    path = switching_chord_path(np.array([0.0, 0.0, initial_length]), points, gamma)
    rmse = tracking_rmse(path[1:], name, points, step)
    return 100 * rmse[_RMSE_KEY[reference]] / initial_length


_RMSE_KEY = {"polyline": "rmse_polyline_m", "curve": "rmse_m"}


def simulate_tracking(settings: TrackingSettings, curve: Curve | None = None) -> SimulationResult:
    """Eq. (2.58): drive the tip into the gamma-ball of each point of P in turn (Figs 2.12-2.15).

    P (Eq. 2.57) holds the m points of the reference at t = 0, 1/(m-1), ..., 1: the settings'
    ``trajectory`` (Eq. 2.63-2.67), or ``curve``, any :data:`Curve` of one's own, when given (the
    metrics' ``trajectory`` is then the curve's ``__name__``). Each interval is integrated until the
    tip enters the ball (dwell time Eq. 2.62), a segment collapses, or ``max_dwell_factor`` x T_i.
    """
    gain, gamma = settings.gain, settings.gamma_m
    arm, y = initial_state(settings)
    if curve is None:
        points = target_points(settings.trajectory, settings.n_points)
    else:
        points = np.asarray(curve(np.linspace(0.0, 1.0, settings.n_points)), float)
        if points.shape != (settings.n_points, 3) or not np.all(np.isfinite(points)):
            raise ParameterError(f"curve must map t of shape ({settings.n_points},) to finite positions of shape "
                                 f"({settings.n_points}, 3), got {points.shape}")
    t_now = 0.0
    switch_times, dwell, dwell_predicted = [0.0], [], []
    failures, singular = 0, ""
    sample_t, sample_y, sample_index = [], [], []
    loop_dev = 0.0
    m = settings.samples_per_interval
    for index, point in enumerate(points):
        e_start_vec = arm.tip(y)[:3, 3] - point
        e_start = float(np.linalg.norm(e_start_vec))
        if e_start <= gamma:  # already inside: Eq. (2.58) switches at once
            dwell.append(0.0)
            dwell_predicted.append(0.0)
            switch_times.append(t_now)
            continue
        predicted = -np.log(gamma / e_start) / gain                    # Eq. (2.62)

        def inside(_t: float, yy: np.ndarray, point: np.ndarray = point) -> float:
            return float(np.linalg.norm(arm.tip(yy)[:3, 3] - point) - gamma)

        def collapse(_t: float, yy: np.ndarray) -> float:
            return collapse_margin(arm.unpack(yy)[0], arm.initial_axial)

        inside.terminal = collapse.terminal = True
        inside.direction = collapse.direction = -1.0
        try:
            sol = solve_ivp(closed_loop(arm, point, gain, settings.redundancy, settings.weight_exponent),
                            (t_now, t_now + settings.max_dwell_factor * predicted), y,
                            method="DOP853", events=[inside, collapse], dense_output=True,
                            rtol=settings.integrator.rtol, atol=settings.integrator.atol)
        except SingularJacobianError as error:
            singular = f"point {index}: {error}"
            break
        collapsed = sol.status == 1 and len(sol.t_events[1]) > 0
        if collapsed:
            t_end, y_end = float(sol.t_events[1][0]), sol.y_events[1][0]
            p_end = arm.unpack(y_end)[0]
            i = int(np.argmin(p_end[:, 2] / arm.initial_axial))
            singular = (f"point {index}: segment {i + 1} collapsed onto its base at t = {t_end:.4g} s (axial extent "
                        f"{COLLAPSE_FRACTION:g} of its initial length); its Jacobian (Eq. 2.48) is singular there")
        elif sol.status == 1:
            t_end, y_end = float(sol.t_events[0][0]), sol.y_events[0][0]
        else:
            failures += 1
            t_end, y_end = float(sol.t[-1]), sol.y[:, -1]
        tau = -np.log(1 - np.arange(m) / m * (1 - gamma / e_start)) / gain
        tau = tau[tau < t_end - t_now]
        ys = sol.sol(t_now + tau)
        for k, dt in enumerate(tau):                                   # Eq. (2.60)
            e = arm.tip(ys[:, k])[:3, 3] - point
            loop_dev = max(loop_dev, float(np.linalg.norm(e - e_start_vec * np.exp(-gain * dt))) / e_start)
        sample_t.append(t_now + tau)
        sample_y.append(ys)
        sample_index += [index] * len(tau)
        t_now, y = t_end, y_end
        if collapsed:
            break
        dwell.append(t_end - sample_t[-1][0])
        dwell_predicted.append(predicted)
        switch_times.append(t_now)
    sample_t.append(np.array([t_now]))
    sample_y.append(y[:, None])
    sample_index.append(len(dwell) - 1 if dwell else 0)
    return _tracking_result(settings, arm, points, np.concatenate(sample_t), np.hstack(sample_y),
                            np.array(sample_index), np.array(switch_times), np.array(dwell), np.array(dwell_predicted),
                            failures, singular, loop_dev, curve)


def _tracking_result(settings: TrackingSettings, arm: Arm, points: np.ndarray, t: np.ndarray, Y: np.ndarray,
                     target_index: np.ndarray, switch_times: np.ndarray, dwell: np.ndarray, dwell_predicted: np.ndarray,
                     failures: int, singular: str, loop_dev: float, curve: Curve | None = None) -> SimulationResult:
    name = settings.trajectory if curve is None else getattr(curve, "__name__", "custom")
    shape = curve_of(settings.trajectory if curve is None else curve)
    n, count = arm.n, len(t)
    origins = np.empty((count, n + 1, 3))
    normals = np.empty((count, 3))
    lengths, radii = np.empty((count, n)), np.empty((count, n))
    twists = np.empty((count, n))
    legs = np.empty((count, n, 6))
    axial = np.empty((count, n))
    for k in range(count):
        p, q, R = arm.unpack(Y[:, k])
        frames = frames_from_base(p, R)
        origins[k] = frames[:, :3, 3]
        normals[k] = frames[-1, :3, 2]
        lengths[k] = np.linalg.norm(p, axis=1)
        radii[k] = arm.radii(p)
        twists[k] = twist_angles(q)
        legs[k] = leg_lengths(p, R, radii[k], arm.alpha)              # Eq. (2.40)
        axial[k] = p[:, 2]
    tip = origins[:, -1]
    volumes = segment_volume(lengths, radii, arm.alpha)               # Eq. (2.43)
    total = lengths.sum(axis=1)
    bending = np.degrees(np.arccos(np.clip(normals[:, 2], -1.0, 1.0)))
    reached = len(dwell) == len(points) and not singular
    tracking = t >= switch_times[1] if len(switch_times) > 1 else np.zeros(count, bool)
    path = tip[tracking] if tracking.sum() >= 2 else tip
    rmse = tracking_rmse(path, shape, points, settings.rmse_step_m)
    primary = _RMSE_KEY[settings.rmse_reference]
    valid = dwell_predicted > 0
    snapshot_times = np.linspace(0.0, t[-1], settings.snapshot_count)
    snapshot_index = np.array([int(np.argmin(np.abs(t - s))) for s in snapshot_times])
    probe = np.unique(np.linspace(0, count - 1, 40).astype(int))
    gram = [velocity_gram_min_ratio(arm, Y[:, k]) for k in probe] if not singular else [0.0]
    moving = [k for k in probe if np.linalg.norm(tip[k] - points[target_index[k]]) > settings.gamma_m]
    mismatch = []
    for k in moving:
        try:
            mismatch.append(leg_rate_mismatch(arm, Y[:, k], points[target_index[k]], settings.gain,
                                              settings.redundancy, settings.weight_exponent))
        except SingularJacobianError:  # the sample where a segment collapsed
            continue
    initial = settings.initial_length_m
    metrics = {
        "trajectory": name,
        "n_segments": n,
        "alpha_reading": settings.alpha_reading,
        "redundancy": settings.redundancy,
        "rmse_reference": settings.rmse_reference,
        # Two radius ratios, both called alpha in Sec. 2.2.3 (errata; the config's `alpha` is one of them, as its
        # `alpha_reading` says): r_b,i / r_a,i of every segment (Eq. 2.42), the one the model runs with, and the
        # whole arm's tip / base radius r_b,N / r_a,1 at the start. Under arm_taper the segments share their
        # platforms, so the taper is alpha_per_segment ** N (0.889 ** 20 = 0.095); under per_segment every
        # segment starts at the base radius, so the two are equal (0.095).
        "alpha_per_segment": float(arm.alpha),
        "alpha_arm_taper": float(arm.alpha * radii[0, -1] / radii[0, 0]),
        "segment_volume_m3": float(arm.volumes[0]),
        "segment_volume_max_m3": float(arm.volumes.max()),
        "points_reached": int(len(dwell)),
        "all_points_reached": bool(reached),
        "switch_failures": int(failures),
        "singular": singular or "none",
        "total_time_s": float(t[-1]),
        "closed_loop_max_rel_deviation": loop_dev,
        "dwell_max_rel_error": float(np.max(np.abs(dwell[valid] - dwell_predicted[valid]) / dwell_predicted[valid]))
        if valid.any() else None,
        "volume_max_rel_deviation": float(np.max(np.abs(volumes / arm.volumes - 1.0))),
        "initial_length_m": initial,
        "rmse_cm": 100 * rmse[primary],                                  # against settings.rmse_reference
        "rmse_curve_cm": 100 * rmse["rmse_m"],
        "rmse_polyline_cm": 100 * rmse["rmse_polyline_m"],
        "max_deviation_cm": 100 * rmse["max_deviation_m"],
        "rmse_percent_of_length": 100 * rmse[primary] / initial,
        "rmse_curve_percent_of_length": 100 * rmse["rmse_m"] / initial,
        "rmse_polyline_percent_of_length": 100 * rmse["rmse_polyline_m"] / initial,
        "rmse_per_mean_segment_length": rmse[primary] / (initial / n),  # the captions' numbers if 5 m were N units
        "elongation_fraction": float(total.max() / initial - 1.0),
        "shortening_fraction": float(1.0 - total.min() / initial),
        "segment_elongation_max": float(np.max(lengths / lengths[0] - 1.0)),
        "segment_shortening_max": float(np.max(1.0 - lengths / lengths[0])),
        "bending_max_deg": float(bending.max()),
        "twist_max_deg": float(np.degrees(np.abs(twists).max())),
        "total_twist_max_deg": float(np.degrees(np.abs(twists.sum(axis=1)).max())),
        "length_ratio_min_initial": consecutive_length_ratio_min(lengths[0]),
        "length_ratio_min": consecutive_length_ratio_min(lengths),
        "leg_rate_mismatch_max_rel": float(max(mismatch)) if mismatch else float("nan"),
        "min_axial_extent_m": float(axial.min()),
        "min_leg_length_m": float(legs.min()),
        "jv_min_eig_ratio": float(min(gram)),
        "jv_full_rank": bool(min(gram) > 1e-12),
    }
    arrays = {
        "t": t, "tip": tip, "target_index": target_index, "points": points, "switch_times": switch_times,
        "dwell": dwell, "dwell_predicted": dwell_predicted, "lengths": lengths, "radii": radii, "volumes": volumes,
        "initial_volumes": arm.volumes,
        "twist": twists, "bending_deg": bending, "total_length": total, "legs": legs,
        "snapshot_index": snapshot_index, "snapshot_origins": origins[snapshot_index],
        "snapshot_radii": radii[snapshot_index], "state": Y.T,
        "reference": np.asarray(shape(np.linspace(0.0, 1.0, 400)), float),
    }
    rows = pd.DataFrame({
        "t": np.repeat(t, n), "agent": np.tile([f"segment_{i + 1}" for i in range(n)], count),
        "x": origins[:, 1:, 0].ravel(), "y": origins[:, 1:, 1].ravel(), "z": origins[:, 1:, 2].ravel(),
        "theta": twists.ravel(),
    })
    return SimulationResult(arrays, metrics, rows)


def run_is_effective(metrics: dict, threshold_percent: float) -> bool:
    """Tracking is effective when every point is reached in time, J_v keeps full rank, no
    segment folds over its base, and the RMSE stays within ``threshold_percent`` of the length."""
    return bool(metrics["all_points_reached"] and metrics["switch_failures"] == 0 and metrics["singular"] == "none"
                and metrics["min_axial_extent_m"] > 0 and metrics["rmse_percent_of_length"] <= threshold_percent)


READING_KEYS = ("rmse_cm", "rmse_percent_of_length", "rmse_per_mean_segment_length", "points_reached",
                "twist_max_deg", "bending_max_deg", "elongation_fraction", "shortening_fraction",
                "segment_shortening_max", "length_ratio_min_initial", "length_ratio_min", "leg_rate_mismatch_max_rel")


def _plain(value):
    """numpy scalars as plain Python numbers (for metrics.json)."""
    return value.item() if isinstance(value, np.generic) else value


def largest_ineffective_n(effective: dict[int, bool]) -> int:
    """The largest N of the grid at which tracking is not effective on every reference (0 when every N is).

    Sec. 2.2.3's threshold holds on the grid (5, 10, 15, 20, 30) when this is 10: N = 10 fails, 15 and above work.
    """
    bad = [n for n, ok in effective.items() if not ok]
    return int(max(bad)) if bad else 0


def simulate_sweep(settings: SweepSettings) -> SimulationResult:
    """Every reference for every (alpha reading, N) of the lists: RMSE and effectiveness (Sec. 2.2.3).

    ``largest_ineffective_n`` is computed for the first reading of the list."""
    rows = []
    for reading, value in progress.each("readings", settings.readings):   # on stderr under `mamp run`
        for n in progress.each("segment counts", settings.n_segments_list):
            for name in settings.trajectories:
                metrics = simulate_tracking(with_segments(settings.tracking, n, name, reading, value)).metrics
                row = {"N": n, "alpha_reading": reading, "alpha_value": value,
                       "alpha_per_segment": metrics["alpha_per_segment"], "alpha_arm_taper": metrics["alpha_arm_taper"],
                       "trajectory": name, "rmse_cm": metrics["rmse_cm"],
                       "rmse_percent": metrics["rmse_percent_of_length"],
                       "points_reached": metrics["points_reached"],
                       "switch_failures": metrics["switch_failures"], "singular": metrics["singular"] != "none",
                       "min_axial_extent_m": metrics["min_axial_extent_m"],
                       "effective": run_is_effective(metrics, settings.effective_rmse_percent)}
                row.update({key: metrics[key] for key in READING_KEYS if key not in row})
                rows.append(row)
    table = pd.DataFrame(rows)
    first_reading, first_value = settings.readings[0]
    first = table[(table["alpha_reading"] == first_reading) & (table["alpha_value"] == first_value)]
    per_n = first.groupby("N")["effective"].all()
    ns = sorted(per_n.index)
    metrics = {"largest_ineffective_n": largest_ineffective_n(per_n.to_dict()), "runs": len(table),
               "effective_runs": int(table["effective"].sum())}
    for n in ns:
        metrics[f"effective_at_{n}"] = bool(per_n[n])
    for (reading, value, n), group in table.groupby(["alpha_reading", "alpha_value", "N"]):
        metrics[f"effective_runs_{reading}_{value:g}_n_{n}"] = int(group["effective"].sum())
    for record in rows:   # every run's metrics, for the alternative readings beside the claims
        label = f"{record['alpha_reading']}_{record['alpha_value']:g}_n{record['N']}_{record['trajectory']}"
        for key in READING_KEYS:
            metrics[f"{key}_{label}"] = _plain(record[key])
    text = ("trajectory", "alpha_reading")
    arrays = {col: table[col].to_numpy() for col in table.columns if col not in text}
    for col in text:
        arrays[col] = table[col].to_numpy().astype(str)
    return SimulationResult(arrays, metrics)


def timing_state(n: int, settings: TimingSettings
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, np.ndarray, np.ndarray | None]:
    """A seeded bent arm of N segments, a target near its tip, and the weights of the settings' redundancy
    resolution there (None for Eq. 2.54; the bent segments are lower than their initial heights), for timing."""
    lengths, _, alpha, volumes = initial_arm(n, settings.base_radius_m, settings.initial_length_m, settings.alpha,
                                             settings.alpha_reading)
    rng = np.random.default_rng(settings.seed + n)
    w = rng.normal(size=(n, 3))
    w *= np.radians(settings.bend_deg) / np.linalg.norm(w, axis=1, keepdims=True)
    R = rotation_exp(w)
    p = lengths[:, None] * (rotation_exp(w / 2) @ np.array([0.0, 0.0, 1.0]))
    radii = isovolumetric_radius(volumes, np.linalg.norm(p, axis=1), alpha)
    target = frames_from_base(p, R)[-1][:3, 3] + np.array([0.1, -0.1, 0.1])
    weights = None if require_redundancy(settings.redundancy) == "least_norm" else \
        limit_weights(p[:, 2], lengths, settings.weight_exponent)
    return p, R, radii, alpha, target, weights


PAPER_TABLE_2_1_MS = {10: 32.14, 15: 77.48, 20: 91.17, 25: 135.84, 30: 192.66}


def loglog_slope(n: np.ndarray, times: np.ndarray) -> float:
    """Least-squares exponent b of times ~ a N^b."""
    return float(np.polyfit(np.log(n), np.log(times), 1)[0])


def shape_scaled(ours: np.ndarray, paper: np.ndarray) -> np.ndarray:
    """Our times times the one factor that matches the paper's geometric mean: the growth shape on the paper's scale.

    Absolute times depend on the machine and the language; only their growth with N is compared (Table 2.1).
    """
    ours, paper = np.asarray(ours, float), np.asarray(paper, float)
    return ours * np.exp(np.mean(np.log(paper) - np.log(ours)))


def simulate_timing(settings: TimingSettings) -> SimulationResult:
    """Table 2.1: time per controller step, O(N) solve and dense baseline, in the same process (both with the
    settings' redundancy resolution: Eq. 2.54, or the weighted least norm with the weights of the timed state)."""
    rows = []
    for n in settings.n_segments_list:
        p, R, radii, alpha, target, w = timing_state(n, settings)
        fast = joint_rates(p, R, radii, alpha, target, settings.gain, weights=w).rates
        dense = joint_rates_dense(p, R, radii, alpha, target, settings.gain, weights=w)
        agreement = float(np.max(np.abs(fast - dense)) / np.max(np.abs(dense)))
        repeats = settings.repeats if n < settings.large_n else settings.large_repeats
        number = max(1, settings.calls_per_sample if n < settings.large_n else 1)
        t_fast = time_per_call(lambda: joint_rates(p, R, radii, alpha, target, settings.gain, weights=w), repeats,
                               number) * 1e3
        t_dense = time_per_call(lambda: joint_rates_dense(p, R, radii, alpha, target, settings.gain, weights=w),
                                repeats, number) * 1e3
        rows.append({"N": n, "fast_median_ms": np.median(t_fast), "fast_q25_ms": np.percentile(t_fast, 25),
                     "fast_q75_ms": np.percentile(t_fast, 75), "dense_median_ms": np.median(t_dense),
                     "dense_q25_ms": np.percentile(t_dense, 25), "dense_q75_ms": np.percentile(t_dense, 75),
                     "samples": repeats, "calls_per_sample": number, "agreement_max_rel": agreement,
                     "paper_ms": PAPER_TABLE_2_1_MS.get(n, np.nan)})
    table = pd.DataFrame(rows)
    arrays = {col: table[col].to_numpy() for col in table.columns}
    large = table[table["N"] >= 100]
    slope = float(np.polyfit(np.log(large["N"]), np.log(large["fast_median_ms"]), 1)[0]) if len(large) >= 2 else None
    dense_slope = float(np.polyfit(np.log(large["N"]), np.log(large["dense_median_ms"]), 1)[0]) \
        if len(large) >= 2 else None
    metrics = {"loglog_slope_fast_n_ge_100": slope, "loglog_slope_dense_n_ge_100": dense_slope,
               "agreement_max_rel": float(table["agreement_max_rel"].max()), "n_max": int(table["N"].max())}
    paper_rows = table[table["N"].isin(list(PAPER_TABLE_2_1_MS))]
    if len(paper_rows) >= 2:
        paper = paper_rows["N"].map(PAPER_TABLE_2_1_MS).to_numpy(float)
        for name in ("fast", "dense"):
            ours = paper_rows[f"{name}_median_ms"].to_numpy(float)
            metrics[f"loglog_slope_{name}_table_2_1"] = loglog_slope(paper_rows["N"].to_numpy(float), ours)
            for n, value in zip(paper_rows["N"], shape_scaled(ours, paper)):
                metrics[f"{name}_shape_ms_at_{int(n)}"] = float(value)
        metrics["loglog_slope_paper_table_2_1"] = loglog_slope(paper_rows["N"].to_numpy(float), paper)
    for row in rows:
        n = row["N"]
        metrics[f"fast_ms_at_{n}"] = float(row["fast_median_ms"])
        metrics[f"dense_ms_at_{n}"] = float(row["dense_median_ms"])
        metrics[f"speedup_vs_dense_at_{n}"] = float(row["dense_median_ms"] / row["fast_median_ms"])
        if n in PAPER_TABLE_2_1_MS:
            metrics[f"speedup_vs_paper_at_{n}"] = float(PAPER_TABLE_2_1_MS[n] / row["fast_median_ms"])
    return SimulationResult(arrays, metrics)
