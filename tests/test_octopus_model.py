"""Sec. 2.2.1 kinematics: frames (Eq. 2.45, 2.52), legs (Eq. 2.38-2.41), volumes (Eq. 2.43-2.44)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.octopus.model import (
    BASE_PATTERN,
    END_PATTERN,
    SingularJacobianError,
    check_segments_regular,
    forward_kinematics,
    frames_from_base,
    frames_from_tip,
    frames_from_tip_loop,
    initial_arm,
    inverse_jacobians,
    isovolumetric_radius,
    leg_lengths,
    quaternion_rate,
    quaternion_to_matrix,
    rotation_exp,
    segment_jacobians,
    segment_volume,
    twist_angles,
)
from mamp.repro.errors import ParameterError


def bent_arm(n: int, seed: int = 0, bend: float = 0.3):
    rng = np.random.default_rng(seed)
    lengths, radii, alpha, volumes = initial_arm(n, 0.25, 5.0, 0.095, "per_segment")
    w = rng.normal(size=(n, 3)) * bend
    R = rotation_exp(w)
    p = lengths[:, None] * (rotation_exp(w / 2) @ np.array([0.0, 0.0, 1.0]))
    return p, R, isovolumetric_radius(volumes, np.linalg.norm(p, axis=1), alpha), alpha


@pytest.mark.parametrize("n", [1, 2, 7, 20, 33])
def test_frames_from_tip_match_the_base_product(n):
    """Eq. (2.52) from the measured tip reproduces Eq. (2.45)'s frames, scan and loop alike."""
    p, R, _, _ = bent_arm(n)
    base = frames_from_base(p, R)
    np.testing.assert_allclose(frames_from_tip(base[-1], p, R), base, atol=1e-12)
    np.testing.assert_allclose(frames_from_tip_loop(base[-1], p, R), base, atol=1e-12)
    np.testing.assert_allclose(base[0], np.eye(4), atol=1e-12)


def test_literal_initial_arm_has_equal_frustums_with_alpha_per_segment():
    """Per-segment reading (the alternative, errata): every segment r_b,i / r_a,i = 0.095 (Eq. 2.42), 0.25 m tall,
    r_a,i = 0.25 m, its volume from that geometry by Eq. (2.43)."""
    lengths, radii, alpha, volumes = initial_arm(20, 0.25, 5.0, 0.095, "per_segment")
    np.testing.assert_allclose(lengths, 0.25, rtol=1e-15)
    np.testing.assert_allclose(radii, 0.25, rtol=1e-15)
    assert alpha == 0.095 and lengths.sum() == pytest.approx(5.0, rel=1e-14)
    frustum = np.pi / 3 * 0.25 * (0.25**2 + 0.25 * 0.02375 + 0.02375**2)   # cone frustum, r_b = 0.02375 m
    np.testing.assert_allclose(volumes, frustum, rtol=1e-14)
    np.testing.assert_allclose(isovolumetric_radius(volumes, lengths, alpha), radii, rtol=1e-14)  # Eq. (2.44)


def test_arm_taper_initial_arm_shares_the_volume_and_sums_to_the_length():
    """Primary reading (errata): 0.095 is the arm's tip / base radius, alpha = 0.095^(1/N) per segment."""
    lengths, radii, alpha, volumes = initial_arm(20, 0.25, 5.0, 0.095, "arm_taper")
    assert lengths.sum() == pytest.approx(5.0, rel=1e-14)
    np.testing.assert_allclose(segment_volume(lengths, radii, alpha), volumes, rtol=1e-13)
    np.testing.assert_allclose(volumes, volumes[0], rtol=1e-13)  # the total volume shared equally
    assert np.all(np.diff(lengths) > 0) and np.all(np.diff(radii) < 0)  # Sec. 2.2.3: longer towards the tip
    assert radii[0] == 0.25 and alpha**20 == pytest.approx(0.095)
    np.testing.assert_allclose(radii[1:], alpha * radii[:-1], rtol=1e-14)  # radius continuity at the start


def test_unknown_alpha_reading_is_rejected():
    with pytest.raises(ParameterError, match="alpha_reading"):
        initial_arm(20, 0.25, 5.0, 0.095, "whole_arm")


@settings(max_examples=60, deadline=None)
@given(volume=st.floats(1e-6, 10.0), length=st.floats(1e-3, 20.0), alpha=st.floats(0.01, 1.0))
def test_isovolumetric_radius_keeps_the_volume(volume, length, alpha):
    """Eq. (2.44) inverts Eq. (2.43) for every volume, length and alpha."""
    radius = isovolumetric_radius(volume, length, alpha)
    assert float(segment_volume(length, radius, alpha)) == pytest.approx(volume, rel=1e-12)


def test_leg_rates_are_the_inverse_jacobian_times_the_twist():
    """l_dot = J_i^{-1} xi (Eq. 2.48) against finite differences of Eq. (2.40) at fixed radii."""
    p, R, radii, alpha = bent_arm(4, seed=2)
    xi = np.random.default_rng(5).normal(size=(4, 6))
    h = 1e-7
    moved = leg_lengths(p + h * xi[:, :3], rotation_exp(h * xi[:, 3:]) @ R, radii, alpha)
    fd = (moved - leg_lengths(p, R, radii, alpha)) / h
    np.testing.assert_allclose(fd, np.einsum("nij,nj->ni", inverse_jacobians(p, R, radii, alpha), xi), atol=1e-6)


def test_forward_kinematics_recovers_the_pose_from_the_legs():
    """Poses and leg lengths are consistent: IK (Eq. 2.40) then numerical FK gives the pose back."""
    p, R, radii, alpha = bent_arm(5, seed=4)
    legs = leg_lengths(p, R, radii, alpha)
    for i in range(5):
        guess_R = rotation_exp(np.array([0.02, -0.01, 0.015])) @ R[i]
        p_fk, R_fk = forward_kinematics(legs[i], radii[i], alpha, p[i] + 0.002, guess_R)
        np.testing.assert_allclose(p_fk, p[i], atol=1e-10)
        np.testing.assert_allclose(R_fk, R[i], atol=1e-10)


def test_printed_end_pattern_of_eq_2_41_is_singular_and_ours_is_not():
    """Erratum: B as printed puts legs 1 and 2 on one line; the shifted 3-3 pattern is regular."""
    printed = np.array([[0, 0, -1, -1, 1, 1], [1, 1, -0.5, -0.5, -0.5, -0.5], [0] * 6], float)
    printed[0] *= np.sqrt(3) / 2
    p, R = np.array([[0.0, 0.0, 0.3]]), np.eye(3)[None]

    def inverse(end):
        a, b = 0.25 * BASE_PATTERN, 0.2 * end
        legs = p[0][:, None] + b - a
        s = legs / np.linalg.norm(legs, axis=0)
        return np.vstack([s, np.cross(b.T, s.T).T]).T[None]

    with pytest.raises(SingularJacobianError, match="segment 1"):
        check_segments_regular(inverse(printed))
    check_segments_regular(inverse(END_PATTERN))
    np.testing.assert_allclose(inverse(END_PATTERN), inverse_jacobians(p, R, np.array([0.25]), 0.8), atol=1e-12)


def test_flat_segment_is_reported_singular_not_linalgerror():
    p, R = np.array([[0.0, 0.0, 0.0]]), np.eye(3)[None]
    with pytest.raises(SingularJacobianError, match="segment 1 .*singular"):
        segment_jacobians(p, R, np.array([0.25]), 0.9)


@pytest.mark.parametrize("alpha", [0.0, -0.2, 1.5, float("nan")])
def test_alpha_outside_0_1_is_rejected(alpha):
    with pytest.raises(ParameterError, match="alpha"):
        segment_volume(1.0, 0.2, alpha)


@pytest.mark.parametrize("kwargs, match", [
    ({"volume": -1.0, "length": 1.0}, "volume"), ({"volume": 0.0, "length": 1.0}, "volume"),
    ({"volume": 1.0, "length": 0.0}, "length"), ({"volume": 1.0, "length": -2.0}, "length"),
])
def test_non_positive_volume_or_length_is_rejected(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        isovolumetric_radius(alpha=0.5, **kwargs)


def test_bad_arm_parameters_are_rejected():
    with pytest.raises(ParameterError, match="n_segments"):
        initial_arm(0, 0.25, 5.0, 0.095, "arm_taper")
    with pytest.raises(ParameterError, match="base_radius"):
        initial_arm(20, -0.25, 5.0, 0.095, "arm_taper")
    with pytest.raises(ParameterError, match="initial_length"):
        initial_arm(20, 0.25, 0.0, 0.095, "arm_taper")
    with pytest.raises(ParameterError, match="radius"):
        segment_volume(1.0, 0.0, 0.5)


@settings(max_examples=40, deadline=None)
@given(angle=st.floats(-3.1, 3.1))
def test_twist_angle_of_a_rotation_about_the_axis(angle):
    q = np.array([np.cos(angle / 2), 0.0, 0.0, np.sin(angle / 2)])
    assert twist_angles(q) == pytest.approx(angle, abs=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(q), rotation_exp(np.array([0, 0, angle])), atol=1e-12)


def test_quaternion_rate_matches_the_rotation_rate():
    """q_dot = 1/2 [0, w] q gives R_dot = hat(w) R (w in the base frame)."""
    rng = np.random.default_rng(1)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w = rng.normal(size=3)
    h = 1e-7
    dR = (quaternion_to_matrix(q + h * quaternion_rate(q, w)) - quaternion_to_matrix(q)) / h
    np.testing.assert_allclose(dR, (rotation_exp(w * 1e-9) - np.eye(3)) / 1e-9 @ quaternion_to_matrix(q), atol=1e-5)
