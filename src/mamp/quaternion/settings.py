"""Frozen settings of the Section 3.2 scenarios, built from ``workflow/config/config.yaml``.

Every field carries its unit in its name and is read from config, where the comment names
the equation, figure or section it comes from, or says "chosen" where the dissertation is
silent (the reading is in paper/errata.yaml). Bad values raise
:class:`~mamp.repro.errors.ParameterError` naming the parameter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.repro.params import Integrator, from_params


FIELDS = ("navigation", "attractive_repulsive")
READINGS = ("polar", "gradient")


def check_gains(k_v: float, k_w: float, name: str = "") -> None:
    """The orderings of Theorem 3.2.4 / Corollary 3.2.5: ``k_w < k_v < 0`` or ``0 < k_v < k_w``."""
    where = f" ({name})" if name else ""
    for label, value in (("k_v", k_v), ("k_w", k_w)):
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ParameterError(f"{label}{where} must be a finite number, got {value!r}")
    if k_v == 0:
        raise ParameterError(f"k_v{where} must be nonzero: v = k_v rho (Eq. 3.28) would never move the robot")
    if not (k_w < k_v < 0 or 0 < k_v < k_w):
        raise ParameterError(
            f"gains k_v = {k_v}, k_w = {k_w}{where} violate the ordering of Theorem 3.2.4 / Corollary 3.2.5: "
            "need k_w < k_v < 0 (negative gains) or 0 < k_v < k_w (positive gains)"
        )


@dataclass(frozen=True)
class Case:
    """One initial configuration with its gains: position [m], heading [deg], k_v, k_w [1/s]."""

    label: str
    x_m: float
    y_m: float
    theta_deg: float
    k_v: float
    k_w: float

    def __post_init__(self) -> None:
        if math.hypot(self.x_m, self.y_m) == 0.0:
            raise ParameterError(f"case {self.label}: the initial position must not be the target (rho = 0)")
        check_gains(self.k_v, self.k_w, f"case {self.label}")


def _integrator(value: Any) -> Integrator:
    return value if isinstance(value, Integrator) else Integrator(**value)


def _cases(values: Any) -> tuple[Case, ...]:
    cases = tuple(v if isinstance(v, Case) else Case(**v) for v in values)
    if not cases:
        raise ParameterError("cases must list at least one initial configuration")
    return cases


@dataclass(frozen=True)
class PositionSettings:
    """Position stabilization without obstacles by Eq. (3.29)-(3.30) (Figs 3.14, 3.16-3.17)."""

    cases: tuple[Case, ...]
    duration_s: float
    samples: int
    rho_tolerance_m: float          # a run converges when rho(T) falls below this
    divergence_factor: float        # a run diverges when rho(T) / rho(0) exceeds this
    beta_monotone_tolerance_rad: float  # largest step of beta against its overall direction still counted monotone
    integrator: Integrator

    def __post_init__(self) -> None:
        object.__setattr__(self, "cases", _cases(self.cases))
        require_positive("duration_s", self.duration_s)
        require_int_at_least("samples", self.samples, 2)
        require_positive("rho_tolerance_m", self.rho_tolerance_m)
        require_positive("divergence_factor", self.divergence_factor)
        require_positive("beta_monotone_tolerance_rad", self.beta_monotone_tolerance_rad)
        object.__setattr__(self, "integrator", _integrator(self.integrator))


@dataclass(frozen=True)
class PortraitSettings:
    """Phase portrait of the reduced system (3.32)-(3.33) (Fig. 3.13)."""

    k_v: float
    k_w: float
    rho0_m: tuple[float, ...]       # initial radii of the grid
    beta0_over_pi: tuple[float, ...]  # initial angles beta / pi of the grid
    duration_s: float
    samples: int
    beta_tolerance_rad: float       # |beta(T) - predicted equilibrium| counted as converged
    rho_tolerance_m: float
    integrator: Integrator

    def __post_init__(self) -> None:
        check_gains(self.k_v, self.k_w)
        if not self.rho0_m or not self.beta0_over_pi:
            raise ParameterError("rho0_m and beta0_over_pi must list at least one value each")
        for value in self.rho0_m:
            require_positive("rho0_m", value)
        require_positive("duration_s", self.duration_s)
        require_int_at_least("samples", self.samples, 2)
        require_positive("beta_tolerance_rad", self.beta_tolerance_rad)
        require_positive("rho_tolerance_m", self.rho_tolerance_m)
        object.__setattr__(self, "integrator", _integrator(self.integrator))


@dataclass(frozen=True)
class FieldSettings:
    """A potential field with circular obstacles [[cx, cy, r], ...] in m.

    ``navigation``: Rimon-Koditschek on a disk of ``boundary_radius_m`` with exponent
    ``kappa``; ``attractive_repulsive``: Khatib's field in the plane (``boundary_radius_m``
    null) with gains ``attraction`` [1/s] and ``repulsion`` [m^3/s], influence ``influence_m``.
    """

    type: str
    obstacles: tuple[tuple[float, float, float], ...]
    boundary_radius_m: float | None
    kappa: float
    attraction: float
    repulsion: float
    influence_m: float

    def __post_init__(self) -> None:
        if self.type not in FIELDS:
            raise ParameterError(f"field.type must be one of {FIELDS}, got {self.type!r}")
        obstacles = tuple(tuple(float(v) for v in o) for o in self.obstacles)
        for i, o in enumerate(obstacles):
            if len(o) != 3 or not o[2] > 0:
                raise ParameterError(f"field.obstacles[{i}] must be [cx, cy, r] with r > 0, got {list(o)}")
            if math.hypot(o[0], o[1]) <= o[2]:
                raise ParameterError(f"field.obstacles[{i}] contains the target (the origin)")
        object.__setattr__(self, "obstacles", obstacles)
        require_positive("field.kappa", self.kappa)
        require_positive("field.attraction", self.attraction)
        require_positive("field.repulsion", self.repulsion)
        require_positive("field.influence_m", self.influence_m)
        if self.type == "navigation":
            if self.boundary_radius_m is None:
                raise ParameterError("field.boundary_radius_m is required by a navigation function (bounded domain)")
            require_positive("field.boundary_radius_m", self.boundary_radius_m)
            for i, (cx, cy, r) in enumerate(obstacles):
                if math.hypot(cx, cy) + r >= self.boundary_radius_m:
                    raise ParameterError(f"field.obstacles[{i}] crosses the boundary of radius {self.boundary_radius_m} m")


@dataclass(frozen=True)
class AvoidanceSettings:
    """Obstacle avoidance by Eq. (3.44) with a potential field (Figs 3.15, 3.18-3.19)."""

    field: FieldSettings
    reading: str                    # "polar" (alpha = atan(y/x), as printed) or "gradient" (errata)
    k_v: float
    k_w: float
    require_theorem_gains: bool     # reject k_w != 2 k_v (Theorem 3.2.7)
    starts: tuple[tuple[float, float, float], ...]  # [x_m, y_m, theta_deg]; or drawn at random (below)
    random_starts: int              # 0: use ``starts``; n > 0: n seeded random starts in free space
    random_radius_m: float
    random_margin_m: float
    seed: int
    duration_s: float
    samples: int
    rho_tolerance_m: float
    contact_m: float                # clearance that counts as contact (a collision)
    integrator: Integrator

    def __post_init__(self) -> None:
        fld = self.field if isinstance(self.field, FieldSettings) else FieldSettings(**self.field)
        object.__setattr__(self, "field", fld)
        if self.reading not in READINGS:
            raise ParameterError(f"reading must be one of {READINGS}, got {self.reading!r}")
        check_gains(self.k_v, self.k_w)
        if self.k_v > 0:
            raise ParameterError(f"k_v = {self.k_v}: Theorem 3.2.7 needs k_v < 0 for obstacle avoidance (Eq. 3.44)")
        if self.require_theorem_gains and not math.isclose(self.k_w, 2 * self.k_v, rel_tol=1e-12):
            raise ParameterError(
                f"k_w = {self.k_w} differs from 2 k_v = {2 * self.k_v}, which Theorem 3.2.7 requires "
                "(set require_theorem_gains: false to run it anyway)"
            )
        require_int_at_least("random_starts", self.random_starts, 0)
        starts = tuple(tuple(float(v) for v in s) for s in self.starts)
        if self.random_starts == 0 and not starts:
            raise ParameterError("starts must list at least one [x_m, y_m, theta_deg] when random_starts is 0")
        for i, s in enumerate(starts):
            if len(s) != 3:
                raise ParameterError(f"starts[{i}] must be [x_m, y_m, theta_deg], got {list(s)}")
            check_free(fld, s[0], s[1], f"starts[{i}]")
        object.__setattr__(self, "starts", starts)
        require_positive("random_radius_m", self.random_radius_m)
        if self.random_margin_m < 0:
            raise ParameterError(f"random_margin_m must be >= 0, got {self.random_margin_m}")
        require_positive("duration_s", self.duration_s)
        require_int_at_least("samples", self.samples, 2)
        require_positive("rho_tolerance_m", self.rho_tolerance_m)
        require_positive("contact_m", self.contact_m)
        object.__setattr__(self, "integrator", _integrator(self.integrator))


def check_free(fld: FieldSettings, x: float, y: float, name: str) -> None:
    """Reject an initial position inside an obstacle, outside the boundary, or at the target."""
    for i, (cx, cy, r) in enumerate(fld.obstacles):
        if math.hypot(x - cx, y - cy) <= r:
            raise ParameterError(
                f"{name} = ({x}, {y}) m lies inside obstacle {i} (centre ({cx}, {cy}) m, radius {r} m)"
            )
    if fld.boundary_radius_m is not None and math.hypot(x, y) >= fld.boundary_radius_m:
        raise ParameterError(f"{name} = ({x}, {y}) m lies outside the domain boundary of radius {fld.boundary_radius_m} m")
    if math.hypot(x, y) == 0.0:
        raise ParameterError(f"{name} is the target itself (rho = 0)")
