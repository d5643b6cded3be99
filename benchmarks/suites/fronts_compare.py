#!/usr/bin/env python3
"""Both controllers' fronts compared across the problems of a fronts suite (docs/suites.md#fronts).

The suite summary tests designers within a problem; here the problems are the controllers, on one
fixed normalisation, so their hypervolumes compare directly. For each budget of hypervolume.csv:
each problem's median and range of the normalised hypervolume, and the exact two-sided
Mann-Whitney test between the two problems (scipy.stats.mannwhitneyu, method "exact"; one test per
budget, Holm-corrected over the budgets) with Vargha-Delaney A12. Writes SUITE/compare/compare.md.

  python3 benchmarks/suites/fronts_compare.py results/suites/fronts task-ismc hybrid-ismc
"""
import csv
import os
import sys
from collections import defaultdict

from scipy.stats import mannwhitneyu


def a12(a, b):
    return sum((x > y) + 0.5 * (x == y) for x in a for y in b) / (len(a) * len(b))


def holm(ps):
    """Holm's step-down adjustment of the p-values `ps`, in their order."""
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    adj, running = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        adj[i] = running
    return adj


def main(suite, first, second):
    hv = defaultdict(lambda: defaultdict(list))  # budget -> problem -> values
    with open(os.path.join(suite, "hypervolume.csv"), newline="") as f:
        for r in csv.DictReader(f):
            hv[int(r["evaluations"])][r["problem"]].append(float(r["hypervolume"]))
    rows, ps = [], []
    for budget in sorted(hv):
        a, b = sorted(hv[budget][first]), sorted(hv[budget][second])
        if len(a) < 2 or len(b) < 2:
            continue
        p = mannwhitneyu(a, b, alternative="two-sided", method="exact").pvalue
        rows.append((budget, a, b, p, a12(a, b)))
        ps.append(p)
    adjusted = holm(ps)  # over the budgets
    med = lambda v: (v[(len(v) - 1) // 2] + v[len(v) // 2]) / 2  # noqa: E731
    out = [f"# `{first}` against `{second}`: normalised hypervolume of each run's front\n",
           f"From `{suite}/hypervolume.csv` (each run at each fixed budget; one fixed ideal and "
           "nadir for both problems, so the values compare). Exact two-sided Mann-Whitney test "
           "per budget, Holm-corrected over the budgets; A12 = P(first > second) + P(=)/2.\n",
           f"| evaluations | runs | {first} median [min, max] | runs | {second} median [min, max] "
           "| p | p_Holm | A12 |", "|---|---|---|---|---|---|---|---|"]
    for (budget, a, b, p, e), ph in zip(rows, adjusted):
        out.append(f"| {budget} | {len(a)} | {med(a):.6g} [{a[0]:.6g}, {a[-1]:.6g}] | {len(b)} | "
                   f"{med(b):.6g} [{b[0]:.6g}, {b[-1]:.6g}] | {p:.3g} | {ph:.3g} | {e:.3g} |")
    os.makedirs(os.path.join(suite, "compare"), exist_ok=True)
    path = os.path.join(suite, "compare", "compare.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(path + ".tmp", path)
    print(path)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(*sys.argv[1:])
