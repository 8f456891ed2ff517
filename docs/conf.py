"""Sphinx configuration of the documentation site: ``make docs`` (or ``sphinx-build -W -b html docs build/docs``).

The Markdown pages are read by MyST; the API reference comes from the docstrings (autodoc
with numpydoc). The per-study pages and the API pages (``docs/studies/``, ``docs/api/``,
git-ignored) are generated here, before every build, by :mod:`mamp.repro.docpages` from the
studies' declarations, the config, ``paper/claims.yaml`` and ``paper/errata.yaml``; the examples
gallery (``docs/gallery.md`` and ``docs/gallery/``, git-ignored) by :mod:`mamp.repro.gallery`,
which runs every script of ``examples/`` and times it.
"""

from __future__ import annotations

import inspect
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT / "src"))   # this checkout's package, installed or not

import mamp  # noqa: E402
from mamp.repro.docpages import write_pages  # noqa: E402
from mamp.repro.gallery import write_gallery  # noqa: E402

write_pages(DOCS, ROOT)
write_gallery(DOCS, ROOT)   # runs every example: the gallery's results and times are this build's

project = "mamp"
author = "mamp contributors"
copyright = "mamp contributors, BSD-3-Clause"  # noqa: A001 (Sphinx's name)
release = version = mamp.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "numpydoc",
    "sphinx.ext.viewcode",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "README.md"]

myst_enable_extensions = ["colon_fence"]
myst_heading_anchors = 3          # [text](page.md#a-heading) links, as on the repository's web view

autodoc_member_order = "bysource"
autodoc_typehints = "signature"
# every member is listed, documented or not (a public function without a docstring still shows, and
# tests/test_api_docs.py asks for the docstring); a class's data attributes (dataclass fields) are left out by
# skip_members below: the class's numpydoc Parameters section describes them
autodoc_default_options = {"undoc-members": True}
numpydoc_show_class_members = False   # autodoc lists the members; numpydoc only formats the sections
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()

html_theme = "alabaster"
html_title = f"mamp {release}"
html_theme_options = {"description": "A reproducible-paper pipeline", "page_width": "1100px",
                      "sidebar_width": "230px"}

# Repository files that the site includes as pages: a link to the file from a page of docs/
# (written for the repository's web view) goes to the page.
INCLUDED_FILES = {"../CONTRIBUTING.md": "contributing.md"}


def link_included_files(app, docname: str, source: list[str]) -> None:
    for path, page in INCLUDED_FILES.items():
        source[0] = source[0].replace(f"]({path}", f"]({page}")


def skip_members(app, what: str, name: str, obj, skip: bool, options) -> bool | None:
    """Document what mamp defines, not what a module imports (a compiled class may not say where it is from),
    and no class data attributes (a dataclass's fields are its Parameters)."""
    if what == "class" and not (inspect.isroutine(obj) or inspect.isclass(obj) or isinstance(obj, property)):
        return True
    if what != "module" or not (inspect.isclass(obj) or inspect.isroutine(obj)):
        return None
    module = getattr(obj, "__module__", None)
    return True if not isinstance(module, str) or not module.startswith("mamp") else None


def setup(app) -> None:
    app.connect("source-read", link_included_files)
    app.connect("autodoc-skip-member", skip_members)
