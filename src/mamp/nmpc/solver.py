"""The NMPC controller: the NLP built once, solved by IPOPT each step with a warm start.

Algorithm 1 (IPOPT with acceptable_tol = 1e-8, acceptable_obj_change_tol = 1e-6,
max_iter = 2000) and Algorithm 3 (the previous optimal solution, shifted by one step,
is the next initial guess) are the *reference* configuration. A *tuned* configuration
also warm-starts the duals (``warm_start_init_point``), starts the barrier parameter
lower and caps the CPU time below Ts. A failed or timed-out solve never raises: it is
counted, and the next input of the previous plan is applied (or zero, a safe stop,
when no plan is left).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from mamp.nmpc.ocp import OcpSpec, Transcription, build
from mamp.repro.errors import ParameterError

REFERENCE_IPOPT = {"acceptable_tol": 1e-8, "acceptable_obj_change_tol": 1e-6, "max_iter": 2000}  # Algorithm 1


@dataclass(frozen=True)
class SolverConfig:
    """How the NLP is solved: IPOPT options, dual warm start, CPU-time cap [s]."""

    name: str = "reference"
    ipopt: Mapping[str, Any] = field(default_factory=lambda: dict(REFERENCE_IPOPT))
    warm_dual: bool = False
    max_cpu_time_s: float | None = None
    solver: str = "ipopt"

    def __post_init__(self) -> None:
        if self.solver != "ipopt":
            raise ParameterError(f"solver must be 'ipopt', got {self.solver!r}")
        if self.max_cpu_time_s is not None and not self.max_cpu_time_s > 0:
            raise ParameterError(f"max_cpu_time_s must be positive, got {self.max_cpu_time_s}")

    def options(self) -> dict[str, Any]:
        ipopt = {"print_level": 0, "sb": "yes", **self.ipopt}
        if self.warm_dual:
            ipopt.setdefault("warm_start_init_point", "yes")
        if self.max_cpu_time_s is not None:
            ipopt["max_cpu_time"] = float(self.max_cpu_time_s)
        return {"ipopt": ipopt, "print_time": False, "error_on_fail": False}


def reference_config() -> SolverConfig:
    """Algorithm 1's IPOPT options, primal warm start only (Algorithm 3)."""
    return SolverConfig()


def tuned_config(dt: float, cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> SolverConfig:
    """Warm primal and (shifted) dual start, a lower initial barrier, CPU time capped at a fraction of Ts."""
    ipopt = {**REFERENCE_IPOPT, "mu_init": mu_init, "warm_start_bound_push": 1e-6,
             "warm_start_mult_bound_push": 1e-6}
    return SolverConfig("tuned", ipopt, warm_dual=True, max_cpu_time_s=cpu_fraction * dt)


@dataclass(frozen=True)
class StepSolution:
    """One NMPC step: the applied input, the optimal plan and the solver's record."""

    u: np.ndarray                 # (m, nu) applied input U*(0) (or the fallback)
    X: np.ndarray                 # (N+1, m, nx) predicted states (of the plan used)
    U: np.ndarray                 # (N, m, nu)
    success: bool
    status: str
    iterations: int
    solve_time_s: float           # wall time of the solver call
    fallback: bool                # True when the input did not come from this step's solve
    objective: float


class NmpcController:
    """Eq. (3.69) solved once per step; the NLP is built once, at construction."""

    def __init__(self, spec: OcpSpec, config: SolverConfig | None = None) -> None:
        self.spec = spec
        self.config = config or reference_config()
        self.transcription: Transcription = build(spec)
        t = self.transcription
        self.solver = ca.nlpsol("nmpc", self.config.solver, t.nlp, self.config.options())
        # the first (cold) solve is the initialization of Algorithm 1, before the robots move:
        # no CPU cap and no dual warm start there
        cold = SolverConfig("cold", dict(REFERENCE_IPOPT), warm_dual=False)
        self.cold_solver = ca.nlpsol("nmpc_cold", self.config.solver, t.nlp, cold.options())
        self.reset()

    def reset(self) -> None:
        """Forget the warm start (a new run)."""
        self._plan: tuple[np.ndarray, np.ndarray] | None = None   # last successful (X (nx m, N+1), U (nu m, N))
        self._guess: tuple[np.ndarray, np.ndarray] | None = None  # last iterate (successful or not)
        self._lam: tuple[np.ndarray, np.ndarray] | None = None
        self._since_plan = 0

    def _initial_guess(self, x0: np.ndarray) -> np.ndarray:
        n = self.spec.horizon
        if self._guess is None:
            xg = np.tile(x0[:, None], (1, n + 1))
            ug = np.zeros((self.spec.dynamics.nu * self.spec.n_agents, n))
        else:
            # Algorithm 3: shift the last iterate by one step. After a failed or timed-out solve
            # its iterate (not the stale plan) is the better start: a stale plan drifts further
            # from the measured state every step and can make every later solve time out.
            xp, up = self._guess
            xg = np.hstack([xp[:, 1:], xp[:, -1:]])
            xg[:, 0] = x0
            ug = np.hstack([up[:, 1:], up[:, -1:]])
        return self.transcription.pack_guess(xg, ug)

    def solve(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> StepSolution:
        """One step: X(0) = x0 (m, nx) measured, the other parameters by name."""
        m, nx, nu, n = self.spec.n_agents, self.spec.dynamics.nx, self.spec.dynamics.nu, self.spec.horizon
        x0 = np.asarray(x0, dtype=float).reshape(m * nx)
        t = self.transcription
        p = t.parameter_vector({"x0": x0, **parameters})
        args = {"x0": self._initial_guess(x0), "p": p, "lbx": t.lbw, "ubx": t.ubw, "lbg": t.lbg, "ubg": t.ubg}
        if self.config.warm_dual and self._lam is not None:
            lam_x, lam_g = self._lam      # shifted by one stage, like the primal guess
            args["lam_x0"], args["lam_g0"] = lam_x[t.w_shift], lam_g[t.g_shift]
        solver = self.solver if self._plan is not None else self.cold_solver
        start = time.perf_counter()
        out = solver(**args)
        elapsed = time.perf_counter() - start
        stats = solver.stats()
        success = bool(stats.get("success", False))
        status = str(stats.get("return_status", "unknown"))
        iterations = int(stats.get("iter_count", -1))
        X, U = (np.asarray(v) for v in t.unpack(out["x"], p))
        finite = bool(np.all(np.isfinite(X)) and np.all(np.isfinite(U)))
        if finite:
            self._guess = (X, U)
            self._lam = (np.asarray(out["lam_x"]).ravel(), np.asarray(out["lam_g"]).ravel())
        if success and finite:
            self._plan = (X, U)
            self._since_plan = 0
            u, fallback = U[:, 0], False
        else:
            success = False
            u, fallback = self._fallback(), True
            X, U = self._plan if self._plan is not None else (X, U)
        shape_x = X.reshape(m, nx, n + 1).transpose(2, 0, 1)
        shape_u = U.reshape(m, nu, n).transpose(2, 0, 1)
        return StepSolution(u.reshape(m, nu), shape_x, shape_u, success, status, iterations, elapsed, fallback,
                            float(out["f"]))

    def _fallback(self) -> np.ndarray:
        """The next input of the last successful plan, or zero (stop) once it is used up."""
        nu_m = self.spec.dynamics.nu * self.spec.n_agents
        self._since_plan += 1
        if self._plan is None or self._since_plan >= self.spec.horizon:
            return np.zeros(nu_m)
        return self._plan[1][:, self._since_plan]
