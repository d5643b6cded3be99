#!/usr/bin/env python3
"""Typed configuration check (docs/architecture.md#one-typed-configuration): no struct or class
in core/ keeps a YAML node as a member. A scenario is parsed into types when it is loaded; YAML
appears in core/ only as a function's argument, return value or local, and inside the YAML
reader and writer themselves (core/util/schema.hpp).

Usage: check_typed_config.py ROOT, or check_typed_config.py --self-test (a synthetic tree with a
YAML member in a struct, one in a class template and one in a container, beside YAML locals and
parameters that are fine, must report exactly the three members).
"""
import os
import re
import sys
import tempfile

# a member declaration whose type mentions YAML::Node: `YAML::Node x;`, `YAML::Node x{...};`,
# `std::vector<YAML::Node> xs = ...;` (no parenthesis before the name: not a function)
MEMBER = re.compile(r'^\s*(?:mutable\s+|const\s+)?[\w:<>,\s]*YAML::Node[\w:<>,\s&*]*?\s+(\w+)\s*(?:\{|=|;)')
CLASS_HEAD = re.compile(r'^\s*(?:template\s*<[^>]*>\s*)?(?:struct|class)\s+\w+[^;(]*$')


def strip(line):
    line = re.sub(r'"(?:\\.|[^"\\])*"', '""', line)  # string literals
    return line.split("//", 1)[0]


def scan_file(path, rel):
    """Member declarations of YAML type in `path`, as 'rel:line: name'."""
    found = []
    stack = []  # 'class' for a struct/class body, 'other' for anything else
    pending_class = False
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, raw in enumerate(f, 1):
            line = strip(raw)
            in_class = bool(stack) and stack[-1] == "class"
            if in_class and "(" not in line.split("YAML::Node", 1)[0]:
                m = MEMBER.match(line)
                if m:
                    found.append(f"{rel}:{n}: member '{m.group(1)}' holds YAML")
            if CLASS_HEAD.match(line):
                pending_class = True
            for ch in line:
                if ch == "{":
                    stack.append("class" if pending_class else "other")
                    pending_class = False
                elif ch == "}":
                    if stack:
                        stack.pop()
                elif ch == ";":
                    pending_class = False
    return found


# The YAML reader and writer themselves: the adapters every section is parsed and written with.
ALLOWED = {"core/util/schema.hpp"}


def scan(root):
    found = []
    core = os.path.join(root, "core")
    for dirpath, _, names in os.walk(core):
        for name in sorted(names):
            if name.endswith((".hpp", ".h", ".cpp")):
                full = os.path.join(dirpath, name)
                rel = os.path.relpath(full, root).replace(os.sep, "/")
                if rel not in ALLOWED:
                    found += scan_file(full, rel)
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "core", "sim"))
        with open(os.path.join(root, "core", "sim", "bad.hpp"), "w") as f:
            f.write("""#pragma once
namespace ismc {
struct Scenario {
  int n = 0;
  YAML::Node fitness{YAML::NodeType::Map};  // the member to find
  YAML::Node parse(const YAML::Node& in) const;  // a method: fine
  void f() {
    YAML::Node local = YAML::Load("{}");  // a local: fine
  }
};
template <class T>
class Holder final : public Base {
 public:
  Holder() = default;
 private:
  const YAML::Node raw_;
};
struct Many {
  std::vector<YAML::Node> sections;
};
inline YAML::Node helper(const YAML::Node& n) {
  YAML::Node out = n;  // a free function's local: fine
  return out;
}
}  // namespace ismc
""")
        found = scan(root)
        names = sorted(x.rsplit("'", 2)[1] for x in found)
        if names != ["fitness", "raw_", "sections"]:
            print("self-test failed: expected the members fitness, raw_ and sections, found:",
                  found)
            return 1
    print("self-test passed: the three YAML members were reported, the locals and methods not")
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = scan(argv[1])
    for x in found:
        print(x)
    if found:
        print(f"{len(found)} YAML member(s) in core/: parse the section into its types at load")
        return 1
    print("no struct or class in core/ holds YAML")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
