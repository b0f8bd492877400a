"""jumpsweep from Python: the engine's run keys, simulation, optimization,
sweeps and database, with NumPy arrays and pandas frames (docs/python.md).

    import sys; sys.path.insert(0, "build/python")   # or PYTHONPATH=build/python
    import jumpsweep as js
    spec = js.spec({"robot": "biarticular", "task": "vertical"})
    m = js.simulate(spec)                  # m.summary (dict), m.series (arrays), m.frame()

Every call goes to the same C++ functions as the command line (engine/run/):
nothing is reimplemented here. Bad input raises ValueError naming the key,
the database's own failures DatabaseError, and Ctrl-C stops long work the
way SIGINT stops the CLI (finished runs kept, in-flight ones pending).
"""

import os as _os
import sys as _sys

import numpy as _np

from . import _jumpsweep as _core
from ._jumpsweep import DatabaseError, Spec

__version__ = _core.__version__
__all__ = ["keys", "spec", "simulate", "simulate_batch", "optimize", "run_sweep", "Store",
           "validate", "report", "cli", "columns", "Spec", "Simulation", "Optimization",
           "DatabaseError"]


def keys():
    """The run-key table as a pandas DataFrame (one row per key), as `jumpsweep keys`."""
    import pandas as pd
    table = pd.DataFrame(_core.keys())
    return table[["name"] + [c for c in table.columns if c != "name"]]


def columns():
    """The time series' column names (as in `simulate --csv`), with their units."""
    return list(_core._columns())


def spec(keys=None, **more):
    """A validated run: `spec({"spring.stiffness": 500, ...})` or `spec(robot="biarticular")`.

    Keys are the CLI's run keys (`jumpsweep keys`); unknown or bad values raise
    ValueError naming the key, exactly as `--set` does. A Spec is passed as is.
    """
    if isinstance(keys, Spec):
        if more:
            merged = dict(keys.keys)
            merged.update(more)
            return _core._spec(merged)
        return keys
    if keys is None:
        keys = {}
    if not isinstance(keys, dict):
        raise ValueError("spec: keys must be a dict of run keys (or a Spec), got %s" % type(keys).__name__)
    merged = dict(keys)
    merged.update(more)
    return _core._spec(merged)


def _series(samples):
    names = _core._columns()
    return {name: samples[:, i] for i, name in enumerate(names)}


def _frame(samples):
    import pandas as pd
    return pd.DataFrame(samples, columns=_core._columns())


class Simulation:
    """One motion simulated at h and judged on the step ladder.

    summary: the dict `jumpsweep simulate --json` prints (feasible, violations,
             ladder, jump height, peaks, flights, touchdowns...);
    samples: the (steps, columns) time series at h, as a NumPy array;
    series:  the same by column name; frame(): as a pandas DataFrame.
    """

    def __init__(self, summary, samples):
        self.summary = summary
        self.samples = samples

    @property
    def series(self):
        """{column name: (steps,) array}, views of `samples` (built on use)."""
        return _series(self.samples)

    @property
    def feasible(self):
        return self.summary["feasible"]

    def frame(self):
        return _frame(self.samples)

    def __repr__(self):
        s = self.summary
        return "<Simulation feasible=%s jump_height_m=%.4f jump_distance_m=%.4f>" % (
            s["feasible"], s["jump_height_m"], s["jump_distance_m"])


def simulate(run, free_points=None, init="linear"):
    """Simulate one motion and judge it (MODEL.md §7), as `jumpsweep simulate --json`.

    run: a Spec, or a dict of run keys. free_points: the motion's free control
    points, shape (3 * num_free,) or (3, num_free), hip/knee/ankle-major, rad;
    None: the spec's `free_points` key, else the initial guess `init`
    (linear, hold-extend or sequenced). Returns a Simulation.
    """
    run = spec(run)
    summary, samples = _core._simulate(run, free_points, init)
    return Simulation(summary, samples)


def initial_guess(run, init="linear"):
    """The free points of an initial guess (or the spec's free_points key), shape (3 * num_free,)."""
    return _core._initial_guess(spec(run), init)


def simulate_batch(run, points, jobs=0):
    """Judge N motions in parallel on the engine's worker threads (GIL released).

    points: shape (N, 3 * num_free) or (N, 3, num_free), rad. jobs: threads,
    0 = all cores. Returns a dict of NumPy arrays of length N: performance
    (the run's value at h, m), feasible (on the step ladder), violation
    (graded, 0 iff feasible), simulated, jump_height_m, jump_distance_m,
    torque_ratio, velocity_ratio, step_drift. Each entry equals what
    simulate() gives for that motion, whatever `jobs` is.
    """
    return _core._simulate_batch(spec(run), points, jobs)


class Optimization:
    """One run's optimization, as `jumpsweep optimize --json`.

    result:  that JSON document as a dict (run_key, status, performance_m,
             free_points, starts, ladder, ...);
    samples/series/frame(): the winner's time series at h;
    notes:   what the run said (stored motions used, a run already stored);
    stored:  whether it was written to the database given.
    """

    def __init__(self, result, samples, notes, stored):
        self.result = result
        self.samples = samples
        self.notes = notes
        self.stored = stored

    @property
    def series(self):
        """{column name: (steps,) array} of the winner's time series."""
        return _series(self.samples)

    def frame(self):
        return _frame(self.samples)

    def __repr__(self):
        r = self.result
        return "<Optimization %s status=%s performance_m=%s>" % (
            r.get("run_key", "")[:12], r.get("status"), r.get("performance_m"))


def _print_progress(p):
    _sys.stderr.write("\roptimize: %d tasks, %.1f s" % (p["tasks_done"], p["elapsed_s"]))
    _sys.stderr.flush()


def optimize(run, jobs=0, db=None, reuse=True, progress=None, quiet=True, **design):
    """One multi-start optimization (MODEL.md §5-§8), as `jumpsweep optimize`.

    run: a Spec or a dict of run keys (a `design` key for co-design).
    jobs: threads (0: all cores). db: also store the run in this database and
    start from its compatible runs' winners (reuse). progress: called about
    every 0.1 s with {"tasks_done", "evaluation_budget", "elapsed_s"};
    quiet=False prints the run's notes and a progress line to stderr.
    Ctrl-C stops it at the next task (KeyboardInterrupt; a claimed database
    run is pending again). Returns an Optimization.
    """
    if design:
        raise ValueError("optimize: unknown argument(s) %s (design keys go in the spec's 'design' key)"
                         % ", ".join(sorted(design)))
    if progress is None and not quiet:
        progress = _print_progress
    result, samples, notes, stored = _core._optimize(spec(run), jobs, _os.fspath(db) if db else "",
                                                     reuse, progress, quiet)
    if not quiet:
        _sys.stderr.write("\n")
    return Optimization(result, samples, notes, stored)


def run_sweep(sweep, db, jobs=0, retry_failed=False, reuse=True, cross_seed=True,
              cross_seed_passes=8, allow_large=False, progress=None, quiet=True):
    """Run a sweep into a database, as `jumpsweep run` (resumable: finished runs are skipped).

    sweep: a sweep file's path or a sweep as a dict (docs/sweeps.md). progress:
    called about every 0.1 s with {"ok", "infeasible", "failed", "running",
    "to_run", "elapsed_s", "final"}. Ctrl-C keeps the finished runs and returns
    in-flight ones to pending (KeyboardInterrupt). Returns a dict: this
    process's ok/infeasible/failed counts, the cross-seeding's passes, and the
    sweep's runs still unfinished or failed in the database.
    """
    return _core._run_sweep(sweep, _os.fspath(db), jobs, retry_failed, reuse, cross_seed,
                            cross_seed_passes, allow_large, progress, quiet)


class Store:
    """A jumpsweep database (docs/database.md), read-only by default.

    runs()/results()/query() return pandas DataFrames through the engine's own
    query builder (values bound as parameters, columns checked), sql() one
    read-only SELECT under the CLI's limits, samples(key) a run's time series.
    """

    def __init__(self, path, read_only=True):
        self.path = _os.fspath(path)
        self._s = _core._Store(self.path, read_only)

    @staticmethod
    def _frame(table):
        import pandas as pd
        return pd.DataFrame(table["rows"], columns=table["columns"])

    def query(self, where=(), columns=(), order_by="", limit=-1, sweep=""):
        """Runs left-joined with their results, as `jumpsweep query`.

        where: "COLUMN OP VALUE" strings (OP in = != < <= > >= ~), ANDed, each
        VALUE bound as a parameter; columns: names from query_columns() or run
        key names (e.g. "spring.r_knee"); order_by: a column, "-col" descending.
        """
        if isinstance(where, str):
            where = [where]
        if isinstance(columns, str):
            columns = [c for c in columns.split(",") if c]
        return self._frame(self._s.query(sweep or "", list(where), list(columns), order_by or "",
                                         int(limit)))

    def query_columns(self):
        return list(self._s.query_columns())

    def runs(self, sweep=""):
        """Every run (of one sweep, in sweep order) with every query column."""
        return self.query(columns=self.query_columns(), sweep=sweep)

    def results(self, sweep=""):
        """The runs that have a result (status ok or infeasible), every query column."""
        df = self.runs(sweep)
        return df[df["status"].isin(["ok", "infeasible"])].reset_index(drop=True)

    def sweeps(self):
        return list(self._s.sweeps())

    def resolve_key(self, prefix):
        return self._s.resolve_key(prefix)

    def status(self, key):
        return self._s.status(self.resolve_key(key))

    def spec(self, key):
        """A run's canonical keys (a dict; spec(store.spec(key)) rebuilds the Spec)."""
        return self._s.spec(self.resolve_key(key))

    def samples(self, key):
        """A run's stored time series as a DataFrame (the winner at h)."""
        return _frame(self._s.samples(self.resolve_key(key)))

    def sql(self, statement, timeout_s=60.0, max_rows=1000000, max_bytes=256 << 20):
        """One read-only SELECT, as `jumpsweep sql` (an authorizer refuses writes)."""
        return self._frame(_core._sql(self.path, statement, timeout_s, max_rows, max_bytes))

    def __repr__(self):
        return "<jumpsweep.Store %s>" % self.path


class CommandError(RuntimeError):
    """A CLI command called from Python ended with a non-zero exit code."""

    def __init__(self, code, stderr):
        super().__init__("jumpsweep exited with %d: %s" % (code, stderr.strip()))
        self.code = code
        self.stderr = stderr


def cli(*args):
    """`jumpsweep ARGS...` in this process (not `run`: use run_sweep). Returns its stdout.

    Its stderr goes to sys.stderr; exit code 2 (bad input) raises ValueError,
    any other non-zero code CommandError.
    """
    args = [_os.fspath(a) if hasattr(a, "__fspath__") else str(a) for a in args]
    if args and args[0] == "run":
        raise ValueError("cli: use run_sweep() for `run` (it is interruptible and keeps Python's signals)")
    code, out, err = _core._cli(args)
    if err:
        _sys.stderr.write(err)
    if code == 2:
        raise ValueError(err.strip() or "jumpsweep: bad input")
    if code != 0:
        raise CommandError(code, err)
    return out


def validate(db, run=None, *args):
    """`jumpsweep validate`: a stored run (or every run) re-simulated at finer steps and in MuJoCo.

    Extra CLI options go in args, e.g. validate("paper.db", "3f2a", "--no-mujoco").
    Returns its report text.
    """
    return cli("validate", *([run] if run else []), "--db", db, *args)


def report(db, table="all", *args):
    """`jumpsweep report`: e.g. report("paper.db", "table4"), or
    report(db, "all", "--format", "html", "--out", "out/html").

    Returns its stdout (the tables, or nothing when it writes files).
    """
    return cli("report", table, "--db", db, *args)
