"""Simulations of Sec. 3.2.2: position stabilization (Figs 3.13-3.14, 3.16-3.17) and
obstacle avoidance (Figs 3.15, 3.18-3.19).

The plant is the shared unicycle (Eq. 3.23, :mod:`mamp.robots.unicycle`); the controller
sees only ``x, y, q_z, q_w`` (Eq. 3.25, 3.29-3.30, 3.44). Every metric (closed forms,
invariants, clearances) is computed afterwards from the integrated plant state, so the
reduced dynamics (3.32)-(3.33) and (3.45) are outcomes, not the model. No file I/O.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from mamp.quaternion import theory
from mamp.quaternion.controller import (
    avoidance_control,
    avoidance_control_gradient,
    position_control,
    reduced_rhs,
)
from mamp.quaternion.fields import build_field, obstacles_from
from mamp.quaternion.settings import AvoidanceSettings, Integrator, PortraitSettings, PositionSettings, check_free
from mamp.repro.errors import ParameterError
from mamp.repro.results import SimulationResult
from mamp.robots import unicycle

RHS = Callable[[float, np.ndarray], np.ndarray]


def position_rhs(k_v: float, k_w: float) -> RHS:
    """Closed loop of Eq. (3.23) under Eq. (3.29)-(3.30), measuring the quaternion of Eq. (3.25)."""

    def rhs(_t: float, s: np.ndarray) -> np.ndarray:
        q_z, q_w = unicycle.heading_quaternion(s[2])
        v, omega = position_control(s[0], s[1], q_z, q_w, k_v, k_w)
        return unicycle.rhs(s, np.array([v, omega]))

    return rhs


def avoidance_rhs(field, k_v: float, k_w: float, reading: str) -> RHS:
    """Closed loop of Eq. (3.23) under Eq. (3.44), in the chosen reading of ``alpha``."""
    law = avoidance_control if reading == "polar" else avoidance_control_gradient

    def rhs(_t: float, s: np.ndarray) -> np.ndarray:
        q_z, q_w = unicycle.heading_quaternion(s[2])
        _, g_x, g_y = field.value_and_gradient(s[0], s[1])
        v, omega = law(s[0], s[1], q_z, q_w, float(g_x), float(g_y), k_v, k_w)
        return unicycle.rhs(s, np.array([v, omega]))

    return rhs


def integrate(rhs: RHS, state0: np.ndarray, duration: float, samples: int, integrator: Integrator,
              events: list | None = None) -> tuple[np.ndarray, np.ndarray, int | None]:
    """Integrate with DOP853 on a uniform grid; a terminal event's state is appended.

    Returns times (T,), states (T, 3) and the index of the event that ended the run (or None).
    """
    grid = np.linspace(0.0, duration, samples)
    sol = solve_ivp(rhs, (0.0, duration), state0, method="DOP853", t_eval=grid, events=events,
                    rtol=integrator.rtol, atol=integrator.atol)
    if sol.status == -1:
        raise RuntimeError(f"integration failed at t = {sol.t[-1]:.6g} s, state {np.round(sol.y[:, -1], 6).tolist()}: "
                           f"{sol.message}")
    t, y = sol.t, sol.y.T
    ended = None
    if sol.status == 1:
        for k, times in enumerate(sol.t_events):
            if times.size:
                ended = k
                if not t.size or times[0] > t[-1]:
                    t = np.append(t, times[0])
                    y = np.vstack([y, sol.y_events[k][0]])
                break
    return t, y, ended


def polar(states: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``rho``, ``sin(beta)`` and ``cos(beta)`` of states (T, 3), ``beta = theta - alpha``."""
    x, y, th = states[:, 0], states[:, 1], states[:, 2]
    rho = np.hypot(x, y)
    return rho, (np.sin(th) * x - np.cos(th) * y) / rho, (np.cos(th) * x + np.sin(th) * y) / rho


def initial_beta(x: float, y: float, theta: float) -> float:
    """``beta0 = theta0 - alpha0`` (analysis only; the controller never computes an angle)."""
    return theta - np.arctan2(y, x)


RHO_FLOOR_M = 1e-6  # below this the polar angle of the state is dominated by the integrator's atol (1e-13 m)


def beta_is_monotone(rho: np.ndarray, sin_b: np.ndarray, cos_b: np.ndarray, tolerance: float) -> bool:
    """Whether ``beta = theta - alpha`` (recomputed from the state) moves one way only (Theorem 3.2.4).

    ``beta`` is unwrapped from ``atan2(sin beta, cos beta)`` on the samples with ``rho >=``
    :data:`RHO_FLOOR_M`; a step against the overall direction larger than ``tolerance`` makes it
    non-monotone, and a ``beta`` with no net change must stay within ``tolerance`` at every step.
    """
    keep = rho >= RHO_FLOOR_M
    beta = np.unwrap(np.arctan2(sin_b[keep], cos_b[keep]))
    if beta.size < 2:
        return True
    steps = np.diff(beta)
    direction = np.sign(beta[-1] - beta[0]) if abs(beta[-1] - beta[0]) > tolerance else 0.0
    if direction == 0.0:
        return bool(np.all(np.abs(steps) <= tolerance))
    return bool(np.all(steps * direction >= -tolerance))


def sign_changes(values: np.ndarray, floor: float = 0.0) -> int:
    """How often ``values`` changes sign, ignoring entries with ``|value| <= floor``."""
    signs = np.sign(values[np.abs(values) > floor])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


def trajectory_frame(runs: list[tuple[str, np.ndarray, np.ndarray]]) -> pd.DataFrame:
    frames = [pd.DataFrame({"t": t, "agent": label, "x": s[:, 0], "y": s[:, 1], "theta": s[:, 2]})
              for label, t, s in runs]
    return pd.concat(frames, ignore_index=True)


def stack_runs(runs: list[tuple[str, np.ndarray, np.ndarray]]) -> dict[str, np.ndarray]:
    """Concatenate ragged runs: ``t``, ``run`` (index), ``state`` (sum T, 3)."""
    return {
        "t": np.concatenate([t for _, t, _ in runs]),
        "run": np.concatenate([np.full(len(t), k) for k, (_, t, _) in enumerate(runs)]),
        "state": np.vstack([s for _, _, s in runs]),
    }


def simulate_position(settings: PositionSettings) -> SimulationResult:
    """Eq. (3.29)-(3.30) on the unicycle from every configured case (Figs 3.14, 3.16-3.17)."""
    runs, rows = [], []
    closed_errors, printed_t0, printed_errors = [], [], []
    for case in settings.cases:
        theta0 = np.deg2rad(case.theta_deg)
        state0 = np.array([case.x_m, case.y_m, theta0])
        t, s, _ = integrate(position_rhs(case.k_v, case.k_w), state0, settings.duration_s, settings.samples,
                            settings.integrator)
        rho, sin_b, cos_b = polar(s)
        beta0 = initial_beta(case.x_m, case.y_m, theta0)
        rho0 = rho[0]
        predicted = theory.rho_solution(rho0, beta0, case.k_v, case.k_w, t)
        compared = predicted >= RHO_FLOOR_M
        closed_errors.append(float(np.max(np.abs(rho[compared] - predicted[compared]) / predicted[compared])))
        printed_t0.append(float(abs(theory.rho_printed(rho0, beta0, case.k_v, case.k_w, 0.0) - rho0) / rho0)
                          if abs(np.sin(beta0)) > 1e-9 else float("nan"))
        printed_errors.append(float(np.max(np.abs(rho[compared] - theory.rho_printed(
            rho0, beta0, case.k_v, case.k_w, t[compared])) / rho[compared])) if abs(np.sin(beta0)) > 1e-9 else float("nan"))
        v = case.k_v * rho
        special = abs(np.sin(beta0)) < 1e-9
        rows.append({
            "label": case.label, "k_v": case.k_v, "k_w": case.k_w, "beta0_over_pi": beta0 / np.pi,
            "special": special, "rho0": rho0, "rho_final": rho[-1],
            "converged": bool(rho[-1] < settings.rho_tolerance_m),
            "diverged": bool(rho[-1] > settings.divergence_factor * rho0 and np.all(np.diff(rho) >= -1e-12 * rho[1:])),
            "v_sign_changes": sign_changes(v), "sin_beta_sign_changes": sign_changes(sin_b, 1e-9),
            "beta_monotone": beta_is_monotone(rho, sin_b, cos_b, settings.beta_monotone_tolerance_rad),
            "rho_closed_form_max_rel_error": closed_errors[-1],
        })
        runs.append((f"case_{case.label}", t, s))
    table = pd.DataFrame(rows)
    arrays = stack_runs(runs)
    arrays.update({
        "labels": np.array([r["label"] for r in rows]), "k_v": table["k_v"].to_numpy(), "k_w": table["k_w"].to_numpy(),
        "beta0": table["beta0_over_pi"].to_numpy() * np.pi, "converged": table["converged"].to_numpy(),
        "diverged": table["diverged"].to_numpy(), "special": table["special"].to_numpy(),
        "rho_closed_form_max_rel_error": table["rho_closed_form_max_rel_error"].to_numpy(),
    })
    special = table[table["special"]]

    def monotone_fraction(selected: pd.Series) -> float | None:
        return float(table.loc[selected, "beta_monotone"].mean()) if selected.any() else None

    metrics = {
        "runs": len(rows),
        "converged_count": int(table["converged"].sum()),
        "converged_fraction": float(table["converged"].mean()),
        "diverged_count": int(table["diverged"].sum()),
        "special_cases": len(special),
        "special_converged_count": int(special["converged"].sum()),
        "special_diverged_count": int(special["diverged"].sum()),
        "rho_final_max_m": float(table["rho_final"].max()),
        "rho_tolerance_m": settings.rho_tolerance_m,
        "rho_closed_form_max_rel_error": float(max(closed_errors)),
        "rho_printed_form_max_rel_error_t0": float(np.nanmax(printed_t0)) if np.any(np.isfinite(printed_t0)) else None,
        "rho_printed_form_max_rel_error": (float(np.nanmax(printed_errors)) if np.any(np.isfinite(printed_errors))
                                           else None),
        "beta_monotone_fraction_negative": monotone_fraction(table["k_v"] < 0),
        "beta_monotone_fraction_positive": monotone_fraction(table["k_v"] > 0),
        "v_sign_changes": int(table["v_sign_changes"].sum()),
        "duration_s": settings.duration_s,
    }
    return SimulationResult(arrays, metrics, trajectory_frame(runs))


def predicted_equilibrium(beta0: np.ndarray, k_v: float) -> np.ndarray:
    """The stable equilibrium ``beta`` of the basin holding ``beta0``: ``2 m pi`` for negative
    gains (Theorem 3.2.4), ``(2 m + 1) pi`` for positive gains (Corollary 3.2.5)."""
    if k_v < 0:
        return 2 * np.pi * np.round(beta0 / (2 * np.pi))
    return 2 * np.pi * np.floor(beta0 / (2 * np.pi)) + np.pi


def numerical_jacobian(rho: float, beta: float, k_v: float, k_w: float, h: float = 1e-6) -> np.ndarray:
    """Central differences of Eq. (3.32)-(3.33) at ``(rho, beta)``."""
    jac = np.zeros((2, 2))
    for j, (dr, db) in enumerate(((h, 0.0), (0.0, h))):
        plus = np.array(reduced_rhs(rho + dr, beta + db, k_v, k_w))
        minus = np.array(reduced_rhs(rho - dr, beta - db, k_v, k_w))
        jac[:, j] = (plus - minus) / (2 * h)
    return jac


def simulate_portrait(settings: PortraitSettings) -> SimulationResult:
    """Trajectories of the reduced system (3.32)-(3.33) over a grid of (rho0, beta0) (Fig. 3.13)."""
    k_v, k_w = settings.k_v, settings.k_w
    rho0, beta0 = np.meshgrid(np.array(settings.rho0_m, float), np.pi * np.array(settings.beta0_over_pi, float))
    rho0, beta0 = rho0.ravel(), beta0.ravel()
    if np.any(np.abs(np.sin(beta0)) < 1e-9):
        raise ParameterError("beta0_over_pi must avoid the equilibria beta = n pi (the unstable ones never converge)")
    n = rho0.size

    def rhs(_t: float, z: np.ndarray) -> np.ndarray:
        d_rho, d_beta = reduced_rhs(z[:n], z[n:], k_v, k_w)
        return np.concatenate([d_rho, d_beta])

    times = np.linspace(0.0, settings.duration_s, settings.samples)
    sol = solve_ivp(rhs, (0.0, settings.duration_s), np.concatenate([rho0, beta0]), method="DOP853", t_eval=times,
                    rtol=settings.integrator.rtol, atol=settings.integrator.atol)
    if not sol.success:
        raise RuntimeError(f"integration failed: {sol.message}")
    rho, beta = sol.y[:n].T, sol.y[n:].T            # (T, n)
    d_beta = np.diff(beta, axis=0)
    direction = np.sign(beta[-1] - beta[0])
    monotone = np.all(d_beta * direction >= -1e-12, axis=0)
    target = predicted_equilibrium(beta0, k_v)
    converged = (np.abs(beta[-1] - target) < settings.beta_tolerance_rad) & (rho[-1] < settings.rho_tolerance_m)
    beta_cf = np.stack([theory.beta_solution(b, k_w - k_v, times) for b in beta0], axis=1)
    rho_cf = np.stack([theory.rho_solution(r, b, k_v, k_w, times) for r, b in zip(rho0, beta0)], axis=1)
    compared = rho_cf >= 1e-6
    rho_err = np.abs(rho - rho_cf)[compared] / rho_cf[compared]
    orders = np.arange(-3, 4)
    eig = np.array([np.linalg.eigvals(numerical_jacobian(0.0, k * np.pi, k_v, k_w)).real for k in orders])
    stable = np.all(eig < 0, axis=1)
    expected_stable = (orders % 2 == 0) if k_v < 0 else (orders % 2 == 1)
    arrays = {"t": times, "rho": rho, "beta": beta, "rho0": rho0, "beta0": beta0, "target_beta": target,
              "monotone": monotone, "converged": converged, "equilibrium_order": orders,
              "equilibrium_eigenvalues": eig, "equilibrium_stable": stable}
    metrics = {
        "k_v": k_v, "k_w": k_w, "trajectories": n,
        "beta_monotone_fraction": float(monotone.mean()),
        "converged_fraction": float(converged.mean()),
        "beta_closed_form_max_abs_error_rad": float(np.max(np.abs(beta - beta_cf))),
        "rho_closed_form_max_rel_error": float(rho_err.max()),
        "eigenvalue_max_abs_error": float(np.max(np.abs(np.sort(eig, axis=1) - np.sort(
            [theory.linearization_eigenvalues(int(k), k_v, k_w) for k in orders], axis=1)))),
        "linearization_as_stated": bool(np.array_equal(stable, expected_stable)),
        "m_values": "-1, 0, 1",
    }
    return SimulationResult(arrays, metrics)


def random_starts(settings: AvoidanceSettings) -> list[tuple[float, float, float]]:
    """Seeded starts, uniform in the disk of ``random_radius_m`` with clearance >= margin."""
    rng = np.random.default_rng(settings.seed)
    obstacles = obstacles_from(settings.field)
    starts = []
    while len(starts) < settings.random_starts:
        r = settings.random_radius_m * np.sqrt(rng.uniform())
        a, heading = rng.uniform(-np.pi, np.pi, 2)
        x, y = r * np.cos(a), r * np.sin(a)
        if float(obstacles.clearance(x, y)) >= settings.random_margin_m and r > settings.rho_tolerance_m:
            starts.append((float(x), float(y), float(np.rad2deg(heading))))
    return starts


def simulate_avoidance(settings: AvoidanceSettings) -> SimulationResult:
    """Eq. (3.44) with a potential field from every start (Figs 3.15, 3.18-3.19).

    A run ends when ``rho`` falls below the tolerance (converged), when the clearance
    falls to ``contact_m`` (a collision: the attractive-repulsive gradient grows without
    bound at contact, so no solver follows it to zero clearance), or at ``duration_s``.
    """
    fld = build_field(settings.field)
    obstacles = fld.obstacles
    starts = list(settings.starts) if settings.random_starts == 0 else random_starts(settings)
    for i, (x, y, _) in enumerate(starts):
        check_free(settings.field, x, y, f"start {i}")
    k_v, k_w = settings.k_v, settings.k_w
    rhs = avoidance_rhs(fld, k_v, k_w, settings.reading)

    def converged(_t: float, s: np.ndarray) -> float:
        return float(np.hypot(s[0], s[1]) - settings.rho_tolerance_m)

    def collided(_t: float, s: np.ndarray) -> float:
        return float(obstacles.clearance(s[0], s[1])) - settings.contact_m

    converged.terminal = collided.terminal = True
    converged.direction = collided.direction = -1.0
    p = theory.path_exponent(k_v, k_w)
    runs, rows, series = [], [], {"phi": [], "mu": [], "clearance": []}
    for i, (x, y, heading) in enumerate(starts):
        state0 = np.array([x, y, np.deg2rad(heading)])
        t, s, ended = integrate(rhs, state0, settings.duration_s, settings.samples, settings.integrator,
                                [converged, collided])
        phi, g_x, g_y = fld.value_and_gradient(s[:, 0], s[:, 1])
        mu = np.hypot(g_x, g_y)
        clearance = obstacles.clearance(s[:, 0], s[:, 1])
        rho, sin_b, cos_b = polar(s)
        invariant = rho / np.abs(sin_b) ** p
        lemma_ratio = rho / sin_b
        v_lyap = theory.lyapunov_v_from_sin_cos(rho, sin_b, cos_b)
        rows.append({
            "start": i, "x0": x, "y0": y, "theta0_deg": heading,
            "converged": ended == 0, "collided": ended == 1, "t_end": t[-1], "rho_end": rho[-1],
            "min_clearance": float(clearance.min()),
            "invariant_max_rel_deviation": float(np.max(np.abs(invariant / invariant[0] - 1))),
            "lemma_ratio_max_rel_deviation": float(np.max(np.abs(lemma_ratio / lemma_ratio[0] - 1))),
            "v_max_rel_increase": float(max(np.max(np.diff(v_lyap)), 0.0) / v_lyap[0]) if v_lyap[0] > 0 else 0.0,
            "sin_beta_sign_changes": sign_changes(sin_b),
            "phi_final_rel": float(phi[-1] / phi[0]), "phi_max_rel_rise": float(np.max(phi) / phi[0] - 1), "mu_final_rel": float(mu[-1] / mu[0]),
        })
        runs.append((f"start_{i + 1}", t, s))
        series["phi"].append(phi)
        series["mu"].append(mu)
        series["clearance"].append(clearance)
    table = pd.DataFrame(rows)
    arrays = stack_runs(runs)
    arrays.update({key: np.concatenate(values) for key, values in series.items()})
    arrays.update({
        "starts": np.array(starts), "converged": table["converged"].to_numpy(), "collided": table["collided"].to_numpy(),
        "min_clearance": table["min_clearance"].to_numpy(),
        "invariant_max_rel_deviation": table["invariant_max_rel_deviation"].to_numpy(),
        "obstacles": np.array(settings.field.obstacles, dtype=float).reshape(-1, 3),
        "boundary_radius": np.array(np.nan if settings.field.boundary_radius_m is None else settings.field.boundary_radius_m),
        "kappa": np.array(settings.field.kappa), "attraction": np.array(settings.field.attraction),
        "repulsion": np.array(settings.field.repulsion), "influence_m": np.array(settings.field.influence_m),
    })
    metrics = {
        "field": settings.field.type, "reading": settings.reading, "k_v": k_v, "k_w": k_w,
        "gain_ratio_kw_over_kv": k_w / k_v, "theorem_gain_relation_holds": bool(np.isclose(k_w, 2 * k_v)),
        "runs": len(rows),
        "converged_count": int(table["converged"].sum()),
        "converged_fraction": float(table["converged"].mean()),
        "collisions": int(table["collided"].sum()),
        "collision_free_fraction": float(1 - table["collided"].mean()),
        "min_clearance_m": float(table["min_clearance"].min()),
        "invariant_max_rel_deviation": float(table["invariant_max_rel_deviation"].max()),
        "invariant_exponent": float(p),
        "lemma_ratio_max_rel_deviation": float(table["lemma_ratio_max_rel_deviation"].max()),
        "v_max_rel_increase": float(table["v_max_rel_increase"].max()),
        "sin_beta_sign_changes": int(table["sin_beta_sign_changes"].sum()),
        "phi_final_rel_max": float(table["phi_final_rel"].max()),
        "phi_max_rel_rise": float(table["phi_max_rel_rise"].max()),
        "mu_final_rel_max": float(table["mu_final_rel"].max()),
        "rho_tolerance_m": settings.rho_tolerance_m,
        "t_end_max_s": float(table["t_end"].max()),
    }
    return SimulationResult(arrays, metrics, trajectory_frame(runs))
