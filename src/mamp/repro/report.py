"""Rendering of the results report: helpers for ``paper/report.py`` and the renderer.

``paper/report.py`` is a jupytext (percent format) notebook; :func:`render_report`
executes it from the project root with a per-cell timeout and writes a self-contained
``paper/report.html`` (figures embedded, code cells hidden).

The same notebook renders a *what-if report* of another results root (``mamp report --results DIR``,
``render_report(results=DIR)``): only its cells tagged ``whatif`` or ``whatif_only`` run (the registered
report leaves out the ``whatif_only`` ones), with the root in the environment (:data:`RESULTS_VARIABLE`). It
shows the claims that read a run of DIR first (:func:`mamp.repro.claims.affected_claims`), then the figures
and tables those runs allow (drawn into ``DIR/figures``, ``DIR/tables``) and the ones skipped, and is written
to ``DIR/report.html`` (or ``out``), never over ``paper/report.html``.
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
from mamp.repro.errors import MampError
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
    (``extra_figures``), the author's code, the sensitivity and the errata; every link points at an id the report defines. A study of ``left_out``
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
    items.append("<li><a href='#author-code'>The author's code</a></li>")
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


def _metrics_or_none(study: str, scenario: str | None, root: Path | None) -> dict | None:
    """A run's metrics, or None when its metrics.json is not there."""
    import json

    if scenario is None:
        return None
    path = paths.scenario_dir(study, scenario, root) / "metrics.json"
    return json.loads(path.read_text()) if path.is_file() else None


def replay_table_html(frame: pd.DataFrame, scenario: str, pairing) -> str:
    """One replay's table (:func:`mamp.repro.author.comparison_table`), with the three runs named in its head."""
    from mamp.repro.author import COLUMNS, REFERENCE_MARK

    runs = (scenario, pairing.ours or f"the replay's reference run{REFERENCE_MARK}", pairing.repair or "-")
    head = "<tr><th>quantity</th>" + "".join(
        f"<th>{html.escape(c)}<br><code>{html.escape(r)}</code></th>" for c, r in zip(COLUMNS, runs)) + "</tr>"
    body = "".join(f"<tr><td>{html.escape(str(label))}</td>"
                   + "".join(f"<td>{html.escape(str(v))}</td>" for v in row) + "</tr>"
                   for label, row in zip(frame.index, frame.itertuples(index=False)))
    return f"<table class='data author-replay'>{head}{body}</table>"


def script_defects_html(defects) -> str:
    """The list of a study's script defects (:class:`mamp.repro.author.ScriptDefect`) and what each changes."""
    items = []
    for d in defects:
        switch = (f"switch <code>{html.escape(d.switch)}</code> = <code>{html.escape(str(d.value))}</code>"
                  if d.switchable else f"no switch, kept in <code>{html.escape(d.switch)}</code>")
        items.append(f"<li>{switch}: <b>the script</b> {html.escape(d.script)}; <b>the text</b> "
                     f"{html.escape(d.text)}. <b>What it changes:</b> {html.escape(d.effect)}</li>")
    return f"<ul class='script-defects'>{''.join(items)}</ul>"


def author_code_html(modules: dict, built: Sequence[str], tier: str, root: Path | None = None,
                     titles: dict[str, str] | None = None) -> str:
    """The section "The author's code": per study with an author module (:func:`mamp.repro.author.author_modules`),
    per replayed scenario its table beside ours and the repair, then the study's script defects. A study outside
    the tier the pipeline built gets its tables with every cell "not built in tier ...", never an error."""
    from mamp.repro.author import MISSING, NOT_BUILT, REFERENCE_MARK, comparison_table

    parts = []
    for study, module in modules.items():
        title = (titles or {}).get(study, study)
        parts.append(f"<h3 id='{anchor('author', study)}'>{html.escape(title)} (<code>{html.escape(study)}</code>)"
                     "</h3>")
        inside = study in built
        if not inside:
            parts.append(f"<p><i>{html.escape(NOT_BUILT.format(tier=tier))}</i>: <code>snakemake all</code> builds "
                         "these runs.</p>")
        for scenario, pairing in module.REPLAYS.items():
            runs = [_metrics_or_none(study, name, root) if inside else None
                    for name in (scenario, pairing.ours, pairing.repair)]
            frame = comparison_table(module.COMPARISON_ROWS, pairing, *runs,
                                     repair_is_replay=pairing.repair in module.REPLAYS,
                                     unavailable=MISSING if inside else NOT_BUILT.format(tier=tier))
            names = ", ".join(f"<code>{html.escape(x)}</code>" for x in pairing.switched)
            switched = f" Switched off the script's behaviour here: {names}." if names else ""
            parts.append(f"<h4><code>{html.escape(scenario)}</code></h4><p><small>{html.escape(pairing.why)}"
                         f"{switched}</small></p>" + replay_table_html(frame, scenario, pairing))
        parts.append("<p><b>The script's defects</b> and what each changes (<code>SCRIPT_DEFECTS</code> of "
                     f"<code>{html.escape(module.__name__)}</code>; each switch's default is what the script does):</p>"
                     + script_defects_html(module.SCRIPT_DEFECTS))
    parts.append(f"<p><small>{REFERENCE_MARK.strip()}: our reference configuration run in the replay's own job "
                 "on the replay's problem (<code>compare_reference</code>), where no scenario of ours has that "
                 "problem or ours does not record the quantity; a CPU ratio so marked was measured there.</small></p>")
    return "\n".join(parts)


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
RESULTS_VARIABLE = "MAMP_REPORT_RESULTS"  # a what-if report's results root, for paper/report.py
REPORT_TITLE = "mamp: results report of the dissertation's reproduction"  # the HTML <title>
WHATIF_TAGS = ("whatif", "whatif_only")  # the notebook cells a what-if report runs (whatif_only: only it)


def whatif_title(results_root: Path) -> str:
    """The heading of a what-if report (the HTML <title> is ``mamp: `` and this)."""
    return f"What-if report on {results_root}"


def _verdict_colour(verdict: str) -> str:
    """The colour of a what-if verdict: that of the status word it carries (``inside (met)``, ``outside (failed)``)."""
    found = re.search(r"\(([^)]*)\)", verdict)
    word = found[1] if verdict.startswith(("inside", "outside")) and found else (
        "error" if verdict.startswith("error") else "not-applicable")
    return STATUS_COLOURS.get(word, "white")


def whatif_claims_html(affected: pd.DataFrame, summary: str = "") -> str:
    """The claims that read a run of the what-if root (``mamp.repro.claims.affected_claims``): id and statement,
    band, the value on the what-if runs, its verdict against the band, the claims table's status, and the
    parameters of the runs that differ from the registered ones; ``summary`` (one line for the others) below."""
    rows = []
    for _, row in affected.iterrows():
        rows.append(
            f"<tr><td><code>{html.escape(str(row['id']))}</code><br><small>{html.escape(str(row['statement']))}"
            f"</small></td><td>{html.escape(str(row['band']))}</td><td>{html.escape(_shown(row['whatif_value']))}</td>"
            f"<td style='background:{_verdict_colour(str(row['verdict']))}'><b>{html.escape(str(row['verdict']))}</b>"
            f"</td><td>{html.escape(str(row['status']))}</td><td><small>{html.escape(str(row['parameters']))}"
            f"</small></td></tr>")
    head = "".join(f"<th>{h}</th>" for h in ("claim", "band", "what-if value", "verdict", "status", "parameters"))
    body = (f"<table class='claims' id='whatif-claims'><tr>{head}</tr>{''.join(rows)}</table>" if rows
            else "<p id='whatif-claims'>No claim reads a run of this results root.</p>")
    return body + (f"<p id='whatif-others'>{html.escape(summary)}.</p>" if summary else "")


def present_scenarios(results_root: Path, study_id: str) -> list[str]:
    """The scenarios of a study whose run (``data.npz``) is in ``results_root``."""
    folder = results_root / study_id
    return sorted(p.name for p in folder.iterdir() if (p / "data.npz").is_file()) if folder.is_dir() else []


def _skipped_html(study_id: str, skipped: Sequence[tuple[str, Sequence[str]]], results_root: Path) -> str:
    items = "".join(
        f"<li><b>{html.escape(name)}</b>: needs " + ", ".join(
            f"<code>{html.escape(study_id)}/{html.escape(s)}</code> (<code>python -m mamp run {html.escape(study_id)} "
            f"{html.escape(s)} --outdir {html.escape(str(results_root))}</code>)" for s in missing) + "</li>"
        for name, missing in skipped)
    return (f"<p class='whatif-skipped'>Skipped, their runs are not in <code>{html.escape(str(results_root))}</code>:"
            f"</p><ul class='whatif-skipped'>{items}</ul>" if items else "")


def whatif_outputs_html(results_root: Path, studies: Sequence[Study], config: dict) -> str:
    """For each study with a run in ``results_root``: which runs differ from the registered ones, every figure
    and table its runs allow (drawn into ``<results_root>/figures`` and ``/tables``, as ``mamp figure NAME
    --results`` does), and the ones skipped with the runs they need; then the studies with no run there."""
    from mamp.repro.claims import run_parameters
    from mamp.repro.results import load_result, save_table
    from mamp.repro.style import save_figure

    parts, untouched = [], []
    for study in studies:
        present = present_scenarios(results_root, study.id)
        if not present:
            untouched.append(study.id)
            continue
        changes = {s: run_parameters(results_root, study.id, s, config) for s in present}
        runs = ", ".join(f"<code>{html.escape(s)}</code> ({html.escape(changes[s] or 'registered parameters')})"
                         for s in present)
        parts.append(study_heading_html(study)
                     + f"<p>Runs in <code>{html.escape(str(results_root))}</code>: {runs}.</p>")
        skipped = []
        for spec in (*study.figures, *study.tables):
            missing = [s for s in spec.scenarios if s not in present]
            if missing:
                skipped.append((spec.name, missing))
                continue
            try:
                loaded = {s: load_result(results_root / study.id / s) for s in spec.scenarios}
                if isinstance(spec, FigureSpec):
                    fig, data = spec.draw(loaded)
                    save_figure(fig, data, spec.name, results_root)
                else:
                    frame = spec.build(loaded)
                    save_table(frame, paths.table_file(spec.name, "csv", results_root),
                               paths.table_file(spec.name, "md", results_root), spec.title)
            except Exception as error:  # one figure that cannot be drawn from these runs must not hide the others
                parts.append(f"<p><b>{html.escape(spec.name)}</b>: could not be drawn from these runs: "
                             f"{html.escape(type(error).__name__)}: {html.escape(str(error))}</p>")
                continue
            differ = "; ".join(f"{s}: {changes[s]}" for s in spec.scenarios if changes[s])
            whatif = (f"<br><i>What-if:</i> drawn from the runs in {html.escape(str(results_root))}"
                      + (f" ({html.escape(differ)})" if differ else " (registered parameters)"))
            if isinstance(spec, FigureSpec):
                parts.append(figure_html(spec.name, spec.caption, spec.note, results_root, whatif))
            else:
                parts.append(f"<p><b>{html.escape(spec.name)}</b>: {html.escape(spec.title)}{whatif}</p>"
                             + table_html(spec.name, results_root))
        parts.append(_skipped_html(study.id, skipped, results_root))
    if untouched:
        parts.append(f"<p id='whatif-untouched'>No run of the studies {', '.join(untouched)} in "
                     f"<code>{html.escape(str(results_root))}</code>: their figures and tables are not drawn.</p>")
    return "\n".join(parts)


def _notebook_cells(notebook, whatif: bool) -> None:
    """Keep the cells of one kind of report: a what-if report runs the cells tagged :data:`WHATIF_TAGS`, the
    registered report every cell but those tagged ``whatif_only``."""
    def tags(cell) -> set[str]:
        return set(cell.get("metadata", {}).get("tags", []))

    notebook.cells = [cell for cell in notebook.cells
                      if (tags(cell) & set(WHATIF_TAGS) if whatif else "whatif_only" not in tags(cell))]


def render_report(timeout: int = 600, root: Path | None = None, tier: str = "all", results: Path | None = None,
                  out: Path | None = None) -> Path:
    """Execute ``paper/report.py`` from the project root and write ``paper/report.html``; ``tier`` is the tier
    the pipeline built (:func:`mamp.studies.tier_studies`): the report draws only its studies.

    With ``results`` (a what-if results root), render its what-if report instead into ``out`` (default
    ``<results>/report.html``); writing it over ``paper/report.html`` is refused.
    """
    import os

    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    root = root or paths.project_root()
    registered = paths.paper_dir(root) / "report.html"
    title = REPORT_TITLE
    if results is not None:
        results = results.resolve()
        if not results.is_dir():
            raise MampError(f"{results} is not a folder of results (<study>/<scenario>/)")
        out = (out or results / "report.html").resolve()
        if out == registered.resolve():
            raise MampError(f"a what-if report is never written over the registered report {registered}")
        title = "mamp: " + whatif_title(results)
    notebook = jupytext.read(paths.paper_dir(root) / "report.py")
    _notebook_cells(notebook, results is not None)
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    notebook.metadata["title"] = title
    settings = {TIER_VARIABLE: tier, RESULTS_VARIABLE: None if results is None else str(results)}
    previous = {name: os.environ.get(name) for name in settings}
    for name, value in settings.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value
    try:
        NotebookClient(notebook, timeout=timeout, kernel_name="python3",
                       resources={"metadata": {"path": str(root)}}).execute()
    finally:
        for name, value in previous.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
    exporter = HTMLExporter(exclude_input=True, exclude_input_prompt=True, exclude_output_prompt=True)
    body, _ = exporter.from_notebook_node(nbformat.from_dict(notebook), resources={"metadata": {"name": title}})
    out = out or registered
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(body)
    return out
