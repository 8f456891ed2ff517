"""The Sec. 3.4 animations show what a run did: contact, stalls and the outcome (issue 29)."""

import numpy as np

from mamp.nmpc_cbf.animation import animate, in_contact, stalled
from mamp.nmpc_cbf.observations import outcome
from mamp.repro.results import SimulationResult


def straight_runs(t: np.ndarray, speeds: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Robots on y = 0, 1, ... moving at ``speeds`` while their desired positions move at 0.1 m/s."""
    m = len(speeds)
    x = np.zeros((len(t), m, 3))
    xd = np.zeros((len(t), m, 3))
    for i, v in enumerate(speeds):
        x[:, i, 0], x[:, i, 1] = v * t, float(i)
        xd[:, i, 0], xd[:, i, 1] = 0.1 * t, float(i)
    return x, xd


def test_a_robot_that_moves_less_than_a_fifth_of_its_desired_advance_is_stalled():
    t = np.arange(0, 10.01, 0.05)
    x, xd = straight_runs(t, (0.1, 0.01, 0.03))
    k = len(t) - 1
    assert stalled(x, xd, t, k).tolist() == [False, True, False]
    assert not stalled(x, xd, t, 10).any()                # before a whole window: nothing is called stalled


def test_contact_is_an_overlap_beyond_the_tolerance_with_a_robot_or_an_obstacle():
    x = np.array([[0.0, 0.0, 0.0], [0.319, 0.0, 0.0], [2.0, 0.0, 0.0]])
    assert in_contact(x, 0.16, np.zeros((0, 3))).tolist() == [False, False, False]    # 1 mm: within tolerance
    x[1, 0] = 0.31
    assert in_contact(x, 0.16, np.zeros((0, 3))).tolist() == [True, True, False]
    assert in_contact(x, 0.16, np.array([[2.0, 0.3, 0.15]])).tolist() == [True, True, True]


def test_the_outcome_counts_the_robots_at_their_path_s_end_and_states_contact():
    t = np.arange(0, 10.01, 0.05)
    x, xd = straight_runs(t, (0.1, 0.05))
    text = outcome({"end_tolerance_m": 0.1, "min_clearance_m": -0.01}, x, xd)
    assert text.startswith("1/2 at their path's end") and "0.50 m off" in text and text.endswith("contact: 1.0 cm overlap")
    assert outcome({"end_tolerance_m": 0.1, "min_clearance_m": 0.2}, x, xd).endswith("no contact")


def test_the_animation_is_written_with_its_outcome(tmp_path):
    t = np.arange(0, 4.01, 0.05)
    x, xd = straight_runs(t, (0.1, 0.0))
    arrays = {"states": x, "desired_states": xd, "t": t, "robot_radius": np.array([0.16]),
              "obstacles": np.array([[1.0, 0.5, 0.15]])}
    metrics = {"end_tolerance_m": 0.1, "min_clearance_m": 0.3}
    out = animate(SimulationResult(arrays, metrics, None), "Test", tmp_path / "anim.gif")
    assert out.is_file() and out.stat().st_size > 0
