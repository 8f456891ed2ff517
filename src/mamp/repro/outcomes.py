"""What a multi-robot run did, frame by frame, for the animations: contact and stalls (issue 29).

Shared by the animations of Secs. 3.4 and 3.5, so that a GIF never reads as a success it is not: a disc in
contact is marked, a robot that stopped short is marked, and the title states the outcome. Pure functions of
positions; no plotting.
"""

from __future__ import annotations

import numpy as np

COLLISION_TOLERANCE_M = 0.002   # the studies' no_collision bands: an overlap of more than 2 mm is a contact


def in_contact(positions: np.ndarray, radius: float, obstacle_centres: np.ndarray, obstacle_radii: np.ndarray,
               tolerance: float = COLLISION_TOLERANCE_M) -> np.ndarray:
    """Per robot: its disc (``radius`` about its position, (m, 2)) overlaps another robot's or an obstacle's
    (centres (s, 2), radii (s,)) by more than ``tolerance`` [m]. (m,) bool."""
    p = np.asarray(positions, dtype=float)[:, :2]
    gap = np.linalg.norm(p[:, None] - p[None], axis=-1) - 2 * radius
    np.fill_diagonal(gap, np.inf)
    hit = gap.min(axis=1) < -tolerance if len(p) > 1 else np.zeros(len(p), dtype=bool)
    centres = np.asarray(obstacle_centres, dtype=float).reshape(-1, 2)
    if len(centres):
        radii = np.asarray(obstacle_radii, dtype=float).reshape(-1)
        hit |= (np.linalg.norm(p[:, None] - centres[None], axis=-1) - radius - radii[None]).min(axis=1) < -tolerance
    return hit


def stalled(moved: np.ndarray, wanted: np.ndarray, fraction: float) -> np.ndarray:
    """Per robot: it moved less than ``fraction`` of what it should have (``wanted`` > 0) over the same window."""
    moved, wanted = np.asarray(moved, dtype=float), np.asarray(wanted, dtype=float)
    return (wanted > 0) & (moved < fraction * wanted)


def contact_words(min_clearance_m: float, tolerance: float = COLLISION_TOLERANCE_M) -> str:
    """"closest 1.2 cm, no contact" or "contact: 5.8 cm overlap" from a run's smallest clearance."""
    if min_clearance_m < -tolerance:
        return f"contact: {-100 * min_clearance_m:.1f} cm overlap"
    return f"closest {100 * min_clearance_m:.1f} cm, no contact"
