"""Building frozen settings dataclasses from plain parameter mappings."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from collections.abc import Mapping
from typing import Any, TypeVar

import numpy as np

from mamp.repro.errors import ConfigError, ParameterError, require_positive

T = TypeVar("T")


def from_params(cls: type[T], params: Mapping[str, Any]) -> T:
    """Build a settings dataclass from a parameter mapping, rejecting unknown and missing keys.

    The key ``kind`` (the scenario's simulation kind) is ignored.
    """
    names = {f.name for f in dataclasses.fields(cls)}
    given = {k: v for k, v in params.items() if k != "kind"}
    unknown = sorted(set(given) - names)
    if unknown:
        raise ConfigError(f"unknown parameter(s) {unknown} for {cls.__name__}; known: {sorted(names)}")
    missing = sorted(names - set(given))
    if missing:
        raise ConfigError(f"missing parameter(s) {missing} for {cls.__name__}")
    return cls(**given)


@dataclass(frozen=True)
class Integrator:
    """Tolerances of an adaptive ODE solver (``scipy.integrate.solve_ivp``)."""

    rtol: float
    atol: float

    def __post_init__(self) -> None:
        require_positive("integrator.rtol", self.rtol)
        require_positive("integrator.atol", self.atol)


def weight_diagonal(name: str, value: Any, size: int, strict: bool) -> tuple[float, ...]:
    """The ``size`` diagonal entries of a weight matrix, non-negative (``strict``: positive), else a ParameterError."""
    values = tuple(float(v) for v in value)
    if len(values) != size:
        raise ParameterError(f"{name} needs {size} entries, got {len(values)}")
    if any(v < 0 for v in values) or (strict and any(v <= 0 for v in values)):
        raise ParameterError(f"{name} must be {'positive' if strict else 'non-negative'}, got {list(values)}")
    return values


def start_and_goal_poses(starts: Any, goals: Any) -> tuple[tuple, tuple]:
    """The robots' start and goal poses as tuples of finite [x, y, theta], one of each per robot."""
    checked = []
    for name, value in (("starts", starts), ("goals", goals)):
        array = np.asarray(value, dtype=float)
        if array.ndim != 2 or array.shape[1] != 3 or len(array) < 1 or not np.all(np.isfinite(array)):
            raise ParameterError(f"{name} must be a list of finite [x, y, theta] poses, got shape {array.shape}")
        checked.append(tuple(tuple(float(v) for v in row) for row in array))
    if len(checked[0]) != len(checked[1]):
        raise ParameterError(f"starts and goals need one pose per robot, got {len(checked[0])} and {len(checked[1])}")
    return checked[0], checked[1]


def moving_obstacles(value: Any) -> tuple[tuple[float, ...], ...]:
    """Obstacle rows [x, y, r, vx, vy] as tuples, finite and with r > 0 (an empty list: none)."""
    rows = np.asarray(value, dtype=float).reshape(-1, 5) if len(value) else np.zeros((0, 5))
    if not np.all(np.isfinite(rows)) or np.any(rows[:, 2] <= 0):
        raise ParameterError("obstacles must be finite [x, y, r, vx, vy] rows with r > 0")
    return tuple(tuple(float(v) for v in row) for row in rows)
