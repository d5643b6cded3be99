#!/usr/bin/env python3
"""Figures of a designer suite: convergence curves with quartile bands and fixed-target ECDFs.

Usage: plot_suite.py SUITE_DIR   (reads convergence.csv and ecdf.csv, writes PNG files there)
"""
import csv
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


def main(d):
    conv = read(os.path.join(d, "convergence.csv"))
    ecdf = read(os.path.join(d, "ecdf.csv"))
    problems = sorted({r["problem"] for r in conv})
    for p in problems:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        by = defaultdict(list)
        for r in conv:
            if r["problem"] == p:
                by[r["designer"]].append(r)
        for name, rows in by.items():
            e = [int(r["evaluations"]) for r in rows]
            med = [float(r["median"]) for r in rows]
            ax.plot(e, med, label=name)
            ax.fill_between(e, [float(r["q1"]) for r in rows], [float(r["q3"]) for r in rows], alpha=0.2)
        ax.set_xscale("log")
        ax.set_xlabel("fitness evaluations")
        ax.set_ylabel("best fitness so far (median, quartile band)")
        ax.set_title(f"convergence: {p}")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        save(fig, os.path.join(d, f"convergence_{p}.png"))

        fig, ax = plt.subplots(figsize=(7, 4.5))
        by = defaultdict(list)
        for r in ecdf:
            if r["problem"] == p:
                by[r["designer"]].append(r)
        for name, rows in by.items():
            ax.step([int(r["evaluations"]) for r in rows], [float(r["fraction"]) for r in rows],
                    where="post", label=name)
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("fitness evaluations")
        ax.set_ylabel("fraction of (run, target) pairs reached")
        ax.set_title(f"fixed-target ECDF: {p}")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        save(fig, os.path.join(d, f"ecdf_{p}.png"))


if __name__ == "__main__":
    main(sys.argv[1])
