"""simulate(), simulate_batch() and spec() against the CLI."""
import json
import subprocess
import sys

import numpy as np
import pytest

import jumpsweep as js
from conftest import TINY_SEARCH, run_cli, set_args

KEYS = {"robot": "biarticular", "task": "vertical", "spring.stiffness": 8000}


def motions():
    """Three motions: two initial guesses and a perturbed one given as free points."""
    run = js.spec(KEYS)
    x = js.initial_guess(run, "hold-extend") + np.linspace(-0.1, 0.1, run.free_point_count)
    return [("linear", None), ("sequenced", None), ("free_points", x)]


@pytest.mark.parametrize("name,free", motions(), ids=lambda v: v if isinstance(v, str) else "")
def test_simulate_equals_the_cli_to_the_bit(name, free):
    run = js.spec(KEYS)
    if free is None:
        sim = js.simulate(run, init=name)
        cli_keys = {**KEYS, "init": name}
    else:
        sim = js.simulate(run, free)
        cli_keys = {**KEYS, "spline.free_points": free.tolist()}
    _, out, _ = run_cli("simulate", "--json", *set_args(cli_keys))
    expected = json.loads(out)
    if free is not None:
        assert expected["initial_guess"] == "free_points"
    # Equal as parsed JSON: every float equal to the bit (== on finite floats).
    assert sim.summary == expected
    assert sim.samples.shape == (round(run.t_final_s / run.dt_s) + 1, len(js.columns()))


def test_simulate_series_equals_the_cli_csv(tmp_path):
    csv = tmp_path / "s.csv"
    run_cli("simulate", "--csv", csv, *set_args(KEYS))
    header = csv.read_text().splitlines()[0].split(",")
    assert header == js.columns()
    cli = np.genfromtxt(csv, delimiter=",", skip_header=1)
    sim = js.simulate(js.spec(KEYS))
    # The CSV prints 10 significant digits.
    np.testing.assert_allclose(sim.samples, cli, rtol=1e-9, atol=1e-12, equal_nan=True)
    assert list(sim.frame().columns) == header


def test_bad_key_raises_value_error_naming_it():
    with pytest.raises(ValueError, match="spring.stifness"):
        js.spec({"spring.stifness": 1})
    with pytest.raises(ValueError, match="spring.stiffness"):
        js.spec({"spring.stiffness": -5})
    with pytest.raises(ValueError, match="robot"):
        js.simulate({"robot": "hexapod"})
    with pytest.raises(ValueError, match="init"):
        js.simulate(js.spec(), init="jumping-jack")
    with pytest.raises(ValueError, match="spring.stiffness"):
        js.spec({"spring.stiffness": object()})


def test_wrong_shaped_points_raise_with_the_expected_shape():
    run = js.spec()
    with pytest.raises(ValueError, match=r"free_points: expected shape \(15,\) or \(3, 5\).*got \(14,\)"):
        js.simulate(run, np.zeros(14))
    with pytest.raises(ValueError, match=r"got \(5, 3\)"):
        js.simulate(run, np.zeros((5, 3)))
    with pytest.raises(ValueError, match="not a finite number"):
        js.simulate(run, np.full(15, np.nan))
    with pytest.raises(ValueError, match=r"points: expected shape \(N, 15\) or \(N, 3, 5\), got \(15,\)"):
        js.simulate_batch(run, np.zeros(15))
    with pytest.raises(ValueError, match=r"points\[1\]"):
        js.simulate_batch(run, np.array([np.zeros(15), np.full(15, np.inf)]))


def test_errors_leave_the_interpreter_alive():
    """Bad input in a fresh interpreter: it raises, then goes on to exit 0."""
    code = (
        "import numpy as np, jumpsweep as js\n"
        "for bad in (lambda: js.spec({'nope': 1}), lambda: js.simulate(js.spec(), np.zeros(3)),\n"
        "            lambda: js.simulate_batch(js.spec(), np.zeros((2, 2))), lambda: js.Store('/nonexistent.db')):\n"
        "    try:\n        bad()\n    except ValueError:\n        pass\n"
        "print('alive')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "alive"


def test_batch_on_two_threads_equals_sequential_calls():
    run = js.spec(KEYS)
    rng = np.random.default_rng(7)
    # Around a tiny search's winner: small steps stay feasible, large ones do not.
    best = np.array(js.optimize({**KEYS, **TINY_SEARCH}, jobs=2).result["free_points"])
    scale = np.repeat([0.002, 0.3], 12)[:, None]
    points = best + scale * rng.normal(0, 1, (24, run.free_point_count))
    batch = js.simulate_batch(run, points, jobs=2)
    assert len(batch["performance"]) == 24
    for i, x in enumerate(points):
        s = js.simulate(run, x).summary
        assert batch["feasible"][i] == s["feasible"]
        assert batch["jump_height_m"][i] == s["jump_height_m"]
        assert batch["jump_distance_m"][i] == s["jump_distance_m"]
        assert batch["step_drift"][i] == s["step_drift"]
        assert batch["torque_ratio"][i] == s["torque_ratio"]
    # (N, 3, n) is the same motions; one thread is the same numbers.
    again = js.simulate_batch(run, points.reshape(24, 3, -1), jobs=1)
    for k in batch:
        np.testing.assert_array_equal(batch[k], again[k])
    assert batch["feasible"].any() and not batch["feasible"].all()  # both verdicts exercised


def test_spec_keys_and_the_key_table():
    run = js.spec(KEYS)
    assert run.keys["spring.stiffness"] == 8000
    assert js.spec(run, **{"spring.stiffness": 9000}).keys["spring.stiffness"] == 9000
    table = js.keys()
    assert list(table.columns)[0] == "name" and "spring.stiffness" in set(table["name"])
