#!/usr/bin/env python3
"""The task-space and the hybrid ISMC front against front (issue 24 item 5).

Both controllers are designed by NSGA-II (`pagmo_mo:nsga2`, population 20) with the same budget
on the same objectives: the true tracking error `deviation` (m s) against the chattering of the
switching forces, the total variation of u1 (N). The task is tracking-chattering's full 10 s,
and the space is the switching gains K_1..6 with C1 = 0 and phi = 1, in each controller's box
of results/suites/controllers ([500, 50000] task-space, [500, 500000] hybrid). The objectives'
reference point is fixed (below), so the hypervolumes of the two controllers compare. The weighted-product designs of results/suites/controllers (the GA's
best, seeds 1-10) are drawn on the same axes.

  python3 benchmarks/fronts/controllers_fronts.py --ismc build/release/experiments/ismc \
      --out results/fronts/controllers [--seeds 1 2 3] [--budget 420] [--threads 2]

Each design goes to OUT/<controller>/seed-<k>/ (front.csv, hypervolume.csv, result.json;
history.csv compressed to history.csv.gz). OUT/README.md is not written here; OUT/fronts.md
(hypervolume per controller and seed, the non-dominated union of each controller's fronts) and
OUT/fronts.png are.
"""
import argparse
import csv
import glob
import gzip
import json
import os
import shutil
import subprocess

# The reference point bounds the hypervolume and caps each objective for pagmo (a point beyond it
# ties with every other in that objective), so it lies well beyond both controllers' reference
# designs (deviation 4.8e-5 m s, chattering 1.5e5 N for the task-space ISMC at the paper's K).
REFERENCE = {"deviation": 1.0e-3, "chattering": 1.0e7}


def space(upper):
    return "[" + ", ".join(f"{{name: K_{i}, lower: 500, upper: {upper}}}" for i in range(1, 7)) + "]"


# each controller in its box of results/suites/controllers: K is a task wrench for the
# task-space ISMC and a leg force for the hybrid, whose designs needed the wider box
CONTROLLERS = {
    "task-ismc": [f"design.space={space(50000)}"],
    "hybrid-ismc": ["controller=hybrid-ismc", "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
                    f"design.space={space(500000)}"],
}


def sets(controller):
    objectives = ", ".join(f"{{name: {n}, reference: {r}}}" for n, r in REFERENCE.items())
    return (["trajectory.duration=10", "fitness.reference={controller: task-ismc}",
             f"fitness.objectives=[{objectives}]"] + CONTROLLERS[controller])


def design(ismc, out, controller, seed, budget, threads, overrides=None):
    """One NSGA-II design of tracking-chattering with `overrides` (default: this script's)."""
    folder = os.path.join(out, controller, f"seed-{seed}")
    if os.path.exists(os.path.join(folder, "result.json")):
        return folder
    cmd = [ismc, "design", "--scenario", "experiments/scenarios/tracking-chattering.yaml",
           "--designer", "pagmo_mo:nsga2", "--budget", str(budget), "--seed", str(seed),
           "--threads", str(threads), "--out", folder, "--quiet", "--force"]
    for s in overrides if overrides is not None else sets(controller):
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    with open(os.path.join(folder, "history.csv"), "rb") as f, \
            gzip.open(os.path.join(folder, "history.csv.gz"), "wb", compresslevel=9) as g:
        shutil.copyfileobj(f, g)
    os.remove(os.path.join(folder, "history.csv"))
    return folder


def front(folder):
    with open(os.path.join(folder, "front.csv")) as f:
        return [(float(r["deviation"]), float(r["chattering"])) for r in csv.DictReader(f)]


def last_hypervolume(folder):
    with open(os.path.join(folder, "hypervolume.csv")) as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["hypervolume"]), int(rows[-1]["evaluations"])


def non_dominated(points):
    keep = []
    for p in points:
        if not any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in points) and p not in keep:
            keep.append(p)
    return sorted(keep)


def hypervolume_2d(points, ref):
    hv, prev_y = 0.0, ref[1]
    for x, y in non_dominated([p for p in points if p[0] < ref[0] and p[1] < ref[1]]):
        hv += (ref[0] - x) * (prev_y - y)
        prev_y = y
    return hv


def arguments(doc):
    """The options every front study takes: the program, the output folder, seeds, budget."""
    p = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    p.add_argument("--ismc", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--budget", type=int, default=420)
    p.add_argument("--threads", type=int, default=2)
    return p


def main():
    p = arguments(__doc__)
    p.add_argument("--weighted", default="results/suites/controllers/runs")
    a = p.parse_args()
    ref = (REFERENCE["deviation"], REFERENCE["chattering"])
    fronts, rows = {}, []
    for c in CONTROLLERS:
        union = []
        for seed in a.seeds:
            folder = design(a.ismc, a.out, c, seed, a.budget, a.threads)
            pts = front(folder)
            union += pts
            hv, evals = last_hypervolume(folder)
            rows.append((c, seed, len(pts), hv, hypervolume_2d(pts, ref), evals))
        fronts[c] = non_dominated(union)
    # the weighted-product designs (GA, one scale) of the controllers suite
    weighted = {}
    for c, problem in (("task-ismc", "task-ismc"), ("hybrid-ismc", "hybrid-ismc-wide")):
        weighted[c] = []
        for f in sorted(glob.glob(os.path.join(a.weighted, problem, "ga", "seed-*", "result.json"))):
            with open(f) as h:
                t = json.load(h)["terms"]
            weighted[c].append((t["deviation"], t["chattering"]))
    hv_union = {c: hypervolume_2d(fronts[c], ref) for c in fronts}
    both = non_dominated(fronts["task-ismc"] + fronts["hybrid-ismc"])
    share = {c: sum(1 for q in both if q in fronts[c]) for c in fronts}
    with open(os.path.join(a.out, "fronts.md"), "w") as f:
        f.write("# Fronts of the task-space and the hybrid ISMC\n\n")
        f.write(f"NSGA-II, population 20, {a.budget} evaluations per design, seeds "
                f"{' '.join(map(str, a.seeds))}; objectives deviation (m s) and chattering (TV "
                f"of u1, N), reference point ({ref[0]:g}, {ref[1]:g}); K_1..6 in [500, 50000] "
                "(task-space ISMC) and [500, 500000] (hybrid). "
                "Written by `benchmarks/fronts/controllers_fronts.py`.\n\n")
        f.write("| controller | seed | front size | hypervolume (hypervolume.csv) | hypervolume "
                "(recomputed from front.csv) | evaluations |\n|---|---|---|---|---|---|\n")
        for c, seed, n, hv, hv2, ev in rows:
            f.write(f"| {c} | {seed} | {n} | {hv:.6g} | {hv2:.6g} | {ev} |\n")
        # the per-seed hypervolumes of the two controllers: exact two-sided Mann-Whitney and A12
        task = [r[4] for r in rows if r[0] == "task-ismc"]
        hybrid = [r[4] for r in rows if r[0] == "hybrid-ismc"]
        u = sum((t > h) + 0.5 * (t == h) for t in task for h in hybrid)
        a12 = u / (len(task) * len(hybrid))
        try:
            from scipy.stats import mannwhitneyu
            p_exact = mannwhitneyu(task, hybrid, alternative="two-sided", method="exact").pvalue
            p_text = f"{p_exact:.6g}"
        except ImportError:
            p_text = "(needs python3-scipy)"
        f.write(f"\nPer-seed hypervolume, task-space against hybrid: U = {u:g} of "
                f"{len(task) * len(hybrid)}, exact two-sided Mann-Whitney p = {p_text}, "
                f"A12 = {a12:.3g} (one test, no correction needed).\n")
        f.write("\n| controller | union of its fronts: points | hypervolume | points on the "
                "joint front |\n|---|---|---|---|\n")
        for c in fronts:
            f.write(f"| {c} | {len(fronts[c])} | {hv_union[c]:.6g} | {share[c]} of {len(both)} |\n")
        f.write("\nJoint front (both controllers' points no other point dominates):\n\n"
                "| deviation (m s) | chattering (N) | controller |\n|---|---|---|\n")
        for q in both:
            c = "task-ismc" if q in fronts["task-ismc"] else "hybrid-ismc"
            f.write(f"| {q[0]:.4g} | {q[1]:.4g} | {c} |\n")
        f.write("\nWeighted-product designs (GA, results/suites/controllers), deviation and "
                "chattering:\n\n| controller | designs | dominated by the other controller's "
                "front | dominated by its own front |\n|---|---|---|---|\n")
        for c in weighted:
            other = fronts["hybrid-ismc" if c == "task-ismc" else "task-ismc"]
            dom = lambda p, fr: any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in fr)
            f.write(f"| {c} | {len(weighted[c])} | {sum(dom(p, other) for p in weighted[c])} | "
                    f"{sum(dom(p, fronts[c]) for p in weighted[c])} |\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 5))
        styles = {"task-ismc": ("C0", "o", "-"), "hybrid-ismc": ("C3", "s", "--")}
        inside = lambda pts: [q for q in pts if q[0] < ref[0] and q[1] < ref[1]]
        for c, (color, marker, line) in styles.items():
            xs, ys = zip(*inside(fronts[c]))
            ax.plot(xs, ys, line, color=color, marker=marker, ms=4, label=f"{c} front (NSGA-II)")
            w = inside(weighted[c])
            if w:
                wx, wy = zip(*w)
                out = len(weighted[c]) - len(w)
                ax.plot(wx, wy, "x", color=color, ms=8,
                        label=f"{c}, weighted product (GA)"
                        + (f"; {out} beyond the reference point" if out else ""))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(right=ref[0])
        ax.set_ylim(top=ref[1])
        ax.set_xlabel("deviation, true tracking error (m s)")
        ax.set_ylabel("chattering, total variation of u1 (N)")
        ax.set_title("task-space against hybrid ISMC, full 10 s task (inside the reference point)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "fronts.png"), dpi=120)
    except ImportError:
        print("matplotlib not found: no fronts.png")


if __name__ == "__main__":
    main()
