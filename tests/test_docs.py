"""The documentation site: Sphinx builds it with warnings as errors, and the per-study and API pages are
generated from the declarations (every study, figure, table, claim and erratum appears; a new study gets its
pages by itself; run times come from provenance)."""

from __future__ import annotations

import json
import subprocess
import sys
import types
from pathlib import Path

import pytest

from mamp.repro import docpages
from mamp.repro.config import load_yaml, params_hash
from mamp.repro.study import FigureSpec, Study, TableSpec
from mamp.studies import PENDING_STUDIES, STUDY_MODULES, get_study

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def generated() -> dict[str, str]:
    return docpages.pages(ROOT)


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """``sphinx-build -W -b html docs <tmp>``: any warning (a broken link, a bad docstring) fails it."""
    try:
        import myst_parser  # noqa: F401
        import numpydoc  # noqa: F401
        import sphinx  # noqa: F401
    except ImportError as error:
        pytest.fail(f"{error.name} is missing: environment.lock pins the docs tools (make venv installs them)")
    out = tmp_path_factory.mktemp("site")
    completed = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                                str(ROOT / "docs"), str(out)], cwd=ROOT, capture_output=True, text=True)
    assert completed.returncode == 0, "sphinx-build -W failed:\n" + completed.stdout[-4000:] + completed.stderr[-4000:]
    return out


def test_the_site_builds_with_warnings_as_errors_and_has_every_page(site):
    for page in ("index", "quickstart", "what-if", "examples", "architecture", "nmpc-engine", "contributing",
                 "studies/index", "api/index", "api/nmpc", "api/robots", "api/repro"):
        assert (site / f"{page}.html").is_file(), page
    for study_id in [*STUDY_MODULES, *PENDING_STUDIES]:
        assert (site / "studies" / f"{study_id}.html").is_file(), study_id
        assert (site / "api" / f"{study_id}.html").is_file(), study_id


def test_the_gallery_shows_every_example_with_its_measured_time_and_the_figures(site):
    """The build ran every example (a failing one fails the build) and shows its time and, where it draws one,
    its figure, copied into the site."""
    page = (site / "gallery.html").read_text(encoding="utf-8")
    for path in sorted((ROOT / "examples").glob("*.py")):
        assert path.name in page, path.name
    assert page.count("measured in this build") == len(list((ROOT / "examples").glob("*.py")))
    for name in ("obstacle_swap", "nmpc_swap"):
        assert f"{name}.png" in page and any(site.rglob(f"{name}.png")), name


def test_gallery_rows_keep_scalars_and_a_figure_is_found_in_the_source(tmp_path):
    from mamp.repro.gallery import ExampleRun, draws_a_figure, gallery_markdown, scalar_rows

    assert scalar_rows({"arrived": True, "time_s": 7.60000001, "rows": [1, 2], "name": "x"}) == [
        ("arrived", "True"), ("time_s", "7.6"), ("name", "x")]
    script = tmp_path / "s.py"
    script.write_text('p.add_argument("--figure")\n')
    assert draws_a_figure(script) and not draws_a_figure(ROOT / "examples" / "compare_readings.py")
    text = gallery_markdown([ExampleRun("a.py", "Does a.", 1.234, {"ok": True}, "gallery/a.png")])
    assert "Ran in 1.2 s" in text and "![a.py](gallery/a.png)" in text and "| `ok` | True |" in text


def test_the_api_pages_hold_the_docstrings(site):
    nmpc = (site / "api" / "nmpc.html").read_text(encoding="utf-8")
    for name in ("run_closed_loop", "NmpcController", "QuadraticCost", "PairwiseDistance", "ClosedLoopLog"):
        assert f'id="mamp.nmpc.' in nmpc and name in nmpc, name
    assert "Run the loop from the plant state" in nmpc   # run_closed_loop's docstring, rendered
    robots = (site / "api" / "robots.html").read_text(encoding="utf-8")
    assert 'id="mamp.robots.unicycle.' in robots
    assert "cKDTree" not in (site / "api" / "octopus.html").read_text(encoding="utf-8")  # imports are not mamp's API


def test_a_link_to_an_included_repository_file_goes_to_its_page(site):
    architecture = (site / "architecture.html").read_text(encoding="utf-8")
    assert 'href="contributing.html"' in architecture and 'href="../CONTRIBUTING' not in architecture


def test_every_study_page_has_its_figures_tables_claims_and_errata(generated):
    claims = load_yaml(ROOT / "paper" / "claims.yaml")
    errata = load_yaml(ROOT / "paper" / "errata.yaml")
    for study_id in STUDY_MODULES:
        page = generated[f"studies/{study_id}.md"]
        study = get_study(study_id)
        assert f"# Sec. {study.section}: {study.title}" in page
        for spec in (*study.figures, *study.tables, *study.benchmarks):
            assert f"### {spec.name}" in page, spec.name
        for claim in claims:
            assert (f"`{claim['id']}`" in page) == (claim["study"] == study_id), claim["id"]
        mine = [e for e in errata if e["study"] == study_id]
        assert page.count("*Reading chosen:*") == len(mine)
        for entry in mine:
            assert docpages.cell(entry["reading"]) in page
        api = generated[f"api/{study_id}.md"]
        assert f".. automodule:: mamp.{study_id}.settings" in api and f"mamp.{study_id}.figures" not in api


def test_every_erratum_belongs_to_a_study_with_a_page(generated):
    for entry in load_yaml(ROOT / "paper" / "errata.yaml"):
        assert f"studies/{entry['study']}.md" in generated, entry["study"]


def test_run_times_come_from_the_provenance_or_are_unknown(tmp_path):
    study = get_study("consensus")
    config = load_yaml(ROOT / "workflow" / "config" / "config.yaml")["consensus"]["scenarios"]
    folder = tmp_path / "consensus" / "asu"
    folder.mkdir(parents=True)
    (folder / "provenance.json").write_text(json.dumps({"params_hash": params_hash(config["asu"]),
                                                        "elapsed_s": 125.4}))
    page = docpages.study_page(study, config, [], [], docpages.provenance_run_time(tmp_path))
    assert "| `asu` | `tracking` | 2 min 05 s |" in page
    assert "| `regulation_slow` | `regulation` | unknown |" in page
    assert f"{len(config) - 1} not run here (unknown)" in page
    nothing = docpages.study_page(study, config, [], [], docpages.provenance_run_time(tmp_path / "none"))
    assert f"None of its {len(config)} scenarios has been run here" in nothing


def test_a_drawn_figure_is_shown_on_its_page_by_a_relative_path(tmp_path):
    study = get_study("consensus")
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "fig_2_4.png").write_bytes(b"\x89PNG")
    page = docpages.study_page(study, {}, [], [], lambda *_: None, figures_dir=tmp_path / "figures",
                               page_dir=tmp_path / "docs" / "studies")
    assert "```{image} ../../figures/fig_2_4.png" in page
    assert page.count("{image}") == 1   # only the figure drawn here


def test_a_new_study_gets_its_pages_by_itself(tmp_path, monkeypatch):
    package = tmp_path / "docs_probe"
    package.mkdir()
    (package / "settings.py").write_text('"""Settings of the probe."""\n')
    (package / "figures.py").write_text('"""Drawing code."""\n')
    module = types.ModuleType("mamp.docs_probe", "A probe study.")
    module.__path__ = [str(package)]
    draw = lambda results: None  # noqa: E731 (never called)
    module.STUDY = Study(id="docs_probe", section="9.9", title="A probe", kinds={},
                         figures=(FigureSpec("fig_9_1", "The probe's figure.", ("s1",), draw),),
                         tables=(TableSpec("table_9_1", "The probe's table.", ("s1",), draw),))
    monkeypatch.setitem(sys.modules, "mamp.docs_probe", module)
    monkeypatch.setitem(PENDING_STUDIES, "docs_probe", "mamp.docs_probe")
    pages = docpages.pages(ROOT)
    page = pages["studies/docs_probe.md"]
    assert "# Sec. 9.9: A probe" in page and "### fig_9_1" in page and "### table_9_1" in page
    assert "*Pending:*" in page and "No claims registered" in page
    assert "docs_probe\n" in pages["studies/index.md"] and "docs_probe\n" in pages["api/index.md"]
    assert ".. automodule:: mamp.docs_probe.settings" in pages["api/docs_probe.md"]
    assert "mamp.docs_probe.figures" not in pages["api/docs_probe.md"]


def test_write_pages_rewrites_only_changed_pages_and_removes_stale_ones(tmp_path):
    first = docpages.write_pages(tmp_path, ROOT)
    assert {p.relative_to(tmp_path).as_posix() for p in first} == set(docpages.pages(ROOT))
    stale = tmp_path / "studies" / "gone.md"
    stale.write_text("old")
    assert docpages.write_pages(tmp_path, ROOT) == []
    assert not stale.exists()


def test_a_table_cell_stays_one_cell():
    assert docpages.cell("a | b\n c *d* <e>") == "a \\| b c \\*d\\* \\<e>"
    assert docpages.table(("x",), [("1|2",)]).splitlines()[2] == "| 1\\|2 |"
    assert docpages.code("a `b`") == "`` a `b` ``"
