#!/usr/bin/env python3
"""Physical metrics of each run's best design, per problem and designer, across a suite.

  physical_table.py SUITE_DIR > SUITE_DIR/physical/physical.md

For every problem (controller) and designer: the number of finished runs, and the median and
range over seeds of the best design's fitness and of its terms that both controllers share in
physical units (the true tracking error `deviation`, the chattering `tv_u1`, RMS leg force and
the RMSE of x and alpha), read from each run's result.json; and the weights the fitness used,
so a reader sees whether the problems share one scale.
"""
import glob
import json
import os
import statistics
import sys

TERMS = [("deviation", "deviation (m s)"), ("chattering", "TV of u1 (N)"),
         ("force_rms", "force RMS (N)"), ("rmse_x", "RMSE x (m)"), ("rmse_alpha", "RMSE alpha (rad)")]


def fmt(v):
    return f"{v:.4g}"


def main(root):
    runs = {}
    for f in sorted(glob.glob(os.path.join(root, "runs", "*", "*", "seed-*", "result.json"))):
        d = json.load(open(f))
        problem = f.split(os.sep)[-4]
        runs.setdefault((problem, d["designer"]), []).append(d)
    print("# Best designs in physical units\n")
    print(f"From `{root}/runs/*/*/seed-*/result.json` by `benchmarks/suites/physical_table.py`: "
          "medians over seeds, with the range in brackets.\n")
    weights = {}
    for (problem, _), ds in runs.items():
        weights[problem] = (ds[0].get("fitness_factors"), ds[0].get("fitness_weights"),
                            ds[0].get("fitness_reference"))
    same = len({json.dumps(w, sort_keys=True) for w in weights.values()}) == 1
    print("Weights: " + ("the same for every problem, " if same else "**they differ between "
                         "problems, so fitness values do not compare across them**: ") +
          "; ".join(f"{p}: factors {', '.join(w[0] or [])}, weights "
                    f"{', '.join(fmt(x) for x in (w[1] or []))} (the terms of "
                    f"{(w[2] or {}).get('controller', 'each controller')} at its reference gains)"
                    for p, w in sorted(weights.items())) + ".\n")
    print("| problem | designer | runs | fitness | " + " | ".join(t[1] for t in TERMS) + " |")
    print("|---|---|---|---|" + "---|" * len(TERMS))
    for (problem, designer), ds in sorted(runs.items()):
        cells = []
        for values in [[d["fitness"] for d in ds]] + [[d["terms"][t] for d in ds] for t, _ in TERMS]:
            cells.append(f"{fmt(statistics.median(values))} [{fmt(min(values))}, {fmt(max(values))}]")
        print(f"| {problem} | {designer} | {len(ds)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
