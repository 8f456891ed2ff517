"""Rendering of the results report: helpers for ``paper/report.py`` and the renderer.

``paper/report.py`` is a jupytext (percent format) notebook; :func:`render_report`
executes it from the project root with a per-cell timeout and writes a self-contained
``paper/report.html`` (figures embedded, code cells hidden).
"""

from __future__ import annotations

import base64
import html
import re
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from mamp.repro import paths
from mamp.repro.claims import (
    band_commits,
    claims_of_kind,
    dissertation_claims,
    expression_references,
    format_value,
    kind_counts,
    reading_claims,
    scorecard_label,
    status_counts,
)
from mamp.repro.config import load_yaml
from mamp.repro.study import FigureSpec, Study

STATUS_COLOURS = {"reproduced": "#d9f2d9", "qualitative": "#fff3c4", "failed": "#f8d0d0",
                  "failed (dissertation)": "#f3c6e0", "failed (reproduction)": "#fbe3c8",
                  "failed (undecided)": "#f6dcc4", "failed (machine-dependent)": "#dcd0f0", "passes": "#d9f2d9",
                  "not-computational": "#e4e4e4", "holds": "#d9ecf2", "met": "#d9ecf2", "error": "#ff9c9c",
                  "not-applicable": "#cfd8dc",  # a run with other parameters than registered, or none
                  "not-in-tier": "#f4f4f4"}  # its study is not in the tier the pipeline built


def anchor(kind: str, name: str) -> str:
    """The HTML id of a study (``kind="study"``) or a figure (``kind="fig"``) in the report: ``study-consensus``,
    ``fig-fig_2_12``, ``fig-campaigns-quat_random`` (characters other than letters, digits, _ and - become -)."""
    return f"{kind}-" + re.sub(r"[^A-Za-z0-9_-]", "-", name)


def toc_html(studies: Sequence[Study], extra_figures: Sequence[str] = (), left_out: Sequence[str] = ()) -> str:
    """The table of contents: the scorecard, one entry per study with one per figure, the campaigns' figures
    (``extra_figures``) and the errata; every link points at an id the report defines. A study of ``left_out``
    (not in the tier the pipeline built) has its entry, without figures."""
    items = ["<li><a href='#scorecard'>Scorecard</a></li>"]
    for study in studies:
        figures = "".join(f"<li><a href='#{anchor('fig', spec.name)}'>{html.escape(spec.name)}</a></li>"
                          for spec in study.figures if study.id not in left_out)
        items.append(f"<li><a href='#{anchor('study', study.id)}'>Sec. {html.escape(study.section)}: "
                     f"{html.escape(study.title)}</a> (<code>{html.escape(study.id)}</code>)"
                     + (f"<ul class='toc-figures'>{figures}</ul>" if figures else "") + "</li>")
    if extra_figures:
        figures = "".join(f"<li><a href='#{anchor('fig', name)}'>{html.escape(name)}</a></li>" for name in extra_figures)
        items.append(f"<li><a href='#campaigns'>Robustness campaigns</a><ul class='toc-figures'>{figures}</ul></li>")
    items.append("<li><a href='#sensitivity'>Sensitivity to the machine</a></li>")
    items.append("<li><a href='#findings'>Failures by cause: [not-Re] findings</a>, <a href='#ours'>ours</a>, "
                 "<a href='#undecided'>undecided</a></li>")
    items.append("<li><a href='#errata'>Errata: ambiguities and the readings chosen</a></li>")
    return f"<nav id='toc'><h2>Contents</h2><ul>{''.join(items)}</ul></nav>"


def study_heading_html(study: Study) -> str:
    """The study's section heading, with the id the table of contents links to."""
    return f"<h2 id='{anchor('study', study.id)}'>Sec. {html.escape(study.section)}: {html.escape(study.title)}</h2>"


def claim_figures(metric: str, figures: Sequence[FigureSpec]) -> list[str]:
    """The figures drawn from a scenario the claim's metric reads (the figures a claim is about)."""
    read = {scenario for scenario, _ in expression_references(metric)} if metric else set()
    return [spec.name for spec in figures if read & set(spec.scenarios)]


def claims_frame(root: Path | None = None) -> pd.DataFrame:
    return pd.read_csv(paths.table_file("claims", "csv", root), keep_default_na=False)


def counts_html(counts: pd.DataFrame, table_id: str = "") -> str:
    header = "".join(f"<th>{s}</th>" for s in counts.columns)
    rows = "".join(
        f"<tr><td><b>{study}</b></td>" + "".join(
            f"<td style='background:{STATUS_COLOURS[s] if counts.loc[study, s] else 'white'}'>{counts.loc[study, s]}</td>"
            for s in counts.columns) + "</tr>"
        for study in counts.index
    )
    ident = f" id='{table_id}'" if table_id else ""
    return f"<table class='score'{ident}><tr><th>study</th>{header}</tr>{rows}</table>"


def scorecard_html(table: pd.DataFrame) -> str:
    """Dissertation values and statements only, by study and status (the table of contents' ``#scorecard``)."""
    return counts_html(status_counts(table), "scorecard")


def kind_counts_html(table: pd.DataFrame, kind: str) -> str:
    """Identities (sanity checks) or project targets, by study and status."""
    return counts_html(kind_counts(table, kind))


def _status_cell(row: pd.Series, statuses: dict[str, str] | None = None) -> str:
    label = scorecard_label(pd.DataFrame([row])).iloc[0]
    notes = []
    if str(row.get("known_failure", "")):
        cause = str(row.get("cause", ""))
        whose = {"dissertation": "[not-Re] finding", "reproduction": "ours", "undecided": "undecided"}.get(cause, cause)
        notes.append(f"<b>cause: {html.escape(whose)}</b> ({html.escape(str(row.get('cause_detail', '')))}). "
                     f"{html.escape(str(row['known_failure']))} (evidence: <code>{html.escape(str(row['evidence']))}"
                     f"</code>; expected {html.escape(str(row['expected']))})")
    repaired = [r.strip() for r in str(row.get("repaired_by", "") or "").split(",") if r.strip()]
    if repaired:
        listed = ", ".join(f"<code>{html.escape(r)}</code> ({html.escape((statuses or {}).get(r, '?'))})"
                           for r in repaired)
        notes.append(f"<b>{'repaired by' if str(row.get('cause', '')) == 'reproduction' else 'other readings'}:</b> "
                     f"{listed}")
    if str(row.get("error", "")):
        notes.append(f"<b>error:</b> {html.escape(str(row['error']))}")
    if str(row.get("not_applicable", "")):
        notes.append(f"<b>not applicable:</b> {html.escape(str(row['not_applicable']))}")
    extra = "".join(f"<br><small>{n}</small>" for n in notes)
    return f"<td style='background:{STATUS_COLOURS.get(label, 'white')}'><b>{label}</b>{extra}</td>"


def claims_html(table: pd.DataFrame, study: str, commits: dict[str, tuple[str, str]] | None = None,
                figures: Sequence[FigureSpec] = ()) -> str:
    """One study's claims: statement, paper value, reproduced value (primary reading), the other readings'
    spread, band with its reason and the commit that wrote it, status; a link to each of ``figures`` drawn
    from a scenario the claim reads."""
    commits = band_commits() if commits is None else commits
    statuses = dict(zip(table["id"], table["status"]))
    rows = []
    for _, row in table[table["study"] == study].iterrows():
        reproduced = row["reproduced"]
        try:
            reproduced = format_value(float(reproduced))
        except (TypeError, ValueError):
            pass
        alternatives = str(row.get("alternatives", ""))
        spread = f"<br><small><i>other readings:</i> {html.escape(alternatives)}</small>" if alternatives else ""
        commit, date = commits.get(row["id"]) or commits.get(str(row.get("reading_of", "")), ("", ""))
        written = f"<br><small>band written in <code>{commit}</code> {date}</small>" if commit else ""
        shown = claim_figures(str(row.get("metric", "")), figures)
        links = ("<br><small>figure: " + ", ".join(f"<a class='claim-figure' href='#{anchor('fig', name)}'>"
                                                   f"{html.escape(name)}</a>" for name in shown) + "</small>"
                 if shown else "")
        rows.append(
            f"<tr><td><code>{html.escape(row['id'])}</code><br><small>{html.escape(row['where'])}</small>{links}</td>"
            f"<td>{html.escape(row['statement'])}</td><td>{html.escape(str(row['paper']))}</td>"
            f"<td>{html.escape(str(reproduced))}{spread}</td><td>{html.escape(str(row['unit']))}</td>"
            f"<td>{html.escape(row['band'])}<br><small>{html.escape(row['band_reason'])}</small>{written}</td>"
            f"{_status_cell(row, statuses)}<td><small>{html.escape(row['note'])}</small></td></tr>"
        )
    if not rows:
        return "<p>None.</p>"
    head = "".join(f"<th>{h}</th>" for h in ("claim", "statement", "paper", "reproduced", "unit", "band", "status", "note"))
    return f"<table class='claims'><tr>{head}</tr>{''.join(rows)}</table>"


def study_claims_html(table: pd.DataFrame, study: str, figures: Sequence[FigureSpec] = ()) -> str:
    """A study's dissertation claims, then its identities and its targets, each in its own table (claims link
    to the ``figures`` of their runs)."""
    commits = band_commits()
    parts = [("Claims of the dissertation", dissertation_claims(table)),
             ("Identities of the implementation (sanity checks, not reproductions)", claims_of_kind(table, "identity")),
             ("Project targets (beyond the dissertation; not in the scorecard)", claims_of_kind(table, "target")),
             ("Readings and repairs (a claim under another documented reading or method, <code>&lt;claim&gt;@"
              "&lt;reading&gt;</code>: judged with the claim's own band, shown beside it, not in the scorecard)",
              reading_claims(table))]
    return "".join(f"<h4>{title}</h4>" + claims_html(rows, study, commits, figures)
                   for title, rows in parts if (rows["study"] == study).any() or title.startswith("Claims"))


def figure_failures(table: pd.DataFrame, study: str, scenarios: tuple[str, ...] | list[str]) -> pd.DataFrame:
    """The failed (or errored) claims of ``study`` whose metric reads one of a figure's scenarios."""
    shown = set(scenarios)
    rows = table[(table["study"] == study) & table["status"].isin(("failed", "error"))]
    reads = rows["metric"].map(lambda m: {s for s, _ in expression_references(str(m))} if m else set())
    return rows[reads.map(lambda used: bool(used & shown))]


def _shown(value: object) -> str:
    """A reproduced value as the tables show it (numbers to 4 digits; CSV cells arrive as strings)."""
    try:
        return format_value(float(value))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return str(value)


def failures_line(failures: pd.DataFrame) -> str:
    """The caption line that names the failed claims drawn in a figure, with their labels."""
    if failures.empty:
        return ""
    items = []
    for _, row in failures.iterrows():
        label = "error" if row["status"] == "error" else (
            "explained" if str(row.get("explained", "")) == "True" else
            "machine-dependent" if str(row.get("machine_dependent", "")) == "True" else "unexplained")
        items.append(f"<code>{html.escape(row['id'])}</code> ({label}; reproduced "
                     f"{html.escape(_shown(row['reproduced']))} against {html.escape(str(row['paper']))})")
    return "<br><i>Failed claims on this figure's runs:</i> " + ", ".join(items)


def figure_html(name: str, caption: str, note: str = "", root: Path | None = None, failures: str = "") -> str:
    path = paths.figure_file(name, "png", root)
    if not path.is_file():
        return f"<p><b>{name}</b>: missing ({path})</p>"
    encoded = base64.b64encode(path.read_bytes()).decode()
    extra = f"<br><i>Reproduction note:</i> {html.escape(note)}" if note else ""
    numbered = re.fullmatch(r"fig_(\d+)_(\d+)", name)
    title = f"Fig. {numbered[1]}.{numbered[2]}</b> (dissertation caption)" if numbered else f"{name}</b>"
    return (f"<figure id='{anchor('fig', name)}'><img src='data:image/png;base64,{encoded}' style='max-width:760px;width:100%'>"
            f"<figcaption><b>{title}: {html.escape(caption)}{extra}{failures}</figcaption></figure>")


def study_figures_html(study: Study, root: Path | None = None, claims: pd.DataFrame | None = None) -> str:
    """Every figure of a study with its caption, reproduction note and the failed claims on its runs."""
    return "\n".join(
        figure_html(spec.name, spec.caption, spec.note, root,
                    failures_line(figure_failures(claims, study.id, spec.scenarios)) if claims is not None else "")
        for spec in study.figures)


def table_html(name: str, root: Path | None = None) -> str:
    path = paths.table_file(name, "csv", root)
    if not path.is_file():
        return f"<p><b>{name}</b>: missing</p>"
    return pd.read_csv(path).to_html(index=False, float_format=lambda v: f"{v:.4g}", classes="data")


def findings_html(table: pd.DataFrame) -> str:
    """The failures by whose they are: the dissertation's ([not-Re] findings, each with its independent evidence),
    then this project's open work (failures of ours with their repairs, and undecided ones with what would
    settle them). Reading rows are listed with their claims' cause."""
    failed = table[(table["status"] == "failed") & (table["known_failure"].astype(str) != "")]
    statuses = dict(zip(table["id"], table["status"]))
    parts = []
    titles = {"dissertation": ("findings", "[not-Re] findings: the dissertation's statement does not hold under "
                               "any reasonable reading, shown by a route independent of the failing run"),
              "reproduction": ("ours", "Open work of this project: failures whose cause is a choice of ours "
                               "(each with its repair beside it)"),
              "undecided": ("undecided", "Open work of this project: failures whose cause is undecided "
                            "(with what would settle it)")}
    for cause, (ident, title) in titles.items():
        rows = failed[failed["cause"].astype(str) == cause]
        items = []
        for _, row in rows.iterrows():
            repaired = [r.strip() for r in str(row.get("repaired_by", "") or "").split(",") if r.strip()]
            repair = ("; beside it: " + ", ".join(f"<code>{html.escape(r)}</code> {html.escape(statuses.get(r, '?'))}"
                                                  for r in repaired)) if repaired else ""
            items.append(f"<li><code>{html.escape(row['id'])}</code> ({html.escape(row['where'])}): paper "
                         f"{html.escape(str(row['paper']))}, reproduced {html.escape(_shown(row['reproduced']))}; "
                         f"{html.escape(str(row.get('cause_detail', '')))}; evidence "
                         f"<code>{html.escape(str(row['evidence']))}</code>{repair}</li>")
        body = f"<ul>{''.join(items)}</ul>" if items else "<p>None.</p>"
        parts.append(f"<h3 id='{ident}'>{html.escape(title)} ({len(items)})</h3>{body}")
    return "".join(parts)


def errata_html(root: Path | None = None) -> str:
    entries = load_yaml(paths.errata_file(root)) or []
    rows = "".join(
        f"<tr><td>{html.escape(e['study'])}</td><td>{html.escape(e['where'])}</td>"
        f"<td>{html.escape(e['issue'])}</td><td>{html.escape(e['reading'])}</td></tr>"
        for e in entries
    )
    return (f"<table class='claims' id='errata'><tr><th>study</th><th>where</th><th>ambiguity</th>"
            f"<th>reading chosen</th></tr>{rows}</table>")


CSS = """<style>
body { font-family: sans-serif; max-width: 1150px; margin: auto; }
table.claims, table.score, table.data { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1.5em 0; }
table.claims td, table.claims th, table.score td, table.score th, table.data td, table.data th {
  border: 1px solid #bbb; padding: 3px 6px; vertical-align: top; text-align: left; }
figure { margin: 1em 0 2em 0; } figcaption { font-size: 0.9em; color: #333; }
</style>"""


TIER_VARIABLE = "MAMP_TIER"  # the tier the pipeline built, for paper/report.py (its kernel inherits it)
REPORT_TITLE = "mamp: results report of the dissertation's reproduction"  # the HTML <title>


def render_report(timeout: int = 600, root: Path | None = None, tier: str = "all") -> Path:
    """Execute ``paper/report.py`` from the project root and write ``paper/report.html``; ``tier`` is the tier
    the pipeline built (:func:`mamp.studies.tier_studies`): the report draws only its studies."""
    import os

    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    root = root or paths.project_root()
    notebook = jupytext.read(paths.paper_dir(root) / "report.py")
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    notebook.metadata["title"] = REPORT_TITLE
    previous = os.environ.get(TIER_VARIABLE)
    os.environ[TIER_VARIABLE] = tier
    try:
        NotebookClient(notebook, timeout=timeout, kernel_name="python3",
                       resources={"metadata": {"path": str(root)}}).execute()
    finally:
        if previous is None:
            os.environ.pop(TIER_VARIABLE)
        else:
            os.environ[TIER_VARIABLE] = previous
    exporter = HTMLExporter(exclude_input=True, exclude_input_prompt=True, exclude_output_prompt=True)
    body, _ = exporter.from_notebook_node(nbformat.from_dict(notebook), resources={"metadata": {"name": REPORT_TITLE}})
    out = paths.paper_dir(root) / "report.html"
    out.write_text(body)
    return out
