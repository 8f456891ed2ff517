"""The author's published Crazyflie tracking script, replayed without ROS (issue 27, Sec. 3.6).

The script (``myMovingTarget_tracking_tb3_fiveCF_failOne.py`` of the author's repository) runs the
law of Eq. (3.116)-(3.118) in its own form, ``u_i = m x_t'' - k1 e_i - k2 e_i' - k3 grad V_i``,
integrates a model of each UAV itself and sends the model's positions to the Crazyflies as
position set-points. The replay keeps its numbers, its logic and its order of operations, and
swaps only the ROS input/output: the ground robot (a Turtlebot3 driven at constant ``v, w``, read
back through its odometry) is the exact unicycle of :mod:`mamp.robots.unicycle`, and the
set-points are recorded instead of published.

Each way the script departs from the dissertation is a switch whose default is the script's:

- ``integration``: ``unit_mass`` (the script: ``x' += u dt; x += x' dt``, a unit-mass model while
  the feedforward uses ``m``) or ``mass`` (``x' += u / m dt``: Eq. 3.114 with the same Euler step);
- ``potential_weight``: ``sqrt_a`` (the script: ``p = sqrt(a)`` in ``(1 - p / r^2)``) or ``a``
  (Eq. 3.118's ``(1 - a / r^2)``; equal at the script's a = 1);
- ``pair_drop``: ``first_far_pair`` (the script: the first pair, in the order 12, 13, 23, 14, 15,
  24, 25, 34, 35, 45, farther than ``sqrt(p)`` loses its term in both UAVs' gradients; the other
  far pairs keep theirs) or ``none`` (Eq. 3.118: every pair);
- ``wall_s_per_step``: the wall time one loop pass takes, during which the real ground robot
  drives on: the script sleeps 0.1 s after each of its five publications, 0.5 s per pass, while
  the model advances ``dt`` = 0.05 s; ``dt`` itself is real time. The loop stops once ``t_final``
  seconds of wall time have passed (the script's ``now - start > t_final``).

As published the script calls ``update_params`` before defining it (a ``NameError`` before take-off,
switch ``update_params: skipped`` is the only value the replay can take) and has no failure logic:
no UAV fails in it.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from mamp.repro.author import FEEDBACK_LAW_ROWS, ComparisonRow, ReplayPairing, ScriptDefect
from mamp.repro.errors import ConfigError, ParameterError, require_positive, require_positive_fields
from mamp.repro.results import SimulationResult
from mamp.robots.unicycle import step_exact
from mamp.uav.model import control
from mamp.uav.settings import Gains

INTEGRATIONS = ("unit_mass", "mass")
POTENTIAL_WEIGHTS = ("sqrt_a", "a")
PAIR_DROPS = ("first_far_pair", "none")


@dataclass(frozen=True)
class ScriptGains:
    """The script's gains: ``u = m x_t'' - k1 e - k2 e' - k3 grad V`` with the potential constant ``a``."""

    m: float
    k1: float
    k2: float
    k3: float
    a: float

    def __post_init__(self) -> None:
        require_positive_fields(self, {name: f"script gain {name}" for name in ("m", "k1", "k2", "k3", "a")})


@dataclass(frozen=True)
class AuthorScript:
    """One replay: the script's numbers and the switches (module docstring)."""

    gains: ScriptGains
    dt_s: float                      # the script's dt: the model's Euler step
    t_final_s: float                 # the tracking loop's wall-time limit
    wall_s_per_step: float           # wall time per loop pass (the script: 5 x 0.1 s)
    altitude_m: float                # the script's z_des = H / D after take-off
    initial_positions_m: tuple[tuple[float, float], ...]
    target_start: tuple[float, float, float]   # the Turtlebot3's X0: x [m], y [m], heading [rad]
    target_speed_mps: float
    target_turn_radps: float
    integration: str = "unit_mass"
    potential_weight: str = "sqrt_a"
    pair_drop: str = "first_far_pair"
    update_params: str = "skipped"

    def __post_init__(self) -> None:
        if isinstance(self.gains, Mapping):
            object.__setattr__(self, "gains", ScriptGains(**self.gains))
        for name in ("dt_s", "t_final_s", "wall_s_per_step", "altitude_m"):
            require_positive(name, getattr(self, name))
        for name, allowed in (("integration", INTEGRATIONS), ("potential_weight", POTENTIAL_WEIGHTS),
                              ("pair_drop", PAIR_DROPS), ("update_params", ("skipped",))):
            if getattr(self, name) not in allowed:
                raise ParameterError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        starts = np.asarray(self.initial_positions_m, dtype=float)
        if starts.ndim != 2 or starts.shape[1] != 2 or len(starts) < 2:
            raise ParameterError(f"initial_positions_m must list two or more [x, y] pairs, got {self.initial_positions_m}")
        if len(self.target_start) != 3:
            raise ParameterError(f"target_start must be [x, y, heading_rad], got {self.target_start}")

    @property
    def steps(self) -> int:
        """Loop passes: the script runs ``while t < t_final`` (model time, ``t += dt`` in floating point) and
        breaks once ``now - start > t_final`` (wall time, checked after each pass): the fewer of the two."""
        model, t = 0, 0.0
        while t < self.t_final_s:
            model, t = model + 1, t + self.dt_s
        wall = int(np.floor(self.t_final_s / self.wall_s_per_step + 1e-9)) + 1
        return min(model, wall)


def author_from_params(params: Mapping[str, Any]) -> AuthorScript:
    given = {k: v for k, v in params.items() if k != "kind"}
    names = {f.name for f in dataclasses.fields(AuthorScript)}
    unknown, required = sorted(set(given) - names), {f.name for f in dataclasses.fields(AuthorScript)
                                                       if f.default is dataclasses.MISSING}
    if unknown:
        raise ConfigError(f"unknown parameter(s) {unknown} for AuthorScript; known: {sorted(names)}")
    if missing := sorted(required - set(given)):
        raise ConfigError(f"missing parameter(s) {missing} for AuthorScript")
    values = dict(given)
    values["initial_positions_m"] = tuple(tuple(float(c) for c in p) for p in values["initial_positions_m"])
    values["target_start"] = tuple(float(c) for c in values["target_start"])
    return AuthorScript(**values)


def script_pairs(n: int) -> list[tuple[int, int]]:
    """The order in which the script tests its pairs for ``pair_drop``: 12, 13, 23, 14, 15, 24, 25, 34, 35, 45.

    (Its three-UAV scripts test 12, 13, 23: the same order restricted to three.)
    """
    order = [(0, 1), (0, 2), (1, 2)]
    order += [p for p in itertools.combinations(range(n), 2) if p not in order]
    return [p for p in order if p[1] < n]


def script_gradients(positions: np.ndarray, a: float, weight: str, drop: str) -> np.ndarray:
    """``grad V_i = sum_j (1 - p / r_ij^2) u_ij`` as the script computes it (Eq. 3.118 with its switches).

    ``p = sqrt(a)`` (``weight = "sqrt_a"``) or ``a``; with ``drop = "first_far_pair"`` the first pair of
    :func:`script_pairs` farther than ``sqrt(p)`` loses its term in both gradients.
    """
    x = np.asarray(positions, dtype=float)
    p = np.sqrt(a) if weight == "sqrt_a" else a
    grad = np.zeros_like(x)
    pairs = script_pairs(len(x))
    terms = {}
    for i, j in pairs:
        r = x[i] - x[j]
        d = float(np.linalg.norm(r))
        terms[(i, j)] = (1.0 - p / d**2) * r / d, d
    dropped = None
    if drop == "first_far_pair":
        dropped = next((pair for pair in pairs if terms[pair][1] > np.sqrt(p)), None)
    for (i, j), (term, _) in terms.items():
        if (i, j) != dropped:
            grad[i] += term
            grad[j] -= term
    return grad


def script_control(e: np.ndarray, e_dot: np.ndarray, positions: np.ndarray, target_acc: np.ndarray,
                   gains: ScriptGains, weight: str = "sqrt_a", drop: str = "first_far_pair") -> np.ndarray:
    """The script's ``u_i = m x_t'' - k1 e_i - k2 e_i' - k3 grad V_i`` (Eq. 3.116 in its form)."""
    grad = script_gradients(positions, gains.a, weight, drop)
    return gains.m * target_acc[None, :] - gains.k1 * e - gains.k2 * e_dot - gains.k3 * grad


def law_difference(gains: ScriptGains, n_states: int, n_uavs: int, seed: int) -> float:
    """Largest ``|u_script - u_Eq.3.116|`` over random states, with every pair kept and ``p = a``: the script's
    law is Eq. (3.116)-(3.118) with K1 = k1, Lambda = k2 / k1, K2 = k3 (:meth:`Gains.from_script`)."""
    rng = np.random.default_rng(seed)
    ours = Gains.from_script(gains.m, gains.k1, gains.k2, gains.k3, gains.a)
    worst = 0.0
    for _ in range(n_states):
        pos = rng.uniform(-2.0, 2.0, size=(n_uavs, 3))
        e, e_dot, acc = rng.normal(size=(n_uavs, 3)), rng.normal(size=(n_uavs, 3)), rng.normal(size=3)
        u = script_control(e, e_dot, pos, acc, gains, weight="a", drop="none")
        worst = max(worst, float(np.max(np.abs(u - control(e, e_dot, pos, acc, ours)))))
    return worst


def turtlebot(script: AuthorScript, t_wall: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ground robot at wall time ``t``: position, and the script's velocity and acceleration from its heading.

    The script reads the pose from odometry (the exact unicycle here) and forms ``v (cos th, sin th)`` and
    ``v w (-sin th, cos th)`` from the commanded ``v, w``, with z = 0 for both.
    """
    v, w = script.target_speed_mps, script.target_turn_radps
    start = np.asarray(script.target_start, dtype=float)
    x, y, th = step_exact(start, np.array([v, w]), t_wall) if t_wall > 0 else start
    velocity = np.array([v * np.cos(th), v * np.sin(th), 0.0])
    acceleration = np.array([-v * w * np.sin(th), v * w * np.cos(th), 0.0])
    return np.array([x, y, th]), velocity, acceleration


def replay(script: AuthorScript) -> SimulationResult:
    """Run the script's tracking loop: per pass, read the target, form grad V and u (Eq. 3.116 in the script's
    form), step the model (``integration``), record the set-points; the target drives on in wall time."""
    g = script.gains
    n = len(script.initial_positions_m)
    x = np.column_stack([np.asarray(script.initial_positions_m, dtype=float), np.full(n, script.altitude_m)])
    x_dot = np.zeros_like(x)
    steps = script.steps
    positions, targets, t_model = np.zeros((steps + 1, n, 3)), np.zeros((steps + 1, 3)), np.zeros(steps + 1)
    positions[0] = x
    targets[0] = turtlebot(script, 0.0)[0]
    for k in range(steps):
        pose, velocity, acceleration = turtlebot(script, k * script.wall_s_per_step)
        x_ref = np.array([pose[0], pose[1], script.altitude_m])
        u = script_control(x - x_ref, x_dot - velocity, x, acceleration, g, script.potential_weight, script.pair_drop)
        x_dot = x_dot + (u if script.integration == "unit_mass" else u / g.m) * script.dt_s
        x = x + x_dot * script.dt_s
        positions[k + 1], t_model[k + 1] = x, (k + 1) * script.dt_s
        targets[k + 1] = turtlebot(script, (k + 1) * script.wall_s_per_step)[0]
    return SimulationResult(
        {"positions": positions, "targets": targets, "t_model": t_model,
         "t_wall": np.arange(steps + 1) * script.wall_s_per_step},
        replay_metrics(script, positions, targets, t_model),
        replay_trajectory(t_model, positions, targets))


def replay_metrics(script: AuthorScript, positions: np.ndarray, targets: np.ndarray,
                   t_model: np.ndarray) -> dict[str, float | int | None]:
    """Centroid lag behind the target (last full target period of model time, or the whole run when shorter),
    the smallest UAV distance, the model time covered, and the law's agreement with Eq. (3.116)."""
    lag = np.linalg.norm(positions[:, :, :2].mean(axis=1) - targets[:, :2], axis=1)
    period = 2 * np.pi / script.target_turn_radps if script.target_turn_radps else t_model[-1]
    last = t_model >= t_model[-1] - period
    diff = positions[:, :, None, :] - positions[:, None, :, :]
    dist = np.linalg.norm(diff, axis=-1)
    dist[:, np.arange(positions.shape[1]), np.arange(positions.shape[1])] = np.inf
    return {"centroid_lag_last_period_max_m": float(lag[last].max()),
            "centroid_lag_final_m": float(lag[-1]),
            "min_pair_distance_m": float(dist.min()),
            "model_time_s": float(t_model[-1]),
            "wall_time_s": float((len(t_model) - 1) * script.wall_s_per_step),
            "steps": int(len(t_model) - 1),
            "law_max_abs_difference": law_difference(script.gains, 1000, positions.shape[1], seed=0),
            "centroid_lag_closed_form_m": (centroid_lag_closed_form(script)
                                           if np.isclose(script.wall_s_per_step, script.dt_s) else None)}


def centroid_lag_closed_form(script: AuthorScript) -> float:
    """Steady amplitude of the centroid's lag on the target's circle, exact for the script's discrete loop.

    The pair terms cancel in the centroid (each pair enters i and j with opposite signs, also when dropped),
    so with the target read at the model's own times (``wall_s_per_step == dt_s``) the centroid's errors
    ``e_k = c_k - x_t(t_k)`` and ``v_k = c_k' - x_t'(t_k)`` follow the script's two updates
    ``c' += dt (m a_t - k1 e - k2 v) / mu`` (``mu = 1`` for ``unit_mass``, ``m`` for ``mass``) and
    ``c += dt c'``. In the complex plane the target is ``X0 z^k`` (radius v / w, ``z = exp(i w dt)``), its
    velocity ``i w X0 z^k`` and acceleration ``-w^2 X0 z^k``; the steady state ``e_k = E z^k`` solves the
    2 x 2 linear system those updates give, and ``|E|`` is the lag (the continuous loop's is
    ``(1 - m / mu) w^2 R / |k1 / mu - w^2 + i w k2 / mu|``).
    """
    if not np.isclose(script.wall_s_per_step, script.dt_s):
        raise ParameterError("the closed form holds when the target is read in real time (wall_s_per_step = dt_s)")
    g, dt, w = script.gains, script.dt_s, script.target_turn_radps
    mu = 1.0 if script.integration == "unit_mass" else g.m
    radius = script.target_speed_mps / w
    z = np.exp(1j * w * dt)
    x0, v0, a0 = radius, 1j * w * radius, -w**2 * radius
    # v_{k+1} = v_k + dt (m a_k - k1 e_k - k2 v_k) / mu - (x_t'(t_{k+1}) - x_t'(t_k))
    # e_{k+1} = e_k + x_t(t_k) + dt (v_{k+1} + x_t'(t_{k+1})) - x_t(t_{k+1})
    system = np.array([[z - 1 + dt * g.k2 / mu, dt * g.k1 / mu],
                       [-dt * z, z - 1]], dtype=complex)
    rhs = np.array([dt * g.m * a0 / mu - v0 * (z - 1), dt * v0 * z - x0 * (z - 1)], dtype=complex)
    _, lag = np.linalg.solve(system, rhs)
    return float(abs(lag))


def replay_trajectory(t: np.ndarray, positions: np.ndarray, targets: np.ndarray) -> pd.DataFrame:
    """Tidy ``t, agent, x, y, z``: ``uav_1..`` (the model's set-points) and ``target`` (model time)."""
    frames = [pd.DataFrame({"t": t, "agent": f"uav_{i + 1}", "x": positions[:, i, 0], "y": positions[:, i, 1],
                            "z": positions[:, i, 2]}) for i in range(positions.shape[1])]
    frames.append(pd.DataFrame({"t": t, "agent": "target", "x": targets[:, 0], "y": targets[:, 1], "z": 0.0}))
    return pd.concat(frames, ignore_index=True)


# ---- the script's defects, and what the report sets beside each replay (issue 27; mamp.repro.author) ----

#: Every way the script departs from the dissertation, with the switch of :class:`AuthorScript` that keeps it.
SCRIPT_DEFECTS: tuple[ScriptDefect, ...] = (
    ScriptDefect(
        "integration", value="unit_mass",
        script="x' += u dt; x += x' dt: a unit-mass model, while the law's feedforward m x_t'' uses m = 0.05",
        text="Eq. 3.114: m x'' = u (switch value mass: x' += u / m dt, the same Euler step)",
        effect="The feedforward does not cancel the model's inertia, so the centroid keeps a steady lag on the "
               "target's circle (author_five_real_time:centroid_lag_last_period_max_m; claims "
               "uav.author_five_real_time.four_cm_lag and uav.author_five_real_time.lag_closed_form); the "
               "continuous loop's lag has the factor 1 - m / mu, zero with mass (centroid_lag_closed_form)."),
    ScriptDefect(
        "potential_weight", value="sqrt_a",
        script="p = sqrt(a) in (1 - p / r^2)",
        text="Eq. 3.118: (1 - a / r^2)",
        effect="None at the script's a = 1, where sqrt(a) = a: no number of the replays depends on it."),
    ScriptDefect(
        "pair_drop", value="first_far_pair",
        script="an if/elif chain over the pairs 12, 13, 23, 14, 15, 24, 25, 34, 35, 45: only the first pair "
               "farther than sqrt(p) loses its term in both UAVs' gradients, the other far pairs keep theirs",
        text="Eq. 3.118: every pair's term in every gradient",
        effect="The formation's spacing, not its centroid: the pair terms cancel in the centroid, so the lag "
               "metrics do not depend on it. Switched off (with potential_weight) only to show the law is "
               "Eq. 3.116 (claim uav.author_five.law_equals_eq_3_116: author_five_fail_one:law_max_abs_difference)."),
    ScriptDefect(
        "wall_s_per_step", value=0.5,
        script="five set-point publications per loop pass, each followed by rospy.sleep(0.1): 0.5 s of wall time "
               "per pass while the model advances dt = 0.05 s and the ground robot drives on in real time; the "
               "loop stops after t_final = 50 s of wall time",
        text="Eqs. 3.114-3.118 in continuous time: the UAVs and the target share one clock",
        effect="The model covers author_five_fail_one:model_time_s of the target's "
               "author_five_fail_one:wall_time_s and trails it by up to "
               "author_five_fail_one:centroid_lag_last_period_max_m; paced at dt (author_five_real_time, this one "
               "switch) what remains is the steady lag of the unit-mass model (switch integration)."),
    ScriptDefect(
        "update_params", value="skipped",
        script="calls update_params before defining it: a NameError before take-off, as published",
        text="no such step: the law's parameters are constants (Sec. 3.6)",
        effect="As published the script does not run; the replay skips the call (the switch's only value) and "
               "runs the rest as written."),
    ScriptDefect(
        "replay()",
        script="no failure logic: despite its name (fiveCF_failOne) no UAV fails",
        text="Sec. 3.6.3: a UAV fails and the others reconverge (the closed form of Eq. 3.128)",
        effect="The replays say nothing about failures; the failure claims are judged on our runs "
               "(matlab_2, gazebo_2)."),
)

#: Replayed scenario -> the text's method on the same problem and the repair.
REPLAYS: dict[str, ReplayPairing] = {
    # ours: script_gains_circle is the script's law and gains on the text's model m x'' = u (errata "Published
    # script vs Eq. 3.116-3.117"; config: "not the script: author_five_* replays it"), on the script's circle
    # (v = 0.1 m/s, r = 0.25 m), with 3 UAVs from chosen starts where the script has 5. repair: the config's
    # author_five_real_time is this replay with one switch, the loop paced at dt (the target read in real time).
    "author_five_fail_one": ReplayPairing(
        ours="script_gains_circle", repair="author_five_real_time",
        why="script_gains_circle: the script's law and gains on the text's model m x'' = u and the script's circle "
            "(3 UAVs, chosen starts; the script flies 5). author_five_real_time: this replay with the loop paced "
            "at dt (switch wall_s_per_step), so the target is read in real time."),
    # the paced replay keeps the unit-mass model; no registered run switches integration to mass, so no repair
    "author_five_real_time": ReplayPairing(
        ours="script_gains_circle", repair=None, switched=("wall_s_per_step",),
        why="script_gains_circle as for author_five_fail_one. No registered run switches integration to mass "
            "(the defect behind the steady lag), so no repair."),
}

#: Where the table's rows are: the replay's metrics (replay_metrics) and our tracking runs'.
COMPARISON_ROWS: tuple[ComparisonRow, ...] = (
    ComparisonRow("final error", "the formation centroid's distance from the target in the plane at the end [m]",
                  replay="centroid_lag_final_m", ours="centroid_error_xy_final_m"),
    ComparisonRow("closest pair", "smallest distance between two UAVs, at the samples [m]",
                  replay="min_pair_distance_m", ours="min_distance_m"),
    *FEEDBACK_LAW_ROWS,
)
