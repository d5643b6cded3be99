#!/usr/bin/env python3
"""Figures of a designer suite: convergence curves with quartile bands and fixed-target ECDFs.

Usage: plot_suite.py SUITE_DIR   (reads convergence.csv and ecdf.csv, writes PNG files there)

Each designer has its own colour, a line style per family and a marker, so that 20 designers stay
apart in print; the convergence figure draws the reference gains' fitness (the scenario's own
gains, from the runs' result.json) as a dashed black line.
"""
import csv
import glob
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return path


# one line style per designer family, so 20+ designers stay apart in one legend
FAMILY_STYLE = {"nlopt": "--", "pagmo": ":", "ipopt": "-.", "ceres": "-."}


MARKERS = ["o", "s", "^", "v", "D", "P", "X", "*", "<", ">"]


def style(i, name):
    return {"color": plt.get_cmap("tab20")(i % 20),
            "linestyle": FAMILY_STYLE.get(name.split(":")[0], "-"), "linewidth": 1.6,
            "marker": MARKERS[i % len(MARKERS)], "markersize": 4, "markevery": 0.2}


def reference_fitness(d, problem):
    """The reference gains' fitness of a problem, from the first of its runs that records it."""
    for path in sorted(glob.glob(os.path.join(d, "runs", problem, "*", "seed-*", "result.json"))):
        with open(path) as f:
            ref = json.load(f).get("reference", {})
        if "fitness" in ref:
            return ref["fitness"]
    return None


def by_designer(rows, problem):
    by = defaultdict(list)
    for r in rows:
        if r["problem"] == problem:
            by[r["designer"]].append(r)
    return by


def finish(fig, ax, ylabel, title, path):
    ax.set_xscale("log")
    ax.set_xlabel("fitness evaluations")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, path)


def main(d):
    written = []
    conv = read(os.path.join(d, "convergence.csv"))
    ecdf = read(os.path.join(d, "ecdf.csv"))
    for p in sorted({r["problem"] for r in conv}):
        fig, ax = plt.subplots(figsize=(9, 4.8))
        for i, (name, rows) in enumerate(by_designer(conv, p).items()):
            e = [int(r["evaluations"]) for r in rows]
            st = style(i, name)
            ax.plot(e, [float(r["median"]) for r in rows], label=name, **st)
            ax.fill_between(e, [float(r["q1"]) for r in rows], [float(r["q3"]) for r in rows],
                            color=st["color"], alpha=0.15)
        ref = reference_fitness(d, p)
        if ref is not None:
            ax.axhline(ref, color="black", linestyle="--", linewidth=1.2,
                       label="reference gains, f = %.4g" % ref)
        written.append(finish(fig, ax, "best fitness so far (median, quartile band)", f"convergence: {p}",
               os.path.join(d, f"convergence_{p}.png")))

        fig, ax = plt.subplots(figsize=(9, 4.8))
        for i, (name, rows) in enumerate(by_designer(ecdf, p).items()):
            ax.step([int(r["evaluations"]) for r in rows], [float(r["fraction"]) for r in rows],
                    where="post", label=name, **style(i, name))
        ax.set_ylim(-0.02, 1.02)
        written.append(finish(fig, ax, "fraction of (run, target) pairs reached",
                              f"fixed-target ECDF: {p}", os.path.join(d, f"ecdf_{p}.png")))
    written.extend(fronts(d))
    return written


def fronts(d):
    """A suite with fronts (docs/suites.md#fronts): anytime hypervolume ECDFs per problem, and
    every problem's median attainment fronts in one figure (problems on one normalisation
    compare)."""
    written = []
    path = os.path.join(d, "hypervolume_ecdf.csv")
    if not os.path.exists(path):
        return written
    ecdf = read(path)
    for p in sorted({r["problem"] for r in ecdf}):
        fig, ax = plt.subplots(figsize=(9, 4.8))
        for i, (name, rows) in enumerate(by_designer(ecdf, p).items()):
            ax.step([int(r["evaluations"]) for r in rows], [float(r["fraction"]) for r in rows],
                    where="post", label=name, **style(i, name))
        ax.set_ylim(-0.02, 1.02)
        written.append(finish(fig, ax, "fraction of (run, hypervolume target) pairs reached",
                              f"anytime hypervolume: {p}",
                              os.path.join(d, f"hypervolume_ecdf_{p}.png")))
    att = read(os.path.join(d, "attainment.csv"))
    if att:
        fig, ax = plt.subplots(figsize=(8, 5))
        keys = sorted({(r["problem"], r["designer"]) for r in att})
        for i, (p, name) in enumerate(keys):
            rows = [r for r in att if r["problem"] == p and r["designer"] == name]
            pts = [(float(r["objective_1"]), float(r["objective_2"])) for r in rows]
            st = style(i, name)
            st["markevery"] = 1
            ax.step([x for x, _ in pts], [y for _, y in pts], where="post",
                    label=f"{p}, {name} (median of {rows[0]['of_runs']} runs)", **st)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("objective 1 (see summary.md)")
        ax.set_ylabel("objective 2")
        ax.set_title("median attainment fronts", fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        written.append(save(fig, os.path.join(d, "attainment.png")))
    return written


if __name__ == "__main__":
    main(sys.argv[1])
