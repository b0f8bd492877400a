"""A notebook-style walk through jumpsweep from Python (docs/python.md).

Loads the paper's database (scripts/reproduce.sh writes out/paper.db), plots
Table IV (biarticular vertical jump: activation angle x stiffness) as a heat
map, and replays the best motion at a finer step. Run it as a script:

    PYTHONPATH=build/python python3 examples/notebook.py --db out/paper.db --out out/notebook

or paste its cells (# %%) into Jupyter. Needs matplotlib (Debian's
python3-matplotlib); figures are written to --out, never shown.
"""
# %%
import argparse
import json
import os

import matplotlib
matplotlib.use("Agg")  # headless: files only
import matplotlib.pyplot as plt
import numpy as np

import jumpsweep as js

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--db", default=os.environ.get("JUMPSWEEP_DB", "out/paper.db"))
parser.add_argument("--out", default="out/notebook")
parser.add_argument("--sweep", default="table4")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

# %% Table IV from the database, as a pandas DataFrame
store = js.Store(args.db)  # read-only
cells = store.query(sweep=args.sweep,
                    columns=["key", "status", "performance_m", "activation_angle_deg", "stiffness"])
print(cells.to_string(index=False))

# The run's value is its best feasible motion's J_perf; an infeasible run has none.
cells["value_m"] = cells["performance_m"].where(cells["status"] == "ok")
table = cells.pivot(index="activation_angle_deg", columns="stiffness", values="value_m")
table = table.sort_index(ascending=False)

# %% The heat map
fig, ax = plt.subplots(figsize=(5.5, 4))
image = ax.imshow(table.to_numpy(dtype=float), cmap="viridis", aspect="auto")
ax.set_xticks(range(len(table.columns)), [f"{k:g}" for k in table.columns])
ax.set_yticks(range(len(table.index)), [f"{a:g}" for a in table.index])
ax.set_xlabel("spring stiffness k (N/m)")
ax.set_ylabel("activation angle θ0 (deg)")
for (i, j), v in np.ndenumerate(table.to_numpy(dtype=float)):
    ax.text(j, i, "infeasible" if np.isnan(v) else f"{v:.3f}", ha="center", va="center",
            color="w", fontsize=8)
fig.colorbar(image, ax=ax, label="jump height (m)")
ax.set_title(f"{args.sweep}: jump height of the best feasible motion")
fig.tight_layout()
heat_map = os.path.join(args.out, f"{args.sweep}_heat_map.png")
fig.savefig(heat_map, dpi=120)
print("heat map written to", heat_map)

# %% The best motion, replayed at h and at h/8
ok = cells[cells["status"] == "ok"]
if ok.empty:
    raise SystemExit(f"no feasible run in sweep {args.sweep}: nothing to replay")
best = ok.loc[ok["performance_m"].idxmax()]
run = js.spec(store.spec(best["key"]))
free = np.array(json.loads(
    store.query(where=[f"key = '{best['key']}'"], columns=["free_points_json"])["free_points_json"][0]))
at_h = js.simulate(run, free)
fine = js.simulate(js.spec(run, dt=run.dt_s / 8), free)
print(f"best cell: theta0 = {best['activation_angle_deg']:g} deg, k = {best['stiffness']:g} N/m")
print(f"  stored value {best['performance_m']:.4f} m; replayed at h {at_h.summary['jump_height_m']:.4f} m, "
      f"at h/8 {fine.summary['jump_height_m']:.4f} m "
      f"({100 * (fine.summary['jump_height_m'] / at_h.summary['jump_height_m'] - 1):+.2f} %)")
print("  feasible on the step ladder:", at_h.feasible)

fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
for sim, label in ((at_h, "h"), (fine, "h/8")):
    f = sim.frame()
    top.plot(f["t_s"], f["com_z_m"], label=f"COM height, {label}")
    for joint in ("hip", "knee", "ankle"):
        bottom.plot(f["t_s"], f[f"tau_{joint}_Nm"], label=f"{joint}, {label}")
top.set_ylabel("COM height (m)")
top.legend(fontsize=7)
bottom.set_ylabel("joint torque (N m)")
bottom.set_xlabel("t (s)")
bottom.legend(fontsize=6, ncol=2)
fig.tight_layout()
replay = os.path.join(args.out, f"{args.sweep}_best_replay.png")
fig.savefig(replay, dpi=120)
print("replay written to", replay)
