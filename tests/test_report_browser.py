"""paper/report.html in a real headless browser (Debian's chromium): it renders as people navigate it.

A copy of the report gets a small script at the top of its <head> that records every script error
(window 'error' events and unhandled rejections) and, once the page has loaded, every image's decoded
size, every in-page link and whether its target exists, and the scorecard's rows, into a <pre> element;
``chromium --headless --dump-dom`` prints the resulting DOM, which the test parses. When chromium is
missing the fixture installs it (``apt-get install -y chromium``, after ``apt-get update`` if needed)
and skips, with the reason, only if that is impossible.
"""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from mamp.repro.report import anchor

PROBE = """<script>
(function () {
  var errors = [];
  window.addEventListener("error", function (event) {
    if (event instanceof ErrorEvent) { errors.push(String(event.message) + " (" + event.filename + ":" + event.lineno + ")"); }
  });
  window.addEventListener("unhandledrejection", function (event) { errors.push("unhandled rejection: " + String(event.reason)); });
  window.addEventListener("load", function () {
    var images = Array.prototype.map.call(document.images, function (img) {
      return {complete: img.complete, width: img.naturalWidth, height: img.naturalHeight};
    });
    var links = Array.prototype.map.call(document.querySelectorAll("a[href^='#']"), function (a) {
      var id = decodeURIComponent(a.getAttribute("href").slice(1));
      return {href: a.getAttribute("href"), resolves: document.getElementById(id) !== null,
              toc: a.closest("#toc") !== null, claim_figure: a.classList.contains("claim-figure")};
    });
    var score = document.getElementById("scorecard");
    var rows = score ? Array.prototype.slice.call(score.rows, 1).map(function (r) { return r.cells[0].textContent.trim(); }) : null;
    var out = document.createElement("pre");
    out.id = "browser-check";
    out.textContent = JSON.stringify({errors: errors, images: images, links: links, scorecard: rows});
    document.body.appendChild(out);
  });
})();
</script>"""

CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--virtual-time-budget=10000", "--dump-dom",
                  # offline, as a reader of the self-contained file may be: the CDN scripts nbconvert links
                  # (MathJax, require.js) fail at once instead of holding the page's load event on the network
                  "--host-resolver-rules=MAP * ~NOTFOUND")


def _installed() -> str | None:
    return shutil.which("chromium") or ("/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None)


@pytest.fixture(scope="session")
def chromium() -> str:
    """The chromium binary, installed with apt-get when missing (root); skip only when that is impossible."""
    found = _installed()
    if found:
        return found
    if not shutil.which("apt-get") or os.geteuid() != 0:
        pytest.skip("chromium is not installed and cannot be: needs root and apt-get (Debian's chromium package)")
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    log = ""
    for command in (["apt-get", "install", "-y", "chromium"], ["apt-get", "update"],
                    ["apt-get", "install", "-y", "chromium"]):
        completed = subprocess.run(command, capture_output=True, text=True, env=env, timeout=1800)
        log = (completed.stdout + completed.stderr)[-1500:]
        if _installed():
            return _installed()
    pytest.skip(f"chromium is not installed and `apt-get install -y chromium` failed:\n{log}")


def browser_check(chromium: str, report: Path, workdir: Path) -> dict:
    """Render a copy of ``report`` with the probe and return what the probe recorded."""
    text = report.read_text()
    head = re.search(r"<head[^>]*>", text)
    probed = workdir / "probed.html"
    at = head.end() if head else 0
    probed.write_text(text[:at] + PROBE + text[at:])
    completed = subprocess.run([chromium, *CHROMIUM_FLAGS, f"--user-data-dir={workdir / 'profile'}",
                                probed.as_uri()], capture_output=True, text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr[-2000:]
    found = re.search(r'<pre id="browser-check">(.*?)</pre>', completed.stdout, flags=re.DOTALL)
    assert found, "the probe wrote nothing (the page never finished loading):\n" + completed.stderr[-2000:]
    return json.loads(html.unescape(found[1]))


def problems(check: dict, studies: list[str], figures: list[str]) -> list[str]:
    """Everything wrong with a rendered report: script errors, images that do not decode, a missing
    scorecard or study in it, a study or figure without its entry in the table of contents, dead anchors."""
    found = [f"script error: {e}" for e in check["errors"]]
    if not check["images"]:
        found.append("no image in the report")
    found += [f"image {i} does not decode ({img})" for i, img in enumerate(check["images"])
              if not (img["complete"] and img["width"] > 0 and img["height"] > 0)]
    if check["scorecard"] is None:
        found.append("no scorecard (#scorecard)")
    else:
        found += [f"study {s} missing from the scorecard" for s in studies if s not in check["scorecard"]]
    toc = {link["href"] for link in check["links"] if link["toc"]}
    found += [f"no table-of-contents entry for study {s}" for s in studies if f"#{anchor('study', s)}" not in toc]
    found += [f"no table-of-contents entry for figure {f}" for f in figures if f"#{anchor('fig', f)}" not in toc]
    dead = dict.fromkeys(link["href"] for link in check["links"] if not link["resolves"])   # once each, in order
    found += [f"link {href} resolves to nothing" for href in dead]
    return found


@pytest.mark.pipeline
def test_report_renders_in_a_headless_browser(pipeline, built_studies, chromium, tmp_path):
    from mamp.repro.config import load_config
    from mamp.studies import all_studies

    studies = all_studies()
    figures = [spec.name for study in studies if study.id in built_studies for spec in study.figures]
    figures += [f"campaigns/{name}" for name in load_config(pipeline / "workflow" / "config" / "config.yaml")
                ["campaigns"]]
    check = browser_check(chromium, pipeline / "paper" / "report.html", tmp_path)
    assert problems(check, [s.id for s in studies], figures) == []
    assert len(check["images"]) >= len(figures)
    assert any(link["claim_figure"] for link in check["links"])        # claims link to their figures


@pytest.mark.pipeline
def test_the_browser_check_fails_on_the_report_with_one_image_broken(pipeline, chromium, tmp_path):
    text = (pipeline / "paper" / "report.html").read_text()
    images = list(re.finditer(r"<img[^>]*src=[\"']data:image/png;base64,", text))
    assert images
    at = images[len(images) // 2].end()                     # a figure halfway down: its PNG signature garbled
    (tmp_path / "report.html").write_text(text[:at] + "AAAAAAAA" + text[at + 8:])
    check = browser_check(chromium, tmp_path / "report.html", tmp_path)
    assert problems(check, [], []) == [f"image {len(images) // 2} does not decode "
                                       f"({check['images'][len(images) // 2]})"]


PNG_1x1 = ("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==")


def synthetic_report(image: str, script: str, figure_anchor: str) -> str:
    return ("<html><head><title>t</title></head><body>"
            "<nav id='toc'><a href='#scorecard'>Scorecard</a> <a href='#study-a'>A</a> "
            f"<a href='#{figure_anchor}'>fig_1_1</a></nav>"
            "<table id='scorecard'><tr><th>study</th></tr><tr><td>a</td></tr></table>"
            f"<h2 id='study-a'>A</h2><figure id='fig-fig_1_1'><img src='data:image/png;base64,{image}'></figure>"
            f"<p><a class='claim-figure' href='#fig-fig_1_1'>fig_1_1</a></p><script>{script}</script></body></html>")


def test_the_browser_check_passes_a_sound_page_and_reports_each_defect(chromium, tmp_path):
    """The same predicate on a small page: sound, then with a broken image, a script error and a dead anchor."""
    sound = tmp_path / "sound"
    sound.mkdir()
    (sound / "report.html").write_text(synthetic_report(PNG_1x1, "var ok = 1;", "fig-fig_1_1"))
    assert problems(browser_check(chromium, sound / "report.html", sound), ["a"], ["fig_1_1"]) == []

    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "report.html").write_text(synthetic_report("bm90IGEgcG5n" + PNG_1x1[20:], "undefinedFunction();",
                                                         "fig-fig_9_9"))
    found = problems(browser_check(chromium, broken / "report.html", broken), ["a", "b"], ["fig_1_1"])
    assert any(p.startswith("image 0 does not decode") for p in found)
    assert any(p.startswith("script error:") and "undefinedFunction" in p for p in found)
    assert "link #fig-fig_9_9 resolves to nothing" in found
    assert "no table-of-contents entry for figure fig_1_1" in found
    assert "study b missing from the scorecard" in found and "no table-of-contents entry for study b" in found


def test_toc_lists_every_study_and_figure_and_claims_name_the_figures_of_their_runs():
    from mamp.octopus import STUDY
    from mamp.repro.report import claim_figures, study_heading_html, toc_html
    from mamp.studies import all_studies

    studies = all_studies()
    toc = toc_html(studies, ["campaigns/x"])
    for study in studies:
        assert f"href='#{anchor('study', study.id)}'" in toc and f"id='{anchor('study', study.id)}'" in \
            study_heading_html(study)
        for spec in study.figures:
            assert f"href='#{anchor('fig', spec.name)}'" in toc
    assert "href='#fig-campaigns-x'" in toc and "href='#scorecard'" in toc and "href='#errata'" in toc
    assert claim_figures("line:rmse_cm", STUDY.figures) == ["fig_2_12", "fig_2_motions"]
    assert claim_figures("timing:agreement_max_rel", STUDY.figures) == ["fig_2_timing"]
    assert claim_figures("", STUDY.figures) == []
