"""One robot's NMPC-LBF (Algorithm 6) and the true-barrier baseline, as decentralized controllers.

:class:`LbfController` is built from :class:`ControllerSettings` (no obstacle, no other robot: only
its own goal, its sensor and its tuning) and is stepped with its own scan and its own odometry pose,
nothing else: Algorithm 7 turns the scan into samples and labels (Eq. 3.100-3.101), the network is
trained for a few epochs from its last weights, and the NLP of Eq. (3.105), built once, is solved
with the new weights as parameters. :class:`TrueBarrierController` is the same NMPC with the barrier
of Eq. (3.89) on obstacles it is told about (the Sec. 3.4 setting), the baseline of the cost of learning.
"""

from __future__ import annotations

import copy
import time
from dataclasses import dataclass

import numpy as np

from mamp.nmpc import NmpcController, ObstacleCbc, OcpSpec, QuadraticCost, SolverConfig, offset_unicycle
from mamp.nmpc.learned import BarrierLearner, LearnedBarrierCbc, MlpLayout, SamplingSpec, training_set
from mamp.nmpc.solver import REFERENCE_IPOPT
from mamp.nmpc_lbf.settings import LbfSettings
from mamp.robots.lidar import LidarSpec, Scan

# Algorithm 1's IPOPT options with a quasi-Newton Hessian and at most 100 iterations (chosen): the exact Hessian of
# the CBC rows needs third derivatives of the network, which made a solve several times slower in our
# measurements; a solved step takes about 20 iterations, and the cap bounds the cost of an infeasible step (an
# obstacle faster than the robot) deterministically (a CPU-time cap would make the runs machine-dependent).
LBF_IPOPT = {**REFERENCE_IPOPT, "hessian_approximation": "limited-memory", "max_iter": 100}


@dataclass(frozen=True)
class ControllerSettings:
    """What one robot's controller is given before it starts: its model, tuning, sensor and learner."""

    ts_s: float
    horizon: int
    cbc_steps: int | None
    cbc_form: str
    q_diag: tuple
    r_diag: tuple
    v_min_mps: float
    v_max_mps: float
    w_max_radps: float
    xy_bound_m: float
    offset_m: float
    beta: float
    lidar: LidarSpec
    sampling: SamplingSpec
    layout: MlpLayout
    learning_rate: float
    epochs_per_step: int
    initial_epochs: int
    batch_size: int | None
    dtype: str
    delta_m: float


def controller_settings(s: LbfSettings) -> ControllerSettings:
    """The part of a scenario a robot's controller may know (no obstacles, no other robots)."""
    return ControllerSettings(
        s.ts_s, s.horizon, s.cbc_steps, s.cbc_form, s.q_diag, s.r_diag, s.v_min_mps, s.v_max_mps, s.w_max_radps,
        s.xy_bound_m, s.offset_m, s.beta, s.lidar, s.sampling_spec, s.layout, s.learning_rate, s.epochs_per_step,
        s.initial_epochs, s.batch_size, s.dtype, s.delta_m)


def ocp_spec(c: ControllerSettings, constraint) -> OcpSpec:
    """Eq. (3.105) for one robot: loss (3.96), Euler modified unicycle (3.94), bounds (3.95), one CBC piece."""
    return OcpSpec(
        n_agents=1, horizon=c.horizon, dt=c.ts_s,
        costs=(QuadraticCost(np.diag(c.q_diag), np.diag(c.r_diag)),), constraints=(constraint,),
        dynamics=offset_unicycle(c.offset_m, "euler"),
        state_lower=(-c.xy_bound_m, -c.xy_bound_m, -np.inf), state_upper=(c.xy_bound_m, c.xy_bound_m, np.inf),
        input_lower=(c.v_min_mps, -c.w_max_radps), input_upper=(c.v_max_mps, c.w_max_radps),
    )


def learned_nlp(c: ControllerSettings) -> NmpcController:
    """The NLP of Eq. (3.105) with the network's weights as parameters, built once."""
    piece = LearnedBarrierCbc(c.layout, steps=c.cbc_steps, form=c.cbc_form)
    return NmpcController(ocp_spec(c, piece), SolverConfig("lbf", dict(LBF_IPOPT)))


def true_barrier_nlp(c: ControllerSettings, n_obstacles: int) -> NmpcController:
    """The same NMPC with the barrier of Eq. (3.89) on ``n_obstacles`` told circles (Sec. 3.4's CBC)."""
    piece = ObstacleCbc(n_obstacles, form=c.cbc_form, steps=c.cbc_steps)
    return NmpcController(ocp_spec(c, piece), SolverConfig("lbf", dict(LBF_IPOPT)))


def _own(nlp: NmpcController) -> NmpcController:
    """A robot's own controller on a shared built NLP: the CasADi functions are shared, the warm start is not."""
    mine = copy.copy(nlp)
    mine.reset()
    return mine


@dataclass(frozen=True)
class LbfStep:
    """What one step of a robot's controller did."""

    u: np.ndarray                 # applied input [v, w]
    weights: np.ndarray           # the network's weights the NLP used
    plan_states: np.ndarray       # (N+1, 3) predicted states
    plan_inputs: np.ndarray       # (N, 2)
    success: bool
    status: str
    iterations: int
    fallback: bool
    sample_time_s: float          # Algorithm 7's sampling and labelling (wall)
    train_time_s: float           # the epochs of this step (wall)
    solve_time_s: float           # the NLP (wall, warm start included)
    loss: float                   # the last training MSE
    n_samples: int


class LbfController:
    """One robot's NMPC-LBF: its scans and odometry in, its input out (Algorithm 6, decentralized)."""

    def __init__(self, settings: ControllerSettings, goal: np.ndarray, seed: int,
                 nlp: NmpcController | None = None) -> None:
        self.settings = settings
        self.goal = np.asarray(goal, dtype=float).reshape(3)
        self.learner = BarrierLearner(settings.layout, settings.learning_rate, settings.batch_size, seed,
                                      settings.dtype)
        self.nmpc = _own(nlp) if nlp is not None else learned_nlp(settings)
        self.initial_train_time_s = float("nan")
        self._started = False

    def step(self, scan: Scan, pose: np.ndarray) -> LbfStep:
        """Algorithm 6, lines 3-7: samples from this scan at this pose, training, solve; returns U*(0)."""
        c = self.settings
        pose = np.asarray(pose, dtype=float).reshape(3)
        start = time.perf_counter()
        own = Scan(pose, np.asarray(scan.angles), np.asarray(scan.ranges), float(scan.range_m))
        x, h = training_set(own, c.sampling)
        sampled = time.perf_counter()
        if not self._started:                    # Algorithm 6, line 1: the network's first training
            self.learner.fit(x, h, c.initial_epochs)
            self.initial_train_time_s = time.perf_counter() - sampled
            self._started = True
            sampled = time.perf_counter()
        loss = self.learner.fit(x, h, c.epochs_per_step)
        trained = time.perf_counter()
        weights = self.learner.weights()
        sol = self.nmpc.solve(pose[None], {"x_ref": self.goal, "beta": np.array([c.beta]), "mlp_weights": weights})
        return LbfStep(sol.u[0], weights, sol.X[:, 0], sol.U[:, 0], sol.success, sol.status, sol.iterations,
                       sol.fallback, sampled - start, trained - sampled, sol.solve_time_s, loss, len(h))


class TrueBarrierController:
    """The baseline: the same NMPC with the true barrier (Eq. 3.89) of circles it is told about each step.

    The safety radius of the robot in Eq. (3.89) is delta, so that the barrier's zero level lies delta from
    every surface, where the learned barrier's label (Eq. 3.101) puts it.
    """

    def __init__(self, settings: ControllerSettings, goal: np.ndarray, n_obstacles: int,
                 nlp: NmpcController | None = None) -> None:
        self.settings = settings
        self.goal = np.asarray(goal, dtype=float).reshape(3)
        self.n_obstacles = n_obstacles
        self.nmpc = _own(nlp) if nlp is not None else true_barrier_nlp(settings, n_obstacles)

    def step(self, pose: np.ndarray, centres: np.ndarray, radii: np.ndarray, velocities: np.ndarray):
        c = self.settings
        params = {"x_ref": self.goal, "beta": np.array([c.beta]), "robot_radii": np.array([c.delta_m]),
                  "obstacle_centres": np.asarray(centres, dtype=float).T,
                  "obstacle_radii": np.asarray(radii, dtype=float).reshape(1, -1),
                  "obstacle_velocities": np.asarray(velocities, dtype=float).T}
        return self.nmpc.solve(np.asarray(pose, dtype=float).reshape(1, 3), params)
