#!/usr/bin/env python3
"""Figures of `ismc reproduce`, matching the paper's Fig. 4-11 and 15-20, and the landscape slices.

Usage: plot_reproduction.py RESULT_DIR   (reads timeseries_*.csv and slices.csv, writes PNGs)
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = ["x", "y", "z", "alpha", "beta", "gamma"]
UNITS = {"x": "m", "y": "m", "z": "m", "alpha": "rad", "beta": "rad", "gamma": "rad"}
TITLES = {"x": "x direction", "y": "y direction", "z": "z direction",
          "alpha": "roll angle", "beta": "pitch angle", "gamma": "yaw angle"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.tight_layout()
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


def tracking(d, runs, axis, path, title):
    """Desired vs actual (top) and tracking error X_d - X (bottom) for each run."""
    fig, (top, bot) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    first = next(iter(runs.values()))
    top.plot(first["t"], first["Xd_" + axis], "k--", lw=1.5, label="desired")
    for name, ts in runs.items():
        top.plot(ts["t"], ts["X_" + axis], lw=1, label=name)
        bot.plot(ts["t"], [a - b for a, b in zip(ts["Xd_" + axis], ts["X_" + axis])], lw=1, label=name)
    top.set_ylabel(f"{axis} ({UNITS[axis]})")
    top.set_title(title)
    top.legend(fontsize=8)
    bot.set_ylabel(f"error ({UNITS[axis]})")
    bot.set_xlabel("time (s)")
    bot.legend(fontsize=8)
    for a in (top, bot):
        a.grid(alpha=0.3)
    save(fig, path)


def forces(ts, legs, path, title):
    fig, ax = plt.subplots(figsize=(7, 4))
    for i in legs:
        ax.plot(ts["t"], ts[f"tau_{i}"], lw=1, label=f"leg {i}")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("leg force (N)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, path)


def slices(d):
    path = os.path.join(d, "slices.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    by = defaultdict(lambda: ([], []))
    for r in rows:
        by[r["variable"]][0].append(float(r["value"]))
        by[r["variable"]][1].append(float(r["fitness"]))
    names = list(by)
    fig, axs = plt.subplots(2, (len(names) + 1) // 2, figsize=(13, 5), sharey=True)
    for ax, n in zip(axs.flat, names):
        ax.plot(*by[n], "o-", ms=3)
        ax.set_title(n, fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle("fitness along each variable through the GA design")
    save(fig, os.path.join(d, "slices.png"))


def main(d):
    ts = {}
    for name, label in [("pid", "PID"), ("smc", "simple SMC"),
                        ("task_ismc_paper_gains", "task-space ISMC"),
                        ("hybrid_ismc_paper_gains", "hybrid ISMC")]:
        ts[label] = read(os.path.join(d, f"timeseries_{name}.csv"))
    for k, axis in enumerate(AXES):
        tracking(d, {n: ts[n] for n in ["task-space ISMC", "simple SMC", "PID"]}, axis,
                 os.path.join(d, f"fig{4 + k:02d}_{axis}.png"),
                 f"Fig. {4 + k}: task-space ISMC, simple SMC and PID, {TITLES[axis]}")
        tracking(d, {n: ts[n] for n in ["task-space ISMC", "hybrid ISMC"]}, axis,
                 os.path.join(d, f"fig{15 + k}_{axis}.png"),
                 f"Fig. {15 + k}: task-space vs hybrid ISMC, {TITLES[axis]}")
    forces(ts["task-space ISMC"], [1, 2, 3], os.path.join(d, "fig10_forces_legs_1_3.png"),
           "Fig. 10: leg forces of the task-space ISMC, legs 1-3")
    forces(ts["task-space ISMC"], [4, 5, 6], os.path.join(d, "fig11_forces_legs_4_6.png"),
           "Fig. 11: leg forces of the task-space ISMC, legs 4-6")
    slices(d)


if __name__ == "__main__":
    main(sys.argv[1])
