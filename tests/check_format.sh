#!/usr/bin/env bash
# Every C++ file of the repository is formatted as .clang-format says (clang-format --dry-run).
# Usage: check_format.sh SOURCE_DIR [CLANG_FORMAT]
set -euo pipefail
cd "$1"
tool="${2:-clang-format}"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find core designers benchmarks experiments tests examples -name '*.[ch]pp')
"$tool" --dry-run --Werror --style=file "${files[@]}"
echo "${#files[@]} files formatted as .clang-format says"
