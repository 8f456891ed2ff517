"""Measured wall times shipped with the source (mamp.repro.runtimes, paper/run_times.csv)."""

import json

from mamp.cli import main
from mamp.repro.config import load_config, params_hash
from mamp.repro.docpages import first_known
from mamp.repro.runtimes import Shipped, measured, merged, read_shipped, refresh, shipped_file, shipped_run_time


def provenance(root, study, scenario, params, seconds):
    folder = root / study / scenario
    folder.mkdir(parents=True)
    (folder / "provenance.json").write_text(json.dumps({"params_hash": params_hash(params), "elapsed_s": seconds,
                                                        "created_utc": "2026-12-22T00:00:00+00:00"}))


def test_a_time_is_shipped_only_with_the_parameters_it_was_measured_with(tmp_path):
    scenarios = {"s": {"a": {"x": 1}, "b": {"x": 2}}}
    provenance(tmp_path / "results", "s", "a", {"x": 1}, 12.5)
    provenance(tmp_path / "results", "s", "b", {"x": 99}, 3.0)           # run with other parameters: not shipped
    rows = measured(tmp_path / "results", scenarios)
    assert [(r.scenario, r.elapsed_s) for r in rows] == [("a", 12.5)]
    path = tmp_path / "run_times.csv"
    refresh(tmp_path / "results", scenarios, path)
    run_time = shipped_run_time(path, scenarios)
    assert run_time("s", "a") == 12.5 and run_time("s", "b") is None
    assert shipped_run_time(path, {"s": {"a": {"x": 3}}})("s", "a") is None   # the scenario changed since


def test_a_refresh_keeps_the_times_of_scenarios_not_rerun_and_drops_removed_ones():
    old = [Shipped("s", "a", "h1", 1.0, "t0", "m"), Shipped("s", "gone", "h2", 2.0, "t0", "m")]
    new = [Shipped("s", "b", "h3", 3.0, "t1", "m")]
    rows = merged(old, new, {"s": {"a": {}, "b": {}}})
    assert [(r.scenario, r.elapsed_s) for r in rows] == [("a", 1.0), ("b", 3.0)]


def test_a_local_run_wins_over_the_shipped_time():
    local = {("s", "a"): 5.0}
    combined = first_known(lambda st, sc: local.get((st, sc)), lambda st, sc: 9.0)
    assert combined("s", "a") == 5.0 and combined("s", "b") == 9.0


def test_the_shipped_file_parses_and_matches_the_config_where_it_has_rows():
    rows = read_shipped(shipped_file())
    assert rows, "paper/run_times.csv ships no times"
    config = load_config()
    current = sum(params_hash(config[r.study]["scenarios"][r.scenario]) == r.params_hash for r in rows
                  if r.scenario in config.get(r.study, {}).get("scenarios", {}))
    assert current >= len(rows) // 2, f"only {current} of {len(rows)} shipped times match the config"


def test_mamp_list_on_a_fresh_results_root_shows_shipped_times(tmp_path, capsys):
    assert main(["list", "--results", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "(shipped)" in out
