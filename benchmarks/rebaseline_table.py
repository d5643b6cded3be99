#!/usr/bin/env python3
"""The before/after table of a re-baselining (an evaluator version change): every headline number.

  rebaseline_table.py [--from A --to B] OLD_PAPER NEW_PAPER SUITES_DIR [OLD_SUITES_DIR] > results/REBASELINE.md

OLD_PAPER and NEW_PAPER are `ismc reproduce` folders of the old and the new evaluator (the old one
from git, e.g. `git archive REV results/paper | tar -x -C /tmp/old`); SUITES_DIR holds the suite
folders, each with the reevaluation.csv of `ismc bench suite --reevaluate` (recorded: the old
evaluator's value, reevaluated: the new one's). Prints Markdown: the MSE and effort tables and the
designed gains cell by cell, the claims' verdicts, each suite's per-designer medians with their
order, and the largest relative change of each table, saying which verdicts or rankings changed.
OLD_SUITES_DIR, if given, holds the old evaluator's held_out.csv and full_task.csv of each suite
(OLD_SUITES_DIR/NAME/held_out.csv, from git): the held-out evaluations, which are not runs'
records but fresh evaluations of each best design, are compared with the new ones too. Where it
holds a suite's reevaluation.csv too (the old evaluator's re-evaluation), the suites' "before" is
that file's re-evaluated value instead of the runs' own record. --from and --to name the two
evaluator versions (default 3 and 4).
"""
import csv
import json
import os
import statistics
import sys


def rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def rel(new, old):
    if new == old:
        return 0.0
    return abs(new - old) / abs(old) if old != 0 else abs(new - old)


def number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def numeric_table(old_dir, new_dir, name, keys):
    """Every numeric cell of OLD/name against NEW/name, rows matched by the columns `keys`."""
    def keyed(d):
        return {tuple(r[k] for k in keys): r for r in rows(os.path.join(d, name))}
    old, new = keyed(old_dir), keyed(new_dir)
    worst, where, cells, changed = 0.0, "", 0, []
    for k, r in old.items():
        if k not in new:
            changed.append(f"row {' '.join(k)} missing after")
            continue
        for col, v in r.items():
            a, b = number(v), number(new[k].get(col))
            if a is None or b is None:
                if v != new[k].get(col):
                    changed.append(f"{' '.join(k)} {col}: {v} -> {new[k].get(col)}")
                continue
            cells += 1
            d = rel(b, a)
            if d > worst:
                worst, where = d, f"{' '.join(k)} {col} ({v} -> {new[k][col]})"
    return worst, where, cells, changed


def order_change(med_old, med_new):
    """'the same', or the pairs of designers whose order by median reverses (medians within 1e-9
    of each other are a tie, which no reordering of ties counts as a change)."""
    def order(m, a, b):
        if abs(m[a] - m[b]) <= 1e-9 * max(abs(m[a]), abs(m[b])):
            return 0
        return 1 if m[a] > m[b] else -1
    names = sorted(med_old)
    reversed_pairs = [f"{a} / {b}" for i, a in enumerate(names) for b in names[i + 1:]
                      if order(med_old, a, b) * order(med_new, a, b) < 0]
    ties = sum(1 for i, a in enumerate(names) for b in names[i + 1:]
               if (order(med_old, a, b) == 0) != (order(med_new, a, b) == 0))
    if not reversed_pairs and not ties:
        return "the same"
    return (f"{len(reversed_pairs)} pairs reversed ({', '.join(reversed_pairs)}), "
            f"{ties} ties made or broken")


def held_out_tables(p, overall, old_suites, suites_dir):
    """The held-out and full-task evaluations of each suite, old against new: per problem the
    largest relative change of a design's or the reference's value, the order of the designers
    by median, and how many designs fall below the reference gains."""
    changed = total = 0
    p("\n## Held-out and full-task evaluations (each best design evaluated afresh)\n")
    p("| suite | file | problem | designs | largest relative change | where | order of the "
      "designers by median | designs below the reference, before and after |")
    p("|---|---|---|---|---|---|---|---|")
    for suite in sorted(os.listdir(suites_dir)):
        for name in ("held_out.csv", "full_task.csv"):
            new_path = os.path.join(suites_dir, suite, name)
            old_path = os.path.join(old_suites, suite, name)
            if not (os.path.exists(new_path) and os.path.exists(old_path)):
                continue
            old = {(r["problem"], r["designer"], r["seed"]): r for r in rows(old_path)}
            by_problem = {}
            for r in rows(new_path):
                by_problem.setdefault(r["problem"], []).append(r)
            for problem, rs in by_problem.items():
                worst, where, per_old, per_new = 0.0, "", {}, {}
                below = [0, 0]
                missing = [r for r in rs if (r["problem"], r["designer"], r["seed"]) not in old]
                for r in missing:
                    p(f"| {suite} | `{name}` | {problem} | {r['designer']} seed {r['seed']} | "
                      "no value before | | | |")
                rs = [r for r in rs if r not in missing]
                for r in rs:
                    o = old[(r["problem"], r["designer"], r["seed"])]
                    for col in ("held_out", "reference_held_out"):
                        d = rel(float(r[col]), float(o[col]))
                        if d > worst:
                            worst, where = d, f"{r['designer']} seed {r['seed']} {col}"
                    per_old.setdefault(r["designer"], []).append(float(o["held_out"]))
                    per_new.setdefault(r["designer"], []).append(float(r["held_out"]))
                    below[0] += o["loses_to_reference"] == "1"
                    below[1] += r["loses_to_reference"] == "1"
                same = order_change({d: statistics.median(v) for d, v in per_old.items()},
                                    {d: statistics.median(v) for d, v in per_new.items()})
                total += 1
                changed += same != "the same" or below[0] != below[1]
                overall.append((worst, f"{suite} {name} {problem}: {where}"))
                p(f"| {suite} | `{name}` | {problem} | {len(rs)} | {worst:.3g} | {where} | {same} "
                  f"| {below[0]}, {below[1]} |")
    return changed, total


INTRODUCTIONS = {
    (1, 2): ["Version 2 runs the lock-step kernel for every loop it serves (single evaluations and "
             "simulations included), summing in its own order instead of a copy of Eigen's, with "
             "its own sine, cosine and tanh (`core/sim/lane_math.hpp`, within 2 ulp of the C "
             "library's) instead of the C library's.",
             "Version 3 moved only `measurement.exact` to the kernel, which no committed result "
             "uses: `results/paper` made again on version 3 is version 2's bit for bit apart from "
             "timings (`benchmarks/same_reproduction.py`: 37 files, 0 differ), so every number "
             "below is version 3's too. The held-out caches were recomputed on version 3."],
    (3, 4): ["Version 4 writes the kernel's fused multiply-adds out (`mul_add`, `mul_sub`, "
             "`neg_mul_add` in `core/sim/lockstep_kernel.hpp` and `lane_math.hpp`, each rounded "
             "once on every lane type), turns repeated divisions into multiplications by one "
             "reciprocal and computes the symmetric blocks of the mass matrix once. Every "
             "evaluation changes in its last bits; the question is whether any verdict, ranking or "
             "headline number moves."],
}


def main(old_dir, new_dir, suites_dir, old_suites=None, versions=(3, 4)):
    out = []
    p = out.append
    p(f"# Re-baselining: evaluator version {versions[0]} to {versions[1]}\n")
    for line in INTRODUCTIONS.get(tuple(versions), []):
        p(line + "\n")
    p("Written by `benchmarks/rebaseline_table.py`; the commands are at the end.\n")
    overall = []
    rankings = rankings_changed = 0
    p("## The paper reproduction (`results/paper`)\n")
    p("| table | cells | largest relative change | where | other changes |")
    p("|---|---|---|---|---|")
    for name, keys in [("mse.csv", ["controller"]), ("mse_mujoco.csv", ["controller"]),
                       ("effort.csv", ["controller"]), ("gains.csv", ["gain"]),
                       ("study.csv", ["u_m"]), ("phi_study.csv", ["controller", "phi"])]:
        if not os.path.exists(os.path.join(old_dir, name)):
            continue
        worst, where, cells, changed = numeric_table(old_dir, new_dir, name, keys)
        overall.append((worst, f"results/paper/{name}: {where}"))
        p(f"| `{name}` | {cells} | {worst:.3g} | {where} | {'; '.join(changed) or 'none'} |")
    p("\nThe CSV tables hold 6 significant digits: a change of 0 there is a change below them. "
      "The GA designs' result.json hold every digit:\n")
    p("| design | fitness before | fitness after | relative change | largest relative change of a "
      "variable | evaluations |")
    p("|---|---|---|---|---|---|")
    for d in ("design", "design_adaptive"):
        a_path, b_path = (os.path.join(x, d, "result.json") for x in (old_dir, new_dir))
        if not (os.path.exists(a_path) and os.path.exists(b_path)):
            continue
        with open(a_path) as f:
            a = json.load(f)
        with open(b_path) as f:
            b = json.load(f)
        dv = max((rel(b["best"][k], v) for k, v in a["best"].items()), default=0.0)
        fa, fb = a["fitness"], b["fitness"]
        overall.append((rel(fb, fa), f"results/paper/{d}/result.json fitness"))
        p(f"| `{d}` | {fa!r} | {fb!r} | {rel(fb, fa):.3g} | {dv:.3g} | {b['evaluations']} |")
    old_c = {r["claim"]: r for r in rows(os.path.join(old_dir, "claims.csv"))}
    new_c = {r["claim"]: r for r in rows(os.path.join(new_dir, "claims.csv"))}
    flips = [f"{c}: {r['verdict']} -> {new_c[c]['verdict']}" for c, r in old_c.items()
             if c in new_c and new_c[c]["verdict"] != r["verdict"]]
    p(f"\nClaims: {len(old_c)} before, {len(new_c)} after; verdicts changed: "
      f"{len(flips)}{' (' + '; '.join(flips) + ')' if flips else ''}.\n")
    p("## The suites (each run's best design re-evaluated)\n")
    p(f"Medians over each designer's runs of the best fitness as version {versions[0]} evaluated it "
      f"(its re-evaluation where the old suite folder has one, else the runs' own record) and of "
      f"the same designs re-evaluated by version {versions[1]}.\n")
    p("| suite | problem | runs | largest relative change | where | order of the designers by median |")
    p("|---|---|---|---|---|---|")
    for suite in sorted(os.listdir(suites_dir)):
        path = os.path.join(suites_dir, suite, "reevaluation.csv")
        if not os.path.exists(path):
            continue
        before = {}
        old_path = os.path.join(old_suites, suite, "reevaluation.csv") if old_suites else ""
        if old_path and os.path.exists(old_path):
            before = {(r["problem"], r["designer"], r["seed"]): r["reevaluated"]
                      for r in rows(old_path)}
        by_problem = {}
        for r in rows(path):
            by_problem.setdefault(r["problem"], []).append(r)
        for problem, rs in by_problem.items():
            worst, where = 0.0, ""
            med_old, med_new = {}, {}
            per = {}
            for r in rs:
                a = float(before.get((r["problem"], r["designer"], r["seed"]), r["recorded"]))
                b = float(r["reevaluated"])
                d = rel(b, a)
                if d > worst:
                    worst, where = d, f"{r['designer']} seed {r['seed']}"
                per.setdefault(r["designer"], []).append((a, b))
            for d, v in per.items():
                med_old[d] = statistics.median(x for x, _ in v)
                med_new[d] = statistics.median(y for _, y in v)
            same = order_change(med_old, med_new)
            overall.append((worst, f"{suite} {problem}: {where}"))
            rankings += 1
            rankings_changed += same != "the same"
            p(f"| {suite} | {problem} | {len(rs)} | {worst:.3g} | {where} | {same} |")
    if old_suites:
        held_changed, held_total = held_out_tables(p, overall, old_suites, suites_dir)
        rankings += held_total
        rankings_changed += held_changed
    w = max(overall, key=lambda t: t[0]) if overall else (0, "")
    p(f"\n**Largest relative change of any number above: {w[0]:.3g}** ({w[1]}).")
    out.insert(2, f"**Summary: {len(flips)} of {len(old_c)} claim verdicts changed; "
                  f"{rankings_changed} of {rankings} suite rankings changed; the largest relative "
                  f"change of any number is {w[0]:.3g} ({w[1]}).**\n")
    p("\n## Commands\n")
    p(f"    git archive <version-{versions[0]} commit> results/paper | tar -x -C /tmp/old")
    p("    ./build/release/experiments/ismc reproduce --out results/paper --threads 2")
    p("    ./build/release/experiments/ismc bench suite --suite benchmarks/suites/NAME.yaml "
      "--out results/suites/NAME --reevaluate --threads 2   # every suite")
    p("    PYTHONPATH=build/release/python python3 benchmarks/suites/python/run.py "
      "--out results/suites/python --reevaluate")
    if old_suites:
        p("    ./build/release/experiments/ismc bench suite --suite benchmarks/suites/task-designs.yaml "
          "--out results/suites/task-designs --summary-only --threads 2   # held-out, afresh")
        p("    PYTHONPATH=build/release/python python3 benchmarks/suites/python/run.py "
          "--out results/suites/python --summary-only   # full task, afresh")
        p(f"    git archive <version-{versions[0]} commit> results/suites/task-designs/held_out.csv "
          "results/suites/python/full_task.csv results/suites/*/reevaluation.csv | tar -x -C /tmp/old")
    p(f"    python3 benchmarks/rebaseline_table.py --from {versions[0]} --to {versions[1]} "
      "/tmp/old/results/paper results/paper "
      f"results/suites{' /tmp/old/results/suites' if old_suites else ''} > results/REBASELINE.md")
    print("\n".join(out))


if __name__ == "__main__":
    args = sys.argv[1:]
    versions = [3, 4]
    for i, flag in enumerate(("--from", "--to")):
        if flag in args:
            k = args.index(flag)
            if k + 1 >= len(args) or not args[k + 1].isdigit():
                print(f"rebaseline_table.py: {flag} needs a version number", file=sys.stderr)
                sys.exit(2)
            versions[i] = int(args[k + 1])
            del args[k:k + 2]
    if len(args) not in (3, 4):
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    main(*args, versions=tuple(versions))
