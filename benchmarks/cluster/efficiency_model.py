#!/usr/bin/env python3
"""Predicted parallel efficiency of an MPI job, from the wall times of runs already made
(docs/parallel.md#sizing-a-job). It replays the schedulers of ismc on the measured times:

  design  HISTORY.csv  each designer iteration is one batch (ga, pagmo, random): the batch is cut
                       into one contiguous share per rank, each rank runs its share on T threads
                       (longest first free), and the generation ends when its slowest rank does.
  suite   SUITE_DIR    the suite's runs (runs/*/*/seed-*/result.json, wall_time_s; one run for a
                       designer marked (1) in summary.md) handed out in suite order, seeds
                       outermost, to whichever rank is free.

Efficiency = measured work / (ranks x threads x predicted wall time). Communication is left out:
a batch costs about a millisecond on the wire against ~0.5 s per paper-scenario evaluation.

  python3 benchmarks/cluster/efficiency_model.py design results/suites/default/runs/paper/ga/seed-1/history.csv
  python3 benchmarks/cluster/efficiency_model.py suite results/suites/default
"""
import csv
import glob
import heapq
import json
import os
import re
import sys

RANKS = [1, 2, 4, 8, 16, 20, 32, 64, 128, 256]


def list_schedule(times, workers):
    """Makespan of `times` handed out in order to whichever of `workers` is free first."""
    free = [0.0] * workers
    heapq.heapify(free)
    end = 0.0
    for t in times:
        start = heapq.heappop(free)
        heapq.heappush(free, start + t)
        end = max(end, start + t)
    return end


def design_model(history, threads):
    batches = {}
    with open(history) as f:
        for row in csv.DictReader(f):
            batches.setdefault(int(row["iteration"]), []).append(float(row["wall_time"]))
    work = sum(sum(b) for b in batches.values())
    sizes = sorted({len(b) for b in batches.values()})
    print(f"{history}: {sum(len(b) for b in batches.values())} evaluations in {len(batches)} "
          f"batches of {sizes}, {work:.1f} s of evaluation, {threads} thread(s) per rank")
    print("| ranks | threads | predicted wall (s) | speed-up | efficiency |\n|---|---|---|---|---|")
    for r in RANKS:
        wall = 0.0
        for b in batches.values():
            n = len(b)
            shares = [b[n * k // r:n * (k + 1) // r] for k in range(r)]
            wall += max(list_schedule(s, threads) for s in shares)
        print(f"| {r} | {threads} | {wall:.1f} | {work / wall:.2f} | {100 * work / (r * threads * wall):.0f} % |")


def suite_model(out):
    # suite order: problems, then seeds, then designers (their order in fixed_budget.csv)
    designers, problems = [], []
    with open(os.path.join(out, "fixed_budget.csv")) as f:
        for row in csv.DictReader(f):
            if row["designer"] not in designers:
                designers.append(row["designer"])
            if row["problem"] not in problems:
                problems.append(row["problem"])
    # a designer that does not use the seed (marked (1) in summary.md) has one run, at the first seed
    with open(os.path.join(out, "summary.md")) as f:
        seedless = set(re.findall(r"^\| (\S+) \(1\) \|", f.read(), re.M))
    runs = []
    for p in problems:
        seeds = sorted({int(re.search(r"seed-(\d+)$", d).group(1))
                        for d in glob.glob(os.path.join(out, "runs", p, "*", "seed-*"))})
        for s in seeds:
            for d in designers:
                if d in seedless and s != seeds[0]:
                    continue
                path = os.path.join(out, "runs", p, d.replace(":", "_"), f"seed-{s}", "result.json")
                if os.path.exists(path):
                    with open(path) as f:
                        runs.append(json.load(f)["wall_time_s"])
    work = sum(runs)
    print(f"{out}: {len(runs)} runs, {work / 3600:.2f} h of runs (longest {max(runs):.0f} s, "
          f"median {sorted(runs)[len(runs) // 2]:.0f} s)")
    print("| ranks | predicted wall (h) | speed-up | efficiency |\n|---|---|---|---|")
    for r in RANKS:
        wall = list_schedule(runs, r)
        print(f"| {r} | {wall / 3600:.2f} | {work / wall:.1f} | {100 * work / (r * wall):.0f} % |")


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("design", "suite"):
        sys.exit(__doc__)
    if sys.argv[1] == "design":
        design_model(sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    else:
        suite_model(sys.argv[2])
