#!/usr/bin/env python3
"""Numbers from one source: every figure quoted in a README must come from the results.

Each measured number (one with a decimal point or an exponent) in the README's headline and in
every results/**/README.md must match, to the digits it is written with, a number in the
committed sources it summarises: results/paper/REPORT.md and its CSVs, each suite's summary.md
and its horizon and landscape tables (a suite's own README: its runs' result.json too), each
front study's fronts.md (results/fronts/<study>/),
results/scaling/*.md; the headline MSE table row by row against results/paper/mse.csv. "Match" means the source number rounds to the
quoted one (|source - quoted| <= half a unit of the quoted number's last digit); a quoted 0.4255
is matched by 0.425532. Whole numbers (counts, seeds, equation numbers) are not checked: they
are too often context rather than measurement.

  check_numbers.py ROOT         check, list every unmatched number, exit 1 if any
  check_numbers.py --self-test  a changed figure is caught, a rounded one is not
  check_numbers.py --sensitivity ROOT  how many of the quoted figures a one-digit change exposes
  check_numbers.py --changed-figures-caught ROOT  a README with one figure changed fails
"""
import glob
import os
import re
import sys

# a number with a fractional part or an exponent, optionally signed; not part of a word, a
# version (0.2.1) or a commit hash
NUMBER = re.compile(r"(?<![\w.])[-−]?(?:\d+\.\d+(?:e[-+−]?\d+)?|\d+e[-+−]?\d+)(?![\w.]*\d)")

# the README's part that quotes results (the rest is prose on how to build and run)
HEADLINE = ("## Headline", "## Speed")


def numbers(text):
    """(value, quoted text) of every measured number in text."""
    out = []
    for m in NUMBER.finditer(text):
        s = m.group(0).replace("−", "-")
        out.append((float(s), s))
    return out


def half_unit(quoted):
    """Half a unit in the last written digit of a quoted number (1.44e-12 -> 0.005e-12)."""
    mant, _, exp = quoted.lower().lstrip("-").partition("e")
    decimals = len(mant.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals) * 10.0 ** (int(exp) if exp else 0)


def matched(value, quoted, pool):
    tol = half_unit(quoted) * (1 + 1e-9)
    return any(abs(abs(v) - abs(value)) <= tol for v in pool)


# dense tables (time series, per-evaluation curves) would match almost any quoted figure by
# chance, so they are no source
DENSE = ("timeseries_", "convergence.csv", "ecdf.csv", "slices.csv", "study.csv", "history.csv")


def source_pool(root, folders=None, runs=False):
    """Numbers of the sources under results/<folder> for each folder (default: all); with `runs`,
    each suite's run results too (a suite's own README quotes single runs)."""
    folders = folders or ["paper", "scaling"] + [
        os.path.relpath(d, os.path.join(root, "results"))
        for d in glob.glob(os.path.join(root, "results/suites/*/"))
        + glob.glob(os.path.join(root, "results/fronts/*/"))]
    files = []
    if "paper" in folders:
        files += [os.path.join(root, "results/paper/REPORT.md")]
        files += glob.glob(os.path.join(root, "results/paper/*.csv"))
        files += glob.glob(os.path.join(root, "results/paper/design*/result.json"))
    for suite in [os.path.join(root, "results", f) + "/" for f in folders if f.startswith("suites/")]:
        # summary.md holds every figure of its CSVs, formatted as quoted
        files += [os.path.join(suite, "summary.md")]
        files += glob.glob(os.path.join(suite, "*/*.md"))
        files += glob.glob(os.path.join(suite, "landscape/*/*.md"))
        if runs:
            files += glob.glob(os.path.join(suite, "runs/*/*/*/result.json"))
    if "scaling" in folders:
        files += glob.glob(os.path.join(root, "results/scaling/*.md"))
    # the re-baselining table and each suite's re-evaluation (results/REBASELINE.md)
    files += glob.glob(os.path.join(root, "results/REBASELINE*.md"))
    for suite in [os.path.join(root, "results", f) + "/" for f in folders if f.startswith("suites/")]:
        files += glob.glob(os.path.join(suite, "reevaluation.csv"))
    for f in folders:
        if f.startswith("fronts/"):  # a front study's table (results/fronts/<study>/fronts.md)
            files += [os.path.join(root, "results", f, "fronts.md")]
    files = [f for f in files if not any(d in os.path.basename(f) for d in DENSE)]
    pool = []
    for f in files:
        if os.path.isfile(f):
            with open(f, encoding="utf-8") as h:
                pool += [v for v, _ in numbers(h.read())]
    return sorted(set(pool))


# the results each README summarises (a results/ README: its own folder)
HEADLINE_SOURCES = ["paper", "scaling", "suites/default", "suites/interior", "suites/interior-13",
                    "suites/controllers", "suites/actuators", "fronts/controllers",
                    "suites/python", "suites/fronts", "fronts/all-controllers",
                    "suites/task-designs"]


def own_suite(folders):
    return bool(folders) and folders[0].startswith("suites/")


def quoted_texts(root):
    """(file, text, source folders) of every part that quotes results."""
    out = []
    with open(os.path.join(root, "README.md"), encoding="utf-8") as h:
        readme = h.read()
    start, end = readme.find(HEADLINE[0]), readme.find(HEADLINE[1])
    if start < 0 or end < start:
        raise SystemExit(f"README.md: no section between '{HEADLINE[0]}' and '{HEADLINE[1]}'")
    out.append(("README.md (headline)", readme[start:end], HEADLINE_SOURCES))
    for f in sorted(glob.glob(os.path.join(root, "results/**/README.md"), recursive=True)):
        rel = os.path.relpath(os.path.dirname(f), os.path.join(root, "results"))
        with open(f, encoding="utf-8") as h:
            text = h.read()
        # results/suites/README.md describes every suite; a suite's README may quote the other
        # suites it names (`interior/`)
        folders = None if rel == "suites" else [rel]
        if folders and rel.startswith("suites/"):
            for name in re.findall(r"`([\w.-]+)/`", text):
                if name != rel[7:] and os.path.isdir(os.path.join(root, "results/suites", name)):
                    folders.append("suites/" + name)
        out.append((os.path.relpath(f, root), text, folders))
    return out


def unmatched(texts, pool):
    bad = []
    for name, text in texts:
        for line_no, line in enumerate(text.splitlines(), 1):
            if line.startswith("    ") or "`" in line and re.search(r"`[^`]*\d\.\d[^`]*`", line):
                # commands and code spans (file names, --set values) are not results
                line = re.sub(r"`[^`]*`", "", line) if not line.startswith("    ") else ""
            for value, quoted in numbers(line):
                if not matched(value, quoted, pool):
                    bad.append(f"{name}: line {line_no}: {quoted}")
    return bad


# The headline MSE table, row by row against results/paper/mse.csv (a figure found elsewhere, e.g.
# the MuJoCo table, is no match here).
MSE_ROWS = {"PID (joint space)": "pid", "simple SMC": "smc",
            "task-space ISMC, paper gains": "task-ismc (paper gains)",
            "task-space ISMC, this GA's gains": "task-ismc (GA gains)",
            "hybrid ISMC, paper gains": "hybrid-ismc (paper gains)"}


def mse_table_mismatches(root):
    import csv
    with open(os.path.join(root, "results/paper/mse.csv"), encoding="utf-8") as h:
        mse = {r["controller"]: r for r in csv.DictReader(h)}
    with open(os.path.join(root, "README.md"), encoding="utf-8") as h:
        readme = h.read()
    bad, rows = [], 0
    for line in readme.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not cells or cells[0] not in MSE_ROWS:
            continue
        rows += 1
        ref = mse[MSE_ROWS[cells[0]]]
        for axis, quoted in zip(["x", "y", "z", "alpha", "beta", "gamma"], cells[1:7]):
            if not matched(float(quoted), quoted, [float(ref[axis])]):
                bad.append(f"README.md MSE table: {cells[0]}, {axis}: {quoted} "
                           f"where mse.csv has {ref[axis]}")
    if rows != len(MSE_ROWS):
        bad.append(f"README.md MSE table: {rows} of the {len(MSE_ROWS)} rows found")
    return bad


def changed(quoted):
    """The quoted figure with its last digit moved by 3 (0.4255 -> 0.4258, 1.44e-12 -> 1.47e-12)."""
    mant, e, exp = quoted.lower().partition("e")
    last = int(mant[-1])
    return mant[:-1] + str((last + 3) % 10) + e + exp


def sensitivity(texts, pool):
    """How many quoted figures, changed in their last digit, the check would catch."""
    caught = total = 0
    for _, text in texts:
        for line in text.splitlines():
            if line.startswith("    "):
                continue
            for _, quoted in numbers(re.sub(r"`[^`]*`", "", line)):
                total += 1
                c = changed(quoted)
                caught += not matched(float(c.replace("−", "-")), c, pool)
    return caught, total


def self_test():
    pool = [0.425532, 1.44e-12, 97.85]
    assert matched(0.4255, "0.4255", pool)
    assert matched(1.44e-12, "1.44e-12", pool)
    assert matched(97.9, "97.9", pool)
    assert not matched(0.4265, "0.4265", pool), "a changed figure must be caught"
    assert not matched(1.45e-12, "1.45e-12", pool)
    assert not matched(0.42553, "0.42553", pool[1:])
    assert numbers("ismc 0.2.1, commit 85b7625, MSE 4.62e-12 and -0.5") == [(4.62e-12, "4.62e-12"),
                                                                           (-0.5, "-0.5")]
    text = [("R", "median 0.4255 (p 1.44e-12)\n    ./ismc --set x=0.731\n")]
    assert unmatched(text, pool) == []
    assert unmatched([("R", "median 0.4256\n")], pool) == ["R: line 1: 0.4256"]
    print("self-test passed")


def changed_figures_caught(root):
    """Acceptance: the check fails when one README figure is changed. A copy of the tree's README
    with one headline figure changed (each in turn) beside the real results must fail."""
    import shutil
    import tempfile
    with open(os.path.join(root, "README.md"), encoding="utf-8") as h:
        readme = h.read()
    assert check(root) == [], "the tree itself must pass first"
    cases = [("| 4.62e-12 |", "| 4.65e-12 |"),       # the headline MSE table
             ("(min K 6563 against max norm(d) 259)", "(min K 6563 against max norm(d) 25.9)"),
             ("R² = 0.9991", "R² = 0.9981")]         # a factor fit
    for old, new in cases:
        assert readme.count(old) == 1, f"README.md: '{old}' should occur once"
        with tempfile.TemporaryDirectory() as tmp:
            os.symlink(os.path.join(os.path.abspath(root), "results"), os.path.join(tmp, "results"))
            with open(os.path.join(tmp, "README.md"), "w", encoding="utf-8") as h:
                h.write(readme.replace(old, new))
            bad = check(tmp)
            assert bad, f"changing '{old}' to '{new}' was not caught"
            print(f"caught: '{old}' -> '{new}': {bad[0]}")
    print("changed figures caught")


def check(root):
    bad = []
    for name, text, folders in quoted_texts(root):
        bad += unmatched([(name, text)], source_pool(root, folders, runs=own_suite(folders)))
    bad += mse_table_mismatches(root)
    return bad


def main(argv):
    if argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(argv) == 3 and argv[1] == "--sensitivity":
        caught = total = 0
        for name, text, folders in quoted_texts(argv[2]):
            c, t = sensitivity([(name, text)],
                               source_pool(argv[2], folders, runs=own_suite(folders)))
            caught, total = caught + c, total + t
        print(f"a change of the last digit is caught for {caught} of {total} quoted figures")
        return 0
    if len(argv) == 3 and argv[1] == "--changed-figures-caught":
        changed_figures_caught(argv[2])
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = argv[1]
    bad = check(root)
    for b in bad:
        print("not found in the results:", b)
    print(f"{len(bad)} quoted numbers not found in the committed results")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
