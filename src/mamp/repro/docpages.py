"""The generated pages of the documentation site (``docs/``, built by Sphinx with MyST).

One page per study, written from the declarations the pipeline itself runs on: the
study's ``STUDY`` (:class:`mamp.repro.study.Study`: summary, figures, tables, benchmarks),
its scenarios in ``workflow/config/config.yaml``, its claims in ``paper/claims.yaml`` and its
readings in ``paper/errata.yaml``; the run times come from the last runs' provenance
(``elapsed_s``), else the times shipped in ``paper/run_times.csv`` (:mod:`mamp.repro.runtimes`), "unknown" where
neither has the scenario with its current parameters. The API reference has
one page per shared package and one per study; a package with ``__all__`` opens with a table of its
exports, each linked to the entry that documents it. Every study of
:data:`mamp.studies.STUDY_MODULES` and :data:`mamp.studies.PENDING_STUDIES` gets its pages,
so a new study appears by itself. Pure text generation, plus :func:`write_pages`, which
writes only the files whose text changed (Sphinx then rebuilds only those).
"""

from __future__ import annotations

import importlib
import inspect
import os
import pkgutil
import re
from collections import Counter
from collections.abc import Callable, Collection, Mapping, Sequence
from pathlib import Path
from typing import Any

from mamp.repro import paths
from mamp.repro.config import load_config, load_yaml
from mamp.repro.provenance import elapsed_seconds, format_duration
from mamp.repro.runtimes import shipped_file, shipped_run_time
from mamp.repro.study import Study

GENERATED = ("studies", "api")   # folders of docs/ that write_pages owns (git-ignored)
API_SKIP = ("figures", "observations")   # drawing and report code: not part of a study's API
SHARED_API = {   # package -> title of its API page
    "mamp.nmpc": "The NMPC engine",
    "mamp.robots": "Robot models",
    "mamp.repro": "Pipeline machinery",
}
REPRO_API = ("study", "results", "provenance", "progress", "config", "claims", "newstudy",
             "errors")   # the machinery a study author uses
KIND_ORDER = ("quantitative", "qualitative", "not-computational", "identity", "target")

RunTime = Callable[[str, str], float | None]


def cell(text: Any) -> str:
    """Plain text as one line of Markdown: pipes (table cells), asterisks (emphasis) and ``<`` (raw HTML) escaped."""
    text = " ".join(str(text).split())
    for char in "|*<":
        text = text.replace(char, "\\" + char)
    return text


def code(text: Any) -> str:
    """Inline code that may contain backticks."""
    text = " ".join(str(text).split())
    fence = "``" if "`" in text else "`"
    return f"{fence} {text} {fence}" if fence == "``" else f"`{text}`"


def table(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(value) for value in row) + " |" for row in rows]
    return "\n".join(lines)


def band_text(band: Mapping[str, Any] | None) -> str:
    if not band:
        return ""
    return ", ".join(f"{key} {value}" for key, value in band.items())


def provenance_run_time(results_root: Path | None = None) -> RunTime:
    """``(study, scenario) -> seconds`` of the last run saved under ``results_root`` (default ``results/``)."""
    root = results_root or paths.results_dir()
    return lambda study, scenario: elapsed_seconds(root / study / scenario)


def first_known(*sources: RunTime) -> RunTime:
    """The first source that knows a scenario's wall time (a local run's provenance, then the shipped times)."""
    def run_time(study: str, scenario: str) -> float | None:
        return next((t for t in (source(study, scenario) for source in sources) if t is not None), None)

    return run_time


def scenario_section(study: Study, scenarios: Mapping[str, Mapping[str, Any]], run_time: RunTime) -> str:
    rows, total, timed = [], 0.0, 0
    for name, params in scenarios.items():
        seconds = run_time(study.id, name)
        if seconds is not None:
            total, timed = total + seconds, timed + 1
        rows.append((code(name), code(params.get("kind", "")), format_duration(seconds)))
    if not rows:
        return "No scenarios in `workflow/config/config.yaml` yet.\n"
    if not timed:
        summary = f"None of its {len(rows)} scenarios has been run here: run time unknown."
    else:
        summary = (f"Wall time of the {timed} scenarios run here, one after another: {format_duration(total)}"
                   + (f"; {len(rows) - timed} not run here (unknown)." if timed < len(rows) else "."))
    return ("Each scenario's wall time is the one its last run recorded in `provenance.json` where these pages "
            "were built, else the one shipped in `paper/run_times.csv` (measured by the pipeline's `run_times` rule, "
            "with the date and machine, and shown only while the scenario's parameters are those it was measured "
            "with); `python -m mamp list` shows the same; \"unknown\" when neither has it.\n\n"
            + table(("scenario", "kind", "last run"), rows) + "\n\n" + summary + "\n")


def figure_section(study: Study, figures_dir: Path | None = None, page_dir: Path = Path(".")) -> str:
    """Each figure's caption, scenarios and command, and its PNG where ``figures_dir`` holds one (drawn here;
    linked relative to ``page_dir``, the folder of the page); then the tables and benchmarks."""
    parts = []
    for spec in study.figures:
        png = figures_dir / f"{spec.name}.png" if figures_dir is not None else None
        image = (f"```{{image}} {Path(os.path.relpath(png.resolve(), page_dir.resolve())).as_posix()}\n:alt: {spec.name}\n:width: 90%\n```\n\n"
                 if png is not None and png.is_file() else "")
        parts.append(f"({spec.name})=\n### {spec.name}\n\n{image}{cell(spec.caption)}\n\n"
                     f"From {', '.join(code(s) for s in spec.scenarios)}; "
                     f"`snakemake --cores 1 {spec.name}` writes `figures/{spec.name}.{{pdf,png,csv}}`."
                     + (f"\n\n*Note:* {cell(spec.note)}" if spec.note else "") + "\n")
    for spec in study.tables:
        parts.append(f"({spec.name})=\n### {spec.name}\n\n{cell(spec.title)}\n\n"
                     f"From {', '.join(code(s) for s in spec.scenarios)}; writes `tables/{spec.name}.{{csv,md}}`.\n")
    for spec in study.benchmarks:
        parts.append(f"({spec.name})=\n### {spec.name} (benchmark)\n\n{cell(spec.title)}\n\n"
                     f"`python -m mamp bench {spec.name}` writes `tables/{spec.name}.{{csv,md}}`; "
                     "its timings are reported, never asserted.\n")
    return "\n".join(parts) if parts else "None declared.\n"


def claims_section(claims: Sequence[Mapping[str, Any]]) -> str:
    if not claims:
        return "No claims registered in `paper/claims.yaml` yet.\n"
    counts = Counter(c.get("kind", "") for c in claims)
    order = [k for k in KIND_ORDER if k in counts] + sorted(set(counts) - set(KIND_ORDER))
    lines = [", ".join(f"{counts[k]} {k}" for k in order) + " (kinds: [architecture](../architecture.md#kinds)). "
             "Bands were written before the runs; the statuses of the last run are in `tables/claims.csv` and "
             "the report.\n"]
    for c in sorted(claims, key=lambda c: order.index(c.get("kind", ""))):
        band = band_text(c.get("band"))
        lines.append(f"- {code(c['id'])} ({c.get('kind', '')}; {cell(c.get('where', ''))}): "
                     f"{cell(c.get('statement', ''))} *Paper:* {cell(c.get('paper', ''))} {cell(c.get('unit', ''))}"
                     + (f"; *band:* {cell(band)}" if band else "")
                     + (" (machine-dependent)" if c.get("machine_dependent") else "") + ".")
    readings = [c for c in claims if c.get("alternatives")]
    if readings:
        lines.append("\n### Readings of ambiguous quantities\n\nThe primary reading is the claim's metric; the "
                     "alternatives are computed and shown beside it, never used to pass.\n")
        lines += [f"- {code(c['id'])}: primary {code(c.get('metric', ''))}; alternatives: "
                  + "; ".join(f"{cell(name)} {code(metric)}" for name, metric in c["alternatives"].items())
                  for c in readings]
    failures = [c for c in claims if c.get("known_failure")]
    if failures:
        lines.append("\n### Known failures\n\nStatements the project has shown not to hold as read; each stays "
                     "failed, says whose failure it is ([causes](../architecture.md#known-failures-and-whose-they-are)) "
                     "and names the test that demonstrates why.\n")
        lines += [f"- {code(c['id'])} (*cause:* {cell(c['known_failure'].get('cause', ''))}): "
                  f"{cell(c['known_failure'].get('reason', ''))} *Evidence:* "
                  f"{code(c['known_failure'].get('evidence', ''))}; *expected:* "
                  f"{cell(band_text(c['known_failure'].get('expected')))}."
                  for c in failures]
    repaired = [c for c in claims if c.get("repaired_by") or c.get("readings")]
    if repaired:
        lines.append("\n### Repairs and reading rows\n\nWhere a failure is the project's own (a reading, a solver, a "
                     "discretization, a chosen parameter), a documented alternative stands beside the literal row; a "
                     "reading row `<id>@<name>` is the claim under another reading or method, judged with its band.\n")
        lines += [f"- {code(c['id'])}: " + ", ".join(
                      [code(r) for r in c.get("repaired_by") or []]
                      + [f"{code(c['id'] + '@' + name)} ({cell(spec.get('note', ''))})"
                         for name, spec in (c.get("readings") or {}).items()]) + "."
                  for c in repaired]
    return "\n".join(lines) + "\n"


def errata_section(errata: Sequence[Mapping[str, Any]]) -> str:
    if not errata:
        return "None recorded in `paper/errata.yaml`.\n"
    parts = [f"**{cell(e.get('where', ''))}.** {cell(e.get('issue', ''))}\n\n"
             f"*Reading chosen:* {cell(e.get('reading', ''))}\n" for e in errata]
    return "\n".join(parts)


def study_page(study: Study, scenarios: Mapping[str, Mapping[str, Any]], claims: Sequence[Mapping[str, Any]],
               errata: Sequence[Mapping[str, Any]], run_time: RunTime, pending: bool = False,
               figures_dir: Path | None = None, page_dir: Path = Path(".")) -> str:
    """The Markdown (MyST) page of one study (``figures_dir``: where drawn figures are, shown when present;
    ``page_dir``: the folder the page is written to)."""
    status = ("\n\n*Pending:* its code is here but it is not yet in the pipeline; its claims wait in "
              "`paper/pending/`." if pending else "")
    summary = study.summary.strip() or "(no summary declared)"
    return "\n".join([
        f"<!-- generated by mamp.repro.docpages from STUDY, config.yaml, claims.yaml, errata.yaml: do not edit -->",
        f"(study-{study.id})=",
        f"# Sec. {study.section}: {study.title}",
        "",
        f"Study `{study.id}` (package `mamp.{study.id}`, API: [](../api/{study.id}.md)).{status}",
        "",
        "## What it reproduces",
        "",
        summary,
        "",
        "```",
        f"snakemake --cores 1 {study.id}            # every figure and table of the study",
        f"python -m mamp run {study.id} <scenario>   # one scenario into results/{study.id}/<scenario>/",
        "```",
        "",
        "## Scenarios and run time",
        "",
        scenario_section(study, scenarios, run_time),
        "## Figures and tables",
        "",
        figure_section(study, figures_dir, page_dir),
        "## Claims",
        "",
        claims_section(claims),
        "## Errata and readings of the text",
        "",
        "Where the dissertation is ambiguous, silent or inconsistent, and the reading chosen "
        "(`paper/errata.yaml`).",
        "",
        errata_section(errata),
    ])


def module_names(package: str, skip: Sequence[str] = ()) -> list[str]:
    """The submodules of ``package`` (not recursive), sorted, without ``skip``."""
    module = importlib.import_module(package)
    return sorted(f"{package}.{info.name}" for info in pkgutil.iter_modules(module.__path__)
                  if info.name not in skip and not info.name.startswith("_"))


def own_docstring(obj: Any) -> str:
    """The docstring a class or function defines itself ("" if none: not inherited, not a dataclass's
    generated ``Name(field, ...)`` signature)."""
    doc = obj.__dict__.get("__doc__") if inspect.isclass(obj) else getattr(obj, "__doc__", None)
    if not isinstance(doc, str) or (inspect.isclass(obj) and doc.startswith(f"{obj.__name__}(")):
        return ""
    return inspect.cleandoc(doc)


def attribute_docs(module: str) -> dict[str, str]:
    """The module-level names of ``module`` that have a ``#:`` comment (or a string after them), with that
    text: the entries Sphinx autodoc writes for constants. Empty when the source cannot be read."""
    try:
        from sphinx.pycode import ModuleAnalyzer

        docs = ModuleAnalyzer.for_module(module).find_attr_docs()
    except Exception:   # no Sphinx, or no source: no entries
        return {}
    return {name: "\n".join(lines).strip() for (scope, name), lines in docs.items() if scope == ""}


def export_entry(package: str, name: str, documented: Collection[str]) -> tuple[str | None, str]:
    """Where the reference documents ``package.name`` (the documented object's full name, or None) and the
    first paragraph of its docstring (or of its ``#:`` entry, for a constant).

    ``documented``: the modules whose members the reference documents. A class or function is documented where
    it is defined; a constant in the documented module that assigns it with a ``#:`` entry (a re-export keeps
    the object, so ``CBC_FORMS`` is found as ``mamp.nmpc.barriers.FORMS``).
    """
    obj = getattr(importlib.import_module(package), name)
    if inspect.isclass(obj) or inspect.isroutine(obj):
        module, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", name)
        home = f"{module}.{qualname}" if module in documented and own_docstring(obj) else None
        return home, own_docstring(obj).split("\n\n")[0]
    candidates = [m for m in documented if m.startswith(package + ".")]
    candidates += [m for m in documented if m not in candidates]
    found = [(module, attribute, text) for module in candidates
             for attribute, text in attribute_docs(module).items()
             if vars(importlib.import_module(module)).get(attribute, None) is obj]
    if not found:   # a constant of the package itself, whose page has no members: its ``#:`` text, unlinked
        return None, attribute_docs(package).get(name, "").split("\n\n")[0]
    module, attribute, text = min(found, key=lambda entry: entry[1] != name)   # the same name first, else the first
    return f"{module}.{attribute}", text.split("\n\n")[0]


ROLE = re.compile(r":[a-z:]+:`(~?)([^`<]*?)\s*(?:<[^`]*>)?`")   # :func:`name`, :class:`~a.b.Name`, :ref:`text <x>`


def literal_roles(text: str) -> str:
    """Roles as literals: ``:class:`~a.b.Name``` -> ````Name````, ``:mod:`a.b``` -> ````a.b````."""
    return ROLE.sub(lambda m: "``" + (m.group(2).split(".")[-1] if m.group(1) else m.group(2)) + "``", text)


def exports_section(package: str, documented: Collection[str]) -> str:
    """A table of ``package.__all__`` (sorted): each name linked to its entry, with its summary; "" without
    ``__all__``. Roles in a summary become literals (they are written relative to their own module)."""
    names = getattr(importlib.import_module(package), "__all__", None)
    if not names:
        return ""
    rows = []
    for name in sorted(names, key=str.lower):
        home, summary = export_entry(package, name, documented)
        link = f":py:obj:`{name} <{home}>`" if home else f"``{name}``"
        text = " ".join(literal_roles(summary).split())
        rows.append(f"   * - {link}\n     - {text or '(undocumented)'}")
    return (f"## Exports\n\nEvery name of `{package}.__all__`, linked to the entry that documents it.\n\n"
            "```{eval-rst}\n.. list-table::\n   :header-rows: 1\n   :widths: 28 72\n\n   * - Name\n     - Summary\n"
            + "\n".join(rows) + "\n```\n")


def api_page(package: str, title: str, modules: Sequence[str], documented: Collection[str] | None = None) -> str:
    """A package's docstring and a table of its exports, then each module's members from their docstrings
    (numpydoc). ``documented``: every module the reference documents (default ``modules``), where the
    exports' entries are looked up."""
    blocks = [f"<!-- generated by mamp.repro.docpages: do not edit -->\n# {title} (`{package}`)\n",
              f"```{{eval-rst}}\n.. automodule:: {package}\n   :no-members:\n```\n"]
    exports = exports_section(package, list(modules) if documented is None else documented)
    if exports:
        blocks.append(exports)
    for name in modules:
        blocks.append(f"## `{name}`\n\n```{{eval-rst}}\n.. automodule:: {name}\n   :members:\n```\n")
    return "\n".join(blocks)


def index_page(studies: Sequence[tuple[Study, bool]], claims: Sequence[Mapping[str, Any]],
               scenarios: Mapping[str, Mapping[str, Any]], run_time: RunTime) -> str:
    rows = []
    for study, pending in studies:
        mine = [c for c in claims if c.get("study") == study.id]
        names = scenarios.get(study.id, {})
        times = [run_time(study.id, name) for name in names]
        known = [t for t in times if t is not None]
        total = format_duration(sum(known)) if known else "unknown"
        if known and len(known) < len(times):
            total += f" ({len(times) - len(known)} of {len(times)} unknown)"
        rows.append((f"[{study.section}]({study.id}.md)", cell(study.title) + (" (pending)" if pending else ""),
                     len(study.figures) + len(study.tables), len(mine), total))
    body = table(("section", "study", "figures and tables", "claims", "run time here"), rows)
    toc = "\n".join(f"{study.id}" for study, _ in studies)
    return ("<!-- generated by mamp.repro.docpages: do not edit -->\n# Studies\n\nOne page per dissertation "
            "section, generated from the study's declaration, its scenarios, its claims and its errata.\n\n"
            f"{body}\n\n```{{toctree}}\n:hidden:\n\n{toc}\n```\n")


def api_index_page(studies: Sequence[tuple[Study, bool]]) -> str:
    entries = [p.split(".")[-1] for p in SHARED_API] + [study.id for study, _ in studies]
    toc = "\n".join(entries)
    return ("<!-- generated by mamp.repro.docpages: do not edit -->\n# API reference\n\nFrom the docstrings: "
            "the shared packages (the NMPC engine, the robot models, the pipeline's machinery), then each study's "
            "settings, models, controllers and simulations (its figure code is left out).\n\n"
            f"```{{toctree}}\n:maxdepth: 1\n\n{toc}\n```\n")


def registered_studies() -> list[tuple[Study, bool]]:
    """Every study in the pipeline, then the pending ones: (study, pending)."""
    from mamp.studies import PENDING_STUDIES, STUDY_MODULES, get_study

    return ([(get_study(i), False) for i in STUDY_MODULES]
            + [(get_study(i), True) for i in PENDING_STUDIES if i not in STUDY_MODULES])


def pages(root: Path | None = None, results_root: Path | None = None, docs_dir: Path | None = None
          ) -> dict[str, str]:
    """Every generated page: path relative to ``docs_dir`` (default ``<root>/docs``) -> text."""
    docs_dir = docs_dir or (root or paths.project_root()) / "docs"
    config = load_config(paths.config_file(root), paths.schema_file(root))
    claims = list(load_yaml(paths.claims_file(root)) or [])
    pending_dir = paths.paper_dir(root) / "pending"
    for extra in sorted(pending_dir.glob("*.yaml")) if pending_dir.is_dir() else ():
        entries = load_yaml(extra)
        claims += entries if isinstance(entries, list) else []   # the pending studies' claims (same format)
    errata = load_yaml(paths.errata_file(root)) or []
    studies = registered_studies()
    scenarios = {study.id: config.get(study.id, {}).get("scenarios", {}) for study, _ in studies}
    run_time = first_known(provenance_run_time(results_root or paths.results_dir(root)),
                           shipped_run_time(shipped_file(root), scenarios))
    out = {"studies/index.md": index_page(studies, claims, scenarios, run_time),
           "api/index.md": api_index_page(studies)}
    api = {package: (title, [f"mamp.repro.{m}" for m in REPRO_API] if package == "mamp.repro"
                     else module_names(package)) for package, title in SHARED_API.items()}
    for study, pending in studies:
        out[f"studies/{study.id}.md"] = study_page(
            study, scenarios[study.id], [c for c in claims if c.get("study") == study.id],
            [e for e in errata if e.get("study") == study.id], run_time, pending,
            paths.figures_dir(root), docs_dir / "studies")
        api[f"mamp.{study.id}"] = (f"Sec. {study.section}: {study.title}", module_names(f"mamp.{study.id}", API_SKIP))
    documented = [module for _, modules in api.values() for module in modules]
    for package, (title, modules) in api.items():
        out[f"api/{package.split('.')[-1]}.md"] = api_page(package, title, modules, documented)
    return out


def write_pages(docs_dir: Path, root: Path | None = None, results_root: Path | None = None) -> list[Path]:
    """Write the generated pages under ``docs_dir``; files whose text is unchanged are left alone, stale
    generated pages (a study removed) are deleted. Returns the files written."""
    generated = pages(root, results_root, docs_dir)
    written = []
    for relative, text in generated.items():
        path = docs_dir / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            written.append(path)
    for folder in GENERATED:
        for path in (docs_dir / folder).glob("*.md"):
            if f"{folder}/{path.name}" not in generated:
                path.unlink()
    return written
