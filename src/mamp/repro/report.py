"""Rendering of the results report: helpers for ``paper/report.py`` and the renderer.

``paper/report.py`` is a jupytext (percent format) notebook; :func:`render_report`
executes it from the project root with a per-cell timeout and writes a self-contained
``paper/report.html`` (figures embedded, code cells hidden).
"""

from __future__ import annotations

import base64
import html
import re
from pathlib import Path

import pandas as pd

from mamp.repro import paths
from mamp.repro.claims import format_value, status_counts
from mamp.repro.config import load_yaml
from mamp.repro.study import Study

STATUS_COLOURS = {"reproduced": "#d9f2d9", "qualitative": "#fff3c4", "failed": "#f8d0d0",
                  "failed (explained)": "#f3c6e0", "failed (machine-dependent)": "#dcd0f0",
                  "not-computational": "#e4e4e4"}


def claims_frame(root: Path | None = None) -> pd.DataFrame:
    return pd.read_csv(paths.table_file("claims", "csv", root), keep_default_na=False)


def scorecard_html(table: pd.DataFrame) -> str:
    counts = status_counts(table)
    header = "".join(f"<th>{s}</th>" for s in counts.columns)
    rows = "".join(
        f"<tr><td><b>{study}</b></td>" + "".join(
            f"<td style='background:{STATUS_COLOURS[s] if counts.loc[study, s] else 'white'}'>{counts.loc[study, s]}</td>"
            for s in counts.columns) + "</tr>"
        for study in counts.index
    )
    return f"<table class='score'><tr><th>study</th>{header}</tr>{rows}</table>"


def claims_html(table: pd.DataFrame, study: str) -> str:
    rows = []
    for _, row in table[table["study"] == study].iterrows():
        known = ""
        if str(row.get("known_failure", "")):
            known = (f"<br><small><b>explained:</b> {html.escape(str(row['known_failure']))} "
                     f"(evidence: <code>{html.escape(str(row['evidence']))}</code>)</small>")
        reproduced = row["reproduced"]
        try:
            reproduced = format_value(float(reproduced))
        except (TypeError, ValueError):
            pass
        rows.append(
            f"<tr style='background:{STATUS_COLOURS.get(row['status'], 'white')}'>"
            f"<td><code>{html.escape(row['id'])}</code><br><small>{html.escape(row['where'])}</small></td>"
            f"<td>{html.escape(row['statement'])}</td><td>{html.escape(str(row['paper']))}</td>"
            f"<td>{html.escape(str(reproduced))}</td><td>{html.escape(str(row['unit']))}</td>"
            f"<td>{html.escape(row['band'])}<br><small>{html.escape(row['band_reason'])}</small></td>"
            f"<td><b>{row['status']}</b>{known}</td><td><small>{html.escape(row['note'])}</small></td></tr>"
        )
    head = "".join(f"<th>{h}</th>" for h in ("claim", "statement", "paper", "reproduced", "unit", "band", "status", "note"))
    return f"<table class='claims'><tr>{head}</tr>{''.join(rows)}</table>"


def figure_html(name: str, caption: str, note: str = "", root: Path | None = None) -> str:
    path = paths.figure_file(name, "png", root)
    if not path.is_file():
        return f"<p><b>{name}</b>: missing ({path})</p>"
    encoded = base64.b64encode(path.read_bytes()).decode()
    extra = f"<br><i>Reproduction note:</i> {html.escape(note)}" if note else ""
    numbered = re.fullmatch(r"fig_(\d+)_(\d+)", name)
    title = f"Fig. {numbered[1]}.{numbered[2]}</b> (dissertation caption)" if numbered else f"{name}</b>"
    return (f"<figure><img src='data:image/png;base64,{encoded}' style='max-width:760px;width:100%'>"
            f"<figcaption><b>{title}: {html.escape(caption)}{extra}</figcaption></figure>")


def study_figures_html(study: Study, root: Path | None = None) -> str:
    return "\n".join(figure_html(spec.name, spec.caption, spec.note, root) for spec in study.figures)


def table_html(name: str, root: Path | None = None) -> str:
    path = paths.table_file(name, "csv", root)
    if not path.is_file():
        return f"<p><b>{name}</b>: missing</p>"
    return pd.read_csv(path).to_html(index=False, float_format=lambda v: f"{v:.4g}", classes="data")


def errata_html(root: Path | None = None) -> str:
    entries = load_yaml(paths.errata_file(root)) or []
    rows = "".join(
        f"<tr><td>{html.escape(e['study'])}</td><td>{html.escape(e['where'])}</td>"
        f"<td>{html.escape(e['issue'])}</td><td>{html.escape(e['reading'])}</td></tr>"
        for e in entries
    )
    return f"<table class='claims'><tr><th>study</th><th>where</th><th>ambiguity</th><th>reading chosen</th></tr>{rows}</table>"


CSS = """<style>
body { font-family: sans-serif; max-width: 1150px; margin: auto; }
table.claims, table.score, table.data { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1.5em 0; }
table.claims td, table.claims th, table.score td, table.score th, table.data td, table.data th {
  border: 1px solid #bbb; padding: 3px 6px; vertical-align: top; text-align: left; }
figure { margin: 1em 0 2em 0; } figcaption { font-size: 0.9em; color: #333; }
</style>"""


def render_report(timeout: int = 600, root: Path | None = None) -> Path:
    """Execute ``paper/report.py`` from the project root and write ``paper/report.html``."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    root = root or paths.project_root()
    notebook = jupytext.read(paths.paper_dir(root) / "report.py")
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    NotebookClient(notebook, timeout=timeout, kernel_name="python3",
                   resources={"metadata": {"path": str(root)}}).execute()
    exporter = HTMLExporter(exclude_input=True, exclude_input_prompt=True, exclude_output_prompt=True)
    body, _ = exporter.from_notebook_node(nbformat.from_dict(notebook))
    out = paths.paper_dir(root) / "report.html"
    out.write_text(body)
    return out
