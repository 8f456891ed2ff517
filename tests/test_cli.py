"""The command line: list, run with overrides, errors, check."""

import json
import subprocess
import sys

import pandas as pd

from mamp.cli import main


def test_list_shows_studies_scenarios_and_figures(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    for word in ("consensus", "regulation_slow", "asu", "fig_2_9", "table_2_rates"):
        assert word in out


def test_run_with_overrides_writes_results_and_provenance(tmp_path, capsys):
    root = tmp_path / "k05"
    code = main(["run", "consensus", "regulation_fast", "--set", "gain=0.5", "--set", "duration_s=15",
                 "--outdir", str(root)])
    assert code == 0
    out = capsys.readouterr().out
    outdir = root / "consensus" / "regulation_fast"   # --outdir is a results root
    assert str(outdir / "metrics.json") in out
    metrics = json.loads((outdir / "metrics.json").read_text())
    assert metrics["gain"] == 0.5
    provenance = json.loads((outdir / "provenance.json").read_text())
    assert provenance["overrides"] == {"gain": 0.5, "duration_s": 15}
    assert provenance["params"]["gain"] == 0.5


def test_unknown_override_is_an_error_naming_it(capsys):
    assert main(["run", "consensus", "regulation_fast", "--set", "gian=0.5"]) == 2
    assert "gian" in capsys.readouterr().err


def test_bad_value_is_an_error_naming_the_parameter(capsys):
    assert main(["run", "consensus", "regulation_fast", "--set", "gain=-1"]) == 2
    err = capsys.readouterr().err
    assert "gain: -1 is less than or equal to the minimum of 0" in err


def test_unknown_scenario_lists_the_known_ones(capsys):
    assert main(["run", "consensus", "nope"]) == 2
    assert "regulation_slow" in capsys.readouterr().err


def _claims_csv(path, values, **fields):
    from mamp.repro.claims import claim_from_entry, claims_table

    entries = [{"id": f"x.{k}", "study": "x", "where": "Eq. 1", "statement": "s", "paper": 1.0, "unit": "m",
                "note": "", "kind": "quantitative", "metric": f"run{k}:value", "band": {"abs": 1.0},
                "band_reason": "r", **fields} for k in range(len(values))]
    metrics = {f"run{k}": {"value": v} for k, v in enumerate(values)}
    table = claims_table([claim_from_entry(e) for e in entries], lambda study, scenario, key: metrics[scenario][key])
    table.to_csv(path, index=False)


def test_check_exits_nonzero_on_a_failed_claim_or_an_error(tmp_path, capsys):
    table = tmp_path / "claims.csv"
    _claims_csv(table, [1.0, 3.0])
    assert main(["check", "--table", str(table)]) == 1
    assert "FAILED: x.1" in capsys.readouterr().err
    _claims_csv(table, [1.0])
    assert main(["check", "--table", str(table)]) == 0
    _claims_csv(table, [float("nan")], machine_dependent=True)
    assert main(["check", "--table", str(table)]) == 1
    assert "ERROR: x.0" in capsys.readouterr().err


def test_check_accepts_a_pinned_known_failure_only(tmp_path, capsys):
    table = tmp_path / "claims.csv"
    known = {"reason": "r", "evidence": "t.py::test_x", "expected": {"min": 4.0, "max": 6.0}, "cause": "undecided",
             "settle": "s"}
    _claims_csv(table, [5.0], known_failure=known)
    assert main(["check", "--table", str(table)]) == 0
    _claims_csv(table, [9.0], known_failure=known)
    assert main(["check", "--table", str(table)]) == 1
    assert "outside the expected [4, 6]" in capsys.readouterr().err


def test_check_refuses_a_table_from_an_older_checker(tmp_path, capsys):
    table = tmp_path / "claims.csv"
    pd.DataFrame([{"id": "a", "status": "reproduced", "reproduced": 1, "band": "[0, 2]", "note": ""}]).to_csv(table, index=False)
    assert main(["check", "--table", str(table)]) == 2
    assert "predates the current checker" in capsys.readouterr().err


def test_module_entry_point_runs():
    completed = subprocess.run([sys.executable, "-m", "mamp", "--help"], capture_output=True, text=True)
    assert completed.returncode == 0 and "run" in completed.stdout


def test_a_figure_found_in_its_named_study_is_the_one_found_by_searching_all():
    from mamp.studies import find_benchmark, find_figure, find_table

    assert find_figure("fig_2_4", "consensus") == find_figure("fig_2_4")
    assert find_table("table_3_scale", "nmpc_pose") == find_table("table_3_scale")
    assert find_benchmark("nmpc_timing", "nmpc_pose") == find_benchmark("nmpc_timing")


def test_a_figure_asked_of_the_wrong_study_is_an_error_naming_both(capsys):
    from mamp.cli import main

    assert main(["figure", "fig_2_4", "--study", "omni"]) == 2
    assert "study 'omni' declares no figure 'fig_2_4'" in capsys.readouterr().err
    assert main(["figure", "fig_2_4", "--study", "nonesuch"]) == 2
    assert "unknown study 'nonesuch'" in capsys.readouterr().err


def test_a_misspelt_study_or_scenario_names_the_nearest_and_lists_only_studies(capsys):
    from mamp.cli import main

    assert main(["run", "octopous", "line"]) == 2
    err = capsys.readouterr().err
    assert "unknown study 'octopous' (did you mean 'octopus'?)" in err
    assert "'tiers'" not in err and "'campaign'" not in err and "'consensus'" in err   # studies, not config keys
    assert main(["run", "octopus", "lien"]) == 2
    assert "unknown scenario 'lien' of study 'octopus' (did you mean 'line'?)" in capsys.readouterr().err


def test_claims_refuses_a_results_folder_that_does_not_exist(tmp_path, capsys):
    from mamp.cli import main

    missing = tmp_path / "nowhere"
    assert main(["claims", "--results", str(missing)]) == 2
    assert "is not a folder of results" in capsys.readouterr().err
    assert not missing.exists()


def test_outside_a_project_the_cli_says_where_it_looked_and_how_to_point_it(tmp_path, monkeypatch, capsys):
    """An installed wheel run outside the project: one line naming the missing config and MAMP_ROOT, no traceback."""
    monkeypatch.setenv("MAMP_ROOT", str(tmp_path))
    assert main(["list"]) == 2
    err = capsys.readouterr().err
    assert f"no configuration at {tmp_path}/workflow/config/config.yaml" in err and "MAMP_ROOT" in err
    assert "Traceback" not in err
