"""optimize() and run_sweep() against the CLI, and Ctrl-C."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

import jumpsweep as js
from conftest import TINY_SEARCH, run_cli, set_args, without_wall_times


@pytest.mark.parametrize("keys", [
    {"robot": "biarticular", "task": "vertical", "seed": 3, **TINY_SEARCH},
    {"robot": "conventional", "task": "broad", "seed": 0, **TINY_SEARCH},
])
def test_optimize_equals_the_cli(keys):
    _, out, _ = run_cli("optimize", "--json", "--jobs", 2, *set_args(keys))
    cli = json.loads(out)
    opt = js.optimize(js.spec(keys), jobs=2)
    assert opt.result["run_key"] == cli["run_key"] == js.spec(keys).run_key
    for start in cli["search_progress"]:
        start.pop("wall_time_s", None)
    assert without_wall_times(opt.result) == without_wall_times(cli)
    run = js.spec(keys)
    assert len(opt.samples) == round(run.t_final_s / run.dt_s) + 1 and not opt.stored


def test_optimize_stores_and_reuses(tmp_path):
    db = tmp_path / "o.db"
    keys = {"robot": "biarticular", **TINY_SEARCH}
    first = js.optimize(keys, db=db, jobs=2)
    assert first.stored
    assert js.Store(db).status(first.result["run_key"]) == first.result["status"]
    # A compatible run (same masses, task, timing, limits) starts also from the stored winner.
    other = js.optimize({**keys, "spring.stiffness": 7000}, db=db, jobs=2)
    assert "stored motion" in other.notes
    assert any(s["origin"] == "stored" for s in other.result["starts"])
    with pytest.raises(ValueError, match="design"):
        js.optimize(keys, **{"spring.stiffness": [1, 2]})
    with pytest.raises(ValueError, match="jobs"):
        js.optimize(keys, jobs=-1)


def test_run_sweep_resumes_like_the_cli(tmp_path):
    sweep = {"name": "s", "base": {"robot": "biarticular", **TINY_SEARCH},
             "grid": {"spring.stiffness": [4000, 9000]}}
    db = tmp_path / "s.db"
    seen = []
    first = js.run_sweep(sweep, db, jobs=2, progress=seen.append)
    assert first["runs"] == 2 and first["ok"] + first["infeasible"] + first["failed"] == 2
    assert first["cross_seed"]["done"] and seen and seen[-1]["final"]
    again = js.run_sweep(sweep, db, jobs=2)
    assert again["ok"] + again["infeasible"] + again["failed"] == 0  # all finished: nothing rerun
    path = tmp_path / "s.json"
    path.write_text(json.dumps(sweep))
    code, _, err = run_cli("run", path, "--db", db, "--jobs", 2)
    assert code == 0 and "ok 0, infeasible 0, failed 0" in err
    with pytest.raises(ValueError, match="grid.spring.stiffness"):
        js.run_sweep({"name": "bad", "grid": {"spring.stiffness": [-1]}}, tmp_path / "bad.db")
    assert not (tmp_path / "bad.db").exists()  # bad input writes nothing


def test_ctrl_c_stops_optimize_and_returns_the_run_to_pending(tmp_path):
    db = tmp_path / "i.db"
    code = (
        "import jumpsweep as js, sys\n"
        f"keys = {{'robot': 'biarticular', 'search.evaluations': 400000}}\n"
        "started = lambda p: (sys.stdout.write('started\\n'), sys.stdout.flush()) if p['tasks_done'] else None\n"
        "try:\n"
        f"    js.optimize(keys, db={str(db)!r}, jobs=2, progress=started)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted'); sys.exit(130)\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                         env=os.environ.copy())
    assert p.stdout.readline().strip() == "started"
    t0 = time.time()
    p.send_signal(signal.SIGINT)
    rest, _ = p.communicate(timeout=60)
    assert p.returncode == 130 and "interrupted" in rest
    assert time.time() - t0 < 30  # stopped at the next task, not at the end of 400000 evaluations
    statuses = js.Store(db).query(columns=["key", "status"])
    assert list(statuses["status"]) == ["pending"]
