"""Every path of the project, in one place.

The project root is the folder that holds the ``Snakefile``; it is found from the
environment variable ``MAMP_ROOT``, else from the working directory upwards, else from
the location of this package (an editable install in ``src/``).
"""

from __future__ import annotations

import os
from pathlib import Path


def project_root() -> Path:
    """The repository root (the folder with ``Snakefile`` and ``workflow/``)."""
    env = os.environ.get("MAMP_ROOT")
    if env:
        return Path(env).resolve()
    for folder in (Path.cwd(), *Path.cwd().parents):
        if (folder / "Snakefile").is_file() and (folder / "workflow").is_dir():
            return folder
    return Path(__file__).resolve().parents[3]


def config_file(root: Path | None = None) -> Path:
    return (root or project_root()) / "workflow" / "config" / "config.yaml"


def schema_file(root: Path | None = None) -> Path:
    return (root or project_root()) / "workflow" / "config" / "schema.yaml"


def results_dir(root: Path | None = None) -> Path:
    return (root or project_root()) / "results"


def scenario_dir(study: str, scenario: str, root: Path | None = None) -> Path:
    """``results/<study>/<scenario>/``: data.npz, metrics.json, trajectory.csv, provenance.json."""
    return results_dir(root) / study / scenario


def figures_dir(root: Path | None = None) -> Path:
    return (root or project_root()) / "figures"


def tables_dir(root: Path | None = None) -> Path:
    return (root or project_root()) / "tables"


def paper_dir(root: Path | None = None) -> Path:
    return (root or project_root()) / "paper"


def claims_file(root: Path | None = None) -> Path:
    return paper_dir(root) / "claims.yaml"


def errata_file(root: Path | None = None) -> Path:
    return paper_dir(root) / "errata.yaml"


def figure_file(name: str, suffix: str, root: Path | None = None) -> Path:
    """``figures/<name>.<suffix>`` with suffix pdf, png or csv (the plotted data)."""
    return figures_dir(root) / f"{name}.{suffix}"


def table_file(name: str, suffix: str, root: Path | None = None) -> Path:
    """``tables/<name>.<suffix>`` with suffix csv or md."""
    return tables_dir(root) / f"{name}.{suffix}"


RESULT_FILES = ("data.npz", "metrics.json", "trajectory.csv", "provenance.json")
FIGURE_SUFFIXES = ("pdf", "png", "csv")
TABLE_SUFFIXES = ("csv", "md")
