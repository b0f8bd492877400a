"""The leg study's tables and figure from its database (docs/leg.md), through
the Python module: per leg, the conventional and the biarticular robot's
value (the best feasible motion of the leg's cross-seeded runs), against
the thigh fraction thigh / (thigh + calf) at the paper's total, and against
the foot length.

    PYTHONPATH=build/python python3 scripts/leg_study.py out/leg/leg.db --out out/leg
"""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import jumpsweep as js

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("db")
parser.add_argument("--out", default="out/leg")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

store = js.Store(args.db)
cols = ["key", "robot", "seed", "status", "performance_m", "leg.thigh", "leg.calf", "leg.heel", "leg.toe",
        "q_start", "wall_time_s", "free_points_json", "design", "design_json"]
everything = store.query(sweep="leg_study", columns=cols)
codesign = everything[everything["design"].notna()].copy()  # the co-design runs (leg/codesign.json)
codesign["value_m"] = codesign["performance_m"].where(codesign["status"] == "ok")
runs = everything[everything["design"].isna()].copy()
defaults = {"leg.thigh": 0.254, "leg.calf": 0.255, "leg.heel": 0.100, "leg.toe": 0.100}
for k, v in defaults.items():  # a key at its default is left out of the spec: NULL here
    runs[k] = runs[k].fillna(v).astype(float)
runs["value_m"] = runs["performance_m"].where(runs["status"] == "ok")
runs["thigh_fraction"] = (runs["leg.thigh"] / (runs["leg.thigh"] + runs["leg.calf"])).round(4)
runs["foot_m"] = (runs["leg.heel"] + runs["leg.toe"]).round(4)
runs["hip_start_deg"] = runs["q_start"].map(lambda q: __import__("json").loads(q)[0] * 57.29577951308232
                                             if isinstance(q, str) else float("nan"))
# Every leg's winners replayed on every leg (each judged by the target run's
# own rules, on its own leg and from its own squat): a lower bound on what a
# leg can do that its own search missed. The motions are the same control
# points; on another leg they are another motion, which is why cross-seeding
# does not do this (its groups keep legs apart).
winners = []
for text in runs["free_points_json"].dropna().unique():
    points = __import__("json").loads(text)
    if points:
        winners.append(points)
import numpy as np
replayed = []
for _, r in runs.iterrows():
    v = js.simulate_batch(js.spec(store.spec(r["key"])), np.array(winners), jobs=0)
    ok = v["feasible"]
    replayed.append(float(v["performance"][ok].max()) if ok.any() else float("nan"))
runs["replayed_m"] = replayed

paper_foot = (runs["foot_m"] - 0.2).abs() < 1e-9
paper_ratio = (runs["leg.thigh"] == 0.254) & (runs["leg.calf"] == 0.255)


def table(df, axis, label):
    best = df.groupby([axis, "robot"])["value_m"].max().unstack("robot")
    rep = df.groupby([axis, "robot"])["replayed_m"].max().unstack("robot")
    hip = df.groupby(axis)["hip_start_deg"].first()
    n_ok = df.groupby([axis, "robot"])["value_m"].count().unstack("robot")
    n_all = df.groupby([axis, "robot"])["key"].count().unstack("robot")
    lines = [f"| {label} | start hip (deg) | conventional (m) | biarticular (m) | bi / conv "
             "| best replay of any leg's winner: conventional, biarticular (m) |",
             "|---|---|---|---|---|---|"]
    for x in best.index:
        c, b = best.loc[x].get("conventional"), best.loc[x].get("biarticular")
        ratio = b / c if c == c and b == b and c else float("nan")
        ok = {r: f"{int(n_ok.loc[x].get(r, 0))}/{int(n_all.loc[x].get(r, 0))} ok" for r in ("conventional", "biarticular")}
        lines.append(f"| {x:g} | {hip[x]:.1f} | {c:.4f} ({ok['conventional']}) | "
                     f"{b:.4f} ({ok['biarticular']}) | {ratio:.3f} | "
                     f"{rep.loc[x].get('conventional'):.4f}, {rep.loc[x].get('biarticular'):.4f} |")
    return best.combine(rep, np.fmax), "\n".join(lines)


ratio_best, ratio_md = table(runs[paper_foot], "thigh_fraction", "thigh / (thigh + calf)")
foot_best, foot_md = table(runs[paper_ratio], "foot_m", "foot length (m)")
# Each run's own search (pass 0, before cross-seeding), from the starts table:
# how far single runs are from their leg's best.
own = store.sql("SELECT run_key, max(performance_m) AS own_m FROM starts WHERE pass = 0 AND status = 'ok' "
                "GROUP BY run_key")
runs = runs.merge(own, left_on="key", right_on="run_key", how="left")
runs["leg_best_m"] = runs.groupby(["thigh_fraction", "foot_m"])["value_m"].transform("max")
gap = (runs["own_m"] / runs["leg_best_m"] - 1).dropna()
spread = (f"Single runs' own searches (before cross-seeding), against their leg's best: median "
          f"{100 * gap.median():+.1f} %, {int((gap >= -0.01).sum())} of {len(gap)} within 1 % "
          f"({int(runs['own_m'].isna().sum())} of {len(runs)} runs found no feasible motion).")
# The co-design runs: each run's own search and its value after cross-seeding.
cd_own = codesign.merge(own, left_on="key", right_on="run_key", how="left")
cd_lines = ["| robot | seed | own search (m) | after cross-seeding (m) | thigh fraction | foot (m) | "
            "masses trunk, thigh, calf, foot (kg) | spring k (N/m), theta0 (deg) |", "|---|---|---|---|---|---|---|---|"]
for _, r in cd_own.sort_values(["robot", "seed"]).iterrows():
    d = __import__("json").loads(r["design_json"]) if isinstance(r["design_json"], str) else {}
    spring = (f"{d['spring.stiffness']:.0f}, {d['spring.activation_angle_deg']:.1f}"
              if "spring.stiffness" in d else "-")
    cd_lines.append(f"| {r['robot']} | {int(r['seed'])} | {r['own_m']:.4f} | {r['value_m'] if r['status'] == 'ok' else float('nan'):.4f} | "
                    f"{d.get('leg.thigh_fraction', float('nan')):.3f} | {d.get('leg.foot_length', float('nan')):.3f} | "
                    f"{d.get('masses.trunk', 0):.3f}, {d.get('masses.thigh', 0):.3f}, {d.get('masses.calf', 0):.3f}, "
                    f"{d.get('masses.foot', 0):.3f} | {spring} |")
codesign_md = "\n".join(cd_lines) if len(codesign) else "(no co-design runs)"
text = ("## Thigh fraction at the paper's total length 0.509 m (the paper's foot)\n\n" + ratio_md +
        "\n\n## Foot length, heel = toe (the paper's thigh and calf)\n\n" + foot_md + "\n\n" + spread +
        "\n\n## The co-design optimum: thigh fraction, foot length, masses (and the spring) free, from the "
        "paper's squat\n\n" + codesign_md + "\n")
print(text)
open(os.path.join(args.out, "leg_study.md"), "w").write(text)

fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
for ax, best, xlabel, paper_x in ((axes[0], ratio_best, "thigh / (thigh + calf)", 0.254 / 0.509),
                                  (axes[1], foot_best, "foot length (m)", 0.2)):
    for robot, style in (("conventional", "o-"), ("biarticular", "s-")):
        if robot in best:
            ax.plot(best.index, best[robot], style, label=robot + " (own search or a replay)")
    ax.axvline(paper_x, color="grey", lw=0.8, ls=":")
    ax.set_xlabel(xlabel)
    ax.grid(alpha=0.3)
axes[0].set_ylabel("jump height (m)")
axes[0].legend(fontsize=8)
fig.suptitle("Leg study: each leg from its own stable squat (dotted: the paper's leg)", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "leg_study.png"), dpi=120)
print("figure:", os.path.join(args.out, "leg_study.png"))
