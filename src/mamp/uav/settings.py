"""Frozen settings of the Section 3.6 scenarios, built from ``workflow/config/config.yaml``.

Every value is read from config, whose comments name the equation, figure or section it
comes from, or say "chosen" where the dissertation is silent (paper/errata.yaml).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.repro.errors import (ConfigError, ParameterError, require_int_at_least, require_positive,
                               require_positive_fields)
from mamp.repro.params import Integrator

LAWS = ("dissertation", "script")
# How the altitudes are integrated (TrackingSettings.altitude_mode): "level", the exact solution of Eq. (3.119)
# on its invariant plane (one common altitude); "free", every UAV's z by Eq. (3.116) in R^3.
ALTITUDE_MODES = ("level", "free")


def _reject_unknown(cls: type, given: Mapping[str, Any]) -> None:
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(given) - names)
    if unknown:
        raise ConfigError(f"unknown parameter(s) {unknown} for {cls.__name__}; known: {sorted(names)}")
    missing = sorted(names - set(given))
    if missing:
        raise ConfigError(f"missing parameter(s) {missing} for {cls.__name__}")


@dataclass(frozen=True)
class Gains:
    """Parameters of the law of Eq. (3.116)-(3.118) and the model of Eq. (3.114).

    ``k1`` (K1 = k1 I), ``lam`` (Lambda = lam I, Eq. 3.117), ``k2`` (K2 = k2 I, the
    potential's gain), ``a`` (Eq. 3.115) and the mass ``m`` (Eq. 3.114), all > 0.
    """

    m: float
    k1: float
    lam: float
    k2: float
    a: float

    def __post_init__(self) -> None:
        require_positive_fields(self, {"m": "mass m", "k1": "gain k1", "lam": "gain lambda", "k2": "gain k2",
                                       "a": "potential constant a"})

    @classmethod
    def from_script(cls, m: float, k1: float, k2: float, k3: float, a: float) -> Gains:
        """The published script's ``u = m a_t - k1 e - k2 e_dot - k3 grad V`` in the form of Eq. (3.116).

        Matching terms: K1 = k1, K1 Lambda = k2 (so lam = k2 / k1) and K2 = k3.
        """
        require_positive("gain k1", k1)
        require_positive("gain k2", k2)
        require_positive("gain k3", k3)
        return cls(m=m, k1=k1, lam=k2 / k1, k2=k3, a=a)


def gains_from(law: str, values: Mapping[str, Any]) -> Gains:
    if law not in LAWS:
        raise ParameterError(f"law must be one of {LAWS}, got {law!r}")
    if law == "dissertation":
        _reject_unknown(Gains, values)
        return Gains(**values)
    expected = {"m", "k1", "k2", "k3", "a"}
    if set(values) != expected:
        raise ConfigError(f"script gains need exactly {sorted(expected)}, got {sorted(values)}")
    return Gains.from_script(**values)


@dataclass(frozen=True)
class TargetProfile:
    """The ground robot's plan: constant speed, piecewise-constant turn rate (Eq. 3.23 unicycle).

    ``segments`` lists ``(duration_s, omega_deg_s)``; the last turn rate holds to the end of the run.
    The speed is constant so that the target's velocity is continuous (its acceleration
    jumps where omega changes).
    """

    start: tuple[float, float, float]          # x [m], y [m], heading [deg]
    speed_mps: float
    segments: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        start = tuple(float(v) for v in self.start)
        if len(start) != 3:
            raise ParameterError(f"target start must be [x, y, theta_deg], got {list(self.start)}")
        object.__setattr__(self, "start", start)
        require_positive("target speed_mps", self.speed_mps)
        if not self.segments:
            raise ParameterError("target segments must list at least one (duration_s, omega_deg_s)")
        segments = tuple((float(d), float(w)) for d, w in self.segments)
        for duration, _ in segments:
            require_positive("target segment duration_s", duration)
        object.__setattr__(self, "segments", segments)


@dataclass(frozen=True)
class Failure:
    """UAV ``uav`` (1-based) stops being controlled at ``time_s`` and falls to the ground."""

    uav: int
    time_s: float


@dataclass(frozen=True)
class TrackingSettings:
    """One run: take-off, then tracking by Eq. (3.116), with optional UAV failures."""

    law: str                          # "dissertation" (Eq. 3.116-3.117) or "script" (published script)
    gains: Gains
    duration_s: float                 # Sec. 3.6.3: 60 s (MATLAB), 100 s (Gazebo)
    takeoff_s: float                  # length of the take-off phase (chosen)
    altitude_m: float                 # flight altitude above the target (chosen)
    gravity_mps2: float               # free fall of a failed UAV (chosen: 9.81)
    initial_positions_m: tuple[tuple[float, float], ...]  # on the ground (chosen, "arbitrary"); one UAV: Fig. 3.61
    target: TargetProfile
    failures: tuple[Failure, ...]
    sample_dt_s: float                # output sampling step
    reconvergence_tolerance_m: float  # centroid error that counts as reconverged (chosen)
    settle_window_s: float            # window at the end for the convergence metrics
    integrator: Integrator
    # "level" (every registered scenario): the UAVs "take off simultaneously to fly at a constant altitude above the WMR" (Sec. 3.6.3),
    # and z_i = z for all i is invariant under Eq. (3.119) (h_i has no z-component there, Eq. 3.118), so the exact
    # solution from the common start is integrated on that plane: one altitude, one vertical velocity. "free": each
    # UAV's z integrated by Eq. (3.116) in R^3, where the level formation of 4 or more UAVs is a saddle and rounding
    # alone tips it out of the plane (chosen; kept to demonstrate that, not for the claims).
    altitude_mode: str

    def __post_init__(self) -> None:
        if self.altitude_mode not in ALTITUDE_MODES:
            raise ParameterError(f"altitude_mode must be one of {list(ALTITUDE_MODES)}, got {self.altitude_mode!r}")
        for name in ("duration_s", "takeoff_s", "altitude_m", "gravity_mps2", "sample_dt_s",
                     "reconvergence_tolerance_m", "settle_window_s"):
            object.__setattr__(self, name, require_positive(name, getattr(self, name)))
        if self.takeoff_s >= self.duration_s:
            raise ParameterError(f"takeoff_s = {self.takeoff_s} must be shorter than duration_s = {self.duration_s}")
        positions = np.asarray(self.initial_positions_m, dtype=float)
        if positions.ndim != 2 or positions.shape[1] != 2 or positions.shape[0] < 1:
            raise ParameterError(f"initial_positions_m must list at least one [x, y] point, got shape {positions.shape}")
        n = positions.shape[0]
        for i in range(n):
            for j in range(i + 1, n):
                if np.linalg.norm(positions[i] - positions[j]) <= 0.0:
                    raise ParameterError(
                        f"initial_positions_m: UAVs {i + 1} and {j + 1} start at the same position "
                        f"{positions[i].tolist()}; V_ij = r_ij + a / r_ij (Eq. 3.115) is undefined at r_ij = 0")
        object.__setattr__(self, "initial_positions_m", tuple(tuple(p) for p in positions.tolist()))
        gains = self.gains if isinstance(self.gains, Gains) else gains_from(self.law, self.gains)
        object.__setattr__(self, "gains", gains)
        target = self.target if isinstance(self.target, TargetProfile) else TargetProfile(**self.target)
        object.__setattr__(self, "target", target)
        object.__setattr__(self, "integrator", self.integrator if isinstance(self.integrator, Integrator)
                           else Integrator(**self.integrator))
        failures = tuple(f if isinstance(f, Failure) else Failure(**f) for f in self.failures)
        for f in failures:
            require_int_at_least("failure uav", f.uav, 1)
            if f.uav > n:
                raise ParameterError(f"failure uav = {f.uav} but there are only {n} UAVs")
            if not 0.0 < f.time_s < self.duration_s:
                raise ParameterError(
                    f"failure time_s = {f.time_s} of UAV {f.uav} is outside the run (0, {self.duration_s}) s")
            if f.time_s <= self.takeoff_s:
                raise ParameterError(
                    f"failure time_s = {f.time_s} of UAV {f.uav} falls in the take-off phase (<= takeoff_s = "
                    f"{self.takeoff_s} s); failures are modelled during tracking only")
        uavs = [f.uav for f in failures]
        if len(set(uavs)) != len(uavs):
            raise ParameterError(f"failure uav listed twice: {uavs}")
        if len(failures) > n - 1:
            raise ParameterError(f"{len(failures)} failures leave no UAV of {n} flying")
        object.__setattr__(self, "failures", tuple(sorted(failures, key=lambda f: f.time_s)))

    @property
    def n_uavs(self) -> int:
        return len(self.initial_positions_m)


def tracking_from_params(params: Mapping[str, Any]) -> TrackingSettings:
    given = {k: v for k, v in params.items() if k != "kind"}
    _reject_unknown(TrackingSettings, given)
    return TrackingSettings(**given)


@dataclass(frozen=True)
class SweepSettings:
    """Beyond the dissertation: 1 to N-2 UAVs failing at seeded random times."""

    base: TrackingSettings            # gains, target, sampling (its failures are ignored)
    n_uavs: tuple[int, ...]           # formation sizes N
    seeds: tuple[int, ...]            # one run per seed and failure count
    failure_window_s: tuple[float, float]  # failure times drawn uniformly in here
    min_failure_gap_s: float          # failures at least this far apart
    start_box_m: float                # initial ground positions uniform in [-box, box]^2
    min_start_distance_m: float       # initial ground positions at least this far apart

    def __post_init__(self) -> None:
        if not self.n_uavs or any(require_int_at_least("n_uavs", n, 3) < 3 for n in self.n_uavs):
            raise ParameterError("n_uavs must list formation sizes >= 3")
        if not self.seeds:
            raise ParameterError("seeds must list at least one seed")
        low, high = (float(v) for v in self.failure_window_s)
        if not self.base.takeoff_s < low < high < self.base.duration_s:
            raise ParameterError(
                f"failure_window_s = {[low, high]} must lie inside the tracking phase "
                f"({self.base.takeoff_s}, {self.base.duration_s}) s")
        object.__setattr__(self, "failure_window_s", (low, high))
        require_positive("min_failure_gap_s", self.min_failure_gap_s)
        require_positive("start_box_m", self.start_box_m)
        require_positive("min_start_distance_m", self.min_start_distance_m)
        if (max(self.n_uavs) - 3) * self.min_failure_gap_s >= high - low:
            raise ParameterError("failure_window_s is too short for N-2 failures min_failure_gap_s apart")


def sweep_from_params(params: Mapping[str, Any]) -> SweepSettings:
    given = {k: v for k, v in params.items() if k != "kind"}
    sweep_keys = {"n_uavs", "seeds", "failure_window_s", "min_failure_gap_s", "start_box_m", "min_start_distance_m"}
    missing = sorted(sweep_keys - set(given))
    if missing:
        raise ConfigError(f"missing parameter(s) {missing} for the failure sweep")
    base = {k: v for k, v in given.items() if k not in sweep_keys}
    base["failures"] = []
    return SweepSettings(base=tracking_from_params(base), **{k: given[k] for k in sweep_keys})
