"""Progress of long scenarios on stderr (mamp.repro.progress) and the run time that `mamp list` shows
(the wall time a run records in its provenance)."""

from __future__ import annotations

import io
import itertools
import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.cli import main
from mamp.repro import progress
from mamp.repro.config import load_config, params_hash
from mamp.repro.errors import ParameterError
from mamp.repro.provenance import elapsed_seconds, format_duration


def fake_clock(step: float = 1.0):
    ticks = itertools.count(0.0, step)
    return lambda: next(ticks)


def test_trackers_are_silent_outside_reporting(capsys):
    with progress.track("steps", 3) as tracker:
        for k in range(3):
            tracker.at(k)
    assert list(progress.each("cases", "ab")) == ["a", "b"]
    assert capsys.readouterr().err == ""


def test_nested_levels_extrapolate_the_time_left_from_the_fraction_done():
    stream = io.StringIO()
    with progress.reporting("s/x", stream=stream, interval_s=0, clock=fake_clock()):
        for _ in progress.each("cases", range(2)):
            with progress.track("steps", 4) as tracker:
                tracker.at(2)
    # clock: 0 at the start, then one tick per moved count; at t=1 step 2 of 4 of the first case: 1/4 in 1 s
    assert stream.getvalue().splitlines() == [
        "mamp: s/x: cases 0 of 2, steps 2 of 4; 1.0 s elapsed, about 3.0 s left",
        "mamp: s/x: cases 1 of 2; 2.0 s elapsed, about 2.0 s left",
        "mamp: s/x: cases 1 of 2, steps 2 of 4; 3.0 s elapsed, about 1.0 s left",
        "mamp: s/x: cases 2 of 2; 4.0 s elapsed, about 0.0 s left",
    ]


def test_an_upper_bound_total_says_at_most():
    stream = io.StringIO()
    with progress.reporting("s/x", stream=stream, interval_s=0, clock=fake_clock()):
        with progress.track("closed-loop steps", 10, bounded=True) as tracker:
            tracker.at(5)
    assert stream.getvalue().splitlines() == [
        "mamp: s/x: closed-loop steps 5 of at most 10; 1.0 s elapsed, at most 1.0 s left"]


def test_lines_come_at_most_once_per_interval():
    stream = io.StringIO()
    with progress.reporting("s/x", stream=stream, interval_s=10, clock=fake_clock(1.0)):
        with progress.track("steps", 100) as tracker:
            for k in range(35):
                tracker.at(k)
    assert len(stream.getvalue().splitlines()) == 3   # t = 10, 20, 30 s (none before the first interval)


@pytest.mark.parametrize("total", [0, -1, 2.5, True, "3"])
def test_a_bad_total_is_an_error_naming_the_loop(total):
    with pytest.raises(ParameterError, match="progress total of 'steps' must be an integer >= 1"):
        with progress.track("steps", total):
            pass


def test_a_negative_interval_is_an_error():
    with pytest.raises(ParameterError, match="interval_s must be >= 0"):
        with progress.reporting("s/x", interval_s=-1):
            pass


@given(st.lists(st.integers(1, 5), min_size=1, max_size=3))
def test_the_fraction_done_grows_from_0_to_1_through_nested_loops(totals):
    seen = []
    with progress.reporting("p", stream=io.StringIO(), interval_s=0, clock=fake_clock()):
        reporter = progress._ACTIVE[-1]

        def loop(level):
            for _ in progress.each(f"level{level}", range(totals[level])):
                seen.append(reporter.fraction())
                if level + 1 < len(totals):
                    loop(level + 1)
                seen.append(reporter.fraction())

        loop(0)
        assert reporter.fraction() == 1.0
    assert seen[0] == 0.0 and all(0.0 <= f <= 1.0 for f in seen) and seen == sorted(seen)
    assert len(seen) == 2 * sum(math.prod(totals[:i + 1]) for i in range(len(totals)))


def test_the_nmpc_closed_loop_reports_its_steps_and_is_unchanged_by_it():
    from mamp.nmpc_pose.settings import pose_from_params
    from mamp.nmpc_pose.simulation import run_pose

    params = dict(load_config()["nmpc_pose"]["scenarios"]["m1"], max_duration_s=0.4)
    s = pose_from_params(params)
    silent = run_pose(s)
    stream = io.StringIO()
    with progress.reporting("nmpc_pose/m1", stream=stream, interval_s=0):
        reported = run_pose(s)
    lines = stream.getvalue().splitlines()
    assert [line.split(";")[0] for line in lines] == [
        f"mamp: nmpc_pose/m1: closed-loop steps {k} of at most {s.max_steps}" for k in range(1, s.max_steps)]
    np.testing.assert_array_equal(silent.states, reported.states)


def test_mamp_run_reports_progress_on_stderr_and_records_the_wall_time(tmp_path, capsys):
    code = main(["run", "nmpc_pose", "m1", "--set", "max_duration_s=0.3", "--outdir", str(tmp_path),
                 "--progress-interval", "0"])
    assert code == 0
    err = capsys.readouterr().err
    assert "mamp: nmpc_pose/m1: closed-loop steps 2 of at most 3;" in err
    record = json.loads((tmp_path / "nmpc_pose" / "m1" / "provenance.json").read_text())
    assert isinstance(record["elapsed_s"], float) and record["elapsed_s"] >= 0
    assert elapsed_seconds(tmp_path / "nmpc_pose" / "m1") == record["elapsed_s"]


def write_provenance(root, study, scenario, params, elapsed):
    folder = root / study / scenario
    folder.mkdir(parents=True)
    (folder / "provenance.json").write_text(json.dumps({"params": params, "params_hash": params_hash(params),
                                                        "elapsed_s": elapsed}))


def test_mamp_list_shows_the_last_run_time_or_unknown(tmp_path, capsys, monkeypatch):
    """A local run's time, else the shipped one (paper/run_times.csv, here none), else unknown."""
    import mamp.cli

    monkeypatch.setattr(mamp.cli, "shipped_file", lambda: tmp_path / "no_run_times.csv")
    scenarios = load_config()["consensus"]["scenarios"]
    write_provenance(tmp_path, "consensus", "asu", scenarios["asu"], 83.2)
    write_provenance(tmp_path, "consensus", "rate_sweep", {**scenarios["rate_sweep"], "changed": 1}, 4.25)
    assert main(["list", "--results", str(tmp_path)]) == 0
    lines = {line.split()[1]: line for line in capsys.readouterr().out.splitlines() if line.startswith("  scenario")}
    assert lines["asu"].endswith("last run 1 min 23 s")
    assert lines["rate_sweep"].endswith("last run 4.2 s (other parameters)")
    assert lines["regulation_slow"].endswith("last run unknown")
    assert all("last run " in line for line in lines.values())


@pytest.mark.parametrize("value", [None, "12", True, -1.0, math.nan, math.inf])
def test_a_missing_or_bad_recorded_time_is_unknown(tmp_path, value):
    (tmp_path / "provenance.json").write_text(json.dumps({"elapsed_s": value} if value is not None else {}))
    assert elapsed_seconds(tmp_path) is None
    assert elapsed_seconds(tmp_path / "absent") is None


@pytest.mark.parametrize("seconds, text", [(None, "unknown"), (0.04, "0.0 s"), (9.94, "9.9 s"), (10.0, "10 s"),
                                           (59.4, "59 s"), (60.0, "1 min 00 s"), (3599.4, "59 min 59 s"),
                                           (3600.0, "1 h 00 min"), (7325.0, "2 h 02 min")])
def test_durations_read_as_a_person_would_say_them(seconds, text):
    assert format_duration(seconds) == text
