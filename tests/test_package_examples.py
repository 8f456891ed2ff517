"""Every script in examples/ runs as a user would run it (python examples/<name>.py), in seconds."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))


def run_example(path: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(path), *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)


def test_there_are_examples():
    assert EXAMPLES


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_runs(path):
    completed = run_example(path)
    assert completed.returncode == 0, completed.stderr[-3000:]


@pytest.mark.parametrize("d_min", [0.4, 0.7])
def test_nmpc_swap_reaches_the_goals_keeping_its_own_distance(d_min):
    completed = run_example(ROOT / "examples" / "nmpc_swap.py", "--json", "--d-min", str(d_min))
    assert completed.returncode == 0, completed.stderr[-3000:]
    summary = json.loads(completed.stdout.strip().splitlines()[-1])
    assert summary["parameters"] == {"x0": [6, 1], "x_ref": [6, 1], "d_min": [1, 1]}  # two robots, 3 states each
    assert summary["arrived"] and max(summary["final_position_error_m"]) < summary["tolerance_m"]
    assert summary["solver_failures"] == 0
    assert summary["min_distance_sampled_m"] >= d_min - 1e-6          # Eq. (3.68) at every sample
    assert summary["min_distance_continuous_m"] >= 0.95 * d_min       # and nearly so between samples
    assert summary["max_speed_mps"] <= summary["v_max_mps"] + 1e-6
