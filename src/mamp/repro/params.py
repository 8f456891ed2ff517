"""Building frozen settings dataclasses from plain parameter mappings."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from collections.abc import Mapping
from typing import Any, TypeVar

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
