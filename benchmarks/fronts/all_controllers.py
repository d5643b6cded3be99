#!/usr/bin/env python3
"""Four controllers front against front: task-space ISMC, hybrid ISMC, simple SMC and PID (issue 24
item 5), on the full task and on held-out instances.

Each controller is designed by NSGA-II (`pagmo_mo:nsga2`, population 20) with the same budget on
the same two objectives, both defined for every controller: the true tracking error `deviation`
(m s) and the total variation of the commanded leg forces `tv_tau` (N), the chattering the legs
see whatever law makes it (the switching part u1 of `results/fronts/controllers` is zero for the
PID). The task is tracking-chattering's full 10 s. Each controller designs the six gains that set
its feedback strength, in a box that reaches from sluggish to stiff:

  task-ismc    K_1..6 in [500, 50000] (task wrench), C1 = 0, phi = 1
  hybrid-ismc  K_1..6 in [500, 500000] (leg force), C1 = 0, phi = 1
  smc          K_1..6 in [500, 50000] (task wrench), Lambda the paper's C1, phi = 1
  pid          Kp_1..6 in [4000, 400000] (1/s^2), Kd = 400, ki_ratio = 20

The SMC's s(0) is not zero (its surface has no integral term), so the paper's s(0) penalty is
lifted for it (fitness.s0_limit = 1e9). The reference point is fixed, far beyond every
controller's reference design, so hypervolumes compare across controllers.

After the designs, every point of each controller's pooled front (all seeds) is re-evaluated on
held-out instances the designer never saw (another amplitude and phase, a heavier plant with
friction, sensor noise, a step-and-hold manoeuvre, a random trajectory), through the Python
module's evaluator; each instance's front is the non-dominated part of those re-evaluated points.
The paper's gains of each controller (the eq. 43-47 defaults) are marked on every figure.

  PYTHONPATH=build/release/python python3 benchmarks/fronts/all_controllers.py \
      --ismc build/release/experiments/ismc --out results/fronts/all-controllers \
      [--seeds 1 2 3] [--budget 420] [--threads 2]

It resumes: a design whose result.json exists is kept. Writes OUT/<controller>/seed-<k>/ (front.csv,
hypervolume.csv, result.json, history.csv.gz), OUT/fronts.md, OUT/held_out.csv, OUT/fronts.png
and OUT/held_out.png.
"""
import csv
import itertools
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "suites"))
from fronts_compare import a12, holm  # noqa: E402  the suites' Holm and A12
from controllers_fronts import (arguments, design, hypervolume_2d, last_hypervolume,
                                non_dominated)

OBJECTIVES = ("deviation", "tv_tau")
# beyond the PID at Kp = 4000 (deviation 0.082 m s) and the SMC at K = 50000 (tv_tau 6.2e7 N)
REFERENCE = (0.1, 1.0e8)
PAPER_C1 = "[117, 113, 87, 155, 157, 150]"


def space(name, lower, upper):
    return "design.space=[" + ", ".join(
        f"{{name: {name}_{i}, lower: {lower}, upper: {upper}}}" for i in range(1, 7)) + "]"


CONTROLLERS = {
    "task-ismc": [space("K", 500, 50000)],
    "hybrid-ismc": ["controller=hybrid-ismc", "controllers.hybrid-ismc={C1: [0, 0, 0, 0, 0, 0]}",
                    space("K", 500, 500000)],
    "smc": ["controller=smc", "fitness.s0_limit=1e9", space("K", 500, 50000)],
    "pid": ["controller=pid", space("Kp", 4000, 400000)],
}

# the paper's gains of each controller: the defaults, with the task-space ISMC's C1 restored
# (tracking-chattering sets it to 0)
PAPER_GAINS = {
    "task-ismc": ([f"controllers.task-ismc={{C1: {PAPER_C1}}}"], [7983, 7218, 13074, 6563, 8468, 6739]),
    "hybrid-ismc": ([f"controllers.hybrid-ismc={{C1: {PAPER_C1}}}"], [7983, 7218, 13074, 6563, 8468, 6739]),
    "smc": ([], [7983, 7218, 13074, 6563, 8468, 6739]),
    "pid": ([], [40000] * 6),
}

HELD_OUT = {
    "smaller-phase": ["trajectory.scale=0.8", "trajectory.phase=0.7"],
    "heavy": ["perturbation.platform_mass_factor=1.4", "perturbation.friction.viscous=60"],
    "noisy": ["measurement.length_noise=1.0e-6", "measurement.seed=11"],
    "steps": ["trajectory.kind=step-hold"],
    "random-7": ["trajectory.kind=random", "trajectory.seed=7"],
}


def sets(controller):
    objectives = ", ".join(f"{{name: {n}, reference: {r}}}" for n, r in zip(OBJECTIVES, REFERENCE))
    return (["trajectory.duration=10", "fitness.reference={controller: task-ismc}",
             f"fitness.objectives=[{objectives}]"] + CONTROLLERS[controller])


def front_designs(folder):
    """(objectives, variables) of each design on a front.csv."""
    with open(os.path.join(folder, "front.csv")) as f:
        rows = list(csv.DictReader(f))
    names = [k for k in rows[0] if k not in ("index", "iteration", "fitness") + OBJECTIVES]
    return [((float(r[OBJECTIVES[0]]), float(r[OBJECTIVES[1]])),
             tuple(float(r[n]) for n in names)) for r in rows]


def hv(points):
    """Hypervolume normalised by the box [0, REFERENCE]: 1 would be the whole box."""
    return hypervolume_2d(points, REFERENCE) / (REFERENCE[0] * REFERENCE[1])


def pooled(designs):
    """The designs of the non-dominated union inside the reference point (first of equal
    objective vectors kept)."""
    designs = [(o, x) for o, x in designs if o[0] < REFERENCE[0] and o[1] < REFERENCE[1]]
    keep = set(non_dominated([o for o, _ in designs]))
    out, seen = [], set()
    for o, x in sorted(designs):
        if o in keep and o not in seen:
            out.append((o, x))
            seen.add(o)
    return out


def evaluate(ismc, controller, extra, points):
    s = ismc.load_scenario("experiments/scenarios/tracking-chattering.yaml",
                           sets(controller) + extra)
    ev = ismc.Evaluator(s, threads=2)
    import numpy as np
    out = ev.evaluate_batch(np.array(points, dtype=float))
    return [(float(out["terms"][OBJECTIVES[0]][i]), float(out["terms"][OBJECTIVES[1]][i]))
            if not out["reason"][i] else (float("inf"), float("inf")) for i in range(len(points))]


def cached_held_out(out, fronts):
    """(instance, controller) -> re-evaluated objectives, from OUT/held_out.csv where its rows are
    exactly the pooled front's designs (same task objectives, same order)."""
    path = os.path.join(out, "held_out.csv")
    if not os.path.exists(path):
        return {}
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.setdefault((r["instance"], r["controller"]), []).append(
                ((float(r["deviation_task"]), float(r["tv_tau_task"])),
                 (float(r["deviation"]), float(r["tv_tau"]))))
    return {k: [o for _, o in v] for k, v in rows.items()
            if k[1] in fronts and [t for t, _ in v] == [o for o, _ in fronts[k[1]]]}


def mann_whitney(a, b):
    from scipy.stats import mannwhitneyu
    u = sum((x > y) + 0.5 * (x == y) for x in a for y in b)
    return u, mannwhitneyu(a, b, alternative="two-sided", method="exact").pvalue, a12(a, b)


def main():
    a = arguments(__doc__).parse_args()
    import ismc

    per_seed, fronts = {}, {}
    for c in CONTROLLERS:
        per_seed[c], designs = [], []
        for seed in a.seeds:
            folder = design(a.ismc, a.out, c, seed, a.budget, a.threads, sets(c))
            d = front_designs(folder)
            designs += d
            mine, logged = hv([o for o, _ in d]), last_hypervolume(folder)[0]
            # the design's own hypervolume.csv (C++, unnormalised) agrees with front.csv
            if abs(mine * REFERENCE[0] * REFERENCE[1] - logged) > 1e-9 * max(1.0, logged):
                raise SystemExit(f"{folder}: hypervolume.csv {logged} against front.csv {mine}")
            per_seed[c].append(mine)
        fronts[c] = pooled(designs)
    # the paper's gains of each controller, on the task and on every held-out instance
    paper = {inst: {c: evaluate(ismc, c, extra + PAPER_GAINS[c][0], [PAPER_GAINS[c][1]])[0]
                    for c in CONTROLLERS} for inst, extra in [("task", [])] + list(HELD_OUT.items())}
    joint = non_dominated([o for c in fronts for o, _ in fronts[c]])
    owner = {o: c for c in fronts for o, _ in fronts[c]}

    # held-out: each pooled front re-evaluated, point by point, on every instance (kept from an
    # earlier held_out.csv of the same pooled fronts)
    cached = cached_held_out(a.out, fronts)
    held = {inst: {c: cached.get((inst, c)) or evaluate(ismc, c, extra, [x for _, x in fronts[c]])
                   for c in fronts} for inst, extra in HELD_OUT.items()}
    with open(os.path.join(a.out, "held_out.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["instance", "controller", "design", "deviation_task", "tv_tau_task",
                    "deviation", "tv_tau"])
        for inst in held:
            for c in fronts:
                for k, ((o_task, _), o) in enumerate(zip(fronts[c], held[inst][c])):
                    w.writerow([inst, c, k, repr(o_task[0]), repr(o_task[1]), repr(o[0]), repr(o[1])])

    import statistics
    # summary.json: what the report's section reads (experiments/reproduction/beyond.cpp)
    summary = {"budget": a.budget, "seeds": a.seeds, "objectives": list(OBJECTIVES),
               "reference": list(REFERENCE), "controllers": {}, "pairs": [], "joint": [],
               "held_out": {}}
    with open(os.path.join(a.out, "fronts.md"), "w") as f:
        f.write("# Four controllers front against front\n\n"
                f"NSGA-II, population 20, {a.budget} evaluations per design, seeds "
                f"{' '.join(map(str, a.seeds))}; objectives deviation (m s) and tv_tau (total "
                f"variation of the leg forces, N), reference point ({REFERENCE[0]:g}, "
                f"{REFERENCE[1]:g}), hypervolumes normalised by the box from (0, 0) to it; the boxes of the script's docstring. Written by "
                "`benchmarks/fronts/all_controllers.py`.\n\n")
        f.write("## Hypervolume per seed\n\n| controller | median | min | max | seeds |\n"
                "|---|---|---|---|---|\n")
        for c in per_seed:
            v = per_seed[c]
            summary["controllers"][c] = {"hypervolume_median": statistics.median(v),
                                         "hypervolume_min": min(v), "hypervolume_max": max(v)}
            f.write(f"| {c} | {statistics.median(v):.6g} | {min(v):.6g} | {max(v):.6g} | "
                    f"{len(v)} |\n")
        pairs = list(itertools.combinations(per_seed, 2))
        tests = [mann_whitney(per_seed[x], per_seed[y]) for x, y in pairs]
        adj = holm([t[1] for t in tests])
        f.write("\nPairwise, per-seed hypervolumes: exact two-sided Mann-Whitney, Holm over the "
                f"{len(pairs)} pairs, A12 = P(first > second).\n\n| first | second | U | p | "
                "Holm p | A12 |\n|---|---|---|---|---|---|\n")
        for (x, y), (u, pv, a12), pa in zip(pairs, tests, adj):
            f.write(f"| {x} | {y} | {u:g} | {pv:.3g} | {pa:.3g} | {a12:.3g} |\n")
            summary["pairs"].append({"first": x, "second": y, "p": pv, "holm_p": pa, "a12": a12})
        f.write("\n## Pooled fronts and the joint front\n\n| controller | pooled front: points | "
                "hypervolume | deviation range (m s) | tv_tau range (N) | points on the joint "
                "front | paper's gains (deviation, tv_tau) | paper's gains dominated by its "
                "front |\n|---|---|---|---|---|---|---|---|\n")
        dom = lambda p, fr: any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in fr)
        for c in fronts:
            o = [q for q, _ in fronts[c]]
            summary["controllers"][c].update(
                {"pooled_hypervolume": hv(o), "pooled_points": len(o),
                 "on_joint_front": sum(owner[q] == c for q in joint), "joint_front": len(joint),
                 "paper_gains": list(paper["task"][c]),
                 "paper_gains_dominated": dom(paper["task"][c], o)})
            f.write(f"| {c} | {len(o)} | {hv(o):.6g} | "
                    f"{min(q[0] for q in o):.4g} to {max(q[0] for q in o):.4g} | "
                    f"{min(q[1] for q in o):.4g} to {max(q[1] for q in o):.4g} | "
                    f"{sum(owner[q] == c for q in joint)} of {len(joint)} | "
                    f"({paper['task'][c][0]:.4g}, {paper['task'][c][1]:.4g}) | "
                    f"{'yes' if dom(paper['task'][c], o) else 'no'} |\n")
        f.write("\nWhere each controller holds the joint front (runs of consecutive points, by "
                "tv_tau):\n\n| controller | tv_tau from (N) | to (N) | deviation from (m s) | to "
                "(m s) | points |\n|---|---|---|---|---|---|\n")
        for c, run in itertools.groupby(sorted(joint, key=lambda q: q[1]), key=lambda q: owner[q]):
            run = list(run)
            summary["joint"].append({"controller": c, "tv_tau": [run[0][1], run[-1][1]],
                                     "deviation": [run[0][0], run[-1][0]], "points": len(run)})
            f.write(f"| {c} | {run[0][1]:.4g} | {run[-1][1]:.4g} | {run[0][0]:.4g} | "
                    f"{run[-1][0]:.4g} | {len(run)} |\n")
        f.write("\nHow much of each controller's pooled front (rows) the pooled front of another "
                "(columns) dominates: the share of the row's points that some point of the column's "
                "front dominates.\n\n| dominated \\ by |" + "".join(f" {c} |" for c in fronts) +
                "\n|---|" + "---|" * len(fronts) + "\n")
        summary["dominated_share"] = {}
        for row in fronts:
            pts = [q for q, _ in fronts[row]]
            f.write(f"| {row} |")
            summary["dominated_share"][row] = {}
            for col in fronts:
                other = [q for q, _ in fronts[col]]
                share = sum(dom(p, other) for p in pts) / len(pts) if row != col else 0.0
                summary["dominated_share"][row][col] = share
                f.write(" - |" if row == col else f" {share:.3g} |")
            f.write("\n")
        f.write("\n## Held out\n\nEach pooled front re-evaluated on instances no designer saw "
                "(`held_out.csv`); per instance, the hypervolume of the re-evaluated points, how "
                "many stay non-dominated among their own controller's, how many fail, and the "
                "joint front's share per controller, and whether the re-evaluated front dominates the "
                "paper's gains there.\n\n| instance | overrides | controller | hypervolume | full "
                "task | non-dominated | failed | on the joint front | paper's gains dominated |\n"
                "|---|---|---|---|---|---|---|---|---|\n")
        for inst, extra in HELD_OUT.items():
            pts = {c: held[inst][c] for c in fronts}
            finite = {c: [q for q in pts[c] if q[0] != float("inf")] for c in pts}
            j = non_dominated([q for c in finite for q in finite[c]])
            own = {}
            for c in finite:
                for q in finite[c]:
                    own.setdefault(q, c)
            summary["held_out"][inst] = {"set": extra, "controllers": {}}
            for c in fronts:
                full = hv([q for q, _ in fronts[c]])
                summary["held_out"][inst]["controllers"][c] = {
                    "hypervolume": hv(finite[c]), "failed": len(pts[c]) - len(finite[c]),
                    "on_joint_front": sum(own[q] == c for q in j), "joint_front": len(j),
                    "paper_gains_dominated": dom(paper[inst][c], finite[c])}
                f.write(f"| {inst} | `{' '.join(extra)}` | {c} | "
                        f"{hv(finite[c]):.6g} | {full:.6g} | "
                        f"{len(non_dominated(finite[c]))} of {len(pts[c])} | "
                        f"{len(pts[c]) - len(finite[c])} | {sum(own[q] == c for q in j)} of {len(j)} | "
                        f"{'yes' if dom(paper[inst][c], finite[c]) else 'no'} |\n")
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")
    plot(a.out, fronts, paper, held)


def plot(out, fronts, paper, held):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no figures")
        return
    styles = {"task-ismc": ("C0", "o", "-"), "hybrid-ismc": ("C3", "s", "--"),
              "smc": ("C2", "^", "-."), "pid": ("C1", "D", ":")}
    inside = lambda pts: sorted(q for q in pts if q[0] < REFERENCE[0] and q[1] < REFERENCE[1])

    def draw(ax, pts_of, marks, title):
        for c, (color, marker, line) in styles.items():
            pts = inside(pts_of(c))
            if pts:
                xs, ys = zip(*pts)
                ax.plot(xs, ys, line, color=color, marker=marker, ms=3, label=c)
            if marks[c][0] < REFERENCE[0] and marks[c][1] < REFERENCE[1]:
                ax.plot(*marks[c], "x", color=color, ms=9, mew=2)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("deviation (m s)")
        ax.set_ylabel("tv_tau (N)")

    fig, ax = plt.subplots(figsize=(7, 5))
    draw(ax, lambda c: [q for q, _ in fronts[c]], paper["task"],
         "pooled NSGA-II fronts, full 10 s task (x: the paper's gains)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fronts.png"), dpi=120)
    fig, axes = plt.subplots(2, 3, figsize=(13, 8))
    for ax, inst in zip(axes.flat, held):
        draw(ax, lambda c: non_dominated([q for q in held[inst][c] if q[0] != float("inf")]),
             paper[inst], f"held out: {inst}")
    axes.flat[-1].axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "held_out.png"), dpi=110)


if __name__ == "__main__":
    main()
