"""Sec. 2.2.2-2.2.3: the evidence of the octopus claims that fail with an explanation.

Each test recomputes its quantity by a route of its own, never by the function whose output
the claim reads (``known_failure`` in paper/claims.yaml names these tests):

- the references (Eq. 2.63-2.67), the chord path of Eq. (2.60) and the distance of a path to a
  curve are written here again, by hand, from the equations (no ``tracking_rmse``,
  ``switching_chord_path`` or ``reference`` of the package);
- the tests marked ``pipeline`` read the study's saved runs (results/octopus/<scenario>/), building
  only those with Snakemake when they are missing or stale, and check that the runs moved.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from mamp.octopus.controller import joint_rates_dense
from mamp.octopus.model import initial_arm, segment_jacobians
from mamp.repro.config import load_config

ROOT = Path(__file__).resolve().parents[1]
CONFIG = load_config()["octopus"]["scenarios"]
TEXT_BOUND_PERCENT = 0.3          # Sec. 2.2: "average root-mean-square errors that are less than 0.3 %"
M, GAMMA, LENGTH = 21, 0.05, 5.0  # Sec. 2.2.3: m = 21 points, gamma = 0.05, initial length 5 m
START = np.array([0.0, 0.0, LENGTH])  # the vertical initial configuration's tip
REFERENCES = ("line", "ellipse", "sinusoid", "reach", "fetch")
CAPTION_CM = {"line": 0.032, "ellipse": 0.044, "sinusoid": 0.049, "reach": 0.051, "fetch": 0.057}


def curve(name: str, t: np.ndarray) -> np.ndarray:
    """Eq. (2.63)-(2.67), typed again from the dissertation, (len(t), 3)."""
    t = np.asarray(t, float)
    w = 2 * np.pi * t
    columns = {
        "line": (3 * t - 0.5, 3 * t + 0.5, t + 6),
        "ellipse": (np.cos(w), np.sin(w), 4 + np.sin(w)),
        "sinusoid": (np.sin(w), -1 + 4 * t, 5 + np.exp(t) * np.sin(w)),
        "reach": (3 * np.exp(t) - 5, 0.5 * np.cos(w), 1 + 6 * t),
        "fetch": (3 * np.exp(1 - t) - 2, 2 * np.cos(2 * np.pi * (1 - t)), 2 + 6 * (1 - t)),
    }[name]
    return np.column_stack(columns)


def distance_to_curve(name: str, samples: np.ndarray, grid: int = 4001, iterations: int = 60) -> np.ndarray:
    """Exact distance of each sample to the curve: the nearest grid parameter, then a vectorized
    golden-section search on the squared distance in the two grid cells around it."""
    t_grid = np.linspace(0.0, 1.0, grid)
    pts = curve(name, t_grid)
    best = np.empty(len(samples), int)
    for start in range(0, len(samples), 500):                  # chunks keep the (samples x grid) array small
        chunk = samples[start:start + 500]
        best[start:start + 500] = np.argmin(((chunk[:, None, :] - pts[None]) ** 2).sum(axis=2), axis=1)
    lo = np.clip(t_grid[best] - 1.0 / (grid - 1), 0.0, 1.0)
    hi = np.clip(t_grid[best] + 1.0 / (grid - 1), 0.0, 1.0)
    ratio = (np.sqrt(5) - 1) / 2

    def f(t: np.ndarray) -> np.ndarray:
        return ((curve(name, t) - samples) ** 2).sum(axis=1)

    for _ in range(iterations):
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        left = f(a) < f(b)
        hi, lo = np.where(left, b, hi), np.where(left, lo, a)
    return np.sqrt(f((lo + hi) / 2))


def path_rms_distance(name: str, path: np.ndarray, piece: float = 0.002) -> float:
    """RMS over arc length of the distance of a polyline to the curve: every edge cut into pieces of at
    most ``piece`` metres, the squared distance at each piece's midpoint weighted by its length."""
    mids, weights = [], []
    for a, b in zip(path[:-1], path[1:]):
        length = float(np.linalg.norm(b - a))
        if length == 0.0:
            continue
        k = int(np.ceil(length / piece))
        u = (np.arange(k) + 0.5) / k
        mids.append(a + u[:, None] * (b - a))
        weights.append(np.full(k, length / k))
    mids, weights = np.vstack(mids), np.concatenate(weights)
    d = distance_to_curve(name, mids)
    return float(np.sqrt(np.sum(weights * d**2) / np.sum(weights)))


def chord_path(name: str, m: int = M, gamma: float = GAMMA) -> np.ndarray:
    """Eq. (2.60)-(2.61) in geometry: E(t) = E(t_i) e^(-K tau) keeps the tip on the straight chord to point i
    until ||E|| = gamma; vertices from the entry into the first ball to the entry into the last."""
    points = curve(name, np.linspace(0.0, 1.0, m))
    vertices = [START]
    for point in points:
        offset = vertices[-1] - point
        distance = float(np.linalg.norm(offset))
        if distance > gamma:
            vertices.append(point + gamma * offset / distance)
    return np.array(vertices[1:])


def chord_rmse_cm(name: str, m: int = M, gamma: float = GAMMA) -> float:
    return 100 * path_rms_distance(name, chord_path(name, m, gamma))


# ----------------------------------------------------------------------------- the saved runs


@pytest.fixture(scope="module")
def saved_runs(repo_snakemake) -> dict[str, dict]:
    """The five tracking runs and the segment sweep of the study, from results/octopus (built if missing/stale)."""
    scenarios = REFERENCES + ("segment_sweep",)
    targets = [f"results/octopus/{s}/{f}" for s in scenarios for f in ("metrics.json", "data.npz", "trajectory.csv")]
    done = repo_snakemake("--cores", "1", *targets)
    if done.returncode != 0:
        pytest.fail("snakemake could not build the octopus runs:\n" + done.stdout[-2000:] + done.stderr[-2000:])
    runs = {}
    for s in scenarios:
        folder = ROOT / "results" / "octopus" / s
        runs[s] = {"metrics": json.loads((folder / "metrics.json").read_text()),
                   "arrays": dict(np.load(folder / "data.npz")),
                   "trajectory": pd.read_csv(folder / "trajectory.csv")}
    return runs


def tip_path_from_csv(run: dict, name: str) -> np.ndarray:
    """The tip (the last segment's end-effector) from trajectory.csv, from its entry into the first point's
    ball on (the whole path if it never got there)."""
    frame = run["trajectory"]
    last = frame["agent"].str.removeprefix("segment_").astype(int).max()
    tip = frame[frame["agent"] == f"segment_{last}"].sort_values("t", kind="stable")[["x", "y", "z"]].to_numpy()
    first = curve(name, np.array([0.0]))[0]
    inside = np.flatnonzero(np.linalg.norm(tip - first, axis=1) <= GAMMA * (1 + 1e-6))
    return tip[inside[0]:] if inside.size else tip


# ----------------------------------------------------------------------------- tests


def test_chord_path_of_eq_2_60_puts_ellipse_and_sinusoid_above_the_text_bound():
    """With m = 21 and gamma = 0.05 (Sec. 2.2.3), the path Eq. (2.60) prescribes deviates from the ellipse and the
    sinusoid by more than 0.3 % of 5 m in RMS, whatever the arm; line, reach and fetch stay below (the computation
    is not biased upwards), and a smaller gamma or more points lower it. Geometry only, no arm, no package RMSE."""
    settings = CONFIG["ellipse"]
    assert (settings["n_points"], settings["gamma_m"], settings["initial_length_m"]) == (M, GAMMA, LENGTH)
    percent = {name: chord_rmse_cm(name) / LENGTH for name in REFERENCES}   # cm / 5 m -> % of 5 m
    assert percent["ellipse"] > TEXT_BOUND_PERCENT and percent["sinusoid"] > TEXT_BOUND_PERCENT
    assert max(percent["line"], percent["reach"], percent["fetch"]) < TEXT_BOUND_PERCENT
    assert percent["sinusoid"] == pytest.approx(0.3164, rel=0.05)
    assert chord_rmse_cm("ellipse", M, 0.01) < chord_rmse_cm("ellipse")
    assert chord_rmse_cm("ellipse", 41, GAMMA) < chord_rmse_cm("ellipse")


def test_a_sub_millimetre_rmse_is_unattainable_with_gamma_5_cm():
    """The captions' 0.032-0.057 cm: the chord path of Eq. (2.60) with gamma = 0.05 m is 0.5-2 cm from the curves
    in RMS, 10 to 50 times the captions' numbers; read in units of 0.25 m (5 m = 20 units, as the text's 0.285 %
    = 0.057 / 20 suggests) the captions' numbers are 0.8-1.4 cm, the chord path's order."""
    for name in REFERENCES:
        cm = chord_rmse_cm(name)
        assert 0.5 < cm < 2.1
        assert cm > 10 * CAPTION_CM[name]
        assert 0.3 < cm / (25 * CAPTION_CM[name]) < 2.5   # the caption's number x 0.25 m, same order


@pytest.mark.pipeline
def test_saved_runs_rmse_recomputed_from_the_tip_path(saved_runs):
    """The RMSE of every run, recomputed from trajectory.csv's tip path with the distance to the curve of this file
    (not the package's tracking_rmse), matches the saved metric; the runs that reached all 21 points ran the chord
    path of Eq. (2.60), so their RMSE is the chord path's, set by the reference, m and gamma alone."""
    for name in REFERENCES:
        run = saved_runs[name]
        path = tip_path_from_csv(run, name)
        ours = 100 * path_rms_distance(name, path)
        # the metric averages samples every 5 mm of arc length, this is the integral over 2-mm pieces: the first
        # sample (the entry into ball 1, gamma from the next chord) weighs 5 mm in the metric, which puts it up to
        # about step/2 d(0)^2 / (L rmse^2) = 3 % above the integral on the line
        assert ours == pytest.approx(run["metrics"]["rmse_cm"], rel=0.03), name
        if run["metrics"]["points_reached"] == M:
            assert np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)) > 1.0      # the tip moved metres
            assert ours == pytest.approx(chord_rmse_cm(name), rel=0.01), name
            assert ours > 10 * CAPTION_CM[name]


def first_point_rates(name: str, n: int) -> tuple[float, float, float]:
    """At the vertical initial arm of the primary reading, the least-norm rates of Eq. (2.54) toward the first
    point (dense pinv of Eq. 2.50, not the O(N) solve the runs use): segment 1's axial velocity [m/s], its height
    [m], and the dwell time T_1 of Eq. (2.62) [s]."""
    lengths, radii, alpha, _ = initial_arm(n, 0.25, LENGTH, 0.095, "arm_taper")
    p = np.column_stack([np.zeros(n), np.zeros(n), lengths])
    R = np.tile(np.eye(3), (n, 1, 1))
    point = curve(name, np.array([0.0]))[0]
    gain = CONFIG[name]["gain"]
    rates = joint_rates_dense(p, R, radii, alpha, point, gain)
    twist = segment_jacobians(p[:1], R[:1], radii[:1], alpha)[0] @ rates[0]      # xi_1 = J_1 Q_dot_1 (Eq. 2.48)
    dwell = np.log(np.linalg.norm(START - point) / GAMMA) / gain
    return float(twist[2]), float(lengths[0]), float(dwell)


@pytest.mark.parametrize("n", [5, 10, 15, 20, 30])
def test_flat_base_segment_collapses_long_before_the_first_ball_when_the_first_point_lies_below(n):
    """Under the whole-arm taper the base segment is flat (1.2 cm tall and 25 cm wide for N = 20): its axial motion
    costs a leg rate of only about h / l per unit, so the least-norm rates of Eq. (2.54) take about half of the
    tip's initial velocity from shortening it (about 14 of 28 m/s toward the ellipse's first point). Toward
    the first point of the ellipse and the reach (below the start) it would flatten onto its base in under 5 % of
    the dwell time to the first ball, at every N of the sweep; toward the line's and the fetch's (above) it grows."""
    for name in ("ellipse", "reach"):
        vz, height, dwell = first_point_rates(name, n)
        assert vz < 0 and height / -vz < 0.05 * dwell, (name, n, vz, height, dwell)
    for name in ("line", "fetch"):
        vz, _, _ = first_point_rates(name, n)
        assert vz > 0, (name, n)


@pytest.mark.pipeline
def test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment(saved_runs):
    """The saved ellipse and reach runs: within the first millisecond segment 1 shrinks to 0.1 % of its height
    (the collapse event), the tip moves under 3 cm, no point is reached and nothing bends or twists, so every
    RMSE of these runs is the distance of the vertical start from the curve (computed here: 1.000 m from the
    ellipse, 0.732 m from the reach). The segment sweep shows the same at every N."""
    for name in ("ellipse", "reach"):
        run = saved_runs[name]
        a, m = run["arrays"], run["metrics"]
        assert m["points_reached"] == 0 and "collapsed" in m["singular"]
        assert a["t"][-1] < 1e-3
        assert a["lengths"][-1, 0] < 1.1e-3 * a["lengths"][0, 0] and a["lengths"][0, 0] > 0.01   # it did move
        assert np.linalg.norm(a["tip"][-1] - START) < 0.03
        d0 = 100 * distance_to_curve(name, START[None])[0]
        assert m["rmse_cm"] == pytest.approx(d0, abs=2.0)
        assert m["bending_max_deg"] < 1.0 and m["twist_max_deg"] < 1e-3 and m["elongation_fraction"] < 1e-3
        assert 0.0024 < m["shortening_fraction"] < 0.0054    # segment 1 (1.2 cm) and part of segment 2 (1.5 cm)
    sweep = saved_runs["segment_sweep"]["arrays"]
    for name in ("ellipse", "reach"):
        rows = sweep["trajectory"].astype(str) == name
        assert np.all(sweep["points_reached"][rows] == 0) and np.all(sweep["singular"][rows])
        assert sorted(set(sweep["N"][rows].astype(int))) == [5, 10, 15, 20, 30]


@pytest.mark.pipeline
def test_no_segment_ever_shortens_on_the_runs_that_reach_every_point(saved_runs):
    """Shortening by any reading: on the sinusoid and fetch runs (all 21 points reached) no segment's length
    ||p_i|| ever falls below its initial value (the per-segment lengths of the saved run), the total length never
    falls below 5 m, and its largest fall from a running maximum is under 1 % of 5 m; the tip's approaches to the
    base come from bending (while the tip nears the base by metres the arm keeps its length)."""
    for name in ("sinusoid", "fetch"):
        a = saved_runs[name]["arrays"]
        lengths = a["lengths"]
        assert np.ptp(lengths[:, 0]) > 0.01                                      # the segments did change length
        assert np.min(lengths / lengths[0]) > 1 - 1e-9
        total = lengths.sum(axis=1)
        assert total.min() >= LENGTH * (1 - 1e-9)
        assert np.max(np.maximum.accumulate(total) - total) < 0.01 * LENGTH
        distance = np.linalg.norm(a["tip"], axis=1)
        nearing = np.max(np.maximum.accumulate(distance) - distance)
        assert nearing > 1.0                                                     # the tip came metres nearer the base


@pytest.mark.pipeline
def test_the_flat_base_segments_elongate_most_and_the_length_order_is_lost(saved_runs):
    """The least-norm rates make the flattest (shortest) segments lengthen fastest, in relative terms, so the
    lengths that increase from base to tip at the start equalize: on each run that reaches every point the relative
    elongation falls from base to tip and the smallest ratio of consecutive lengths ends within 1 % of 1."""
    for name in ("line", "sinusoid", "fetch"):
        a = saved_runs[name]["arrays"]
        lengths = a["lengths"]
        assert np.all(np.diff(lengths[0]) > 0)                                   # increasing at the start
        growth = lengths[-1] / lengths[0]
        assert growth[0] > 5 and np.all(np.diff(growth) < 0)
        ratios = lengths[:, 1:] / lengths[:, :-1]
        assert 0.99 < ratios.min() < 1.001
