"""The optimal control problem of the NMPC, built once from pluggable pieces (CasADi).

The problem of Eq. (3.69): minimize a sum of cost pieces over the horizon subject to the
prediction model (by default the Euler unicycle of Eq. 3.57-3.58, one per agent), the
state and input bounds, ``X(0) = X_c(k)`` and any number of constraint pieces (the
pairwise distances of Eq. 3.68 here; obstacles, barrier conditions or learned barriers
in Sec. 3.4-3.5). Everything that changes from one step to the next (the measured state,
goals, reference trajectories, obstacle positions, network weights) is a named CasADi
parameter that a piece declares, so the NLP is built once per scenario and only its
parameter vector changes.

Two transcriptions: ``multiple`` shooting (states and inputs are decision variables and
the model is an equality constraint, as in Eq. 3.69) and ``single`` shooting (inputs only;
the states are rolled out from ``X(0)``, the formulation of Eq. 3.60).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import casadi as ca
import numpy as np

from mamp.repro.errors import ParameterError, require_int_at_least, require_positive

SHOOTING = ("multiple", "single")
DISTANCE_STAGES = ("next", "current")   # PairwiseDistance rows on X(1)..X(N) (Eq. 3.69) or X(0)..X(N-1) (scripts)


@dataclass(frozen=True)
class Dynamics:
    """A discrete model ``x+ = step(x, u, dt)`` of one agent (symbolic CasADi).

    Parameters
    ----------
    nx, nu : int
        Sizes of the agent's state and input.
    step : callable
        ``step(x, u, dt) -> x+`` on CasADi symbols: x (nx,), u (nu,), dt the sample time Ts [s].
    name : str, optional
        A label for reports.
    rhs : callable or None, optional
        The continuous vector field ``f(x, u)``, needed by the continuous CBCs (their Lie derivatives,
        :mod:`mamp.nmpc.barriers`); None when the model has none.

    Examples
    --------
    >>> from mamp.nmpc import EULER_UNICYCLE
    >>> EULER_UNICYCLE.nx, EULER_UNICYCLE.nu, EULER_UNICYCLE.name
    (3, 2, 'Euler unicycle, Eq. (3.57)')
    """

    nx: int
    nu: int
    step: Callable[[ca.SX, ca.SX, float], ca.SX]
    name: str = ""
    rhs: Callable[[ca.SX, ca.SX], ca.SX] | None = None   # continuous f(x, u), for Lie derivatives (CBCs)


def euler_unicycle_step(x: ca.SX, u: ca.SX, dt: float) -> ca.SX:
    """Forward-Euler unicycle, Eq. (3.57)-(3.58): ``x + f(x, u) Ts`` with f of Eq. (3.56).

    Parameters
    ----------
    x : casadi.SX
        State ``[x, y, theta]`` (3,).
    u : casadi.SX
        Input ``[v, omega]`` (2,).
    dt : float
        Sample time Ts [s].

    Returns
    -------
    casadi.SX
        The next state (3,).

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import euler_unicycle_step
    >>> print(euler_unicycle_step(ca.DM([0, 0, 0]), ca.DM([1, 0.5]), 0.1))
    [0.1, 0, 0.05]
    """
    return ca.vertcat(x[0] + u[0] * ca.cos(x[2]) * dt, x[1] + u[0] * ca.sin(x[2]) * dt, x[2] + u[1] * dt)


def unicycle_rhs(x: ca.SX, u: ca.SX) -> ca.SX:
    """Eq. (3.56): ``[v cos(theta), v sin(theta), omega]``.

    Parameters
    ----------
    x : casadi.SX
        State ``[x, y, theta]`` (3,).
    u : casadi.SX
        Input ``[v, omega]`` (2,).

    Returns
    -------
    casadi.SX
        The state's rate (3,).

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import unicycle_rhs
    >>> print(unicycle_rhs(ca.DM([0, 0, 0]), ca.DM([1, 0.5])))
    [1, 0, 0.5]
    """
    return ca.vertcat(u[0] * ca.cos(x[2]), u[0] * ca.sin(x[2]), u[1])


#: The forward-Euler unicycle of Eq. (3.57)-(3.58), with its vector field (Eq. 3.56): the default prediction
#: model of :class:`OcpSpec`.
EULER_UNICYCLE = Dynamics(3, 2, euler_unicycle_step, "Euler unicycle, Eq. (3.57)", unicycle_rhs)


def exact_unicycle_step(x: ca.SX, u: ca.SX, dt: float) -> ca.SX:
    """Eq. (3.56) integrated exactly over one Ts with the inputs held (zero-order hold).

    With h = w Ts / 2 the chord is ``v Ts sinc(h)`` along the mid-step heading ``theta + h``
    (``sinc(h) = sin(h) / h``, its Taylor series near 0): the plant of the closed loop, used as
    an alternative prediction model to Eq. (3.57).

    Parameters
    ----------
    x : casadi.SX
        State ``[x, y, theta]`` (3,).
    u : casadi.SX
        Input ``[v, omega]`` (2,), held over the step.
    dt : float
        Sample time Ts [s].

    Returns
    -------
    casadi.SX
        The state after Ts (3,).

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import exact_unicycle_step
    >>> x = exact_unicycle_step(ca.DM([0, 0, 0]), ca.DM([1, 0.5]), 0.1)
    >>> [round(float(value), 4) for value in ca.vertsplit(x)]
    [0.1, 0.0025, 0.05]
    """
    half = u[1] * dt / 2
    sinc = ca.if_else(ca.fabs(half) < 1e-4, 1 - half**2 / 6, ca.sin(half) / half)
    chord = u[0] * dt * sinc
    return ca.vertcat(x[0] + chord * ca.cos(x[2] + half), x[1] + chord * ca.sin(x[2] + half), x[2] + u[1] * dt)


#: The unicycle integrated exactly over Ts with the inputs held (:func:`exact_unicycle_step`), with the vector
#: field of Eq. (3.56): the plant as a prediction model (``prediction: exact`` in a Sec. 3.3 scenario).
EXACT_UNICYCLE = Dynamics(3, 2, exact_unicycle_step, "exact unicycle over Ts (Eq. 3.56, zero-order hold)",
                          unicycle_rhs)
#: The prediction models by name (a scenario's ``prediction``): ``"euler"`` (:data:`EULER_UNICYCLE`) and
#: ``"exact"`` (:data:`EXACT_UNICYCLE`).
PREDICTION_MODELS = {"euler": EULER_UNICYCLE, "exact": EXACT_UNICYCLE}


def offset_unicycle_rhs(x: ca.SX, u: ca.SX, a: float) -> ca.SX:
    """Eq. (3.94), consistent form: the point ``a`` ahead of the axle,
    ``[v cos(theta) - a omega sin(theta), v sin(theta) + a omega cos(theta), omega]``."""
    c, s = ca.cos(x[2]), ca.sin(x[2])
    return ca.vertcat(u[0] * c - a * u[1] * s, u[0] * s + a * u[1] * c, u[1])


def offset_unicycle(a: float, model: str = "euler") -> Dynamics:
    """The modified unicycle (Eq. 3.94) with offset ``a`` [m] as a prediction model.

    ``"euler"``: ``x + f(x, u) Ts`` (Eq. 3.94, the model of Sec. 3.4-3.5); ``"exact"``: the axle's exact
    arc over Ts (:func:`exact_unicycle_step`) with the point kept ``a`` ahead (the plant, zero-order hold).

    Parameters
    ----------
    a : float
        Offset of the controlled point ahead of the wheel axle [m], > 0.
    model : {"euler", "exact"}, optional
        The discretization.

    Returns
    -------
    Dynamics
        3 states (the point's pose), 2 inputs, with the continuous vector field of Eq. (3.94) as ``rhs``.

    Raises
    ------
    ParameterError
        ``a`` is not a positive number, or ``model`` is neither name.

    Examples
    --------
    >>> from mamp.nmpc import offset_unicycle
    >>> offset_unicycle(0.1).name
    'Euler modified unicycle, Eq. (3.94), a = 0.1 m'
    """
    a = require_positive("a", a)
    if model not in ("euler", "exact"):
        raise ParameterError(f"model must be 'euler' or 'exact', got {model!r}")

    def rhs(x: ca.SX, u: ca.SX) -> ca.SX:
        return offset_unicycle_rhs(x, u, a)

    if model == "euler":
        def step(x: ca.SX, u: ca.SX, dt: float) -> ca.SX:
            return x + rhs(x, u) * dt
        return Dynamics(3, 2, step, f"Euler modified unicycle, Eq. (3.94), a = {a:g} m", rhs)

    def step(x: ca.SX, u: ca.SX, dt: float) -> ca.SX:
        axle = ca.vertcat(x[0] - a * ca.cos(x[2]), x[1] - a * ca.sin(x[2]), x[2])
        nxt = exact_unicycle_step(axle, u, dt)
        return ca.vertcat(nxt[0] + a * ca.cos(nxt[2]), nxt[1] + a * ca.sin(nxt[2]), nxt[2])
    return Dynamics(3, 2, step, f"exact modified unicycle over Ts (Eq. 3.94), a = {a:g} m", rhs)


def linear_dynamics(a: np.ndarray, b: np.ndarray) -> Dynamics:
    """``x+ = A x + B u`` (for cross-checks against the discrete LQR); ``dt`` is unused.

    Parameters
    ----------
    a : array_like
        A, square (n, n).
    b : array_like
        B (n, p).

    Returns
    -------
    Dynamics
        n states, p inputs, no continuous vector field.

    Raises
    ------
    ParameterError
        A is not square or B has not as many rows.

    Examples
    --------
    >>> import casadi as ca
    >>> import numpy as np
    >>> from mamp.nmpc import linear_dynamics
    >>> model = linear_dynamics(np.eye(2), np.eye(2))
    >>> print(model.step(ca.DM([1, 2]), ca.DM([0.5, 0.5]), 0.1))
    [1.5, 2.5]
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.ndim != 2 or a.shape[0] != a.shape[1] or b.ndim != 2 or b.shape[0] != a.shape[0]:
        raise ParameterError(f"A must be square and B have as many rows, got A {a.shape}, B {b.shape}")
    return Dynamics(a.shape[0], b.shape[1], lambda x, u, dt: ca.mtimes(ca.DM(a), x) + ca.mtimes(ca.DM(b), u),
                    "linear")


@dataclass(frozen=True)
class Context:
    """What a piece sees: the stacked states ``X`` (nx m, N+1), inputs ``U`` (nu m, N), parameters.

    :func:`build` makes it; a piece reads it in ``expression(ctx)`` or ``build(ctx)``.

    Parameters
    ----------
    X : casadi.SX
        Predicted states (nx m, N+1), agent by agent in each column (Eq. 3.65); in single shooting,
        expressions of ``x0`` and ``U``.
    U : casadi.SX
        Inputs (nu m, N).
    p : Mapping of str to casadi.SX
        The NLP parameters by name (``x0`` and every piece's), with their declared shapes.
    n_agents, horizon : int
        Agents m and horizon N.
    dt : float
        Sample time Ts [s].
    nx, nu : int
        State and input size of one agent.
    dynamics : Dynamics or None, optional
        The prediction model (for its vector field, :meth:`velocity`).

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import EULER_UNICYCLE, Context
    >>> ctx = Context(ca.SX.sym("X", 6, 3), ca.SX.sym("U", 4, 2), {}, 2, 2, 0.1, 3, 2, EULER_UNICYCLE)
    >>> print(ctx.state(1, 0))
    [X_3, X_4, X_5]
    """

    X: ca.SX
    U: ca.SX
    p: Mapping[str, ca.SX]
    n_agents: int
    horizon: int
    dt: float
    nx: int
    nu: int
    dynamics: Dynamics | None = None

    def state(self, agent: int, k: int) -> ca.SX:
        """State of one agent at step k of the horizon (Eq. 3.65 stacks them by agent).

        Parameters
        ----------
        agent : int
            Agent index, 0..m-1.
        k : int
            Step, 0..N.

        Returns
        -------
        casadi.SX
            The state (nx, 1).
        """
        return self.X[agent * self.nx:(agent + 1) * self.nx, k]

    def input(self, agent: int, k: int) -> ca.SX:
        """Input of one agent at step k (k = 0..N-1).

        Parameters
        ----------
        agent : int
            Agent index, 0..m-1.
        k : int
            Step, 0..N-1.

        Returns
        -------
        casadi.SX
            The input (nu, 1).
        """
        return self.U[agent * self.nu:(agent + 1) * self.nu, k]

    def velocity(self, agent: int, k: int) -> ca.SX:
        """The agent's position rate ``f(x(k), u(k))[:2]`` from the model's continuous vector field.

        Parameters
        ----------
        agent : int
            Agent index, 0..m-1.
        k : int
            Step, 0..N-1 (an input must exist).

        Returns
        -------
        casadi.SX
            The rate of the position (2, 1).

        Raises
        ------
        ParameterError
            The prediction model has no continuous vector field (``Dynamics.rhs``).
        """
        if self.dynamics is None or self.dynamics.rhs is None:
            raise ParameterError("this piece needs a prediction model with a continuous vector field (Dynamics.rhs)")
        return self.dynamics.rhs(self.state(agent, k), self.input(agent, k))[:2]

    def position(self, agent: int, k: int) -> ca.SX:
        """The agent's position (its first two states) at step k.

        Parameters
        ----------
        agent : int
            Agent index, 0..m-1.
        k : int
            Step, 0..N.

        Returns
        -------
        casadi.SX
            The position (2, 1).
        """
        return self.X[agent * self.nx:agent * self.nx + 2, k]


class Piece(Protocol):
    """A cost or constraint piece declares the parameters it reads: name -> (rows, cols)."""

    def parameters(self, n_agents: int, horizon: int) -> Mapping[str, tuple[int, int]]:
        """The NLP parameters the piece reads, with their shapes.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N of the problem.

        Returns
        -------
        Mapping of str to (int, int)
            Name -> (rows, cols); pieces that read the same name must agree on its shape.
        """
        ...


class Cost(Piece, Protocol):
    """A cost piece: its ``parameters`` and a scalar ``expression(ctx)`` added to the objective.

    Any class with these two methods is one (structural typing); see :class:`QuadraticCost`.

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import OcpSpec, build
    >>> class InputEffort:
    ...     def parameters(self, n_agents, horizon):
    ...         return {}
    ...     def expression(self, ctx):
    ...         return ca.sumsqr(ctx.U)
    >>> build(OcpSpec(1, 5, 0.1, (InputEffort(),))).n_parameters   # x0 only
    3
    """

    def expression(self, ctx: Context) -> ca.SX:
        """The piece's term of the objective.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        casadi.SX
            A scalar expression of ``ctx.X``, ``ctx.U`` and ``ctx.p``.
        """
        ...


class Constraint(Piece, Protocol):
    """A constraint piece: its ``parameters`` and ``build(ctx)``, rows with their lower and upper bounds.

    A piece may also define ``check(values, start, n_agents)``, which raises a ParameterError naming the
    parameter for a value the piece cannot work with (called before every solve with the named values, ``x0``
    included) and, when ``start`` is True, for an infeasible start; ``soft_weight`` (soft rows, as
    :class:`PairwiseDistance`); and ``staged = True``: its rows come in N equal blocks, one per step (so the
    controller shifts their multipliers).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost, build
    >>> class RightHalfPlane:
    ...     def parameters(self, n_agents, horizon):
    ...         return {}
    ...     def build(self, ctx):
    ...         rows = [ctx.position(0, k)[0] for k in range(1, ctx.horizon + 1)]   # x(k) >= 0
    ...         return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (RightHalfPlane(),))
    >>> build(spec).lbg.size   # X(0) = x0 (3 rows), the model (5 x 3), the piece (5)
    23
    """

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """The piece's constraint rows.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            Scalar expressions.
        lower, upper : numpy.ndarray
            Their bounds, one per row (``lower <= row <= upper``).
        """
        ...

# A piece may also define ``check(values, start, n_agents)``: raise a ParameterError naming the parameter for a
# value it cannot work with (called with the named parameter values, ``x0`` included, before every
# solve), and, when ``start`` is True (before the first solve of a run), for an infeasible start.


def _require_square(name: str, matrix: np.ndarray) -> None:
    """Refuse a weight that is not a square 2-D matrix: a vector is not read as a diagonal."""
    shape = np.shape(matrix)
    if len(shape) != 2 or shape[0] != shape[1]:
        hint = f"np.diag({np.asarray(matrix, dtype=float).tolist()})" if len(shape) == 1 else "np.diag(...)"
        raise ParameterError(f"{name} must be a square matrix, got shape {shape}; for a diagonal weight pass {hint}")


def _weight(name: str, matrix: np.ndarray, size: int, definite: bool) -> np.ndarray:
    matrix = np.asarray(matrix, dtype=float)
    if matrix.shape != (size, size):
        raise ParameterError(f"{name} must be {size} x {size}, got shape {matrix.shape}")
    if not np.allclose(matrix, matrix.T):
        raise ParameterError(f"{name} must be symmetric")
    eig = np.linalg.eigvalsh(matrix)
    if (definite and eig.min() <= 0) or eig.min() < -1e-12:
        raise ParameterError(f"{name} must be positive {'definite' if definite else 'semi-definite'}, "
                             f"smallest eigenvalue {eig.min():.3g}")
    return matrix


@dataclass(frozen=True)
class QuadraticCost:
    """Stage cost Eq. (3.67): ``sum_k ||X(k) - X_ref||^2_Qm + ||U(k) - U_ref||^2_Rm``, k = 0..N-1.

    ``Q`` (nx x nx) and ``R`` (nu x nu) weight each agent (block-diagonal ``I_m (x) Q``,
    Eq. 3.78 read per agent). Both must be square matrices: a diagonal weight is written
    ``np.diag([1, 1, 0.1])``, and a vector is refused (ParameterError), never read as a diagonal.
    ``reference="goal"`` reads a constant parameter ``x_ref`` (nx m, 1) (pose regulation, Eq. 3.66);
    ``"trajectory"`` reads ``x_ref`` (nx m, N+1) and ``u_ref`` (nu m, N) (trajectory tracking, Eq. 3.59).

    Parameters
    ----------
    Q : array_like
        State weight of one agent (nx, nx), symmetric positive semi-definite.
    R : array_like
        Input weight of one agent (nu, nu), symmetric positive definite.
    reference : {"goal", "trajectory"}, optional
        What ``x_ref`` is: a constant goal, or a reference trajectory with ``u_ref``.

    Raises
    ------
    ParameterError
        ``Q`` or ``R`` is not a square matrix, or ``reference`` is neither name; at :func:`build`, a weight of
        the wrong size, not symmetric or not (semi-)definite.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import QuadraticCost
    >>> cost = QuadraticCost(np.diag([1.0, 1.0, 0.1]), np.diag([0.1, 0.1]))
    >>> cost.parameters(n_agents=2, horizon=5)
    {'x_ref': (6, 1)}
    >>> QuadraticCost(np.ones(3), np.eye(2))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mamp.repro.errors.ParameterError: Q must be a square matrix, got shape (3,); ... pass np.diag([1.0, 1.0, 1.0])
    """

    Q: np.ndarray
    R: np.ndarray
    reference: str = "goal"

    def __post_init__(self) -> None:
        if self.reference not in ("goal", "trajectory"):
            raise ParameterError(f"reference must be 'goal' or 'trajectory', got {self.reference!r}")
        _require_square("Q", self.Q)
        _require_square("R", self.R)

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """The reference it reads: ``x_ref`` (and ``u_ref`` for a trajectory).

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            ``{"x_ref": (nx m, 1)}`` (goal) or ``{"x_ref": (nx m, N+1), "u_ref": (nu m, N)}`` (trajectory).
        """
        nx, nu = np.shape(self.Q)[0], np.shape(self.R)[0]
        if self.reference == "goal":
            return {"x_ref": (nx * n_agents, 1)}
        return {"x_ref": (nx * n_agents, horizon + 1), "u_ref": (nu * n_agents, horizon)}

    def expression(self, ctx: Context) -> ca.SX:
        """The stage cost summed over k = 0..N-1.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        casadi.SX
            A scalar.

        Raises
        ------
        ParameterError
            A weight of the wrong size, not symmetric, or not (semi-)definite.
        """
        q = np.kron(np.eye(ctx.n_agents), _weight("Q", self.Q, ctx.nx, False))
        r = np.kron(np.eye(ctx.n_agents), _weight("R", self.R, ctx.nu, True))
        total = 0
        for k in range(ctx.horizon):
            if self.reference == "goal":
                e, du = ctx.X[:, k] - ctx.p["x_ref"], ctx.U[:, k]
            else:
                e, du = ctx.X[:, k] - ctx.p["x_ref"][:, k], ctx.U[:, k] - ctx.p["u_ref"][:, k]
            total += ca.bilin(ca.DM(q), e, e) + ca.bilin(ca.DM(r), du, du)
        return total


@dataclass(frozen=True)
class TerminalCost:
    """``||X(N) - X_ref||^2_P`` with a full (nx m x nx m) matrix P (not used by Sec. 3.3; cross-checks).

    Parameters
    ----------
    P : array_like
        Terminal weight (nx m, nx m), symmetric positive semi-definite.
    reference : {"goal", "trajectory"}, optional
        ``x_ref`` is a goal (nx m, 1), or a trajectory (nx m, N+1) of which the last column is used.

    Raises
    ------
    ParameterError
        ``P`` is not a square matrix; at :func:`build`, of the wrong size, not symmetric or indefinite.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import TerminalCost
    >>> TerminalCost(np.eye(3)).parameters(n_agents=1, horizon=5)
    {'x_ref': (3, 1)}
    """

    P: np.ndarray
    reference: str = "goal"     # "trajectory": the last column of an (nx m, N+1) x_ref

    def __post_init__(self) -> None:
        _require_square("P", self.P)

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """The reference it reads, ``x_ref``.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            ``{"x_ref": (nx m, 1)}`` (goal) or ``{"x_ref": (nx m, N+1)}`` (trajectory).
        """
        return {"x_ref": (np.asarray(self.P).shape[0], 1 if self.reference == "goal" else horizon + 1)}

    def expression(self, ctx: Context) -> ca.SX:
        """The terminal cost on X(N).

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        casadi.SX
            A scalar.

        Raises
        ------
        ParameterError
            ``P`` of the wrong size, not symmetric, or indefinite.
        """
        p = _weight("P", self.P, ctx.nx * ctx.n_agents, False)
        ref = ctx.p["x_ref"] if ctx.p["x_ref"].shape[1] == 1 else ctx.p["x_ref"][:, -1]
        e = ctx.X[:, ctx.horizon] - ref
        return ca.bilin(ca.DM(p), e, e)


def agent_positions(x0: np.ndarray, n_agents: int) -> np.ndarray:
    """(m, 2) positions from a stacked state (m nx,) or (m, nx): each agent's first two states."""
    return np.asarray(x0, dtype=float).reshape(n_agents, -1)[:, :2]


def _closest_pair(x0: np.ndarray, n_agents: int) -> tuple[float, int, int] | None:
    """The smallest distance between two agents' positions in a stacked state (and the pair), or None."""
    p = agent_positions(x0, n_agents)
    if len(p) < 2:
        return None
    i, j = np.triu_indices(len(p), 1)
    d = np.linalg.norm(p[i] - p[j], axis=1)
    k = int(np.argmin(d))
    return float(d[k]), int(i[k]), int(j[k])


@dataclass(frozen=True)
class PairwiseDistance:
    """Eq. (3.68): ``||p_i(k) - p_j(k)|| >= d_min`` for every pair i < j and k = 1..N.

    Written squared (smooth); ``d_min`` is the parameter ``d_min`` (1, 1), so it can
    change without a rebuild. ``soft_weight > 0`` makes the rows soft with an exact L1 penalty
    (slack s >= 0 per row, cost ``soft_weight * sum(s)``): a step is never infeasible, and with a
    weight above the rows' multipliers the solution is the hard one whenever that exists.

    ``stages`` says which predicted states carry the rows: ``"next"`` (default) X(1)..X(N), Eq. (3.69)'s
    rows on x(k+1) for k = 0..N-1; ``"current"`` X(0)..X(N-1), the rows as the author's Sec. 3.3 scripts
    build them (on ``X[:, k]`` inside the loop over k): X(0) is the fixed measured state, so a measured pair
    inside d_min makes the NLP infeasible, and X(N) carries no row.

    Parameters
    ----------
    soft_weight : float, optional
        Weight of the exact L1 penalty on the rows' slacks; 0 (default): hard rows.
    stages : {"next", "current"}, optional
        The predicted states that carry the rows.

    Raises
    ------
    ParameterError
        ``soft_weight`` negative or not finite, or ``stages`` is neither name.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, PairwiseDistance, QuadraticCost, build
    >>> spec = OcpSpec(3, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (PairwiseDistance(),))
    >>> build(spec).n_distance_rows   # 3 pairs at k = 1..5
    15
    """

    soft_weight: float = 0.0
    stages: str = "next"
    staged = True   # its rows come in N equal blocks, one per step (their duals shift)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.soft_weight) and self.soft_weight >= 0):
            raise ParameterError(f"soft_weight must be a finite number >= 0, got {self.soft_weight}")
        if self.stages not in DISTANCE_STAGES:
            raise ParameterError(f"stages must be one of {DISTANCE_STAGES}, got {self.stages!r}")

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """The distance it keeps, ``d_min``.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            ``{"d_min": (1, 1)}``.
        """
        return {"d_min": (1, 1)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
        """Refuse a bad ``d_min`` and, before the first solve, a start with two robots inside it.

        Parameters
        ----------
        values : Mapping of str to array_like
            The named parameter values, ``x0`` included.
        start : bool
            True before the first solve of a run: the start is checked too.
        n_agents : int
            Agents m.

        Raises
        ------
        ParameterError
            ``d_min`` negative or not finite; with ``start``, two robots closer than ``d_min``.
        """
        d_min = float(np.asarray(values["d_min"]).ravel()[0])
        if not (np.isfinite(d_min) and d_min >= 0):
            raise ParameterError(f"d_min must be a finite distance >= 0, got {d_min}")
        if start:
            gap = _closest_pair(np.asarray(values["x0"], dtype=float), n_agents)
            if gap is not None and gap[0] < d_min:
                raise ParameterError(f"no feasible start: robots {gap[1] + 1} and {gap[2] + 1} start {gap[0]:.3g} m "
                                     f"apart, inside d_min = {d_min:g} m (Eq. 3.68)")

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """The rows ``||p_i(k) - p_j(k)||^2 - d_min^2 >= 0``, stage by stage.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            N blocks of m (m - 1) / 2 rows.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.
        """
        rows = []
        first = 1 if self.stages == "next" else 0
        for k in range(first, first + ctx.horizon):
            for i in range(ctx.n_agents):
                for j in range(i + 1, ctx.n_agents):
                    d = ctx.position(i, k) - ctx.position(j, k)
                    rows.append(ca.sumsqr(d) - ctx.p["d_min"] ** 2)
        n = len(rows)
        return rows, np.zeros(n), np.full(n, np.inf)


@dataclass(frozen=True)
class OcpSpec:
    """Everything that fixes the NLP's structure (its numbers that change are parameters).

    Parameters
    ----------
    n_agents : int
        Agents m, >= 1.
    horizon : int
        N_P = N_C (Sec. 3.3.2), >= 1.
    dt : float
        Sample time T_s [s], > 0.
    costs : tuple
        At least one cost piece (:class:`Cost`), their sum the objective.
    constraints : tuple, optional
        Constraint pieces (:class:`Constraint`).
    dynamics : Dynamics, optional
        The prediction model of one agent (default :data:`EULER_UNICYCLE`).
    state_lower, state_upper : tuple of float or None, optional
        Bounds of one agent's state, e.g. ``(-10, -10, -inf)``, on X(1)..X(N); None: unbounded.
    input_lower, input_upper : tuple of float or None, optional
        Bounds of one agent's input, e.g. ``(-0.22, -2.84)``; None: unbounded.
    shooting : {"multiple", "single"}, optional
        The transcription (module docstring).

    Raises
    ------
    ParameterError
        A size, a bound or a name out of its domain (the message names it).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost
    >>> cost = QuadraticCost(np.diag([1.0, 1.0, 0.1]), np.eye(2))
    >>> spec = OcpSpec(2, 5, 0.1, (cost,), input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))
    >>> spec.dynamics.name
    'Euler unicycle, Eq. (3.57)'
    >>> OcpSpec(1, 0, 0.1, (cost,))
    Traceback (most recent call last):
    ...
    mamp.repro.errors.ParameterError: horizon must be an integer >= 1, got 0
    """

    n_agents: int
    horizon: int                       # N_P = N_C (Sec. 3.3.2)
    dt: float                          # T_s [s]
    costs: tuple
    constraints: tuple = ()
    dynamics: Dynamics = EULER_UNICYCLE
    state_lower: tuple[float, ...] | None = None   # per agent, e.g. (-10, -10, -inf)
    state_upper: tuple[float, ...] | None = None
    input_lower: tuple[float, ...] | None = None   # per agent, e.g. (-0.22, -2.84)
    input_upper: tuple[float, ...] | None = None
    shooting: str = "multiple"

    def __post_init__(self) -> None:
        require_int_at_least("n_agents", self.n_agents, 1)
        require_int_at_least("horizon", self.horizon, 1)
        require_positive("dt", self.dt)
        if self.shooting not in SHOOTING:
            raise ParameterError(f"shooting must be one of {SHOOTING}, got {self.shooting!r}")
        if not self.costs:
            raise ParameterError("costs must list at least one cost piece")
        for name, value, size in (("state_lower", self.state_lower, self.dynamics.nx),
                                  ("state_upper", self.state_upper, self.dynamics.nx),
                                  ("input_lower", self.input_lower, self.dynamics.nu),
                                  ("input_upper", self.input_upper, self.dynamics.nu)):
            if value is not None and len(value) != size:
                raise ParameterError(f"{name} needs {size} entries (one per state or input), got {len(value)}")
        for low, high, what in ((self.state_lower, self.state_upper, "state"),
                                (self.input_lower, self.input_upper, "input")):
            if low is not None and high is not None and any(lo > hi for lo, hi in zip(low, high)):
                raise ParameterError(f"{what}_lower must not exceed {what}_upper, got {low} and {high}")


def _block_shift(start: int, blocks: int, size: int) -> np.ndarray:
    """Indices that move ``blocks`` consecutive blocks of ``size`` one block forward (last repeated)."""
    idx = np.arange(start, start + blocks * size).reshape(blocks, size)
    return np.vstack([idx[1:], idx[-1:]]).ravel() if blocks > 1 else idx.ravel()


def _bounds(value, size: int, fill: float, m: int) -> np.ndarray:
    base = np.full(size, fill) if value is None else np.asarray(value, dtype=float)
    return np.tile(base, m)


@dataclass
class Transcription:
    """The built NLP and how to read it: parameter layout, variable layout, bounds."""

    spec: OcpSpec
    nlp: dict
    parameter_slices: dict[str, tuple[slice, tuple[int, int]]]
    n_parameters: int
    lbw: np.ndarray
    ubw: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    unpack: ca.Function          # w, p -> X (nx m, N+1), U (nu m, N)
    pack_guess: Callable[[np.ndarray, np.ndarray], np.ndarray]
    n_distance_rows: int = 0
    w_shift: np.ndarray | None = None     # index map: shifted w = w[w_shift] (one stage forward)
    g_shift: np.ndarray | None = None     # the same for the constraint rows (and their duals)
    checks: tuple = ()                    # pieces' ``check(values, start, n_agents)``: bad values raise before a solve
    slack: slice = field(default_factory=lambda: slice(0, 0))   # the soft rows' slack variables in w (empty: every row hard)

    def check_names(self, values: Mapping[str, np.ndarray]) -> None:
        """Raise a one-line ParameterError naming any unknown or missing parameter, with a did-you-mean."""
        expected = sorted(self.parameter_slices)
        missing = sorted(set(expected) - set(values))
        unknown = sorted(set(values) - set(expected))
        if not (missing or unknown):
            return
        from mamp.repro.config import did_you_mean   # here, not at the top: the engine imports no yaml or jsonschema

        parts = []
        if unknown:
            named = ", ".join(f"{name!r}{did_you_mean(name, missing or expected)}" for name in unknown)
            parts.append(f"unknown NMPC parameter{'s' if len(unknown) > 1 else ''} {named}")
        if missing:
            parts.append(f"missing {missing}" if unknown else f"missing NMPC parameter(s) {missing}")
        raise ParameterError("; ".join(parts) + f"; expected {expected}")

    def check(self, values: Mapping[str, np.ndarray], start: bool = False) -> None:
        """Check the names and finiteness of ``values``, then run every piece's ``check``.

        ``start=True`` also tests the start (nothing overlapping at X(0)).
        """
        self.check_names(values)
        for name in self.parameter_slices:
            value = np.asarray(values[name], dtype=float)
            if not np.all(np.isfinite(value)):
                raise ParameterError(f"NMPC parameter {name!r} must be finite, got {np.count_nonzero(~np.isfinite(value))} "
                                     f"NaN or infinite entries")
        for check in self.checks:
            check(values, start, self.spec.n_agents)

    def parameter_vector(self, values: Mapping[str, np.ndarray]) -> np.ndarray:
        """Flatten named parameter values (column-major, as CasADi) into the NLP's p, after :meth:`check`."""
        p = np.zeros(self.n_parameters)
        self.check(values)
        for name, (where, shape) in self.parameter_slices.items():
            value = np.asarray(values[name], dtype=float)
            if value.ndim == 2 and value.shape == shape:
                p[where] = value.ravel(order="F")
            elif value.size == shape[0] * shape[1] and min(shape) == 1:
                p[where] = value.ravel()
            else:
                raise ParameterError(f"NMPC parameter {name!r} needs shape {shape}, got {value.shape}")
        return p


def build(spec: OcpSpec) -> Transcription:
    """Transcribe Eq. (3.69) (multiple shooting) or Eq. (3.60)-style single shooting, once.

    Parameters
    ----------
    spec : OcpSpec
        The problem.

    Returns
    -------
    Transcription
        The CasADi NLP (``x``, ``p``, ``f``, ``g``), the layout of its parameters and variables, and its
        bounds.

    Raises
    ------
    ParameterError
        Two pieces declare the same parameter with different shapes, or soft rows are two-sided.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost, build
    >>> t = build(OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),)))
    >>> sorted(t.parameter_slices), t.lbw.size   # X (3 x 6) and U (2 x 5)
    (['x0', 'x_ref'], 28)
    """
    m, n, nx, nu = spec.n_agents, spec.horizon, spec.dynamics.nx, spec.dynamics.nu
    shapes: dict[str, tuple[int, int]] = {"x0": (nx * m, 1)}
    for piece in (*spec.costs, *spec.constraints):
        for name, shape in piece.parameters(m, n).items():
            if name in shapes and shapes[name] != shape:
                raise ParameterError(f"pieces disagree on the shape of parameter {name!r}: {shapes[name]} vs {shape}")
            shapes[name] = shape
    symbols, slices, offset = {}, {}, 0
    for name, shape in shapes.items():
        symbols[name] = ca.SX.sym(name, *shape)
        size = shape[0] * shape[1]
        slices[name] = (slice(offset, offset + size), shape)
        offset += size
    p = ca.vertcat(*[ca.vec(symbols[name]) for name in shapes])
    U = ca.SX.sym("U", nu * m, n)

    def step_all(x: ca.SX, u: ca.SX) -> ca.SX:
        return ca.vertcat(*[spec.dynamics.step(x[i * nx:(i + 1) * nx], u[i * nu:(i + 1) * nu], spec.dt)
                            for i in range(m)])

    x_lo, x_hi = _bounds(spec.state_lower, nx, -np.inf, m), _bounds(spec.state_upper, nx, np.inf, m)
    u_lo, u_hi = _bounds(spec.input_lower, nu, -np.inf, m), _bounds(spec.input_upper, nu, np.inf, m)
    g, lbg, ubg = [], [], []
    if spec.shooting == "multiple":
        X = ca.SX.sym("X", nx * m, n + 1)
        g.append(X[:, 0] - symbols["x0"])                    # X(0) = X_c(k)
        lbg.append(np.zeros(nx * m)), ubg.append(np.zeros(nx * m))
        for k in range(n):
            g.append(X[:, k + 1] - step_all(X[:, k], U[:, k]))   # Eq. (3.64)
            lbg.append(np.zeros(nx * m)), ubg.append(np.zeros(nx * m))
        w = ca.vertcat(ca.vec(X), ca.vec(U))
        lbw = np.concatenate([np.tile(np.full(nx * m, -np.inf), 1), np.tile(x_lo, n), np.tile(u_lo, n)])
        ubw = np.concatenate([np.full(nx * m, np.inf), np.tile(x_hi, n), np.tile(u_hi, n)])
        Xexpr = X

        def pack(xg: np.ndarray, ug: np.ndarray) -> np.ndarray:
            return np.concatenate([np.asarray(xg).ravel(order="F"), np.asarray(ug).ravel(order="F")])
    else:
        cols = [symbols["x0"]]
        for k in range(n):
            cols.append(step_all(cols[-1], U[:, k]))
        Xexpr = ca.horzcat(*cols)
        finite = np.isfinite(x_lo) | np.isfinite(x_hi)
        if finite.any():
            idx = np.flatnonzero(finite)
            for k in range(1, n + 1):
                g.append(Xexpr[idx.tolist(), k])
                lbg.append(x_lo[idx]), ubg.append(x_hi[idx])
        w = ca.vec(U)
        lbw, ubw = np.tile(u_lo, n), np.tile(u_hi, n)

        def pack(xg: np.ndarray, ug: np.ndarray) -> np.ndarray:
            return np.asarray(ug).ravel(order="F")
    ctx = Context(Xexpr, U, symbols, m, n, spec.dt, nx, nu, spec.dynamics)
    objective = sum(piece.expression(ctx) for piece in spec.costs)
    if spec.shooting == "multiple":
        s = nx * m
        g_shift = [np.arange(s), _block_shift(s, n, s)]
        w_shift = np.concatenate([np.arange(s), _block_shift(s, n, s) if n > 1 else np.arange(s, 2 * s),
                                  _block_shift(s * (n + 1), n, nu * m)])
        w_shift[:s] = np.arange(s, 2 * s)  # X(0) takes X(1)'s value
    else:
        w_shift = _block_shift(0, n, nu * m)
        if lbg:
            rows_per = len(lbg[0])
            g_shift = [_block_shift(0, n, rows_per)]
        else:
            g_shift = []
    offset_g = sum(len(b) for b in lbg)
    n_distance = 0
    slacks, slack_shift = [], []
    for piece in spec.constraints:
        rows, lo, hi = piece.build(ctx)
        if isinstance(piece, PairwiseDistance):
            n_distance += len(rows)
        if rows:
            count = len(rows)
            staged = getattr(piece, "staged", False) and count % n == 0
            weight = float(getattr(piece, "soft_weight", 0.0) or 0.0)
            if weight > 0:
                # exact L1 penalty (soft rows): row + s >= lo, s >= 0, cost weight * sum(s); with a weight above
                # the rows' multipliers the solution is the hard-constrained one whenever that is feasible
                if np.any(np.isfinite(hi)):
                    raise ParameterError("soft_weight needs one-sided rows (row >= lower bound)")
                slack = ca.SX.sym(f"slack{len(slacks)}", count)
                first = sum(v.shape[0] for v in slacks)
                slacks.append(slack)
                slack_shift.append(_block_shift(first, n, count // n) if staged else np.arange(first, first + count))
                rows = [row + slack[i] for i, row in enumerate(rows)]
                objective = objective + weight * ca.sum1(slack)
            g.append(ca.vertcat(*rows))
            lbg.append(lo), ubg.append(hi)
            g_shift.append(_block_shift(offset_g, n, count // n) if staged else np.arange(offset_g, offset_g + count))
            offset_g += count
    n_slack = sum(v.shape[0] for v in slacks)
    if n_slack:
        base = w.shape[0]
        w = ca.vertcat(w, *slacks)
        lbw, ubw = np.concatenate([lbw, np.zeros(n_slack)]), np.concatenate([ubw, np.full(n_slack, np.inf)])
        w_shift = np.concatenate([w_shift, base + np.concatenate(slack_shift)])
        inner_pack = pack

        def pack(xg: np.ndarray, ug: np.ndarray) -> np.ndarray:
            return np.concatenate([inner_pack(xg, ug), np.zeros(n_slack)])
    nlp = {"x": w, "p": p, "f": objective, "g": ca.vertcat(*g) if g else ca.SX(0, 1)}
    unpack = ca.Function("unpack", [w, p], [Xexpr, U], ["w", "p"], ["X", "U"])
    transcription = Transcription(
        spec, nlp, slices, offset, lbw, ubw,
        np.concatenate(lbg) if lbg else np.zeros(0), np.concatenate(ubg) if ubg else np.zeros(0),
        unpack, pack, n_distance, w_shift, np.concatenate(g_shift) if g_shift else np.zeros(0, dtype=int),
        tuple(piece.check for piece in (*spec.costs, *spec.constraints) if hasattr(piece, "check")))
    transcription.slack = slice(w.shape[0] - n_slack, w.shape[0])
    return transcription
