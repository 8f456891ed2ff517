"""Figures and tables of Sec. 3.3 from saved results (no solver runs here)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from mamp.repro import paths
from mamp.repro.results import SimulationResult, load_result
from mamp.repro.style import (
    NOT_REACHED,
    MARK_STYLE,
    NOTE,
    PALETTE,
    STALL,
    Mark,
    agent_names,
    data_limits,
    draw_marks,
    draw_note,
    equal_span_limits,
    freeze_layout,
    goal_misses,
    mark_legend_handles,
    merge_close_labels,
    new_figure,
    pair_violations,
    place_labels,
    robot_colour,
    set_data_limits,
    stall_onset,
    stalls,
    with_marks,
)

SNAPSHOT_FRACTIONS = (0.0, 0.15, 0.3, 0.5, 1.0)
LIMIT_MARGIN = 0.04              # axis limits: the data's span plus 4 % on each side (chosen)
VIOLATION_TOLERANCE_M = 0.01     # pairs marked when closer than d_min - 1 cm: the integration tolerance of the
                                 # min-distance claims (Euler prediction vs exact plant, 6 mm per pair at Ts = 0.1 s)
STALL_PROGRESS_M = 0.02          # a stall: the robot gets no more than 2 cm closer to its goal until the end ...
STALL_MIN_DURATION_S = 2.0       # ... for at least 2 s (chosen; odometry noise moves a stopped robot by ~1 cm)
TIME_LABEL_MIN_PT = 14.0         # time labels closer than this (points) are merged into one


def _colour(i: int) -> str:
    return robot_colour(i)       # robot i: the one robot palette of mamp.repro.style (same colours as before)


def failure_marks(result: SimulationResult, panel: str = "") -> list[Mark]:
    """What went wrong in a pose run, from its saved arrays: robots outside the goal tolerance at the end,
    where their final stall starts, and pairs closer than d_min - VIOLATION_TOLERANCE_M (worst sample)."""
    a, m = result.arrays, result.metrics
    states, goals, t = a["states"], a["goals"], a["t"]
    tol = m["goal_position_tolerance_m"]
    distance = np.linalg.norm(states[:, :, :2] - goals[None, :, :2], axis=2)
    marks = goal_misses(states[-1, :, :2], goals[:, :2], tol, float(t[-1]), panel=panel)
    marks += stalls(t, distance, STALL_MIN_DURATION_S, STALL_PROGRESS_M, tol, xy=states[:, :, :2], panel=panel)
    if states.shape[1] > 1:
        marks += pair_violations(t, states[:, :, :2], m["d_min_m"], VIOLATION_TOLERANCE_M, panel=panel)
    return marks


def _miss_labels(marks: list[Mark]) -> list[tuple[tuple[float, float], str]]:
    """Labels of the drawn marks: a robot's miss label names where its stall started (the stall marker has none)."""
    onset = {m.who: m.t_s for m in marks if m.kind == STALL}
    out = []
    for m in marks:
        if m.kind == STALL or m.kind == NOTE:
            continue
        text = m.label + (f"\nstalled from {onset[m.who]:.1f} s" if m.kind == NOT_REACHED and m.who in onset else "")
        out.append(((m.x, m.y), text))
    return out


def outcome_line(result: SimulationResult, marks: list[Mark]) -> str:
    """One line stating the run's outcome: who ends outside the goal tolerance, and the closest pair."""
    m = result.metrics
    n, tol = m["n_robots"], m["goal_position_tolerance_m"]
    missed = [k for k in marks if k.kind == NOT_REACHED]
    if missed:
        line = f"{len(missed)} of {n} end outside {tol:g} m of their goal"
    else:
        line = f"all {n} within {tol:g} m of goal (max {m['max_final_position_error_m']:.3f} m)"
    if not m["stop_test_met"]:
        line += "; stop test never met"
    if n > 1:
        gap = m["min_pairwise_distance_m"] - m["d_min_m"]
        bad = sum(k.kind == "violation" for k in marks)
        line += (f"; {bad} pair(s) below d_min - {100 * VIOLATION_TOLERANCE_M:g} cm" if bad
                 else f"; closest pair d_min {'-' if gap < 0 else '+'} {100 * abs(gap):.1f} cm")
    return line


def snapshots(result: SimulationResult, title: str) -> tuple[Figure, pd.DataFrame]:
    """Figs 3.24-3.29: trajectories dashed, robots at several times, goal positions (circles) and headings (arrows),
    with what went wrong marked where it happened (:func:`failure_marks`)."""
    a, m = result.arrays, result.metrics
    states, goals, t = a["states"], a["goals"], a["t"]
    d_min = m["d_min_m"]
    r = d_min / 2
    arrow_tips = goals[:, :2] + 0.25 * np.column_stack([np.cos(goals[:, 2]), np.sin(goals[:, 2])])
    xlim = data_limits(states[..., 0] - r, states[..., 0] + r, goals[:, 0], arrow_tips[:, 0], margin=LIMIT_MARGIN)
    ylim = data_limits(states[..., 1] - r, states[..., 1] + r, goals[:, 1], arrow_tips[:, 1], margin=LIMIT_MARGIN)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    marks = failure_marks(result)
    rows = 2 + len({k.kind for k in marks})                          # lines of the legend below the robots'
    fig, ax = new_figure(figsize=(6.4, 2.2 + 0.2 * rows + 4.9 * min(max(aspect, 0.5), 1.4)))
    idx = sorted({int(round(f * (len(t) - 1))) for f in SNAPSHOT_FRACTIONS})
    for i in range(states.shape[1]):
        c = _colour(i)
        ax.plot(states[:, i, 0], states[:, i, 1], "--", color=c, lw=1.2, label=f"R#{i + 1}")
        ax.plot(*goals[i, :2], "o", mfc="none", mec=c, ms=12, mew=1.5)
        ax.annotate("", goals[i, :2] + 0.25 * np.array([np.cos(goals[i, 2]), np.sin(goals[i, 2])]), goals[i, :2],
                    arrowprops={"arrowstyle": "->", "color": c, "lw": 1.5})
        for n, k in enumerate(idx):
            x, y, th = states[k, i]
            alpha = 0.25 + 0.75 * n / max(len(idx) - 1, 1)
            ax.add_patch(Circle((x, y), d_min / 2, fill=False, ec=c, alpha=alpha, lw=0.8))
            ax.plot([x, x + 0.12 * np.cos(th)], [y, y + 0.12 * np.sin(th)], color=c, alpha=alpha, lw=1.2)
    draw_marks(ax, marks, labels=False)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.plot([], [], "o", mfc="none", mec="k", label="goal position (arrow: heading)")
    ax.plot([], [], color="0.4", lw=0.8, label=r"robot at snapshot times (circle: $d_{min}/2$), faint to solid: "
            + ", ".join(f"{t[k]:.1f}" for k in idx) + " s (grey labels on R#1)")
    handles, names = ax.get_legend_handles_labels()
    extra = mark_legend_handles({k.kind for k in marks})
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}\nTs = {m['ts_s']:g} s, Np = {m['horizon']}, d_min = {d_min:g} m\n"
                 f"{outcome_line(result, marks)}", fontsize=8.5)
    n = states.shape[1]
    ax.legend(handles[:n], names[:n], fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=min(n, 6))
    fig.legend(handles[n:] + extra, names[n:] + [h.get_label() for h in extra], fontsize=7,
               loc="outside lower center", ncol=1)
    # labels: failures first (they get the free places), then the snapshot times of R#1, merged where they coincide
    freeze_layout(fig)
    times_px = ax.transData.transform(states[idx, 0, :2]) * 72.0 / fig.dpi
    times = [(tuple(states[idx[j], 0, :2]), text)
             for j, text in merge_close_labels(times_px, [f"{t[k]:.1f} s" for k in idx], TIME_LABEL_MIN_PT)]
    labels = _miss_labels(marks) + times
    place_labels(ax, [p for p, _ in labels], [s for _, s in labels],
                 colours=["k"] * (len(labels) - len(times)) + ["0.35"] * len(times))
    data = with_marks(trajectory_frame(result), marks + [Mark(NOTE, outcome_line(result, marks))])
    return fig, data


def trajectory_frame(result: SimulationResult) -> pd.DataFrame:
    states, t = result.arrays["states"], result.arrays["t"]
    m = states.shape[1]
    return pd.DataFrame({"t_s": np.repeat(t, m), "robot": np.tile(np.arange(1, m + 1), len(t)),
                         "x_m": states[:, :, 0].ravel(), "y_m": states[:, :, 1].ravel(),
                         "theta_rad": states[:, :, 2].ravel()})


def velocities(result: SimulationResult, which: int, title: str) -> tuple[Figure, pd.DataFrame]:
    """Figs 3.30-3.41: the optimal (applied) linear (which = 0) or angular (1) velocities over time, with a
    vertical line where a robot that ends outside its goal tolerance starts its final stall."""
    u, t, m = result.arrays["inputs"], result.arrays["t"][:-1], result.metrics
    bound = m["v_max_mps"] if which == 0 else m["w_max_radps"]
    fig, ax = new_figure(figsize=(7.4, 4.2))
    for i in range(u.shape[1]):
        ax.step(t, u[:, i, which], where="post", color=_colour(i), lw=1.1, label=f"R#{i + 1}")
    for sign in (-1, 1):
        ax.axhline(sign * bound, color="k", ls=":", lw=0.8, label="bound" if sign > 0 else None)
    marks = [mk for mk in failure_marks(result) if mk.kind == STALL]
    for mk in marks:
        i = int(mk.who[2:]) - 1
        k = min(int(np.searchsorted(t, mk.t_s)), len(t) - 1)
        ax.axvline(mk.t_s, color=_colour(i), ls=(0, (5, 2, 1, 2)), lw=1.2,
                   label=f"{mk.who}: final stall from {mk.t_s:.1f} s ({mk.value:.2f} m from goal)")
        ax.plot([mk.t_s], [u[k, i, which]], **MARK_STYLE[STALL], zorder=6)
    marks = [Mark(mk.kind, mk.label, mk.t_s, float(u[min(int(np.searchsorted(t, mk.t_s)), len(t) - 1),
                                                     int(mk.who[2:]) - 1, which]),
                  mk.t_s, mk.value, mk.unit, mk.who) for mk in marks]
    set_data_limits(ax, [t], [u[:, :, which], [-bound, bound]], LIMIT_MARGIN)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("linear velocity v [m/s]" if which == 0 else "angular velocity w [rad/s]")
    missed = int(np.sum(result.arrays["position_error"][-1] > m["goal_position_tolerance_m"]))
    ax.set_title(title + (f"\n{missed} robot(s) end outside {m['goal_position_tolerance_m']:g} m of their goal; "
                          f"dash-dot: final stall (< {100 * STALL_PROGRESS_M:g} cm closer after)"
                          if marks else ""), fontsize=9)
    handles, labels = ax.get_legend_handles_labels()
    if marks:
        extra = mark_legend_handles({STALL})
        handles, labels = handles + extra, labels + [h.get_label() for h in extra]
    ax.legend(handles, labels, fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    name = "v_mps" if which == 0 else "w_radps"
    data = pd.DataFrame({"t_s": np.repeat(t, u.shape[1]), "robot": np.tile(np.arange(1, u.shape[1] + 1), len(t)),
                         name: u[:, :, which].ravel()})
    return fig, with_marks(data, marks)


def _snap(scenario: str, title: str):
    return lambda results: snapshots(results[scenario], title)


def _vel(scenario: str, which: int, title: str):
    return lambda results: velocities(results[scenario], which, title)


DEADLOCKS = ("deadlock1", "deadlock2", "deadlock3")


def _deadlock_note(long: SimulationResult, short: SimulationResult) -> str:
    """What a deadlock panel shows, in words: which horizon stalls, or that neither does."""
    ml, ms = long.metrics, short.metrics
    if ml["all_reached"] and ms["all_reached"]:
        return (f"no deadlock in these runs: Np = {ms['horizon']} also reaches every goal\n"
                f"(in {ms['time_to_goal_s']:.1f} s, Np = {ml['horizon']}: {ml['time_to_goal_s']:.1f} s)")
    parts = [f"Np = {r['horizon']}: {'reached' if r['all_reached'] else 'deadlock'}" for r in (ml, ms)]
    return "; ".join(parts)


def fig_3_42(results) -> tuple[Figure, pd.DataFrame]:
    """Fig. 3.42 as scenarios: each deadlock type with an adequate (solid) and a too short (dashed) horizon;
    robots left outside their goal tolerance are marked with their distance, and a panel without deadlock says so."""
    fig, axes = new_figure(ncols=3, figsize=(12.5, 5.0))
    frames, marks, pending, spans = [], [], [], []
    n_max = 0
    for ax, name in zip(axes, DEADLOCKS):
        xs, ys = [], []
        for variant, ls, end in ((name, "-", "o"), (f"{name}_short", "--", "s")):
            r = results[variant]
            s, g = r.arrays["states"], r.arrays["goals"]
            n_max = max(n_max, s.shape[1])
            for i in range(s.shape[1]):
                ax.plot(s[:, i, 0], s[:, i, 1], ls, color=_colour(i), lw=1.2)
                ax.plot(*s[-1, i, :2], end, color=_colour(i), ms=5)
                ax.plot(*g[i, :2], "o", mfc="none", mec=_colour(i), ms=11)
            xs += [s[..., 0], g[:, 0]]
            ys += [s[..., 1], g[:, 1]]
            frames.append(trajectory_frame(r).assign(scenario=variant))
            found = [mk for mk in failure_marks(r, panel=variant) if mk.kind != STALL]
            for mk in found:
                mk_label = f"Np = {r.metrics['horizon']}: {mk.label}"
                marks.append(Mark(mk.kind, mk_label, mk.x, mk.y, mk.t_s, mk.value, mk.unit, mk.who, mk.panel,
                                  mk.segment))
            pending.append((ax, draw_marks(ax, marks[len(marks) - len(found):])))
        long, short = results[name], results[f"{name}_short"]
        note = _deadlock_note(long, short)
        if long.metrics["all_reached"] and short.metrics["all_reached"]:
            marks.append(Mark(NOTE, note.replace("\n", " "), panel=name))
        draw_note(ax, note)
        ax.set_title(f"type {name[-1]}", fontsize=9)
        ax.set_aspect("equal", adjustable="box")
        y0, y1 = data_limits(*ys, margin=LIMIT_MARGIN)
        spans.append((*data_limits(*xs, margin=LIMIT_MARGIN), y0, y1 + 0.25 * (y1 - y0)))  # room for the note
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    _set_panel_limits(axes, spans)
    handles = [Line2D([], [], color=_colour(i), lw=1.6, label=f"R#{i + 1}") for i in range(n_max)]
    handles += [Line2D([], [], color="k", ls="-", marker="o", ms=5, label=f"Np = {results[DEADLOCKS[0]].metrics['horizon']} (adequate horizon), end: dot"),
                Line2D([], [], color="k", ls="--", marker="s", ms=5,
                       label=f"Np = {results[DEADLOCKS[0] + '_short'].metrics['horizon']} (too short), end: square"),
                Line2D([], [], ls="none", marker="o", mfc="none", mec="k", ms=11, label="goal position")]
    return _finish(fig, handles, marks, pending, frames, ncol=4)


def _set_panel_limits(axes, spans) -> None:
    """Equal-aspect panels on one scale (the spans are each panel's data limits with the margin)."""
    for ax, (x0, x1, y0, y1) in zip(axes, equal_span_limits(spans)):
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)


def _finish(fig, handles, marks, pending, frames, ncol: int):
    """Shared legend (series plus every kind of mark drawn), labels placed after the layout is fixed, and the
    plotted data with the marks recorded."""
    handles = handles + mark_legend_handles({mk.kind for mk in marks})
    fig.legend(handles=handles, fontsize=8, loc="outside lower center", ncol=ncol)
    freeze_layout(fig)
    for ax, labels in pending:
        place_labels(ax, [p for p, _ in labels], [t for _, t in labels], fontsize=7)
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


PLATEAU = ("sc1_sim", "sc2_sim", "sc3_sim")


PLATEAU_PROGRESS = 0.005          # the error "plateaus" when it falls by less than this (-) over the rest of the run


def fig_3_plateau(results) -> tuple[Figure, pd.DataFrame]:
    """The full-state error ||X - X_ref|| of Algorithm 1 over time, with each scenario's stop test delta.

    One legend entry per line; delta lines of equal value are drawn with interleaved dashes so both
    colours show. A run whose error never falls below its delta is marked where its plateau starts
    (no fall by PLATEAU_PROGRESS until the end) and at its end with the final error.
    """
    fig, ax = new_figure(figsize=(7.6, 4.4))
    frames, marks, ys, ts = [], [], [], []
    deltas = [results[name].metrics["stop_state_norm"] for name in PLATEAU]
    for k, name in enumerate(PLATEAU):
        r = results[name]
        t, e = r.arrays["t"], r.arrays["state_error_norm"]
        delta = r.metrics["stop_state_norm"]
        ax.semilogy(t, e, color=_colour(k), label=f"{name}: $\\|X - X_{{ref}}\\|$")
        same = [j for j, d in enumerate(deltas) if np.isclose(d, delta)]
        dash = 4.0 * len(same)
        ax.axhline(delta, color=_colour(k), lw=1.6, ls=(4.0 * same.index(k), (4.0, dash - 4.0 + 1e-9)) if len(same) > 1
                   else (0, (1.5, 1.5)), label=f"{name}: stop test $\\delta$ = {delta:g}")
        ys += [e, [delta]]
        ts.append(t)
        frames.append(pd.DataFrame({"scenario": name, "t_s": t, "state_error_norm": e, "stop_state_norm": delta}))
        if not r.metrics["stop_test_met"]:
            onset = stall_onset(t, e, STALL_MIN_DURATION_S, PLATEAU_PROGRESS, delta)
            if onset is not None:
                marks.append(Mark(STALL, f"{name}: plateau from {t[onset]:.1f} s", float(t[onset]),
                                  float(e[onset]), float(t[onset]), float(e[onset]), "-", name, name))
            marks.append(Mark(NOT_REACHED, f"{name}: final {e[-1]:.3f} > delta {delta:g}",
                              float(t[-1]), float(e[-1]), float(t[-1]), float(e[-1]), "-", name, name))
    labels = draw_marks(ax, marks)
    set_data_limits(ax, ts, ys, LIMIT_MARGIN, log_y=True)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(r"$\|X - X_{ref}\|$ [-]")
    handles, names = ax.get_legend_handles_labels()
    extra = [Line2D([], [], label="plateau starts (falls < " + f"{PLATEAU_PROGRESS:g} after)", **MARK_STYLE[STALL]),
             Line2D([], [], label="stop test never met (end of run)", **MARK_STYLE[NOT_REACHED])]
    extra = [h for h, kind in zip(extra, (STALL, NOT_REACHED)) if any(mk.kind == kind for mk in marks)]
    ax.legend(handles + extra, names + [h.get_label() for h in extra], fontsize=7.5, loc="upper left",
              bbox_to_anchor=(1.01, 1.0))
    freeze_layout(fig)
    place_labels(ax, [p for p, _ in labels], [text for _, text in labels], fontsize=7)
    return fig, with_marks(pd.concat(frames, ignore_index=True), marks)


SMALL = ("m1", "m2", "m3")


def fig_3_small(results) -> tuple[Figure, pd.DataFrame]:
    """The m = 1, 2, 3 runs (shown only in videos): trajectories and goals, robots that stop short marked."""
    fig, axes = new_figure(ncols=3, figsize=(12.5, 5.0))
    frames, marks, pending, spans = [], [], [], []
    for ax, name in zip(axes, SMALL):
        r = results[name]
        s, g = r.arrays["states"], r.arrays["goals"]
        for i in range(s.shape[1]):
            ax.plot(s[:, i, 0], s[:, i, 1], "--", color=_colour(i), lw=1.2, label=f"R#{i + 1}")
            ax.plot(*s[-1, i, :2], "o", color=_colour(i), ms=4)
            ax.plot(*g[i, :2], "o", mfc="none", mec=_colour(i), ms=11)
            ax.annotate("", g[i, :2] + 0.25 * np.array([np.cos(g[i, 2]), np.sin(g[i, 2])]), g[i, :2],
                        arrowprops={"arrowstyle": "->", "color": _colour(i)})
        found = [mk for mk in failure_marks(r, panel=name) if mk.kind != STALL]
        marks += found
        pending.append((ax, draw_marks(ax, found)))
        tips = g[:, :2] + 0.25 * np.column_stack([np.cos(g[:, 2]), np.sin(g[:, 2])])
        ax.set_title(f"m = {s.shape[1]}: max final position error {r.metrics['max_final_position_error_m']:.3f} m "
                     f"(tolerance {r.metrics['goal_position_tolerance_m']:g} m)", fontsize=8)
        y0, y1 = data_limits(s[..., 1], g[:, 1], tips[:, 1], margin=LIMIT_MARGIN)
        spans.append((*data_limits(s[..., 0], g[:, 0], tips[:, 0], margin=LIMIT_MARGIN), y0, y1))
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        frames.append(trajectory_frame(r).assign(scenario=name))
    _set_panel_limits(axes, spans)
    n_max = max(results[name].arrays["states"].shape[1] for name in SMALL)
    handles = [Line2D([], [], color=_colour(i), ls="--", lw=1.2, label=f"R#{i + 1} path") for i in range(n_max)]
    handles += [Line2D([], [], ls="none", marker="o", color="k", ms=4, label="final position"),
                Line2D([], [], ls="none", marker="o", mfc="none", mec="k", ms=11, label="goal position (arrow: heading)")]
    return _finish(fig, handles, marks, pending, frames, ncol=3)


def _timing_table(result: SimulationResult) -> pd.DataFrame:
    a = result.arrays
    columns = [str(c) for c in a["table_columns"]]
    return pd.DataFrame({c: a[f"table_{i}"] for i, c in enumerate(columns)})


def fig_3_timing(results) -> tuple[Figure, pd.DataFrame]:
    """Per-step solve time of every configuration of the timing benchmark, with Ts / 2 and Ts / 20."""
    r = results["timing"]
    table = _timing_table(r)
    names = list(dict.fromkeys(table["scenario"]))
    configurations = list(dict.fromkeys(table["configuration"]))
    fig, axes = new_figure(ncols=len(names), figsize=(4.0 * len(names), 3.8))
    axes = np.atleast_1d(axes)
    frames = []
    for ax, name in zip(axes, names):
        ts = float(table.loc[table["scenario"] == name, "Ts [s]"].iloc[0])
        for k, solver in enumerate(configurations):
            times = r.arrays[f"{name}_{solver}_solve_time_s"] * 1e3
            ax.semilogy(np.arange(len(times)), times, ".", ms=3, color=_colour(k), label=solver)
            frames.append(pd.DataFrame({"scenario": name, "configuration": solver, "step": np.arange(len(times)),
                                        "solve_time_ms": times}))
        ax.axhline(ts / 2 * 1e3, color="k", ls="--", lw=1, label="Ts / 2")
        ax.axhline(ts / 20 * 1e3, color="k", ls=":", lw=1, label="Ts / 20")
        ax.set_xlabel("step k")
        ax.set_ylabel("solve time [ms]")
        ax.set_title(name, fontsize=9)
        ax.legend(fontsize=7, markerscale=3)
    return fig, pd.concat(frames, ignore_index=True)


def _scale_cases(results) -> pd.DataFrame:
    """The scale sweep's cases (one row per layout, m, seed, configuration)."""
    a = results["scale"].arrays
    frame = pd.DataFrame({k: a[k] for k in a})
    if "layout" not in frame:
        frame["layout"] = "random"
    return frame


SCALE_LEVELS = ((1.0, "-", "Ts"), (0.5, "--", "Ts / 2 (p99 target)"), (0.1, ":", "Ts / 10 (median target)"))
SCALE_SERIES = (("median_s", "o-", "median (worst seed)"), ("p99_s", "s--", "p99 (worst seed)"),
                ("max_s", "^:", "max"))


def fig_3_scale(results) -> tuple[Figure, pd.DataFrame]:
    """Solve time per step against m (log axis), one panel per layout: every configuration's worst-seed median
    and p99 and its max, with Ts, Ts / 2 and Ts / 10; a cross marks each unsuccessful case at its median."""
    cases = _scale_cases(results)
    metrics = results["scale"].metrics
    ts = float(metrics["ts_s"])
    layouts = list(dict.fromkeys(cases["layout"]))
    configurations = list(dict.fromkeys(cases["configuration"]))
    fig, axes = new_figure(ncols=len(layouts), figsize=(5.0 * len(layouts), 5.2), sharey=True)
    axes = np.atleast_1d(axes)
    colours = dict(zip(configurations, (PALETTE[0], PALETTE[2], PALETTE[3], PALETTE[4], PALETTE[5], PALETTE[9])))
    rows = []
    for ax, layout in zip(axes, layouts):
        part = cases[cases["layout"] == layout]
        for name in configurations:
            by_m = part[part["configuration"] == name].groupby("m")
            for key, style, label in SCALE_SERIES:
                series = by_m[key].max() * 1e3
                ax.semilogy(series.index, series.values, style, color=colours[name], ms=4, lw=1.2,
                            label=f"{name}: {label}")
                rows += [{"layout": layout, "configuration": name, "series": key, "m": int(m), "ms": float(v),
                          "seeds": int(by_m.size()[m])} for m, v in series.items()]
        bad = part[~part["success"].astype(bool)]
        ax.plot(bad["m"], bad["median_s"] * 1e3, "x", color="k", ms=8, mew=1.6, ls="none",
                label="case not successful (at its median)")
        rows += [{"layout": layout, "configuration": c, "series": "not successful", "m": int(m), "ms": 1e3 * v,
                  "seeds": 1} for c, m, v in zip(bad["configuration"], bad["m"], bad["median_s"])]
        for fraction, style, label in SCALE_LEVELS:
            ax.axhline(fraction * ts * 1e3, color="0.3", ls=style, lw=0.9, label=f"{label} = {fraction * ts * 1e3:g} ms")
        if part["m"].max() > metrics["target_max_robots"]:
            ax.axvspan(metrics["target_max_robots"] + 0.5, part["m"].max() + 0.5, color="0.9", zorder=0,
                       label=f"m > {metrics['target_max_robots']}: reported only")
        ax.set_xlabel("number of robots m")
        ax.set_title(f"{layout} swaps", fontsize=9)
    axes[0].set_ylabel("solve time per step after the first [ms]")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.suptitle(f"Ts = {ts:g} s; tuned: CPU cap {metrics['cpu_cap_s']:g} s (timed-out steps sit at the cap); wall "
                 f"time per step, the machine's load included.\nNot successful: a robot > "
                 f"{metrics['goal_position_tolerance_m']:g} m off its goal, a failed step, or a pair closer than d_min - "
                 f"{100 * metrics['collision_tolerance_m']:g} cm between samples", fontsize=8)
    fig.legend(handles, labels, fontsize=7, loc="outside lower center", ncol=4)
    return fig, pd.DataFrame(rows)


def _verdict(ratio: float, bound: float, strict: bool = False) -> str:
    """'met' or 'missed x<ratio / bound>' for a measured ratio to Ts against the target's bound."""
    ok = ratio < bound if strict else ratio <= bound
    return "met" if ok else f"missed x{ratio / bound:.3g}"


def table_3_scale(results) -> pd.DataFrame:
    """Per layout, m and configuration: the worst seed's median, p99 and max over Ts with the verdict of each
    target (met, or missed by the ratio to its bound), success and collisions between samples over the seeds,
    and what explains a miss (timed-out, rescued, failed steps; final offset; closest pair between samples)."""
    cases = _scale_cases(results)
    metrics = results["scale"].metrics
    ts, judged_max = float(metrics["ts_s"]), int(metrics["target_max_robots"])
    order = {name: i for i, name in enumerate(dict.fromkeys(cases["configuration"]))}
    layout_order = {name: i for i, name in enumerate(dict.fromkeys(cases["layout"]))}   # the run order
    rows = []
    for (layout, m, name), g in cases.groupby(["layout", "m", "configuration"], sort=False):
        median, p99, worst = (float(g[k].max()) / ts for k in ("median_s", "p99_s", "max_s"))
        judged = m <= judged_max
        reported = "reported only"
        rows.append({
            "layout": layout, "m": int(m), "configuration": name, "seeds": int(len(g)),
            "median [ms]": 1e3 * float(g["median_s"].max()), "p99 [ms]": 1e3 * float(g["p99_s"].max()),
            "max [ms]": 1e3 * float(g["max_s"].max()),
            "median / Ts": median, "median <= Ts/10": _verdict(median, 0.1) if judged else reported,
            "p99 / Ts": p99, "p99 <= Ts/2": _verdict(p99, 0.5) if judged else reported,
            "max / Ts": worst, "max < Ts": _verdict(worst, 1.0, strict=True) if judged else reported,
            "successful (seeds)": f"{int(g['success'].sum())}/{len(g)}",
            "all reached (seeds)": f"{int(g['all_reached'].sum())}/{len(g)}",
            "max final pos. error [m]": float(g["max_final_position_error_m"].max()),
            "collisions (seeds)": int(g["collision"].sum()),
            "min distance between samples [m]": float(g["min_distance_continuous_m"].min()),
            "failed steps (worst seed)": int(g["failures"].max()), "timeouts (sum)": int(g["timeouts"].sum()),
            "rescued steps (sum)": int(g["rescued_steps"].sum()),
            "first solve [ms] (max)": 1e3 * float(g["first_s"].max()),
            "_order": (layout_order[layout], int(m), order[name]),
        })
    frame = pd.DataFrame(rows).sort_values("_order", key=lambda c: c.map(lambda o: o)).drop(columns="_order")
    return frame.reset_index(drop=True)


TABLE_3_1 = ("sc1_sim", "sc2_sim", "sc3_sim", "sc1_exp", "sc2_exp", "sc3_exp")


def table_3_1(results) -> pd.DataFrame:
    """Table 3.1 with the parameters as used and the measured outcomes. No solve times: these runs share the
    machine in the workflow; the times measured alone are tables/nmpc_timing (the same scenarios, timed)."""
    rows = []
    for name in TABLE_3_1:
        m = results[name].metrics
        rows.append({
            "scenario": name, "m": m["n_robots"], "Ts [s]": m["ts_s"], "Np": m["horizon"], "d_min [m]": m["d_min_m"],
            "v_max [m/s]": m["v_max_mps"], "w_max [rad/s]": m["w_max_radps"], "all reached": m["all_reached"],
            "time to goal [s]": m["time_to_goal_s"], "max final pos. error [m]": m["max_final_position_error_m"],
            "final ||X - X_ref||": m["final_state_error_norm"], "stop test met": m["stop_test_met"],
            "min distance [m]": m["min_pairwise_distance_m"], "failures": m["failures"], "steps": m["steps"],
        })
    return pd.DataFrame(rows)


AUTHOR = ("author_fourth", "author_fifth", "author_sixth", "author_fourth_np25", "author_fifth_sc2")
# what each default switch of the replays (mamp.nmpc_pose.author) changes, for the table's reader
AUTHOR_DEFECTS = ("rows on X(0)..X(N-1): a measured pair inside d_min makes the NLP infeasible (Eq. 3.69: X(1)..X(N)); "
                  "heading 2 arcsin(qz) compared unwrapped: a robot past +-pi turns a full turn; failed iterate "
                  "applied; guess X(1..N), X(N-1); time.sleep(T) commented out (not replayed: one loop = one Ts)")


def table_3_author(results) -> pd.DataFrame:
    """The author's Sec. 3.3 scripts replayed (scenarios author_*) beside our reference on the same problem: final
    errors, closest pair at the samples and between them, cost, failed solves and CPU ratio (ours: blank where the
    scenario does not run our reference, compare_reference false; its own run is named in the config)."""
    rows = []
    for name in AUTHOR:
        m = results[name].metrics
        ours = "reference_failures" in m
        rows.append({
            "scenario": name, "m": m["n_robots"], "Ts [s]": m["ts_s"], "Np": m["horizon"], "d_min [m]": m["d_min_m"],
            "script: failed solves": m["failures"],
            "of which measured inside d_min": m["failures_measured_inside_dmin"],
            "ours: failed solves": m["reference_failures"] if ours else np.nan,
            "script: max final pos. error [m]": m["max_final_position_error_m"],
            "ours: max final pos. error [m]": m["reference_max_final_position_error_m"] if ours else np.nan,
            "script: stop-test norm (min)": m["script_stop_norm_min"], "delta": m["stop_state_norm"],
            "script: min distance - d_min [m]": m["min_pairwise_distance_m"] - m["d_min_m"],
            "script: same between samples [m]": m["min_pairwise_distance_continuous_m"] - m["d_min_m"],
            "script: cost": m["closed_loop_cost"], "ours: cost": m["reference_closed_loop_cost"] if ours else np.nan,
            "script: full turns": m["full_turns"], "ours: full turns": m["reference_full_turns"] if ours else np.nan,
            "max position difference [m]": m["max_position_difference_m"] if ours else np.nan,
            "CPU per step, script / ours": m["cpu_ratio_median"] if ours else np.nan,
        })
    return pd.DataFrame(rows)


TUNING = ("sc1_ts005", "sc1_sim", "sc1_ts02", "sc1_ts005_np100", "sc1_ts02_np25", "sc1_np25", "sc1_np110")


def table_3_tuning(results) -> pd.DataFrame:
    """Sec. 3.3.5 (tuning Ts and N_P) on Scenario 1: computational cost and outcome of each run."""
    rows = []
    for name in TUNING:
        m = results[name].metrics
        rows.append({
            "scenario": name, "Ts [s]": m["ts_s"], "Np": m["horizon"], "look-ahead Np Ts [s]": m["ts_s"] * m["horizon"],
            "steps": m["steps"], "CPU per simulated s [s/s]": m["cpu_time_per_simulated_s"],
            "CPU median per solve [ms]": 1e3 * m["cpu_time_median_s"],
            "IPOPT iterations per simulated s": m["iterations_per_simulated_s"],
            "all reached": m["all_reached"], "max final pos. error [m]": m["max_final_position_error_m"],
            "min distance - d_min [m]": m["min_pairwise_distance_m"] - m["d_min_m"], "failures": m["failures"],
        })
    return pd.DataFrame(rows)


def table_3_shooting(results) -> pd.DataFrame:
    a = results["shooting"].arrays
    frame = pd.DataFrame({k: a[k] for k in a})
    for key in ("median_s", "max_s", "first_s"):
        frame[key.replace("_s", " [ms]")] = frame.pop(key) * 1e3
    return frame


TIMING_TARGETS = (   # issue 11's targets for Scenarios 1-3, judged per configuration against the reference
    ("no failed step", "failures (sum over repeats)", lambda v: v == 0, lambda v: f"missed ({v:g} failed)"),
    ("median <= Ts/20", "median / Ts", lambda v: v <= 0.05, lambda v: f"missed x{v / 0.05:.4g}"),
    ("speed-up >= 3", "median speed-up vs reference", lambda v: v >= 3.0, lambda v: f"missed x{3.0 / v:.4g}"),
    ("cost within 1 %", "closed-loop cost / reference", lambda v: abs(v - 1.0) <= 0.01 + 1e-12,   # inclusive
     lambda v: f"missed ({100 * (v - 1):+.2f} %)"),
)


def timing_verdicts(table: pd.DataFrame) -> pd.DataFrame:
    """The timing table with one column per target of Scenarios 1-3: 'met' or by how much it is missed
    ('-' on the reference rows: the baseline is not judged against itself); 'all targets' says whether
    one configuration meets every one."""
    out = table.copy()
    baseline = out["configuration"] == "reference"
    for label, column, ok, missed in TIMING_TARGETS:
        out[label] = ["-" if base else ("met" if ok(float(v)) else missed(float(v)))
                      for base, v in zip(baseline, out[column])]
    labels = [t[0] for t in TIMING_TARGETS]
    out["all targets"] = ["-" if base else ("met" if all(out.loc[i, c] == "met" for c in labels) else "missed")
                          for i, base in zip(out.index, baseline)]
    return out


def nmpc_timing_table() -> pd.DataFrame:
    """``tables/nmpc_timing.csv``: the timing scenario's table (from results/nmpc_pose/timing) with the
    verdict of each target of Scenarios 1-3 (:func:`timing_verdicts`)."""
    return timing_verdicts(_timing_table(load_result(paths.scenario_dir("nmpc_pose", "timing"), trajectory=False)))


# ---- distributed NMPC against the centralized one (beyond the dissertation; mamp.nmpc.distributed) ----

DISTRIBUTED = ("distributed_random", "distributed_circle")


def _centralized_cases(results) -> pd.DataFrame:
    """The scale study's cases with their layout and configuration."""
    frame = _scale_cases(results)
    return frame[["layout", "m", "seed", "configuration", "median_s", "p95_s", "max_s", "success"]]


def _distributed_cases(results) -> pd.DataFrame:
    frames = []
    for name in DISTRIBUTED:
        a = results[name].arrays
        frame = pd.DataFrame({k: a[k] for k in a})
        frame["layout"] = name.removeprefix("distributed_")
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def fig_3_scale_distributed(results) -> tuple[Figure, pd.DataFrame]:
    """Median step latency against m (log axis, Ts marked): centralized configurations and the distributed NMPC."""
    central, dist = _centralized_cases(results), _distributed_cases(results)
    ts = float(results[DISTRIBUTED[0]].metrics["ts_s"])
    fig, ax = new_figure(figsize=(6.4, 5.6))
    rows = []
    central_colours = (PALETTE[0], PALETTE[7], PALETTE[5], PALETTE[9], PALETTE[8], PALETTE[6])   # never the mark's red
    for k, (config, group) in enumerate(central.groupby("configuration", sort=False)):
        by_m = group.groupby("m")["median_s"].median() * 1e3
        ax.semilogy(by_m.index, by_m.values, "o-", color=central_colours[k % len(central_colours)],
                    label=f"centralized {config}: median")
        rows += [{"series": f"centralized {config} median", "m": m, "ms": v} for m, v in by_m.items()]
    for layout, group in dist.groupby("layout"):
        c = {"random": PALETTE[2], "circle": PALETTE[4]}[layout]
        med = group.groupby("m")["latency_median_s"].median() * 1e3
        worst = group.groupby("m")["latency_max_s"].max() * 1e3
        total = group.groupby("m")["sum_median_s"].median() * 1e3
        ax.semilogy(med.index, med.values, "s-", color=c, label=f"distributed {layout}: median")
        ax.semilogy(worst.index, worst.values, "v:", color=c, label=f"distributed {layout}: max")
        ax.semilogy(total.index, total.values, "d--", color=c, alpha=0.6,
                    label=f"distributed {layout}: sum over robots, median")
        for key, series in (("median", med), ("max", worst), ("sum median", total)):
            rows += [{"series": f"distributed {layout} {key}", "m": m, "ms": v} for m, v in series.items()]
    bad_c = central[~central["success"].astype(bool)]
    bad_d = dist[~dist["all_reached"].astype(bool) | dist["collision"].astype(bool)]
    xs = np.concatenate([bad_c["m"].to_numpy(), bad_d["m"].to_numpy()])
    ys = np.concatenate([bad_c["median_s"].to_numpy(), bad_d["latency_median_s"].to_numpy()]) * 1e3
    ax.plot(xs, ys, "x", color="r", ms=9, mew=2, label="case not successful")
    rows += [{"series": "case not successful", "m": m, "ms": v} for m, v in zip(xs, ys)]
    for level, style, label in ((ts, "-", "Ts"), (ts / 2, "--", "Ts / 2"), (ts / 10, ":", "Ts / 10")):
        ax.axhline(level * 1e3, color="k", ls=style, lw=1, label=f"{label} = {level * 1e3:g} ms")
    ax.set_xlabel("number of robots m")
    ax.set_ylabel("step latency [ms]")
    d = results[DISTRIBUTED[0]].metrics
    scheme = (f"the slowest robot per Jacobi round ({d['rounds']} round(s))" if d["coordination"] == "jacobi"
              else "the critical path of the priority sweep")
    ax.set_title(f"Ts = {ts:g} s. Distributed latency: {scheme}, a computer per robot;\nsum: one computer for all. "
                 f"Not successful: a robot > {d['goal_position_tolerance_m']:g} m off its goal, or a collision",
                 fontsize=8)
    fig.legend(fontsize=7, loc="outside lower center", ncol=2)
    return fig, pd.DataFrame(rows)


def table_3_scale_distributed(results) -> pd.DataFrame:
    """Per layout and m: latency (median over seeds of the per-case median, worst p99 and max), ratios to Ts,
    outcome, and each centralized configuration's median at the same layout and m (median over its seeds) over the
    distributed one (NaN where the scale study has no case with that layout and m)."""
    central, dist = _centralized_cases(results), _distributed_cases(results)
    ts = float(results[DISTRIBUTED[0]].metrics["ts_s"])
    central_median = {c: g.groupby(["layout", "m"])["median_s"].median() for c, g in central.groupby("configuration")}
    rows = []
    for (layout, m), g in dist.groupby(["layout", "m"]):
        median = float(g["latency_median_s"].median())
        rows.append({
            "layout": layout, "m": m, "seeds": len(g), "latency median [ms]": 1e3 * median,
            "latency p99 (worst seed) [ms]": 1e3 * float(g["latency_p99_s"].max()),
            "latency max [ms]": 1e3 * float(g["latency_max_s"].max()),
            "median / Ts": median / ts, "p99 / Ts": float(g["latency_p99_s"].max()) / ts,
            "max / Ts": float(g["latency_max_s"].max()) / ts,
            "sum over robots, median [ms]": 1e3 * float(g["sum_median_s"].median()),
            "robot solve median [ms]": 1e3 * float(g["robot_solve_median_s"].median()),
            "all reached (cases)": f"{int(g['all_reached'].sum())}/{len(g)}",
            "max final pos. error [m]": float(g["max_final_position_error_m"].max()),
            "collisions (cases)": int(g["collision"].sum()),
            "min distance between samples [m]": float(g["min_distance_between_samples_m"].min()),
            "fallback fraction (worst seed)": float(g["fallback_fraction"].max()),
            "detours": int(g["detours"].sum()),
            **{key: value for c, by_m in central_median.items() for key, value in (
                (f"centralized {c} median [ms]", 1e3 * float(by_m.get((layout, m), np.nan))),
                (f"centralized {c} / distributed median", float(by_m.get((layout, m), np.nan)) / median))},
        })
    return pd.DataFrame(rows)
