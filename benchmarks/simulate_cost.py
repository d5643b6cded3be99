#!/usr/bin/env python3
"""What `ismc simulate` of a scenario costs against one fitness evaluation of it, measured in one
run, interleaved (a repetition of each in turn, so that a change of machine load hits both).

  benchmarks/simulate_cost.py BUILD_DIR [SCENARIO] [REPETITIONS] [CPU]

BUILD_DIR holds experiments/ismc and benchmarks/bench_fitness (e.g. build/release). Simulate is
timed as a whole process, wall clock, start-up and output writing included (what a user waits
for); `ismc --version` gives the start-up alone. The evaluation is BM_PaperFitnessEvaluation's
CPU time per evaluation (the paper scenario). Prints medians, spreads (min to max) and the ratio
of the medians. With CPU, every process runs pinned to that CPU (on a virtual machine whose CPUs
differ in speed, unpinned runs mix them: the AVX-512 machine of results/scaling has one about 20 %
slower than the other).
"""
import os
import json
import statistics
import subprocess
import sys
import tempfile
import time


def wall(cmd):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def evaluation_seconds(bench):
    out = subprocess.run([bench, "--benchmark_filter=^BM_PaperFitnessEvaluation/",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True)
    b = json.loads(out.stdout)["benchmarks"][0]
    assert b["time_unit"] == "ms", b["time_unit"]
    return b["cpu_time"] / 1000.0


def summary(name, xs):
    return f"| {name} | {statistics.median(xs):.3f} | {min(xs):.3f} to {max(xs):.3f} |"


def main(build, scenario="experiments/scenarios/paper.yaml", reps=5, cpu=None):
    if cpu is not None:
        os.sched_setaffinity(0, {int(cpu)})  # the child processes inherit it
    ismc = f"{build}/experiments/ismc"
    bench = f"{build}/benchmarks/bench_fitness"
    sim, start, ev = [], [], []
    with tempfile.TemporaryDirectory() as out:
        for _ in range(int(reps)):
            sim.append(wall([ismc, "simulate", "--scenario", scenario, "--out", out + "/run",
                             "--quiet", "--force"]))
            start.append(wall([ismc, "--version"]))
            ev.append(evaluation_seconds(bench))
    pinned = f", pinned to CPU {cpu}" if cpu is not None else ""
    print(f"{reps} repetitions each, {scenario}{pinned}\n")
    print("| measured | median (s) | spread (s) |\n|---|---|---|")
    print(summary("`ismc simulate` (process, wall)", sim))
    print(summary("`ismc --version` (start-up)", start))
    print(summary("one evaluation (BM_PaperFitnessEvaluation, CPU)", ev))
    print(f"\nsimulate / evaluation: {statistics.median(sim) / statistics.median(ev):.3f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(*sys.argv[1:])
