"""Your own optimizer over jumpsweep's motions: SciPy's differential evolution
with simulate_batch as its vectorized objective (docs/python.md).

Each generation's population is judged in one simulate_batch call, on all
cores with the GIL released. The objective is the engine's own verdict: a
feasible motion scores -J_perf (m), an infeasible one 1 + its graded
violation, so any feasible motion beats any infeasible one (the ranking the
engine's own search uses, MODEL.md §8). The winner is then judged by the
engine exactly as any run's winner is: simulate() on the full step ladder.

    PYTHONPATH=build/python python3 examples/differential_evolution.py --maxiter 30

Needs SciPy (Debian's python3-scipy).
"""
import argparse
import time

import numpy as np
from scipy.optimize import differential_evolution

import jumpsweep as js

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--robot", default="biarticular")
parser.add_argument("--task", default="vertical")
parser.add_argument("--maxiter", type=int, default=30, help="generations")
parser.add_argument("--popsize", type=int, default=4, help="population = popsize x 15")
parser.add_argument("--width", type=float, default=0.6, help="search box: the linear guess +- this, rad")
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--jobs", type=int, default=0, help="threads (0: all cores)")
args = parser.parse_args()

run = js.spec(robot=args.robot, task=args.task)
x0 = js.initial_guess(run, "hold-extend")
bounds = [(x - args.width, x + args.width) for x in x0]
calls = 0


def objective(population):
    """population: (15, S) from SciPy's vectorized mode; returns S scores."""
    global calls
    calls += population.shape[1]
    v = js.simulate_batch(run, population.T, jobs=args.jobs)
    return np.where(v["feasible"], -v["performance"], 1.0 + v["violation"])


t0 = time.time()
best = differential_evolution(objective, bounds, x0=x0, maxiter=args.maxiter, popsize=args.popsize,
                              seed=args.seed, vectorized=True, updating="deferred", polish=False,
                              tol=0)
elapsed = time.time() - t0
final = js.simulate(run, best.x)
print(f"differential evolution: {calls} motions judged in {elapsed:.1f} s "
      f"({calls / elapsed:.0f} per s), {best.nit} generations")
print(f"best score {best.fun:.4f}; the engine's verdict on it: feasible {final.feasible}, "
      f"jump height {final.summary['jump_height_m']:.4f} m, step drift {final.summary['step_drift']:.4f}")
for v in final.summary["violations"]:
    print("  -", v)
