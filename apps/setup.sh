#!/usr/bin/env bash
# quadsim set-up on Debian 12: installs what is missing, builds Release, then
#   run          - runs the main job, the paper's study (quadsim paper --video), into quadsim-out/
#   test         - builds and runs the whole test suite through CTest (with GNU Octave for
#                  the round trip of docs/compare.md)
#   fuzz [SECS]  - builds the libFuzzer targets with clang (build-fuzz/) and runs each for SECS
#                  seconds (default 60): the scenario loader on tests/data/bad and
#                  assets/scenarios, the dispatcher's decoders on tests/data/fuzz_dispatch
# Usage: bash apps/setup.sh run|test|fuzz [SECS]      (as root, or with sudo available)
set -euo pipefail
mode=${1:-run}
case "$mode" in run|test|fuzz) ;; *) echo "usage: bash apps/setup.sh run|test|fuzz [SECS]" >&2; exit 2 ;; esac
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libassimp-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libpng-dev libfreetype-dev fonts-dejavu-core
  gnuplot-nox ffmpeg
  libopenmpi-dev openmpi-bin
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
)
[ "$mode" = fuzz ] && packages+=(clang libfuzzer-14-dev libclang-rt-14-dev)
[ "$mode" = test ] && packages+=(octave python3-torch)  # examples/octave's round trip (docs/compare.md), train_hover.py (docs/python.md)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "$mode" = fuzz ]; then
  build=${QUADSIM_BUILD_DIR:-build-fuzz}
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DQUADSIM_FUZZ=ON -DQUADSIM_APPS=OFF -DQUADSIM_TESTS=OFF -DQUADSIM_BENCH=OFF ${QUADSIM_CMAKE_ARGS:-}
  cmake --build "$build" -j "$(nproc)" --target fuzz_scenario fuzz_dispatch fuzz_sitl
  # A crash, a leak, an uncaught exception or a sanitizer report fails, leaving the input
  # in $build/crash-* (a scenario: add it to tests/data/bad/ with its message).
  secs=${2:-60}
  fuzz() {  # TARGET SEEDS...: SECS seconds of TARGET from its corpus and the seeds
    local target=$1; shift
    mkdir -p "$build/corpus/$target"
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} "$build/tests/fuzz/$target" "$build/corpus/$target" "$@" \
      -max_total_time="$secs" -max_len=4096 -artifact_prefix="$build/$target-" -print_final_stats=1
  }
  fuzz fuzz_scenario tests/data/bad assets/scenarios
  fuzz fuzz_dispatch tests/data/fuzz_dispatch
  fuzz fuzz_sitl tests/data/fuzz_sitl
  exit 0
fi

build=${QUADSIM_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release ${QUADSIM_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"

if [ "$mode" = test ]; then
  # QUADSIM_CTEST_ARGS: more ctest options (CI: -LE octave under the sanitizers).
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)" ${QUADSIM_CTEST_ARGS:-}
else
  "$build/apps/quadsim" paper --out quadsim-out --video
fi
