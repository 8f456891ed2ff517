"""The package's exception hierarchy, built on the standard exceptions."""

import math
import numbers


class MampError(Exception):
    """Base class of every error raised on purpose by mamp."""


class ParameterError(MampError, ValueError):
    """A parameter is outside its domain; the message names the parameter."""


class ConfigError(MampError, ValueError):
    """The configuration does not match the schema or names an unknown entry."""


class ResultsError(MampError, FileNotFoundError):
    """Saved results are missing or incomplete."""


class ClaimError(MampError, ValueError):
    """A claim in paper/claims.yaml is malformed or refers to a missing metric."""


def require_positive(name: str, value: float) -> float:
    """Return ``value`` if it is a finite number > 0, else raise naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a positive number, got {value!r}") from None
    if not number > 0 or not math.isfinite(number):
        raise ParameterError(f"{name} must be a positive finite number, got {value!r}")
    return number


def require_positive_fields(settings: object, labels: dict[str, str]) -> None:
    """Check and convert the fields ``labels`` names of a frozen dataclass to positive floats (errors name the label)."""
    for name, label in labels.items():
        object.__setattr__(settings, name, require_positive(label, getattr(settings, name)))


def require_int_at_least(name: str, value: int, minimum: int) -> int:
    """Return ``value`` if it is an integer >= ``minimum``, else raise naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if int(value) < minimum:
        raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)
