"""Control barrier conditions (CBCs) as constraint pieces of the NMPC (Sec. 3.4, reused by Sec. 3.5).

A barrier ``h >= 0`` on the safe set (Eq. 3.83) enters the NLP as a CBC at every predicted step
k = 0..N-1 at which an input exists, with gamma(h) = beta h (Sec. 3.4.2):

- ``"continuous"`` (the text's form, Eq. 3.84/3.98): ``grad h . f(x(k), u(k)) + beta h(x(k)) >= 0``, with the
  continuous vector field f of the prediction model (``Dynamics.rhs``; the modified unicycle of Eq. 3.94 makes
  omega appear, relative degree 1);
- ``"discrete"`` (a documented alternative, the discrete-time CBF condition):
  ``h(x(k+1)) - h(x(k)) + beta h(x(k)) >= 0``, 0 < beta < 1, which makes ``h(k) >= (1 - beta)^k h(0)`` along the
  prediction model.

Eq. 3.84 writes k = 1..N_P, but u(N_P) is not a decision variable (U has columns 0..N_P-1); we impose the CBC at
every k where u(k) exists, which includes the applied input u(0). ``steps`` restricts it to the first steps (the
author's NMPC-LBF script imposes it on the first N_P / 2).
Obstacle centres, radii and velocities, the robot radii and beta are NLP parameters (no rebuild when they change).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import casadi as ca
import numpy as np

from mamp.nmpc.ocp import Context, agent_positions
from mamp.repro.errors import ParameterError

#: The two forms of a CBC: ``"continuous"`` (the text's, Eq. 3.84/3.98) and ``"discrete"`` (the discrete-time
#: condition); exported as ``mamp.nmpc.CBC_FORMS``.
FORMS = ("continuous", "discrete")


def _require_form(form: str) -> str:
    if form not in FORMS:
        raise ParameterError(f"form must be one of {FORMS}, got {form!r}")
    return form


def check_beta(beta: float, form: str) -> float:
    """beta > 0 (continuous form) or 0 < beta < 1 (discrete form), else a ParameterError naming beta.

    Parameters
    ----------
    beta : float or array_like
        The class-K gain of gamma(h) = beta h (Sec. 3.4.2); of an array, the first entry.
    form : {"continuous", "discrete"}
        The CBC's form.

    Returns
    -------
    float
        beta.

    Raises
    ------
    ParameterError
        beta out of its range for the form, or an unknown form.

    Examples
    --------
    >>> from mamp.nmpc import check_beta
    >>> check_beta(0.5, "discrete")
    0.5
    >>> check_beta(1.5, "discrete")
    Traceback (most recent call last):
    ...
    mamp.repro.errors.ParameterError: beta must be below 1 in the discrete CBC h(k+1) >= (1 - beta) h(k), got 1.5
    """
    beta = float(np.asarray(beta, dtype=float).ravel()[0])
    if not np.isfinite(beta) or beta <= 0:
        raise ParameterError(f"beta must be positive (gamma(h) = beta h is class K, Sec. 3.4.2), got {beta}")
    if _require_form(form) == "discrete" and beta >= 1:
        raise ParameterError(f"beta must be below 1 in the discrete CBC h(k+1) >= (1 - beta) h(k), got {beta}")
    return beta


def cbc_row(h: Callable[[ca.SX], ca.SX], q_now: ca.SX, q_dot: ca.SX, q_next: ca.SX, beta: ca.SX, form: str) -> ca.SX:
    """One CBC for a barrier ``h(q)`` of the stacked moving positions q (>= 0 when it holds).

    continuous: ``dh/dq . q_dot + beta h(q_now)`` (Eq. 3.84, 3.86, 3.88: the Lie derivative along every moving
    body, robots and obstacles alike); discrete: ``h(q_next) - h(q_now) + beta h(q_now)``.

    Parameters
    ----------
    h : callable
        The barrier ``h(q) -> casadi.SX`` (a scalar) of the stacked positions.
    q_now : casadi.SX
        The positions at step k.
    q_dot : casadi.SX
        Their rates at step k (continuous form).
    q_next : casadi.SX
        The positions at step k + 1 (discrete form).
    beta : casadi.SX or float
        The class-K gain.
    form : {"continuous", "discrete"}
        The CBC's form.

    Returns
    -------
    casadi.SX
        The row, >= 0 when the condition holds.

    Raises
    ------
    ParameterError
        An unknown form.

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import cbc_row
    >>> def h(q):
    ...     return ca.sumsqr(q) - 1   # outside the unit circle
    >>> print(cbc_row(h, ca.DM([2, 0]), ca.DM([-1, 0]), ca.DM([1.9, 0]), 0.5, "continuous"))   # -4 + 0.5 * 3
    -2.5
    """
    if _require_form(form) == "discrete":
        return h(q_next) - h(q_now) + beta * h(q_now)
    q = ca.SX.sym("q", q_now.shape[0])
    qd = ca.SX.sym("qd", q_now.shape[0])
    value = h(q)
    lie = ca.jtimes(value, q, qd)
    return ca.substitute(lie + beta * value, ca.vertcat(q, qd), ca.vertcat(q_now, q_dot))


def barrier_condition(h: Callable[[ca.SX], ca.SX], ctx: Context, agent: int, k: int, beta: ca.SX,
                      form: str = "continuous") -> ca.SX:
    """The CBC of a position barrier ``h(p)`` of one agent at predicted step k (Eq. 3.98), k = 0..N-1.

    Parameters
    ----------
    h : callable
        The barrier ``h(p) -> casadi.SX`` of the agent's position p (2,).
    ctx : Context
        The symbols of the problem being built (its model needs ``rhs`` in the continuous form).
    agent : int
        Agent index, 0..m-1.
    k : int
        Predicted step, 0..N-1.
    beta : casadi.SX or float
        The class-K gain.
    form : {"continuous", "discrete"}, optional
        The CBC's form.

    Returns
    -------
    casadi.SX
        The row (:func:`cbc_row`), >= 0 when the condition holds.

    Raises
    ------
    ParameterError
        k out of range, an unknown form, or (continuous) a model without a vector field.

    Examples
    --------
    >>> import casadi as ca
    >>> from mamp.nmpc import EULER_UNICYCLE, Context, barrier_condition
    >>> ctx = Context(ca.SX.sym("X", 3, 6), ca.SX.sym("U", 2, 5), {}, 1, 5, 0.1, 3, 2, EULER_UNICYCLE)
    >>> barrier_condition(lambda p: ca.sumsqr(p) - 1, ctx, 0, 0, 0.5).shape
    (1, 1)
    """
    if not 0 <= k < ctx.horizon:
        raise ParameterError(f"k must be in 0..{ctx.horizon - 1} (an input u(k) must exist), got {k}")
    return cbc_row(h, ctx.position(agent, k), ctx.velocity(agent, k), ctx.position(agent, k + 1), beta, form)


def _steps(steps: int | None, horizon: int) -> int:
    if steps is None:
        return horizon
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or not 1 <= steps:
        raise ParameterError(f"steps must be a positive integer or None, got {steps!r}")
    return min(int(steps), horizon)


def _row(values: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    return np.asarray(values[name], dtype=float).ravel()


def _check_radii(name: str, radii: np.ndarray, positive: bool) -> None:
    bad = ~np.isfinite(radii) | ((radii <= 0) if positive else (radii < 0))
    if bad.any():
        raise ParameterError(f"{name} must be {'positive' if positive else 'non-negative'} and finite, got {radii}")


@dataclass(frozen=True)
class RobotRobotCbc:
    """Inter-robot CBCs, Eq. (3.86)-(3.87): ``h = ||p_i - p_j||^2 - (r_i + r_j)^2`` for every pair i < j.

    The gradient is taken with respect to both robots (Eq. 3.87), so both positions' rates enter the Lie
    derivative. NLP parameters: ``beta`` (1, 1), ``robot_radii`` (1, m).

    Parameters
    ----------
    form : {"continuous", "discrete"}, optional
        The CBC's form.
    steps : int or None, optional
        Impose the CBCs on the first ``steps`` predicted steps only; None: k = 0..N-1.

    Raises
    ------
    ParameterError
        An unknown form; at :func:`build`, a bad ``steps``.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import OcpSpec, QuadraticCost, RobotRobotCbc, build
    >>> spec = OcpSpec(2, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (RobotRobotCbc(),))
    >>> sorted(build(spec).parameter_slices)
    ['beta', 'robot_radii', 'x0', 'x_ref']
    """

    form: str = "continuous"
    steps: int | None = None
    staged = True

    def __post_init__(self) -> None:
        _require_form(self.form)

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """``beta`` and ``robot_radii``.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            ``{"beta": (1, 1), "robot_radii": (1, m)}``.
        """
        return {"beta": (1, 1), "robot_radii": (1, n_agents)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
        """Refuse a bad beta or radius and, before the first solve, two robots starting inside their radii.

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
            beta out of range, a radius not positive or not finite, or (``start``) an overlapping pair.
        """
        check_beta(values["beta"], self.form)
        radii = _row(values, "robot_radii")
        _check_radii("robot_radii", radii, True)
        if start:
            p = agent_positions(values["x0"], n_agents)
            for i in range(n_agents):
                for j in range(i + 1, n_agents):
                    gap = float(np.linalg.norm(p[i] - p[j]))
                    if gap < radii[i] + radii[j]:
                        raise ParameterError(f"robots {i + 1} and {j + 1} start {gap:.3g} m apart, inside their "
                                             f"safety radii r_i + r_j = {radii[i] + radii[j]:g} m (Eq. 3.87)")

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """One CBC per pair i < j and step.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            The CBCs, step by step.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.

        Raises
        ------
        ParameterError
            ``steps`` is not a positive integer or None.
        """
        beta, radii = ctx.p["beta"], ctx.p["robot_radii"]
        rows = []
        for k in range(_steps(self.steps, ctx.horizon)):
            for i in range(ctx.n_agents):
                for j in range(i + 1, ctx.n_agents):
                    reach = (radii[i] + radii[j]) ** 2

                    def h(q: ca.SX, reach: ca.SX = reach) -> ca.SX:
                        return ca.sumsqr(q[0:2] - q[2:4]) - reach
                    q_now = ca.vertcat(ctx.position(i, k), ctx.position(j, k))
                    q_dot = ca.vertcat(ctx.velocity(i, k), ctx.velocity(j, k))
                    q_next = ca.vertcat(ctx.position(i, k + 1), ctx.position(j, k + 1))
                    rows.append(cbc_row(h, q_now, q_dot, q_next, beta, self.form))
        return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)


@dataclass(frozen=True)
class ObstacleCbc:
    """Robot-obstacle CBCs, Eq. (3.88)-(3.89): ``h = ||p_i - z_j(k)||^2 - (r_i + r_obs,j)^2`` for every i, j.

    Obstacles move as Eq. (3.85), ``z_j(k) = z_j + k Ts zdot_j`` (zero velocity: static), and the Lie
    derivative includes the obstacle's motion (first term of Eq. 3.88). NLP parameters: ``beta`` (1, 1),
    ``robot_radii`` (1, m), ``obstacle_centres`` (2, s), ``obstacle_radii`` (1, s), ``obstacle_velocities`` (2, s).

    Parameters
    ----------
    n_obstacles : int
        s, >= 1.
    form : {"continuous", "discrete"}, optional
        The CBC's form.
    steps : int or None, optional
        Impose the CBCs on the first ``steps`` predicted steps only; None: k = 0..N-1.

    Raises
    ------
    ParameterError
        An unknown form or ``n_obstacles`` not a positive integer; at :func:`build`, a bad ``steps``.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import ObstacleCbc, OcpSpec, QuadraticCost, build, offset_unicycle
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (ObstacleCbc(2),),
    ...                dynamics=offset_unicycle(0.1))
    >>> build(spec).lbg.size   # X(0) = x0 (3), the model (5 x 3), 2 obstacles x 5 steps
    28
    """

    n_obstacles: int
    form: str = "continuous"
    steps: int | None = None
    staged = True

    def __post_init__(self) -> None:
        _require_form(self.form)
        if isinstance(self.n_obstacles, bool) or not isinstance(self.n_obstacles, (int, np.integer)) \
                or self.n_obstacles < 1:
            raise ParameterError(f"n_obstacles must be a positive integer, got {self.n_obstacles!r}")

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """``beta``, the robots' radii and the obstacles' centres, radii and velocities.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            Name -> shape, as in the class docstring.
        """
        s = self.n_obstacles
        return {"beta": (1, 1), "robot_radii": (1, n_agents), "obstacle_centres": (2, s),
                "obstacle_radii": (1, s), "obstacle_velocities": (2, s)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
        """Refuse a bad beta, radius, centre or velocity and, before the first solve, an obstacle on a robot.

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
            A value out of its domain, or (``start``) an obstacle overlapping a robot's start.
        """
        check_beta(values["beta"], self.form)
        radii = _row(values, "robot_radii")
        _check_radii("robot_radii", radii, True)
        obstacle_radii = _row(values, "obstacle_radii")
        _check_radii("obstacle_radii", obstacle_radii, False)
        centres = np.asarray(values["obstacle_centres"], dtype=float).reshape(2, self.n_obstacles)
        if not np.all(np.isfinite(centres)) or not np.all(np.isfinite(np.asarray(values["obstacle_velocities"]))):
            raise ParameterError("obstacle_centres and obstacle_velocities must be finite")
        if start:
            p = agent_positions(values["x0"], n_agents)
            for i in range(n_agents):
                for j in range(self.n_obstacles):
                    gap = float(np.linalg.norm(p[i] - centres[:, j]))
                    if gap < radii[i] + obstacle_radii[j]:
                        raise ParameterError(f"obstacle {j + 1} overlaps robot {i + 1}'s start: centre distance "
                                             f"{gap:.3g} m < r_i + r_obs = {radii[i] + obstacle_radii[j]:g} m "
                                             f"(Eq. 3.89)")

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """One CBC per robot, obstacle and step, the obstacles moved by Eq. (3.85).

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            The CBCs, step by step.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.

        Raises
        ------
        ParameterError
            ``steps`` is not a positive integer or None.
        """
        beta, radii = ctx.p["beta"], ctx.p["robot_radii"]
        centres, obstacle_radii, velocities = (ctx.p["obstacle_centres"], ctx.p["obstacle_radii"],
                                               ctx.p["obstacle_velocities"])
        rows = []
        for k in range(_steps(self.steps, ctx.horizon)):
            for i in range(ctx.n_agents):
                for j in range(self.n_obstacles):
                    reach = (radii[i] + obstacle_radii[j]) ** 2

                    def h(q: ca.SX, reach: ca.SX = reach) -> ca.SX:
                        return ca.sumsqr(q[0:2] - q[2:4]) - reach
                    z_now = centres[:, j] + k * ctx.dt * velocities[:, j]
                    q_now = ca.vertcat(ctx.position(i, k), z_now)
                    q_dot = ca.vertcat(ctx.velocity(i, k), velocities[:, j])
                    q_next = ca.vertcat(ctx.position(i, k + 1), z_now + ctx.dt * velocities[:, j])
                    rows.append(cbc_row(h, q_now, q_dot, q_next, beta, self.form))
        return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)


def robot_robot_barrier(p_i: np.ndarray, p_j: np.ndarray, r_i: float, r_j: float) -> np.ndarray:
    """Eq. (3.87) evaluated on plant positions (..., 2): ``||p_i - p_j||^2 - (r_i + r_j)^2``."""
    return np.sum((np.asarray(p_i) - np.asarray(p_j)) ** 2, axis=-1) - (r_i + r_j) ** 2


def obstacle_barrier(p: np.ndarray, centre: np.ndarray, r: float, r_obs: float) -> np.ndarray:
    """Eq. (3.89) evaluated on plant positions (..., 2): ``||p - z||^2 - (r + r_obs)^2``."""
    return np.sum((np.asarray(p) - np.asarray(centre)) ** 2, axis=-1) - (r + r_obs) ** 2
