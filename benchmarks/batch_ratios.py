#!/usr/bin/env python3
"""The scalar / lock-step table of Google Benchmark's JSON for the BM_*BatchOf8 benchmarks.

  batch_ratios.py results/scaling/controllers_batch.json > results/scaling/controllers_batch.md

Each benchmark ran both paths in one process (lockstep:0 scalar, lockstep:1 lock-step) on the
same 8 candidates; the table gives the median and standard deviation of the CPU time per batch
of 8 over the repetitions, and the ratio of the medians.
"""
import json
import sys


def main(path):
    with open(path) as f:
        d = json.load(f)
    rows = {}
    for b in d["benchmarks"]:
        agg = b.get("aggregate_name")
        if agg not in ("median", "stddev"):
            continue
        name, _, rest = b["run_name"].partition("/lockstep:")
        path_kind = "lockstep" if rest.startswith("1") else "scalar"
        r = rows.setdefault(name, {})
        r[(path_kind, agg)] = b["cpu_time"]
        r["reps"] = b.get("repetitions", "")
        if path_kind == "lockstep":
            r["label"] = b.get("label", "")
    ctx = d["context"]
    print(f"# Lock-step against scalar, per batch of 8 evaluations on one core\n")
    print(f"Machine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
          f"{ctx.get('date')}; source: `{path}`.\n")
    print("| benchmark | lock-step path | scalar median (ms) | scalar sd | lock-step median (ms) "
          "| lock-step sd | scalar / lock-step |")
    print("|---|---|---|---|---|---|---|")
    for name, r in rows.items():
        s, l = r[("scalar", "median")], r[("lockstep", "median")]
        print(f"| {name} | {r.get('label', '')} | {s:.0f} | {r[('scalar', 'stddev')]:.0f} | "
              f"{l:.0f} | {r[('lockstep', 'stddev')]:.0f} | {s / l:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
