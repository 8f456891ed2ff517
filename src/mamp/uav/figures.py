"""Figures 3.56, 3.57, 3.59, 3.60 and the Lyapunov and failure-sweep figures, from saved results.

Each function takes saved results (scenario -> result) and returns the figure and a table
of exactly what it plots.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from mamp.repro.results import SimulationResult
from mamp.repro.style import (
    MARK_STYLE,
    NOT_REACHED,
    PALETTE,
    VIOLATION,
    Mark,
    data_limits,
    draw_failed_claims,
    draw_marks,
    equal_span_limits,
    failed_claim_marks,
    failure_circle,
    freeze_layout,
    goal_misses,
    heading_marker,
    mark_legend_handles,
    merge_close_labels,
    new_figure,
    padded_limits,
    pair_violations,
    place_clear_labels,
    place_labels,
    robot_colour,
    with_marks,
)

STUDY = "uav"
# the centre of the UAV formation: not a robot, so a colour outside the first robots' (UAV i is robot_colour(i - 1))
CENTRE_COLOUR = PALETTE[6]
RESIMULATION = "re-simulation, not Gazebo"    # Figs 3.59, 3.60: the double integrator, not the Gazebo run

SCENARIOS = ("matlab_1", "matlab_2", "gazebo_1", "gazebo_2")
# centroid errors below 1e-11 m are integration rounding (rtol 1e-11 on metre-sized states): drawn at this floor
CENTROID_FLOOR_M = 1e-11


SAFETY_DISTANCE_M = 0.1  # the safety distance chosen in the claims (about a Crazyflie 2.1's 92 mm size)
MARGIN = 0.05  # fraction of the data range added on each side of a data-driven axis limit


def _target_start(ax, result: SimulationResult) -> None:
    """The target's start: a black triangle pointing where the target leaves (its initial heading)."""
    start = result.arrays["target_pos"][0, :2]
    ax.plot(*start, color="k", ls="none", marker=heading_marker(result.arrays["target_theta"][0]), ms=9, zorder=5,
            label="target start (pointing along its heading)")


def _xy_panel(ax, result: SimulationResult) -> pd.DataFrame:
    """Target and UAV paths in the x-y plane; failures as small black circles."""
    t, pos, target = result.arrays["t"], result.arrays["pos"], result.arrays["target_pos"]
    ax.plot(target[:, 0], target[:, 1], color="k", lw=2.2, label="target (WMR)")
    _target_start(ax, result)
    frames = [pd.DataFrame({"agent": "target", "t_s": t, "x_m": target[:, 0], "y_m": target[:, 1]})]
    failed = {int(u) - 1: k for k, u in enumerate(result.arrays["failure_uavs"])}
    for i in range(pos.shape[1]):
        colour = robot_colour(i)
        ax.plot(pos[:, i, 0], pos[:, i, 1], color=colour, lw=1.1, label=f"UAV {i + 1}")
        ax.plot(*pos[0, i, :2], "s", color=colour, ms=5, mfc="none")
        if i not in failed:
            ax.plot(*pos[-1, i, :2], "o", color=colour, ms=5)
        frames.append(pd.DataFrame({"agent": f"uav_{i + 1}", "t_s": t, "x_m": pos[:, i, 0], "y_m": pos[:, i, 1]}))
    for i, k in failed.items():
        x, y = result.arrays["failure_positions"][k, :2]
        failure_circle(ax, x, y, f"UAV {i + 1} fails (t = {result.arrays['failure_times'][k]:g} s)")
    ax.plot([], [], "s", color="0.4", mfc="none", ms=5, label="start (ground)")
    ax.plot([], [], "o", color="0.4", ms=5, label="end")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return pd.concat(frames, ignore_index=True)


def _centroid_panel(ax, result: SimulationResult) -> pd.DataFrame:
    """The centroid of the flying UAVs (Eq. 3.129) against the target, from the end of take-off."""
    t, c, target = result.arrays["t"], result.arrays["centroid"], result.arrays["target_pos"]
    takeoff = result.metrics["takeoff_s"]
    keep = t >= takeoff
    ax.plot(target[:, 0], target[:, 1], color="k", lw=2.2, label="target (WMR), whole run")
    _target_start(ax, result)
    ax.plot(c[keep, 0], c[keep, 1], color=CENTRE_COLOUR, lw=1.3, ls="--",
            label=f"centre of the UAVs, from t = {takeoff:g} s")
    first = int(np.argmax(keep))
    ax.plot(*target[first, :2], "D", color="k", mfc="white", ms=6, zorder=6,
            label=f"target at t = {takeoff:g} s (take-off ends, tracking starts)")
    ax.plot(*c[first, :2], "D", color=CENTRE_COLOUR, mfc="white", ms=6, zorder=6, label=f"centre at t = {takeoff:g} s")
    for k, t_f in enumerate(result.arrays["failure_times"]):
        at = int(np.argmin(np.abs(t - t_f)))
        failure_circle(ax, *c[at, :2], f"failure, back within {result.metrics['reconvergence_tolerance_m'] * 100:g} cm "
                                        f"after {result.arrays['reconvergence_times'][k]:.1f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="best")
    return pd.DataFrame({"t_s": t, "target_x_m": target[:, 0], "target_y_m": target[:, 1],
                         "centroid_x_m": np.where(keep, c[:, 0], np.nan), "centroid_y_m": np.where(keep, c[:, 1], np.nan)})


def xy_figure(result: SimulationResult) -> tuple[Figure, pd.DataFrame]:
    fig, ax = new_figure(figsize=(7.4, 5.0))
    return fig, _xy_panel(ax, result)


def two_panel_figure(result: SimulationResult, scenario: str) -> tuple[Figure, pd.DataFrame]:
    """Figs 3.59 / 3.60 (Gazebo in the dissertation): our double-integrator re-simulation, said in both panels."""
    fig, (ax_a, ax_b) = new_figure(ncols=2, figsize=(11.0, 5.8))
    paths = _xy_panel(ax_a, result)
    centre = _centroid_panel(ax_b, result)
    ax_a.set_title(f"(a) target and UAV trajectories\n{RESIMULATION}", fontsize=9)
    ax_b.set_title(f"(b) target and centre of the UAV formation\n{RESIMULATION}", fontsize=9)
    _figure_legend(fig, [], ncol=4)      # under the panels: (b)'s legend sat on the centre's path
    marks = failed_claim_marks(STUDY, {scenario: result})
    draw_failed_claims(fig, marks)
    paths["panel"], centre["panel"] = "a", "b"
    return fig, with_marks(pd.concat([paths, centre], ignore_index=True), marks)


def fig_3_56(results) -> tuple[Figure, pd.DataFrame]:
    return xy_figure(results["matlab_1"])


def fig_3_57(results) -> tuple[Figure, pd.DataFrame]:
    return xy_figure(results["matlab_2"])


def fig_3_59(results) -> tuple[Figure, pd.DataFrame]:
    return two_panel_figure(results["gazebo_1"], "gazebo_1")


def fig_3_60(results) -> tuple[Figure, pd.DataFrame]:
    return two_panel_figure(results["gazebo_2"], "gazebo_2")


def fig_3_lyapunov(results) -> tuple[Figure, pd.DataFrame]:
    """H (Eq. 3.122) and the centroid error (Eq. 3.129) over time, failures marked."""
    fig, (ax_h, ax_c) = new_figure(ncols=2, figsize=(12.5, 4.0))
    frames = []
    for k, name in enumerate(SCENARIOS):
        r = results[name]
        t, h, c = r.arrays["t"], r.arrays["H"], r.arrays["centroid_error"]
        colour, dash = PALETTE[k], "-" if name.startswith("matlab") else "--"
        ax_h.plot(t, h, color=colour, ls=dash, label=name)
        keep = t >= r.metrics["takeoff_s"]
        ax_c.semilogy(t[keep], np.maximum(c[keep], CENTROID_FLOOR_M), color=colour, ls=dash, label=name)
        for t_f in r.arrays["failure_times"]:
            ax_h.axvline(t_f, color=colour, ls=":", lw=1)
            ax_c.axvline(t_f, color=colour, ls=":", lw=1)
        frames.append(pd.DataFrame({"scenario": name, "t_s": t, "H": h, "centroid_error_m": c,
                                    "centroid_error_plotted_m": np.where(keep, np.maximum(c, CENTROID_FLOOR_M), np.nan)}))
    tolerance = results[SCENARIOS[0]].metrics["reconvergence_tolerance_m"]
    ax_c.axhline(tolerance, color="0.4", ls=":", lw=1.2, label=f"reconvergence tolerance {100 * tolerance:g} cm")
    ax_c.axhline(CENTROID_FLOOR_M, color="0.6", ls="-", lw=0.8,
                 label=f"floor {CENTROID_FLOOR_M:g} m: smaller errors (rounding) drawn here")
    ax_h.set_xlabel("time t [s]")
    ax_h.set_ylabel("H (Eq. 3.122) [J with m = 1]")
    ax_h.set_yscale("log")
    ax_h.set_title("H during tracking; dotted: UAV failure", fontsize=9)
    ax_c.set_ylim(CENTROID_FLOOR_M / 3, None)
    ax_c.set_xlabel("time t [s]")
    ax_c.set_ylabel(r"centroid error $\|\frac{1}{N}\sum_i e_i\|$ [m]")
    ax_h.legend(fontsize=8)
    ax_c.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig, pd.concat(frames, ignore_index=True)


def sweep_table(results) -> pd.DataFrame:
    a = results["failure_sweep"].arrays
    columns = ("n_uavs", "failures", "seed", "failure_times_s", "reconvergence_max_s", "min_distance_m",
               "min_distance_after_first_failure_m", "distance_bound_m", "H_max_increase_rel", "velocity_error_final_mps")
    return pd.DataFrame({c: a[c] for c in columns})


def table_3_failure_sweep(results) -> pd.DataFrame:
    return sweep_table(results)


def fig_3_failure_sweep(results) -> tuple[Figure, pd.DataFrame]:
    """Reconvergence time and minimum distance against the number of failed UAVs."""
    table = sweep_table(results)
    fig, (ax_r, ax_d) = new_figure(ncols=2, figsize=(10.0, 4.0))
    for k, n in enumerate(sorted(set(table["n_uavs"]))):
        rows = table[table["n_uavs"] == n]
        # N side by side, and the seeds of one N a little apart, so that equal values stay visible
        jitter = (k - 1) * 0.12 + (rows["seed"] - rows["seed"].mean()) * 0.03
        ax_r.plot(rows["failures"] + jitter, rows["reconvergence_max_s"], "o", color=PALETTE[k], mfc="none",
                  label=f"N = {n}")
        ax_d.plot(rows["failures"] + jitter, rows["min_distance_m"], "o", color=PALETTE[k], mfc="none", label=f"N = {n}")
    ax_d.axhline(SAFETY_DISTANCE_M, color="k", ls="--", lw=1, label=f"safety distance {SAFETY_DISTANCE_M:g} m")
    ax_r.set_xlabel("number of failed UAVs")
    ax_r.set_ylabel("longest reconvergence of the centroid to 2 cm [s]")
    ax_d.set_xlabel("number of failed UAVs")
    ax_d.set_ylabel("minimum pairwise distance [m]")
    # from 0 (a time and a distance) to the data's maximum plus the margin, so no point sits on the edge
    ax_r.set_ylim(0.0, padded_limits(0.0, float(table["reconvergence_max_s"].max()), MARGIN)[1])
    ax_d.set_ylim(0.0, padded_limits(0.0, float(max(table["min_distance_m"].max(), SAFETY_DISTANCE_M)), MARGIN)[1])
    for ax in (ax_r, ax_d):
        ax.set_xticks(sorted(set(table["failures"])))
        ax.set_xlim(*padded_limits(float(table["failures"].min()) - 0.2, float(table["failures"].max()) + 0.2, MARGIN))
        ax.legend(fontsize=8, loc="lower right")
    return fig, table


# --------------------------------------------------------------------------- simulated counterparts of the experiments
#
# Figs 3.58 and 3.61-3.63 are Crazyflie experiments in the dissertation. The figures below draw the
# double-integrator simulation with the experiments' UAV counts, durations and failure time
# (scenarios exp_one_uav, exp_1, exp_2); they mark what the data flag: a pair of UAVs closer than
# the safety distance, a centre (or a lone UAV) that does not end within the reconvergence tolerance
# of the target, and the UAV failure with the caption's small black circle.

EXPERIMENT = "Simulated counterpart of an experiment, not the experiment"


def _counterpart(number: str) -> str:
    """What the figure is, in its image: Fig. 3.58 and 3.61-3.63 are Crazyflie experiments in the dissertation."""
    return f"simulated counterpart of Fig. {number} (an experiment)"


def _lifted_target(result: SimulationResult) -> np.ndarray:
    """The target raised to the flight altitude (what e_i is measured from, errata), (T, 3)."""
    target = np.array(result.arrays["target_pos"], float)
    target[:, 2] += _altitude(result)
    return target


def _altitude(result: SimulationResult) -> float:
    """Flight altitude above the target (the scenario's ``altitude_m``)."""
    return float(result.metrics["altitude_m"])


def experiment_marks(result: SimulationResult, panel: str = "") -> list[Mark]:
    """What went wrong, from the saved arrays: pairs closer than the safety distance (3-D, flying or
    failed) and a centre of the flying UAVs ending farther than the reconvergence tolerance from the
    raised target (a lone UAV is its own centre)."""
    a, m = result.arrays, result.metrics
    pos = np.asarray(a["pos"], float)
    marks = pair_violations(a["t"], pos, SAFETY_DISTANCE_M, names=[f"UAV {i + 1}" for i in range(pos.shape[1])],
                            panel=panel) if pos.shape[1] > 1 else []
    centre, target = np.asarray(a["centroid"][-1], float), _lifted_target(result)[-1]
    misses = goal_misses(centre[None, :2], target[None, :2], m["reconvergence_tolerance_m"], float(a["t"][-1]),
                         names=["centre" if pos.shape[1] > 1 else "UAV 1"], panel=panel)
    return marks + [dataclasses.replace(mk, label=f"{mk.who} {mk.value:.2f} m from the target at the end")
                    for mk in misses]


def _mark_handles(result: SimulationResult, marks: list[Mark]) -> list:
    """Legend entries of the marks drawn, in the words of this study (safety distance, target)."""
    tol = 100 * result.metrics["reconvergence_tolerance_m"]
    words = {VIOLATION: f"UAVs closer than {SAFETY_DISTANCE_M:g} m (worst sample; label: distance, time)",
             NOT_REACHED: f"ends farther than {tol:g} cm from the target (dotted: to it)"}
    handles = mark_legend_handles({mk.kind for mk in marks})
    for handle in handles:
        kind = next(k for k in words if handle.get_marker() == MARK_STYLE[k]["marker"])
        handle.set_label(words[kind])
    return handles


def _start_end_labels(ax, result: SimulationResult) -> list[tuple[tuple[float, float], str]]:
    """Where each agent starts and ends (Fig. 3.61's "start and end points ... are pointed out")."""
    a = result.arrays
    target, pos = a["target_pos"], a["pos"]
    anchors = [((float(target[0, 0]), float(target[0, 1])), "target start"),
               ((float(target[-1, 0]), float(target[-1, 1])), "target end")]
    for i in range(pos.shape[1]):
        anchors.append(((float(pos[0, i, 0]), float(pos[0, i, 1])), f"UAV {i + 1} start"))
        anchors.append(((float(pos[-1, i, 0]), float(pos[-1, i, 1])), f"UAV {i + 1} end"))
    return anchors


def _limits_from_paths(ax, frames: list[pd.DataFrame], xcol: str = "x_m", ycol: str = "y_m") -> None:
    """Equal-aspect x-y limits spanning every plotted point, with the shared margin."""
    x = np.concatenate([f[xcol].to_numpy(float) for f in frames])
    y = np.concatenate([f[ycol].to_numpy(float) for f in frames])
    (x0, x1, y0, y1), = equal_span_limits([(*data_limits(x, margin=MARGIN), *data_limits(y, margin=MARGIN))])
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")


def fig_3_58_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.58 (one UAV, 20 s) simulated: (a) positions against time, (b) the UAV's distance to the target."""
    r = results["exp_one_uav"]
    a, m = r.arrays, r.metrics
    t, uav, target = a["t"], a["pos"][:, 0, :], a["target_pos"]
    fig, (ax_p, ax_d) = new_figure(ncols=2, figsize=(11.5, 4.6))
    colour = robot_colour(0)      # UAV 1, as in every figure
    ax_p.plot(t, target[:, 0], color="k", lw=1.8, label="target x")
    ax_p.plot(t, target[:, 1], color="k", lw=1.8, ls="--", label="target y")
    ax_p.plot(t, uav[:, 0], color=colour, lw=1.2, label="UAV 1 x")
    ax_p.plot(t, uav[:, 1], color=colour, lw=1.2, ls="--", label="UAV 1 y")
    ax_p.plot(t, uav[:, 2], color=colour, lw=1.2, ls="-.", label="UAV 1 altitude z")
    horizontal = np.linalg.norm(uav[:, :2] - target[:, :2], axis=1)
    distance = np.linalg.norm(uav - target, axis=1)
    h = _altitude(r)
    ax_d.plot(t, distance, color=colour, lw=1.4, label="distance UAV 1 - target (3-D)")
    ax_d.plot(t, horizontal, color=colour, lw=1.2, ls="--", label="horizontal distance (x-y)")
    ax_d.axhline(h, color="0.4", ls=":", lw=1.1, label=f"flight altitude {h:g} m above the target (the distance kept)")
    for ax in (ax_p, ax_d):
        ax.axvline(m["takeoff_s"], color="0.6", lw=0.9, ls="-.", label=f"take-off ends ({m['takeoff_s']:g} s)")
        ax.set_xlabel("time t [s]")
        ax.set_xlim(float(t[0]), float(t[-1]))
    ax_p.set_ylabel("position [m]")
    ax_d.set_ylabel("distance [m]")
    ax_p.set_ylim(*data_limits(target[:, :2], uav, margin=MARGIN))
    ax_d.set_ylim(*data_limits(distance, horizontal, [0.0, h], margin=MARGIN))
    ax_p.set_title(f"(a) target and UAV positions\n{_counterpart('3.58')}", fontsize=9)
    ax_d.set_title(f"(b) how far the UAV is from the target\n{_counterpart('3.58')}", fontsize=9)
    marks = experiment_marks(r, panel="b")
    for mark in marks:            # in (b) a miss is drawn at the end time and the final horizontal distance
        if mark.kind == NOT_REACHED:
            ax_d.plot([float(t[-1])], [mark.value], zorder=6, **MARK_STYLE[NOT_REACHED])
    below = {"fontsize": 7, "loc": "upper center", "bbox_to_anchor": (0.5, -0.13), "ncol": 2}   # off the curves
    if marks:
        ax_d.legend(handles=[*ax_d.get_legend_handles_labels()[0], *_mark_handles(r, marks)], **below)
    else:
        ax_d.legend(**below)
    ax_p.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    data = pd.concat([pd.DataFrame({"panel": "a", "t_s": t, "target_x_m": target[:, 0], "target_y_m": target[:, 1],
                                    "uav_x_m": uav[:, 0], "uav_y_m": uav[:, 1], "uav_z_m": uav[:, 2]}),
                      pd.DataFrame({"panel": "b", "t_s": t, "distance_m": distance, "horizontal_distance_m": horizontal})],
                     ignore_index=True)
    marks = [Mark(x.kind, x.label, float(t[-1]), x.value, x.t_s, x.value, x.unit, x.who, x.panel) for x in marks]
    claims = failed_claim_marks(STUDY, {"exp_one_uav": r})
    draw_failed_claims(fig, claims)
    return fig, with_marks(data, marks + claims)


def _figure_legend(fig: Figure, extra: list, ncol: int = 3) -> None:
    """One legend under the panels for every labelled series of every panel (and the marks), each label once."""
    seen: dict[str, object] = {}
    for ax in fig.axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, handle)
        if ax.get_legend() is not None:
            ax.get_legend().remove()
    for handle in extra:
        seen.setdefault(handle.get_label(), handle)
    fig.legend(handles=list(seen.values()), labels=list(seen), loc="outside lower center", ncol=ncol, fontsize=7)


def _paths_panel(ax, result: SimulationResult, panel: str, labels: bool = False,
                 legend: bool = True) -> tuple[pd.DataFrame, list[Mark]]:
    """Target and UAV paths in the x-y plane (Figs 3.61-3.63 (a)), marks and limits from the data."""
    data = _xy_panel(ax, result)
    data["panel"] = panel
    marks = [mk for mk in experiment_marks(result, panel) if mk.kind == VIOLATION]
    pending = draw_marks(ax, marks)
    frames = [data, pd.DataFrame({"x_m": [mk.x for mk in marks], "y_m": [mk.y for mk in marks]})]
    _limits_from_paths(ax, frames)
    if labels:
        ax.plot(*result.arrays["target_pos"][-1, :2], "o", mfc="none", mec="k", mew=1.4, ms=10, zorder=4,
                label="target end (ring)")
        pending += _start_end_labels(ax, result)
    if legend:
        handles = ax.get_legend_handles_labels()[0] + _mark_handles(result, marks)
        ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax._pending_labels = pending
    return data, marks


def _centre_panel(ax, result: SimulationResult, panel: str) -> tuple[pd.DataFrame, list[Mark]]:
    """Target and centre of the flying UAVs (Figs 3.62b, 3.63b); a centre ending off the target is marked."""
    data = _centroid_panel(ax, result)
    data["panel"] = panel
    marks = [mk for mk in experiment_marks(result, panel) if mk.kind == NOT_REACHED]
    pending = draw_marks(ax, marks)
    frames = [data.rename(columns={"target_x_m": "x_m", "target_y_m": "y_m"}),
              data.rename(columns={"centroid_x_m": "x_m", "centroid_y_m": "y_m"})[["x_m", "y_m"]]]
    _limits_from_paths(ax, frames)
    ax._pending_labels = pending
    return data, marks


def _place_pending(fig: Figure) -> None:
    """Label the marks (and start/end points) once the layout is frozen, so no two labels overprint."""
    freeze_layout(fig)
    for ax in fig.axes:
        pending = getattr(ax, "_pending_labels", [])
        if pending:
            place_labels(ax, [p for p, _ in pending], [text for _, text in pending], fontsize=7)


LABEL_MERGE_PT = 14.0   # start/end labels whose points are closer than this (points) become one label


def _place_clear(fig: Figure, ax, result: SimulationResult) -> None:
    """Fig. 3.61's start/end (and mark) labels: merged where their points coincide, then placed clear of every
    drawn path (place_clear_labels), after the layout is frozen so that the placement holds when saved."""
    freeze_layout(fig)
    pending = getattr(ax, "_pending_labels", [])
    ax._pending_labels = []
    if not pending:
        return
    anchors = np.array([p for p, _ in pending], float)
    points = ax.transData.transform(anchors) * 72.0 / fig.dpi
    merged = merge_close_labels(points, [text for _, text in pending], LABEL_MERGE_PT)
    a = result.arrays
    drawn = [a["target_pos"][:, :2]] + [a["pos"][:, i, :2] for i in range(a["pos"].shape[1])]
    obstacles = np.vstack([np.vstack([line, (line[1:] + line[:-1]) / 2]) for line in drawn] + [anchors])
    place_clear_labels(ax, anchors[[k for k, _ in merged]], [text for _, text in merged], obstacles, fontsize=7)


def fig_3_61_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.61 (one UAV, 20 s) simulated: the x-y paths with the start and end points labelled, clear of the paths."""
    r = results["exp_one_uav"]
    fig, ax = new_figure(figsize=(8.6, 5.6))
    data, marks = _paths_panel(ax, r, "", labels=True)
    ax.set_title(f"{_counterpart('3.61')}: one UAV, {r.metrics['duration_s']:g} s", fontsize=9)
    miss = [mk for mk in experiment_marks(r) if mk.kind == NOT_REACHED]
    pending = ax._pending_labels + draw_marks(ax, miss)
    if miss:
        handles = ax.get_legend_handles_labels()[0] + _mark_handles(r, miss)
        ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax._pending_labels = pending
    claims = failed_claim_marks(STUDY, {"exp_one_uav": r})
    draw_failed_claims(fig, claims)
    _place_clear(fig, ax, r)
    return fig, with_marks(data, marks + miss + claims)


def fig_3_62_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.62 (three UAVs, 30 s) simulated: (a) target and UAV paths, (b) target and centre."""
    r = results["exp_1"]
    fig, (ax_a, ax_b) = new_figure(ncols=2, figsize=(10.5, 7.0))
    paths, marks_a = _paths_panel(ax_a, r, "a", legend=False)
    centre, marks_b = _centre_panel(ax_b, r, "b")
    ax_a.set_title(f"(a) target and UAV trajectories\n{_counterpart('3.62')}", fontsize=9)
    ax_b.set_title(f"(b) target and centre of the UAVs\n{_counterpart('3.62')}", fontsize=9)
    _figure_legend(fig, _mark_handles(r, marks_a + marks_b))
    claims = failed_claim_marks(STUDY, {"exp_1": r})
    draw_failed_claims(fig, claims)
    _place_pending(fig)
    return fig, with_marks(pd.concat([paths, centre], ignore_index=True), marks_a + marks_b + claims)


def _failure_arrow(ax, x: float, y: float) -> None:
    """Sec. 3.6.3: the failure "is indicated in Fig. 3.63 with black arrows": an arrow onto the circle at (x, y)."""
    ax.annotate("", (x, y), xytext=(-28, 22), textcoords="offset points", zorder=8,
                arrowprops={"arrowstyle": "-|>", "color": "k", "lw": 1.2, "shrinkB": 6})


def fig_3_63_sim(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.63 (four UAVs, 40 s, one fails) simulated: (a) paths, (b) centre, (c) centre-target distance."""
    r = results["exp_2"]
    a, m = r.arrays, r.metrics
    fig, (ax_a, ax_b, ax_c) = new_figure(ncols=3, figsize=(15.0, 6.0))
    paths, marks_a = _paths_panel(ax_a, r, "a", legend=False)
    centre, marks_b = _centre_panel(ax_b, r, "b")
    t, err = a["t"], a["centroid_error"]
    for k, t_f in enumerate(a["failure_times"]):
        _failure_arrow(ax_a, *a["failure_positions"][k, :2])
        _failure_arrow(ax_b, *a["centroid"][int(np.argmin(np.abs(t - t_f))), :2])
    keep = t >= m["takeoff_s"]
    ax_c.plot(t[keep], err[keep], color=CENTRE_COLOUR, lw=1.3, label="centre of the flying UAVs to the target")
    tol = m["reconvergence_tolerance_m"]
    ax_c.axhline(tol, color="0.4", ls=":", lw=1.1, label=f"reconvergence tolerance {100 * tol:g} cm")
    for k, t_f in enumerate(a["failure_times"]):
        ax_c.axvline(t_f, color="k", ls="--", lw=1.0,
                     label=f"UAV {a['failure_uavs'][k]} fails (t = {t_f:g} s); back within {100 * tol:g} cm "
                           f"after {a['reconvergence_times'][k]:.1f} s")
    ax_c.set_yscale("log")
    ax_c.set_box_aspect(1.0)                 # as tall as the equal-aspect panels (a) and (b)
    positive = err[keep][err[keep] > 0]
    ax_c.set_ylim(*(10 ** np.array(data_limits(np.log10(np.append(positive, tol)), margin=MARGIN))))
    ax_c.set_xlim(float(t[keep][0]), float(t[-1]))
    ax_c.set_xlabel("time t [s]")
    ax_c.set_ylabel("distance centre - target [m] (log)")

    ax_a.set_title(f"(a) target and UAV trajectories\n{_counterpart('3.63')}", fontsize=9)
    ax_b.set_title(f"(b) target and centre of the flying UAVs\n{_counterpart('3.63')}", fontsize=9)
    ax_c.set_title(f"(c) distance of the centre from the target (added)\n{_counterpart('3.63')}", fontsize=9)
    _figure_legend(fig, _mark_handles(r, marks_a + marks_b), ncol=4)
    claims = failed_claim_marks(STUDY, {"exp_2": r})
    draw_failed_claims(fig, claims)
    _place_pending(fig)
    distance = pd.DataFrame({"panel": "c", "t_s": t[keep], "centroid_error_m": err[keep]})
    return fig, with_marks(pd.concat([paths, centre, distance], ignore_index=True), marks_a + marks_b + claims)
