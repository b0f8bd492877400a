"""The Python module's cost per call against the C++ benchmark of the same
work (docs/python.md, reports/python.md). Run by hand on an idle machine:

    PYTHONPATH=build/python python3 tests/bench/python_bench.py build/tests/jumpsweep_bench

simulate overhead = (time per simulate() call) - (BM_SimulateRun, the same
simulation, judgement, summary and rows in C++), for the default 100-step
motion and a 4-step one where fixed costs dominate; simulate_batch speed-up =
(256 motions on 1 thread) / (the same on 2). Each figure is the best of
--repeats repeats (the least disturbed), after a warm-up.
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import jumpsweep as js

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("bench", help="the C++ benchmark binary (build/tests/jumpsweep_bench)")
parser.add_argument("--repeats", type=int, default=7)
parser.add_argument("--batch", type=int, default=256)
args = parser.parse_args()


def cpp_us(name):
    out = subprocess.run([args.bench, f"--benchmark_filter=^{name}$", "--benchmark_format=json",
                          f"--benchmark_repetitions={args.repeats}", "--benchmark_min_time=0.5"],
                         capture_output=True, text=True, check=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return min(b["real_time"] for b in runs)  # microseconds


def best_of(fn, calls):
    fn()
    best = float("inf")
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best


cases = [("0.5 s motion (100 steps)", {"robot": "biarticular"}, "BM_SimulateRun/0", 300),
         ("0.02 s motion (4 steps)", {"robot": "biarticular", "t_final": 0.02}, "BM_SimulateRun/1", 3000)]
print(f"host: {os.uname().nodename}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
for label, keys, bench, calls in cases:
    run = js.spec(keys)
    x = js.initial_guess(run, "hold-extend")
    py = best_of(lambda: js.simulate(run, x), calls) * 1e6
    cpp = cpp_us(bench)
    print(f"simulate, {label}: Python {py:.1f} us/call, C++ {cpp:.1f} us/call, overhead {py - cpp:.1f} us "
          f"({py / cpp:.3f}x)")

run = js.spec({"robot": "biarticular"})
rng = np.random.default_rng(0)
points = js.initial_guess(run, "hold-extend") + rng.normal(0, 0.05, (args.batch, run.free_point_count))
one = best_of(lambda: js.simulate_batch(run, points, jobs=1), 1)
two = best_of(lambda: js.simulate_batch(run, points, jobs=2), 1)
per_motion = cpp_us("BM_JudgeRun/0")
print(f"simulate_batch, {args.batch} motions: 1 thread {one * 1e3:.1f} ms ({one / args.batch * 1e6:.1f} us/motion; "
      f"C++ BM_JudgeRun {per_motion:.1f} us), 2 threads {two * 1e3:.1f} ms: speed-up {one / two:.2f}x")
