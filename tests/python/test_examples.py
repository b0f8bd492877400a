"""The examples run headless (figures to a temporary folder, output discarded)."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def run_example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", name), *map(str, args)],
                       capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_notebook(tiny_db, tmp_path):
    out = run_example("notebook.py", "--db", tiny_db, "--out", tmp_path)
    assert (tmp_path / "table4_heat_map.png").stat().st_size > 1000
    assert (tmp_path / "table4_best_replay.png").stat().st_size > 1000
    assert "replayed at h" in out


def test_differential_evolution():
    out = run_example("differential_evolution.py", "--maxiter", 3, "--popsize", 2)
    assert "the engine's verdict on it: feasible" in out
