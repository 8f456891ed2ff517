"""The plain distance constraint of Sec. 3.3 (Eq. 3.68) applied to circular obstacles.

The counterpart of :class:`~mamp.nmpc.ocp.PairwiseDistance` for the obstacles of Sec. 3.4:
``||p_i(k) - z_j(k)||^2 >= (r_i + r_obs,j)^2`` for every robot i, obstacle j and k = 1..N
(obstacles move as Eq. 3.85). It uses the same NLP parameters as
:class:`~mamp.nmpc.barriers.ObstacleCbc` (``robot_radii``, ``obstacle_centres``,
``obstacle_radii``, ``obstacle_velocities``), so the two are interchangeable in a study
that compares the CBCs of Eq. (3.88) with the distance constraint.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import casadi as ca
import numpy as np

from mamp.nmpc.ocp import Context, agent_positions
from mamp.repro.errors import ParameterError


@dataclass(frozen=True)
class ObstacleDistance:
    """``||p_i(k) - z_j(k)|| >= r_i + r_obs,j``, k = 1..N, written squared (smooth).

    NLP parameters: ``robot_radii`` (1, m), ``obstacle_centres`` (2, s), ``obstacle_radii`` (1, s),
    ``obstacle_velocities`` (2, s), as :class:`~mamp.nmpc.barriers.ObstacleCbc`.

    Parameters
    ----------
    n_obstacles : int
        s, >= 1.

    Raises
    ------
    ParameterError
        ``n_obstacles`` is not a positive integer.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import ObstacleDistance, OcpSpec, QuadraticCost, build
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (ObstacleDistance(1),))
    >>> build(spec).lbg.size   # X(0) = x0 (3), the model (5 x 3), one row per step (5)
    23
    """

    n_obstacles: int
    staged = True

    def __post_init__(self) -> None:
        if isinstance(self.n_obstacles, bool) or not isinstance(self.n_obstacles, (int, np.integer)) \
                or self.n_obstacles < 1:
            raise ParameterError(f"n_obstacles must be a positive integer, got {self.n_obstacles!r}")

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """The robots' radii and the obstacles' centres, radii and velocities.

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
        return {"robot_radii": (1, n_agents), "obstacle_centres": (2, s), "obstacle_radii": (1, s),
                "obstacle_velocities": (2, s)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
        """Refuse a bad radius and, before the first solve, an obstacle on a robot's start.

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
            A radius out of its domain, or (``start``) an obstacle overlapping a robot.
        """
        radii = np.asarray(values["robot_radii"], dtype=float).ravel()
        obstacle_radii = np.asarray(values["obstacle_radii"], dtype=float).ravel()
        if np.any(~np.isfinite(radii) | (radii <= 0)):
            raise ParameterError(f"robot_radii must be positive and finite, got {radii}")
        if np.any(~np.isfinite(obstacle_radii) | (obstacle_radii < 0)):
            raise ParameterError(f"obstacle_radii must be non-negative and finite, got {obstacle_radii}")
        if start:
            centres = np.asarray(values["obstacle_centres"], dtype=float).reshape(2, self.n_obstacles)
            p = agent_positions(values["x0"], n_agents)
            for i in range(n_agents):
                for j in range(self.n_obstacles):
                    gap = float(np.linalg.norm(p[i] - centres[:, j]))
                    if gap < radii[i] + obstacle_radii[j]:
                        raise ParameterError(f"obstacle {j + 1} overlaps robot {i + 1}'s start: centre distance "
                                             f"{gap:.3g} m < r_i + r_obs = {radii[i] + obstacle_radii[j]:g} m")

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """One row per robot, obstacle and step k = 1..N, the obstacles moved by Eq. (3.85).

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            The rows, step by step.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.
        """
        radii, centres = ctx.p["robot_radii"], ctx.p["obstacle_centres"]
        obstacle_radii, velocities = ctx.p["obstacle_radii"], ctx.p["obstacle_velocities"]
        rows = []
        for k in range(1, ctx.horizon + 1):
            for i in range(ctx.n_agents):
                for j in range(self.n_obstacles):
                    z = centres[:, j] + k * ctx.dt * velocities[:, j]
                    rows.append(ca.sumsqr(ctx.position(i, k) - z) - (radii[i] + obstacle_radii[j]) ** 2)
        return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)
