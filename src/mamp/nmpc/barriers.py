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

FORMS = ("continuous", "discrete")


def _require_form(form: str) -> str:
    if form not in FORMS:
        raise ParameterError(f"form must be one of {FORMS}, got {form!r}")
    return form


def check_beta(beta: float, form: str) -> float:
    """beta > 0 (continuous form) or 0 < beta < 1 (discrete form), else a ParameterError naming beta."""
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
    """The CBC of a position barrier ``h(p)`` of one agent at predicted step k (Eq. 3.98), k = 0..N-1."""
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
    derivative. Parameters: ``beta`` (1, 1), ``robot_radii`` (1, m).
    """

    form: str = "continuous"
    steps: int | None = None
    staged = True

    def __post_init__(self) -> None:
        _require_form(self.form)

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        return {"beta": (1, 1), "robot_radii": (1, n_agents)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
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
    derivative includes the obstacle's motion (first term of Eq. 3.88). Parameters: ``beta`` (1, 1),
    ``robot_radii`` (1, m), ``obstacle_centres`` (2, s), ``obstacle_radii`` (1, s), ``obstacle_velocities`` (2, s).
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
        s = self.n_obstacles
        return {"beta": (1, 1), "robot_radii": (1, n_agents), "obstacle_centres": (2, s),
                "obstacle_radii": (1, s), "obstacle_velocities": (2, s)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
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
