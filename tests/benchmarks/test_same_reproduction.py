#!/usr/bin/env python3
"""benchmarks/same_reproduction.py on copies of the committed reproduction: timings changed in one
copy (REPORT.md's wall time and date, claim 10's control-step times, history.csv's wall_time
column, result.json's wall_time_s and its evaluator's instruction set) leave the two the same; a result changed (one digit of an MSE, one
fitness of the GA's history, a byte of a figure) makes them differ, naming the file."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = sys.argv[1] if len(sys.argv) > 1 else "."
SCRIPT = os.path.join(ROOT, "benchmarks/same_reproduction.py")
PAPER = os.path.join(ROOT, "results/paper")
FILES = ["REPORT.md", "claims.csv", "mse.csv", "design/history.csv", "design/result.json",
         "fig04_x.png"]


def copy(dst):
    for f in FILES:
        os.makedirs(os.path.dirname(os.path.join(dst, f)), exist_ok=True)
        shutil.copy(os.path.join(PAPER, f), os.path.join(dst, f))


def compare(a, b):
    r = subprocess.run([sys.executable, SCRIPT, a, b], capture_output=True, text=True)
    return r.returncode, r.stdout


def edit(path, change):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    new = change(text)
    assert new != text, path
    with open(path, "w", encoding="utf-8") as f:
        f.write(new)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
        copy(a)
        copy(b)
        code, out = compare(a, b)
        if code != 0:
            failures.append("identical copies differ: " + out)
        # timings only
        edit(os.path.join(b, "REPORT.md"),
             lambda t: re.sub(r"[0-9.]+ s wall\.", "123.25 s wall.", t, count=1))
        edit(os.path.join(b, "REPORT.md"),
             lambda t: re.sub(r"(ismc \d+\.\d+\.\d+, )\d{4}-\d{2}-\d{2}\)", r"\g<1>2031-01-02)", t,
                              count=1))
        edit(os.path.join(b, "REPORT.md"),
             lambda t: re.sub(r"(control step, median over 11 repetitions of 5000 steps: )[0-9.]+",
                              r"\g<1>7.77", t, count=1))
        edit(os.path.join(b, "design/history.csv"),
             lambda t: "\n".join(line.rsplit(",", 1)[0] + ",9.5" if i else line
                                 for i, line in enumerate(t.split("\n")) if line) + "\n")
        with open(os.path.join(b, "design/result.json")) as f:
            j = json.load(f)
        j["wall_time_s"] = 1.0
        other = {"avx2": "(avx512, 8 lanes)", "avx512": "(sse2, 2 lanes)", "sse2": "(avx2, 4 lanes)"}
        set_name = re.match(r"lock-step \((\w+),", j["evaluator"]).group(1)
        j["evaluator"] = "lock-step " + other[set_name]
        with open(os.path.join(b, "design/result.json"), "w") as f:
            json.dump(j, f, indent=2)
        code, out = compare(a, b)
        if code != 0:
            failures.append("timings alone made them differ: " + out)
        # results, and an evaluator that is not the lock-step one
        with open(os.path.join(b, "design/result.json")) as f:
            j = json.load(f)
        keep = j["evaluator"]
        j["evaluator"] = "scalar"
        with open(os.path.join(b, "design/result.json"), "w") as f:
            json.dump(j, f, indent=2)
        code, out = compare(a, b)
        if code != 1 or not out.startswith("design/result.json:"):
            failures.append(f"another evaluator was not reported: {code} {out}")
        j["evaluator"] = keep
        with open(os.path.join(b, "design/result.json"), "w") as f:
            json.dump(j, f, indent=2)
        for f, change in [
            ("mse.csv", lambda t: t.replace("e-", "1e-", 1)),
            ("design/history.csv", lambda t: t.replace(",0.0", ",0.1", 1)),
        ]:
            shutil.copy(os.path.join(a, f), os.path.join(b, f + ".keep"))
            edit(os.path.join(b, f), change)
            code, out = compare(a, b)
            if code != 1 or not out.startswith(f + ":"):
                failures.append(f"a changed {f} was not reported: {code} {out}")
            os.replace(os.path.join(b, f + ".keep"), os.path.join(b, f))
        with open(os.path.join(b, "fig04_x.png"), "r+b") as f:
            f.seek(200)
            byte = f.read(1)
            f.seek(200)
            f.write(bytes([byte[0] ^ 1]))
        code, out = compare(a, b)
        if code != 1 or "fig04_x.png: binary files differ" not in out:
            failures.append(f"a changed figure was not reported: {code} {out}")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
