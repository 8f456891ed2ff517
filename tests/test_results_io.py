"""Results I/O round trip and provenance sidecar."""

import json

import numpy as np
import pandas as pd
import pytest

from mamp.repro.errors import ResultsError
from mamp.repro.provenance import provenance_record
from mamp.repro.results import SimulationResult, load_result, save_result


def test_round_trip(tmp_path):
    trajectory = pd.DataFrame({"t": [0.0, 1.0], "agent": ["a", "a"], "x": [0.0, 1.0], "y": [0.0, 2.0], "theta": [0, 0]})
    result = SimulationResult({"t": np.arange(3.0)}, {"n": 3, "ok": True, "bad": float("nan"), "x": np.float64(1.5)},
                              trajectory, {"git_revision": "abc"})
    written = save_result(result, tmp_path / "run")
    assert [p.name for p in written] == ["data.npz", "metrics.json", "trajectory.csv", "provenance.json"]
    back = load_result(tmp_path / "run")
    np.testing.assert_array_equal(back.arrays["t"], np.arange(3.0))
    assert back.metrics == {"n": 3, "ok": True, "bad": None, "x": 1.5}
    assert list(back.trajectory.columns) == ["t", "agent", "x", "y", "theta"]
    assert back.provenance["git_revision"] == "abc"


def test_trajectory_needs_the_tidy_columns():
    with pytest.raises(ValueError, match="lacks the columns"):
        SimulationResult({}, {}, pd.DataFrame({"t": [0.0]}))


def test_missing_results_say_how_to_make_them(tmp_path):
    with pytest.raises(ResultsError, match="run the scenario first"):
        load_result(tmp_path / "nothing")


def test_provenance_records_versions_hash_and_revision():
    record = provenance_record("consensus", "asu", {"gain": 0.25})
    assert record["params_hash"] and record["git_revision"]
    assert "numpy" in record["packages"] and record["python"].startswith("3.")
    json.dumps(record)


def test_object_arrays_are_stored_as_numbers_or_text(tmp_path):
    result = SimulationResult({"names": np.array(["a", "bc"], dtype=object), "mixed": np.array([1, 2.5], dtype=object)}, {})
    save_result(result, tmp_path)
    back = load_result(tmp_path)
    assert back.arrays["names"].tolist() == ["a", "bc"]
    assert back.arrays["mixed"].dtype == float
    with pytest.raises(TypeError, match="bad"):
        save_result(SimulationResult({"bad": np.array([1, "x"], dtype=object)}, {}), tmp_path)
