"""Distributed NMPC: one small NLP per robot, coupled only through neighbours' predicted trajectories.

Beyond the dissertation. Sec. 3.3 solves one centralized NLP (Eq. 3.69) for all m robots; its
pairwise distance rows (Eq. 3.68) make every stage's KKT block dense in all robots' positions,
and its solve time grows like m^3 per stage. Here each robot i solves its own problem: the cost
of Eq. (3.67) on its own state and input (its own goal only), its own model and bounds, and the
distance rows of Eq. (3.68) against the *predicted positions* of its neighbours, which enter as
NLP parameters (:class:`NeighbourDistance`). The robot never sees another robot's goal, cost or
model. The NLP (engine :class:`~mamp.nmpc.ocp.OcpSpec` with ``n_agents = 1``) is built once for
the team (every robot's problem has the same structure) and each robot gets its own
:class:`~mamp.nmpc.solver.NmpcController` state (warm start) on the shared CasADi solvers, so
nothing is built per step; a changing neighbour set only changes the parameter values (a mask).

Neighbours (reach sets). Robot j can come within the separation D of robot i during the horizon
``T = N Ts`` only if their present distance is below ``D + 2 v_max T`` (each moves at most
``v_max T``); only such pairs may need rows. Tighter and as sound: robot i (at most ``v_max k Ts`` from
its position by step k) can come within D of robot j only if ``min_k ||q_j(k) - p_i|| - v_max k Ts < D``
for j's known plan q_j (:func:`reach_slack`, a subset of the pairs above); only those get active rows.

Coordination (:class:`DistributedConfig`):

- ``"sequential"`` (by priority, robot index order): robot i plans against this step's plans of the
  robots before it and the *shifted* previous plans of the others. Robots that are not neighbours
  do not wait for each other, so the step's latency is the critical path of the priority order
  restricted to neighbour pairs (:func:`critical_path`), between the max and the sum over robots.
- ``"jacobi"``: ``rounds`` rounds in which every robot plans at once against the others' plans of
  the previous round (round 1: the shifted plans); the latency is the sum over rounds of the
  slowest robot.

A plan is *committed* only if it keeps the separation D at k = 1..N from every other robot's
committed (or shifted) plan (:meth:`DistributedNmpc.step`, robots in priority order); otherwise the
robot keeps its shifted previous plan (the fallback), whose last input is zero (a stop).

Safety argument (what is guaranteed). Let every robot's committed plan (positions at k = 0..N, the
inputs held over each Ts) keep pairwise distance >= D at k = 1..N, and let the *shifted* plan of a
robot be its plan advanced by one step with a hold (zero input) appended. Then:

1. The shifted plans are mutually feasible: they are the committed plans at k = 2..N, plus the
   plans' positions at N held still, which were >= D apart. A robot at rest stays at rest.
2. In the sequential scheme robot i's shifted plan is a feasible point of its own NLP: it keeps D
   from the shifted plans of the robots after it (by 1) and from the new plans of the robots
   before it (each of which was constrained against i's shifted plan). So every robot's NLP is
   feasible at every step (recursive feasibility), and whatever it commits (its solution, or its
   shifted plan when the solver fails, times out or returns a plan that does not keep D) keeps D
   from everything committed before it and from the shifted plans after it. By induction the
   committed plans are again mutually feasible.
3. The commit test enforces the same in the Jacobi scheme, whatever the rounds do: a robot
   commits its round's plan only if it keeps D from the plans committed before it and from the
   shifted plans after it, else its shifted plan; the conclusion of 2 follows.
4. Between samples. With the prediction model equal to the plant (the exact unicycle with the
   inputs held, :data:`~mamp.nmpc.ocp.EXACT_UNICYCLE`, measured without noise), the robots move
   exactly along the committed plans. The relative position r(t) of two robots over one Ts has
   ``|r'| <= 2 v_max`` and ``|r''| <= 2 v_max w_max`` (a unicycle's acceleration is ``|v w|``), so it stays
   within ``Ts^2 v_max w_max / 4`` of the chord between its samples, whose points are at least
   ``sqrt(D^2 - (v_max Ts)^2)`` from the origin when both ends are >= D apart. Planning with
   ``D = sqrt((d_min + Ts^2 v_max w_max / 4)^2 + (v_max Ts)^2)`` (:func:`intersample_separation`)
   therefore keeps the robots >= d_min apart at every instant, not only at the samples.

So under (a) prediction model = plant, (b) exact state measurement, (c) every robot knowing the
others' committed plans of the last step without delay and (d) a feasible start (pairwise >= D,
hold plans), no two robots come closer than d_min, even when solves fail or time out, the
Jacobi rounds do not converge, or more robots are within reach than a robot's NLP has slots
(the commit test checks a plan against every robot, not only the neighbours it was solved with:
a missing neighbour costs a rejected plan, never a collision).

Where it does not hold: a prediction model that is not the plant (the Euler model of Eq. 3.57
against the exact plant) or measurement noise moves the robots off their committed plans, so the
shifted plans are no longer what the robots do and the invariant breaks; a Jacobi scheme that
applies its last round's plans without the commit test (``commit_check=False``) lets two robots
each plan against a neighbour plan that the neighbour is at the same time abandoning (a
non-converged round), and they can collide at once; rows at the bare d_min
(``intersample_margin=False``) keep the samples apart but not the motion between them; more
robots within reach than ``max_neighbours`` without the commit test leave unseen pairs. Liveness is
not guaranteed: robots may stop in a deadlock (the fallback is a stop), and a robot's goal is reached
only if the others let it through; :class:`StallDetour` (a robot that has stopped progressing aims to
its right for a while) breaks the knots seen in swaps, a heuristic that changes only the robot's own
reference, so the safety argument is untouched. The tests show both sides.
"""

from __future__ import annotations

import copy
import dataclasses
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from mamp.nmpc.closed_loop import resolve_plant
from mamp.nmpc.ocp import Context, OcpSpec
from mamp.nmpc.solver import NmpcController, SolverConfig, reference_config
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive

COORDINATIONS = ("sequential", "jacobi")
COMMIT_TOLERANCE_M = 1e-4   # a plan is committed if it keeps D - this (IPOPT's constraint tolerance is smaller)


def intersample_separation(d_min: float, dt: float, v_max: float, w_max: float) -> float:
    """The separation D at the samples that keeps two exact unicycles >= d_min apart between them.

    Over one Ts the relative position r(t) of two robots with held inputs moves at most 2 v_max Ts
    (so the chord between the samples is at least ``sqrt(D^2 - (v_max Ts)^2)`` from the origin)
    and deviates from the chord by at most ``Ts^2 / 8 * max |r''| = Ts^2 v_max w_max / 4``. Plans are
    committed when they keep ``D - COMMIT_TOLERANCE_M``, so D carries that tolerance on top.
    """
    d_min, dt = require_positive("d_min", d_min), require_positive("dt", dt)
    v_max, w_max = require_positive("v_max", v_max), require_positive("w_max", w_max)
    return float(np.hypot(d_min + dt**2 * v_max * w_max / 4, v_max * dt)) + COMMIT_TOLERANCE_M


def reach_radius(separation: float, v_max: float, horizon: int, dt: float) -> float:
    """Two robots farther apart than ``D + 2 v_max N Ts`` cannot come within D during the horizon."""
    return float(separation + 2 * v_max * horizon * dt)


def reach_slack(position: np.ndarray, plans: np.ndarray, separation: float, v_max: float, dt: float) -> np.ndarray:
    """``min_k ||q_j(k) - p_i|| - v_max k Ts - D`` for every plan j (m, N+1, >=2): negative iff robot i, which
    moves at most ``v_max k Ts`` by step k, can come within D of robot j's planned position q_j(k)."""
    q = np.asarray(plans, dtype=float)[:, :, :2]
    reach = v_max * dt * np.arange(q.shape[1])
    return (np.linalg.norm(q - np.asarray(position, dtype=float)[:2], axis=-1) - reach).min(axis=1) - separation


def plan_neighbours(i: int, position: np.ndarray, plans: np.ndarray, separation: float, v_max: float, dt: float,
                    max_neighbours: int) -> tuple[list[int], int]:
    """Robot i's neighbours: the robots whose plans it can reach within D (:func:`reach_slack` < 0), at most
    ``max_neighbours`` of them (the smallest slack first), sorted; and how many reachable ones were left out."""
    slack = reach_slack(position, plans, separation, v_max, dt)
    slack[i] = np.inf
    reachable = [int(j) for j in np.argsort(slack, kind="stable") if slack[j] < 0]
    return sorted(reachable[:max_neighbours]), max(0, len(reachable) - max_neighbours)


def critical_path(order: Sequence[int], neighbours: Sequence[Sequence[int]], times: np.ndarray) -> float:
    """Latency of a priority sweep: robot i starts once its neighbours earlier in ``order`` have finished."""
    rank = {i: r for r, i in enumerate(order)}
    finish: dict[int, float] = {}
    for i in order:
        ready = max((finish[j] for j in neighbours[i] if rank[j] < rank[i]), default=0.0)
        finish[i] = ready + float(times[i])
    return max(finish.values(), default=0.0)


@dataclass(frozen=True)
class NeighbourDistance:
    """Eq. (3.68) of one robot against ``max_neighbours`` predicted neighbour trajectories (parameters).

    ``neighbour_positions`` (2K, N): rows 2s, 2s+1 are slot s's x, y at k = 1..N; ``neighbour_active``
    (K, 1): 1 where the slot holds a neighbour, 0 where it is empty (its rows are then the constant
    ``0 >= 0``); ``separation`` (1, 1): the distance D the rows keep. Row:
    ``active_s (||p(k) - q_s(k)||^2 - D^2) >= 0``, k = 1..N. The set of neighbours changes by value.

    Parameters
    ----------
    max_neighbours : int
        K, the neighbour slots, >= 0.

    Raises
    ------
    ParameterError
        ``max_neighbours`` is not an integer >= 0; at :func:`~mamp.nmpc.ocp.build`, a problem of more than one
        agent.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NeighbourDistance, OcpSpec, QuadraticCost, build
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (NeighbourDistance(2),))
    >>> {name: shape for name, (_, shape) in build(spec).parameter_slices.items() if name.startswith("neigh")}
    {'neighbour_positions': (4, 5), 'neighbour_active': (2, 1)}
    """

    max_neighbours: int
    staged = True   # N equal blocks of K rows, one per step k = 1..N

    def __post_init__(self) -> None:
        require_int_at_least("max_neighbours", self.max_neighbours, 0)

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """The neighbours' predicted positions, their mask and the separation D.

        Parameters
        ----------
        n_agents : int
            Must be 1 (one robot's problem).
        horizon : int
            N.

        Returns
        -------
        dict of str to (int, int)
            ``neighbour_positions`` (2K, N), ``neighbour_active`` (K, 1), ``separation`` (1, 1).

        Raises
        ------
        ParameterError
            ``n_agents`` is not 1.
        """
        if n_agents != 1:
            raise ParameterError(f"NeighbourDistance is a single robot's piece (n_agents = 1), got n_agents = {n_agents}")
        k = self.max_neighbours
        return {"neighbour_positions": (2 * k, horizon), "neighbour_active": (k, 1), "separation": (1, 1)}

    def check(self, values: Mapping[str, np.ndarray], start: bool, n_agents: int) -> None:
        """Refuse a bad separation, a mask entry other than 0 or 1, or non-finite neighbour positions.

        Parameters
        ----------
        values : Mapping of str to array_like
            The named parameter values.
        start : bool
            Unused (the start is checked by :class:`DistributedNmpc`).
        n_agents : int
            Agents m (1).

        Raises
        ------
        ParameterError
            A value out of its domain.
        """
        d = float(np.asarray(values["separation"]).ravel()[0])
        if not (np.isfinite(d) and d > 0):
            raise ParameterError(f"separation must be a finite distance > 0, got {d}")
        active = np.asarray(values["neighbour_active"], dtype=float).ravel()
        if not np.all((active == 0) | (active == 1)):
            raise ParameterError(f"neighbour_active must hold 0 or 1 per slot, got {active.tolist()}")
        q = np.asarray(values["neighbour_positions"], dtype=float)
        if not np.all(np.isfinite(q)):
            raise ParameterError("neighbour_positions must be finite (use neighbour_active = 0 for an empty slot)")

    def build(self, ctx: Context) -> tuple[list[ca.SX], np.ndarray, np.ndarray]:
        """One masked row per slot and step k = 1..N.

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built.

        Returns
        -------
        rows : list of casadi.SX
            N blocks of K rows.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.
        """
        q, active, d = ctx.p["neighbour_positions"], ctx.p["neighbour_active"], ctx.p["separation"]
        rows = []
        for k in range(1, ctx.horizon + 1):
            for s in range(self.max_neighbours):
                gap = ctx.position(0, k) - q[2 * s:2 * s + 2, k - 1]
                rows.append(active[s] * (ca.sumsqr(gap) - d**2))
        return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)


@dataclass(frozen=True)
class DistributedConfig:
    """How the robots coordinate and what they keep apart."""

    d_min: float                          # the smallest distance allowed between two robots at any instant [m]
    coordination: str = "sequential"      # "sequential" (by priority, robot index order) or "jacobi"
    rounds: int = 1                       # Jacobi rounds per step (sequential: one sweep)
    max_neighbours: int | None = None     # slots per robot NLP (None: m - 1, every robot can be a neighbour)
    intersample_margin: bool = True       # rows at D of intersample_separation (False: at d_min, samples only)
    commit_check: bool = True             # commit a plan only if it keeps D (False: the naive variant)

    def __post_init__(self) -> None:
        if self.coordination not in COORDINATIONS:
            raise ParameterError(f"coordination must be one of {COORDINATIONS}, got {self.coordination!r}")
        require_int_at_least("rounds", self.rounds, 1)
        if self.coordination == "sequential" and self.rounds != 1:
            raise ParameterError(f"rounds must be 1 for sequential coordination (one sweep), got {self.rounds}")
        require_positive("d_min", self.d_min)
        if self.max_neighbours is not None:
            require_int_at_least("max_neighbours", self.max_neighbours, 0)


@dataclass(frozen=True)
class DistributedLog:
    """What happened: plant states (T+1, m, 3), inputs (T, m, 2), and per step and robot the solver's record."""

    t: np.ndarray
    states: np.ndarray
    inputs: np.ndarray
    solve_time_s: np.ndarray       # (T, m) wall time of each robot's solves in the step (summed over rounds)
    solve_cpu_s: np.ndarray        # (T, m) the same in CPU time of this process (free of other processes' load)
    latency_s: np.ndarray          # (T,) the step's latency under the scheme (critical path / sum of round maxima)
    latency_cpu_s: np.ndarray      # (T,) the same from the CPU times
    step_max_s: np.ndarray         # (T,) the slowest robot (every robot on its own computer, one round)
    step_sum_s: np.ndarray         # (T,) all solves one after another (one computer)
    iterations: np.ndarray         # (T, m) IPOPT iterations (summed over rounds)
    success: np.ndarray            # (T, m) the robot's (last) solve succeeded and its plan was committed
    solver_success: np.ndarray     # (T, m) the (last) solve succeeded (committed or not)
    fallback: np.ndarray           # (T, m) the applied input came from the shifted previous plan
    neighbours: np.ndarray         # (T, m) size of the robot's neighbour set
    dropped: np.ndarray            # (T, m) robots within reach left out for want of slots
    planned_min_distance: np.ndarray   # (T,) smallest distance between committed plans at k = 1..N
    separation: float              # D of the rows
    stopped_by_test: bool

    @property
    def failures(self) -> int:
        """Robot-steps whose input did not come from that step's solve."""
        return int(self.fallback.sum())


def _input_bound(spec: OcpSpec, index: int, name: str) -> float:
    lo, hi = spec.input_lower, spec.input_upper
    if lo is None or hi is None or not (np.isfinite(lo[index]) and np.isfinite(hi[index])):
        raise ParameterError(f"the robot's OcpSpec needs finite input bounds on {name} (reach sets and the "
                             f"between-samples margin use them), got {lo} and {hi}")
    return float(max(abs(lo[index]), abs(hi[index])))


class DistributedNmpc:
    """m robots, each with its own NLP (built once for the team) and its own plan and warm start.

    ``robot_spec`` is one robot's problem without the neighbour rows (``n_agents = 1``: costs, model,
    bounds); a :class:`NeighbourDistance` with ``max_neighbours`` slots is appended to it.
    """

    def __init__(self, n_robots: int, robot_spec: OcpSpec, config: DistributedConfig,
                 solver: SolverConfig | None = None) -> None:
        self.n_robots = require_int_at_least("n_robots", n_robots, 1)
        if robot_spec.n_agents != 1:
            raise ParameterError(f"robot_spec must describe one robot (n_agents = 1), got {robot_spec.n_agents}")
        if robot_spec.dynamics.nx != 3 or robot_spec.dynamics.nu != 2:
            raise ParameterError("robot_spec must be a unicycle model (3 states, 2 inputs)")
        self.config = config
        self.v_max, self.w_max = _input_bound(robot_spec, 0, "v"), _input_bound(robot_spec, 1, "omega")
        k = n_robots - 1 if config.max_neighbours is None else min(config.max_neighbours, n_robots - 1)
        self.max_neighbours = k
        self.spec = dataclasses.replace(robot_spec, constraints=(*robot_spec.constraints, NeighbourDistance(k)))
        dt, n = self.spec.dt, self.spec.horizon
        self.separation = (intersample_separation(config.d_min, dt, self.v_max, self.w_max)
                           if config.intersample_margin else float(config.d_min))
        self.reach = reach_radius(self.separation, self.v_max, n, dt)
        template = NmpcController(self.spec, solver or reference_config())   # the one build
        self.template = template
        rounds = config.rounds if config.coordination == "jacobi" else 1
        # one warm-start state per robot and round on the shared solvers (reset() gives each its own)
        self.controllers = [[self._copy(template) for _ in range(n_robots)] for _ in range(rounds)]
        x, u = ca.SX.sym("x", 3), ca.SX.sym("u", 2, n)
        cols = [x]
        for j in range(n):
            cols.append(self.spec.dynamics.step(cols[-1], u[:, j], dt))
        self._rollout = ca.Function("rollout", [x, u], [ca.horzcat(*cols)])
        self.reset()

    @staticmethod
    def _copy(controller: NmpcController) -> NmpcController:
        clone = copy.copy(controller)
        clone.reset()
        return clone

    def reset(self) -> None:
        """Forget plans and warm starts (a new run)."""
        for row in self.controllers:
            for c in row:
                c.reset()
        self.plans_x: np.ndarray | None = None    # (m, N+1, 3) committed plans
        self.plans_u: np.ndarray | None = None    # (m, N, 2)

    def check_start(self, x0: np.ndarray) -> None:
        """Raise a ParameterError if two robots start closer than the separation D (no feasible start)."""
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (self.n_robots, 3):
            raise ParameterError(f"x0 must be ({self.n_robots}, 3) poses, got shape {x0.shape}")
        if self.n_robots > 1:
            i, j = np.triu_indices(self.n_robots, 1)
            d = np.linalg.norm(x0[i, :2] - x0[j, :2], axis=1)
            worst = int(np.argmin(d))
            if d[worst] < self.separation:
                raise ParameterError(
                    f"no feasible start: robots {i[worst] + 1} and {j[worst] + 1} start {d[worst]:.3g} m apart, inside "
                    f"the separation D = {self.separation:.4g} m (d_min = {self.config.d_min:g} m plus the "
                    "between-samples margin)")

    def rollout(self, x0: np.ndarray, u: np.ndarray) -> np.ndarray:
        """States (N+1, 3) of the prediction model from x0 under inputs u (N, 2)."""
        return np.asarray(self._rollout(np.asarray(x0, dtype=float), np.asarray(u, dtype=float).T)).T

    def shifted(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every robot's committed plan advanced one step, a hold appended, rolled out from the measured state."""
        n = self.spec.horizon
        if self.plans_u is None:
            u = np.zeros((self.n_robots, n, 2))
        else:
            u = np.concatenate([self.plans_u[:, 1:], np.zeros((self.n_robots, 1, 2))], axis=1)
        xs = np.stack([self.rollout(x[i], u[i]) for i in range(self.n_robots)])
        return xs, u

    def robot_parameters(self, i: int, own: Mapping[str, np.ndarray], plans_x: np.ndarray,
                         neighbours: Sequence[int]) -> dict[str, np.ndarray]:
        """Robot i's NLP parameters: its own (goal), its neighbours' predicted positions at k = 1..N, the mask, D."""
        k, n = self.max_neighbours, self.spec.horizon
        q, active = np.zeros((2 * k, n)), np.zeros((k, 1))
        slots = self._slots(i, neighbours)
        for s, j in slots:
            q[2 * s:2 * s + 2] = plans_x[j, 1:, :2].T
            active[s] = 1.0
        return {**own, "neighbour_positions": q, "neighbour_active": active, "separation": np.array([self.separation])}

    def _slots(self, i: int, neighbours: Sequence[int]) -> list[tuple[int, int]]:
        """Slot of each neighbour: fixed by index when every robot has a slot, else in order."""
        if self.max_neighbours == self.n_robots - 1:
            return [(j if j < i else j - 1, j) for j in neighbours]
        return list(enumerate(neighbours))

    def _keeps_separation(self, i: int, xi: np.ndarray, plans_x: np.ndarray) -> bool:
        """Robot i's plan positions keep D - tolerance from every other robot's plan at k = 1..N."""
        if self.n_robots == 1:
            return True
        others = np.delete(plans_x, i, axis=0)[:, 1:, :2]
        d = np.linalg.norm(others - xi[None, 1:, :2], axis=-1)
        return bool(d.min() >= self.separation - COMMIT_TOLERANCE_M)

    def _solve(self, controller: NmpcController, i: int, x: np.ndarray, own: Mapping[str, np.ndarray],
               plans_x: np.ndarray, neighbours: Sequence[int]):
        sol = controller.solve(x[i][None], self.robot_parameters(i, own, plans_x, neighbours))
        if sol.success and not sol.fallback:
            u = sol.U[:, 0, :]
            return sol, (self.rollout(x[i], u), u)
        return sol, None

    def _neighbours(self, i: int, x: np.ndarray, plans_x: np.ndarray) -> tuple[list[int], int]:
        return plan_neighbours(i, x[i], plans_x, self.separation, self.v_max, self.spec.dt, self.max_neighbours)

    def _commit(self, i: int, cand, plans_x: np.ndarray, plans_u: np.ndarray) -> bool:
        """Put robot i's candidate plan into (plans_x, plans_u) if it keeps D from all of them (or unchecked)."""
        if cand is None or (self.config.commit_check and not self._keeps_separation(i, cand[0], plans_x)):
            return False
        plans_x[i], plans_u[i] = cand
        return True

    def step(self, x: np.ndarray, own: Sequence[Mapping[str, np.ndarray]]) -> dict:
        """One sample: plan, commit, and return the inputs (m, 2) with the step's record."""
        m = self.n_robots
        x = np.asarray(x, dtype=float)
        shifted_x, shifted_u = self.shifted(x)
        order = list(range(m))
        times, cpu, iters = np.zeros(m), np.zeros(m), np.zeros(m, dtype=int)
        committed = np.zeros(m, bool)
        neighbours: list[list[int]] = [[] for _ in range(m)]
        dropped = np.zeros(m, dtype=int)
        plans_x, plans_u = shifted_x.copy(), shifted_u.copy()
        if self.config.coordination == "sequential":
            solver_ok = np.zeros(m, bool)
            for i in order:   # plans_x holds this step's plans of the robots before i, the shifted plans after
                neighbours[i], dropped[i] = self._neighbours(i, x, plans_x)
                sol, cand = self._solve(self.controllers[0][i], i, x, own[i], plans_x, neighbours[i])
                times[i], cpu[i], iters[i] = sol.solve_time_s, sol.cpu_time_s, sol.iterations
                solver_ok[i] = cand is not None
                committed[i] = self._commit(i, cand, plans_x, plans_u)
            latency, latency_cpu = critical_path(order, neighbours, times), critical_path(order, neighbours, cpu)
        else:
            previous, candidates, round_max, round_cpu_max = shifted_x, [None] * m, [], []
            for r in range(self.config.rounds):   # every robot against the previous round's plans
                current, round_times, round_cpu = previous.copy(), np.zeros(m), np.zeros(m)
                for i in order:
                    neighbours[i], dropped[i] = self._neighbours(i, x, previous)
                    sol, candidates[i] = self._solve(self.controllers[r][i], i, x, own[i], previous, neighbours[i])
                    round_times[i], round_cpu[i], iters[i] = sol.solve_time_s, sol.cpu_time_s, iters[i] + sol.iterations
                    if candidates[i] is not None:
                        current[i] = candidates[i][0]
                times, cpu = times + round_times, cpu + round_cpu
                round_max.append(round_times.max())
                round_cpu_max.append(round_cpu.max())
                previous = current
            solver_ok = np.array([c is not None for c in candidates])
            for i in order:   # commit in priority order: the plans committed before i, the shifted plans after
                committed[i] = self._commit(i, candidates[i], plans_x, plans_u)
            latency, latency_cpu = float(np.sum(round_max)), float(np.sum(round_cpu_max))
        self.plans_x, self.plans_u = plans_x, plans_u
        if m > 1:
            a, b = np.triu_indices(m, 1)
            planned = float(np.linalg.norm(plans_x[a, 1:, :2] - plans_x[b, 1:, :2], axis=-1).min())
        else:
            planned = float("inf")
        return {"u": plans_u[:, 0].copy(), "solve_time_s": times, "solve_cpu_s": cpu, "latency_s": latency,
                "latency_cpu_s": latency_cpu, "iterations": iters,
                "success": committed & solver_ok, "solver_success": solver_ok, "fallback": ~committed,
                "neighbours": np.array([len(nb) for nb in neighbours]), "dropped": dropped,
                "planned_min_distance": planned}


def run_distributed(
    controller: DistributedNmpc,
    x0: np.ndarray,
    robot_parameters: Sequence[Mapping[str, np.ndarray]] | Callable[[int, np.ndarray], Sequence[Mapping]],
    max_steps: int,
    plant: str | Callable[[np.ndarray, np.ndarray, float], np.ndarray] = "exact",
    stop: Callable[[np.ndarray], bool] | None = None,
) -> DistributedLog:
    """The distributed closed loop from the plant state ``x0`` (m, 3) against the plant (every robot at once).

    ``robot_parameters[i]`` are robot i's own NLP parameters (its goal ``x_ref``), or a function
    ``(step, states) -> [one mapping per robot]`` for time-varying ones (:class:`StallDetour`); the
    neighbour parameters are filled in each step. ``stop(states)`` ends the loop before a step. The measured
    state is the plant's (no noise: the safety argument needs exact measurement).
    """
    step_plant = resolve_plant(plant)
    require_int_at_least("max_steps", max_steps, 1)
    x = np.asarray(x0, dtype=float).copy()
    own_at = robot_parameters if callable(robot_parameters) else (lambda k, states: robot_parameters)
    if len(own_at(0, x)) != controller.n_robots:
        raise ParameterError(f"robot_parameters needs one mapping per robot ({controller.n_robots}), "
                             f"got {len(own_at(0, x))}")
    controller.check_start(x)
    controller.reset()
    dt = controller.spec.dt
    states, records = [x.copy()], []
    stopped = False
    for k in range(max_steps):
        if stop is not None and stop(x):
            stopped = True
            break
        rec = controller.step(x, own_at(k, x))
        records.append(rec)
        x = step_plant(x, rec["u"], dt)
        states.append(x.copy())
    m = controller.n_robots

    def stack(key: str, dtype=float, shape: tuple = (m,)) -> np.ndarray:
        return np.array([r[key] for r in records], dtype=dtype) if records else np.zeros((0, *shape), dtype=dtype)

    times = stack("solve_time_s")
    return DistributedLog(
        t=np.arange(len(states)) * dt, states=np.stack(states), inputs=stack("u", shape=(m, 2)), solve_time_s=times,
        solve_cpu_s=stack("solve_cpu_s"), latency_s=stack("latency_s", shape=()),
        latency_cpu_s=stack("latency_cpu_s", shape=()), step_max_s=times.max(axis=1) if records else np.zeros(0),
        step_sum_s=times.sum(axis=1) if records else np.zeros(0), iterations=stack("iterations", int),
        success=stack("success", bool), solver_success=stack("solver_success", bool),
        fallback=stack("fallback", bool), neighbours=stack("neighbours", int), dropped=stack("dropped", int),
        planned_min_distance=stack("planned_min_distance", shape=()), separation=controller.separation,
        stopped_by_test=stopped)


class StallDetour:
    """A deadlock breaker beyond the dissertation: a robot that has not progressed aims to its right for a while.

    Robot i is *stalled* when it is farther than ``tolerance`` from its goal and its distance to the goal
    has shrunk by less than ``progress`` over the last ``window`` steps (not counting a detour's own steps and the
    ``window`` after it). It then aims, for ``hold`` steps,
    at a waypoint ``distance`` to the right of its direction to the goal (the goal rotated by -90 degrees
    about the robot: every robot of a knot turns the same way round it, a roundabout). Only the robot's
    own reference ``x_ref`` changes (an NLP parameter: no rebuild); the safety argument is untouched.
    Called as ``robot_parameters(step, states)`` by :func:`run_distributed`; keeps its own state (``reset``).
    """

    def __init__(self, goals: np.ndarray, window: int, hold: int, distance: float, tolerance: float,
                 progress: float = 0.01) -> None:
        self.goals = np.asarray(goals, dtype=float)
        self.window = require_int_at_least("window", window, 1)
        self.hold = require_int_at_least("hold", hold, 1)
        self.distance = require_positive("distance", distance)
        self.tolerance = require_positive("tolerance", tolerance)
        self.progress = require_positive("progress", progress)
        self.reset()

    def reset(self) -> None:
        self.history: list[np.ndarray] = []
        self.until = np.full(len(self.goals), -1)
        self.waypoints = self.goals.copy()
        self.detours = 0

    def __call__(self, step: int, states: np.ndarray) -> list[dict[str, np.ndarray]]:
        if step == 0:
            self.reset()
        p = np.asarray(states, dtype=float)
        to_goal = self.goals[:, :2] - p[:, :2]
        dist = np.linalg.norm(to_goal, axis=1)
        self.history.append(dist)
        if len(self.history) > self.window:
            gained = self.history[-1 - self.window] - dist
            stalled = (dist > self.tolerance) & (gained < self.progress) & (self.until + self.window < step)
            for i in np.flatnonzero(stalled):
                right = np.array([to_goal[i, 1], -to_goal[i, 0]]) / max(dist[i], 1e-9)
                target = p[i, :2] + self.distance * right
                heading = p[i, 2] + float(np.angle(np.exp(1j * (np.arctan2(right[1], right[0]) - p[i, 2]))))
                self.waypoints[i] = [target[0], target[1], heading]
                self.until[i] = step + self.hold
                self.detours += 1
        refs = np.where((self.until >= step)[:, None], self.waypoints, self.goals)
        return [{"x_ref": refs[i]} for i in range(len(refs))]
