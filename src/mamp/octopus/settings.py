"""Frozen settings of the Sec. 2.2 scenarios, built from ``workflow/config/config.yaml``."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from mamp.consensus.settings import Integrator, from_params
from mamp.octopus.controller import require_redundancy
from mamp.octopus.model import require_alpha, require_alpha_reading
from mamp.octopus.trajectories import REFERENCES
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive

__all__ = ["TrackingSettings", "SweepSettings", "TimingSettings", "from_params", "tracking_from_params",
           "sweep_from_params"]


RMSE_REFERENCES = ("polyline", "curve")
"""The RMSE's reference (errata): the polyline through the m points of P (primary) or the curve of Eq. 2.63-2.67."""


def _integrator(value: Any) -> Integrator:
    return value if isinstance(value, Integrator) else Integrator(**value)


@dataclass(frozen=True)
class TrackingSettings:
    """Switching tracker of Eq. (2.58) along one reference (Figs 2.12-2.15)."""

    trajectory: str                  # Eq. (2.63)-(2.67): line, ellipse, sinusoid, reach, fetch
    n_segments: int                  # Sec. 2.2.3: 20 segments
    base_radius_m: float             # Sec. 2.2.3: 0.25 m
    initial_length_m: float          # Sec. 2.2.3: 5 m
    alpha: float                     # Sec. 2.2.3: "alpha initially 0.095" (Eq. 2.42)
    alpha_reading: str               # "per_segment" (primary: r_b,i / r_a,i of every segment) or "arm_taper" (errata)
    gain: float                      # K [1/s], Sec. 2.2.3: 20
    n_points: int                    # m, Sec. 2.2.3: 21 including start and end
    gamma_m: float                   # gamma [m], Sec. 2.2.3: 0.05
    max_dwell_factor: float          # a switch later than factor x Eq. (2.62)'s T_i is a failure (chosen)
    samples_per_interval: int        # stored samples per switching interval (chosen)
    snapshot_count: int              # configurations drawn in Figs 2.12a-2.15a (chosen)
    rmse_step_m: float               # arc-length sampling step of the tip path for the RMSE (chosen)
    integrator: Integrator
    rmse_reference: str = "polyline"  # the RMSE's reference (errata): "polyline" of the 21 points of P (primary,
                                      # Figs 2.12b-2.15c plot them) or the continuous "curve" of Eq. 2.63-2.67
    redundancy: str = "least_norm"    # "least_norm": Eq. (2.54); "weighted_least_norm": limit-aware alternative
                                      # (controller.limit_weights, errata), not in the dissertation
    weight_exponent: float = 4.0      # p of the weights max(1, (h0 / h)^p) (weighted_least_norm only; errata)

    def __post_init__(self) -> None:
        if self.trajectory not in REFERENCES:
            raise ParameterError(f"trajectory must be one of {sorted(REFERENCES)}, got {self.trajectory!r}")
        require_int_at_least("n_segments N", self.n_segments, 1)
        require_positive("base_radius_m", self.base_radius_m)
        require_positive("initial_length_m", self.initial_length_m)
        require_alpha(self.alpha)
        require_alpha_reading(self.alpha_reading)
        require_positive("gain K", self.gain)
        require_int_at_least("n_points m", self.n_points, 2)
        require_positive("gamma_m", self.gamma_m)
        require_positive("max_dwell_factor", self.max_dwell_factor)
        require_int_at_least("samples_per_interval", self.samples_per_interval, 2)
        require_int_at_least("snapshot_count", self.snapshot_count, 2)
        require_positive("rmse_step_m", self.rmse_step_m)
        if self.rmse_reference not in RMSE_REFERENCES:
            raise ParameterError(f"rmse_reference must be one of {list(RMSE_REFERENCES)}, got {self.rmse_reference!r}")
        require_redundancy(self.redundancy)
        require_positive("weight_exponent", self.weight_exponent)
        object.__setattr__(self, "integrator", _integrator(self.integrator))


@dataclass(frozen=True)
class SweepSettings:
    """Tracking of every reference for several N: below which N is tracking not effective?"""

    tracking: TrackingSettings
    n_segments_list: tuple[int, ...]
    readings: tuple[tuple[str, float], ...]  # (alpha_reading, alpha) pairs; the first is the one of the claims
    trajectories: tuple[str, ...]
    effective_rmse_percent: float    # RMSE above this % of the initial length is not effective (Sec. 2.2.3: 0.3)

    def __post_init__(self) -> None:
        if not self.n_segments_list:
            raise ParameterError("n_segments_list must list at least one N")
        for n in self.n_segments_list:
            require_int_at_least("n_segments_list", n, 1)
        if not self.readings:
            raise ParameterError("readings must list at least one (alpha_reading, alpha) pair")
        for reading, value in self.readings:
            require_alpha_reading(reading)
            require_alpha(value)
        for name in self.trajectories:
            if name not in REFERENCES:
                raise ParameterError(f"trajectories must be among {sorted(REFERENCES)}, got {name!r}")
        require_positive("effective_rmse_percent", self.effective_rmse_percent)


@dataclass(frozen=True)
class TimingSettings:
    """Table 2.1: time per controller step, ours (O(N)) against the dense baseline."""

    n_segments_list: tuple[int, ...]
    repeats: int                     # timing samples per N (median and quartiles)
    calls_per_sample: int
    large_n: int                     # from this N on, use the fewer repeats below
    large_repeats: int
    bend_deg: float                  # random bend of each segment of the timed configuration
    seed: int
    gain: float
    base_radius_m: float
    initial_length_m: float
    alpha: float                     # Sec. 2.2.3 (Eq. 2.42)
    alpha_reading: str               # errata
    redundancy: str = "least_norm"   # as TrackingSettings: Eq. (2.54) or the weighted least norm (errata)
    weight_exponent: float = 4.0     # p of the weights max(1, (h0 / h)^p)

    def __post_init__(self) -> None:
        if not self.n_segments_list:
            raise ParameterError("n_segments_list must list at least one N")
        for n in self.n_segments_list:
            require_int_at_least("n_segments_list", n, 1)
        require_int_at_least("repeats", self.repeats, 3)
        require_int_at_least("large_repeats", self.large_repeats, 3)
        require_int_at_least("calls_per_sample", self.calls_per_sample, 1)
        require_int_at_least("large_n", self.large_n, 1)
        require_positive("gain K", self.gain)
        require_positive("base_radius_m", self.base_radius_m)
        require_positive("initial_length_m", self.initial_length_m)
        require_alpha(self.alpha)
        require_alpha_reading(self.alpha_reading)
        require_redundancy(self.redundancy)
        require_positive("weight_exponent", self.weight_exponent)


def tracking_from_params(params: Mapping[str, Any]) -> TrackingSettings:
    """A tracking scenario's settings (Sec. 2.2.4) from its config entry; unknown or missing keys are a ParameterError."""
    return from_params(TrackingSettings, params)


def sweep_from_params(params: Mapping[str, Any]) -> SweepSettings:
    """A sweep scenario: the tracking fields plus the lists; ``readings`` is a list of
    ``{alpha_reading, alpha}`` mappings, the first of which also sets the base settings."""
    extra = ("n_segments_list", "readings", "trajectories", "effective_rmse_percent")
    base = {k: v for k, v in params.items() if k not in extra}
    readings = []
    for item in params["readings"]:
        if set(item) != {"alpha_reading", "alpha"}:
            raise ParameterError(f"readings entries need exactly alpha_reading and alpha, got {sorted(item)}")
        readings.append((str(item["alpha_reading"]), float(item["alpha"])))
    base["n_segments"] = int(params["n_segments_list"][0])
    if readings:
        base["alpha_reading"], base["alpha"] = readings[0]
    return SweepSettings(from_params(TrackingSettings, base), tuple(params["n_segments_list"]), tuple(readings),
                         tuple(params["trajectories"]), float(params["effective_rmse_percent"]))


def with_segments(settings: TrackingSettings, n: int, trajectory: str, reading: str, alpha: float
                  ) -> TrackingSettings:
    return dataclasses.replace(settings, n_segments=n, trajectory=trajectory, alpha_reading=reading, alpha=alpha)
