#!/usr/bin/env python3
"""Figures of any folder ismc writes, chosen by what it holds (`ismc plot DIR`).

Usage: plot_folder.py DIR   (writes PNG files into DIR and lists them on stdout)

- a simulation (timeseries.csv): tracking_error.png (X - X_desired per axis), sliding.png
  (s_i / phi, the boundary layer at +-1), switching.png (the switching forces u1 per leg);
- a design (history.csv, result.json): convergence.png, every evaluation's fitness and the best
  so far against the evaluations, with the reference gains' fitness drawn in; and front.png for
  a multi-objective design (plot_front.py);
- a landscape (slices.csv, map.csv): slices_<term>.png, the fitness and each term along each
  variable through the design, and map.png, the fitness over the two-block scale map;
- a suite (summary.md and runs/): the convergence and ECDF figures of plot_suite.py.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = ["x", "y", "z", "alpha", "beta", "gamma"]
UNITS = {"x": "m", "y": "m", "z": "m", "alpha": "rad", "beta": "rad", "gamma": "rad"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows, name):
    return [float(r[name]) for r in rows]


def save(fig, path, written):
    tmp = path + ".tmp.png"
    fig.tight_layout()
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    written.append(path)


def boundary_layer(folder):
    """phi of the simulated controller from the folder's resolved scenario.yaml (None: no phi)."""
    try:
        import yaml
    except ImportError:
        return None
    path = os.path.join(folder, "scenario.yaml")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        s = yaml.safe_load(f) or {}
    gains = (s.get("controllers") or {}).get(s.get("controller", ""), {}) or {}
    phi = gains.get("phi")
    return float(phi) if phi is not None else None


def simulation(folder, written):
    rows = read(os.path.join(folder, "timeseries.csv"))
    t = column(rows, "t")
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True)
    for ax, a in zip(axes.flat, AXES):
        err = [x - xd for x, xd in zip(column(rows, "X_" + a), column(rows, "Xd_" + a))]
        ax.plot(t, err, color="tab:blue", linewidth=1)
        ax.set_title("tracking error %s" % a, fontsize=10)
        ax.set_ylabel("X - X_desired (%s)" % UNITS[a])
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    save(fig, os.path.join(folder, "tracking_error.png"), written)

    if "s_1" in rows[0]:
        phi = boundary_layer(folder)
        scale = phi if phi else 1.0
        fig, ax = plt.subplots(figsize=(9, 4.5))
        styles = ["-", "--", ":", "-.", (0, (5, 1)), (0, (3, 1, 1, 1))]
        for i in range(6):
            ax.plot(t, [v / scale for v in column(rows, "s_%d" % (i + 1))], linewidth=1,
                    linestyle=styles[i], label="s_%d" % (i + 1))
        if phi:
            for y in (-1, 1):
                ax.axhline(y, color="black", linewidth=0.8, linestyle="--")
            ax.set_ylabel("s_i / phi (phi = %g; the boundary layer is |s/phi| < 1)" % phi)
        else:
            ax.set_ylabel("s_i (no boundary layer phi in this controller)")
        ax.set_xlabel("t (s)")
        ax.legend(fontsize=8, ncol=6)
        ax.grid(alpha=0.3)
        save(fig, os.path.join(folder, "sliding.png"), written)

    if "u1_1" in rows[0]:
        fig, ax = plt.subplots(figsize=(9, 4.5))
        for i in range(6):
            ax.plot(t, column(rows, "u1_%d" % (i + 1)), linewidth=0.8, label="leg %d" % (i + 1))
        ax.set_xlabel("t (s)")
        ax.set_ylabel("switching force u1 (N)")
        ax.legend(fontsize=8, ncol=6)
        ax.grid(alpha=0.3)
        save(fig, os.path.join(folder, "switching.png"), written)


def design(folder, written):
    with open(os.path.join(folder, "result.json")) as f:
        result = json.load(f)
    rows = read(os.path.join(folder, "history.csv"))
    f = column(rows, "fitness")
    best, so_far = [], -math.inf
    for v in f:
        so_far = max(so_far, v)
        best.append(so_far)
    e = list(range(1, len(f) + 1))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(e, f, ".", color="tab:gray", markersize=3, label="each evaluation")
    ax.plot(e, best, "-", color="tab:blue", linewidth=1.6, label="best so far")
    ref = (result.get("reference") or {}).get("fitness")
    if ref is not None:
        ax.axhline(ref, color="tab:red", linestyle="--", linewidth=1.2,
                   label="the scenario's own gains (reference), f = %.4g" % ref)
    ax.set_xlabel("fitness evaluations")
    ax.set_ylabel("fitness")
    ax.set_title("%s on %s, seed %s: best %.4g" % (result.get("designer"), result.get("scenario"),
                                                  result.get("seed"), result.get("fitness", 0)),
                 fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, os.path.join(folder, "convergence.png"), written)
    if "multi_objective" in result and os.path.exists(os.path.join(folder, "front.csv")):
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import plot_front

        plot_front.main(folder)
        written.append(os.path.join(folder, "front.png"))


def landscape(folder, written):
    rows = read(os.path.join(folder, "slices.csv"))
    variables = list(dict.fromkeys(r["variable"] for r in rows))
    skip = {"variable", "value", "reason"}
    terms = [k for k in rows[0] if k not in skip]
    # the fitness and the terms it multiplies (the map's columns), not every logged term
    if os.path.exists(os.path.join(folder, "map.csv")):
        mapped = [k for k in read(os.path.join(folder, "map.csv"))[0]
                  if k not in skip and not k.endswith("_scale")]
        terms = [k for k in terms if k in mapped] or terms
    n = len(variables)
    cols = min(n, 4)
    grid = (math.ceil(n / cols), cols)
    for term in terms:
        fig, axes = plt.subplots(*grid, figsize=(3.2 * cols, 2.6 * grid[0]), squeeze=False)
        for ax, v in zip(axes.flat, variables):
            pts = [(float(r["value"]), float(r[term])) for r in rows if r["variable"] == v]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", markersize=3)
            ax.set_title(v, fontsize=9)
            ax.grid(alpha=0.3)
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.suptitle("%s along each variable through the design" % term, fontsize=10)
        save(fig, os.path.join(folder, "slices_%s.png" % term), written)
    if os.path.exists(os.path.join(folder, "map.csv")):
        m = read(os.path.join(folder, "map.csv"))
        keys = [k for k in m[0] if k.endswith("_scale")]
        if len(keys) == 2:
            xs = sorted({float(r[keys[1]]) for r in m})
            ys = sorted({float(r[keys[0]]) for r in m})
            z = [[math.nan] * len(xs) for _ in ys]
            for r in m:
                z[ys.index(float(r[keys[0]]))][xs.index(float(r[keys[1]]))] = float(r["fitness"])
            fig, ax = plt.subplots(figsize=(6, 5))
            im = ax.pcolormesh(xs, ys, z, shading="nearest")
            fig.colorbar(im, ax=ax, label="fitness")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(keys[1])
            ax.set_ylabel(keys[0])
            ax.set_title("fitness over the scale map", fontsize=10)
            save(fig, os.path.join(folder, "map.png"), written)


def suite(folder, written):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import plot_suite

    written.extend(plot_suite.main(folder))


def main(folder):
    has = lambda name: os.path.exists(os.path.join(folder, name))  # noqa: E731
    written = []
    if has("summary.md") and has("runs"):
        suite(folder, written)
    elif has("timeseries.csv"):
        simulation(folder, written)
    elif has("slices.csv"):
        landscape(folder, written)
    elif has("history.csv") and has("result.json"):
        design(folder, written)
    else:
        print("plot: %s holds no ismc output this can draw (a simulation's timeseries.csv, a "
              "design's history.csv and result.json, a landscape's slices.csv, or a suite's "
              "summary.md and runs/)" % folder, file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
