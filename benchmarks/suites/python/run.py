#!/usr/bin/env python3
"""Runs benchmarks/suites/python/suite.yaml: the Python designers beside C++ ones (docs/python.md).

Registers SciPy's differential evolution and Optuna's TPE and CMA-ES samplers, then runs the
suite in this process with ismc.run_suite (it resumes).

  PYTHONPATH=build/release/python python3 benchmarks/suites/python/run.py --out results/suites/python

With --reevaluate it runs nothing and checks every finished run's best design instead.
"""
import argparse
import os
import sys

import ismc
from ismc_designers import OptunaSampler, ScipyDifferentialEvolution

HERE = os.path.dirname(os.path.abspath(__file__))

# One generation or batch size for every Python designer, near the GA's and PSO's populations.
DESIGNERS = {
    "scipy_de": ScipyDifferentialEvolution(population=24),
    "optuna_tpe": OptunaSampler("tpe", batch=8),
    "optuna_cmaes": OptunaSampler("cmaes", batch=8),
}


def register():
    for name, designer in DESIGNERS.items():
        ismc.register_designer(name, designer)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--suite", default=os.path.join(HERE, "suite.yaml"))
    p.add_argument("--out", required=True)
    p.add_argument("--max-runs", type=int, default=-1)
    p.add_argument("--reevaluate", action="store_true",
                   help="run nothing: evaluate every finished run's best design again "
                        "(as ismc bench suite --reevaluate); exit 1 if one differs")
    p.add_argument("--summary-only", action="store_true",
                   help="run nothing: write the summary of the finished runs again "
                        "(as ismc bench suite --summary-only)")
    a = p.parse_args()
    register()
    if a.summary_only:
        ismc.summarise_suite(a.suite, a.out)
        print(f"suite summary: {a.out}/summary.md")
        return
    if a.reevaluate:
        r = ismc.reevaluate_suite(a.suite, a.out, threads=2)
        worst = f" ({r['worst']})" if r["worst"] else ""
        print(f"suite re-evaluation: {r['identical']} of {r['runs']} runs the same bit for bit; "
              f"largest relative change of a fitness {r['max_relative']:.6g}{worst}; "
              f"{a.out}/reevaluation.csv")
        sys.exit(0 if r["identical"] == r["runs"] else 1)
    done = ismc.run_suite(a.suite, a.out, max_runs=a.max_runs)
    print(f"python suite: {done} runs done now", file=sys.stderr)


if __name__ == "__main__":
    main()
