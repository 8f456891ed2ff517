"""A what-if results root (one consensus run with another gain): `mamp claims --results DIR` lists the claims
that read its runs first, with the what-if value beside the band and its verdict, then one line for the rest;
`--study` filters; `mamp report --results DIR` renders a what-if report into DIR. Fast: one run of a few seconds,
no Snakemake."""

import json
import re

import pandas as pd
import pytest

from mamp.cli import main
from mamp.repro import paths
from mamp.repro.claims import NOT_APPLICABLE, PASSING, load_claims, metric_runs
from mamp.repro.errors import MampError

GAIN = "gain = 0.5 (registered 0.764)"


@pytest.fixture(scope="module")
def whatif(tmp_path_factory):
    """A results root holding consensus/regulation_fast run with K = 0.5 (registered 0.764), and nothing else."""
    root = tmp_path_factory.mktemp("k05")
    assert main(["run", "consensus", "regulation_fast", "--set", "gain=5e-1", "--outdir", str(root)]) == 0
    return root


@pytest.fixture(scope="module")
def on_fast():
    """The registry's claims whose metric reads consensus/regulation_fast (the what-if's claims)."""
    claims = [c for c in load_claims() if c.study == "consensus" and "regulation_fast" in metric_runs(c)]
    assert len(claims) >= 5
    return claims


@pytest.fixture(scope="module")
def claims_output(whatif):
    import contextlib
    import io

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        assert main(["claims", "--results", str(whatif)]) == 0
    return out.getvalue()


def expected_verdict(claim, metrics):
    if metric_runs(claim) != ["regulation_fast"]:
        return "not computed: consensus/regulation_slow not run"   # reads a run DIR does not hold
    value = metrics[claim.metric.partition(":")[2]]
    return f"inside ({PASSING[claim.kind]})" if claim.band.contains(value) else "outside (failed)"


def test_the_claims_on_the_runs_present_come_first_with_value_band_and_verdict(whatif, on_fast, claims_output):
    lines = claims_output.splitlines()
    assert lines[0].startswith(f"Claims on the runs in {whatif} ({len(on_fast)};")
    assert lines[1].split() == ["id", "band", "what-if", "value", "verdict", "status", "parameters"]
    rows = lines[2:2 + len(on_fast)]
    metrics = json.loads((whatif / "consensus" / "regulation_fast" / "metrics.json").read_text())
    for claim, row in zip(on_fast, rows):   # in the registry's order
        assert row.split()[0] == claim.id
        assert claim.band.text() in row and expected_verdict(claim, metrics) in row
        assert NOT_APPLICABLE in row and row.endswith(f"regulation_fast: {GAIN}")
    rate = next(c for c in on_fast if c.id == "consensus.consensus_rate_fast")
    row = next(r for r in rows if r.split()[0] == rate.id)
    assert f"{metrics['dispersion_fitted_rate']:.4g}" in row   # the what-if value, not an empty column
    assert not any(line.startswith("  octopus.") for line in lines)   # the others are one line, not a row each


def test_one_line_counts_the_other_claims_and_the_tables_stay_complete(whatif, on_fast, claims_output):
    table = pd.read_csv(whatif / "tables" / "claims.csv", keep_default_na=False)
    assert len(table) == len(load_claims())   # every claim, as before
    others = (table["status"] == NOT_APPLICABLE).sum() - len(on_fast)
    summary = claims_output.splitlines()[2 + len(on_fast)]
    assert summary.startswith(f"{others} other claims not applicable: their runs are not in {whatif}")
    assert "not-computational" in summary
    listed = pd.read_csv(whatif / "tables" / "whatif_claims.csv", keep_default_na=False)
    assert list(listed["id"]) == [c.id for c in on_fast]
    assert set(listed["parameters"]) == {f"regulation_fast: {GAIN}"}
    assert str(whatif / "tables" / "whatif_claims.csv") in claims_output


def test_study_restricts_the_listing(whatif, on_fast, capsys):
    assert main(["claims", "--results", str(whatif), "--study", "uav"]) == 0
    out = capsys.readouterr().out
    assert f"No claim of uav reads a run in {whatif}." in out and "consensus." not in out
    assert re.search(rf"\d+ other claims of uav not applicable: their runs are not in {re.escape(str(whatif))}", out)
    assert "claims of the other studies not listed (--study uav)" in out
    assert len(pd.read_csv(whatif / "tables" / "claims.csv")) == len(load_claims())   # the CSV keeps every claim


def test_an_unknown_study_is_a_one_line_error_with_the_nearest_name(whatif, claims_output, capsys):
    for command in (["claims", "--results", str(whatif)], ["check", "--table", str(whatif / "tables" / "claims.csv")]):
        assert main([*command, "--study", "consenus"]) == 2
        err = capsys.readouterr().err
        assert err.startswith("mamp: error: unknown study 'consenus' (did you mean 'consensus'?)")
        assert err.count("\n") == 1 and "Traceback" not in err


def test_a_missing_results_folder_is_refused_and_not_created(tmp_path, capsys):
    missing = tmp_path / "nowhere"
    for command in ("claims", "report"):
        assert main([command, "--results", str(missing)]) == 2
        assert f"--results {missing} is not a folder of results" in capsys.readouterr().err
        assert not missing.exists()
    assert main(["report", "--out", str(tmp_path / "r.html")]) == 2   # --out is for a what-if report
    assert not (tmp_path / "r.html").exists()


def test_check_lists_the_claims_on_the_runs_present_and_one_line_for_the_rest(whatif, on_fast, claims_output, capsys):
    assert main(["check", "--table", str(whatif / "tables" / "claims.csv")]) == 1
    err = capsys.readouterr().err.splitlines()
    assert [line.split(":")[1].strip() for line in err[:-1]] == [c.id for c in on_fast]
    assert re.match(r"NOT APPLICABLE: \d+ other claims: their runs are not in the results \(\d+ runs not run, e\.g\. ",
                    err[-1])
    assert main(["check", "--table", str(whatif / "tables" / "claims.csv"), "--study", "uav"]) == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "other claims: their runs are not in the results" in err[0]


def test_a_whatif_report_is_never_written_over_the_registered_one(whatif):
    from mamp.repro.report import render_report

    with pytest.raises(MampError, match="never written over the registered report"):
        render_report(results=whatif, out=paths.paper_dir() / "report.html")


def test_the_whatif_report_names_the_whatif_and_shows_its_claims_first(whatif, on_fast, capsys):
    registered = paths.paper_dir() / "report.html"
    before = registered.stat().st_mtime_ns if registered.is_file() else None
    assert main(["report", "--results", str(whatif), "--timeout", "120"]) == 0
    out = whatif / "report.html"
    assert str(out) in capsys.readouterr().out
    text = out.read_text()
    assert f"<title>mamp: What-if report on {whatif}</title>" in text
    claims_at = text.index("id=\"whatif-claims\"" if "id=\"whatif-claims\"" in text else "id='whatif-claims'")
    assert all(f"<code>{c.id}</code>" in text[claims_at:] for c in on_fast)
    assert "other claims not applicable: their runs are not in" in text
    assert "id=\"fig-fig_2_5\"" in text or "id='fig-fig_2_5'" in text   # drawn from the run present
    assert claims_at < text.index("fig-fig_2_5")
    assert (whatif / "figures" / "fig_2_5.png").is_file()
    assert "fig_2_4" in text and f"python -m mamp run consensus regulation_slow --outdir {whatif}" in text  # skipped
    assert "Scorecard" not in text   # the registered report's sections are not run
    assert (registered.stat().st_mtime_ns if registered.is_file() else None) == before
