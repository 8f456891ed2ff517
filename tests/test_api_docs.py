"""The public API is documented, and the reference lists it.

In scope: every name of ``mamp.nmpc.__all__`` and every public name of the ``mamp.robots`` modules (those
defined there without a leading underscore: ``mamp.robots`` has no ``__all__``).

- Every name has a docstring. A constant has none of its own, so its documentation is the ``#:`` comment
  above its assignment in the module that defines it (what Sphinx autodoc shows as the constant's entry); a
  re-exported constant counts where it is defined (``CBC_FORMS`` is ``mamp.nmpc.barriers.FORMS``).
- Every class and function defined in ``mamp.nmpc`` or ``mamp.robots``, and every public method of those
  classes, has a numpydoc docstring (parsed by numpydoc): a Parameters section naming exactly its parameters
  (self excluded; a dataclass's are its fields) when it takes any, a Returns section when its return
  annotation is not None, a Raises section when its body has a ``raise`` statement (for a class, its
  ``__init__`` or ``__post_init__``), and, for a class or function, an Examples section. Properties need a
  docstring only. ``ParameterError`` (from ``mamp.repro.errors``) needs its docstring only.
- The examples run (doctest) and the generated API page lists every name of ``mamp.nmpc.__all__``, linked
  to the entry that documents it.

Each failure message lists every offending name.
"""

from __future__ import annotations

import ast
import doctest
import importlib
import inspect
import re
import textwrap
import warnings
from pathlib import Path
from typing import Any

import pytest
from numpydoc.docscrape import NumpyDocString

from mamp.repro import docpages

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("mamp.nmpc",)                                     # documented through their __all__
MODULES = ("mamp.robots.lidar", "mamp.robots.unicycle")       # documented name by name
NUMPYDOC_SCOPE = ("mamp.nmpc.", "mamp.robots.")               # where the numpydoc sections are required
DOCTEST_MODULES = ("mamp.nmpc.ocp", "mamp.nmpc.solver", "mamp.nmpc.closed_loop", "mamp.nmpc.barriers",
                   "mamp.nmpc.obstacle_distance", "mamp.nmpc.distributed", "mamp.nmpc.learned",
                   "mamp.nmpc.structured", *MODULES)


def is_api_object(obj: Any) -> bool:
    return inspect.isclass(obj) or inspect.isroutine(obj)


def module_constants(module: str) -> list[str]:
    """The public names a module assigns at its top level."""
    tree = ast.parse(inspect.getsource(importlib.import_module(module)))
    names = []
    for node in tree.body:
        if isinstance(node, ast.Assign):
            targets = node.targets
        else:
            targets = [node.target] if isinstance(node, ast.AnnAssign) else []
        names += [t.id for t in targets if isinstance(t, ast.Name) and not t.id.startswith("_")]
    return names


def public_names() -> list[tuple[str, str, Any]]:
    """(where it is documented from, name, object) of everything in scope."""
    out = []
    for package in PACKAGES:
        module = importlib.import_module(package)
        out += [(package, name, getattr(module, name)) for name in module.__all__]
    for name in MODULES:
        module = importlib.import_module(name)
        out += [(name, attr, obj) for attr, obj in vars(module).items()
                if not attr.startswith("_") and is_api_object(obj) and getattr(obj, "__module__", None) == name]
        out += [(name, attr, getattr(module, attr)) for attr in module_constants(name)]
    return out


@pytest.fixture(scope="module")
def pages() -> dict[str, str]:
    return docpages.pages(ROOT)


@pytest.fixture(scope="module")
def documented(pages) -> list[str]:
    """Every module whose members the generated API pages document (``automodule`` with ``:members:``)."""
    return [m for path, text in pages.items() if path.startswith("api/")
            for m in re.findall(r"\.\. automodule:: (\S+)\n   :members:", text)]


def in_numpydoc_scope(obj: Any) -> bool:
    return getattr(obj, "__module__", "").startswith(NUMPYDOC_SCOPE)


def callables_in_scope() -> list[tuple[str, Any, str]]:
    """(qualified name, object, kind) for every class and function in the numpydoc scope, then their public
    methods ("method") and properties ("property")."""
    seen, out = set(), []
    for _, _, obj in public_names():
        if not is_api_object(obj) or not in_numpydoc_scope(obj) or id(obj) in seen:
            continue
        seen.add(id(obj))
        qualified = f"{obj.__module__}.{obj.__qualname__}"
        out.append((qualified, obj, "class" if inspect.isclass(obj) else "function"))
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                if isinstance(member, property):
                    out.append((f"{qualified}.{attr}", member, "property"))
                elif inspect.isfunction(member) or isinstance(member, (staticmethod, classmethod)):
                    out.append((f"{qualified}.{attr}", inspect.unwrap(getattr(obj, attr)), "method"))
    return out


def own_raise(function: Any) -> bool:
    """The function's own body (nested definitions left out) has a ``raise`` statement."""
    try:
        source = textwrap.dedent(inspect.getsource(function))
    except (OSError, TypeError):
        return False
    node = ast.parse(source).body[0]
    stack = list(node.body)
    while stack:
        item = stack.pop()
        if isinstance(item, ast.Raise):
            return True
        if not isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            stack.extend(ast.iter_child_nodes(item))
    return False


def documented_parameters(doc: NumpyDocString) -> set[str]:
    return {name.strip().lstrip("*") for entry in doc["Parameters"] for name in entry.name.split(",")}


def signature_parameters(obj: Any, kind: str) -> list[str]:
    signature = inspect.signature(obj)
    names = list(signature.parameters)
    return names[1:] if kind == "method" and names[:1] in (["self"], ["cls"]) else names


def section_problems(qualified: str, obj: Any, kind: str) -> list[str]:
    """What the numpydoc docstring of one callable lacks (empty: nothing)."""
    text = docpages.own_docstring(obj) if kind != "property" else inspect.cleandoc(obj.__doc__ or "")
    if not text:
        return [f"{qualified}: no docstring"]
    if kind == "property":
        return []
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            doc = NumpyDocString(text)
        except Exception as error:   # a malformed section: numpydoc warns or raises
            return [f"{qualified}: numpydoc cannot parse it ({error})"]
    problems = []
    protocol = inspect.isclass(obj) and getattr(obj, "_is_protocol", False)
    names = [] if protocol else signature_parameters(obj, kind)
    if names:
        listed = documented_parameters(doc)
        if not doc["Parameters"]:
            problems.append(f"{qualified}: no Parameters section (takes {', '.join(names)})")
        elif listed != set(names):
            problems.append(f"{qualified}: Parameters lists {sorted(listed)}, the signature has {names}")
    if kind in ("function", "method"):
        returns = inspect.signature(obj).return_annotation
        if returns not in (None, "None") and not doc["Returns"] and not doc["Yields"]:
            annotation = "no return annotation" if returns is inspect.Signature.empty else f"returns {returns}"
            problems.append(f"{qualified}: no Returns section ({annotation})")
    raisers = [obj] if not inspect.isclass(obj) else [vars(obj)[m] for m in ("__init__", "__post_init__")
                                                         if m in vars(obj)]
    if any(own_raise(f) for f in raisers) and not doc["Raises"]:
        problems.append(f"{qualified}: raises, but has no Raises section")
    if kind in ("class", "function") and not any(">>>" in line for line in doc["Examples"]):
        problems.append(f"{qualified}: no Examples section with a doctest")
    return problems


def test_every_public_name_has_a_docstring_or_a_constant_entry(documented):
    """Classes and functions: their own docstring; constants: a ``#:`` entry where they are defined."""
    missing = []
    for where, name, obj in public_names():
        if is_api_object(obj):
            if not docpages.own_docstring(obj):
                missing.append(f"{where}.{name}")
        elif docpages.export_entry(where, name, documented)[0] is None:
            missing.append(f"{where}.{name} (a constant without a #: entry in a documented module)")
    assert not missing, "undocumented public names:\n  " + "\n  ".join(missing)


def test_every_public_class_and_function_has_its_numpydoc_sections():
    problems = [p for qualified, obj, kind in callables_in_scope() for p in section_problems(qualified, obj, kind)]
    assert not problems, f"{len(problems)} docstring problems:\n  " + "\n  ".join(problems)


def test_the_scope_is_not_empty():
    """The checks above see what they should (a broken scope would make them pass vacuously)."""
    kinds = {kind for _, _, kind in callables_in_scope()}
    names = {name for _, name, _ in public_names()}
    assert kinds == {"class", "function", "method", "property"}
    assert {"EXACT_UNICYCLE", "ParameterError", "NmpcController", "STEPPERS", "step_exact", "LidarSpec"} <= names


@pytest.mark.parametrize("module", DOCTEST_MODULES)
def test_the_examples_run(module):
    finder, report = doctest.DocTestFinder(), []
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    tests = [t for t in finder.find(importlib.import_module(module)) if t.examples]
    for test in tests:
        result = runner.run(test, out=report.append)
        if result.failed:
            report.append(f"^ {test.name}")
    assert tests, f"{module} has no examples"
    assert runner.failures == 0, "".join(report)


def test_the_api_page_lists_every_export_with_its_entry(pages, documented):
    page = pages["api/nmpc.md"]
    unlisted, unlinked = [], []
    for package in PACKAGES:
        for name in importlib.import_module(package).__all__:
            home, _ = docpages.export_entry(package, name, documented)
            if home is None:
                unlinked.append(name)
            elif f":py:obj:`{name} <{home}>`" not in page:
                unlisted.append(f"{name} -> {home}")
    assert not unlinked, f"exports with no documented entry: {unlinked}"
    assert not unlisted, f"exports missing from the page's table: {unlisted}"
    assert "mamp.repro.errors" in documented   # where ParameterError's entry is


def test_no_exports_table_has_an_undocumented_row(pages):
    """Every study's exports, its ``STUDY`` declaration included, carry a summary (a ``#:`` entry for a constant)."""
    rows = [path for path, text in pages.items() if "(undocumented)" in text]
    assert not rows, f"pages with an undocumented export: {rows}"


def test_autodoc_lists_only_documented_members():
    """autodoc reads any value of a flag option as "on", so ``{"undoc-members": False}`` would list every
    member without a description: the configuration sets no flag option to False."""
    tree = ast.parse((ROOT / "docs" / "conf.py").read_text(encoding="utf-8"))
    options = [node.value for node in ast.walk(tree) if isinstance(node, (ast.Assign, ast.AnnAssign))
               and any(isinstance(t, ast.Name) and t.id == "autodoc_default_options"
                       for t in (node.targets if isinstance(node, ast.Assign) else [node.target]))]
    assert len(options) == 1
    value = ast.literal_eval(options[0])
    assert not [key for key, flag in value.items() if flag is False], value
