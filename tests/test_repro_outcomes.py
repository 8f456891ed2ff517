"""Contact and stall markers of the animations (mamp.repro.outcomes), and the Sec. 3.5 animation's outcome."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc_lbf.animation import outcome, stalled_at
from mamp.repro.outcomes import COLLISION_TOLERANCE_M, contact_words, in_contact, stalled


@given(st.floats(0.0, 0.5), st.floats(0.05, 0.3))
@settings(max_examples=60, deadline=None)
def test_two_discs_are_in_contact_exactly_when_they_overlap_beyond_the_tolerance(gap, radius):
    p = np.array([[0.0, 0.0], [2 * radius + gap - 0.01, 0.0]])
    hit = in_contact(p, radius, np.zeros((0, 2)), np.zeros(0))
    assert hit.tolist() == [gap - 0.01 < -COLLISION_TOLERANCE_M] * 2


def test_a_moving_obstacle_is_met_at_its_own_position_and_a_lone_robot_has_no_partner():
    p = np.array([[0.0, 0.0]])
    assert not in_contact(p, 0.1, np.zeros((0, 2)), np.zeros(0)).any()
    assert in_contact(p, 0.1, np.array([[0.2, 0.0]]), np.array([0.15])).tolist() == [True]
    assert not in_contact(p, 0.1, np.array([[0.3, 0.0]]), np.array([0.15])).any()


def test_stalled_needs_a_wanted_motion():
    assert stalled(np.array([0.0, 0.01, 0.5]), np.array([0.0, 0.1, 0.5]), 0.2).tolist() == [False, True, False]


def test_contact_words():
    assert contact_words(-0.058) == "contact: 5.8 cm overlap"
    assert contact_words(-0.001) == "closest -0.1 cm, no contact"
    assert contact_words(0.0894) == "closest 8.9 cm, no contact"


def test_the_lbf_outcome_and_a_robot_short_of_its_goal_that_stopped():
    assert outcome({"robots_reached": 3, "goal_tolerance_m": 0.1, "min_clearance_m": -0.017}, 4) == (
        "3/4 at their goals (within 0.1 m), contact: 1.7 cm overlap")
    t = np.arange(0, 5.01, 0.05)
    states = np.zeros((len(t), 2, 3))
    states[:, 0, 0] = 0.1 * t                                  # robot 1 moves, robot 2 stands
    active = np.ones((len(t) - 1, 2), dtype=bool)
    assert stalled_at(states, active, t, len(t) - 1).tolist() == [False, True]
    active[:, 1] = False                                        # at its goal: not stalled
    assert stalled_at(states, active, t, len(t) - 1).tolist() == [False, False]
    assert not stalled_at(states, np.ones_like(active), t, 10).any()   # before a whole window
