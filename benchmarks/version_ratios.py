#!/usr/bin/env python3
"""Side-by-side table of the BM_*BatchOf8 benchmarks of several builds, run alternately.

  version_ratios.py BASE NAME=ROUND1.json,ROUND2.json [NAME=...] > table.md

Each NAME is one build of bench_fitness and each of its files one round (the builds' rounds
interleaved in time, so that a drift of the machine's clock reaches every build alike). A row is
one benchmark and round: the CPU time per batch of 8 (the median of the round's repetitions) of
each build's lock-step path, the ratio of the BASE build's to every other build's, and, where a
build also ran the scalar path (lockstep:0) in that round, the scalar / lock-step ratio.
"""
import json
import sys


def medians(path):
    """{(benchmark, 'scalar' | 'lockstep'): median CPU ms} and the run's context."""
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        print(f"version_ratios.py: {path}: not a Google Benchmark JSON file ({e})", file=sys.stderr)
        sys.exit(2)
    out = {}
    for b in d["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name, _, rest = b["run_name"].partition("/lockstep:")
        out[(name, "lockstep" if rest.startswith("1") else "scalar")] = b["cpu_time"]
    return out, d["context"]


def main(args):
    if len(args) < 2 or any("=" not in a for a in args[1:]):
        sys.exit("usage: version_ratios.py BASE NAME=ROUND1.json[,ROUND2.json...] [NAME=...]")
    base = args[0]
    builds = {}
    for a in args[1:]:
        name, _, files = a.partition("=")
        builds[name] = [medians(p) for p in files.split(",")]
    if base not in builds:
        sys.exit(f"version_ratios.py: BASE '{base}' is not one of {', '.join(builds)}")
    names = list(builds)
    rounds = min(len(r) for r in builds.values())
    ctx = builds[names[-1]][0][1]
    print("# Lock-step CPU time per batch of 8, builds side by side\n")
    print(f"Machine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
          f"{ctx.get('date')}; {rounds} rounds, each a median of its repetitions (ms).\n")
    others = [n for n in names if n != base]
    scalar_builds = [n for n in names
                     if any(k[1] == "scalar" for k in builds[n][0][0])]
    head = (["benchmark", "round"] + [f"{n} (ms)" for n in names] +
            [f"{base} / {n}" for n in others] + [f"scalar / {n}" for n in scalar_builds])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    benchmarks = sorted({k[0] for k in builds[base][0][0]})
    for bench in benchmarks:
        for r in range(rounds):
            lock = {n: builds[n][r][0].get((bench, "lockstep")) for n in names}
            row = [bench, str(r + 1)] + [f"{lock[n]:.0f}" for n in names]
            row += [f"{lock[base] / lock[n]:.3f}" for n in others]
            for n in scalar_builds:
                s = builds[n][r][0].get((bench, "scalar"))
                row.append(f"{s / lock[n]:.3f}" if s else "")
            print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
