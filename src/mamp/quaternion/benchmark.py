"""Speed of the Sec. 3.2 laws: Eq. (3.29)-(3.30) for one robot and for a batch, against a
baseline that computes the angles with atan2 (Eq. 3.28 in Euler angles)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from mamp.quaternion.controller import avoidance_control, position_control
from mamp.quaternion.fields import build_field
from mamp.quaternion.settings import FieldSettings
from mamp.repro.bench import benchmark_table
from mamp.robots.unicycle import heading_quaternion


def euler_baseline(x: float, y: float, theta: float, k_v: float, k_w: float) -> tuple[float, float]:
    """Eq. (3.28) from the Euler heading and alpha = atan2(y, x): the baseline."""
    return k_v * math.hypot(x, y), k_w * math.sin(theta - math.atan2(y, x))


def controller_benchmark(batch: int = 1000) -> pd.DataFrame:
    """Per-call time of the position law (scalar, batch) and of the avoidance law with a field."""
    rng = np.random.default_rng(0)
    x, y, th = 1.3, -0.7, 2.1
    q_z, q_w = (float(v) for v in heading_quaternion(th))
    xs, ys, ths = rng.uniform(-4, 4, batch), rng.uniform(-4, 4, batch), rng.uniform(-np.pi, np.pi, batch)
    qzs, qws = heading_quaternion(ths)
    field = build_field(FieldSettings("navigation", ((1.3, 0.75, 0.4), (-1.3, 0.75, 0.4), (0.0, -1.5, 0.4)),
                                      4.5, 6.0, 1.0, 0.02, 0.5))

    def avoid() -> tuple[float, float]:
        _, gx, gy = field.value_and_gradient(x, y)
        return avoidance_control(x, y, q_z, q_w, float(gx), float(gy), -0.5, -1.0)

    cases = {
        "baseline: Eq. 3.28 with atan2 (1 robot)": (lambda: euler_baseline(x, y, th, -0.5, -1.5), 2000),
        "Eq. 3.29-3.30 from x, y, q_z, q_w (1 robot)": (lambda: position_control(x, y, q_z, q_w, -0.5, -1.5), 2000),
        f"Eq. 3.29-3.30, {batch} robots per call": (lambda: position_control(xs, ys, qzs, qws, -0.5, -1.5), 200),
        "Eq. 3.44 + navigation-function gradient (1 robot)": (avoid, 500),
    }
    return benchmark_table(cases, baseline="baseline: Eq. 3.28 with atan2 (1 robot)")
