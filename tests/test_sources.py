"""The workflow's simulation inputs: the static import closure of a study (mamp.repro.sources)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from mamp.repro.sources import closure, study_simulation_sources

SRC = Path(__file__).resolve().parents[1] / "src"
SKIPPED = ("figures.py", "observations.py", "animation.py", "campaign.py")


def write(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


@pytest.fixture
def toy(tmp_path):
    """mamp.engine re-exports two modules' names; mamp.study uses one of them, lazily, and plots with another."""
    write(tmp_path, {
        "mamp/__init__.py": "",
        "mamp/engine/__init__.py": "from mamp.engine.fast import Fast\nfrom .slow import Slow\nLOCAL = 1\n",
        "mamp/engine/fast.py": "from mamp.engine import helpers\n",
        "mamp/engine/helpers.py": "",
        "mamp/engine/slow.py": "import mamp.engine.unused\n",
        "mamp/engine/unused.py": "",
        "mamp/study/__init__.py": "from mamp.study import simulation, figures\n",
        "mamp/study/simulation.py": "def run():\n    from mamp.engine import Fast\n    return Fast\n",
        "mamp/study/figures.py": "from mamp.engine import Slow\n",
    })
    return tmp_path


def names(files, root: Path) -> set[str]:
    return {str(Path(f).relative_to(root / "mamp")) for f in files}


def test_a_name_is_followed_to_the_module_that_defines_it_not_to_every_module_of_the_package(toy):
    found = names(study_simulation_sources("study", toy, ["figures.py"]), toy)
    assert found == {"__init__.py", "study/__init__.py", "study/simulation.py", "engine/__init__.py",
                     "engine/fast.py", "engine/helpers.py"}


def test_a_skipped_module_is_not_entered_even_where_the_study_imports_it(toy):
    with_figures = names(study_simulation_sources("study", toy), toy)
    assert {"study/figures.py", "engine/slow.py", "engine/unused.py"} <= with_figures


def test_a_name_defined_in_the_init_itself_takes_everything_the_init_imports(toy):
    write(toy, {"mamp/study/simulation.py": "from mamp.engine import LOCAL\n"})
    found = names(study_simulation_sources("study", toy, ["figures.py"]), toy)
    assert {"engine/fast.py", "engine/slow.py", "engine/unused.py"} <= found


def test_relative_imports_resolve_against_the_importer(toy):
    found = names(closure([toy / "mamp/engine/slow.py"], toy), toy)
    assert found == {"__init__.py", "engine/__init__.py", "engine/slow.py", "engine/unused.py"}


def test_an_unknown_study_is_an_error(toy):
    with pytest.raises(FileNotFoundError, match="no study package"):
        study_simulation_sources("nothing", toy)


def study_files(study: str) -> set[str]:
    return names(study_simulation_sources(study, SRC, SKIPPED), SRC)


def test_the_engine_is_an_input_of_the_nmpc_studies_and_not_of_the_others():
    assert not any(f.startswith("nmpc/") for s in ("consensus", "octopus", "omni", "quaternion", "uav")
                   for f in study_files(s))
    for study in ("nmpc_pose", "nmpc_cbf", "nmpc_lbf"):
        assert {"nmpc/ocp.py", "nmpc/solver.py"} <= study_files(study)
    assert "nmpc/closed_loop.py" in study_files("nmpc_cbf") and "nmpc/closed_loop.py" not in study_files("nmpc_lbf")
    assert "nmpc/learned.py" in study_files("nmpc_lbf") and "robots/lidar.py" in study_files("nmpc_lbf")
    assert "nmpc/barriers.py" in study_files("nmpc_cbf")
    assert "octopus/settings.py" in study_files("octopus") and "consensus/settings.py" in study_files("octopus")


@pytest.mark.parametrize("study", ["nmpc_pose", "nmpc_cbf", "nmpc_lbf", "quaternion"])
def test_a_shared_module_loaded_at_run_time_but_left_out_is_named_by_no_file_of_the_closure(study):
    """Import the study's simulation in a fresh interpreter. A shared module loaded then but not in the closure
    may only be a sibling the package's ``__init__`` loads: no file of the closure imports it by its name."""
    code = (f"import sys, mamp.{study}.simulation; "
            "print(' '.join(m for m in sys.modules if m.split('.')[:2][-1] in ('nmpc', 'robots')))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                            cwd=SRC.parent).stdout.split()
    files = study_files(study)
    left_out = [m for m in loaded if m.count(".") == 2 and m.replace("mamp.", "", 1).replace(".", "/") + ".py" not in files]
    text = "\n".join((SRC / "mamp" / f).read_text() for f in files if not f.endswith("__init__.py"))
    for module in left_out:
        package, name = module.split(".")[1:]
        assert f"{module} import" not in text and f"import {module}" not in text, module
        assert f"from .{name} import" not in text, module
