#!/usr/bin/env python3
"""A designer family with a module (designers/common/module_loader.hpp) loads its solver library
only when one of its designers runs. The dynamic loader's own record (LD_DEBUG=files, which shares
no code with ismc) must show no LIBRARY for `ismc --version` and `ismc designers` (which lists the
family's designers, LISTED), and the family's MODULE with LIBRARY for a small design with
DESIGNER, which must still finish.

  check_lazy_module.py ISMC SCENARIO LIBRARY MODULE LISTED DESIGNER
  e.g. check_lazy_module.py build/release/experiments/ismc experiments/scenarios/quick.yaml \\
       libpagmo libismc_pagmo_module pagmo:ALG pagmo:de
"""
import os
import subprocess
import sys
import tempfile


def loaded(cmd):
    env = dict(os.environ, LD_DEBUG="files")
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    objects = [line for line in r.stderr.splitlines() if "file=" in line]
    return r, objects


def main(ismc, scenario, library, module, listed, designer):
    failures = []
    for args in (["--version"], ["designers"]):
        r, objects = loaded([ismc] + args)
        if r.returncode != 0:
            failures.append(f"ismc {' '.join(args)} exited {r.returncode}")
        if any(library in o for o in objects):
            failures.append(f"ismc {' '.join(args)} loaded {library}")
        if args == ["designers"] and listed not in r.stdout:
            failures.append(f"ismc designers does not list {listed}")
    with tempfile.TemporaryDirectory() as tmp:
        r, objects = loaded([ismc, "design", "--quiet", "--scenario", scenario, "--designer",
                             designer, "--budget", "20", "--seed", "1", "--out",
                             os.path.join(tmp, "run")])
        if r.returncode != 0:
            failures.append(f"the {designer} design exited {r.returncode}: {r.stderr[-400:]}")
        if not any(module in o for o in objects):
            failures.append(f"the {designer} design did not load {module}")
        if not any(library in o for o in objects):
            failures.append(f"the {designer} design did not load {library}")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
