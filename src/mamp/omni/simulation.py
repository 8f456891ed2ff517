"""Simulations of Sec. 3.1.3: tracking with disturbance and noise, the LMI designs, the
grid of readings, and the wheel-level pipeline. Pure functions: settings in, results out.

The closed loop ``X' = A X + B_p (u + d)`` with ``u = -G (X + n - X_r) + F x_r''``
(measured state ``X + n``, Eq. 3.6 and 3.19) is linear time-invariant with known
inputs; it is integrated exactly for inputs that are linear between samples
(first-order hold through one matrix exponential), so stiff high-gain designs cost
nothing and the error is only that of the input interpolation.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from mamp.omni import lmi, windows
from mamp.omni.controllers import control, feedforward_matrix
from mamp.omni.model import (
    Reference,
    disturbance,
    mass_matrix,
    noise,
    plant_matrices,
    pose_noise_bound,
    rotation,
    tracking_realization,
    weighted_error_realization,
    wheel_jacobian,
)
from mamp.omni.settings import WINDOWS, LMISettings, Reading, ReadingsSettings, TrackingSettings, WheelSettings
from mamp.repro.errors import ParameterError
from mamp.repro.results import SimulationResult

CONTROLLERS = ("classical", "hinf_eq_3_20", "hinf_own")


def foh_discretization(a: np.ndarray, g: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``Phi, Gamma0, Gamma1`` with ``X1 = Phi X0 + Gamma0 w0 + Gamma1 (w1 - w0)`` exact for linear w."""
    n, m = a.shape[0], g.shape[1]
    big = np.zeros((n + 2 * m, n + 2 * m))
    big[:n, :n] = a
    big[:n, n:n + m] = g
    big[n:n + m, n + m:] = np.eye(m) / h
    e = expm(big * h)
    return e[:n, :n], e[:n, n:n + m], e[:n, n + m:]


def initial_state(kind: str, reference: Reference) -> np.ndarray:
    """At rest at the origin, or on the reference with its twist at t = 0."""
    if kind == "origin":
        return np.zeros(6)
    pose, twist, _ = reference(np.array(0.0))
    return np.concatenate([pose, twist])


def simulate_loop(gain: np.ndarray, reading: Reading, wheel_distance: float, reference: Reference,
                  duration: float, dt: float) -> dict[str, np.ndarray]:
    """One closed-loop run; returns t, the true state X, the reference, the noise, the control, and the
    approach data of the on-trajectory window: ``a_cl = A - B_p G`` and the initial offset ``E(0) = X(0) - X_r(0)``."""
    m = mass_matrix(reading.mass_kg, wheel_distance)
    a, bp = plant_matrices(m)
    ff = feedforward_matrix(reading.feedforward, m)
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    pose_r, twist_r, accel_r = reference(t)
    x_ref = np.hstack([pose_r, twist_r])
    n = noise(t)
    w = np.hstack([x_ref, n, accel_r, disturbance(t)])
    g = bp @ np.hstack([gain, -gain, ff, np.eye(3)])
    phi, gamma0, gamma1 = foh_discretization(a - bp @ gain, g, dt)
    x = np.empty((t.size, 6))
    x[0] = initial_state(reading.initial_state, reference)
    drive = w[:-1] @ gamma0.T + (w[1:] - w[:-1]) @ gamma1.T
    for k in range(t.size - 1):
        x[k + 1] = phi @ x[k] + drive[k]
    measured = x + n
    u = control(gain, measured[:, :3] - pose_r, measured[:, 3:] - twist_r, accel_r, ff)
    return {"t": t, "x": x, "x_ref": x_ref, "noise": n, "u": u, "a_cl": a - bp @ gain, "offset": x[0] - x_ref[0]}


def error_norms(run: dict[str, np.ndarray], signal: str) -> tuple[np.ndarray, np.ndarray]:
    """``||e(t)||`` and ``||e'(t)||`` from the true or the measured state.

    ``measured``: Eq. (3.10)-(3.11), e and e' between the *measured* pose and twist ``X + n`` (Eq. 3.6,
    ``y_2 = n + y_p``; Eq. 3.19) and the reference, the errors the controller acts on; ``true``: between the
    true state and the reference (the performance output ``z_1`` of Eq. 3.6).
    """
    if signal not in ("true", "measured"):
        raise ParameterError(f"error signal must be 'true' or 'measured', got {signal!r}")
    x = run["x"] + (run["noise"] if signal == "measured" else 0.0)
    error = x - run["x_ref"]
    return np.linalg.norm(error[:, :3], axis=1), np.linalg.norm(error[:, 3:], axis=1)


def window_mask(t: np.ndarray, window: str, period: float, signals: tuple[np.ndarray, ...],
                settle_fraction: float, approach: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The cycle over which the maxima are taken (Sec. 3.1.3, "one complete cycle ... after the
    initial transient").

    ``settled``: the first whole cycle after the per-cycle maxima of ``signals`` (the pose and
    twist error norms of this run) stop decreasing by more than ``settle_fraction``
    (:func:`mamp.omni.windows.settled_cycle`); ``second_cycle``: ``[T, 2T]``; ``last_cycle``:
    the last ``T`` of the run; ``on_trajectory``: the first whole cycle after the run's approach
    ``exp(A_cl t) E(0)``, ``approach = (A_cl, E(0))``, has its pose part at or below the pose noise
    bound of Eq. 3.19 for good (:func:`mamp.omni.windows.on_trajectory_cycle`, issue 26).
    """
    if window == "on_trajectory":
        if approach is None:
            raise ParameterError("the on_trajectory window needs the run's approach (A_cl, E(0))")
        a_cl, offset = approach
        return windows.cycle_mask(t, windows.on_trajectory_cycle(t, a_cl, offset, pose_noise_bound(), period), period)
    if window == "settled":
        return windows.cycle_mask(t, windows.settled_cycle(t, signals, period, settle_fraction), period)
    if window == "second_cycle":
        return (t >= period) & (t <= 2 * period)
    if window == "last_cycle":
        return t >= t[-1] - period
    raise ValueError(f"unknown window {window!r}")


def window_maxima(t: np.ndarray, pose: np.ndarray, twist: np.ndarray, window: str, period: float,
                  settle_fraction: float, approach: tuple[np.ndarray, np.ndarray] | None = None) -> dict[str, float]:
    """Maxima of both norms over the window, where the pose maximum falls, and the window's ends.

    NaN everywhere when the run has no settled (or on-trajectory) cycle (the metric is then missing,
    never replaced by another cycle); a bad argument (ParameterError) is raised.
    """
    try:
        mask = window_mask(t, window, period, (pose, twist), settle_fraction, approach)
    except ParameterError:
        raise
    except ValueError:
        return dict.fromkeys(("pose_max", "twist_max", "pose_argmax_s", "window_start_s", "window_end_s"), float("nan"))
    return {"pose_max": float(pose[mask].max()), "twist_max": float(twist[mask].max()),
            "pose_argmax_s": float(t[mask][np.argmax(pose[mask])]),
            "window_start_s": float(t[mask][0]), "window_end_s": float(t[mask][-1])}


def own_gain(settings_design, robot) -> lmi.HinfDesign:
    """Our H-infinity gain: the literal problem backed off to factor x gamma*, smallest gain."""
    sys = tracking_realization(mass_matrix(robot.mass_kg, robot.wheel_distance_m))
    optimum = lmi.minimum_gamma(sys, "literal", settings_design.margin, settings_design.p_floor)
    return lmi.bounded_gain(sys, settings_design.backoff_factor * optimum.gamma, "literal, backed off",
                            settings_design.margin)


def controller_gains(settings: TrackingSettings) -> dict[str, np.ndarray]:
    design = own_gain(settings.design, settings.robot)
    return {"classical": settings.gains.classical(), "hinf_eq_3_20": settings.gains.eq_3_20(),
            "hinf_own": -design.gain}


def simulate_tracking(settings: TrackingSettings) -> SimulationResult:
    """Figs 3.3-3.6: every controller on one reference in the primary reading."""
    reference = Reference(settings.reference)
    arrays: dict[str, np.ndarray] = {}
    metrics: dict[str, float | str] = {"reference": settings.reference}
    rows = []
    for name, gain in controller_gains(settings).items():
        run = simulate_loop(gain, settings.reading, settings.robot.wheel_distance_m, reference,
                            settings.duration_s, settings.dt_s)
        arrays["t"] = run["t"]
        arrays["x_ref"] = run["x_ref"]
        arrays[f"{name}_x"] = run["x"]
        arrays[f"{name}_u"] = run["u"]
        arrays[f"{name}_gain"] = gain
        for signal in ("true", "measured"):
            pose, twist = error_norms(run, signal)
            arrays[f"{name}_pose_error_{signal}"] = pose
            arrays[f"{name}_twist_error_{signal}"] = twist
            for window in WINDOWS:
                found = window_maxima(run["t"], pose, twist, window, reference.period_s, settings.settle_fraction,
                                      (run["a_cl"], run["offset"]))
                for quantity, value in found.items():
                    metrics[f"{name}_{quantity}_{signal}_{window}"] = value
            for quantity, values in (("pose", pose), ("twist", twist)):
                for k, value in enumerate(windows.cycle_maxima(run["t"], values, reference.period_s)):
                    metrics[f"{name}_{quantity}_cycle_{k}_max_{signal}"] = float(value)
        key = f"{settings.error_signal}_{settings.window}"
        metrics[f"{name}_pose_max"] = metrics[f"{name}_pose_max_{key}"]
        metrics[f"{name}_twist_max"] = metrics[f"{name}_twist_max_{key}"]
        metrics[f"{name}_pose_argmax_s"] = metrics[f"{name}_pose_argmax_s_{key}"]
        metrics[f"{name}_window_start_s"] = metrics[f"{name}_window_start_s_{key}"]
        metrics[f"{name}_window_end_s"] = metrics[f"{name}_window_end_s_{key}"]
        rows.append(pd.DataFrame({"t": run["t"], "agent": name, "x": run["x"][:, 0], "y": run["x"][:, 1],
                                  "theta": run["x"][:, 2]}))
    metrics["window"] = settings.window
    metrics["error_signal"] = settings.error_signal
    metrics["hinf_lowers_max_pose_error"] = bool(metrics["hinf_eq_3_20_pose_max"] < metrics["classical_pose_max"])
    return SimulationResult(arrays, metrics, pd.concat(rows, ignore_index=True))


def design_rows(settings: LMISettings) -> tuple[list[dict], dict[str, float]]:
    """Every formulation's gamma, gain and independent checks, and Eq. 3.20 under each."""
    m = mass_matrix(settings.robot.mass_kg, settings.robot.wheel_distance_m)
    d = settings.design
    literal_sys = tracking_realization(m)
    weighted_sys = weighted_error_realization(m, d.error_weight, d.control_weight)
    literal = lmi.minimum_gamma(literal_sys, "literal: min gamma", d.margin, d.p_floor)
    backed = lmi.bounded_gain(literal_sys, d.backoff_factor * literal.gamma, "literal: backed off", d.margin)
    weighted_opt = lmi.minimum_gamma(weighted_sys, "weighted: min gamma", d.margin, d.p_floor)
    weighted = lmi.bounded_gain(weighted_sys, d.backoff_factor * weighted_opt.gamma, "weighted: backed off", d.margin)
    # the author's own code (issue 27): the literal min-gamma LMI with the script's floor Y >= eta I, eta = 0.1
    author = lmi.minimum_gamma(literal_sys, "author's script: min gamma, P >= 0.1 I", d.margin, d.author_p_floor)
    rows = []
    for design, sys in ((literal, literal_sys), (backed, literal_sys), (weighted_opt, weighted_sys), (weighted, weighted_sys),
                        (author, literal_sys)):
        k = -design.gain
        rows.append({
            "formulation": design.name, "gamma (LMI)": design.gamma, "norm (sweep)": design.norm_sweep,
            "norm (Hamiltonian)": design.norm_hamiltonian, "max Re eig": design.max_real_eigenvalue,
            "||K||": float(np.linalg.norm(k, 2)), "K x,x": k[0, 0], "K x,x'": k[0, 3],
            "K phi,phi": k[2, 2], "K phi,phi'": k[2, 5], "solver status": design.status,
        })
    eq320 = settings.gains.eq_3_20()
    eq320_rows = {}
    for channels, label, sys, optimum in (("literal", "Eq. 3.20 in the literal channels", literal_sys, literal.gamma),
                                          ("weighted", "Eq. 3.20 in the weighted channels", weighted_sys, weighted_opt.gamma)):
        eig, sweep, ham = lmi.gain_norm_of(sys, -eq320)
        eq320_rows[channels] = {
            "formulation": label, "gamma (LMI)": optimum, "norm (sweep)": sweep, "norm (Hamiltonian)": ham,
            "max Re eig": eig, "||K||": float(np.linalg.norm(eq320, 2)), "K x,x": eq320[0, 0],
            "K x,x'": eq320[0, 3], "K phi,phi": eq320[2, 2], "K phi,phi'": eq320[2, 5],
            "solver status": "(given gain)"}
    rows.extend(eq320_rows.values())
    metrics = {
        "literal_gamma": literal.gamma, "literal_gain_norm": float(np.linalg.norm(literal.gain, 2)),
        "literal_p_min_eigenvalue": float(np.linalg.eigvalsh(literal.p).min()),
        "backed_gamma": backed.gamma, "backed_gain_norm": float(np.linalg.norm(backed.gain, 2)),
        "weighted_gamma": weighted.gamma, "weighted_optimal_gamma": weighted_opt.gamma,
        "eq_3_20_max_real_eigenvalue": eq320_rows["literal"]["max Re eig"],
        "eq_3_20_norm_literal": eq320_rows["literal"]["norm (sweep)"],
        "eq_3_20_over_literal_gamma": eq320_rows["literal"]["norm (sweep)"] / literal.gamma,
        "eq_3_20_norm_weighted": eq320_rows["weighted"]["norm (sweep)"],
        "author_gamma": author.gamma,
    }
    designs = {"literal_min": literal, "literal_backed": backed, "weighted_min": weighted_opt, "weighted_backed": weighted,
               "author_eta": author}
    for key, design in designs.items():
        metrics.update({f"{key}_{name}": value for name, value in gain_entries(-design.gain).items()})
    metrics["literal_dc_bound_ratio"] = dc_bound_ratio(-literal.gain, literal.gamma)
    metrics["literal_pose_gain_min_singular_value"] = float(np.linalg.svd(-literal.gain[:, :3], compute_uv=False).min())
    finite = [backed, weighted]
    metrics["lmi_bound_holds"] = bool(all(x.norm_sweep <= x.gamma * (1 + 1e-6) for x in finite + [literal, weighted_opt]))
    metrics["sweep_vs_hamiltonian_max_rel"] = float(max(abs(x.norm_sweep - x.norm_hamiltonian) / x.norm_hamiltonian
                                                        for x in finite))
    metrics["backed_gamma_tightness"] = float(max(abs(x.gamma - x.norm_sweep) / x.gamma for x in finite))
    metrics["designs_stable"] = bool(all(x.max_real_eigenvalue < 0 for x in finite + [literal, weighted_opt]))
    return rows, metrics


GAIN_ENTRIES = {"k_xx": (0, 0), "k_xxd": (0, 3), "k_yy": (1, 1), "k_yyd": (1, 4), "k_pp": (2, 2), "k_ppd": (2, 5)}


def gain_entries(k_hinf: np.ndarray) -> dict[str, float]:
    """The entries of ``K_Hinf`` (u = -K_Hinf [e; e'], Eq. 3.14) that Eq. 3.20 prints as nonzero."""
    entries = {name: float(k_hinf[i, j]) for name, (i, j) in GAIN_ENTRIES.items()}
    printed_zero = np.ones(k_hinf.shape, dtype=bool)
    for i, j in GAIN_ENTRIES.values():
        printed_zero[i, j] = False
    entries["k_zero_entries_max_abs"] = float(np.abs(k_hinf[printed_zero]).max())  # the 12 entries Eq. 3.20 prints as 0
    # the same, relative to the largest printed-nonzero entry: where a problem has no minimizer (the literal
    # LMI), the gain's size is wherever the solver stopped, and only the ratio is a property of the design
    entries["k_zero_entries_max_rel"] = entries["k_zero_entries_max_abs"] / float(np.abs(k_hinf[~printed_zero]).max())
    return entries


def dc_bound_ratio(k_hinf: np.ndarray, gamma: float) -> float:
    """``sigma_min(K_p) (gamma^2 - 1) / gamma`` for the literal channels of Eq. 3.7-3.8.

    At s = 0 the loop must cancel the disturbance (u = -d) with a pose error
    ``e = -K_p^-1 d``, so ``T(0) = [[I_6, [-K_p^-1; 0], 0], [0, -I_3, 0]]`` and, with
    ``a = 1 / sigma_min(K_p)``, ``||T||_inf >= sigma_max(T(0)) = a/2 + sqrt(1 + a^2/4)``.
    A gain certified at level ``gamma`` therefore has ``sigma_min(K_p) >= gamma / (gamma^2 - 1)``,
    which grows without bound as gamma -> 1: the ratio is >= 1 for every valid certificate.
    """
    sigma = float(np.linalg.svd(np.asarray(k_hinf)[:, :3], compute_uv=False).min())
    return sigma * (gamma * gamma - 1.0) / gamma


def simulate_lmi(settings: LMISettings) -> SimulationResult:
    rows, metrics = design_rows(settings)
    table = pd.DataFrame(rows)
    arrays = {column: table[column].to_numpy() for column in table.columns}
    return SimulationResult(arrays, metrics)


def simulate_readings(settings: ReadingsSettings) -> SimulationResult:
    """Every reading x reference x controller; maxima per error signal and window.

    The paper's maxima are then compared with the spread of the readings: for each paper
    value, the nearest reading value and the reading that gives it.
    """
    gains = {"classical": settings.gains.classical(), "hinf_eq_3_20": settings.gains.eq_3_20()}
    rows = []
    for mass, ff, init in itertools.product(settings.masses_kg, settings.feedforwards, settings.initial_states):
        reading = Reading(mass, ff, init)
        for ref_name in ("circle", "bowtie"):
            reference = Reference(ref_name)
            for controller, gain in gains.items():
                run = simulate_loop(gain, reading, settings.robot.wheel_distance_m, reference,
                                    settings.duration_s, settings.dt_s)
                for signal in settings.error_signals:
                    pose, twist = error_norms(run, signal)
                    for window in settings.windows:
                        found = window_maxima(run["t"], pose, twist, window, reference.period_s,
                                              settings.settle_fraction, (run["a_cl"], run["offset"]))
                        rows.append({"mass_kg": mass, "feedforward": ff, "initial_state": init, "error_signal": signal,
                                     "window": window, "reference": ref_name, "controller": controller,
                                     "pose_max": found["pose_max"], "twist_max": found["twist_max"]})
    table = pd.DataFrame(rows)
    keys = ["mass_kg", "feedforward", "initial_state", "error_signal", "window"]
    wide = table.pivot(index=keys, columns=["reference", "controller"], values=["pose_max", "twist_max"])
    wide.columns = [f"{ref}_{ctrl}_{'pose' if q == 'pose_max' else 'twist'}" for q, ref, ctrl in wide.columns]
    wide = wide.reset_index()
    metrics: dict[str, float | str | bool | None] = {"readings": len(wide)}
    primary = np.ones(len(wide), dtype=bool)
    for key, value in settings.primary.items():
        primary &= wide[key].to_numpy() == value
    if primary.sum() != 1:
        raise ValueError(f"the primary reading {dict(settings.primary)} matches {primary.sum()} rows of the grid")
    label = wide[keys].astype(str).agg("/".join, axis=1).to_numpy()
    slugs = [reading_slug(*row) for row in wide[keys].itertuples(index=False)]
    metrics["unsettled_runs"] = int(wide[list(settings.paper_maxima)].isna().to_numpy().sum())
    worst = np.zeros(len(wide))
    for name, paper in settings.paper_maxima.items():
        values = wide[name].to_numpy(dtype=float)
        nearest = int(np.nanargmin(np.abs(values - paper)))
        metrics[f"{name}_primary"] = float(values[primary][0])
        metrics[f"{name}_nearest"] = float(values[nearest])
        metrics[f"{name}_nearest_reading"] = label[nearest]
        metrics[f"{name}_min"] = float(np.nanmin(values))
        metrics[f"{name}_max"] = float(np.nanmax(values))
        for slug, value in zip(slugs, values):
            metrics[f"{name}__{slug}"] = float(value)
        worst = np.maximum(worst, np.abs(values - paper) / paper)
    best = int(np.nanargmin(worst))
    metrics["best_single_reading"] = label[best]
    metrics["best_single_reading_worst_rel_error"] = float(worst[best])
    advantage = np.minimum(wide["circle_classical_pose"] - wide["circle_hinf_eq_3_20_pose"],
                           wide["bowtie_classical_pose"] - wide["bowtie_hinf_eq_3_20_pose"]).to_numpy(dtype=float)
    metrics["hinf_pose_advantage_primary"] = float(advantage[primary][0])
    for slug, value in zip(slugs, advantage):
        metrics[f"hinf_pose_advantage__{slug}"] = float(value)
    complete = bool(np.all(np.isfinite(advantage)))
    metrics["hinf_pose_advantage_min"] = float(advantage.min()) if complete else None
    metrics["hinf_lowers_max_pose_in_every_reading"] = bool(advantage.min() > 0) if complete else None
    metrics["primary_reading"] = label[primary][0]
    wide["worst rel. error vs paper"] = worst
    arrays = {column: wide[column].to_numpy() for column in wide.columns}
    return SimulationResult(arrays, metrics)


def reading_slug(mass_kg: float, feedforward: str, initial_state: str, error_signal: str, window: str) -> str:
    """A metric-key name of one reading, e.g. ``m1_printed_origin_true_settled``."""
    return f"m{mass_kg:g}_{feedforward}_{initial_state}_{error_signal}_{window}"


def simulate_wheels(settings: WheelSettings) -> SimulationResult:
    """The experimental pipeline in simulation (Sec. 3.1.4), for the classical and Eq. 3.20 laws.

    The controller sees the pose integrated from wheel odometry (Eq. 3.21) and the twist
    from the wheel rates, both with the noise of Eq. 3.19; its wrench is turned into wheel
    torques with the *estimated* heading (Eq. 3.22) and back into the wrench the wheels
    apply with the true heading. The run is compared with the direct simulation.
    """
    s = settings.tracking
    reference = Reference(s.reference)
    mass = mass_matrix(s.reading.mass_kg, s.robot.wheel_distance_m)
    jac = wheel_jacobian(s.robot.wheel_radius_m, s.robot.wheel_distance_m)
    ff = feedforward_matrix(s.reading.feedforward, mass)
    arrays, metrics = {}, {}
    jac_inv, jac_t_inv = np.linalg.inv(jac), np.linalg.inv(jac.T)
    mass_inv = np.linalg.inv(mass)
    for name, gain in (("classical", s.gains.classical()), ("hinf_eq_3_20", s.gains.eq_3_20())):
        def rhs(t: float, y: np.ndarray, gain: np.ndarray = gain) -> np.ndarray:
            x, odo_pose = y[:6], y[6:]
            wheel_rates = jac_inv @ (rotation(x[2]).T @ x[3:])          # encoders: true wheel rates
            odo_twist = rotation(odo_pose[2]) @ (jac @ wheel_rates)      # Eq. (3.21)
            n = noise(t)
            pose_r, twist_r, accel_r = reference(t)
            error = np.concatenate([odo_pose + n[:3] - pose_r, odo_twist + n[3:] - twist_r])
            wrench = -gain @ error + ff @ accel_r                         # Eq. (3.9) / (3.14)
            torques = jac.T @ (rotation(odo_pose[2]).T @ wrench)          # Eq. (3.22), estimated heading
            applied = rotation(x[2]) @ (jac_t_inv @ torques)              # what the wheels produce
            accel = mass_inv @ (applied + disturbance(t))
            return np.concatenate([x[3:], accel, odo_twist])

        x0 = initial_state(s.reading.initial_state, reference)
        t = np.arange(0.0, s.duration_s + 0.5 * s.dt_s, s.dt_s)
        # the heading loop of Eq. 3.20 with a small inertia is stiff: Radau with the Jacobian at phi = 0
        jacobian = np.zeros((9, 9))
        jacobian[:3, 3:6] = np.eye(3)
        jacobian[6:, 3:6] = np.eye(3)
        jacobian[3:6, 3:6] = -mass_inv @ gain[:, 3:]
        jacobian[3:6, 6:] = -mass_inv @ gain[:, :3]
        sol = solve_ivp(rhs, (0.0, s.duration_s), np.concatenate([x0, x0[:3]]), method="Radau", t_eval=t,
                        jac=jacobian, rtol=settings.rtol, atol=settings.atol)
        if not sol.success:
            raise RuntimeError(f"wheel-level integration failed: {sol.message}")
        wheel_run = {"t": t, "x": sol.y[:6].T, "x_ref": np.hstack(reference(t)[:2]), "noise": noise(t)}
        direct = simulate_loop(gain, s.reading, s.robot.wheel_distance_m, reference, s.duration_s, s.dt_s)
        pose_w, twist_w = error_norms(wheel_run, "true")
        pose_d, twist_d = error_norms(direct, "true")
        approach = (direct["a_cl"], direct["offset"])
        found_w = window_maxima(t, pose_w, twist_w, s.window, reference.period_s, s.settle_fraction, approach)
        found_d = window_maxima(t, pose_d, twist_d, s.window, reference.period_s, s.settle_fraction, approach)
        arrays[f"{name}_pose_error_wheels"] = pose_w
        arrays[f"{name}_pose_error_direct"] = pose_d
        arrays[f"{name}_odometry_drift"] = np.linalg.norm(sol.y[6:9].T - sol.y[:3].T, axis=1)
        metrics[f"{name}_pose_max_wheels"] = found_w["pose_max"]
        metrics[f"{name}_pose_max_direct"] = found_d["pose_max"]
        metrics[f"{name}_max_abs_difference"] = float(max(np.abs(pose_w - pose_d).max(), np.abs(twist_w - twist_d).max()))
        metrics[f"{name}_odometry_drift_max"] = float(arrays[f"{name}_odometry_drift"].max())
    arrays["t"] = t
    metrics["max_abs_difference"] = max(metrics["classical_max_abs_difference"], metrics["hinf_eq_3_20_max_abs_difference"])
    return SimulationResult(arrays, metrics)
