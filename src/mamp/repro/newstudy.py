"""``mamp new-study``: write a new study from the project's template, registered and ready to run.

The template (``mamp/repro/study_template/*.tmpl``) is a small real study: a first-order consensus of
three planar agents, one figure, one table, three identity claims and its tests. :func:`new_study` writes

- the package ``src/mamp/<id>/`` (``__init__.py`` with ``STUDY``, ``settings.py``, ``simulation.py``,
  ``figures.py``) and its tests ``tests/test_<id>.py``,
- its config section (appended to ``workflow/config/config.yaml``) and schema (``schema.yaml``: the
  section, its ``required`` entry and its ``$defs``),
- its claims (appended to ``paper/claims.yaml``) and ``paper/stated/<id>.yaml`` (empty),

and registers it in ``src/mamp/studies.py`` (``STUDY_MODULES``). The named targets come from ``STUDY``
(``workflow/rules/targets.smk``): there is no rule file to write. Nothing is written unless every check
passes (a valid id, not taken, figure and table names not declared by another study).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from string import Template

from mamp.repro import paths
from mamp.repro.config import load_yaml
from mamp.repro.errors import MampError

STUDY_ID = re.compile(r"[a-z][a-z0-9_]*")
SECTION = re.compile(r"\d+(\.\d+)*")
PACKAGE_FILES = ("__init__.py", "settings.py", "simulation.py", "figures.py")
REGISTRY = re.compile(r"^STUDY_MODULES = \{.*?^\}", re.M | re.S)


@dataclass(frozen=True)
class NewStudy:
    """What the template is filled with."""

    study: str
    title: str
    section: str

    @property
    def figure(self) -> str:
        return f"fig_{self.section.split('.')[0]}_{self.study}"

    @property
    def table(self) -> str:
        return f"table_{self.section.split('.')[0]}_{self.study}"

    def values(self) -> dict[str, str]:
        return {"study": self.study, "title": self.title, "section": self.section, "figure": self.figure,
                "table": self.table, "pad": " " * max(1, 33 - len(self.study) - 1)}


def template(name: str, spec: NewStudy) -> str:
    """The template file ``name`` (without ``.tmpl``) filled with ``spec``."""
    text = (resources.files("mamp.repro") / "study_template" / f"{name}.tmpl").read_text(encoding="utf-8")
    return Template(text).substitute(spec.values())


def check_new(root: Path, spec: NewStudy) -> None:
    """Raise :class:`MampError` unless ``spec`` can be added to the project at ``root``."""
    if not STUDY_ID.fullmatch(spec.study):
        raise MampError(f"study id {spec.study!r} must be lower case letters, digits and _, starting with a letter")
    if not SECTION.fullmatch(spec.section):
        raise MampError(f"--section {spec.section!r} must be the dissertation's section number, such as 4.2")
    if not spec.title.strip() or "\n" in spec.title or '"' in spec.title:
        raise MampError("--title must be one line of text without double quotes")
    from mamp.studies import PENDING_STUDIES, STUDY_MODULES, all_studies

    if spec.study in STUDY_MODULES or spec.study in PENDING_STUDIES:
        raise MampError(f"study {spec.study!r} is already registered in src/mamp/studies.py")
    taken = {s.name for study in all_studies() for s in study.figures + study.tables + study.benchmarks}
    for name in (spec.figure, spec.table):
        if name in taken:
            raise MampError(f"{name} is already declared by another study: choose another study id")
    for path in (root / "src" / "mamp" / spec.study, root / "tests" / f"test_{spec.study}.py",
                 root / "paper" / "stated" / f"{spec.study}.yaml", root / "workflow" / "rules" / f"{spec.study}.smk"):
        if path.exists():
            raise MampError(f"{path} exists already")
    if spec.study in (load_yaml(paths.config_file(root)) or {}):
        raise MampError(f"workflow/config/config.yaml has a section {spec.study!r} already")
    registry = REGISTRY.search((root / "src" / "mamp" / "studies.py").read_text())
    if not registry:
        raise MampError("src/mamp/studies.py has no 'STUDY_MODULES = {...}' block to add the study to")
    if f'"{spec.study}"' in registry.group():
        raise MampError(f"study {spec.study!r} is already registered in src/mamp/studies.py")
    schema = paths.schema_file(root).read_text()
    if not re.search(r"^required: \[.*\]$", schema, re.M) or not re.search(r"^\$defs:$", schema, re.M):
        raise MampError("workflow/config/schema.yaml lacks its top-level 'required: [...]' line or '$defs:'")
    if [line for line in schema.split("\n$defs:\n", 1)[1].splitlines() if re.match(r"[^\s#]", line)]:
        raise MampError("workflow/config/schema.yaml: '$defs:' must be its last top-level key")


def register(studies_py: str, study: str) -> str:
    """``studies.py`` with ``"<study>": "mamp.<study>"`` as the last entry of ``STUDY_MODULES``."""
    block = REGISTRY.search(studies_py)
    entry = f'    "{study}": "mamp.{study}",\n'
    return studies_py[:block.end() - 1] + entry + studies_py[block.end() - 1:]


def add_schema(schema: str, spec: NewStudy) -> str:
    """The schema with the study in its top-level ``required``, its section before ``$defs`` and its defs last."""
    schema = re.sub(r"^(required: \[.*)\]$", rf"\1, {spec.study}]", schema, count=1, flags=re.M)
    head, defs = schema.split("\n$defs:\n", 1)
    section = template("schema.yaml", spec)
    return head.rstrip("\n") + "\n" + section + "\n$defs:\n" + defs.rstrip("\n") + "\n" + template("schema_defs.yaml", spec)


def append(path: Path, text: str) -> None:
    current = path.read_text()
    path.write_text(current.rstrip("\n") + "\n" + text)


def new_study(study: str, title: str, section: str, root: Path | None = None) -> list[Path]:
    """Write the study ``study`` from the template into the project at ``root``; returns every file written."""
    root = root or paths.project_root()
    spec = NewStudy(study, title.strip(), section)
    check_new(root, spec)
    package = root / "src" / "mamp" / study
    package.mkdir(parents=True)
    written = []
    for name in PACKAGE_FILES:
        (package / name).write_text(template(name, spec))
        written.append(package / name)
    tests = root / "tests" / f"test_{study}.py"
    tests.write_text(template("test_study.py", spec))
    stated = root / "paper" / "stated" / f"{study}.yaml"
    stated.parent.mkdir(parents=True, exist_ok=True)
    stated.write_text(template("stated.yaml", spec))
    append(paths.config_file(root), template("config.yaml", spec))
    paths.schema_file(root).write_text(add_schema(paths.schema_file(root).read_text(), spec))
    append(paths.claims_file(root), template("claims.yaml", spec))
    studies_py = root / "src" / "mamp" / "studies.py"
    studies_py.write_text(register(studies_py.read_text(), study))
    return [*written, tests, stated, paths.config_file(root), paths.schema_file(root), paths.claims_file(root),
            studies_py]


def next_steps(study: str, section: str) -> str:
    """What to do after ``new-study``, printed by the command."""
    spec = NewStudy(study, "", section)
    return "\n".join([
        f"Study {study!r} written from the template and registered. Try it:",
        f"  python -m pytest tests/test_{study}.py -q",
        f"  python -m mamp run {study} demo",
        f"  snakemake --cores 1 {study}        (or one target: snakemake --cores 1 {spec.figure})",
        "Then make it the section's (CONTRIBUTING.md, 'Adding a study'): its model and equations, its scenarios",
        "(config and schema), FigureSpecs and TableSpecs in STUDY, its claims with bands committed before the run,",
        f"its stated numbers in paper/stated/{study}.yaml (then add it to STATED_STUDIES in tests/test_registry.py).",
    ])
