"""The NMPC controller: the NLP built once, solved by IPOPT each step with a warm start.

Algorithm 1 (IPOPT with acceptable_tol = 1e-8, acceptable_obj_change_tol = 1e-6,
max_iter = 2000) and Algorithm 3 (the previous optimal solution, shifted by one step,
is the next initial guess) are the *reference* configuration. A *tuned* configuration
also warm-starts the duals (``warm_start_init_point``: the constraint multipliers and the
bound multipliers, shifted by one stage like the primal guess), starts the barrier
parameter low and lets IPOPT adapt it (``mu_strategy adaptive``), moves warm-started
values and bound multipliers only 1e-6 off their bounds, and caps the CPU time below Ts.
Its convergence test is the reference's (IPOPT's default tol = 1e-8 and Algorithm 1's
acceptable settings): it is faster, not less accurate. Its shifted guess closes the
horizon with one step of the prediction model from the last predicted state (the
reference repeats the last state, as Algorithm 3), and the multipliers of the model rows
are recomputed by a backward costate sweep so that the shifted Lagrangian is stationary
in every state. Optionally (``retry_from_rest``, off in both configurations: tried in the
tuned one, the second solve hit the CPU cap and raised the failures), a step whose
warm-started solve reports a local infeasibility is solved once more from rest (measured
poses, zero inputs, cold duals, the same cap), the step's time covering both. A failed or timed-out solve never raises: it is counted, and the next
input of the previous plan is applied (or zero, a safe stop, when no plan is left); the next solve starts from the last iterate, with its duals only if
that iterate came from a regular or a timed-out interior-point run (a restoration failure
leaves unusable multipliers, so then the duals start cold).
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
    model_tail: bool = False      # close the shifted guess with a model step (else repeat the last state)
    retry_from_rest: bool = False  # after a local-infeasibility report, solve once more from rest, duals cold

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


TUNED_IPOPT = {
    "mu_strategy": "adaptive",           # barrier parameter from IPOPT's quality-function oracle (default: monotone)
    "warm_start_bound_push": 1e-6,       # warm-started primal values kept this far inside their bounds
    "warm_start_mult_bound_push": 1e-6,  # warm-started bound multipliers kept at least this positive
}


def tuned_config(dt: float, cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> SolverConfig:
    """Warm primal and (shifted) dual start, a low adaptive barrier, CPU time capped at a fraction of Ts.

    The termination test is the reference's (``REFERENCE_IPOPT`` and IPOPT's default tol).
    """
    ipopt = {**REFERENCE_IPOPT, "mu_init": mu_init, **TUNED_IPOPT}
    return SolverConfig("tuned", ipopt, warm_dual=True, max_cpu_time_s=cpu_fraction * dt, model_tail=True)


# IPOPT's reports of a *local* infeasibility: from another start the same NLP may well be feasible
LOCAL_INFEASIBILITY = ("Infeasible_Problem_Detected", "Restoration_Failed")

# statuses after which the last iterate's multipliers are a sound warm start (an interior-point iterate)
_DUALS_USABLE = ("Solve_Succeeded", "Solved_To_Acceptable_Level", "Maximum_CpuTime_Exceeded",
                 "Maximum_Iterations_Exceeded", "Maximum_WallTime_Exceeded")


@dataclass(frozen=True)
class StepSolution:
    """One NMPC step: the applied input, the optimal plan and the solver's record."""

    u: np.ndarray                 # (m, nu) applied input U*(0) (or the fallback)
    X: np.ndarray                 # (N+1, m, nx) predicted states (of the plan used)
    U: np.ndarray                 # (N, m, nu)
    success: bool
    status: str
    iterations: int
    solve_time_s: float           # wall time of the step: warm start (shifted primal and duals) and solver call
    fallback: bool                # True when the input did not come from this step's solve
    objective: float
    cpu_time_s: float = float("nan")   # CPU time of this process for the same (warm start and solver call)
    retried: bool = False               # the step was solved again from rest after a local infeasibility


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
        # after a restoration failure the multipliers are unusable: the same options, duals cold
        if self.config.warm_dual:
            ipopt = {k: v for k, v in self.config.ipopt.items() if not k.startswith("warm_start")}
            recovery = SolverConfig("recovery", ipopt, warm_dual=False, max_cpu_time_s=self.config.max_cpu_time_s)
            self.recovery_solver = ca.nlpsol("nmpc_recovery", self.config.solver, t.nlp, recovery.options())
        else:
            self.recovery_solver = self.solver
        self._initial_dual = self._initial_dual_function() if self.config.warm_dual else None
        x, u = ca.SX.sym("x", spec.dynamics.nx * spec.n_agents), ca.SX.sym("u", spec.dynamics.nu * spec.n_agents)
        nx, nu = spec.dynamics.nx, spec.dynamics.nu
        self._model = ca.Function("model", [x, u], [ca.vertcat(*[
            spec.dynamics.step(x[i * nx:(i + 1) * nx], u[i * nu:(i + 1) * nu], spec.dt)
            for i in range(spec.n_agents)])])
        self.reset()

    def _initial_dual_function(self) -> ca.Function | None:
        """Multiple shooting: model-row multipliers that make the shifted Lagrangian stationary in every X(k).

        The shifted duals leave two gaps: the row ``X(0) = X_c(k)`` has no previous counterpart,
        and the last stage is a copy. Every state X(k), k >= 1, appears with the identity in its
        model row k - 1 (``X(k) - F(X(k-1), U(k-1))``) and X(0) in the initial row, so a backward
        sweep (the discrete costate recursion) sets those multipliers such that the gradient of
        the Lagrangian in every X(k) vanishes, given the shifted bound, inequality and later model
        multipliers: ``lam_{k-1} <- lam_{k-1} - r_k(lam_k new)``, k = N .. 1, then the initial row.
        Built once as one CasADi function of (w, p, lam_g, lam_x).
        """
        if self.spec.shooting != "multiple":
            return None
        t = self.transcription
        s, n = self.spec.dynamics.nx * self.spec.n_agents, self.spec.horizon
        w, p = t.nlp["x"], t.nlp["p"]
        lam_g, lam_x = ca.SX.sym("lam_g", t.lbg.size), ca.SX.sym("lam_x", t.lbw.size)
        residual = ca.gradient(t.nlp["f"] + ca.dot(lam_g, t.nlp["g"]) + ca.dot(lam_x, w), w)
        rows = [lam_g[s * j:s * (j + 1)] for j in range(n + 1)]     # initial row, then model rows 0 .. N-1
        new = list(rows)
        for k in range(n, -1, -1):                                    # row k - 1 (k = 0: the initial row) ...
            r_k = residual[s * k:s * (k + 1)]                         # ... makes the gradient in X(k) vanish
            if k < n:
                r_k = ca.substitute(r_k, rows[k + 1], new[k + 1])
            new[k] = rows[k] - r_k
        out = ca.vertcat(*new, lam_g[s * (n + 1):])
        return ca.Function("shifted_duals", [w, p, lam_g, lam_x], [out])

    def check_start(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> None:
        """Raise a ParameterError naming the parameter when a piece cannot start from ``x0`` (before any solve)."""
        m, nx = self.spec.n_agents, self.spec.dynamics.nx
        x0 = np.asarray(x0, dtype=float)
        if x0.size != m * nx:
            raise ParameterError(f"x0 must hold {m} x {nx} states, got shape {x0.shape}")
        self.transcription.check({"x0": x0.reshape(m * nx), **parameters}, start=True)

    def reset(self) -> None:
        """Forget the warm start (a new run)."""
        self._plan: tuple[np.ndarray, np.ndarray] | None = None   # last successful (X (nx m, N+1), U (nu m, N))
        self._guess: tuple[np.ndarray, np.ndarray] | None = None  # last iterate (successful or not)
        self._lam: tuple[np.ndarray, np.ndarray] | None = None
        self._since_plan = 0
        self._duals_ok = True

    def _initial_guess(self, x0: np.ndarray) -> np.ndarray:
        n = self.spec.horizon
        if self._guess is None:
            xg = np.tile(x0[:, None], (1, n + 1))
            ug = np.zeros((self.spec.dynamics.nu * self.spec.n_agents, n))
        else:
            # Algorithm 3: shift the last iterate by one step. After a failed or timed-out solve
            # its iterate (not the stale plan) is the better start: a stale plan drifts further
            # from the measured state every step and can make every later solve time out.
            # The horizon is closed with the last input repeated (and, tuned, one model step).
            xp, up = self._guess
            ug = np.hstack([up[:, 1:], up[:, -1:]])
            tail = (np.asarray(self._model(xp[:, -1], ug[:, -1])).reshape(-1, 1) if self.config.model_tail
                    else xp[:, -1:])
            xg = np.hstack([xp[:, 1:], tail])
            xg[:, 0] = x0
        return self.transcription.pack_guess(xg, ug)

    def solve(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> StepSolution:
        """One step: X(0) = x0 (m, nx) measured, the other parameters by name."""
        m, nx, nu, n = self.spec.n_agents, self.spec.dynamics.nx, self.spec.dynamics.nu, self.spec.horizon
        x0 = np.asarray(x0, dtype=float).reshape(m * nx)
        start, cpu_start = time.perf_counter(), time.process_time()   # the warm start is part of the solve
        t = self.transcription
        p = t.parameter_vector({"x0": x0, **parameters})
        args = {"x0": self._initial_guess(x0), "p": p, "lbx": t.lbw, "ubx": t.ubw, "lbg": t.lbg, "ubg": t.ubg}
        if self._plan is None:
            solver = self.cold_solver
        elif self.config.warm_dual and self._lam is not None and self._duals_ok:
            solver = self.solver
            lam_x, lam_g = self._lam      # shifted by one stage, like the primal guess
            lam_x, lam_g = lam_x[t.w_shift], lam_g[t.g_shift]
            if self._initial_dual is not None:
                lam_g = np.asarray(self._initial_dual(args["x0"], p, lam_g, lam_x)).ravel()
            args["lam_x0"], args["lam_g0"] = lam_x, lam_g
        else:
            solver = self.recovery_solver if self.config.warm_dual else self.solver
        out = solver(**args)
        stats = solver.stats()
        success = bool(stats.get("success", False))
        status = str(stats.get("return_status", "unknown"))
        iterations = int(stats.get("iter_count", -1))
        retried = False
        if not success and self.config.retry_from_rest and self._plan is not None and status in LOCAL_INFEASIBILITY:
            # the shifted guess led IPOPT into a local infeasibility: start once more from rest
            # (every robot at its measured pose, zero inputs), duals cold, within the same step
            rest = self.transcription.pack_guess(np.tile(x0[:, None], (1, n + 1)), np.zeros((nu * m, n)))
            out = self.recovery_solver(**{**{k: v for k, v in args.items() if not k.startswith("lam")}, "x0": rest})
            stats = self.recovery_solver.stats()
            success = bool(stats.get("success", False))
            status = str(stats.get("return_status", "unknown"))
            iterations += int(stats.get("iter_count", 0))
            retried = True
        elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu_start
        X, U = (np.asarray(v) for v in t.unpack(out["x"], p))
        finite = bool(np.all(np.isfinite(X)) and np.all(np.isfinite(U)))
        if finite:
            self._guess = (X, U)
            self._lam = (np.asarray(out["lam_x"]).ravel(), np.asarray(out["lam_g"]).ravel())
            self._duals_ok = status in _DUALS_USABLE and bool(np.all(np.isfinite(self._lam[0])))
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
                            float(out["f"]), cpu, retried)

    def _fallback(self) -> np.ndarray:
        """The next input of the last successful plan, or zero (stop) once it is used up."""
        nu_m = self.spec.dynamics.nu * self.spec.n_agents
        self._since_plan += 1
        if self._plan is None or self._since_plan >= self.spec.horizon:
            return np.zeros(nu_m)
        return self._plan[1][:, self._since_plan]
