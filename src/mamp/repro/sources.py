"""Which source files a study's simulations run: the import closure, read statically (the workflow's inputs).

A scenario must rerun when a file its run executes changes, and only then. Listing whole shared
packages (every study of ``mamp.nmpc`` rerun for a change in the learned barrier that one study uses)
reruns far more than that. This module follows the ``mamp`` imports of a study's modules, function-level
imports included, through every module they name:

- ``import mamp.a.b`` and ``from mamp.a import b`` (``b`` a module): the whole module, and its imports;
- ``from mamp.a import name`` (``a`` a package): the package's ``__init__.py`` and the module that
  defines ``name`` there, found through the ``__init__``'s own re-exports (``from mamp.a.x import name``
  or ``from .x import name``), not every module the ``__init__`` imports;
- relative imports resolved against the importing module.

Modules are taken to act only through the names they define (no import-time side effects on other
modules), which the shared packages keep (``docs/architecture.md``). Pure: reads files, writes none.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

ROOT_PACKAGE = "mamp"


@dataclass(frozen=True)
class Need:
    """What one import asks of a module: all of it (``names`` None) or some of its names."""

    module: str
    names: tuple[str, ...] | None = None


def module_path(module: str, src: Path) -> Path | None:
    """The file of a dotted ``mamp`` module under ``src`` (the folder holding ``mamp/``): ``x.py`` or ``x/__init__.py``."""
    base = src.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def module_name(path: Path, src: Path) -> str:
    """The dotted name of a file under ``src`` (a package's ``__init__.py`` is the package)."""
    parts = list(path.relative_to(src).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def is_package(module: str, src: Path) -> bool:
    path = module_path(module, src)
    return path is not None and path.name == "__init__.py"


def absolute(node: ast.ImportFrom, importer: str, importer_is_package: bool) -> str:
    """The absolute module of a ``from ... import`` (relative levels resolved against the importer)."""
    if not node.level:
        return node.module or ""
    package = importer.split(".") if importer_is_package else importer.split(".")[:-1]
    base = package[:len(package) - node.level + 1]
    return ".".join(base + ([node.module] if node.module else []))


def imports_of(tree: ast.Module, importer: str, importer_is_package: bool) -> list[tuple[ast.AST, list[Need]]]:
    """Every import statement of a module (nested ones too) with what it needs of ``mamp`` modules."""
    found: list[tuple[ast.AST, list[Need]]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            needs = [Need(a.name) for a in node.names if a.name.split(".")[0] == ROOT_PACKAGE]
        elif isinstance(node, ast.ImportFrom):
            module = absolute(node, importer, importer_is_package)
            if module.split(".")[0] != ROOT_PACKAGE:
                continue
            names = tuple(a.name for a in node.names)
            needs = [Need(module, None if "*" in names else names)]
        else:
            continue
        if needs:
            found.append((node, needs))
    return found


def binding_sources(tree: ast.Module, package: str) -> dict[str, Need]:
    """Names an ``__init__.py`` re-exports at its top level: name -> the module (and name) it comes from."""
    bound: dict[str, Need] = {}
    for node in tree.body:
        if isinstance(node, ast.ImportFrom):
            module = absolute(node, package, True)
            for a in node.names:
                bound[a.asname or a.name] = Need(module, (a.name,))
        elif isinstance(node, ast.Import):
            for a in node.names:
                bound[a.asname or a.name.split(".")[0]] = Need(a.name)
    return bound


def closure(roots: Iterable[Path], src: Path, skipped: Iterable[Path] = ()) -> list[Path]:
    """Every ``mamp`` file the modules ``roots`` execute through their imports, the roots included (sorted).

    Files in ``skipped`` are never entered (a study's plotting code, which its simulations import through
    the study's ``__init__`` but whose changes redraw without resimulating).
    """
    skip = {Path(p).resolve() for p in skipped}
    files: set[Path] = set()
    whole_done: set[str] = set()
    names_done: set[tuple[str, str]] = set()
    todo: list[Need] = [Need(module_name(Path(p), src)) for p in roots]
    while todo:
        need = todo.pop()
        path = module_path(need.module, src)
        if path is None or path.resolve() in skip:
            continue                       # not a module of ours (an attribute, or outside the project), or skipped
        files.add(path)
        parents = need.module.split(".")
        for i in range(1, len(parents)):   # importing a.b.c runs a/__init__ and a/b/__init__
            parent = module_path(".".join(parents[:i]), src)
            if parent is not None and parent.resolve() not in skip:
                files.add(parent)
        package = path.name == "__init__.py"
        tree = ast.parse(path.read_text(), filename=str(path))
        if not package or need.names is None:  # the whole module: everything it imports
            if need.module not in whole_done:
                whole_done.add(need.module)
                for _, needs in imports_of(tree, need.module, package):
                    todo.extend(needs)
            continue
        bound = binding_sources(tree, need.module)
        for name in need.names:            # some names of a package: the modules that define them
            if (need.module, name) in names_done:
                continue
            names_done.add((need.module, name))
            if module_path(f"{need.module}.{name}", src) is not None:
                todo.append(Need(f"{need.module}.{name}"))
            elif name in bound:
                todo.append(bound[name])
            else:                          # defined in the __init__ itself: everything it imports may be used
                todo.append(Need(need.module))
    return sorted(files)


def study_simulation_sources(study: str, src: Path, excluded_names: Iterable[str] = ()) -> list[str]:
    """The files a study's simulations execute: its own modules but ``excluded_names``, and their closure.

    ``src`` is the folder holding ``mamp/``. The excluded modules of the study (plotting, campaigns) are
    not followed even where the study's ``__init__`` imports them.
    """
    folder = src / ROOT_PACKAGE / study
    if not folder.is_dir():
        raise FileNotFoundError(f"no study package {folder}")
    skip = set(excluded_names)
    modules = sorted(folder.rglob("*.py"))
    roots = [p for p in modules if p.name not in skip]
    return [str(p) for p in closure(roots, src, skipped=[p for p in modules if p.name in skip])]
