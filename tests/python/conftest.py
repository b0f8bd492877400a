"""Fixtures of the Python module's tests (run by CTest: tests/CMakeLists.txt
sets PYTHONPATH to the build's python/ and JUMPSWEEP_BIN to the CLI)."""
import json
import os
import subprocess

import pytest

import jumpsweep as js

BIN = os.environ.get("JUMPSWEEP_BIN", "build/jumpsweep")
SOURCE_DIR = os.environ.get("JUMPSWEEP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

# A search small enough for a test (a fraction of a second), still every stage.
TINY_SEARCH = {"search.evaluations": 200, "starts": 1, "search.polish": 1, "solver.max_iterations": 4}


def run_cli(*args, check=True):
    """The CLI's (exit code, stdout, stderr)."""
    p = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"jumpsweep {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def set_args(keys):
    """Run keys as the CLI's --set arguments (values as JSON)."""
    out = []
    for k, v in keys.items():
        out += ["--set", f"{k}={json.dumps(v)}"]
    return out


def without_wall_times(doc):
    """The document with every wall-clock time removed (the only thing that varies)."""
    if isinstance(doc, dict):
        return {k: without_wall_times(v) for k, v in doc.items() if "wall_time" not in k}
    if isinstance(doc, list):
        return [without_wall_times(v) for v in doc]
    return doc


@pytest.fixture
def tiny_db(tmp_path):
    """A database with a 2 x 2 biarticular sweep named table4 (tiny searches)."""
    sweep = {"name": "table4", "title": "a tiny Table IV",
             "base": {"task": "vertical", "robot": "biarticular", **TINY_SEARCH, "search.evaluations": 300},
             "grid": {"spring.activation_angle_deg": [-80, -100], "spring.stiffness": [5000, 10000]}}
    db = tmp_path / "tiny.db"
    report = js.run_sweep(sweep, db, jobs=2)
    assert report["runs"] == 4
    return db
