"""Sec. 2.2.2-2.2.3: what Eq. (2.60) implies for the tip path, independent of the arm.

These tests are the evidence of the octopus claims that fail with an explanation
(``known_failure`` in paper/claims.yaml): they derive the number from the dissertation's
own equations and parameters, not from the pipeline's runs.
"""

import dataclasses

import numpy as np
import pytest

from mamp.octopus.controller import joint_rates
from mamp.octopus.model import frames_from_base, initial_arm, isovolumetric_radius, rotation_exp
from mamp.octopus.settings import tracking_from_params
from mamp.octopus.simulation import chord_rmse_percent, simulate_tracking, switching_chord_path
from mamp.octopus.trajectories import REFERENCES, target_points
from mamp.repro.config import load_config
from mamp.repro.errors import ParameterError

CONFIG = load_config()["octopus"]["scenarios"]
TEXT_BOUND_PERCENT = 0.3   # Sec. 2.2: "average root-mean-square errors that are less than 0.3 %"


def test_chord_path_of_eq_2_60_puts_ellipse_and_sinusoid_above_the_text_bound():
    """With the dissertation's m = 21 and gamma = 0.05 (Sec. 2.2.3), the path Eq. (2.60) prescribes
    deviates from the ellipse and the sinusoid by more than 0.3 % of the length in RMS, whatever the arm;
    line, reach and fetch stay below (so the computation is not biased upwards)."""
    settings = tracking_from_params(CONFIG["ellipse"])
    assert (settings.n_points, settings.gamma_m, settings.initial_length_m) == (21, 0.05, 5.0)
    rmse = {name: chord_rmse_percent(name, 21, 0.05) for name in REFERENCES}
    assert rmse["ellipse"] > TEXT_BOUND_PERCENT and rmse["sinusoid"] > TEXT_BOUND_PERCENT
    assert max(rmse["line"], rmse["reach"], rmse["fetch"]) < TEXT_BOUND_PERCENT
    # the chords and the switching radius set it: a smaller gamma or more points lower it
    assert chord_rmse_percent("ellipse", 21, 0.01) < rmse["ellipse"]
    assert chord_rmse_percent("ellipse", 41, 0.05) < rmse["ellipse"]


def test_simulated_tip_follows_the_chord_path():
    """The integrated arm (Eq. 2.54 through the segment Jacobians) realizes the chord path of Eq. (2.60)."""
    base = tracking_from_params(CONFIG["ellipse"])
    settings = dataclasses.replace(base, n_points=5, n_segments=8, samples_per_interval=6)
    run = simulate_tracking(settings)
    assert run.metrics["all_points_reached"]
    a = run.arrays
    chord = switching_chord_path(a["tip"][0], a["points"], settings.gamma_m)
    at_switches = np.array([a["tip"][np.argmin(np.abs(a["t"] - s))] for s in a["switch_times"][1:]])
    np.testing.assert_allclose(at_switches, chord[1:], atol=1e-6)


def test_chord_path_skips_points_inside_the_ball_and_rejects_bad_gamma():
    points = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 0.98], [0.0, 0.0, 2.0]])
    path = switching_chord_path(np.zeros(3), points, 0.05)
    assert len(path) == 3   # start, entry into ball 1, (ball 2 already holds the tip), entry into ball 3
    np.testing.assert_allclose(path[-1], [0.0, 0.0, 1.95])
    with pytest.raises(ParameterError, match="gamma"):
        switching_chord_path(np.zeros(3), points, 0.0)


def total_length_rate_per_tip_speed(bend_per_segment_deg: float, direction: str = "toward_base") -> float:
    """d(sum_i ||p_i||)/dt divided by the tip speed, under the least-norm leg rates of Eq. (2.54),
    for the 20-segment arm of Sec. 2.2.3 bent into a planar arc by the same angle per segment."""
    n = 20
    lengths, _, alpha, volumes = initial_arm(n, 0.25, 5.0, 0.095, "per_segment")
    phi = np.radians(bend_per_segment_deg)
    R = np.tile(rotation_exp(np.array([phi, 0.0, 0.0])), (n, 1, 1))
    p = np.column_stack([np.zeros(n), -lengths * np.sin(phi / 2), lengths * np.cos(phi / 2)])  # chords of the arc
    radii = isovolumetric_radius(volumes, np.linalg.norm(p, axis=1), alpha)                   # Eq. (2.44)
    tip = frames_from_base(p, R)[-1][:3, 3]
    step = -tip / np.linalg.norm(tip) if direction == "toward_base" else np.array([0.0, 0.0, -1.0])
    speed = 0.01
    rates = joint_rates(p, R, radii, alpha, tip + speed * step, gain=1.0)                     # tip velocity = speed * step
    return float(np.sum(np.einsum("ij,ij->i", p, rates.twists[:, :3]) / np.linalg.norm(p, axis=1)) / speed)


@pytest.mark.parametrize("direction", ["toward_base", "down"])
def test_least_norm_rates_move_a_bent_arm_toward_its_base_by_bending_not_shortening(direction):
    """Eq. (2.54) minimizes the leg rates. A leg-length difference eps turns a segment of radius r by about
    eps / r and moves the tip by d eps / r (lever arm d of metres), while shortening moves it by eps: once the
    arm is bent, the least-norm rates bring the tip toward the base almost only by bending. Straight, the arm
    can do it only by shortening (bending moves the tip sideways to first order)."""
    assert total_length_rate_per_tip_speed(0.0, direction) == pytest.approx(-1.0, rel=1e-6)
    assert abs(total_length_rate_per_tip_speed(1.0, direction)) < 0.05
    assert abs(total_length_rate_per_tip_speed(5.0, direction)) < 0.005
