"""Frozen settings of the Section 2.1 scenarios, built from ``workflow/config/config.yaml``.

Each field carries its unit in its name or comment and is read from config, where the
comment names the equation, figure or section it comes from, or says that it is a
documented choice where the dissertation is silent.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.repro.errors import ConfigError, ParameterError, require_int_at_least, require_positive
from mamp.repro.params import Integrator, from_params


def _integrator(value: Any) -> Integrator:
    return value if isinstance(value, Integrator) else Integrator(**value)


def check_reachable(name: str, target: np.ndarray, n_segments: int, limits: tuple[float, float]) -> None:
    """Reject a target the straight final configuration of Eq. (2.33) cannot reach.

    At the limit every link is ``p_d / N``, so the target is reachable when
    ``N l_min <= ||p_d|| <= N l_max`` for the prismatic limits ``[l_min, l_max]``.
    """
    distance = float(np.linalg.norm(target))
    low, high = n_segments * limits[0], n_segments * limits[1]
    if not low <= distance <= high:
        raise ParameterError(
            f"{name} {np.round(target, 6).tolist()} m is unreachable: its distance {distance:.4g} m from the base "
            f"must lie in [N l_min, N l_max] = [{low:.4g}, {high:.4g}] m (Eq. 2.33 with the link limits)"
        )


def _limits(value: Any) -> tuple[float, float]:
    low, high = (float(v) for v in value)
    require_positive("link_length_limits_m[0]", low)
    if not high > low:
        raise ParameterError(f"link_length_limits_m must be increasing, got {[low, high]}")
    return low, high


def _window(name: str, value: Any) -> tuple[float, float]:
    low, high = (float(v) for v in value)
    if not 0 < low < high <= 1:
        raise ParameterError(f"{name} must satisfy 0 < low < high <= 1, got {[low, high]}")
    return low, high


@dataclass(frozen=True)
class RegulationSettings:
    """Position regulation of Figs 2.4-2.8 (Eq. 2.3)."""

    n_segments: int                  # Sec. 2.1.4: 5
    gain: float                      # K [1/s], Sec. 2.1.4: 0.0382 or 0.764
    gamma_m: float                   # gamma [m], Sec. 2.1.4: 0.01 cm
    duration_s: float                # simulated time [s] (chosen)
    initial_lengths_m: tuple[float, ...]       # initial link lengths (chosen)
    initial_directions_deg: tuple[float, ...]  # initial absolute link directions (chosen)
    target_m: tuple[float, float]    # Gp_d (chosen)
    link_length_limits_m: tuple[float, float]  # prismatic limits (chosen)
    samples: int                     # output samples (uniform in time)
    snapshot_times_s: tuple[float, ...]  # grey configurations of Figs 2.7-2.8
    overshoot_tolerance: float       # passage beyond the final length / final length that counts as overshoot
    excursion_threshold: float       # former reading (excursion outside [initial, final]), reported only
    large_overshoot_threshold: float  # an overshoot beyond this fraction of the final length is "large" (Sec. 2.1.4)
    rate_fit_window: tuple[float, float]  # fit the disagreement's log-slope where signal / initial is in here
    integrator: Integrator

    def __post_init__(self) -> None:
        n = require_int_at_least("n_segments", self.n_segments, 1)
        require_positive("gain K", self.gain)
        require_positive("gamma_m", self.gamma_m)
        require_positive("duration_s", self.duration_s)
        require_int_at_least("samples", self.samples, 2)
        require_positive("overshoot_tolerance", self.overshoot_tolerance)
        require_positive("excursion_threshold", self.excursion_threshold)
        require_positive("large_overshoot_threshold", self.large_overshoot_threshold)
        object.__setattr__(self, "rate_fit_window", _window("rate_fit_window", self.rate_fit_window))
        if len(self.initial_lengths_m) != n or len(self.initial_directions_deg) != n:
            raise ParameterError(
                f"initial_lengths_m and initial_directions_deg need n_segments = {n} entries, got "
                f"{len(self.initial_lengths_m)} and {len(self.initial_directions_deg)}"
            )
        if any(length <= 0 for length in self.initial_lengths_m):
            raise ParameterError(f"initial_lengths_m must be positive, got {list(self.initial_lengths_m)}")
        object.__setattr__(self, "link_length_limits_m", _limits(self.link_length_limits_m))
        object.__setattr__(self, "integrator", _integrator(self.integrator))
        check_reachable("target_m", np.asarray(self.target_m, dtype=float), n, self.link_length_limits_m)


@dataclass(frozen=True)
class LetterSettings:
    """Geometry of the "ASU" letters (not given in the dissertation: a documented design)."""

    origin_m: tuple[float, float]
    height_m: float
    width_a_m: float
    width_u_m: float
    gap_m: float
    crossbar_fraction: float


@dataclass(frozen=True)
class TrackingSettings:
    """Trajectory tracking of Fig. 2.9 (Eq. 2.8)."""

    n_segments: int                  # Sec. 2.1.4: 15
    gain: float                      # K [1/s], Fig. 2.9: 0.25
    gamma_m: float                   # Sec. 2.1.4: 0.01 cm
    total_length_m: float            # Sec. 2.1.4: initial length 15 cm
    initial_bend_deg: float          # total bend of the initial constant-curvature arc (chosen)
    spacing_m: float                 # spacing of the points of P (chosen)
    letters: LetterSettings
    link_length_limits_m: tuple[float, float]
    samples_per_interval: int
    rmse_time_step_s: float          # sampling step of the time-uniform RMSE variant
    snapshot_count: int
    max_dwell_factor: float          # a switch must happen before factor x Eq. (2.37)'s T_l
    integrator: Integrator

    def __post_init__(self) -> None:
        require_int_at_least("n_segments", self.n_segments, 1)
        require_positive("gain K", self.gain)
        require_positive("gamma_m", self.gamma_m)
        require_positive("total_length_m", self.total_length_m)
        require_positive("spacing_m", self.spacing_m)
        require_positive("max_dwell_factor", self.max_dwell_factor)
        require_positive("rmse_time_step_s", self.rmse_time_step_s)
        require_int_at_least("samples_per_interval", self.samples_per_interval, 4)
        require_int_at_least("snapshot_count", self.snapshot_count, 2)
        if self.spacing_m <= self.gamma_m:
            raise ParameterError(
                f"spacing_m = {self.spacing_m} must exceed gamma_m = {self.gamma_m}: Eq. (2.37) needs gamma <= ||E_tl||"
            )
        letters = self.letters if isinstance(self.letters, LetterSettings) else LetterSettings(**self.letters)
        object.__setattr__(self, "letters", letters)
        object.__setattr__(self, "link_length_limits_m", _limits(self.link_length_limits_m))
        object.__setattr__(self, "integrator", _integrator(self.integrator))


@dataclass(frozen=True)
class SpacingStudySettings:
    """Fig. 2.9's tracking repeated for several point spacings (RMSE versus spacing)."""

    tracking: TrackingSettings
    spacings_m: tuple[float, ...]

    def __post_init__(self) -> None:
        if not self.spacings_m:
            raise ParameterError("spacings_m must list at least one spacing")
        for value in self.spacings_m:
            require_positive("spacings_m", value)


@dataclass(frozen=True)
class RateSweepSettings:
    """The K-versus-lambda_2 runs: decay rates of tip error and disagreement (Eq. 2.24-2.33)."""

    n_segments: tuple[int, ...]      # chain lengths N
    gain_ratio_min: float            # smallest K / lambda_2
    gain_ratio_max: float            # largest K / lambda_2
    gain_ratio_count: int            # log-spaced values (an even count avoids K = lambda_2)
    segment_length_m: float          # mean initial link length
    length_variation: float          # relative spread of initial link lengths (seeded)
    bend_per_segment_deg: float      # mean change of direction between links
    seed: int
    target_fraction: float           # ||p_d|| as a fraction of the initial total length
    target_direction_deg: float
    fit_window: tuple[float, float]  # fit where signal / initial value lies in this range
    horizon_decades: float           # simulate until min-rate decay of this many decades
    samples: int
    integrator: Integrator

    def __post_init__(self) -> None:
        for n in self.n_segments:
            require_int_at_least("n_segments", n, 2)
        require_positive("gain_ratio_min", self.gain_ratio_min)
        if not self.gain_ratio_max > self.gain_ratio_min:
            raise ParameterError("gain_ratio_max must exceed gain_ratio_min")
        require_int_at_least("gain_ratio_count", self.gain_ratio_count, 2)
        require_positive("segment_length_m", self.segment_length_m)
        require_positive("target_fraction", self.target_fraction)
        require_positive("horizon_decades", self.horizon_decades)
        require_int_at_least("samples", self.samples, 20)
        low, high = self.fit_window
        if not 0 < low < high <= 1:
            raise ParameterError(f"fit_window must satisfy 0 < low < high <= 1, got {list(self.fit_window)}")
        object.__setattr__(self, "integrator", _integrator(self.integrator))

    def gain_ratios(self) -> np.ndarray:
        return np.geomspace(self.gain_ratio_min, self.gain_ratio_max, self.gain_ratio_count)


@dataclass(frozen=True)
class OvershootSweepSettings:
    """Overshoot of the link lengths over K / lambda_2 and several starts (Sec. 2.1.4, Figs 2.4-2.5).

    Start 0 is the configured (Fig. 2.4) start and target; ``random_starts`` more are seeded:
    link lengths ``segment_length_m (1 +- length_variation)``, bends between links uniform in
    ``+- bend_max_deg``, and a target at ``target_fraction`` (uniform in the range) of the initial
    total length in a uniform direction.
    """

    n_segments: int                  # Sec. 2.1.4: 5
    gain_ratios: tuple[float, ...]   # K / lambda_2 of the runs
    initial_lengths_m: tuple[float, ...]       # start 0 (as the Fig. 2.4 run)
    initial_directions_deg: tuple[float, ...]
    target_m: tuple[float, float]
    random_starts: int               # seeded starts besides start 0
    seed: int
    segment_length_m: float          # mean initial link length of the seeded starts
    length_variation: float          # relative spread of their link lengths
    bend_max_deg: float              # their bends between links lie in +- this
    target_fraction: tuple[float, float]   # ||p_d|| / initial total length, uniform in this range
    link_length_limits_m: tuple[float, float]
    horizon_decades: float           # run until min(K, lambda_2) has decayed this many decades
    samples: int                     # output samples per run (uniform in time)
    overshoot_tolerance: float       # as in RegulationSettings
    integrator: Integrator

    def __post_init__(self) -> None:
        n = require_int_at_least("n_segments", self.n_segments, 2)
        if not self.gain_ratios:
            raise ParameterError("gain_ratios must list at least one K / lambda_2")
        for value in self.gain_ratios:
            require_positive("gain_ratios", value)
        if len(self.initial_lengths_m) != n or len(self.initial_directions_deg) != n:
            raise ParameterError(
                f"initial_lengths_m and initial_directions_deg need n_segments = {n} entries, got "
                f"{len(self.initial_lengths_m)} and {len(self.initial_directions_deg)}"
            )
        require_int_at_least("random_starts", self.random_starts, 0)
        require_positive("segment_length_m", self.segment_length_m)
        if not 0 <= self.length_variation < 1:
            raise ParameterError(f"length_variation must lie in [0, 1), got {self.length_variation}")
        low, high = (float(v) for v in self.target_fraction)
        if not 0 < low <= high:
            raise ParameterError(f"target_fraction must satisfy 0 < low <= high, got {[low, high]}")
        object.__setattr__(self, "target_fraction", (low, high))
        require_positive("horizon_decades", self.horizon_decades)
        require_int_at_least("samples", self.samples, 20)
        require_positive("overshoot_tolerance", self.overshoot_tolerance)
        object.__setattr__(self, "link_length_limits_m", _limits(self.link_length_limits_m))
        object.__setattr__(self, "integrator", _integrator(self.integrator))
        check_reachable("target_m", np.asarray(self.target_m, dtype=float), n, self.link_length_limits_m)


def tracking_from_params(params: Mapping[str, Any]) -> TrackingSettings:
    return from_params(TrackingSettings, params)


def spacing_study_from_params(params: Mapping[str, Any]) -> SpacingStudySettings:
    params = dict(params)
    spacings = params.pop("spacings_m", None)
    if spacings is None:
        raise ConfigError("missing parameter(s) ['spacings_m'] for SpacingStudySettings")
    return SpacingStudySettings(from_params(TrackingSettings, params), tuple(spacings))
