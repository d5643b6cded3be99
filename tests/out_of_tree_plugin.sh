#!/usr/bin/env bash
# The out-of-tree designer plugin, end to end (docs/plugins.md): install this build to a staging
# prefix, build examples/out_of_tree_designer against it with find_package(ismc), then run a
# design and a two-designer suite with the plugin, at 1 and 2 threads; results must be identical
# (wall-time columns aside). Usage: out_of_tree_plugin.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/stage" > "$work/install.log"
cmake -S "$src/examples/out_of_tree_designer" -B "$work/plugin" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/stage" > "$work/configure.log"
cmake --build "$work/plugin" > "$work/build.log"
plugin="$work/plugin/libismc_es_plugin.so"
ismc="$work/stage/bin/ismc"
scenario="$src/experiments/scenarios/quick.yaml"

# the plugin's designer is listed and runs
"$ismc" designers --plugin "$plugin" | grep -q '^es ' || { echo "FAIL: es not listed"; exit 1; }
for t in 1 2; do
  "$ismc" design --plugin "$plugin" --designer es --scenario "$scenario" --budget 17 --seed 5 \
          --threads "$t" --out "$work/design-$t" --quiet
done
# drop the wall_time column (last) before comparing
strip() { sed 's/,[^,]*$//' "$1"; }
diff <(strip "$work/design-1/history.csv") <(strip "$work/design-2/history.csv") \
  || { echo "FAIL: design history differs between 1 and 2 threads"; exit 1; }
grep -q '"designer": "es"' "$work/design-1/result.json" || { echo "FAIL: result names no es"; exit 1; }

# a two-designer suite with the plugin listed in the suite file (relative to the suite file)
mkdir -p "$work/suite"
cp "$plugin" "$work/suite/"
cat > "$work/suite/plugin-suite.yaml" <<YAML
name: plugin-suite
budget: 12
seeds: [1, 2]
threads: 1
plugins: [libismc_es_plugin.so]
designers: [es, random]
problems:
  - {name: quick, scenario: $scenario}
YAML
for t in 1 2; do
  "$ismc" bench suite --suite "$work/suite/plugin-suite.yaml" --out "$work/suite-$t" --threads "$t" \
          --quiet --no-plots > /dev/null
done
for f in $(cd "$work/suite-1" && find runs -name history.csv | sort); do
  diff <(strip "$work/suite-1/$f") <(strip "$work/suite-2/$f") \
    || { echo "FAIL: suite run $f differs between 1 and 2 threads"; exit 1; }
done
test "$(cd "$work/suite-1" && find runs -name history.csv | wc -l)" -eq 4 \
  || { echo "FAIL: expected 4 suite runs"; exit 1; }
echo "out-of-tree plugin: design and suite identical at 1 and 2 threads"
