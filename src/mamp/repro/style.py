"""One figure style for the whole report, the one way figures are saved, and the shared vocabulary of marks.

Every figure is written as PDF (print) and PNG (report) with the data it plots as CSV
next to it, so tests compare data, never pixels. A figure marks what went wrong where it
happened (an agent that ends outside its goal tolerance, a stall, a constraint violation),
takes its axis limits from its data with a stated margin, places labels so they do not
overprint, and records the marks it drew in its CSV. A number the dissertation states is shown
with the paper's value beside it, read from paper/claims.yaml, and every claim on a figure's runs
that fails is marked in the image and in the CSV (see "claims on a figure's runs" below). One robot
has one colour in every study (:func:`robot_colour`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.markers import MarkerStyle  # noqa: E402
from matplotlib.transforms import Affine2D  # noqa: E402

from mamp.repro import paths  # noqa: E402

STYLE = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 110,
    "savefig.dpi": 160,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "lines.linewidth": 1.6,
}
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf")
# One colour per robot in every study: robot i (R#i+1 of the NMPC studies, UAV i+1) is ROBOT_PALETTE[i], so the
# first robot is blue, the second red, ... wherever it appears. Colours of other things (a target, a centre, a
# reference) are chosen outside the first robots' colours.
ROBOT_PALETTE = PALETTE


def robot_colour(i: int) -> str:
    """The colour of robot ``i`` (0-based: R#1 and UAV 1 are ``robot_colour(0)``), the same in every figure."""
    return ROBOT_PALETTE[i % len(ROBOT_PALETTE)]


def new_figure(ncols: int = 1, nrows: int = 1, **kwargs) -> tuple[Figure, object]:
    """A figure in the project's style (``plt.subplots`` under the style context)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(nrows, ncols, constrained_layout=True, **kwargs)
    return fig, axes


def save_figure(fig: Figure, data: pd.DataFrame, name: str, root: Path | None = None) -> list[Path]:
    """Write ``figures/<name>.{pdf,png,csv}`` and close the figure."""
    written = []
    with plt.rc_context(STYLE):
        for suffix in ("pdf", "png"):
            path = paths.figure_file(name, suffix, root)
            path.parent.mkdir(parents=True, exist_ok=True)
            fig.savefig(path)
            written.append(path)
    csv_path = paths.figure_file(name, "csv", root)
    data.to_csv(csv_path, index=False, float_format="%.8g")
    written.append(csv_path)
    plt.close(fig)
    return written


# --------------------------------------------------------------------------- failure marks
#
# A figure must show what went wrong where it went wrong. The functions below find the
# events in the saved arrays (pure functions, no drawing), draw them with one look in
# every study, and record them in the figure's CSV (rows with a non-empty ``mark``), so
# tests check which marks a figure drew from its data, never its pixels.

NOT_REACHED, STALL, VIOLATION, NOTE = "not_reached", "stall", "violation", "note"
# a claim of paper/claims.yaml on the figure's runs that failed, and the paper's value drawn beside a reproduced number
FAILED_CLAIM, PAPER_VALUE = "failed_claim", "paper_value"
MARK_KINDS = (NOT_REACHED, STALL, VIOLATION, NOTE, FAILED_CLAIM, PAPER_VALUE)
MARK_COLUMNS = ("mark", "panel", "who", "mark_x", "mark_y", "mark_t_s", "mark_value", "mark_unit", "mark_label")
FAIL_COLOUR = "k"
MARK_STYLE = {  # one look per kind, in every figure
    NOT_REACHED: {"marker": "X", "ms": 9, "mfc": "w", "mec": FAIL_COLOUR, "mew": 1.6, "ls": "none"},
    STALL: {"marker": "v", "ms": 8, "mfc": FAIL_COLOUR, "mec": FAIL_COLOUR, "ls": "none"},
    VIOLATION: {"marker": "D", "ms": 7, "mfc": "none", "mec": FAIL_COLOUR, "mew": 1.4, "ls": "none"},
}
SEGMENT_STYLE = {NOT_REACHED: {"color": FAIL_COLOUR, "ls": ":", "lw": 1.1},   # final position to its goal
                 VIOLATION: {"color": FAIL_COLOUR, "ls": "-", "lw": 1.1}}      # the pair at its worst sample
MARK_LEGEND = {
    NOT_REACHED: "ends outside goal tolerance (dotted: to its goal; label: distance)",
    STALL: "stall starts (no progress from here on)",
    VIOLATION: "constraint violated at its worst sample (segment: the pair; label: distance, time)",
}


@dataclass(frozen=True)
class Mark:
    """One event a figure marks: what, where (data coordinates), when, and how large."""

    kind: str
    label: str
    x: float = float("nan")
    y: float = float("nan")
    t_s: float = float("nan")
    value: float = float("nan")
    unit: str = ""
    who: str = ""
    panel: str = ""
    segment: tuple[float, float, float, float] | None = None  # a line drawn with the mark: x0, y0, x1, y1

    def __post_init__(self) -> None:
        if self.kind not in MARK_KINDS:
            raise ValueError(f"mark kind must be one of {MARK_KINDS}, got {self.kind!r}")


def agent_names(n: int, prefix: str = "R#") -> list[str]:
    return [f"{prefix}{i + 1}" for i in range(n)]


def goal_misses(final_xy: np.ndarray, goals_xy: np.ndarray, tolerance: float, t_end: float,
                names: Sequence[str] | None = None, panel: str = "") -> list[Mark]:
    """A mark at the final position of every agent that ends farther than ``tolerance`` from its goal."""
    final_xy, goals_xy = np.asarray(final_xy, float), np.asarray(goals_xy, float)
    names = list(names) if names is not None else agent_names(len(final_xy))
    distance = np.linalg.norm(final_xy - goals_xy, axis=1)
    return [Mark(NOT_REACHED, f"{names[i]} {distance[i]:.2f} m from goal", float(final_xy[i, 0]),
                 float(final_xy[i, 1]), float(t_end), float(distance[i]), "m", names[i], panel,
                 (*map(float, final_xy[i]), *map(float, goals_xy[i])))
            for i in np.flatnonzero(distance > tolerance)]


def stall_onset(t: np.ndarray, distance: np.ndarray, min_duration_s: float, progress: float,
                tolerance: float) -> int | None:
    """Index where a final stall starts, or None.

    A stall is no progress for at least ``min_duration_s``: from sample k to the end the
    distance to the goal never drops more than ``progress`` below ``distance[k]`` and stays
    above ``tolerance``. The onset is the first such k (the earliest time after which the agent
    gets no closer); an agent that ends inside ``tolerance`` has no stall.
    """
    t, d = np.asarray(t, float), np.asarray(distance, float)
    if d[-1] <= tolerance:
        return None
    later_min = np.minimum.accumulate(d[::-1])[::-1]      # min of d[k:], per k
    stalled = (later_min >= d - progress) & (later_min > tolerance) & (t[-1] - t >= min_duration_s)
    if not stalled.any():
        return None
    k = int(np.flatnonzero(stalled)[0])
    return k


def stalls(t: np.ndarray, distance: np.ndarray, min_duration_s: float, progress: float, tolerance: float,
           xy: np.ndarray | None = None, names: Sequence[str] | None = None, panel: str = "") -> list[Mark]:
    """A mark where each agent's final stall starts (``distance``: (T, n) distance to goal).

    The mark sits at the agent's position at that time when ``xy`` (T, n, 2) is given, else at
    (t, distance). Value: the distance to the goal at the onset.
    """
    d = np.asarray(distance, float)
    names = list(names) if names is not None else agent_names(d.shape[1])
    marks = []
    for i in range(d.shape[1]):
        k = stall_onset(t, d[:, i], min_duration_s, progress, tolerance)
        if k is None:
            continue
        x, y = (float(xy[k, i, 0]), float(xy[k, i, 1])) if xy is not None else (float(t[k]), float(d[k, i]))
        marks.append(Mark(STALL, f"{names[i]} stalls from {t[k]:.1f} s ({d[k, i]:.2f} m from goal)", x, y,
                          float(t[k]), float(d[k, i]), "m", names[i], panel))
    return marks


def pair_violations(t: np.ndarray, xy: np.ndarray, d_min: float, tolerance: float = 0.0,
                    names: Sequence[str] | None = None, panel: str = "") -> list[Mark]:
    """A mark at the worst sample of every pair closer than ``d_min - tolerance`` (``xy``: (T, n, 2) or (T, n, 3)).

    The distance is taken in all the coordinates given (3-D for UAVs); the mark sits midway between
    the two agents at that sample, in the plotted x-y plane; its value is the distance, and the label
    states the distance and the time (the figure states ``d_min``).
    """
    t, xy = np.asarray(t, float), np.asarray(xy, float)
    n = xy.shape[1]
    names = list(names) if names is not None else agent_names(n)
    marks = []
    for i in range(n):
        for j in range(i + 1, n):
            dist = np.linalg.norm(xy[:, i] - xy[:, j], axis=1)
            k = int(np.argmin(dist))
            if dist[k] < d_min - tolerance:
                mid = (xy[k, i] + xy[k, j]) / 2
                marks.append(Mark(VIOLATION, f"{names[i]}-{names[j]} {dist[k]:.3f} m at {t[k]:.2f} s",
                                  float(mid[0]), float(mid[1]),
                                  float(t[k]), float(dist[k]), "m", f"{names[i]}-{names[j]}", panel,
                                  (*map(float, xy[k, i, :2]), *map(float, xy[k, j, :2]))))
    return marks


def marks_frame(marks: Sequence[Mark]) -> pd.DataFrame:
    """The marks as rows of the figure's CSV (columns ``MARK_COLUMNS``)."""
    rows = [{"mark": m.kind, "panel": m.panel, "who": m.who, "mark_x": m.x, "mark_y": m.y, "mark_t_s": m.t_s,
             "mark_value": m.value, "mark_unit": m.unit, "mark_label": m.label} for m in marks]
    return pd.DataFrame(rows, columns=list(MARK_COLUMNS))


def with_marks(data: pd.DataFrame, marks: Sequence[Mark]) -> pd.DataFrame:
    """The figure's plotted data followed by one row per drawn mark (data rows have an empty ``mark``).

    A column the data already have (e.g. ``panel``) keeps the data's values in the data rows.
    """
    frame = marks_frame(marks)
    if frame.empty:
        out = data.copy()
        for column in MARK_COLUMNS:
            if column not in out.columns:
                out[column] = np.nan if column.startswith("mark_") and column not in ("mark_unit", "mark_label") else ""
        return out
    return pd.concat([data, frame], ignore_index=True)


def read_marks(data: pd.DataFrame) -> pd.DataFrame:
    """The mark rows of a figure's CSV (empty when the figure drew none)."""
    if "mark" not in data.columns:
        return marks_frame([])
    return data[data["mark"].astype("string").fillna("") != ""].reset_index(drop=True)


def plotted_rows(data: pd.DataFrame) -> pd.DataFrame:
    """The rows of a figure's CSV that are plotted data, not marks."""
    if "mark" not in data.columns:
        return data
    return data[data["mark"].astype("string").fillna("") == ""].reset_index(drop=True)


# --------------------------------------------------------------------------- limits and labels

def data_limits(*values: np.ndarray, margin: float = 0.05) -> tuple[float, float]:
    """Limits spanning every finite value, widened by ``margin`` times the span on each side."""
    finite = np.concatenate([np.asarray(v, float).ravel() for v in values])
    finite = finite[np.isfinite(finite)]
    if finite.size == 0:
        raise ValueError("data_limits needs at least one finite value")
    lo, hi = float(finite.min()), float(finite.max())
    pad = margin * (hi - lo) if hi > lo else max(abs(lo) * margin, 1e-9) + margin
    return lo - pad, hi + pad


def set_data_limits(ax, x: Sequence[np.ndarray], y: Sequence[np.ndarray], margin: float = 0.05,
                    log_y: bool = False) -> None:
    """Axis limits from the plotted data with the stated margin (a fraction of the span; log axes in decades)."""
    ax.set_xlim(*data_limits(*x, margin=margin))
    if log_y:
        lo, hi = data_limits(*(np.log10(np.asarray(v, float)[np.asarray(v, float) > 0]) for v in y), margin=margin)
        ax.set_ylim(10 ** lo, 10 ** hi)
    else:
        ax.set_ylim(*data_limits(*y, margin=margin))


def equal_span_limits(limits: Sequence[tuple[float, float, float, float]]) -> list[tuple[float, float, float, float]]:
    """Panels of equal-aspect plots on one scale: each (x0, x1, y0, y1) widened about its centre to the
    largest span of all panels and both axes, so no panel is squashed and lengths compare across panels."""
    span = max(max(x1 - x0, y1 - y0) for x0, x1, y0, y1 in limits)
    out = []
    for x0, x1, y0, y1 in limits:
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        out.append((cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2))
    return out


def merge_close_labels(points: np.ndarray, texts: Sequence[str], min_distance: float,
                       joiner: str = ", ") -> list[tuple[int, str]]:
    """Labels closer than ``min_distance`` (display units) merged into the first one of their group.

    Returns (index of the point that keeps the label, merged text) in input order: labels at
    the same place ("19.9 s" and "39.9 s" of a stopped robot) become one ("19.9, 39.9 s" when
    the texts share a unit suffix).
    """
    points = np.asarray(points, float).reshape(-1, 2)
    groups: list[list[int]] = []
    for k in range(len(points)):
        for g in groups:
            if np.linalg.norm(points[g[0]] - points[k]) < min_distance:
                g.append(k)
                break
        else:
            groups.append([k])
    merged = []
    for g in groups:
        parts = [texts[k] for k in g]
        suffix = parts[0].split(" ")[-1] if " " in parts[0] else ""
        if suffix and len(parts) > 1 and all(p.endswith(" " + suffix) for p in parts):
            text = joiner.join(p[: -len(suffix) - 1] for p in parts) + " " + suffix
        else:
            text = joiner.join(parts)
        merged.append((g[0], text))
    return merged


def _overlap(a: np.ndarray, b: np.ndarray) -> float:
    """Overlap area of two boxes (x0, y0, x1, y1)."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return max(w, 0.0) * max(h, 0.0)


def label_offsets(anchors: np.ndarray, sizes: np.ndarray, bounds: tuple[float, float, float, float],
                  radii: Sequence[float] = (4.0, 12.0, 22.0, 34.0, 48.0), gap: float = 1.0) -> np.ndarray:
    """Offsets (display units) placing each label box near its anchor without overprinting another.

    Greedy, in order: each label (box of ``sizes[k]`` = width, height) takes the first of eight
    directions on growing radii whose box stays inside ``bounds`` (x0, y0, x1, y1) and overlaps
    neither an earlier label nor another label's anchor; if none is free, the least overlapping
    candidate. Returns (n, 2) offsets of the boxes' lower-left corners from their anchors.
    """
    anchors, sizes = np.asarray(anchors, float).reshape(-1, 2), np.asarray(sizes, float).reshape(-1, 2)
    directions = [(1, -1), (1, 1), (-1, 1), (-1, -1), (1, 0), (0, 1), (-1, 0), (0, -1)]
    placed: list[np.ndarray] = []
    offsets = np.zeros_like(anchors)
    for k, ((ax_, ay), (w, h)) in enumerate(zip(anchors, sizes)):
        best, best_cost = None, np.inf
        for r in radii:
            for dx, dy in directions:
                x0 = ax_ + dx * r - (w if dx < 0 else (w / 2 if dx == 0 else 0))
                y0 = ay + dy * r - (h if dy < 0 else (h / 2 if dy == 0 else 0))
                box = np.array([x0 - gap, y0 - gap, x0 + w + gap, y0 + h + gap])
                cost = sum(_overlap(box, p) for p in placed)
                cost += sum(_overlap(box, np.array([px - 2, py - 2, px + 2, py + 2]))
                            for j, (px, py) in enumerate(anchors) if j != k)
                outside = (max(bounds[0] - box[0], 0) + max(box[2] - bounds[2], 0)
                           + max(bounds[1] - box[1], 0) + max(box[3] - bounds[3], 0))
                cost += 1e3 * outside
                if cost < best_cost:
                    best, best_cost = (x0, y0, box), cost
                if cost == 0:
                    break
            if best_cost == 0:
                break
        x0, y0, box = best
        placed.append(box)
        offsets[k] = (x0 - ax_, y0 - ay)
    return offsets


def freeze_layout(fig: Figure) -> None:
    """Run the layout once and keep it: call after titles and legends, before :func:`place_labels`,
    so that the labels' display-space placement still holds when the figure is saved."""
    fig.canvas.draw()
    fig.set_layout_engine("none")


def place_labels(ax, anchors: Sequence[tuple[float, float]], texts: Sequence[str], fontsize: float = 6.5,
                 colours: Sequence[str] | None = None) -> list:
    """Annotate ``texts`` at data ``anchors`` so that no two overprint; far labels get a leader line.

    Call it after the axes limits, titles and legends are set and the layout is frozen
    (:func:`freeze_layout`): the labels are placed in display space (:func:`label_offsets`).
    """
    if not texts:
        return []
    fig = ax.figure
    fig.canvas.draw()
    to_pt = 72.0 / fig.dpi
    anchors_pt = ax.transData.transform(np.asarray(anchors, float)) * to_pt
    box = ax.get_window_extent()
    bounds = (box.x0 * to_pt, box.y0 * to_pt, box.x1 * to_pt, box.y1 * to_pt)
    sizes = np.array([(0.6 * fontsize * max(len(line) for line in s.split("\n")) + 2,
                       1.25 * fontsize * (s.count("\n") + 1) + 1) for s in texts])
    offsets = label_offsets(anchors_pt, sizes, bounds)
    colours = colours or ["0.2"] * len(texts)
    artists = []
    for (x, y), text, (dx, dy), (w, h), c in zip(anchors, texts, offsets, sizes, colours):
        far = np.hypot(dx + w / 2, dy + h / 2) > 30
        artists.append(ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=fontsize,
                                   color=c, ha="left", va="bottom", annotation_clip=False, zorder=7,
                                   bbox={"boxstyle": "square,pad=0.1", "fc": "w", "ec": "none", "alpha": 0.75},
                                   arrowprops={"arrowstyle": "-", "color": "0.5", "lw": 0.6, "shrinkA": 0,
                                               "shrinkB": 2} if far else None))
    return artists


def draw_marks(ax, marks: Sequence[Mark], labels: bool = True) -> list[tuple[tuple[float, float], str]]:
    """Draw each mark's marker at (x, y); return the (anchor, text) pairs to label (see :func:`place_labels`)."""
    pending = []
    for m in marks:
        if m.kind not in MARK_STYLE:      # notes, claims and paper values are written, not drawn as markers
            continue
        if m.segment is not None and m.kind in SEGMENT_STYLE:
            x0, y0, x1, y1 = m.segment
            ax.plot([x0, x1], [y0, y1], zorder=5, **SEGMENT_STYLE[m.kind])
        ax.plot([m.x], [m.y], zorder=6, **MARK_STYLE[m.kind])
        if labels:
            pending.append(((m.x, m.y), m.label))
    return pending


def draw_note(ax, text: str, where: tuple[float, float] = (0.02, 0.98)) -> None:
    """A statement inside the panel (e.g. that the run shows no failure), top left by default."""
    ax.text(*where, text, transform=ax.transAxes, fontsize=7.5, va="top", ha="left",
            bbox={"boxstyle": "round,pad=0.3", "fc": "w", "ec": "0.6", "lw": 0.6})


def mark_legend_handles(kinds: Sequence[str]) -> list[Line2D]:
    """Legend proxies for the mark kinds used (in ``MARK_KINDS`` order)."""
    return [Line2D([], [], label=MARK_LEGEND[k], **{**MARK_STYLE[k], **SEGMENT_STYLE.get(k, {})})
            for k in MARK_KINDS if k in kinds and k in MARK_STYLE]


# --------------------------------------------------------------------------- shared drawing helpers
#
# Small helpers that several studies' figures use (moved here from them unchanged).

def padded_limits(low: float, high: float, margin: float = 0.05) -> tuple[float, float]:
    """Axis limits from the data range, widened by ``margin`` of it on each side (a zero range by
    ``margin`` times max(|high|, 1))."""
    pad = margin * (high - low) if high > low else max(abs(high), 1.0) * margin
    return low - pad, high + pad


def top_limit(values, margin: float = 0.05) -> float:
    """Upper axis limit from the data: their maximum plus ``margin`` of it (for a norm or a distance, from 0)."""
    return float(np.nanmax(values)) * (1.0 + margin)


def heading_marker(theta_rad: float) -> MarkerStyle:
    """A triangle pointing along the heading ``theta_rad`` (0 = +x, pi/2 = +y)."""
    return MarkerStyle(">", transform=Affine2D().rotate_deg(float(np.degrees(theta_rad))))


def failure_circle(ax, x: float, y: float, label: str) -> None:
    """The small black circle where an agent fails (Figs 3.57, 3.60, 3.63), filled white with a dot at the exact
    position and drawn on top, so that it stands out on a black path."""
    ax.plot(x, y, "o", mfc="white", mec="k", ms=9, mew=2.0, zorder=6, label=label)
    ax.plot(x, y, "o", color="k", ms=2.5, zorder=7)


def _label_box(centre: np.ndarray, half: np.ndarray, count: int = 5) -> np.ndarray:
    """Sample points of the rectangle around ``centre`` with half-sizes ``half`` (its outline and middle line)."""
    u = np.linspace(-1, 1, count)
    edge = np.concatenate([np.stack([u, np.full(count, s)], 1) for s in (-1, 0, 1)]
                          + [np.stack([np.full(count, s), u], 1) for s in (-1, 1)])
    return centre + edge * half


def place_clear_labels(ax, anchors: np.ndarray, texts: list[str], obstacles: np.ndarray, fontsize: float = 7) -> list:
    """Label each anchor with its text where the label keeps clear of the drawing (data units), with a leader line.

    For every anchor, candidate positions on two rings around it (16 directions) are scored by the
    distance of the label's box to ``obstacles`` (points sampled along everything drawn) and to the
    labels placed before; the clearest wins. Sizes come from the axes' scale after layout, so the
    axis limits must be final. Returns the annotations.
    """
    fig = ax.figure
    fig.canvas.draw()
    to_px = ax.transData.transform
    px_per_unit = np.abs(to_px((1.0, 1.0)) - to_px((0.0, 0.0)))
    pt = fig.dpi / 72.0
    height = fontsize * pt / px_per_unit[1]
    radii = (2.2 * height, 3.6 * height)
    angles = np.radians(np.arange(0, 360, 22.5))
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    placed: list[np.ndarray] = []
    annotations = []
    for anchor, text in zip(np.asarray(anchors, float), texts):
        half = np.array([0.5 * 0.62 * fontsize * len(text) * pt / px_per_unit[0] + 0.3 * height, 0.75 * height])
        best, best_score = None, -np.inf
        for ring, radius in enumerate(radii):
            for angle in angles:
                centre = anchor + radius * np.array([np.cos(angle), np.sin(angle)]) * np.array([1.0 + half[0] / radius, 1.0])
                box = _label_box(centre, half)
                if box[:, 0].min() < x0 or box[:, 0].max() > x1 or box[:, 1].min() < y0 or box[:, 1].max() > y1:
                    continue
                others = np.vstack([obstacles] + placed) if placed else obstacles
                clearance = np.min(np.linalg.norm(box[:, None, :] - others[None, :, :], axis=2))
                score = clearance - 0.25 * height * ring   # prefer the inner ring at equal clearance
                if score > best_score:
                    best, best_score = centre, score
        if best is None:
            best = anchor + np.array([half[0], half[1]])
        placed.append(_label_box(best, half, count=9))
        annotations.append(ax.annotate(text, anchor, xytext=best, textcoords="data", ha="center", va="center",
                                       fontsize=fontsize, color="0.3", zorder=6,
                                       arrowprops={"arrowstyle": "-", "color": "0.55", "lw": 0.6, "shrinkA": 0,
                                                   "shrinkB": 1}))
    return annotations



# --------------------------------------------------------------------------- claims on a figure's runs
#
# A figure that shows a number the dissertation states shows the paper's value beside it, read from the claims
# registry (paper/claims.yaml, ``paper:``), never typed into the figure; and every claim on the figure's runs that
# fails is marked: a FAILED_CLAIM row in the figure's CSV (who: the claim id, value: our value) and an entry in the
# figure's list of failed claims (:func:`draw_failed_claims`). A claim is on a figure's runs when every run its
# metric reads is one of the figure's scenarios (campaign aggregates and other runs excluded). The verdict is
# computed here from the metrics of the results the figure draws, with the registry's bands.

CLAIMS_TITLE = "failed claims on these runs (paper/claims.yaml): paper, ours, band"
FAILED_CLAIM_HANDLE = {"marker": "x", "ms": 6, "mew": 1.6, "color": "k", "ls": "none"}


@functools.lru_cache(maxsize=4)
def _registry(path: str) -> dict[str, Any]:
    from mamp.repro.claims import load_claims

    return {claim.id: claim for claim in load_claims(Path(path))} if Path(path).is_file() else {}


def claims_registry() -> dict[str, Any]:
    """The claims of paper/claims.yaml by id (empty outside a project, where there is no registry)."""
    return _registry(str(paths.claims_file()))


def paper_value(claim_id: str) -> Any:
    """The paper's value of a registered claim (its ``paper:``); KeyError names a claim that is not registered."""
    registry = claims_registry()
    if claim_id not in registry:
        raise KeyError(f"claim {claim_id!r} is not in {paths.claims_file()}")
    return registry[claim_id].paper


def _short(value: Any) -> str:
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value)).lower()
    if isinstance(value, (int, float, np.integer, np.floating)):
        return f"{float(value):.3g}"
    return str(value)


def short_unit(unit: str) -> str:
    """A claim's unit when it is a unit (cm, m/s, deg; "%" of "% of the initial length"), else nothing (a unit that is
    a sentence stays out of a label)."""
    if unit and len(unit) <= 6 and " " not in unit:
        return unit
    return "%" if unit.startswith("% ") else ""


def paper_text(claim_id: str, digits: str = "g") -> str:
    """``paper 0.032 cm``: the registered paper value of a claim with its unit, for a title or a label."""
    claim = claims_registry().get(claim_id)
    if claim is None:
        return "paper: not registered"
    value = f"{claim.paper:{digits}}" if isinstance(claim.paper, (int, float)) and not isinstance(claim.paper, bool) \
        else str(claim.paper)
    unit = short_unit(claim.unit)
    return f"paper {value}" + (f" {unit}" if unit else "")


def _metric_scenarios(claim) -> set[str]:
    from mamp.repro.claims import expression_references

    return {scenario for scenario, _ in expression_references(claim.metric)}


def claims_on_runs(study: str, scenarios: Sequence[str]) -> list:
    """The registered claims of ``study`` whose metric reads only runs among ``scenarios`` (in registry order)."""
    from mamp.repro.claims import CAMPAIGN_PREFIX

    shown = set(scenarios)
    out = []
    for claim in claims_registry().values():
        if claim.study != study or not claim.metric or claim.kind == "not-computational":
            continue
        runs = _metric_scenarios(claim)
        if runs and runs <= shown and not any(r.startswith(CAMPAIGN_PREFIX) for r in runs):
            out.append(claim)
    return out


def claim_verdicts(study: str, results: Mapping[str, Any]) -> list[tuple[Any, Any, str]]:
    """(claim, our value, status) of every claim on the runs in ``results`` (scenario -> result), judged from
    their metrics with the registry's bands (mamp.repro.claims.evaluate)."""
    from mamp.repro.claims import evaluate

    def lookup(_study: str, scenario: str, key: str) -> Any:
        metrics = results[scenario].metrics
        if key not in metrics:
            raise KeyError(f"{scenario} has no metric {key!r}")
        return metrics[key]

    verdicts = []
    for claim in claims_on_runs(study, list(results)):
        row = evaluate(claim, lookup)
        verdicts.append((claim, row["reproduced"], row["status"]))
    return verdicts


def failed_claim_marks(study: str, results: Mapping[str, Any],
                       where: Mapping[str, tuple[float, float, str]] | None = None) -> list[Mark]:
    """A FAILED_CLAIM mark per failed claim on the runs in ``results``; ``where`` places a claim's mark at the data
    point that shows the failure (claim id -> x, y, panel), else the mark has no position (it is in the list)."""
    where = where or {}
    marks = []
    for claim, value, status in claim_verdicts(study, results):
        if status != "failed":
            continue
        x, y, panel = where.get(claim.id, (float("nan"), float("nan"), ""))
        number = float(value) if isinstance(value, (bool, int, float, np.bool_, np.integer, np.floating)) else math.nan
        band = claim.band.text() if claim.band is not None else ""
        unit = short_unit(claim.unit)
        suffix = f" {unit}" if unit and isinstance(claim.paper, (int, float)) else ""
        label = (f"{claim.id}: paper {_short(claim.paper)}{suffix}, ours {_short(value)}" + (f" {unit}" if unit else "")
                 + (f", band {band}" if band else ""))
        marks.append(Mark(FAILED_CLAIM, label, x, y, float("nan"), number, claim.unit, claim.id, panel))
    return marks


def paper_marks(claim_ids: Sequence[str], results: Mapping[str, Any], study: str, panel: str = "") -> list[Mark]:
    """A PAPER_VALUE row per claim whose paper value the figure shows beside ours (value: the paper's; label: both)."""
    ours = {claim.id: value for claim, value, _ in claim_verdicts(study, results)}
    marks = []
    for claim_id in claim_ids:
        paper = paper_value(claim_id)
        number = float(paper) if isinstance(paper, (int, float)) and not isinstance(paper, bool) else math.nan
        claim = claims_registry()[claim_id]
        label = f"{claim_id}: {paper_text(claim_id)} beside ours {_short(ours.get(claim_id, 'not judged'))}"
        marks.append(Mark(PAPER_VALUE, label, value=number, unit=claim.unit, who=claim_id, panel=panel))
    return marks


def draw_claim_points(ax, marks: Sequence[Mark], panel: str = "") -> None:
    """The list's cross at the data point of each failed claim placed in ``panel`` (drawn on top)."""
    for m in marks:
        if m.kind == FAILED_CLAIM and m.panel == panel and np.isfinite(m.x) and np.isfinite(m.y):
            ax.plot([m.x], [m.y], zorder=8, **{**FAILED_CLAIM_HANDLE, "ms": 9, "mew": 2.0})


def draw_failed_claims(fig: Figure, marks: Sequence[Mark], ncol: int | None = None, listed_in: str = "") -> None:
    """List the failed claims of ``marks`` above the panels (a figure legend, the layout makes room for it).

    With ``listed_in`` (a figure that lists them with their values) only their ids are named, in one entry.
    """
    failed = [m for m in marks if m.kind == FAILED_CLAIM]
    if not failed:
        return
    if listed_in:
        words, lines = [m.who for m in failed], [""]
        for word in words:
            lines[-1:] = [lines[-1] + (", " if lines[-1] else "") + word] if len(lines[-1]) + len(word) < 150 \
                else [lines[-1] + ",", word]
        fig.legend([Line2D([], [], **FAILED_CLAIM_HANDLE)], ["\n".join(lines)], loc="outside upper center", fontsize=7,
                   title=f"{len(failed)} failed claims on this run (paper/claims.yaml; their values: {listed_in})",
                   title_fontsize=7.5, frameon=True, edgecolor="0.6", handletextpad=0.3)
        return
    handles = [Line2D([], [], **FAILED_CLAIM_HANDLE) for _ in failed]
    fig.legend(handles, [m.label for m in failed], loc="outside upper center", fontsize=7, title=CLAIMS_TITLE,
               title_fontsize=7.5, ncol=ncol or (1 if len(failed) <= 3 else 2), frameon=True, edgecolor="0.6",
               handletextpad=0.3, columnspacing=1.2)


# --------------------------------------------------------------------------- audits (for tests)

def _is_series(line: Line2D) -> bool:
    return len(np.atleast_1d(line.get_xdata())) >= 2 and line.get_visible() and line.get_linestyle() not in ("None", "")


def _legend_handles(fig: Figure) -> list:
    handles = []
    for legend in [*fig.legends, *(ax.get_legend() for ax in fig.axes)]:
        if legend is not None:
            handles.extend(getattr(legend, "legend_handles", None) or legend.legendHandles)
    return handles


def legend_gaps(fig: Figure, per_line: bool = False) -> list[str]:
    """Series that no legend entry explains (empty when the legends distinguish every series).

    A line (2 or more points) is explained when a legend handle has its colour and line style,
    or one handle has its colour (any style) and another its line style (in a neutral grey or
    black). With ``per_line`` every line needs its own labelled legend entry.
    """
    handles = [h for h in _legend_handles(fig) if isinstance(h, Line2D)]
    texts = {t.get_text() for legend in [*fig.legends, *(ax.get_legend() for ax in fig.axes)] if legend is not None
             for t in legend.get_texts()}

    def neutral(colour) -> bool:
        r, g, b, _ = to_rgba(colour)
        return abs(r - g) < 0.05 and abs(g - b) < 0.05

    pairs = {(to_rgba(h.get_color()), str(h.get_linestyle())) for h in handles}
    colours = {to_rgba(h.get_color()) for h in handles}
    styles = {str(h.get_linestyle()) for h in handles if neutral(h.get_color())}
    gaps = []
    for k, ax in enumerate(fig.axes):
        for line in ax.get_lines():
            if not _is_series(line):
                continue
            colour, style = to_rgba(line.get_color()), str(line.get_linestyle())
            name = f"axes {k}: {line.get_label()} ({line.get_color()}, {style})"
            if per_line and line.get_label() not in texts:
                gaps.append(name)
            elif not per_line and (colour, style) not in pairs and not (colour in colours and style in styles):
                gaps.append(name)
    return gaps


def hidden_lines(fig: Figure) -> list[str]:
    """Lines drawn exactly over a line of another colour in the same axes with the same dash pattern and
    marker (the later hides the earlier; a line repeated in its own colour hides nothing)."""
    hidden = []
    for k, ax in enumerate(fig.axes):
        lines = [line for line in ax.get_lines() if _is_series(line)]
        for a in range(len(lines)):
            for b in range(a + 1, len(lines)):
                la, lb = lines[a], lines[b]
                xa, ya, xb, yb = (np.asarray(v, float) for v in (la.get_xdata(), la.get_ydata(),
                                                                 lb.get_xdata(), lb.get_ydata()))
                same = xa.shape == xb.shape and np.allclose(xa, xb) and np.allclose(ya, yb)
                if (same and to_rgba(la.get_color())[:3] != to_rgba(lb.get_color())[:3]
                        and la._dash_pattern == lb._dash_pattern and la.get_marker() == lb.get_marker()):
                    hidden.append(f"axes {k}: {la.get_label()} / {lb.get_label()}")
    return hidden


def outside_limits(ax, x: np.ndarray, y: np.ndarray) -> int:
    """How many finite (x, y) points fall outside the axes limits (0 when none is clipped)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    inside = (x[ok] >= x0) & (x[ok] <= x1) & (y[ok] >= y0) & (y[ok] <= y1)
    return int((~inside).sum())
