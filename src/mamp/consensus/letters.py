"""The reference path "ASU" of Fig. 2.9, built from straight and circular strokes.

The dissertation does not give the letter shapes: this module builds block letters
from line and circular-arc pieces (sizes from config), discretizes each piece into
target points with a given spacing (corners are always points, Eq. 2.7), and measures
exact distances from tip positions to the letters for the RMSE.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import require_positive


@dataclass(frozen=True)
class Line:
    start: np.ndarray
    end: np.ndarray

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.end - self.start))

    def point(self, s: np.ndarray) -> np.ndarray:
        """Points at fractions ``s`` in [0, 1] of the piece, (len(s), 2)."""
        s = np.asarray(s, dtype=float)[:, None]
        return self.start + s * (self.end - self.start)

    def distance(self, points: np.ndarray) -> np.ndarray:
        d = self.end - self.start
        s = np.clip(((points - self.start) @ d) / (d @ d), 0.0, 1.0)
        return np.linalg.norm(points - (self.start + s[:, None] * d), axis=1)

    def shifted(self, offset: np.ndarray) -> "Line":
        return Line(self.start + offset, self.end + offset)


@dataclass(frozen=True)
class Arc:
    """Circular arc from angle ``angle0`` sweeping ``sweep`` radians (ccw when positive)."""

    centre: np.ndarray
    radius: float
    angle0: float
    sweep: float

    @property
    def length(self) -> float:
        return abs(self.sweep) * self.radius

    @property
    def start(self) -> np.ndarray:
        return self.point(np.array([0.0]))[0]

    @property
    def end(self) -> np.ndarray:
        return self.point(np.array([1.0]))[0]

    def point(self, s: np.ndarray) -> np.ndarray:
        angles = self.angle0 + np.asarray(s, dtype=float) * self.sweep
        return self.centre + self.radius * np.column_stack([np.cos(angles), np.sin(angles)])

    def distance(self, points: np.ndarray) -> np.ndarray:
        rel = points - self.centre
        angle = np.arctan2(rel[:, 1], rel[:, 0])
        # fraction along the sweep, in [0, 2 pi / |sweep|) after wrapping
        frac = np.mod((angle - self.angle0) * np.sign(self.sweep), 2 * np.pi) / abs(self.sweep)
        on_arc = frac <= 1.0
        radial = np.abs(np.linalg.norm(rel, axis=1) - self.radius)
        ends = np.minimum(
            np.linalg.norm(points - self.start, axis=1), np.linalg.norm(points - self.end, axis=1)
        )
        return np.where(on_arc, radial, ends)

    def shifted(self, offset: np.ndarray) -> "Arc":
        return Arc(self.centre + offset, self.radius, self.angle0, self.sweep)


Piece = Line | Arc


def letter_a(width: float, height: float, crossbar_fraction: float) -> list[Piece]:
    """An "A" in one stroke: up the left leg, down to the bar, across and back, down the right leg.

    The bar is traced twice so that the stroke ends at the bottom right, next to the "S".
    """
    c = crossbar_fraction
    left, apex, right = np.array([0.0, 0.0]), np.array([width / 2, height]), np.array([width, 0.0])
    bar_right = np.array([width - c * width / 2, c * height])
    bar_left = np.array([c * width / 2, c * height])
    return [Line(left, apex), Line(apex, bar_right), Line(bar_right, bar_left), Line(bar_left, bar_right),
            Line(bar_right, right)]


def letter_s(height: float) -> list[Piece]:
    """An "S" of two 270-degree circular arcs of radius ``height / 4`` (width ``height / 2``).

    Drawn from its lower-left end to its upper-right end, so it starts next to the "A"
    and ends next to the "U".
    """
    r = height / 4
    lower = Arc(np.array([r, r]), r, np.pi, 1.5 * np.pi)
    upper = Arc(np.array([r, 3 * r]), r, 1.5 * np.pi, -1.5 * np.pi)
    return [lower, upper]


def letter_u(width: float, height: float) -> list[Piece]:
    """A "U": down the left side, a half circle of radius ``width / 2``, up the right side."""
    r = width / 2
    return [
        Line(np.array([0.0, height]), np.array([0.0, r])),
        Arc(np.array([r, r]), r, np.pi, np.pi),
        Line(np.array([width, r]), np.array([width, height])),
    ]


def asu_letters(
    origin: np.ndarray, height: float, width_a: float, width_u: float, gap: float, crossbar_fraction: float
) -> dict[str, list[Piece]]:
    """The three letters placed left to right from ``origin`` (bottom-left of the "A")."""
    for name, value in (("height", height), ("width_a", width_a), ("width_u", width_u), ("gap", gap)):
        require_positive(f"letters.{name}", value)
    origin = np.asarray(origin, dtype=float)
    x_s = width_a + gap
    x_u = x_s + height / 2 + gap
    return {
        "A": [p.shifted(origin) for p in letter_a(width_a, height, crossbar_fraction)],
        "S": [p.shifted(origin + np.array([x_s, 0.0])) for p in letter_s(height)],
        "U": [p.shifted(origin + np.array([x_u, 0.0])) for p in letter_u(width_u, height)],
    }


def discretize(pieces: list[Piece], spacing: float) -> np.ndarray:
    """Points along consecutive pieces, at most ``spacing`` apart, corners included."""
    require_positive("spacing", spacing)
    points = [pieces[0].start[None, :]]
    for piece in pieces:
        count = max(1, int(np.ceil(piece.length / spacing - 1e-9)))
        points.append(piece.point(np.arange(1, count + 1) / count))
    return np.vstack(points)


def target_points(letters: dict[str, list[Piece]], spacing: float) -> tuple[np.ndarray, list[str]]:
    """The set P of Eq. (2.7) and a label per point: the letter, or ``transit`` between letters.

    A straight transit joins the end of one letter to the start of the next; it is part
    of the tip's path but not of the reference letters.
    """
    all_points: list[np.ndarray] = []
    labels: list[str] = []
    previous_end = None
    for name, pieces in letters.items():
        if previous_end is not None:
            transit = discretize([Line(previous_end, pieces[0].start)], spacing)[1:-1]
            all_points.append(transit)
            labels += ["transit"] * len(transit)
        letter_points = discretize(pieces, spacing)
        all_points.append(letter_points)
        labels += [name] * len(letter_points)
        previous_end = pieces[-1].end
    return np.vstack(all_points), labels


def distance_to_letter(points: np.ndarray, pieces: list[Piece]) -> np.ndarray:
    """Exact Euclidean distance from each point (M, 2) to the union of the pieces."""
    return np.min(np.vstack([piece.distance(points) for piece in pieces]), axis=0)


def dense_outline(pieces: list[Piece], step: float) -> np.ndarray:
    """A dense polyline of the letter, for drawing."""
    return discretize(pieces, step)
