"""Frozen settings of the Sec. 3.1 scenarios (values and sources in workflow/config/config.yaml)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.repro.errors import ConfigError, ParameterError, require_positive
from mamp.repro.params import from_params

REFERENCES = ("circle", "bowtie")
INITIAL_STATES = ("origin", "reference")   # at rest at the origin, or on the reference with its twist
FEEDFORWARDS = ("printed", "mass")          # u_ff = x_r'' as printed in Eq. 3.9/3.14, or M x_r''
ERROR_SIGNALS = ("true", "measured")        # plotted errors from the true or the noisy state
WINDOWS = ("settled", "second_cycle", "last_cycle", "on_trajectory")
# settled: the first whole cycle after the per-cycle maxima stop decreasing by more than
# settle_fraction (mamp.omni.windows); second_cycle: [T, 2T]; last_cycle: the last T of the run;
# on_trajectory: the first whole cycle after the noise-free approach exp(A_cl t) E(0) has its pose part
# at or below the pose noise bound of Eq. 3.19 for good (mamp.omni.windows, issue 26)


def positive_definite(name: str, matrix: np.ndarray) -> np.ndarray:
    """``matrix`` if symmetric positive definite, else a ParameterError naming it."""
    matrix = np.asarray(matrix, dtype=float)
    if matrix.ndim != 2 or matrix.shape[0] != matrix.shape[1]:
        raise ParameterError(f"{name} must be a square matrix, got shape {matrix.shape}")
    if not np.allclose(matrix, matrix.T) or np.linalg.eigvalsh(matrix).min() <= 0:
        raise ParameterError(f"{name} must be symmetric positive definite, got {matrix.tolist()}")
    return matrix


def _choice(name: str, value: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise ParameterError(f"{name} must be one of {list(allowed)}, got {value!r}")
    return value


def _fraction(name: str, value: float) -> float:
    if not 0 < value < 1:
        raise ParameterError(f"{name} must lie strictly between 0 and 1, got {value}")
    return value


@dataclass(frozen=True)
class Robot:
    mass_kg: float              # m: not given (chosen, see errata)
    wheel_distance_m: float     # d: not given (chosen)
    wheel_radius_m: float       # r: not given (chosen)

    def __post_init__(self) -> None:
        require_positive("mass", self.mass_kg)
        require_positive("wheel_distance", self.wheel_distance_m)
        require_positive("wheel_radius", self.wheel_radius_m)


@dataclass(frozen=True)
class Gains:
    classical_pose_gain: float      # Lambda (Sec. 3.1.3: 0.5 I)
    classical_twist_gain: float     # K (Sec. 3.1.3: 0.25 I)
    hinf_eq_3_20: tuple[tuple[float, ...], ...]  # K_Hinf of Eq. 3.20 (3 x 6)

    def __post_init__(self) -> None:
        positive_definite("classical pose gain Lambda", self.classical_pose_gain * np.eye(3))
        positive_definite("classical twist gain K", self.classical_twist_gain * np.eye(3))
        if np.asarray(self.hinf_eq_3_20, dtype=float).shape != (3, 6):
            raise ParameterError("hinf_eq_3_20 must be a 3 x 6 matrix (Eq. 3.20)")

    def classical(self) -> np.ndarray:
        """``[Lambda, K]`` so that ``u = -[Lambda, K][e; e'] + x_r''`` is Eq. (3.9)-(3.10)."""
        return np.hstack([self.classical_pose_gain * np.eye(3), self.classical_twist_gain * np.eye(3)])

    def eq_3_20(self) -> np.ndarray:
        return np.asarray(self.hinf_eq_3_20, dtype=float)


@dataclass(frozen=True)
class Design:
    """How our own H-infinity gain is computed (Sec. 3.1.2 and the issue's known problem 1)."""

    backoff_factor: float   # gamma = factor x gamma* of the literal problem
    error_weight: float     # W_e of the weighted formulation
    control_weight: float   # W_u of the weighted formulation
    margin: float           # strictness margin of the LMIs
    p_floor: float          # P >= p_floor I in the min-gamma problems
    author_p_floor: float   # the author's script's Y >= eta I (Hinf_holonomic_robot_trajTrack.m: eta = 0.1)

    def __post_init__(self) -> None:
        if not self.backoff_factor > 1:
            raise ParameterError(f"backoff_factor must exceed 1, got {self.backoff_factor}")
        for name in ("error_weight", "control_weight", "margin", "p_floor", "author_p_floor"):
            require_positive(name, getattr(self, name))


@dataclass(frozen=True)
class Reading:
    """One reading of what the dissertation leaves open (known problems 2 and 3)."""

    mass_kg: float
    feedforward: str
    initial_state: str

    def __post_init__(self) -> None:
        require_positive("mass", self.mass_kg)
        _choice("feedforward", self.feedforward, FEEDFORWARDS)
        _choice("initial_state", self.initial_state, INITIAL_STATES)


@dataclass(frozen=True)
class TrackingSettings:
    """Figs 3.3-3.6: both controllers on one reference, in the primary reading."""

    reference: str
    robot: Robot
    gains: Gains
    design: Design
    reading: Reading
    error_signal: str
    window: str
    settle_fraction: float  # the end-of-transient criterion of the settled window (chosen, errata)
    duration_s: float       # Sec. 3.1.3: 50 s
    dt_s: float

    def __post_init__(self) -> None:
        _choice("reference", self.reference, REFERENCES)
        _choice("error_signal", self.error_signal, ERROR_SIGNALS)
        _choice("window", self.window, WINDOWS)
        _fraction("settle_fraction", self.settle_fraction)
        require_positive("duration_s", self.duration_s)
        require_positive("dt_s", self.dt_s)
        if self.duration_s < 4 * np.pi:
            raise ParameterError("duration_s must cover two cycles (4 pi s) for the error windows")


@dataclass(frozen=True)
class LMISettings:
    robot: Robot
    gains: Gains
    design: Design


@dataclass(frozen=True)
class ReadingsSettings:
    """The grid of readings run to explain (or fail to explain) the paper's maxima."""

    robot: Robot
    gains: Gains
    design: Design
    masses_kg: tuple[float, ...]
    feedforwards: tuple[str, ...]
    initial_states: tuple[str, ...]
    error_signals: tuple[str, ...]
    windows: tuple[str, ...]
    primary: Mapping[str, Any]
    paper_maxima: Mapping[str, float]   # Sec. 3.1.3, e.g. circle_classical_pose: 0.62
    settle_fraction: float
    duration_s: float
    dt_s: float

    def __post_init__(self) -> None:
        _fraction("settle_fraction", self.settle_fraction)
        for value in self.masses_kg:
            require_positive("mass", value)
        for value in self.feedforwards:
            _choice("feedforward", value, FEEDFORWARDS)
        for value in self.initial_states:
            _choice("initial_state", value, INITIAL_STATES)
        for value in self.error_signals:
            _choice("error_signal", value, ERROR_SIGNALS)
        for value in self.windows:
            _choice("window", value, WINDOWS)
        require_positive("duration_s", self.duration_s)
        require_positive("dt_s", self.dt_s)


@dataclass(frozen=True)
class WheelSettings:
    """The experimental pipeline in simulation: wheel torques (Eq. 3.22) and odometry (Eq. 3.21)."""

    tracking: TrackingSettings
    rtol: float
    atol: float


def _nested(params: Mapping[str, Any]) -> dict[str, Any]:
    out = dict(params)
    out["robot"] = Robot(**params["robot"])
    out["gains"] = Gains(
        params["gains"]["classical_pose_gain"], params["gains"]["classical_twist_gain"],
        tuple(tuple(row) for row in params["gains"]["hinf_eq_3_20"]),
    )
    out["design"] = Design(**params["design"])
    return out


def tracking_from_params(params: Mapping[str, Any]) -> TrackingSettings:
    out = _nested(params)
    out["reading"] = Reading(**params["reading"])
    return from_params(TrackingSettings, out)


def lmi_from_params(params: Mapping[str, Any]) -> LMISettings:
    return from_params(LMISettings, _nested(params))


def readings_from_params(params: Mapping[str, Any]) -> ReadingsSettings:
    out = _nested(params)
    for key in ("masses_kg", "feedforwards", "initial_states", "error_signals", "windows"):
        out[key] = tuple(out[key])
    return from_params(ReadingsSettings, out)


def wheel_from_params(params: Mapping[str, Any]) -> WheelSettings:
    params = dict(params)
    try:
        rtol, atol = params.pop("rtol"), params.pop("atol")
    except KeyError as missing:
        raise ConfigError(f"missing parameter {missing} for WheelSettings") from None
    return WheelSettings(tracking_from_params(params), rtol, atol)
