"""The built distributions: `python -m build` (an sdist, then the wheel from that sdist) of a copy of the
working tree carries every file of ``src/mamp`` (the templates of ``mamp new-study`` are package data) with the
metadata of ``pyproject.toml``. Installing that wheel and running it outside the source tree is
``tools/check_install.sh`` (``make check-install``, about 30 s), which the suite does not run."""

from __future__ import annotations

import subprocess
import sys
import tarfile
import tomllib
import zipfile
from email.parser import Parser
from pathlib import Path

import pytest
from packaging.specifiers import SpecifierSet

import mamp

ROOT = Path(__file__).resolve().parents[1]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def project_files() -> list[str]:
    """The files of the working tree that git tracks or would track (what tools/check_install.sh copies)."""
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                            check=True, capture_output=True, text=True).stdout.split("\0")
    return [name for name in listed if name and (ROOT / name).is_file()]


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict[str, Path]:
    """The sdist and the wheel that `python -m build --no-isolation` makes from a copy of the tree (seconds)."""
    try:
        import build  # noqa: F401
    except ImportError:
        pytest.fail("build is missing: environment.lock pins it (make venv installs it)")
    work = tmp_path_factory.mktemp("build")
    copy = work / "src"
    for name in project_files():
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        (copy / name).write_bytes((ROOT / name).read_bytes())
    run = subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--outdir", str(work / "dist"), str(copy)],
                         cwd=work, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    (wheel,) = (work / "dist").glob("mamp-*-py3-none-any.whl")
    (sdist,) = (work / "dist").glob("mamp-*.tar.gz")
    return {"wheel": wheel, "sdist": sdist}


def package_files() -> set[str]:
    """Every file under src/mamp, as a path inside the package (mamp/...)."""
    return {name.removeprefix("src/") for name in project_files()
            if name.startswith("src/mamp/") and "__pycache__" not in name}


def wheel_metadata(wheel: Path):
    with zipfile.ZipFile(wheel) as z:
        return Parser().parsestr(z.read(f"mamp-{mamp.__version__}.dist-info/METADATA").decode())


def test_the_wheel_carries_every_file_of_the_package(built):
    with zipfile.ZipFile(built["wheel"]) as z:
        names = set(z.namelist())
    files = package_files()
    templates = {f for f in files if f.startswith("mamp/repro/study_template/") and f.endswith(".tmpl")}
    assert templates, "mamp new-study's templates are not in src/mamp/repro/study_template"
    assert files - names == set(), "missing from the wheel (package data not declared in pyproject.toml?)"
    assert {n for n in names if not n.startswith(f"mamp-{mamp.__version__}.dist-info/")} == files, \
        "the wheel holds files that src/mamp does not"


def test_the_sdist_carries_the_package_and_what_builds_it(built):
    with tarfile.open(built["sdist"]) as t:
        top = f"mamp-{mamp.__version__}/"
        names = {m.name.removeprefix(top) for m in t.getmembers() if m.isfile()}
    assert {"pyproject.toml", "README.md", "LICENSE"} <= names
    assert {f"src/{f}" for f in package_files()} <= names


def test_the_wheel_metadata_is_pyproject_s(built):
    meta = wheel_metadata(built["wheel"])
    assert built["wheel"].name == f"mamp-{mamp.__version__}-py3-none-any.whl"
    assert meta["Name"] == "mamp" and meta["Version"] == mamp.__version__
    assert SpecifierSet(meta["Requires-Python"]) == SpecifierSet(PROJECT["requires-python"])
    assert meta["License-Expression"] == "BSD-3-Clause"
    assert sorted(meta.get_all("Classifier")) == sorted(PROJECT["classifiers"])
    assert sorted(meta.get_all("Provides-Extra")) == sorted(PROJECT["optional-dependencies"])
    with zipfile.ZipFile(built["wheel"]) as z:
        entry_points = z.read(f"mamp-{mamp.__version__}.dist-info/entry_points.txt").decode()
    assert "[console_scripts]\nmamp = mamp.cli:main" in entry_points
