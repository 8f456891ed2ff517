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


def path_rms(path: np.ndarray, distance, piece: float = 0.002) -> float:
    """RMS over arc length of ``distance`` along a polyline path: every edge cut into pieces of at most
    ``piece`` metres, the squared distance at each piece's midpoint weighted by its length."""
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
    d = distance(mids)
    return float(np.sqrt(np.sum(weights * d**2) / np.sum(weights)))


def path_rms_distance(name: str, path: np.ndarray, piece: float = 0.002) -> float:
    """RMS over arc length of the distance of a polyline path to the curve ``name``."""
    return path_rms(path, lambda points: distance_to_curve(name, points), piece)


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
    """The tracking runs under the three readings (per-segment primary, *_taper, *_taper_wln) and the segment
    sweeps of the study, from results/octopus (built if missing/stale)."""
    scenarios = REFERENCES + tuple(f"{r}_{s}" for s in ("taper", "taper_wln") for r in REFERENCES) + (
        "segment_sweep", "segment_sweep_taper", "segment_sweep_taper_wln")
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


def line_chord_offsets(m: int = M, gamma: float = GAMMA) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The chord path of Eq. (2.60) along the line of Eq. (2.63) in closed form.

    The points p_i = p_1 + (i - 1) d e lie on one straight line (direction e, spacing d = sqrt(19) / 20 m),
    which is both the curve and the polyline of P. The tip enters ball i at v_i = p_i + w_i with |w_i| = gamma,
    w_1 pointing from p_1 toward the start, and w_(i+1) = gamma (w_i - d e) / |w_i - d e|: each chord keeps the
    direction of its offset from the line and scales its length, |w_(i+1),perp| = gamma |w_i,perp| / |w_i - d e|,
    so the distance to the line is linear along every chord. Returns the offsets a_i = |w_i,perp| (i = 1..m),
    the chord lengths l_i = |v_(i+1) - v_i| and the error norms |E_(t_i)| = |v_i - p_(i+1)| at each switch."""
    p1, p_end = np.array([-0.5, 0.5, 6.0]), np.array([2.5, 3.5, 7.0])   # Eq. (2.63) at t = 0 and t = 1
    e = (p_end - p1) / np.linalg.norm(p_end - p1)
    d = np.linalg.norm(p_end - p1) / (m - 1)
    u = START - p1
    w = gamma * u / np.linalg.norm(u)
    along, perp = [], []
    for _ in range(m):
        along.append(float(w @ e))
        perp.append(float(np.linalg.norm(w - (w @ e) * e)))
        w = gamma * (w - d * e) / np.linalg.norm(w - d * e)
    along, perp = np.array(along), np.array(perp)
    # chord i: from v_i = p_i + w_i to v_(i+1) = p_(i+1) + w_(i+1): along-line d + along_(i+1) - along_i
    lengths = np.hypot(d + along[1:] - along[:-1], perp[1:] - perp[:-1])
    errors = np.hypot(d - along[:-1], perp[:-1])                         # |v_i - p_(i+1)|
    return perp, lengths, errors


def time_average_square(a: np.ndarray, b: np.ndarray, e0: np.ndarray, gamma: float = GAMMA) -> np.ndarray:
    """Time average over one switching interval of a squared distance that runs from a^2 to b^2 while
    E(t) = E_0 e^(-K tau) (Eq. 2.60) shrinks from |E_0| to gamma: the distance of a point moving on the chord is
    linear in s = e^(-K tau), d(s) = b + (a - b) (s - s_1) / (1 - s_1) with s_1 = gamma / |E_0|, and
    d tau = -ds / (K s), so the average is int_(s_1)^1 d(s)^2 ds / s / ln(1 / s_1), in closed form (K cancels)."""
    s1 = gamma / e0
    c = (a - b) / (1 - s1)                   # d(s) = alpha0 + c s with alpha0 = b - c s1
    a0 = b - c * s1
    integral = a0**2 * np.log(1 / s1) + 2 * a0 * c * (1 - s1) + c**2 * (1 - s1**2) / 2
    return integral / np.log(1 / s1)


@pytest.mark.evidence("closed_form")
def test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition():
    """The captions' 0.032-0.057 cm (Figs 2.12-2.15) are unattainable with gamma = 5 cm under every definition of the
    RMSE, whatever the arm: Eq. (2.58) switches only when ||E|| reaches gamma, so

    - the tracking error over time (tip against the current target, Eq. 2.53) never falls below gamma: its time
      RMS over an interval is sqrt((|E_0|^2 - gamma^2) / (2 ln(|E_0| / gamma))) >= gamma = 5 cm (closed form);
    - the tip path's distance to the reference: on the line (curve = polyline of P), in closed form from the chord
      recursion (line_chord_offsets): 0.672 cm over arc length (0.683 cm as the runs sample it, every 5 mm),
      0.601 cm sampled in time (the tip slows near each ball), over 10 cm from the start: at least 0.60 cm;
      on the other four references the same chord geometry (the vertices of Eq. 2.60 by hand, no
      arm) against the polyline of P and against the curve is 0.25-1.6 cm, integrated over 2-mm pieces.

    Every value is at least 3.5 times the top of the claims' band (caption + 25 %; the reach 4.0, the line 15). No arm, no
    run, no saved result."""
    assert (CONFIG["line"]["n_points"], CONFIG["line"]["gamma_m"]) == (M, GAMMA)
    # tracking error over time: (x^2 - 1) / (2 ln x) >= 1 for every x = |E_0| / gamma > 1
    x = np.geomspace(1 + 1e-9, 1e4, 2001)
    assert np.all((x**2 - 1) / (2 * np.log(x)) >= 1 - 1e-9)
    # the line, in closed form
    perp, lengths, errors = line_chord_offsets()
    a, b = perp[:-1], perp[1:]
    arc = np.sqrt(np.sum(lengths * (a**2 + a * b + b**2) / 3) / np.sum(lengths))        # int d^2 ds / int ds
    durations = np.log(errors / GAMMA)                                                   # K T_i (Eq. 2.62), K cancels
    timed = np.sqrt(np.sum(durations * time_average_square(a, b, errors)) / np.sum(durations))
    approach = float(np.linalg.norm(START - np.array([-0.5, 0.5, 6.0])) - GAMMA)         # chord from the start
    d_start = float(np.linalg.norm(np.cross(START - np.array([-0.5, 0.5, 6.0]), np.array([3.0, 3.0, 1.0]) / np.sqrt(19))))
    arc_from_start = np.sqrt((approach * (d_start**2 + d_start * perp[0] + perp[0]**2) / 3
                              + np.sum(lengths * (a**2 + a * b + b**2) / 3)) / (approach + np.sum(lengths)))
    line_floor_cm = 100 * min(arc, timed, arc_from_start)
    # the integral is 0.672 cm; the runs' metric samples every 5 mm from the first ball's entry, whose first sample
    # (5 cm from the line) weighs 5 mm and puts it at 0.683 cm (the audit's 0.137 % of 5 m)
    assert 100 * arc == pytest.approx(0.672, abs=0.003)
    assert 100 * timed == pytest.approx(0.601, abs=0.003)                 # time sampling weighs the ball entries
    assert 100 * arc_from_start > 10                                      # the approach from the start dominates
    assert line_floor_cm >= 0.60
    assert 100 * arc == pytest.approx(chord_rmse_cm("line"), rel=0.01)    # the numerical route agrees
    band_top = {name: 1.25 * CAPTION_CM[name] for name in REFERENCES}
    assert line_floor_cm > 4 * band_top["line"] and 100 * GAMMA > 4 * max(band_top.values())
    # the other references: the chord geometry against the polyline of P and against the curve
    for name in REFERENCES:
        path = chord_path(name)
        points = curve(name, np.linspace(0.0, 1.0, M))
        to_polyline = 100 * path_rms_distance_polyline(path, points)
        to_curve = chord_rmse_cm(name)
        assert min(to_polyline, to_curve) > 3.5 * band_top[name], (name, to_polyline, to_curve)
    assert 100 * path_rms_distance_polyline(chord_path("line"), curve("line", np.linspace(0, 1, M))) == \
        pytest.approx(100 * arc, rel=0.01)


def distance_to_polyline_exact(samples: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Exact distance of each sample to the polyline through ``vertices`` (projection onto every edge, clipped)."""
    a, ab = vertices[:-1], np.diff(vertices, axis=0)
    u = np.clip(np.einsum("sij,ij->si", samples[:, None] - a[None], ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return np.linalg.norm(samples[:, None] - (a[None] + u[..., None] * ab[None]), axis=2).min(axis=1)


def path_rms_distance_polyline(path: np.ndarray, vertices: np.ndarray, piece: float = 0.002) -> float:
    """RMS over arc length of the distance of a polyline path to the polyline through ``vertices`` [m]."""
    return path_rms(path, lambda points: distance_to_polyline_exact(points, vertices), piece)


@pytest.mark.parametrize("name, polyline_percent, curve_percent", [
    ("line", 0.137, 0.137), ("ellipse", 0.220, 0.400), ("sinusoid", 0.205, 0.316), ("reach", 0.051, 0.108),
    ("fetch", 0.123, 0.294)])
def test_chord_path_rmse_against_the_polyline_and_the_curve_are_the_audits(name, polyline_percent, curve_percent):
    """The two readings of the RMSE's reference (errata), from the chord geometry of Eq. (2.60) alone: against the
    polyline of the 21 points (primary: the figures plot them) and against the curve, in % of 5 m (issue 26). The
    audit's numbers sample every 5 mm from the entry into the first ball, as the runs' metric does; this is the
    integral over 2-mm pieces, which weighs the first sample (gamma from the next chord) less: up to 3 % lower."""
    path = chord_path(name)
    points = curve(name, np.linspace(0.0, 1.0, M))
    polyline = 100 * path_rms_distance_polyline(path, points) / LENGTH
    to_curve = chord_rmse_cm(name) / LENGTH
    assert polyline == pytest.approx(polyline_percent, rel=0.03) and polyline <= polyline_percent + 0.0005
    assert to_curve == pytest.approx(curve_percent, rel=0.03) and to_curve <= curve_percent + 0.0005
    assert polyline <= to_curve + 1e-9 or name == "line"     # the 21 points' polyline lies nearer the chords


@pytest.mark.pipeline
def test_saved_runs_rmse_recomputed_from_the_tip_path(saved_runs):
    """The RMSE of every run, recomputed from trajectory.csv's tip path with the distances of this file (not the
    package's tracking_rmse), matches the saved metrics: rmse_cm against the polyline of P (primary), rmse_curve_cm
    against the curve; the runs that reached all 21 points ran the chord path of Eq. (2.60), so their RMSE is the
    chord path's, set by the reference, m and gamma alone, under every reading of alpha and either resolution."""
    for scenario in REFERENCES + tuple(f"{r}_{s}" for s in ("taper", "taper_wln") for r in REFERENCES):
        name = scenario.split("_")[0]
        run = saved_runs[scenario]
        path = tip_path_from_csv(run, name)
        to_curve = 100 * path_rms_distance(name, path)
        to_polyline = 100 * path_rms_distance_polyline(path, curve(name, np.linspace(0.0, 1.0, M)))
        # the metric averages samples every 5 mm of arc length, this is the integral over 2-mm pieces: the first
        # sample (the entry into ball 1, gamma from the next chord) weighs 5 mm in the metric, which puts it up to
        # about step/2 d(0)^2 / (L rmse^2) = 3 % above the integral on the line (4 % on the reach's polyline)
        assert to_curve == pytest.approx(run["metrics"]["rmse_curve_cm"], rel=0.03), scenario
        assert to_polyline == pytest.approx(run["metrics"]["rmse_cm"], rel=0.045), scenario
        if run["metrics"]["points_reached"] == M:
            assert np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)) > 1.0      # the tip moved metres
            assert to_curve == pytest.approx(chord_rmse_cm(name), rel=0.01), scenario
            assert to_polyline > 3.5 * CAPTION_CM[name]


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
        run = saved_runs[f"{name}_taper"]
        a, m = run["arrays"], run["metrics"]
        assert m["alpha_reading"] == "arm_taper" and m["redundancy"] == "least_norm"
        assert m["points_reached"] == 0 and "collapsed" in m["singular"]
        assert a["t"][-1] < 1e-3
        assert a["lengths"][-1, 0] < 1.1e-3 * a["lengths"][0, 0] and a["lengths"][0, 0] > 0.01   # it did move
        assert np.linalg.norm(a["tip"][-1] - START) < 0.03
        d0 = 100 * distance_to_curve(name, START[None])[0]
        assert m["rmse_curve_cm"] == pytest.approx(d0, abs=2.0)
        assert m["total_twist_max_deg"] < 1e-3
        assert m["bending_max_deg"] < 1.0 and m["twist_max_deg"] < 1e-3 and m["elongation_fraction"] < 1e-3
        assert 0.0024 < m["shortening_fraction"] < 0.0054    # segment 1 (1.2 cm) and part of segment 2 (1.5 cm)
    for name in ("ellipse", "reach"):                     # the weighted least norm keeps the arm up and tracks
        m = saved_runs[f"{name}_taper_wln"]["metrics"]
        assert m["points_reached"] == M and m["singular"] == "none" and m["min_axial_extent_m"] > 0
    sweep = saved_runs["segment_sweep_taper"]["arrays"]
    for name in ("ellipse", "reach"):
        rows = sweep["trajectory"].astype(str) == name
        assert np.all(sweep["points_reached"][rows] == 0) and np.all(sweep["singular"][rows])
        assert sorted(set(sweep["N"][rows].astype(int))) == [5, 10, 15, 20, 30]


@pytest.mark.pipeline
def test_no_segment_ever_shortens_on_the_runs_that_reach_every_point(saved_runs):
    """Shortening by any reading: on every run of plain Eq. (2.54) that reaches all 21 points (the five per-segment
    runs, the taper's line, sinusoid and fetch) the total length never falls 1 % below 5 m; on the sinusoid and
    fetch runs, under both readings of alpha and both resolutions, no segment's length ||p_i|| ever falls below its
    initial value, the total length never below 5 m, and its largest fall from a running maximum is under 1 % of
    5 m: the tip's approaches to the base come from bending (the tip nears the base by metres while the arm keeps
    its length). Only the weighted least norm under the taper shortens the arm, on the ellipse and the reach, whose
    first points lie below the start (it spends the redundancy on the long upper segments)."""
    for scenario in REFERENCES + ("line_taper", "sinusoid_taper", "fetch_taper"):
        m = saved_runs[scenario]["metrics"]
        assert m["points_reached"] == M and m["redundancy"] == "least_norm"
        assert m["shortening_fraction"] < 0.005 and m["segment_shortening_max"] < 0.005, scenario
    for name in ("ellipse", "reach"):
        assert saved_runs[f"{name}_taper_wln"]["metrics"]["shortening_fraction"] > 0.02
    for scenario in ("sinusoid", "fetch", "sinusoid_taper", "fetch_taper", "sinusoid_taper_wln", "fetch_taper_wln"):
        a = saved_runs[scenario]["arrays"]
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
    lengths that increase from base to tip at the start equalize: on each taper run of Eq. (2.54) that reaches every
    point the relative elongation falls from base to tip and the smallest ratio of consecutive lengths ends within
    1 % of 1. The per-segment arm starts with equal lengths (ratio 1), and the weighted least norm lets the base
    segments fall far below their neighbours on the ellipse and the reach (ratio under 0.1)."""
    for name in ("line", "sinusoid", "fetch"):
        a = saved_runs[f"{name}_taper"]["arrays"]
        lengths = a["lengths"]
        assert np.all(np.diff(lengths[0]) > 0)                                   # increasing at the start
        growth = lengths[-1] / lengths[0]
        assert growth[0] > 5 and np.all(np.diff(growth) < 0)
        ratios = lengths[:, 1:] / lengths[:, :-1]
        assert 0.99 < ratios.min() < 1.001
    for name in REFERENCES:
        lengths = saved_runs[name]["arrays"]["lengths"]
        np.testing.assert_allclose(lengths[0], LENGTH / 20, rtol=1e-12)         # equal at the start
        assert (lengths[:, 1:] / lengths[:, :-1]).min() <= 1.0
    for name in ("ellipse", "reach"):
        assert saved_runs[f"{name}_taper_wln"]["metrics"]["length_ratio_min"] < 0.1


@pytest.mark.pipeline
def test_the_line_run_twists_little_under_every_reading(saved_runs):
    """Tracking the line, the segments twist (more than the 0.001-deg numerical floor) but the arm as a whole turns
    by under 10 deg about its axis under every reading: 1.6 deg per-segment, 0.37 deg under the taper with either
    resolution (the line is the one reference that needs little torsion: its chords run nearly straight); recomputed
    here from the saved torsion angles of the segments, not from the run's metric."""
    for scenario, low, high in (("line", 1.0, 2.0), ("line_taper", 0.3, 0.45), ("line_taper_wln", 0.3, 0.45)):
        a = saved_runs[scenario]["arrays"]
        total = np.degrees(np.abs(a["twist"].sum(axis=1))).max()                 # sum of the segments' torsions
        assert low < total < high < 10.0, (scenario, total)
        assert np.degrees(np.abs(a["twist"]).max()) > 1e-3
        assert total == pytest.approx(saved_runs[scenario]["metrics"]["total_twist_max_deg"], rel=1e-9)
