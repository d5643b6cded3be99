#!/usr/bin/env python3
"""Layering check (docs/architecture.md): no file includes from a layer above its own.

Layers, lowest first: core/util < core/model < core/control < core/sim < core/design < core/io
< designers < benchmarks < experiments < tests. A designer family may include its own folder and
designers/common only. Usage: check_layers.py ROOT, or check_layers.py --self-test (builds a tree
with one upward include and one sideways include between designer families and expects both to
be reported).
"""
import os
import re
import sys
import tempfile

LAYERS = ["core/util", "core/model", "core/control", "core/sim", "core/design", "core/io", "core/parallel",
          "designers", "benchmarks", "experiments", "tests"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc", ".in")


def layer_of(path):
    """Index of the layer that holds `path` (a repository-relative path), or None."""
    for i in reversed(range(len(LAYERS))):
        if path == LAYERS[i] or path.startswith(LAYERS[i] + "/"):
            return i
    return None


def family_of(path):
    parts = path.split("/")
    return parts[1] if parts[0] == "designers" and len(parts) > 2 else None


def violations(root):
    found = []
    for top in ("core", "designers", "benchmarks", "experiments", "tests"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith(SOURCE_EXT):
                    continue
                full = os.path.join(dirpath, name)
                rel = os.path.relpath(full, root).replace(os.sep, "/")
                own = layer_of(rel)
                with open(full, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        other = layer_of(target)
                        if other is None or own is None:
                            continue
                        if other > own:
                            found.append(f"{rel}:{lineno}: includes '{target}' from layer "
                                         f"{LAYERS[other]}, above its own layer {LAYERS[own]}")
                        fam, tfam = family_of(rel), family_of(target)
                        if fam and tfam and fam != tfam and tfam != "common":
                            found.append(f"{rel}:{lineno}: designer family '{fam}' includes "
                                         f"'{target}' of family '{tfam}'")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(rel, text):
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        write("core/model/ok.hpp", '#include "core/util/types.hpp"\n')
        write("core/model/bad.hpp", '#include "core/util/types.hpp"\n#include "core/sim/simulation.hpp"\n')
        write("designers/ga/ga.cpp", '#include "designers/common/objective_values.hpp"\n')
        write("designers/nlopt/x.cpp", '#include "designers/ga/ga_operators.hpp"\n')
        found = violations(root)
        expected = ["core/model/bad.hpp:2:", "designers/nlopt/x.cpp:1:"]
        ok = len(found) == 2 and all(any(f.startswith(e) for f in found) for e in expected)
        print("\n".join(found))
        print("self-test " + ("passed" if ok else "FAILED: expected exactly " + str(expected)))
        return 0 if ok else 1


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        return self_test()
    if len(sys.argv) != 2:
        print("usage: check_layers.py ROOT | --self-test", file=sys.stderr)
        return 2
    found = violations(sys.argv[1])
    for f in found:
        print(f)
    print(f"{len(found)} upward or sideways includes")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
