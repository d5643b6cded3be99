#!/usr/bin/env bash
# ismc set-up: installs the Debian packages that are missing, builds, and runs a job.
#   ./setup.sh run    build (Release) and run the main job
#   ./setup.sh test   build (Release) and run every test
#   ./setup.sh asan   build with AddressSanitizer + UndefinedBehaviorSanitizer and run the unit
#                     tests (ctest label `unit`)
#   ./setup.sh build  build only
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
job="${1:-run}"

packages=(cmake make g++ pkg-config libeigen3-dev libceres-dev libnlopt-cxx-dev coinor-libipopt-dev
          libyaml-cpp-dev nlohmann-json3-dev zlib1g-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
          libpagmo-dev libxsimd-dev libopenmpi-dev openmpi-bin libmujoco-dev python3 python3-matplotlib python3-yaml
          python3-numpy python3-scipy python3-optuna python3-cmaes python3-dev pybind11-dev clang clang-format
          clang-tidy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Open MPI's mpirun refuses to start as root unless told (CI runs as root); the MPI tests set this
# too, so a test binary run by hand works as well
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

build() {
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1"
}

case "$job" in
  build)
    build release ;;
  run)
    build release
    build/release/experiments/ismc reproduce --out results/paper ;;
  test)
    build release
    ctest --preset release ;;
  asan)
    # not part of `test`/CI: the sanitizer build alone takes longer than CI's 20-minute budget
    # on 2 cores
    build asan
    ctest --preset asan -L unit ;;
  *)
    echo "usage: ./setup.sh [run|test|asan|build]" >&2
    exit 2 ;;
esac
