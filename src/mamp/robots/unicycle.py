"""The unicycle (differential-drive) robot, Eq. (3.23) / (3.56), and its integrators.

State ``[x, y, theta]`` (m, m, rad), input ``[v, omega]`` (m/s, rad/s); arrays may carry
leading batch dimensions (several robots at once). The plant is integrated exactly for
piecewise-constant inputs (:func:`step_exact`) or by RK4; the forward-Euler step of
Eq. (3.57)-(3.58) is the NMPC prediction model, so the two differ on purpose.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from mamp.repro.errors import ParameterError, require_int_at_least, require_positive


def _check(state: np.ndarray, control: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    state = np.asarray(state, dtype=float)
    control = np.asarray(control, dtype=float)
    if state.shape[-1:] != (3,):
        raise ParameterError(f"state must end in [x, y, theta] (size 3), got shape {state.shape}")
    if control.shape[-1:] != (2,):
        raise ParameterError(f"control must end in [v, omega] (size 2), got shape {control.shape}")
    return state, control


def rhs(state: np.ndarray, control: np.ndarray) -> np.ndarray:
    """``[v cos(theta), v sin(theta), omega]``, Eq. (3.23).

    Parameters
    ----------
    state : array_like
        States (..., 3), ``[x, y, theta]``.
    control : array_like
        Inputs (..., 2), ``[v, omega]``.

    Returns
    -------
    numpy.ndarray
        The state's rate (..., 3).

    Raises
    ------
    ParameterError
        A state not ending in size 3 or an input not ending in size 2.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import rhs
    >>> rhs(np.zeros(3), np.array([1.0, 0.5])).tolist()
    [1.0, 0.0, 0.5]
    """
    state, control = _check(state, control)
    v, omega = control[..., 0], control[..., 1]
    theta = state[..., 2]
    return np.stack([v * np.cos(theta), v * np.sin(theta), omega], axis=-1)


def step_euler(state: np.ndarray, control: np.ndarray, dt: float) -> np.ndarray:
    """Forward Euler, Eq. (3.57)-(3.58): the NMPC prediction model.

    Parameters
    ----------
    state : array_like
        States (..., 3), ``[x, y, theta]``.
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.

    Returns
    -------
    numpy.ndarray
        The next states (..., 3).

    Raises
    ------
    ParameterError
        ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_euler
    >>> step_euler(np.zeros(3), np.array([1.0, 0.5]), 0.1).tolist()
    [0.1, 0.0, 0.05]
    """
    return np.asarray(state, dtype=float) + require_positive("dt", dt) * rhs(state, control)


def step_rk4(state: np.ndarray, control: np.ndarray, dt: float) -> np.ndarray:
    """One classical Runge-Kutta step with the input held constant.

    Parameters
    ----------
    state : array_like
        States (..., 3), ``[x, y, theta]``.
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.

    Returns
    -------
    numpy.ndarray
        The next states (..., 3).

    Raises
    ------
    ParameterError
        ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_rk4
    >>> step_rk4(np.zeros(3), np.array([1.0, 0.5]), 0.1).round(6).tolist()
    [0.099958, 0.002499, 0.05]
    """
    dt = require_positive("dt", dt)
    k1 = rhs(state, control)
    k2 = rhs(state + 0.5 * dt * k1, control)
    k3 = rhs(state + 0.5 * dt * k2, control)
    k4 = rhs(state + dt * k3, control)
    return np.asarray(state, dtype=float) + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def step_exact(state: np.ndarray, control: np.ndarray, dt: float) -> np.ndarray:
    """Exact solution of Eq. (3.23) over ``dt`` for constant ``(v, omega)``.

    Along an arc, ``x += v (sin(theta + omega dt) - sin(theta)) / omega`` and
    ``y -= v (cos(theta + omega dt) - cos(theta)) / omega``; written with
    ``sinc`` so that ``omega -> 0`` gives the straight line without a branch.

    Parameters
    ----------
    state : array_like
        States (..., 3), ``[x, y, theta]``.
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.

    Returns
    -------
    numpy.ndarray
        The states after ``dt`` (..., 3); theta is not wrapped.

    Raises
    ------
    ParameterError
        ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    Half a turn at 1 m/s: a half circle of radius 1 / pi.

    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_exact
    >>> step_exact(np.zeros(3), np.array([1.0, np.pi]), 1.0).round(5).tolist()
    [0.0, 0.63662, 3.14159]
    """
    state, control = _check(state, control)
    dt = require_positive("dt", dt)
    v, omega = control[..., 0], control[..., 1]
    theta = state[..., 2]
    half = 0.5 * omega * dt
    chord = v * dt * np.sinc(half / np.pi)  # length of the chord of the arc
    heading = theta + half  # the chord points halfway through the turn
    return np.stack(
        [state[..., 0] + chord * np.cos(heading), state[..., 1] + chord * np.sin(heading), theta + omega * dt],
        axis=-1,
    )


#: The plant integrators by name, each ``step(state, control, dt)``: ``"exact"`` (:func:`step_exact`),
#: ``"rk4"`` (:func:`step_rk4`) and ``"euler"`` (:func:`step_euler`).
STEPPERS: dict[str, Callable[[np.ndarray, np.ndarray, float], np.ndarray]] = {
    "exact": step_exact, "rk4": step_rk4, "euler": step_euler,
}


def simulate(
    state0: np.ndarray,
    controller: Callable[[float, np.ndarray], np.ndarray],
    dt: float,
    steps: int,
    method: str = "exact",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Zero-order-hold closed loop: ``u_k = controller(t_k, x_k)``, then one plant step.

    Returns times (steps + 1,), states (steps + 1, ..., 3) and inputs (steps, ..., 2).

    Parameters
    ----------
    state0 : array_like
        The start (..., 3).
    controller : callable
        ``controller(t, x) -> u`` (..., 2).
    dt : float
        Sample time [s].
    steps : int
        Number of steps, >= 1.
    method : {"exact", "rk4", "euler"}, optional
        The plant (:data:`STEPPERS`).

    Returns
    -------
    t : numpy.ndarray
        Times (steps + 1,) [s].
    states : numpy.ndarray
        States (steps + 1, ..., 3).
    inputs : numpy.ndarray
        Inputs (steps, ..., 2).

    Raises
    ------
    ParameterError
        An unknown method, ``steps`` < 1, or ``dt`` not positive.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import simulate
    >>> t, states, inputs = simulate(np.zeros(3), lambda t, x: np.array([1.0, 0.0]), dt=0.1, steps=5)
    >>> t.shape, states[-1].round(6).tolist(), inputs.shape
    ((6,), [0.5, 0.0, 0.0], (5, 2))
    """
    if method not in STEPPERS:
        raise ParameterError(f"method must be one of {sorted(STEPPERS)}, got {method!r}")
    require_int_at_least("steps", steps, 1)
    step = STEPPERS[method]
    states = [np.asarray(state0, dtype=float)]
    inputs = []
    for k in range(steps):
        u = np.asarray(controller(k * dt, states[-1]), dtype=float)
        inputs.append(u)
        states.append(step(states[-1], u, dt))
    return np.arange(steps + 1) * dt, np.stack(states), np.stack(inputs)


def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Angle(s) wrapped to [-pi, pi).

    Parameters
    ----------
    angle : float or array_like
        Angles [rad].

    Returns
    -------
    numpy.ndarray or float
        The wrapped angles.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import wrap_angle
    >>> wrap_angle(np.array([1.5 * np.pi, np.pi])).round(4).tolist()
    [-1.5708, -3.1416]
    """
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def heading_quaternion(theta: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
    """``(q_z, q_w) = (sin(theta/2), cos(theta/2))``, the planar heading quaternion, Eq. (3.25).

    Parameters
    ----------
    theta : float or array_like
        Headings [rad].

    Returns
    -------
    q_z, q_w : numpy.ndarray
        The quaternion's z and w components.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import heading_quaternion
    >>> [round(float(q), 4) for q in heading_quaternion(np.pi / 2)]
    [0.7071, 0.7071]
    """
    half = 0.5 * np.asarray(theta, dtype=float)
    return np.sin(half), np.cos(half)


def offset_rhs(state: np.ndarray, control: np.ndarray, a: float) -> np.ndarray:
    """The modified unicycle of a point ``a`` ahead of the wheel axle, Eq. (3.94) (consistent form).

    ``[v cos(theta) - a omega sin(theta), v sin(theta) + a omega cos(theta), omega]``: the velocity of
    ``p = c + a (cos theta, sin theta)`` when the axle centre c moves as Eq. (3.23). Eq. (3.81) writes
    the same model with ``a omega`` inside g and the sign of the y row flipped (erratum).

    Parameters
    ----------
    state : array_like
        Poses of the point (..., 3).
    control : array_like
        Inputs (..., 2), ``[v, omega]``.
    a : float
        Offset of the point ahead of the axle [m], > 0.

    Returns
    -------
    numpy.ndarray
        The rate of the point's pose (..., 3).

    Raises
    ------
    ParameterError
        ``a`` not positive, or misshapen arrays.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import offset_rhs
    >>> offset_rhs(np.zeros(3), np.array([1.0, 1.0]), a=0.1).tolist()
    [1.0, 0.1, 1.0]
    """
    state, control = _check(state, control)
    a = require_positive("a", a)
    v, omega = control[..., 0], control[..., 1]
    theta = state[..., 2]
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([v * c - a * omega * s, v * s + a * omega * c, omega], axis=-1)


def axle_from_offset(state: np.ndarray, a: float) -> np.ndarray:
    """The axle-centre pose of a robot whose offset point (Eq. 3.94) has pose ``state``.

    Parameters
    ----------
    state : array_like
        Poses of the point (..., 3).
    a : float
        Offset of the point ahead of the axle [m].

    Returns
    -------
    numpy.ndarray
        Poses of the axle centre (..., 3).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import axle_from_offset
    >>> axle_from_offset(np.array([1.0, 0.0, 0.0]), 0.1).tolist()
    [0.9, 0.0, 0.0]
    """
    state = np.asarray(state, dtype=float)
    theta = state[..., 2]
    return np.stack([state[..., 0] - a * np.cos(theta), state[..., 1] - a * np.sin(theta), theta], axis=-1)


def offset_from_axle(state: np.ndarray, a: float) -> np.ndarray:
    """The offset-point pose ``p = c + a (cos theta, sin theta)`` of an axle-centre pose.

    Parameters
    ----------
    state : array_like
        Poses of the axle centre (..., 3).
    a : float
        Offset of the point ahead of the axle [m].

    Returns
    -------
    numpy.ndarray
        Poses of the point (..., 3).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import offset_from_axle
    >>> offset_from_axle(np.array([0.9, 0.0, 0.0]), 0.1).tolist()
    [1.0, 0.0, 0.0]
    """
    state = np.asarray(state, dtype=float)
    theta = state[..., 2]
    return np.stack([state[..., 0] + a * np.cos(theta), state[..., 1] + a * np.sin(theta), theta], axis=-1)


def step_offset_exact(state: np.ndarray, control: np.ndarray, dt: float, a: float) -> np.ndarray:
    """Exact solution of Eq. (3.94) over ``dt`` for held ``(v, omega)``: the axle follows the exact arc
    of Eq. (3.23) (:func:`step_exact`) and the point stays ``a`` ahead of it.

    Parameters
    ----------
    state : array_like
        Poses of the point (..., 3).
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.
    a : float
        Offset of the point ahead of the axle [m], > 0.

    Returns
    -------
    numpy.ndarray
        The point's poses after ``dt`` (..., 3).

    Raises
    ------
    ParameterError
        ``a`` or ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    Turning on the spot moves the point along an arc of radius a:

    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_offset_exact
    >>> step_offset_exact(np.zeros(3), np.array([0.0, 1.0]), 0.1, a=0.1).round(6).tolist()
    [-0.0005, 0.009983, 0.1]
    """
    a = require_positive("a", a)
    return offset_from_axle(step_exact(axle_from_offset(state, a), control, dt), a)


def step_offset_rk4(state: np.ndarray, control: np.ndarray, dt: float, a: float) -> np.ndarray:
    """One classical Runge-Kutta step of Eq. (3.94) with the input held.

    Parameters
    ----------
    state : array_like
        Poses of the point (..., 3).
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.
    a : float
        Offset of the point ahead of the axle [m], > 0.

    Returns
    -------
    numpy.ndarray
        The point's poses after ``dt`` (..., 3).

    Raises
    ------
    ParameterError
        ``a`` or ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_offset_rk4
    >>> step_offset_rk4(np.zeros(3), np.array([1.0, 0.0]), 0.1, a=0.1).tolist()
    [0.1, 0.0, 0.0]
    """
    dt = require_positive("dt", dt)
    k1 = offset_rhs(state, control, a)
    k2 = offset_rhs(state + 0.5 * dt * k1, control, a)
    k3 = offset_rhs(state + 0.5 * dt * k2, control, a)
    k4 = offset_rhs(state + dt * k3, control, a)
    return np.asarray(state, dtype=float) + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def step_offset_euler(state: np.ndarray, control: np.ndarray, dt: float, a: float) -> np.ndarray:
    """Forward Euler of Eq. (3.94): ``x + f(x, u) Ts``, the NMPC prediction model of Sec. 3.4-3.5.

    Parameters
    ----------
    state : array_like
        Poses of the point (..., 3).
    control : array_like
        Inputs (..., 2), ``[v, omega]``, held over the step.
    dt : float
        Step [s], > 0.
    a : float
        Offset of the point ahead of the axle [m], > 0.

    Returns
    -------
    numpy.ndarray
        The point's poses after ``dt`` (..., 3).

    Raises
    ------
    ParameterError
        ``a`` or ``dt`` not positive, or misshapen arrays.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import step_offset_euler
    >>> step_offset_euler(np.zeros(3), np.array([0.0, 1.0]), 0.1, a=0.1).round(6).tolist()
    [0.0, 0.01, 0.1]
    """
    return np.asarray(state, dtype=float) + require_positive("dt", dt) * offset_rhs(state, control, a)


_OFFSET_STEPPERS = {"exact": step_offset_exact, "rk4": step_offset_rk4, "euler": step_offset_euler}


def offset_stepper(a: float, method: str = "exact") -> Callable[[np.ndarray, np.ndarray, float], np.ndarray]:
    """A plant ``step(state, control, dt)`` of the modified unicycle (Eq. 3.94) with offset ``a`` [m].

    Parameters
    ----------
    a : float
        Offset of the point ahead of the axle [m], > 0.
    method : {"exact", "rk4", "euler"}, optional
        The integrator.

    Returns
    -------
    callable
        ``step(state, control, dt) -> next state``, named ``offset_<method>_a<a>``.

    Raises
    ------
    ParameterError
        ``a`` not positive, or an unknown method.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.unicycle import offset_stepper
    >>> step = offset_stepper(0.1)
    >>> step.__name__, step(np.zeros(3), np.array([1.0, 0.0]), 0.1).round(6).tolist()
    ('offset_exact_a0.1', [0.1, 0.0, 0.0])
    """
    a = require_positive("a", a)
    if method not in _OFFSET_STEPPERS:
        raise ParameterError(f"method must be one of {sorted(_OFFSET_STEPPERS)}, got {method!r}")
    inner = _OFFSET_STEPPERS[method]

    def step(state: np.ndarray, control: np.ndarray, dt: float) -> np.ndarray:
        return inner(state, control, dt, a)

    step.__name__ = f"offset_{method}_a{a:g}"
    return step
