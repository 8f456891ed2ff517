"""Why the ASU RMSE sits below the paper's 0.024 cm: the chord geometry of the points of P.

Evidence for consensus.asu_rmse and consensus.asu_rmse_percent (known failures). The tip
moves on straight lines between the gamma-balls of consecutive points (Eq. 2.35), so its
deviation from the letters is the sag of those chords on the arcs, plus at most gamma. This
is computed here from geometry alone (the points of P of the configured letters and spacing,
a dense sampling of the exact outline, nearest-neighbour distances), without the controller
and without ``tracking_rmse``.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from mamp.consensus.letters import asu_letters, dense_outline, target_points
from mamp.repro.config import load_config, scenario_params

PAPER_RMSE_CM = 0.024


@pytest.fixture(scope="module")
def asu():
    return scenario_params(load_config(), "consensus", "asu")


def _chord_rmse_cm(params, spacing: float) -> float:
    """Mean over A, S, U of the RMSE of the polyline through P (sampled every 5 um) against the outline."""
    lt = params["letters"]
    letters = asu_letters(np.array(lt["origin_m"]), lt["height_m"], lt["width_a_m"], lt["width_u_m"],
                          lt["gap_m"], lt["crossbar_fraction"])
    points, labels = target_points(letters, spacing)
    labels = np.array(labels)
    rmse = []
    for name, pieces in letters.items():
        own = points[labels == name]
        samples = np.vstack([a + np.linspace(0, 1, max(2, int(np.linalg.norm(b - a) / 5e-6)), endpoint=False)[:, None] * (b - a)
                             for a, b in zip(own[:-1], own[1:])])
        outline = cKDTree(dense_outline(pieces, 1e-6))
        distance, _ = outline.query(samples)
        rmse.append(np.sqrt(np.mean(distance**2)))
    return 100 * float(np.mean(rmse))


def test_chord_sag_puts_the_2mm_rmse_far_below_the_paper_and_the_spacing_decides(asu):
    gamma_cm = 100 * asu["gamma_m"]
    at_2mm = _chord_rmse_cm(asu, asu["spacing_m"])
    # the chords of the 1-cm arcs of S and U sag by s^2 / (8 R) = 0.005 cm; averaged over the letters ~0.002 cm
    radius = asu["letters"]["height_m"] / 4
    sag_cm = 100 * asu["spacing_m"] ** 2 / (8 * radius)
    assert sag_cm == pytest.approx(0.005)
    assert 0.001 < at_2mm < 0.004
    # even the chord error plus a full gamma of offset stays below the band's lower edge (half the paper)
    assert at_2mm + gamma_cm <= PAPER_RMSE_CM / 2 + 1e-9
    # the same letters reach the paper's value only at a spacing between 5 and 10 mm
    assert _chord_rmse_cm(asu, 0.005) < PAPER_RMSE_CM < _chord_rmse_cm(asu, 0.01)


def test_gamma_sag_spacing_keeps_every_chord_within_gamma_so_the_rmse_stays_below_2_gamma():
    """Evidence for consensus.asu_rmse@gamma_sag and consensus.asu_rmse_percent@gamma_sag (known failures).

    The spacing read from gamma's definition (Eq. 2.7, "the acceptable tracking error") is
    s = sqrt(8 R gamma) on the tightest arc: every chord between consecutive points of a letter then
    stays within gamma of the letter (geometry, no controller), and as the tip stays within gamma of
    the chords (Eq. 2.35), no tip sample is farther than 2 gamma = 0.02 cm from the letter, below
    the paper's 0.024 cm whatever the letters. The offset from each chord falls linearly from at most
    gamma to 0 (RMS gamma / sqrt(3)), so the chord RMSE plus that offset stays below the band's lower
    edge, 0.012 cm.
    """
    params = scenario_params(load_config(), "consensus", "asu_gamma_sag")
    gamma, radius = params["gamma_m"], params["letters"]["height_m"] / 4
    assert params["spacing_m"] == pytest.approx(np.sqrt(8 * radius * gamma), rel=1e-12)
    lt = params["letters"]
    letters = asu_letters(np.array(lt["origin_m"]), lt["height_m"], lt["width_a_m"], lt["width_u_m"],
                          lt["gap_m"], lt["crossbar_fraction"])
    points, labels = target_points(letters, params["spacing_m"])
    labels = np.array(labels)
    for name, pieces in letters.items():
        own = points[labels == name]
        samples = np.vstack([a + np.linspace(0, 1, 200)[:, None] * (b - a) for a, b in zip(own[:-1], own[1:])])
        distance, _ = cKDTree(dense_outline(pieces, 1e-6)).query(samples)
        assert distance.max() <= gamma * (1 + 1e-3)                      # every chord within gamma
    chord = _chord_rmse_cm(params, params["spacing_m"])
    assert 0.0035 < chord < 0.0037
    # the tip leaves each ball at most gamma off the chord and heads straight for the next point, so its offset
    # from the chord falls linearly to 0 (Eq. 2.35): RMS at most gamma / sqrt(3), and RMSE <= chord + that
    assert chord + 100 * gamma / np.sqrt(3) < PAPER_RMSE_CM / 2           # below the band's lower edge
    assert 2 * 100 * gamma < PAPER_RMSE_CM                                # every sample within 2 gamma < 0.024 cm
