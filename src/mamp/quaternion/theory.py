"""Closed forms and invariants of the proofs of Theorem 3.2.4 and Theorem 3.2.7."""

from __future__ import annotations

import numpy as np


def eta_solution(beta0, k_beta, t):
    """Eq. (3.36): ``eta(t) = eta_0 exp(k_beta t)``, ``eta = tan(beta / 2)``, ``k_beta = k_w - k_v``."""
    return np.tan(0.5 * np.asarray(beta0)) * np.exp(k_beta * np.asarray(t))


def beta_solution(beta0, k_beta, t):
    """``beta(t)`` from Eq. (3.34)-(3.36) on the branch of ``beta0``: ``2 atan(eta(t)) + 2 m pi``.

    ``m = round(beta0 / 2 pi)`` keeps ``beta`` in ``((2m - 1) pi, (2m + 1) pi)``, where
    ``tan(beta / 2)`` is monotonic (the proof of Theorem 3.2.4).
    """
    beta0 = np.asarray(beta0, dtype=float)
    m = np.round(beta0 / (2 * np.pi))
    return 2 * np.arctan(np.tan(0.5 * (beta0 - 2 * np.pi * m)) * np.exp(k_beta * np.asarray(t))) + 2 * np.pi * m


def rho_solution(rho0, beta0, k_v, k_w, t):
    """``rho(t)`` of Eq. (3.39)-(3.41) with the integration constant that makes ``rho(0) = rho0``.

    ``rho = rho0 [ (zeta / (1 + zeta)^2) / (zeta0 / (1 + zeta0)^2) ]^(k_v / 2 k_beta)``, which is
    ``rho0 exp(k_v t) (cos^2(beta0/2) + sin^2(beta0/2) exp(2 k_beta t))^(-k_v / k_beta)``: finite
    for every ``beta0`` (including ``eta0 = 0`` and ``eta0 = infinity``).
    """
    k_beta = k_w - k_v
    t = np.asarray(t, dtype=float)
    c2, s2 = np.cos(0.5 * beta0) ** 2, np.sin(0.5 * beta0) ** 2
    # the log form avoids overflow of exp(2 k_beta t) for long runs with k_beta > 0
    log_mix = np.logaddexp(np.log(c2) if c2 > 0 else -np.inf, (np.log(s2) if s2 > 0 else -np.inf) + 2 * k_beta * t)
    return rho0 * np.exp(k_v * t - k_v / k_beta * log_mix)


def rho_printed(rho0, beta0, k_v, k_w, t):
    """Eq. (3.42) exactly as printed (no integration constant): ``rho(0) != rho0`` in general."""
    k_beta = k_w - k_v
    zeta = np.tan(0.5 * beta0) ** 2 * np.exp(2 * k_beta * np.asarray(t, dtype=float))
    return rho0 * (zeta / (1 + zeta) ** 2) ** (k_v / (2 * k_beta))


def lyapunov_v(rho, beta):
    """Eq. (3.48): ``V = rho tan^2(beta / 2)``."""
    return rho * np.tan(0.5 * beta) ** 2


def lyapunov_v_from_sin_cos(rho, sin_beta, cos_beta):
    """``V`` of Eq. (3.48) via ``tan^2(beta/2) = (1 - cos beta) / (1 + cos beta)`` (no angle needed)."""
    return rho * (1 - cos_beta) / (1 + cos_beta)


def lyapunov_rate(mu, beta, k_v, k_w):
    """``dV/dt`` along Eq. (3.44) for any gains: ``mu k_v tan^2(beta/2) (cos(beta) + 2 (k_w / k_v - 1))``.

    For ``k_w = 2 k_v`` this is Eq. (3.49), ``k_v mu (2 + cos(beta)) tan^2(beta/2)``.
    """
    return mu * np.tan(0.5 * beta) ** 2 * (k_v * np.cos(beta) + 2 * (k_w - k_v))


def path_exponent(k_v, k_w):
    """Along Eq. (3.44), ``rho |sin(beta)|^(-p)`` is constant with ``p = k_v / (k_w - k_v)``.

    ``d rho / d beta = k_v rho cos(beta) / ((k_w - k_v) sin(beta))`` does not involve ``mu``,
    so the path is that of the obstacle-free law (3.28) with the same gains; ``p = 1`` for
    ``k_w = 2 k_v`` gives Lemma 3.2.8's ``rho / sin(beta)``.
    """
    return k_v / (k_w - k_v)


def linearization_eigenvalues(n: int, k_v: float, k_w: float) -> np.ndarray:
    """Eigenvalues of the Jacobian of (3.32)-(3.33) at ``(rho, beta) = (0, n pi)``.

    The Jacobian is ``diag(k_v cos(n pi), (k_w - k_v) cos(n pi))``.
    """
    sign = 1.0 if n % 2 == 0 else -1.0
    return np.array([k_v * sign, (k_w - k_v) * sign])
