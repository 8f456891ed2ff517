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

Two options replay the author's Sec. 3.3 scripts instead (``mamp.nmpc_pose.author``): ``on_failure =
"iterate"`` applies the first input of a failed solve's iterate (the scripts never read IPOPT's status),
and ``guess = "script"`` shifts the guess as they do (X(0) of the guess is the previous X(1), not the
measured state, and the horizon is closed with X(N-1), not X(N)).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from mamp.nmpc.ocp import OcpSpec, Transcription, build
from mamp.nmpc.structured import QP_SOLVERS, GaussNewtonSqp, StagedNlpSolver
from mamp.repro.errors import ParameterError

#: The NLP solvers of :class:`SolverConfig`: ``"ipopt"`` (the reference), ``"fatrop"`` (structure-exploiting
#: interior point) and ``"sqp"`` (Gauss-Newton SQP / real-time iteration), the last two in :mod:`mamp.nmpc.structured`.
SOLVERS = ("ipopt", "fatrop", "sqp")
SQP_OPTIONS = ("qp_solver", "max_iter", "tol", "qp_options", "require_convergence", "regularization")   # the reference NLP solver, a structure-exploiting one, Gauss-Newton SQP

ON_FAILURE = ("fallback", "iterate")   # after a failed solve: the last plan's next input, or the failed iterate's U(0)
GUESSES = ("measured", "script")       # shifted guess of Algorithm 3: X(0) = measured state, or the scripts' shift

REFERENCE_IPOPT = {"acceptable_tol": 1e-8, "acceptable_obj_change_tol": 1e-6, "max_iter": 2000}  # Algorithm 1


@dataclass(frozen=True)
class SolverConfig:
    """How the NLP is solved: IPOPT options, dual warm start, CPU-time cap [s].

    Build one with :func:`reference_config`, :func:`tuned_config`, :func:`rti_config` or :func:`fatrop_config`.

    Parameters
    ----------
    name : str, optional
        A label for reports.
    ipopt : Mapping, optional
        IPOPT options (default: Algorithm 1's).
    warm_dual : bool, optional
        Warm-start the multipliers too, shifted like the primal guess (IPOPT only).
    max_cpu_time_s : float or None, optional
        CPU-time cap of a solve [s]; None: none.
    solver : {"ipopt", "fatrop", "sqp"}, optional
        The NLP solver (:data:`SOLVERS`).
    model_tail : bool, optional
        Close the shifted guess with a model step (else repeat the last state).
    retry_from_rest : bool, optional
        After a local-infeasibility report, solve once more from rest, duals cold.
    rescue_soft_weight : float or None, optional
        A failed step is solved again by IPOPT with soft rows of this weight; None: no rescue.
    sqp : Mapping, optional
        ``solver="sqp"``: ``qp_solver``, ``max_iter``, ``tol``, ``qp_options``, ``require_convergence``,
        ``regularization``.
    fatrop : Mapping, optional
        ``solver="fatrop"``: options passed to FATROP.
    on_failure : {"fallback", "iterate"}, optional
        After a failed solve, apply the last plan's next input, or the failed iterate's U(0) (the author's scripts).
    guess : {"measured", "script"}, optional
        The shifted guess of Algorithm 3 with X(0) the measured state, or the scripts' shift.

    Raises
    ------
    ParameterError
        An unknown name or option, a non-positive cap or weight, or options that exclude each other.

    Examples
    --------
    >>> from mamp.nmpc import SolverConfig
    >>> SolverConfig().options()["ipopt"]["max_iter"]
    2000
    >>> SolverConfig(solver="sqp", warm_dual=True)
    Traceback (most recent call last):
    ...
    mamp.repro.errors.ParameterError: warm_dual is an IPOPT option (the Gauss-Newton SQP needs no multipliers)
    """

    name: str = "reference"
    ipopt: Mapping[str, Any] = field(default_factory=lambda: dict(REFERENCE_IPOPT))
    warm_dual: bool = False
    max_cpu_time_s: float | None = None
    solver: str = "ipopt"
    model_tail: bool = False      # close the shifted guess with a model step (else repeat the last state)
    retry_from_rest: bool = False  # after a local-infeasibility report, solve once more from rest, duals cold
    rescue_soft_weight: float | None = None  # a failed step is solved again by IPOPT with soft rows of this weight
    sqp: Mapping[str, Any] = field(default_factory=dict)    # solver="sqp": qp_solver, max_iter, tol, qp_options
    fatrop: Mapping[str, Any] = field(default_factory=dict)  # solver="fatrop": options passed to FATROP
    # replays of the author's Sec. 3.3 scripts (defaults: this engine's Algorithms 1 and 3):
    on_failure: str = "fallback"   # "iterate": apply U(0) of a failed solve's (finite) iterate, as the scripts do
    guess: str = "measured"        # "script": the shifted guess keeps the previous X(1) as X(0) and closes with X(N-1)

    def __post_init__(self) -> None:
        if self.solver not in SOLVERS:
            raise ParameterError(f"solver must be one of {SOLVERS}, got {self.solver!r}")
        if self.on_failure not in ON_FAILURE:
            raise ParameterError(f"on_failure must be one of {ON_FAILURE}, got {self.on_failure!r}")
        if self.guess not in GUESSES:
            raise ParameterError(f"guess must be one of {GUESSES}, got {self.guess!r}")
        if self.guess == "script" and self.model_tail:
            raise ParameterError("guess='script' closes the shifted guess with X(N-1): it excludes model_tail")
        if self.max_cpu_time_s is not None and not self.max_cpu_time_s > 0:
            raise ParameterError(f"max_cpu_time_s must be positive, got {self.max_cpu_time_s}")
        unknown = sorted(set(self.sqp) - set(SQP_OPTIONS))
        if unknown:
            raise ParameterError(f"unknown sqp option(s) {unknown}; known: {', '.join(SQP_OPTIONS)}")
        qp = self.sqp.get("qp_solver", "hpipm")
        if qp not in QP_SOLVERS:
            raise ParameterError(f"qp_solver must be one of {QP_SOLVERS}, got {qp!r}")
        if self.rescue_soft_weight is not None and not (np.isfinite(self.rescue_soft_weight)
                                                        and self.rescue_soft_weight > 0):
            raise ParameterError(f"rescue_soft_weight must be a positive number, got {self.rescue_soft_weight}")
        if self.solver != "ipopt" and self.warm_dual:
            raise ParameterError("warm_dual is an IPOPT option (the Gauss-Newton SQP needs no multipliers)")

    @property
    def real_time(self) -> bool:
        """One QP per sample (the real-time iteration)."""
        return self.solver == "sqp" and int(self.sqp.get("max_iter", 1)) == 1

    def options(self) -> dict[str, Any]:
        """The options of CasADi's ``nlpsol`` for IPOPT: quiet, no error on failure, the cap and warm start.

        Returns
        -------
        dict
            ``{"ipopt": {...}, "print_time": False, "error_on_fail": False}``.
        """
        ipopt = {"print_level": 0, "sb": "yes", **self.ipopt}
        if self.warm_dual:
            ipopt.setdefault("warm_start_init_point", "yes")
        if self.max_cpu_time_s is not None:
            ipopt["max_cpu_time"] = float(self.max_cpu_time_s)
        return {"ipopt": ipopt, "print_time": False, "error_on_fail": False}


def rti_config(qp_solver: str = "hpipm", max_iter: int = 1, tol: float = 1e-6,
               require_convergence: bool = False, max_cpu_time_s: float | None = None,
               regularization: float = 1e-8, rescue_soft_weight: float | None = None) -> SolverConfig:
    """Gauss-Newton SQP on the stage-ordered NLP: a budget of ``max_iter`` QPs per sample (1: the real-time
    iteration) from the shifted plan closed by a model step; ``hpipm`` is the Riccati-based QP solver.
    ``rescue_soft_weight``: a step whose QP fails is solved by IPOPT with soft rows (the robust step).

    Parameters
    ----------
    qp_solver : {"hpipm", "osqp", "qrqp"}, optional
        The QP solver.
    max_iter : int, optional
        QPs per sample.
    tol : float, optional
        Stop when the largest step entry is at most this.
    require_convergence : bool, optional
        A step that has not converged within ``max_iter`` counts as a failure.
    max_cpu_time_s : float or None, optional
        CPU-time cap of a step [s] (below Ts).
    regularization : float, optional
        Added to the Gauss-Newton Hessian's diagonal, > 0.
    rescue_soft_weight : float or None, optional
        Weight of the soft rows of the rescue solve; None: no rescue.

    Returns
    -------
    SolverConfig
        Named ``rti-<qp_solver>`` (one QP) or ``sqp<max_iter>-<qp_solver>``.

    Raises
    ------
    ParameterError
        An unknown QP solver, or a CPU-time cap or rescue weight that is not positive.

    Examples
    --------
    >>> from mamp.nmpc import rti_config
    >>> config = rti_config()
    >>> config.name, config.real_time
    ('rti-hpipm', True)
    """
    name = f"rti-{qp_solver}" if max_iter == 1 else f"sqp{max_iter}-{qp_solver}"
    return SolverConfig(name, {}, solver="sqp", model_tail=True, max_cpu_time_s=max_cpu_time_s,
                        rescue_soft_weight=rescue_soft_weight, sqp={"qp_solver": qp_solver, "max_iter": max_iter, "tol": tol,
                             "require_convergence": require_convergence, "regularization": regularization})


def fatrop_config(tol: float = 1e-8) -> SolverConfig:
    """FATROP (structure-exploiting interior point) on the stage-ordered NLP, with the reference's tolerance.

    Parameters
    ----------
    tol : float, optional
        FATROP's convergence tolerance.

    Returns
    -------
    SolverConfig
        ``solver="fatrop"``, the shifted guess closed by a model step.

    Examples
    --------
    >>> from mamp.nmpc import fatrop_config
    >>> fatrop_config().fatrop
    {'tol': 1e-08}
    """
    return SolverConfig("fatrop", {}, solver="fatrop", model_tail=True, fatrop={"tol": tol})


def reference_config() -> SolverConfig:
    """Algorithm 1's IPOPT options, primal warm start only (Algorithm 3).

    Returns
    -------
    SolverConfig
        IPOPT with acceptable_tol = 1e-8, acceptable_obj_change_tol = 1e-6, max_iter = 2000.

    Examples
    --------
    >>> from mamp.nmpc import reference_config
    >>> reference_config().ipopt
    {'acceptable_tol': 1e-08, 'acceptable_obj_change_tol': 1e-06, 'max_iter': 2000}
    """
    return SolverConfig()


TUNED_IPOPT = {
    "mu_strategy": "adaptive",           # barrier parameter from IPOPT's quality-function oracle (default: monotone)
    "warm_start_bound_push": 1e-6,       # warm-started primal values kept this far inside their bounds
    "warm_start_mult_bound_push": 1e-6,  # warm-started bound multipliers kept at least this positive
}


def tuned_config(dt: float, cpu_fraction: float = 0.5, mu_init: float = 1e-4) -> SolverConfig:
    """Warm primal and (shifted) dual start, a low adaptive barrier, CPU time capped at a fraction of Ts.

    The termination test is the reference's (``REFERENCE_IPOPT`` and IPOPT's default tol).

    Parameters
    ----------
    dt : float
        Sample time Ts [s].
    cpu_fraction : float, optional
        The CPU-time cap as a fraction of Ts.
    mu_init : float, optional
        IPOPT's initial barrier parameter.

    Returns
    -------
    SolverConfig
        Named ``"tuned"``: dual warm start, a model step closing the shifted guess, the cap.

    Raises
    ------
    ParameterError
        A cap that is not positive.

    Examples
    --------
    >>> from mamp.nmpc import tuned_config
    >>> config = tuned_config(0.1)
    >>> config.warm_dual, config.max_cpu_time_s, config.ipopt["mu_strategy"]
    (True, 0.05, 'adaptive')
    """
    ipopt = {**REFERENCE_IPOPT, "mu_init": mu_init, **TUNED_IPOPT}
    return SolverConfig("tuned", ipopt, warm_dual=True, max_cpu_time_s=cpu_fraction * dt, model_tail=True)


# IPOPT's reports of a *local* infeasibility: from another start the same NLP may well be feasible
LOCAL_INFEASIBILITY = ("Infeasible_Problem_Detected", "Restoration_Failed")

# statuses after which the last iterate's multipliers are a sound warm start (an interior-point iterate)
_DUALS_USABLE = ("Solve_Succeeded", "Solved_To_Acceptable_Level", "Maximum_CpuTime_Exceeded",
                 "Maximum_Iterations_Exceeded", "Maximum_WallTime_Exceeded")


@dataclass(frozen=True)
class StallPolicy:
    """Re-plan when no robot has moved for a while (beyond the dissertation; Sec. 3.3.5's deadlocks).

    A step is *stalled* when over the last ``window_steps`` measurements every robot moved less than
    ``min_motion_m`` while some robot is farther than ``goal_tolerance_m`` from its goal (x_ref). At a stalled
    step the NLP is also solved from a straight-line guess and from guesses that detour every robot to its
    own side by ``detour_m`` (left and right), and the cheapest successful plan is kept (the regular,
    warm-started one included, so a re-plan never worsens the objective). Then the window restarts.

    Parameters
    ----------
    window_steps : int, optional
        Measurements in the window, >= 2.
    min_motion_m : float, optional
        Every robot moved less than this over the window [m].
    goal_tolerance_m : float, optional
        Some robot is farther than this from its goal [m].
    detour_m : float, optional
        Side offset of the detour guesses [m].

    Raises
    ------
    ParameterError
        ``window_steps`` is not an integer >= 2, or a distance is not positive.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost, StallPolicy
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), input_upper=(0.22, 2.84))
    >>> controller = NmpcController(spec, stall=StallPolicy(window_steps=10))
    >>> controller.stall.detour_m
    0.5
    """

    window_steps: int = 20
    min_motion_m: float = 0.01
    goal_tolerance_m: float = 0.05
    detour_m: float = 0.5

    def __post_init__(self) -> None:
        if isinstance(self.window_steps, bool) or not isinstance(self.window_steps, int) or self.window_steps < 2:
            raise ParameterError(f"window_steps must be an integer >= 2, got {self.window_steps!r}")
        for name in ("min_motion_m", "goal_tolerance_m", "detour_m"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0):
                raise ParameterError(f"{name} must be a positive number, got {value}")


@dataclass(frozen=True)
class StepSolution:
    """One NMPC step: the applied input, the optimal plan and the solver's record.

    Parameters
    ----------
    u : numpy.ndarray
        The applied input U*(0) (or the fallback) (m, nu).
    X : numpy.ndarray
        Predicted states of the plan used (N+1, m, nx).
    U : numpy.ndarray
        Its inputs (N, m, nu).
    success : bool
        The solve succeeded.
    status : str
        The solver's status (or ``Rescued_Soft (...)``, ``Replanned_...``).
    iterations : int
        Solver iterations of the step (retries and re-plans included).
    solve_time_s : float
        Wall time of the step: warm start and solver call [s].
    fallback : bool
        The input did not come from this step's solve.
    objective : float
        The objective at the returned point.
    cpu_time_s : float, optional
        CPU time of this process for the same [s].
    retried : bool, optional
        The step was solved again from rest after a local infeasibility.
    max_slack : float, optional
        Largest slack of the soft rows (0: every soft row holds as a hard one).
    replanned : str, optional
        The stall detector's winning guess at this step (``""``: none).
    row_violation : float, optional
        The largest violation of the NLP's nonlinear rows (dynamics, distances, CBCs) at the returned point:
        about the solver's tolerance after a converged solve, the linearization error a real-time iteration
        leaves, the slack a soft rescue used. Computed after the step's timing.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost
    >>> step = NmpcController(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),))).solve(
    ...     np.zeros((1, 3)), {"x_ref": np.array([1.0, 0.0, 0.0])})
    >>> step.success, step.u.shape, step.X.shape, step.U.shape
    (True, (1, 2), (6, 1, 3), (5, 1, 2))
    """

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
    max_slack: float = 0.0              # largest slack of the soft rows (0: every soft row holds as a hard one)
    replanned: str = ""                 # the stall detector's winning guess at this step ("" none, "shifted", ...)
    row_violation: float = float("nan")  # largest violation of the nonlinear rows at the returned point (RTI leaves some)


def _make_solver(t: Transcription, config: SolverConfig):
    """A solver with the calling convention of a CasADi nlpsol function, in the transcription's order."""
    if config.solver == "ipopt":
        return ca.nlpsol("nmpc", "ipopt", t.nlp, config.options())
    if config.solver == "fatrop":
        return StagedNlpSolver(t, {"fatrop": dict(config.fatrop)})
    sqp = dict(config.sqp)
    return GaussNewtonSqp(t, sqp.get("qp_solver", "hpipm"), int(sqp.get("max_iter", 1)), float(sqp.get("tol", 1e-6)),
                          sqp.get("qp_options"), float(sqp.get("regularization", 1e-8)),
                          require_convergence=bool(sqp.get("require_convergence", False)),
                          max_cpu_time_s=config.max_cpu_time_s)


class NmpcController:
    """Eq. (3.69) solved once per step; the NLP is built once, at construction.

    The first solve of a run is cold (Algorithm 1's IPOPT options, whatever the configuration); each later one
    starts from the previous solution shifted by one step (Algorithm 3). A failed solve never raises: the
    step reports it and applies the fallback (module docstring).

    Parameters
    ----------
    spec : OcpSpec
        The problem.
    config : SolverConfig or None, optional
        How it is solved (default :func:`reference_config`).
    stall : StallPolicy or None, optional
        Re-plan when the robots stall; None: never.

    Attributes
    ----------
    spec : OcpSpec
        The problem.
    config : SolverConfig
        How it is solved.
    transcription : Transcription
        The built NLP (:func:`build`).

    Raises
    ------
    ParameterError
        A bad problem, or a CPU-time cap of the real-time (SQP) mode not below Ts.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.diag([1.0, 1.0, 0.1]), np.diag([0.1, 0.1])),),
    ...                input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))
    >>> controller = NmpcController(spec)
    >>> step = controller.solve(np.zeros((1, 3)), {"x_ref": np.array([1.0, 0.0, 0.0])})
    >>> step.status, step.u.round(3).tolist()   # full speed ahead
    ('Solve_Succeeded', [[0.22, 0.0]])
    """

    def __init__(self, spec: OcpSpec, config: SolverConfig | None = None, stall: StallPolicy | None = None) -> None:
        self.spec = spec
        self.config = config or reference_config()
        self.stall = stall
        if self.config.solver == "sqp" and self.config.max_cpu_time_s is not None \
                and self.config.max_cpu_time_s >= spec.dt:
            raise ParameterError(f"max_cpu_time_s = {self.config.max_cpu_time_s:g} s must be below Ts = {spec.dt:g} s "
                                 "in the real-time (SQP) mode: a step must end within its sample")
        self.transcription: Transcription = build(spec)
        t = self.transcription
        self.solver = _make_solver(t, self.config)
        # the first (cold) solve is the initialization of Algorithm 1, before the robots move:
        # IPOPT with Algorithm 1's options for every configuration, no CPU cap, no dual warm start
        cold = SolverConfig("cold", dict(REFERENCE_IPOPT), warm_dual=False)
        self.cold_solver = ca.nlpsol("nmpc_cold", "ipopt", t.nlp, cold.options())
        # after a restoration failure the multipliers are unusable: the same options, duals cold
        if self.config.warm_dual:
            ipopt = {k: v for k, v in self.config.ipopt.items() if not k.startswith("warm_start")}
            recovery = SolverConfig("recovery", ipopt, warm_dual=False, max_cpu_time_s=self.config.max_cpu_time_s)
            self.recovery_solver = ca.nlpsol("nmpc_recovery", "ipopt", t.nlp, recovery.options())
        else:
            self.recovery_solver = self.solver
        if stall is not None:
            replan = SolverConfig("replan", dict(REFERENCE_IPOPT), max_cpu_time_s=self.config.max_cpu_time_s)
            self.replan_solver = ca.nlpsol("nmpc_replan", "ipopt", t.nlp, replan.options())
        self.rescue = self._rescue_solver(self.config.rescue_soft_weight)
        self._rows = ca.Function("rows", [t.nlp["x"], t.nlp["p"]], [t.nlp["g"]])   # the nonlinear rows, for the record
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

    def _rescue_solver(self, weight: float | None):
        """IPOPT on the same NLP with every softenable row soft (exact L1 penalty ``weight``), or None."""
        if weight is None:
            return None
        if not any(hasattr(p, "soft_weight") for p in self.spec.constraints):
            raise ParameterError("rescue_soft_weight needs a constraint piece with soft rows (soft_weight)")
        pieces = tuple(dataclasses.replace(p, soft_weight=weight) if hasattr(p, "soft_weight") else p
                       for p in self.spec.constraints)
        soft = build(dataclasses.replace(self.spec, constraints=pieces))
        rescue = SolverConfig("rescue", dict(REFERENCE_IPOPT), max_cpu_time_s=self.config.max_cpu_time_s)
        return soft, ca.nlpsol("nmpc_rescue", "ipopt", soft.nlp, rescue.options())

    def check_start(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> None:
        """Raise a ParameterError naming the parameter when a piece cannot start from ``x0`` (before any solve).

        Parameters
        ----------
        x0 : array_like
            The measured start, m x nx states.
        parameters : Mapping of str to array_like
            The NMPC parameters other than ``x0``.

        Raises
        ------
        ParameterError
            ``x0`` of the wrong size, an unknown, missing or non-finite parameter, or a start a piece refuses.
        """
        m, nx = self.spec.n_agents, self.spec.dynamics.nx
        x0 = np.asarray(x0, dtype=float)
        if x0.size != m * nx:
            raise ParameterError(f"x0 must hold {m} x {nx} states, got shape {x0.shape}")
        self.transcription.check({"x0": x0.reshape(m * nx), **parameters}, start=True)

    def reset(self) -> None:
        """Forget the warm start (a new run): the next solve is cold."""
        self._plan: tuple[np.ndarray, np.ndarray] | None = None   # last successful (X (nx m, N+1), U (nu m, N))
        self._guess: tuple[np.ndarray, np.ndarray] | None = None  # last iterate (successful or not)
        self._lam: tuple[np.ndarray, np.ndarray] | None = None
        self._since_plan = 0
        self._duals_ok = True
        self._positions: list[np.ndarray] = []    # measured positions since the last re-plan (stall detector)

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
            if self.config.guess == "script":
                # the author's scripts: X0 = [X(1), ..., X(N), X(N-1)] (rows 1: and N-1:N of the (N+1)-row
                # solution), the measured state not put in: X(0) = x0 is left to the solver's first iteration
                xg = np.hstack([xp[:, 1:], xp[:, n - 1:n]])
                return self.transcription.pack_guess(xg, ug)
            tail = (np.asarray(self._model(xp[:, -1], ug[:, -1])).reshape(-1, 1) if self.config.model_tail
                    else xp[:, -1:])
            xg = np.hstack([xp[:, 1:], tail])
            xg[:, 0] = x0
        return self.transcription.pack_guess(xg, ug)

    def solve(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> StepSolution:
        """One step: X(0) = x0 (m, nx) measured, the other parameters by name.

        Parameters
        ----------
        x0 : array_like
            The measured state (m, nx).
        parameters : Mapping of str to array_like
            Every parameter the pieces declare (``x_ref``, ``d_min``, ...), by name.

        Returns
        -------
        StepSolution
            The input to apply, the plan and the solver's record.

        Raises
        ------
        ParameterError
            An unknown, missing, misshapen or non-finite parameter, or a value a piece refuses (checked before
            the solve; a failed solve does not raise).

        Examples
        --------
        >>> import numpy as np
        >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost
        >>> controller = NmpcController(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),)))
        >>> controller.solve(np.zeros((1, 3)), {"x_rf": np.ones(3)})  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        mamp.repro.errors.ParameterError: unknown NMPC parameter 'x_rf' (did you mean 'x_ref'?); missing ['x_ref']; ...
        """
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
        if not success and self.rescue is not None and self._plan is not None:
            # the robust step: the same problem with soft rows (exact L1 penalty) cannot be infeasible
            soft, rescue = self.rescue
            n_hard = t.lbw.size
            guess = np.concatenate([np.asarray(args["x0"], dtype=float), np.zeros(soft.lbw.size - n_hard)])
            trial = rescue(x0=guess, p=p, lbx=soft.lbw, ubx=soft.ubw, lbg=soft.lbg, ubg=soft.ubg)
            st = rescue.stats()
            iterations += int(st.get("iter_count", 0))
            if st.get("success", False):
                w_soft = np.asarray(trial["x"]).ravel()
                rescued_slack = float(w_soft[soft.slack].max())
                out = {"x": w_soft[:n_hard], "f": float(trial["f"]),
                       "lam_x": np.asarray(trial["lam_x"]).ravel()[:n_hard], "lam_g": np.asarray(trial["lam_g"]).ravel()}
                success, status = True, f"Rescued_Soft (after {status})"
        replanned = ""
        if self.stall is not None and self._plan is not None and self._stalled(x0, parameters):
            candidates = [("shifted", out, success)] if success else []
            for name, guess in self._replan_guesses(x0, parameters):
                trial = self.replan_solver(**{**{k: v for k, v in args.items() if not k.startswith("lam")}, "x0": guess})
                st = self.replan_solver.stats()
                iterations += int(st.get("iter_count", 0))
                if st.get("success", False):
                    candidates.append((name, trial, True))
            if candidates:
                replanned, out, success = min(candidates, key=lambda c: float(c[1]["f"]))
                if replanned != "shifted":
                    status = f"Replanned_{replanned}"
            self._positions = []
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
        elif finite and self.config.on_failure == "iterate":
            # the scripts apply sol['x'] whatever IPOPT returned: the failed iterate's first input (still a
            # failure in the count; its plan is reported, the last successful plan stays for nothing)
            success, u, fallback = False, U[:, 0], False
        else:
            success = False
            u, fallback = self._fallback(), True
            X, U = self._plan if self._plan is not None else (X, U)
        shape_x = X.reshape(m, nx, n + 1).transpose(2, 0, 1)
        shape_u = U.reshape(m, nu, n).transpose(2, 0, 1)
        w_out = np.asarray(out["x"]).ravel()
        max_slack = float(w_out[t.slack].max()) if t.slack.stop > t.slack.start else 0.0
        if status.startswith("Rescued_Soft"):
            max_slack = max(max_slack, rescued_slack)
        return StepSolution(u.reshape(m, nu), shape_x, shape_u, success, status, iterations, elapsed, fallback,
                            float(out["f"]), cpu, retried, max_slack, replanned, self._row_violation(w_out, p))

    def _row_violation(self, w: np.ndarray, p: np.ndarray) -> float:
        """The largest violation of the NLP's nonlinear rows at ``w`` (0: every row holds; after the timing)."""
        t = self.transcription
        if t.lbg.size == 0:
            return 0.0
        g = np.asarray(self._rows(w, p)).ravel()
        return float(max(0.0, np.max(t.lbg - g), np.max(g - t.ubg)))

    def _input_bound(self, bound: tuple[float, ...] | None, fill: float) -> np.ndarray:
        nu = self.spec.dynamics.nu
        base = np.full(nu, fill) if bound is None else np.asarray(bound, dtype=float)
        return np.tile(base, self.spec.n_agents)[:, None]

    def _goal_positions(self, parameters: Mapping[str, np.ndarray]) -> np.ndarray:
        """(m, 2) goal positions from ``x_ref`` (a goal, or the last column of a reference trajectory)."""
        m, nx = self.spec.n_agents, self.spec.dynamics.nx
        ref = np.asarray(parameters["x_ref"], dtype=float).reshape(nx * m, -1, order="F")[:, -1]
        return ref.reshape(m, nx)[:, :2]

    def _stalled(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> bool:
        """The stall test of :class:`StallPolicy` on the measured positions (kept since the last re-plan)."""
        policy, m = self.stall, self.spec.n_agents
        positions = x0.reshape(m, -1)[:, :2]
        self._positions.append(positions)
        if len(self._positions) < policy.window_steps:
            return False
        window = np.stack(self._positions[-policy.window_steps:])
        motion = np.linalg.norm(window - window[0], axis=2).max()
        far = np.linalg.norm(positions - self._goal_positions(parameters), axis=1).max() > policy.goal_tolerance_m
        return bool(motion < policy.min_motion_m and far)

    def _replan_guesses(self, x0: np.ndarray, parameters: Mapping[str, np.ndarray]) -> list[tuple[str, np.ndarray]]:
        """Straight-line and detour guesses (unicycle-type states [x, y, theta, ...], inputs [v, omega])."""
        m, nx, nu, n, dt = (self.spec.n_agents, self.spec.dynamics.nx, self.spec.dynamics.nu, self.spec.horizon,
                            self.spec.dt)
        x0 = x0.reshape(m, nx)
        goals = self._goal_positions(parameters)
        v_cap = self.spec.input_upper[0] if self.spec.input_upper is not None and np.isfinite(
            self.spec.input_upper[0]) else 0.2
        k = np.arange(n + 1)
        guesses = []
        for name, side in (("straight", 0.0), ("detour_left", 1.0), ("detour_right", -1.0)):
            X = np.zeros((m * nx, n + 1))
            Ug = np.zeros((m * nu, n))
            for i in range(m):
                delta = goals[i] - x0[i, :2]
                dist = float(np.linalg.norm(delta))
                direction = delta / dist if dist > 1e-9 else np.array([np.cos(x0[i, 2]), np.sin(x0[i, 2])])
                travel = np.minimum(k * dt * v_cap, dist)
                normal = np.array([-direction[1], direction[0]])
                bend = side * self.stall.detour_m * np.sin(np.pi * np.clip(travel / max(dist, 1e-9), 0, 1))
                path = x0[i, :2] + travel[:, None] * direction + bend[:, None] * normal
                step = np.diff(path, axis=0)
                heading = np.concatenate([[x0[i, 2]], np.unwrap(np.arctan2(step[:, 1], step[:, 0]))])
                heading[1:] = x0[i, 2] + np.angle(np.exp(1j * (heading[1:] - x0[i, 2])))
                X[i * nx:i * nx + 2] = path.T
                X[i * nx + 2] = heading
                if nx > 3:
                    X[i * nx + 3:(i + 1) * nx] = x0[i, 3:, None]
                Ug[i * nu] = np.linalg.norm(step, axis=1) / dt
                Ug[i * nu + 1] = np.diff(heading) / dt
            Ug = np.clip(Ug, self._input_bound(self.spec.input_lower, -np.inf),
                         self._input_bound(self.spec.input_upper, np.inf))
            guesses.append((name, self.transcription.pack_guess(X, Ug)))
        return guesses

    def _fallback(self) -> np.ndarray:
        """The next input of the last successful plan, or zero (stop) once it is used up."""
        nu_m = self.spec.dynamics.nu * self.spec.n_agents
        self._since_plan += 1
        if self._plan is None or self._since_plan >= self.spec.horizon:
            return np.zeros(nu_m)
        return self._plan[1][:, self._since_plan]
