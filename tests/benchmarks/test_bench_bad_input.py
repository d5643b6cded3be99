#!/usr/bin/env python3
"""A benchmark binary run outside the repository root finds no scenario file: it must exit 2 with
a message naming the file and saying where to run it, not abort on a signal, and must leave no
--benchmark_out file behind (benchmarks/bench_main.cpp).

  test_bench_bad_input.py BENCH_FITNESS
"""
import os
import subprocess
import sys
import tempfile


def main(bench):
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.json")
        r = subprocess.run([bench, "--benchmark_filter=^BM_PaperFitnessEvaluation/",
                            f"--benchmark_out={out}"], cwd=tmp, capture_output=True, text=True)
        if r.returncode != 2:
            failures.append(f"exit code {r.returncode}, not 2 (a negative code is a signal)")
        for part in ("experiments/scenarios/paper.yaml", "repository root"):
            if part not in r.stderr:
                failures.append(f"the message does not name '{part}': {r.stderr!r}")
        if os.path.exists(out):
            failures.append("the --benchmark_out file was left behind")
        r = subprocess.run([bench, "--benchmark_no_such_flag"], cwd=tmp, capture_output=True,
                           text=True)
        if r.returncode != 2:
            failures.append(f"an unknown flag exited {r.returncode}, not 2")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(os.path.abspath(sys.argv[1])))
