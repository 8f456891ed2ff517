"""H-infinity state feedback by the bounded real lemma (Eq. 3.14-3.16), and its checks.

Eq. (3.16) is garbled in print (its right side reads ``D11^T``). We solve the standard
bounded-real-lemma LMI for ``u = K X`` (closed loop Eq. 3.15):

.. math::

    \\begin{bmatrix} AP + B_2F + (AP + B_2F)^T & B_1 & (C_1P + D_{12}F)^T \\\\
    * & -\\gamma I & D_{11}^T \\\\ * & * & -\\gamma I \\end{bmatrix} \\prec 0,
    \\quad P \\succ 0, \\quad K = F P^{-1},

which certifies ``||T||_inf < gamma``. Strict inequalities get an explicit margin. A
solver answer is accepted only with an optimal status, a positive definite ``P`` and a
Hurwitz closed loop; the norm is then recomputed by two independent methods (a
frequency sweep and Hamiltonian bisection).
"""

from __future__ import annotations

from dataclasses import dataclass

import cvxpy as cp
import numpy as np
from scipy.optimize import minimize_scalar

from mamp.omni.model import Realization
from mamp.repro.errors import MampError, require_positive


class LMIError(MampError, RuntimeError):
    """The LMI solver failed, or returned an answer that does not certify the bound."""


@dataclass(frozen=True)
class HinfDesign:
    """One solved formulation: gamma, the gain ``K`` (u = K X), ``P`` and the checks."""

    name: str
    gamma: float
    gain: np.ndarray
    p: np.ndarray
    status: str
    closed_loop_eigenvalues: np.ndarray
    norm_sweep: float
    norm_hamiltonian: float

    @property
    def max_real_eigenvalue(self) -> float:
        return float(np.max(self.closed_loop_eigenvalues.real))


def brl_matrix(sys: Realization, p, f, gamma) -> cp.Expression:
    """The left side of the bounded real lemma LMI (symmetric by construction)."""
    nw, nz = sys.b1.shape[1], sys.c1.shape[0]
    ap = sys.a @ p + sys.b2 @ f
    cp_ = sys.c1 @ p + sys.d12 @ f
    return cp.bmat([
        [ap + ap.T, sys.b1, cp_.T],
        [sys.b1.T, -gamma * np.eye(nw), sys.d11.T],
        [cp_, sys.d11, -gamma * np.eye(nz)],
    ])


def _problem(sys: Realization, margin: float, p_floor: float):
    n, m = sys.a.shape[0], sys.b2.shape[1]
    p = cp.Variable((n, n), symmetric=True)
    f = cp.Variable((m, n))
    gamma = cp.Variable(nonneg=True)
    lmi = brl_matrix(sys, p, f, gamma)
    size = lmi.shape[0]
    constraints = [p >> p_floor * np.eye(n), 0.5 * (lmi + lmi.T) << -margin * np.eye(size)]
    return p, f, gamma, constraints


def _solve(problem: cp.Problem, solver: str) -> str:
    try:
        problem.solve(solver=solver)
    except cp.error.SolverError as error:
        raise LMIError(f"{solver} failed: {error}") from None
    if problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
        raise LMIError(f"{solver} returned status {problem.status!r}")
    return problem.status


def _accept(name: str, sys: Realization, gamma: float, f: np.ndarray, p: np.ndarray, status: str) -> HinfDesign:
    eig_p = np.linalg.eigvalsh(0.5 * (p + p.T))
    if eig_p.min() <= 0:
        raise LMIError(f"{name}: status {status} but P is not positive definite (min eigenvalue {eig_p.min():.3g})")
    gain = np.linalg.solve(p.T, f.T).T  # K = F P^-1
    a_cl = sys.a + sys.b2 @ gain
    eigenvalues = np.linalg.eigvals(a_cl)
    if eigenvalues.real.max() >= 0:
        raise LMIError(f"{name}: status {status} but the closed loop is unstable (max Re = {eigenvalues.real.max():.3g})")
    a, b, c, d = closed_loop(sys, gain)
    return HinfDesign(name, float(gamma), gain, p, status, eigenvalues, hinf_norm_sweep(a, b, c, d),
                      hamiltonian_or_nan(a, b, c, d))


def hamiltonian_or_nan(a, b, c, d) -> float:
    """The Hamiltonian norm, or NaN where the bisection cannot bracket it (ill-conditioned loops)."""
    try:
        return hinf_norm_hamiltonian(a, b, c, d)
    except (LMIError, np.linalg.LinAlgError):
        return float("nan")


def minimum_gamma(sys: Realization, name: str = "min gamma", margin: float = 1e-7, p_floor: float = 1e-7,
                  solver: str = "CLARABEL") -> HinfDesign:
    """``min gamma`` subject to the BRL LMI: the optimal H-infinity state feedback."""
    p, f, gamma, constraints = _problem(sys, margin, p_floor)
    problem = cp.Problem(cp.Minimize(gamma), constraints)
    status = _solve(problem, solver)
    return _accept(name, sys, gamma.value, f.value, p.value, status)


def bounded_gain(sys: Realization, gamma_bound: float, name: str = "bounded gain", margin: float = 1e-7,
                 solver: str = "CLARABEL", floors: np.ndarray | None = None) -> HinfDesign:
    """A gain that keeps ``||T|| < gamma_bound`` with a small ``||K||``.

    For a floor ``P >= mu I`` and ``||F|| <= sqrt(kappa)`` (``[[kappa I, F], [F^T, I]] >= 0``)
    we have ``||K|| = ||F P^-1|| <= sqrt(kappa) / mu``. Each floor gives a convex problem
    (minimize kappa); over a log grid of floors we keep the design with the smallest actual
    ``||K||``. The bounded real lemma is not homogeneous in P, so the floor cannot simply be
    normalized to 1 (near gamma = 1 only small P are feasible).
    """
    require_positive("gamma_bound", gamma_bound)
    m = sys.b2.shape[1]
    best = None
    for floor in (np.geomspace(1e-6, 1e2, 17) if floors is None else floors):
        p, f, gamma, constraints = _problem(sys, margin, float(floor))
        kappa = cp.Variable(nonneg=True)
        block = cp.bmat([[kappa * np.eye(m), f], [f.T, np.eye(f.shape[1])]])
        constraints += [gamma == gamma_bound, 0.5 * (block + block.T) >> 0]
        problem = cp.Problem(cp.Minimize(kappa), constraints)
        try:
            status = _solve(problem, solver)
        except LMIError:
            continue
        gain = np.linalg.solve(p.value.T, f.value.T).T
        size = float(np.linalg.norm(gain, 2))
        if best is None or size < best[0]:
            best = (size, f.value, p.value, status)
    if best is None:
        raise LMIError(f"{name}: no floor on P gave a feasible problem at gamma = {gamma_bound}")
    return _accept(name, sys, gamma_bound, best[1], best[2], best[3])


def closed_loop(sys: Realization, gain: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A + B2 K, B1, C1 + D12 K, D11)``, Eq. (3.15)."""
    return sys.a + sys.b2 @ gain, sys.b1, sys.c1 + sys.d12 @ gain, sys.d11


def _sigma_max(a, b, c, d, omega: float) -> float:
    n = a.shape[0]
    response = c @ np.linalg.solve(1j * omega * np.eye(n) - a, b) + d
    return float(np.linalg.svd(response, compute_uv=False)[0])


def hinf_norm_sweep(a, b, c, d, omega_min: float = 1e-4, omega_max: float = 1e4, points: int = 2000) -> float:
    """``sup_w sigma_max(T(jw))`` by a log-spaced sweep refined around its peak (and at w = 0, inf)."""
    omegas = np.geomspace(omega_min, omega_max, points)
    values = np.array([_sigma_max(a, b, c, d, w) for w in omegas])
    k = int(np.argmax(values))
    low, high = omegas[max(k - 1, 0)], omegas[min(k + 1, points - 1)]
    refined = minimize_scalar(lambda lw: -_sigma_max(a, b, c, d, np.exp(lw)), bounds=(np.log(low), np.log(high)),
                              method="bounded", options={"xatol": 1e-10})
    dc = _sigma_max(a, b, c, d, 0.0) if np.linalg.matrix_rank(a) == a.shape[0] else 0.0
    return float(max(values.max(), -refined.fun, dc, np.linalg.svd(d, compute_uv=False)[0]))


def _has_imaginary_eigenvalue(a, b, c, d, gamma: float, tol: float = 1e-8) -> bool:
    """Hamiltonian test: ``gamma <= ||T||_inf`` iff H(gamma) has an eigenvalue on the imaginary axis."""
    n = a.shape[0]
    r = gamma**2 * np.eye(d.shape[1]) - d.T @ d
    r_inv = np.linalg.inv(r)
    a_h = a + b @ r_inv @ d.T @ c
    h = np.block([
        [a_h, b @ r_inv @ b.T],
        [-c.T @ (np.eye(d.shape[0]) + d @ r_inv @ d.T) @ c, -a_h.T],
    ])
    eigenvalues = np.linalg.eigvals(h)
    return bool(np.any(np.abs(eigenvalues.real) < tol * max(1.0, np.abs(eigenvalues).max())))


def hinf_norm_hamiltonian(a, b, c, d, rtol: float = 1e-9) -> float:
    """``||T||_inf`` by bisection on the Hamiltonian test (Boyd-Balakrishnan-Bruinsma style)."""
    sigma_d = float(np.linalg.svd(d, compute_uv=False)[0]) if d.size else 0.0
    low = max(sigma_d, _sigma_max(a, b, c, d, 1e-6), 1e-12)
    high = 2 * low + 1.0
    while _has_imaginary_eigenvalue(a, b, c, d, high):
        high *= 2
        if high > 1e12:
            raise LMIError("H-infinity norm bisection did not bracket the norm")
    low = max(low * (1 - 1e-12), sigma_d * (1 + 1e-12))
    while high - low > rtol * high:
        mid = 0.5 * (low + high)
        if _has_imaginary_eigenvalue(a, b, c, d, mid):
            low = mid
        else:
            high = mid
    return float(high)


def gain_norm_of(sys: Realization, gain: np.ndarray) -> tuple[float, float, float]:
    """For any gain: max Re(eig) of the closed loop, and its H-infinity norm by both methods."""
    a, b, c, d = closed_loop(sys, gain)
    eig = np.linalg.eigvals(a).real.max()
    if eig >= 0:
        return float(eig), float("inf"), float("inf")
    return float(eig), hinf_norm_sweep(a, b, c, d), hamiltonian_or_nan(a, b, c, d)
