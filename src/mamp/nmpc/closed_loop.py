"""The closed loop of Algorithms 1-3: measure (Algorithm 2), solve, apply U*(0), shift.

The plant is integrated apart from the prediction model (exact unicycle or RK4 from
:mod:`mamp.robots.unicycle`, against the Euler model of Eq. 3.57 inside the NMPC), so the
model-plant mismatch is real; the measured state may carry odometry noise. Solver
failures are recorded per step, never raised.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from mamp.nmpc.solver import NmpcController
from mamp.repro.errors import ParameterError, require_int_at_least
from mamp.robots.unicycle import STEPPERS


@dataclass(frozen=True)
class ClosedLoopLog:
    """What happened: plant states (K+1, m, 3), inputs (K, m, 2) and the solver record per step.

    K is the number of steps solved (fewer than ``max_steps`` when the stop test ended the loop).

    Parameters
    ----------
    t : numpy.ndarray
        Times of the plant states (K+1,) [s].
    states : numpy.ndarray
        Plant states (K+1, m, 3).
    measured : numpy.ndarray
        What the controller read at each step (K or K+1, m, nx): the last one is the measurement the
        stop test held on.
    inputs : numpy.ndarray
        Applied inputs (K, m, 2).
    solve_time_s : numpy.ndarray
        Wall time of each step's solve (K,) [s].
    iterations : numpy.ndarray
        Solver iterations per step (K,).
    success : numpy.ndarray
        The step's solve succeeded (K,).
    fallback : numpy.ndarray
        The applied input did not come from the step's solve (K,).
    status : numpy.ndarray
        The solver's status per step (K,).
    predicted_next : numpy.ndarray
        The plan's X(1) at each step (K, m, 3), the model's prediction.
    stopped_by_test : bool
        The loop ended because the stop test held.
    cpu_time_s : numpy.ndarray or None, optional
        CPU time of each solve (K,) [s].
    retried : numpy.ndarray or None, optional
        Steps solved again from rest after a local infeasibility (K,).
    max_slack : numpy.ndarray or None, optional
        The largest slack of the soft rows per step (K,); 0: every row held as a hard one.
    replanned : numpy.ndarray or None, optional
        The stall detector's winning guess per step (K,), ``""`` when none.
    row_violation : numpy.ndarray or None, optional
        The largest violation of the nonlinear rows at each step's returned point (K,).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost, run_closed_loop
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),))
    >>> log = run_closed_loop(NmpcController(spec), np.zeros((1, 3)), {"x_ref": np.array([1.0, 0.0, 0.0])}, 2)
    >>> log.states.shape, log.inputs.shape, log.failures
    ((3, 1, 3), (2, 1, 2), 0)
    """

    t: np.ndarray
    states: np.ndarray
    measured: np.ndarray
    inputs: np.ndarray
    solve_time_s: np.ndarray
    iterations: np.ndarray
    success: np.ndarray
    fallback: np.ndarray
    status: np.ndarray
    predicted_next: np.ndarray     # (K, m, 3) the plan's X(1) at each step (model prediction)
    stopped_by_test: bool          # the loop ended because the stop test held
    cpu_time_s: np.ndarray | None = None   # CPU time of each solve (solve_time_s is wall time)
    retried: np.ndarray | None = None      # steps solved again from rest after a local infeasibility
    max_slack: np.ndarray | None = None    # per step: the largest slack of soft rows (0: all held as hard rows)
    replanned: np.ndarray | None = None    # per step: the stall detector's winning guess ("" when none)
    row_violation: np.ndarray | None = None  # per step: largest violation of the nonlinear rows at the returned point

    @property
    def failures(self) -> int:
        """The number of steps whose solve failed."""
        return int(np.sum(~self.success))


def run_closed_loop(
    controller: NmpcController,
    x0: np.ndarray,
    parameters: Callable[[int], Mapping[str, np.ndarray]] | Mapping[str, np.ndarray],
    max_steps: int,
    plant: str | Callable[[np.ndarray, np.ndarray, float], np.ndarray] = "exact",
    stop: Callable[[np.ndarray], bool] | None = None,
    noise_std: tuple[float, float, float] = (0.0, 0.0, 0.0),
    seed: int = 0,
    measure: Callable[[np.ndarray], np.ndarray] | None = None,
) -> ClosedLoopLog:
    """Run the loop from the plant state ``x0`` (m, 3) for at most ``max_steps`` steps.

    ``parameters`` gives the NMPC parameters other than ``x0`` (a mapping, or a function
    of the step index for time-varying ones). ``stop(measured)`` ends the loop before a
    solve (the while condition of Algorithm 1). ``plant`` is a name of
    :data:`mamp.robots.unicycle.STEPPERS` or a stepper ``step(state, control, dt)`` (for
    example :func:`mamp.robots.unicycle.offset_stepper`). The start is checked by every
    constraint piece (nothing overlapping at X(0)) before the first solve. ``measure(state)`` maps the
    (noisy) plant state (m, nx) to what the controller reads (Algorithm 2's measurement; default: the state
    itself), for example the heading an odometry message's quaternion gives.

    Parameters
    ----------
    controller : NmpcController
        The controller; it is reset first (a new run).
    x0 : array_like
        The plant's start (m, 3).
    parameters : Mapping of str to array_like, or callable
        The NMPC parameters other than ``x0``, or ``parameters(k)`` giving them at step k.
    max_steps : int
        At most this many steps, >= 1.
    plant : str or callable, optional
        A name of :data:`mamp.robots.unicycle.STEPPERS` (default ``"exact"``) or ``step(state, control, dt)``.
    stop : callable or None, optional
        ``stop(measured) -> bool``, tested before each solve.
    noise_std : tuple of float, optional
        Std of the Gaussian measurement noise on x, y and theta.
    seed : int, optional
        Seed of the noise.
    measure : callable or None, optional
        ``measure(state) -> measured``, applied after the noise.

    Returns
    -------
    ClosedLoopLog
        The plant states, inputs and the solver's record of every step.

    Raises
    ------
    ParameterError
        An unknown plant, ``max_steps`` < 1, or a start a constraint piece refuses (or a bad parameter).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import NmpcController, OcpSpec, QuadraticCost, run_closed_loop
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.diag([1.0, 1.0, 0.1]), np.diag([0.1, 0.1])),),
    ...                input_lower=(-0.22, -2.84), input_upper=(0.22, 2.84))
    >>> log = run_closed_loop(NmpcController(spec), np.zeros((1, 3)), {"x_ref": np.array([1.0, 0.0, 0.0])},
    ...                       max_steps=3)
    >>> log.states[-1].round(3).tolist()   # 3 steps at the speed limit, 0.22 m/s
    [[0.066, 0.0, 0.0]]
    """
    step = resolve_plant(plant)
    require_int_at_least("max_steps", max_steps, 1)
    first = parameters(0) if callable(parameters) else parameters
    controller.check_start(np.asarray(x0, dtype=float), first)
    dt = controller.spec.dt
    rng = np.random.default_rng(seed)
    noise = np.asarray(noise_std, dtype=float)
    x = np.asarray(x0, dtype=float).copy()
    controller.reset()
    states, measured, inputs, times, iters, ok, fb, status, predicted = [x.copy()], [], [], [], [], [], [], [], []
    cpu, retried, slack, replanned, violation = [], [], [], [], []
    stopped = False
    for k in range(max_steps):
        y = x + rng.normal(0.0, 1.0, x.shape) * noise if noise.any() else x.copy()   # Algorithm 2
        if measure is not None:
            y = np.asarray(measure(y), dtype=float)
        measured.append(y)
        if stop is not None and stop(y):
            stopped = True
            break
        params = parameters(k) if callable(parameters) else parameters
        sol = controller.solve(y, params)
        u = sol.u
        inputs.append(u)
        times.append(sol.solve_time_s), iters.append(sol.iterations), ok.append(sol.success), cpu.append(sol.cpu_time_s)
        retried.append(sol.retried), slack.append(sol.max_slack), replanned.append(sol.replanned)
        violation.append(sol.row_violation)
        fb.append(sol.fallback), status.append(sol.status), predicted.append(sol.X[min(1, len(sol.X) - 1)])
        x = step(x, u, dt)
        states.append(x.copy())
    m = x.shape[0]
    K = len(inputs)
    return ClosedLoopLog(
        t=np.arange(len(states)) * dt, states=np.stack(states), measured=np.stack(measured),
        inputs=np.stack(inputs) if K else np.zeros((0, m, 2)), solve_time_s=np.array(times, dtype=float),
        iterations=np.array(iters, dtype=int), success=np.array(ok, dtype=bool), fallback=np.array(fb, dtype=bool),
        status=np.array(status, dtype=str), predicted_next=np.stack(predicted) if K else np.zeros((0, m, 3)),
        stopped_by_test=stopped, cpu_time_s=np.array(cpu, dtype=float),
        retried=np.array(retried, dtype=bool), max_slack=np.array(slack, dtype=float),
        replanned=np.array(replanned, dtype=str), row_violation=np.array(violation, dtype=float),
    )


def resolve_plant(plant: str | Callable[[np.ndarray, np.ndarray, float], np.ndarray]
                  ) -> Callable[[np.ndarray, np.ndarray, float], np.ndarray]:
    """A plant stepper from its name in STEPPERS, or the callable itself.

    Parameters
    ----------
    plant : str or callable
        A name of :data:`mamp.robots.unicycle.STEPPERS` or a stepper ``step(state, control, dt)``.

    Returns
    -------
    callable
        ``step(state, control, dt) -> next state``.

    Raises
    ------
    ParameterError
        An unknown name.

    Examples
    --------
    >>> from mamp.nmpc import resolve_plant
    >>> resolve_plant("rk4").__name__
    'step_rk4'
    """
    if callable(plant):
        return plant
    if plant not in STEPPERS:
        raise ParameterError(f"plant must be one of {sorted(STEPPERS)} or a stepper function, got {plant!r}")
    return STEPPERS[plant]


def pairwise_min_distance(states: np.ndarray) -> float:
    """Smallest distance between any two agents over the samples of (T, m, >=2) positions.

    Parameters
    ----------
    states : array_like
        States (T, m, >= 2); the first two of each are its position.

    Returns
    -------
    float
        The distance; inf for one agent.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import pairwise_min_distance
    >>> pairwise_min_distance(np.array([[[0, 0], [1, 0]], [[0, 0], [0.5, 0]]]))
    0.5
    """
    p = np.asarray(states)[..., :2]
    m = p.shape[1]
    if m < 2:
        return float("inf")
    i, j = np.triu_indices(m, 1)
    return float(np.linalg.norm(p[:, i] - p[:, j], axis=-1).min())


def pairwise_min_distance_continuous(states: np.ndarray, inputs: np.ndarray, dt: float, substeps: int = 10,
                                     plant: str | Callable[[np.ndarray, np.ndarray, float], np.ndarray] = "exact"
                                     ) -> float:
    """The same between samples: each step re-integrated by the plant in ``substeps`` pieces.

    Parameters
    ----------
    states : numpy.ndarray
        Plant states (K+1, m, 3).
    inputs : numpy.ndarray
        The inputs held over each step (K, m, 2).
    dt : float
        Sample time Ts [s].
    substeps : int, optional
        Pieces per step, >= 1.
    plant : str or callable, optional
        The plant (:func:`resolve_plant`).

    Returns
    -------
    float
        The smallest distance at the samples and the substeps.

    Raises
    ------
    ParameterError
        ``substeps`` < 1 or an unknown plant.

    Examples
    --------
    Two robots passing each other 0.1 m apart between the samples:

    >>> import numpy as np
    >>> from mamp.nmpc import pairwise_min_distance, pairwise_min_distance_continuous
    >>> states = np.array([[[0, 0, 0], [1, 0.1, np.pi]], [[1, 0, 0], [0, 0.1, np.pi]]])
    >>> inputs = np.array([[[1.0, 0.0], [1.0, 0.0]]])
    >>> round(pairwise_min_distance(states), 3), round(pairwise_min_distance_continuous(states, inputs, 1.0), 3)
    (1.005, 0.1)
    """
    require_int_at_least("substeps", substeps, 1)
    exact = resolve_plant(plant)
    best = pairwise_min_distance(states)
    for k in range(inputs.shape[0]):
        x = states[k]
        for _ in range(substeps):
            x = exact(x, inputs[k], dt / substeps)
            best = min(best, pairwise_min_distance(x[None]))
    return best
