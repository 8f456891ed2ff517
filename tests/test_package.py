"""The package's metadata: declared dependencies (every import, versions the lock admits), the
version that follows CHANGELOG.md, LICENSE and CITATION.cff."""

from __future__ import annotations

import importlib
import ast
import functools
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

import pytest
import yaml
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

import mamp

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PROJECT = PYPROJECT["project"]
UNLOCKED_EXTRAS = ("cluster",)   # may name packages that environment.lock does not pin (an HPC plugin)
CALLS_NEEDING = {".to_markdown(": "tabulate"}   # optional imports of a dependency, made by a call


def requirements(group: str | None = None) -> list[Requirement]:
    """The core requirements (group None) or one extra's, without the extras that name mamp itself."""
    entries = PROJECT["dependencies"] if group is None else PROJECT["optional-dependencies"][group]
    return [r for r in map(Requirement, entries) if canonicalize_name(r.name) != "mamp"]


def names(reqs: list[Requirement]) -> set[str]:
    return {canonicalize_name(r.name) for r in reqs}


def locked() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "environment.lock").read_text().splitlines():
        if "==" in line and not line.lstrip().startswith("#"):
            name, version = line.split("==")
            pins[canonicalize_name(name.strip())] = version.strip()
    return pins


def third_party_imports(path: Path) -> dict[str, bool]:
    """Top-level names of the absolute imports of one file -> whether one is made at import time."""
    tree = ast.parse(path.read_text(), str(path))
    found: dict[str, bool] = {}

    def visit(node: ast.AST, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                modules = [alias.name for alias in child.names]
            elif isinstance(child, ast.ImportFrom) and child.level == 0 and child.module:
                modules = [child.module]
            else:
                modules = []
            for module in modules:
                top = module.split(".")[0]
                if top != "mamp" and top not in sys.stdlib_module_names and top != "__future__":
                    found[top] = found.get(top, False) or not inner
            visit(child, inner)

    visit(tree, False)
    return found


@functools.cache
def module_owners() -> dict[str, list[str]]:
    return packages_distributions()


def distributions(module: str) -> set[str]:
    found = module_owners().get(module)
    assert found, f"no installed distribution provides the module {module!r}"
    return {canonicalize_name(d) for d in found}


SOURCES = sorted((ROOT / "src" / "mamp").rglob("*.py"))


def test_every_import_at_import_time_is_a_core_dependency():
    """`pip install .` alone must import every module of the package."""
    core = names(requirements())
    missing = {f"{path.relative_to(ROOT)}: {module}" for path in SOURCES
               for module, eager in third_party_imports(path).items()
               if eager and not distributions(module) & core}
    assert not missing, f"imported at import time but not in [project] dependencies: {sorted(missing)}"


def test_every_import_is_declared_in_the_dependencies_or_an_extra():
    declared = names(requirements()).union(*(names(requirements(g)) for g in PROJECT["optional-dependencies"]))
    files = [*SOURCES, ROOT / "paper" / "report.py"]  # the report that `mamp report` executes
    missing = {f"{path.relative_to(ROOT)}: {module}" for path in files
               for module in third_party_imports(path) if not distributions(module) & declared}
    assert not missing, f"imported but declared nowhere: {sorted(missing)}"


def test_dependencies_needed_through_a_call_are_declared():
    core = names(requirements())
    text = "\n".join(path.read_text() for path in SOURCES)
    for call, dist in CALLS_NEEDING.items():
        if call in text:
            assert canonicalize_name(dist) in core, f"{call} needs {dist}"


def test_casadi_and_cvxpy_are_core_dependencies():
    """mamp.nmpc and mamp.omni import them at import time (they were missing once)."""
    assert {"casadi", "cvxpy"} <= names(requirements())


@pytest.mark.parametrize("group", [None, *PROJECT["optional-dependencies"]])
def test_declared_ranges_admit_the_locked_versions(group):
    pins = locked()
    for req in requirements(group):
        name = canonicalize_name(req.name)
        if name not in pins:
            assert group in UNLOCKED_EXTRAS, f"{req} ({group or 'core'}) is not pinned in environment.lock"
            continue
        assert req.specifier.contains(pins[name], prereleases=True), f"{req} excludes the locked {pins[name]}"


def test_extras_that_name_the_package_name_existing_extras():
    for group, entries in PROJECT["optional-dependencies"].items():
        for req in map(Requirement, entries):
            if canonicalize_name(req.name) == "mamp":
                assert req.extras <= set(PROJECT["optional-dependencies"]) - {group}, f"[{group}]: {req}"


def newest_release() -> str:
    found = re.findall(r"^## \[(\d+\.\d+\.\d+)\] - \d{4}-\d{2}-\d{2}$", (ROOT / "CHANGELOG.md").read_text(), re.M)
    assert found, "CHANGELOG.md lists no release"
    return found[0]


def test_the_version_follows_the_newest_release():
    assert PROJECT["dynamic"] == ["version"] and "version" not in PROJECT
    assert PYPROJECT["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "mamp.__version__"}
    assert re.fullmatch(r"0\.\d+\.\d+", mamp.__version__), "0.x releases while the API may change"
    assert mamp.__version__ == newest_release()
    assert str(yaml.safe_load((ROOT / "CITATION.cff").read_text())["version"]) == mamp.__version__


def test_license_is_bsd_3_clause_everywhere():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License") and "Neither the name of the copyright holder" in text
    assert PROJECT["license"] == "BSD-3-Clause" and PROJECT["license-files"] == ["LICENSE"]
    assert yaml.safe_load((ROOT / "CITATION.cff").read_text())["license"] == "BSD-3-Clause"


def test_citation_cites_the_package_and_the_dissertation():
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert citation["cff-version"] == "1.2.0" and citation["type"] == "software"
    assert citation["title"] and citation["authors"] and citation["message"]
    (thesis,) = [r for r in citation["references"] if r["type"] == "thesis"]
    title = ("Decentralized Motion Planning for Autonomous Multi-Agent Systems: "
             "Multi-Segment Manipulators and Mobile Robot Collectives")
    assert thesis["title"] == title and title.split(":")[0] in " ".join(mamp.__doc__.split())
    assert thesis["authors"] == [{"family-names": "Salimi Lafmejani"}]
    assert thesis["institution"]["name"] == "Arizona State University"


def test_every_public_constraint_piece_of_the_engine_is_exported():
    """A user reads `mamp.nmpc`'s exports: every piece class of its modules (a `build` or `expression` method) and
    the error its bad input raises are there, and every name in `__all__` exists."""
    import inspect
    import pkgutil

    import mamp.nmpc as engine

    assert all(hasattr(engine, name) for name in engine.__all__)
    pieces = set()
    for module in pkgutil.iter_modules(engine.__path__):
        mod = importlib.import_module(f"mamp.nmpc.{module.name}")
        pieces |= {name for name, obj in vars(mod).items() if inspect.isclass(obj) and obj.__module__ == mod.__name__
                   and not name.startswith("_") and (hasattr(obj, "build") or hasattr(obj, "expression"))}
    assert pieces and pieces <= set(engine.__all__), sorted(pieces - set(engine.__all__))
    assert "ParameterError" in engine.__all__ and issubclass(engine.ParameterError, ValueError)


def test_the_supported_python_versions_agree():
    """One supported version (README, "Python versions"): the minors requires-python admits are the classifiers'
    and the version the Makefile builds .venv with, environment.lock is resolved for, the cluster's conda
    environment pins, and this suite runs on."""
    from packaging.specifiers import SpecifierSet

    supported = SpecifierSet(PROJECT["requires-python"])
    admitted = {f"3.{minor}" for minor in range(6, 20) if supported.contains(f"3.{minor}.0")}
    named = [c.removeprefix("Programming Language :: Python :: ") for c in PROJECT["classifiers"]]
    classified = {version for version in named if re.fullmatch(r"3\.\d+", version)}
    assert admitted == classified == {"3.11"}
    assert re.search(r"^PYTHON \?= python3\.11$", (ROOT / "Makefile").read_text(), re.M)
    assert "\n# Python 3.11." in (ROOT / "environment.lock").read_text()
    assert "  - python=3.11\n" in (ROOT / "workflow" / "envs" / "mamp.yaml").read_text()
    assert f"{sys.version_info.major}.{sys.version_info.minor}" in admitted
