"""Closed-form predictions of Sec. 2.1.3, used as references for the simulations."""

from __future__ import annotations

import numpy as np

from mamp.repro.errors import ParameterError, require_positive


def tip_error_norm(initial_norm: float, gain: float, t: np.ndarray) -> np.ndarray:
    """``||E(t)|| = ||E_0|| exp(-K t)``, Eq. (2.26) / (2.36)."""
    return float(initial_norm) * np.exp(-require_positive("gain K", gain) * np.asarray(t))


def dwell_time(gamma: float, initial_error_norm: float, gain: float) -> float:
    """``T_l = -(1/K) log(gamma / ||E_tl||)``, Eq. (2.37); requires ``gamma <= ||E_tl||``."""
    require_positive("gamma", gamma)
    if initial_error_norm < gamma:
        raise ParameterError(
            f"gamma = {gamma} exceeds the initial error {initial_error_norm}; Eq. (2.37) needs gamma <= ||E_tl||"
        )
    return -np.log(gamma / initial_error_norm) / require_positive("gain K", gain)


def consensus_solution(
    chords0: np.ndarray, target: np.ndarray, laplacian: np.ndarray, gain: float, t: np.ndarray
) -> np.ndarray:
    """Global chords ``P(t)`` (len(t), N, 3) from the spectral solution, Eq. (2.27)-(2.28).

    ``P' = -(L (x) I_3) P + B E`` with ``E(t) = E_0 exp(-K t)`` and ``B`` loading only
    segment N with ``-K`` (Eq. 2.18, 2.19). Each Laplacian mode j evolves as
    ``exp(-lambda_j t) c_j + (exp(-K t) - exp(-lambda_j t)) / (lambda_j - K) b_j`` and as
    ``t exp(-K t) b_j`` when ``lambda_j = K``.
    """
    gain = require_positive("gain K", gain)
    t = np.asarray(t, dtype=float)
    chords0 = np.asarray(chords0, dtype=float)
    n = chords0.shape[0]
    eigenvalues, vectors = np.linalg.eigh(laplacian)
    e0 = chords0.sum(axis=0) - np.asarray(target, dtype=float)
    forcing = np.zeros((n, 3))
    forcing[-1] = -gain * e0
    c = vectors.T @ chords0  # mode coefficients of P0, (N, 3)
    b = vectors.T @ forcing
    out = np.empty((t.size, n, 3))
    for k, tk in enumerate(t):
        modes = np.empty((n, 3))
        for j, lam in enumerate(eigenvalues):
            if abs(lam - gain) < 1e-12:
                weight = tk * np.exp(-gain * tk)
            else:
                weight = (np.exp(-gain * tk) - np.exp(-lam * tk)) / (lam - gain)
            modes[j] = np.exp(-lam * tk) * c[j] + weight * b[j]
        out[k] = vectors @ modes
    return out


def initial_length_rates(chords0: np.ndarray, target: np.ndarray, laplacian: np.ndarray, gain: float) -> np.ndarray:
    """Each link's rate of length change at t = 0, ``d||Gp_i||/dt = Gp_i . Gp_i' / ||Gp_i||``, by Eq. (2.19).

    ``P' = -(L (x) I_3) P + B E`` with ``B`` loading only segment N with ``-K`` (Eq. 2.5, 2.18): the
    leader's rate carries ``K P_N . (p_d - tip_0) / ||P_N||``, so a target ahead of the last link
    (that product positive) starts it elongating when K dominates the consensus term.
    """
    gain = require_positive("gain K", gain)
    chords0 = np.asarray(chords0, dtype=float)
    rates = -laplacian @ chords0
    rates[-1] -= gain * (chords0.sum(axis=0) - np.asarray(target, dtype=float))
    return np.sum(chords0 * rates, axis=1) / np.linalg.norm(chords0, axis=1)


def consensus_limit(target: np.ndarray, n_segments: int) -> np.ndarray:
    """``lim Gp_i = Gp_d / N`` for every segment, Eq. (2.33)."""
    return np.asarray(target, dtype=float) / n_segments


def dispersion(chords: np.ndarray) -> np.ndarray:
    """Consensus disagreement ``sqrt(sum_i ||Gp_i - mean_j Gp_j||^2)`` of (..., N, 3) chords."""
    centred = chords - chords.mean(axis=-2, keepdims=True)
    return np.sqrt(np.sum(centred**2, axis=(-2, -1)))


def asymptotic_dispersion_rate(gain: float, lambda2: float) -> float:
    """Predicted asymptotic decay rate of the disagreement: ``min(K, lambda_2)`` (Eq. 2.28)."""
    return min(require_positive("gain K", gain), lambda2)


def fitted_decay_rate(t: np.ndarray, signal: np.ndarray, window: tuple[float, float]) -> tuple[float, int]:
    """Least-squares slope ``-d log(signal)/dt`` over samples with ``signal/signal[0]`` in ``window``.

    Returns the rate and the number of samples used (``nan, n`` when fewer than 10).
    """
    t = np.asarray(t, dtype=float)
    signal = np.asarray(signal, dtype=float)
    ratio = signal / signal[0]
    low, high = window
    mask = (ratio >= low) & (ratio <= high)
    count = int(mask.sum())
    if count < 10:
        return float("nan"), count
    slope = np.polyfit(t[mask], np.log(signal[mask]), 1)[0]
    return float(-slope), count
