#!/usr/bin/env python3
"""The landscape around the best design of each problem of a suite.

For every problem of the suite file, the finished run with the highest fitness (the first of
equal ones in path order) is handed to `ismc landscape` with the problem's scenario and
overrides: slices through it, the map over two parameter blocks and the factor fits over its
history. Output: OUT/<problem>/ (landscape.md, landscape.json, slices.csv, map.csv).

  python3 benchmarks/suites/landscape_of_best.py --ismc build/release/experiments/ismc \
      --suite benchmarks/suites/interior.yaml --suite-out results/suites/interior \
      --out results/suites/interior/landscape
"""
import argparse
import glob
import json
import os
import subprocess
import sys

import yaml


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--ismc", required=True)
    p.add_argument("--suite", required=True)
    p.add_argument("--suite-out", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--points", type=int, default=9)
    p.add_argument("--map", type=int, default=7)
    p.add_argument("--rows", default="C1")
    p.add_argument("--columns", default="K")
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    with open(a.suite) as fh:
        suite = yaml.safe_load(fh)
    for q in suite["problems"]:
        scenario = q["scenario"]
        if not os.path.isabs(scenario):
            scenario = os.path.normpath(os.path.join(os.path.dirname(a.suite), scenario))
        results = sorted(glob.glob(os.path.join(a.suite_out, "runs", q["name"], "*", "seed-*", "result.json")))
        if not results:
            sys.exit(f"{a.suite_out}: no finished run of problem '{q['name']}'")
        best, f_best = None, -1.0
        for r in results:
            f = json.load(open(r))["fitness"]
            if f > f_best:
                best, f_best = os.path.dirname(r), f
        args = [a.ismc, "landscape", "--design", best, "--scenario", scenario, "--points", str(a.points),
                "--map", str(a.map), "--rows", a.rows, "--columns", a.columns, "--threads", str(a.threads),
                "--out", os.path.join(a.out, q["name"]), "--quiet"]
        for x in q.get("set", []):
            args += ["--set", x]
        print(f"{q['name']}: best run {best} (f = {f_best:.6g})", file=sys.stderr)
        subprocess.run(args, check=True)


if __name__ == "__main__":
    main()
