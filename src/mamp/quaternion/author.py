"""The author's published MATLAB obstacle-avoidance script, replayed (issue 27, Sec. 3.2).

``MatlabCodes/ObstacleAvoidance/ObstacleAvoidance_multiplestartpoints.m`` of the author's repository
drives a unicycle from four starts in its own arena with a navigation function of Rimon-Koditschek type
(Koditschek, 1987), ``phi = ||x||^2 / (||x||^(2k) + beta)^(1/k)`` with ``beta`` the product of the arena's
and the obstacles' implicit functions, and the law

    v = kr ||grad phi||,    w = kq sin(theta - alpha),    alpha = angle of grad phi (the script's myAtan2),

integrated by explicit Euler, pose first (with the previous v, w), then the law. This is not Eq. (3.44):
there ``w = k_w (mu / rho) sin(theta - alpha)`` with ``alpha`` the polar angle of the position (the
proof, Eqs. 3.45-3.52), and ``k_w = 2 k_v < 0`` (Theorem 3.2.7); the script's ``w`` has no ``mu / rho``,
its ``alpha`` is the gradient's direction and its gains are positive with ``kq / kr = 2.5``. The replay keeps
the script's numbers, field and order of operations; the script's plotting is left out.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from mamp.repro.author import FEEDBACK_LAW_ROWS, ComparisonRow, ReplayPairing, ScriptDefect
from mamp.repro.errors import ConfigError, ParameterError, require_positive
from mamp.repro.results import SimulationResult


@dataclass(frozen=True)
class AuthorAvoidance:
    """The script's arena, obstacles, gains and starts (every value is the script's)."""

    arena_centre_m: tuple[float, float]
    arena_radius_m: float
    circles: tuple[tuple[float, float, float], ...]        # (x, y, r): origin1, origin2 (origin2 is not drawn)
    ellipses: tuple[tuple[float, float, float, float], ...]  # (x, y, a, b): origin_ellipsoid, r_small, r_big
    k: int                                                 # the navigation function's exponent
    kr: float
    kq: float
    dt_s: float
    duration_s: float
    starts: tuple[tuple[float, float, float], ...]          # x [m], y [m], heading [rad]
    contact_m: float                                       # clearance at or below which a run collides
    rho_tolerance_m: float                                 # final distance at or below which a run converged

    def __post_init__(self) -> None:
        for name in ("arena_radius_m", "kr", "kq", "dt_s", "duration_s", "contact_m", "rho_tolerance_m"):
            require_positive(name, getattr(self, name))
        if isinstance(self.k, bool) or not isinstance(self.k, int) or self.k < 1:
            raise ParameterError(f"k must be a positive integer, got {self.k!r}")
        if not self.starts:
            raise ParameterError("starts must list at least one [x, y, heading_rad]")


def author_avoidance_from_params(params: Mapping[str, Any]) -> AuthorAvoidance:
    given = {k: v for k, v in params.items() if k != "kind"}
    names = {f.name for f in dataclasses.fields(AuthorAvoidance)}
    if unknown := sorted(set(given) - names):
        raise ConfigError(f"unknown parameter(s) {unknown} for AuthorAvoidance; known: {sorted(names)}")
    if missing := sorted(names - set(given)):
        raise ConfigError(f"missing parameter(s) {missing} for AuthorAvoidance")
    values = dict(given)
    for key in ("circles", "ellipses", "starts"):
        values[key] = tuple(tuple(float(c) for c in row) for row in values[key])
    values["arena_centre_m"] = tuple(float(c) for c in values["arena_centre_m"])
    return AuthorAvoidance(**values)


def script_angle(x: float, y: float) -> float:
    """The script's ``myAtan2(x, y)``: the angle of (x, y) in [-pi/2, 3 pi/2); NaN where the script leaves it
    unassigned (x = y = 0, and x > 0 with y < 0 is atan(y / x), negative)."""
    if x > 0:
        return math.atan(y / x)
    if x < 0:
        return math.atan(y / x) + math.pi
    if y > 0:
        return math.pi / 2
    if y < 0:
        return 3 * math.pi / 2
    return math.nan


def obstacle_function(p: np.ndarray, arena: AuthorAvoidance) -> tuple[float, np.ndarray]:
    """``beta`` and its gradient: the arena's ``r^2 - ||x - c||^2`` times each circle's ``||x - c||^2 - r^2`` and
    each ellipse's ``((x - cx)/a)^2 + ((y - cy)/b)^2 - 1``, as the script multiplies them (Koditschek, 1987).

    The script's ellipse gradient is ``2 ((x - cx)/a, (y - cy)/b)``, without the second 1/a, 1/b of the exact
    derivative: kept as the script has it.
    """
    factors, gradients = [], []
    c = np.asarray(arena.arena_centre_m)
    factors.append(arena.arena_radius_m**2 - float((p - c) @ (p - c)))
    gradients.append(-2 * (p - c))
    for cx, cy, r in arena.circles:
        d = p - np.array([cx, cy])
        factors.append(float(d @ d) - r**2)
        gradients.append(2 * d)
    for cx, cy, a, b in arena.ellipses:
        u = np.array([(p[0] - cx) / a, (p[1] - cy) / b])
        factors.append(float(u @ u) - 1)
        gradients.append(2 * u)
    beta = float(np.prod(factors))
    grad = np.zeros(2)
    for i, g in enumerate(gradients):
        grad += g * float(np.prod([f for j, f in enumerate(factors) if j != i]))
    return beta, grad


def navigation_gradient(p: np.ndarray, arena: AuthorAvoidance) -> np.ndarray:
    """``grad phi`` of ``phi = ||x||^2 / (||x||^(2k) + beta)^(1/k)`` as the script writes it (num1 - num2) / den."""
    k = arena.k
    beta, beta_grad = obstacle_function(p, arena)
    r2 = float(p @ p)
    base = r2**k + beta
    num1 = 2 * p * base ** (1 / k)
    num2 = (1 / k) * base ** (-1 + 1 / k) * (k * r2 ** (k - 1) * 2 * p + beta_grad) * r2
    return (num1 - num2) / base ** (2 / k)


def clearance(p: np.ndarray, arena: AuthorAvoidance) -> float:
    """The smallest gap to the arena's wall, a circle, or an ellipse (the ellipse's gap measured along the ray from
    its centre, ``rho_p - rho_boundary``, negative inside)."""
    c = np.asarray(arena.arena_centre_m)
    gaps = [arena.arena_radius_m - float(np.linalg.norm(p - c))]
    gaps += [float(np.hypot(p[0] - cx, p[1] - cy)) - r for cx, cy, r in arena.circles]
    for cx, cy, a, b in arena.ellipses:
        dx, dy = p[0] - cx, p[1] - cy
        rho = math.hypot(dx, dy)
        if rho == 0:
            gaps.append(-min(a, b))
            continue
        boundary = 1 / math.sqrt((dx / rho / a) ** 2 + (dy / rho / b) ** 2)
        gaps.append(rho - boundary)
    return min(gaps)


def replay_start(arena: AuthorAvoidance, start: Sequence[float]) -> np.ndarray:
    """One start of the script's loop: ``(steps + 1, 5)`` rows of t, x, y, theta, clearance."""
    x, y, th = (float(c) for c in start)
    v = w = 0.0
    t, rows = 0.0, []
    rows.append((t, x, y, th, clearance(np.array([x, y]), arena)))
    while t < arena.duration_s:
        x, y, th = x + v * math.cos(th) * arena.dt_s, y + v * math.sin(th) * arena.dt_s, th + w * arena.dt_s
        p = np.array([x, y])
        grad = navigation_gradient(p, arena)
        v = arena.kr * float(np.linalg.norm(grad))
        w = arena.kq * math.sin(th - script_angle(grad[0], grad[1]))
        t += arena.dt_s
        rows.append((t, x, y, th, clearance(p, arena)))
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(w)):
            break
    return np.array(rows)


def replay_avoidance(arena: AuthorAvoidance) -> SimulationResult:
    """Every start of the script; a run collides when its clearance reaches ``contact_m`` and converges when it
    ends within ``rho_tolerance_m`` of the origin."""
    runs = [replay_start(arena, start) for start in arena.starts]
    table = pd.DataFrame({
        "start": range(1, len(runs) + 1),
        "min_clearance_m": [float(r[:, 4].min()) for r in runs],
        "final_distance_m": [float(np.hypot(r[-1, 1], r[-1, 2])) for r in runs],
    })
    table["collided"] = table["min_clearance_m"] <= arena.contact_m
    table["converged"] = (table["final_distance_m"] <= arena.rho_tolerance_m) & ~table["collided"]
    metrics = {"collisions": int(table["collided"].sum()), "converged_fraction": float(table["converged"].mean()),
               "min_clearance_m": float(table["min_clearance_m"].min()),
               "final_distance_max_m": float(table["final_distance_m"].max()), "starts": len(runs)}
    frames = [pd.DataFrame({"t": r[:, 0], "agent": f"start_{i + 1}", "x": r[:, 1], "y": r[:, 2], "theta": r[:, 3]})
              for i, r in enumerate(runs)]
    arrays = {f"run_{i + 1}": r for i, r in enumerate(runs)}
    return SimulationResult(arrays, metrics, pd.concat(frames, ignore_index=True))


# ---- the script's defects, and what the report sets beside the replay (issue 27; mamp.repro.author) ----

#: Every way the script departs from the dissertation. The replay has no switch for them: its law and field are the
#: script's, so each names the function that keeps it, or the field that holds the script's number.
SCRIPT_DEFECTS: tuple[ScriptDefect, ...] = (
    ScriptDefect(
        "replay_start()",
        script="v = kr ||grad phi||, w = kq sin(theta - alpha) with alpha the angle of grad phi (myAtan2), "
               "no mu / rho",
        text="Eq. 3.44: w = k_w (mu / rho) sin(theta - alpha) with alpha the polar angle of the position "
             "(the proof, Eqs. 3.45-3.52)",
        effect="The script's law avoids every obstacle and converges from its four starts in its own arena "
               "(claims quaternion.fig_3_15_nav_no_collision@author_script and "
               "quaternion.fig_3_15_nav_converge@author_script: author_nav:collisions, "
               "author_nav:converged_fraction); Eq. 3.44 as printed keeps the obstacle-free circle whatever the "
               "field and collides from some of our starts (claim quaternion.fig_3_15_nav_no_collision: "
               "fig_3_15_nav:collisions). Fig. 3.15a's behaviour is the script's law's."),
    ScriptDefect(
        "kq", value=5.0,
        script="kr = 2 and kq = 5: both positive, kq / kr = 2.5",
        text="Theorem 3.2.7: k_w = 2 k_v < 0",
        effect="With v = kr ||grad phi|| >= 0 and kq > 0 the heading settles where theta - alpha = pi, the stable "
               "equilibrium of theta' = kq sin(theta - alpha): the robot drives forward down the gradient. Part of "
               "the script's law; not run apart from it."),
    ScriptDefect(
        "obstacle_function()",
        script="the ellipse factor's gradient 2 ((x - cx) / a, (y - cy) / b)",
        text="the navigation function's gradient (Sec. 3.2, Koditschek 1987), whose ellipse factor has the "
             "derivative 2 ((x - cx) / a^2, (y - cy) / b^2)",
        effect="Near the ellipse the field the law follows is not the gradient of the script's phi; kept as the "
               "script has it, not measured apart."),
)

#: Replayed scenario -> the text's method on the same problem and the repair.
REPLAYS: dict[str, ReplayPairing] = {
    # ours: fig_3_15_nav is Eq. 3.44 with a navigation function (Theorem 3.2.7, Fig. 3.15a): the claims
    # quaternion.fig_3_15_nav_{no_collision,converge} have this replay as their reading row @author_script. Its
    # layout and 7 starts are ours, the script's arena and 4 starts its own, so the problem is the same task, not
    # the same numbers. No repair: the literal rows fail by a closed form (cause dissertation).
    "author_nav": ReplayPairing(
        ours="fig_3_15_nav", repair=None,
        why="fig_3_15_nav: Eq. 3.44 with the navigation function (Fig. 3.15a), the claims this replay is the reading "
            "row @author_script of; our layout and 7 starts, where the script has its own arena and 4 starts. "
            "No repair: Eq. 3.44's failure is the dissertation's (closed form)."),
}

#: Where the table's rows are: replay_avoidance's metrics and our navigation runs'.
COMPARISON_ROWS: tuple[ComparisonRow, ...] = (
    ComparisonRow("final error", "largest final distance of a run from the origin [m]",
                  replay="final_distance_max_m", ours="final_distance_max_m"),
    ComparisonRow("closest approach", "smallest clearance to an obstacle or the boundary [m] (one robot: no pair)",
                  replay="min_clearance_m", ours="min_clearance_m"),
    ComparisonRow("collisions", "runs whose clearance reached the contact threshold",
                  replay="collisions", ours="collisions"),
    ComparisonRow("converged", "fraction of the starts that reach the origin",
                  replay="converged_fraction", ours="converged_fraction"),
    *FEEDBACK_LAW_ROWS,
)
