#!/usr/bin/env python3
"""Does a suite's shorter horizon rank designers as the full horizon would?

For a sample of a suite's finished runs (one seed of every designer, per problem), the best point
of each run is evaluated again on the same problem with a longer trajectory (`ismc simulate
--design RUN --set trajectory.duration=T`: the fitness of the point on that scenario, its weights
normalised there; the problem's scenario and overrides come from the suite file). The designers' ranks by the suite's fitness and by the long-horizon fitness
are compared with Spearman's rho and Kendall's tau-b, and the table is written as CSV and
Markdown.

  python3 benchmarks/suites/horizon_check.py --ismc build/release/experiments/ismc \
      --suite benchmarks/suites/interior.yaml --suite-out results/suites/interior --seed 1 \
      --duration 10 --out results/suites/interior/horizon
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml


def ranks(values):
    """Average ranks (1 = largest), ties sharing their mean rank."""
    order = sorted(range(len(values)), key=lambda i: -values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ma, mb = sum(ra) / len(ra), sum(rb) / len(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    va = sum((x - ma) ** 2 for x in ra)
    vb = sum((y - mb) ** 2 for y in rb)
    return cov / math.sqrt(va * vb) if va > 0 and vb > 0 else float("nan")


def kendall_tau_b(a, b):
    n = len(a)
    conc = disc = ta = tb = 0
    for i in range(n):
        for j in range(i + 1, n):
            da, db = a[i] - a[j], b[i] - b[j]
            if da == 0 and db == 0:
                continue
            if da == 0:
                ta += 1
            elif db == 0:
                tb += 1
            elif (da > 0) == (db > 0):
                conc += 1
            else:
                disc += 1
    denom = math.sqrt((conc + disc + ta) * (conc + disc + tb))
    return (conc - disc) / denom if denom > 0 else float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--ismc", required=True)
    p.add_argument("--suite", required=True, help="the suite file (its problems' scenarios and overrides)")
    p.add_argument("--suite-out", required=True, help="the suite's --out folder")
    p.add_argument("--seed", type=int, default=1, help="the sampled seed (seed-independent designers: their one run)")
    p.add_argument("--duration", type=float, default=10.0, help="the long horizon, s")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    runs_dir = os.path.join(a.suite_out, "runs")
    if not os.path.isdir(runs_dir):
        sys.exit(f"{runs_dir}: no runs (not a suite --out folder)")
    os.makedirs(a.out, exist_ok=True)
    with open(a.suite) as fh:
        suite = yaml.safe_load(fh)
    problems = {}
    for q in suite["problems"]:
        scenario = q["scenario"]
        if not os.path.isabs(scenario):
            scenario = os.path.normpath(os.path.join(os.path.dirname(a.suite), scenario))
        problems[q["name"]] = (scenario, list(q.get("set", [])))
    rows = []
    lines = ["# Horizon check", "",
             f"Seed {a.seed} of every designer (a seed-independent designer: its one run); each run's best "
             f"point evaluated again with the trajectory lasting {a.duration:g} s (`ismc simulate --gains RUN/result.json "
             f"--scenario S --set ... --set trajectory.duration={a.duration:g}` with the problem's scenario and overrides, "
             f"weights normalised at that horizon). Ranks: 1 = best.", ""]
    for problem in sorted(os.listdir(runs_dir)):
        pdir = os.path.join(runs_dir, problem)
        if problem not in problems:
            sys.exit(f"{a.suite}: no problem named '{problem}' (a folder of {runs_dir})")
        scenario, sets = problems[problem]
        sample = []
        for designer in sorted(os.listdir(pdir)):
            ddir = os.path.join(pdir, designer)
            seeds = sorted(d for d in os.listdir(ddir) if d.startswith("seed-")
                           and os.path.exists(os.path.join(ddir, d, "result.json")))
            if not seeds:
                continue
            pick = f"seed-{a.seed}" if f"seed-{a.seed}" in seeds else seeds[0]
            sample.append((designer, os.path.join(ddir, pick)))
        short, long_ = [], []
        for designer, run in sample:
            result = json.load(open(os.path.join(run, "result.json")))
            with tempfile.TemporaryDirectory() as tmp:
                out = os.path.join(tmp, "sim")
                args = [a.ismc, "simulate", "--gains", os.path.join(run, "result.json"),
                        "--scenario", scenario]
                for x in sets + [f"trajectory.duration={a.duration:g}"]:
                    args += ["--set", x]
                subprocess.run(args + ["--out", out, "--quiet"], check=True)
                metrics = json.load(open(os.path.join(out, "metrics.json")))
            f_long = metrics["design"]["fitness"]
            short.append(result["fitness"])
            long_.append(f_long)
            rows.append({"problem": problem, "designer": designer, "run": os.path.relpath(run, a.suite_out),
                         "fitness_suite": result["fitness"], "fitness_long": f_long,
                         "reason_long": metrics["design"]["reason"]})
            print(f"{problem} {designer}: {result['fitness']:.6g} -> {f_long:.6g}", file=sys.stderr)
        rs, rl = ranks(short), ranks(long_)
        rho, tau = spearman(short, long_), kendall_tau_b(short, long_)
        best_short = sample[rs.index(min(rs))][0]
        best_long = sample[rl.index(min(rl))][0]
        lines += [f"## {problem}", "",
                  f"{len(sample)} designers: Spearman rho = {rho:.3f}, Kendall tau-b = {tau:.3f}; best by the "
                  f"suite's horizon: {best_short}, by {a.duration:g} s: {best_long}.", "",
                  "| designer | fitness (suite horizon) | rank | fitness (%g s) | rank |" % a.duration,
                  "|---|---|---|---|---|"]
        for (designer, _), fs, fl, r1, r2 in zip(sample, short, long_, rs, rl):
            lines.append(f"| {designer} | {fs:.6g} | {r1:g} | {fl:.6g} | {r2:g} |")
        lines.append("")
    with open(os.path.join(a.out, "horizon.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(a.out, "horizon.md"), "w") as fh:
        fh.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
