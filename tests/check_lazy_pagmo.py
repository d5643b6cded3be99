#!/usr/bin/env python3
"""The pagmo family loads pagmo only when a pagmo designer runs (designers/pagmo/pagmo_module.hpp).
The dynamic loader's own record (LD_DEBUG=files, which shares no code with ismc) must show no
libpagmo for `ismc --version` and `ismc designers` (which lists the pagmo designers), and the pagmo
module with libpagmo for a small pagmo:de design, which must still finish.

  check_lazy_pagmo.py ISMC SCENARIO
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


def main(ismc, scenario):
    failures = []
    for args in (["--version"], ["designers"]):
        r, objects = loaded([ismc] + args)
        if r.returncode != 0:
            failures.append(f"ismc {' '.join(args)} exited {r.returncode}")
        if any("libpagmo" in o for o in objects):
            failures.append(f"ismc {' '.join(args)} loaded libpagmo")
        if args == ["designers"] and "pagmo:ALG" not in r.stdout:
            failures.append("ismc designers does not list pagmo:ALG")
    with tempfile.TemporaryDirectory() as tmp:
        r, objects = loaded([ismc, "design", "--quiet", "--scenario", scenario, "--designer",
                             "pagmo:de", "--budget", "20", "--seed", "1", "--out",
                             os.path.join(tmp, "de")])
        if r.returncode != 0:
            failures.append(f"the pagmo:de design exited {r.returncode}: {r.stderr[-400:]}")
        if not any("libismc_pagmo_module" in o for o in objects):
            failures.append("the pagmo:de design did not load the pagmo module")
        if not any("libpagmo" in o for o in objects):
            failures.append("the pagmo:de design did not load libpagmo")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
