"""Structure-exploiting solvers for the engine's NLP: the stage layout, FATROP, and a Gauss-Newton SQP.

Where the time goes (measured, see docs/nmpc-engine.md): IPOPT spends almost all of a step in its
linear algebra (MUMPS on the whole KKT system), not in CasADi's function and derivative evaluations.
The all-pairs distance rows (Eq. 3.68) make every stage's block dense in all robots' positions, so a
stage costs O((nx + nu)^3) with nx = 3 m and nu = 2 m. Solvers that factorize stage by stage (a Riccati
recursion) do the same work with dense kernels and no fill between stages:

- :class:`StagedNlpSolver`: FATROP (a structure-exploiting interior-point NLP solver) on the NLP
  reordered by stage;
- :class:`GaussNewtonSqp`: sequential quadratic programming with the Gauss-Newton Hessian (the
  cost's own Hessian; the constraints' curvature is left out, so every QP is convex) and a QP solver
  (``hpipm``, the Riccati-based interior-point QP solver used by acados, or ``osqp`` / ``qrqp``). With
  ``max_iter = 1`` it is the real-time iteration: one QP per sample from the shifted plan.

Both read the engine's :class:`~mamp.nmpc.ocp.Transcription` (multiple shooting) unchanged and
permute it: decision variables by stage (x0, u0, x1, u1, ..., xN) and rows by stage (the model row
``X(k+1) - F(X(k), U(k))`` of stage k, then the rows that involve only X(k) and U(k)). Inputs and outputs
are in the transcription's own order, so the controller's warm start is the same for every solver.
A row that couples two stages (the discrete-time CBC, for example) cannot be placed: a clear error.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from mamp.nmpc.ocp import Transcription
from mamp.repro.errors import ParameterError

QP_SOLVERS = ("hpipm", "osqp", "qrqp")


@dataclass(frozen=True)
class StageLayout:
    """The stage order of a multiple-shooting transcription.

    ``w_order``: variable indices in stage order; ``g_order``: row indices of the staged problem
    (model rows and stage rows, the initial row X(0) = x0 left out: it becomes a bound);
    ``init_rows``: the rows of X(0) = x0; ``x0_vars``: the variables of X(0); ``nx``, ``nu``, ``ng``: sizes
    per stage (length N + 1).
    """

    w_order: np.ndarray
    g_order: np.ndarray
    init_rows: np.ndarray
    x0_vars: np.ndarray
    nx: list[int]
    nu: list[int]
    ng: list[int]

    @property
    def horizon(self) -> int:
        """N, the number of stages with an input."""
        return len(self.nx) - 1


def stage_layout(t: Transcription) -> StageLayout:
    """Order variables and rows by stage (see the module docstring); raise if a row spans two stages.

    Parameters
    ----------
    t : Transcription
        A multiple-shooting transcription without soft rows.

    Returns
    -------
    StageLayout
        The permutations and the sizes per stage.

    Raises
    ------
    ParameterError
        Single shooting, soft rows, or a row that involves two stages.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost, build, stage_layout
    >>> layout = stage_layout(build(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),))))
    >>> layout.horizon, layout.nx, layout.nu
    (5, [3, 3, 3, 3, 3, 3], [2, 2, 2, 2, 2, 0])
    """
    spec = t.spec
    if spec.shooting != "multiple":
        raise ParameterError("the structure-exploiting solvers need shooting='multiple' (states as variables)")
    if t.slack.stop > t.slack.start:
        raise ParameterError("soft rows (soft_weight > 0) add slack variables outside the stages: use ipopt")
    m, n = spec.n_agents, spec.horizon
    s, c = spec.dynamics.nx * m, spec.dynamics.nu * m
    stage_of_var = np.empty(s * (n + 1) + c * n, dtype=int)
    w_order = []
    for k in range(n + 1):
        xs = np.arange(s * k, s * (k + 1))
        stage_of_var[xs] = k
        w_order.append(xs)
        if k < n:
            us = s * (n + 1) + np.arange(c * k, c * (k + 1))
            stage_of_var[us] = k
            w_order.append(us)
    jac = ca.jacobian(t.nlp["g"], t.nlp["x"]).sparsity().T   # column r of the transpose: variables of row r
    colind, rows = np.asarray(jac.colind()), np.asarray(jac.row())
    n_model = s * (n + 1)                                  # X(0) = x0, then N model blocks
    stage_rows: dict[int, list[int]] = {k: [] for k in range(n + 1)}
    for r in range(n_model, jac.size2()):
        stages = set(stage_of_var[rows[colind[r]:colind[r + 1]]].tolist())
        if len(stages) != 1:
            raise ParameterError(f"constraint row {r} involves stages {sorted(stages)}: the structure-exploiting "
                                 "solvers need every row within one stage (use ipopt for this problem, or a "
                                 "stage-wise form such as the continuous CBC)")
        stage_rows[stages.pop()].append(r)
    g_order = []
    for k in range(n):
        g_order.extend(range(s * (k + 1), s * (k + 2)))
        g_order.extend(stage_rows[k])
    g_order.extend(stage_rows[n])
    return StageLayout(np.concatenate(w_order), np.asarray(g_order, dtype=int), np.arange(s), np.arange(s),
                       [s] * (n + 1), [c] * n + [0], [len(stage_rows[k]) for k in range(n + 1)])


class StagedNlpSolver:
    """FATROP on the stage-ordered NLP (the initial rows kept as stage-0 equality rows), same calling
    convention as a CasADi ``nlpsol`` function in the transcription's order.

    Called as ``solver(x0=..., p=..., lbx=..., ubx=..., lbg=..., ubg=..., lam_x0=..., lam_g0=...)`` it returns
    ``{"x", "f", "lam_x", "lam_g"}``; :meth:`stats` reports the last call.

    Parameters
    ----------
    t : Transcription
        A multiple-shooting transcription (:func:`stage_layout`).
    options : Mapping or None, optional
        ``{"fatrop": {...}}``: options passed to FATROP.

    Raises
    ------
    ParameterError
        The transcription cannot be ordered by stage (:func:`stage_layout`).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost, StagedNlpSolver, build
    >>> t = build(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),)))
    >>> solver = StagedNlpSolver(t)
    >>> p = t.parameter_vector({"x0": np.zeros(3), "x_ref": np.array([1.0, 0.0, 0.0])})
    >>> out = solver(x0=np.zeros(t.lbw.size), p=p, lbx=t.lbw, ubx=t.ubw, lbg=t.lbg, ubg=t.ubg)
    >>> solver.stats()["success"]
    True
    """

    def __init__(self, t: Transcription, options: Mapping[str, Any] | None = None) -> None:
        layout = stage_layout(t)
        s = layout.nx[0]
        # stage 0: its model row, then X(0) = x0 as stage-0 rows; then the other stages
        order = np.concatenate([layout.g_order[:s], layout.init_rows, layout.g_order[s:]])
        self._w, self._g = layout.w_order, order
        ng = [layout.ng[0] + s] + layout.ng[1:]
        nlp = {"x": t.nlp["x"][layout.w_order.tolist()], "p": t.nlp["p"], "f": t.nlp["f"],
               "g": t.nlp["g"][order.tolist()]}
        opts = {"structure_detection": "manual", "N": layout.horizon, "nx": layout.nx, "nu": layout.nu, "ng": ng,
                "print_time": False, "error_on_fail": False,
                "fatrop": {"print_level": 0, **dict((options or {}).get("fatrop", {}))}}
        self._solver = ca.nlpsol("nmpc_fatrop", "fatrop", nlp, opts)

    def __call__(self, **args: Any) -> dict[str, Any]:
        w, g = self._w, self._g
        call = {"p": args["p"]}
        for name in ("x0", "lbx", "ubx", "lam_x0"):
            if name in args:
                call[name] = np.asarray(args[name], dtype=float).ravel()[w]
        for name in ("lbg", "ubg", "lam_g0"):
            if name in args:
                call[name] = np.asarray(args[name], dtype=float).ravel()[g]
        out = self._solver(**call)
        x, lam_x, lam_g = np.empty(w.size), np.empty(w.size), np.empty(g.size)
        x[w], lam_x[w] = np.asarray(out["x"]).ravel(), np.asarray(out["lam_x"]).ravel()
        lam_g[g] = np.asarray(out["lam_g"]).ravel()
        return {"x": x, "f": float(out["f"]), "lam_x": lam_x, "lam_g": lam_g}

    def stats(self) -> dict[str, Any]:
        """The last call's record, as a CasADi solver's.

        Returns
        -------
        dict
            ``success`` (bool), ``return_status`` (str) and ``iter_count`` (int).
        """
        st = self._solver.stats()
        success = bool(st.get("success", False))
        return {"success": success, "return_status": str(st.get("return_status", "unknown")),
                "iter_count": int(st.get("iter_count", -1))}


class GaussNewtonSqp:
    """SQP with the Gauss-Newton Hessian on the stage-ordered NLP; ``max_iter = 1`` is the RTI.

    Each iteration linearizes the model and constraint rows at the iterate w and solves the QP
    ``min 1/2 d' H d + grad f' d`` subject to ``lbg <= g(w) + J d <= ubg`` and ``lbw <= w + d <= ubw``,
    with H the Hessian of the cost alone plus ``regularization`` I (the terminal state has no cost; a
    larger value is a Levenberg-Marquardt damping that makes the iteration converge where the dynamics'
    curvature matters, measured: 0.1 converges on a two-robot crossing where 1e-3 stalls),
    X(0) fixed by equal bounds, and takes the step found by a backtracking line search on the exact L1
    merit function. It stops when ``max |d| <= tol`` or after ``max_iter`` iterations (a fixed budget
    per sample: the real-time iteration and its multi-step variants); success means every QP was
    solved and, with ``require_convergence``, that the step converged within the budget. A QP can be
    infeasible where the NLP is not (one linearized step cannot push a measured pair out of d_min): the
    controller's ``rescue_soft_weight`` then solves the step by IPOPT with soft rows. Infinite bounds are replaced by ``big`` times the scale of the row (interior-point QP
    solvers need finite ones).

    Called like a CasADi ``nlpsol`` function (``x0``, ``p``, ``lbx``, ``ubx``, ``lbg``, ``ubg``) it returns
    ``{"x", "f", "lam_x", "lam_g"}``; :meth:`stats` reports the last call.

    Parameters
    ----------
    t : Transcription
        A multiple-shooting transcription (:func:`stage_layout`).
    qp_solver : {"hpipm", "osqp", "qrqp"}, optional
        The QP solver.
    max_iter : int, optional
        QPs per call, >= 1.
    tol : float, optional
        Converged when the largest step entry is at most this.
    qp_options : Mapping or None, optional
        ``{"hpipm": {...}}`` or ``{"osqp": {...}}``: options passed to the QP solver.
    regularization : float, optional
        Added to the Hessian's diagonal, > 0.
    big : float, optional
        Scale of the finite stand-ins of infinite bounds.
    require_convergence : bool, optional
        A call that has not converged within ``max_iter`` is a failure.
    max_cpu_time_s : float or None, optional
        No further QP once this CPU time has passed [s].

    Raises
    ------
    ParameterError
        An unknown QP solver, a bad ``max_iter`` or ``regularization``, or a transcription that cannot be
        ordered by stage.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import GaussNewtonSqp, OcpSpec, QuadraticCost, build
    >>> t = build(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),)))
    >>> sqp = GaussNewtonSqp(t)
    >>> p = t.parameter_vector({"x0": np.zeros(3), "x_ref": np.array([1.0, 0.0, 0.0])})
    >>> out = sqp(x0=np.zeros(t.lbw.size), p=p, lbx=t.lbw, ubx=t.ubw, lbg=t.lbg, ubg=t.ubg)
    >>> sqp.stats()
    {'success': True, 'return_status': 'Real_Time_Iteration', 'iter_count': 1}
    """

    def __init__(self, t: Transcription, qp_solver: str = "hpipm", max_iter: int = 1, tol: float = 1e-6,
                 qp_options: Mapping[str, Any] | None = None, regularization: float = 1e-8,
                 big: float = 1e3, require_convergence: bool = False,
                 max_cpu_time_s: float | None = None) -> None:
        if qp_solver not in QP_SOLVERS:
            raise ParameterError(f"qp_solver must be one of {QP_SOLVERS}, got {qp_solver!r}")
        if isinstance(max_iter, bool) or not isinstance(max_iter, int) or max_iter < 1:
            raise ParameterError(f"max_iter must be a positive integer, got {max_iter!r}")
        if not (np.isfinite(regularization) and regularization > 0):
            raise ParameterError(f"regularization must be a positive number, got {regularization}")
        self.layout = layout = stage_layout(t)
        self.t, self.max_iter, self.tol, self.big = t, max_iter, float(tol), float(big)
        self.require_convergence = require_convergence
        self.max_cpu_time_s = max_cpu_time_s
        w, p = t.nlp["x"], t.nlp["p"]
        wo, go = layout.w_order.tolist(), layout.g_order.tolist()
        g = t.nlp["g"][go]
        hess = ca.hessian(t.nlp["f"], w)[0][wo, wo]
        self._linearize = ca.Function("linearize", [w, p], [hess, ca.gradient(t.nlp["f"], w)[wo],
                                                             ca.jacobian(g, w)[:, wo], g, t.nlp["f"]])
        self._objective = ca.Function("objective", [w, p], [t.nlp["f"]])
        self._merit_terms = ca.Function("merit_terms", [w, p], [t.nlp["f"], g])
        h_sp = self._linearize.sparsity_out(0) + ca.Sparsity.diag(w.shape[0])
        self._reg = regularization * ca.DM.eye(w.shape[0])
        opts: dict[str, Any] = {"error_on_fail": False}
        user = dict(qp_options or {})
        if qp_solver == "hpipm":
            opts.update({"N": layout.horizon, "nx": layout.nx, "nu": layout.nu, "ng": layout.ng,
                         "hpipm": {"mode": "speed", "iter_max": 50, **user.get("hpipm", {})}})
        elif qp_solver == "osqp":
            opts["osqp"] = {"verbose": False, "eps_abs": 1e-7, "eps_rel": 1e-7, "max_iter": 10000,
                            "polish": True, **user.get("osqp", {})}
        else:
            opts.update({"print_iter": False, "print_header": False, "print_info": False})
        self.qp = ca.conic("nmpc_qp", qp_solver, {"h": h_sp, "a": self._linearize.sparsity_out(2)}, opts)
        self._stats: dict[str, Any] = {}
        self._penalty = 10.0      # L1 merit penalty nu, raised to twice the largest QP multiplier seen

    def _finite(self, bound: np.ndarray, value: np.ndarray) -> np.ndarray:
        scale = self.big * (1.0 + np.abs(value))
        return np.where(np.isfinite(bound), bound, np.sign(bound) * scale)

    def __call__(self, **args: Any) -> dict[str, Any]:
        layout, t = self.layout, self.t
        w = np.asarray(args["x0"], dtype=float).ravel().copy()
        p = args["p"]
        lbw, ubw = np.asarray(args["lbx"], float).copy(), np.asarray(args["ubx"], float).copy()
        lbg_all, ubg_all = np.asarray(args["lbg"], float), np.asarray(args["ubg"], float)
        x0 = np.asarray(p, float)[t.parameter_slices["x0"][0]]
        lbw[layout.x0_vars] = ubw[layout.x0_vars] = x0           # X(0) = x0 as a bound, not a row
        w[layout.x0_vars] = x0
        lbg, ubg = lbg_all[layout.g_order], ubg_all[layout.g_order]
        wo = layout.w_order
        status, iters, converged, ok = "Solve_Succeeded", 0, False, True
        lam_x, lam_a = np.zeros(w.size), np.zeros(lbg.size)
        cpu_start = time.process_time()
        for _ in range(self.max_iter):
            if iters and self.max_cpu_time_s is not None and time.process_time() - cpu_start >= self.max_cpu_time_s:
                break                                            # no time for another QP: keep the last iterate
            hess, grad, jac, gval, f_here = self._linearize(w, p)
            gval = np.asarray(gval).ravel()
            d_lo, d_hi = self._finite(lbw - w, w)[wo], self._finite(ubw - w, w)[wo]
            a_lo, a_hi = self._finite(lbg - gval, gval), self._finite(ubg - gval, gval)
            sol = self.qp(h=hess + self._reg, g=grad, a=jac, lba=a_lo, uba=a_hi, lbx=d_lo, ubx=d_hi)
            qp_stats = self.qp.stats()
            iters += 1
            if not qp_stats.get("success", False):
                ok, status = False, f"QP_Failed ({qp_stats.get('return_status', 'unknown')})"
                break
            step = np.empty(w.size)
            step[wo] = np.asarray(sol["x"]).ravel()
            lam_x[wo], lam_a = np.asarray(sol["lam_x"]).ravel(), np.asarray(sol["lam_a"]).ravel()
            self._penalty = max(self._penalty, 2.0 * float(np.max(np.abs(lam_a), initial=0.0)))
            merit_here = (float(f_here), self._violation(gval, lbg, ubg))   # the merit at w, from the linearization
            alpha = self._line_search(w, step, p, lbg, ubg, float(np.asarray(grad).ravel() @ step[wo]), merit_here)
            step = alpha * step
            w = w + step
            if np.max(np.abs(step)) <= self.tol:
                converged = True
                break
        f_value = float(self._objective(w, p))
        if ok and not converged:
            if self.require_convergence:
                ok, status = False, "Maximum_Iterations_Exceeded"
            else:
                status = "Real_Time_Iteration" if self.max_iter == 1 else "Iteration_Budget_Used"
        lam_g = np.zeros(lbg_all.size)
        lam_g[layout.g_order] = lam_a
        lam_g[layout.init_rows] = lam_x[layout.x0_vars]          # the fixed bound's multiplier is X(0)'s row's
        lam_x[layout.x0_vars] = 0.0
        self._stats = {"success": ok, "return_status": status, "iter_count": iters}
        return {"x": w, "f": f_value, "lam_x": lam_x, "lam_g": lam_g}

    def _violation(self, g: np.ndarray, lbg: np.ndarray, ubg: np.ndarray) -> float:
        return float(np.sum(np.maximum(lbg - g, 0.0)) + np.sum(np.maximum(g - ubg, 0.0)))

    def _line_search(self, w: np.ndarray, step: np.ndarray, p: Any, lbg: np.ndarray, ubg: np.ndarray,
                     slope_f: float, at_w: tuple[float, float]) -> float:
        """Backtracking on the exact L1 merit ``f + nu * violation`` (Armijo, halving, at most 10 times).

        The QP step is a descent direction of the merit for a penalty ``nu`` above the QP's multipliers;
        the bounds hold along the whole step (the QP's box is the bounds' box), so only rows are penalized.
        ``at_w``: the cost and the violation at ``w`` (already evaluated with the linearization).
        """
        def merit(x: np.ndarray) -> tuple[float, float]:
            f, g = self._merit_terms(x, p)
            v = self._violation(np.asarray(g).ravel(), lbg, ubg)
            return float(f) + self._penalty * v, v
        v0 = at_w[1]
        phi0 = at_w[0] + self._penalty * v0
        slope = slope_f - self._penalty * v0        # directional derivative of the merit along the step
        alpha = 1.0
        for _ in range(10):
            phi, _ = merit(w + alpha * step)
            if phi <= phi0 + 1e-4 * alpha * min(slope, 0.0):
                return alpha
            alpha *= 0.5
        return alpha

    def stats(self) -> dict[str, Any]:
        """The last call's record, as a CasADi solver's.

        Returns
        -------
        dict
            ``success`` (bool), ``return_status`` (str) and ``iter_count`` (int).
        """
        return dict(self._stats)
