#!/usr/bin/env bash
# quadsim set-up on Debian 12: installs what is missing, builds Release, then
#   run   - runs the main job, the paper's study (quadsim paper --video), into quadsim-out/
#   test  - builds and runs the whole test suite through CTest
# Usage: bash apps/setup.sh run|test        (as root, or with sudo available)
set -euo pipefail
mode=${1:-run}
case "$mode" in run|test) ;; *) echo "usage: bash apps/setup.sh run|test" >&2; exit 2 ;; esac
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libassimp-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libpng-dev libfreetype-dev fonts-dejavu-core
  gnuplot-nox ffmpeg
)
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

build=${QUADSIM_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release ${QUADSIM_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"

if [ "$mode" = test ]; then
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
else
  "$build/apps/quadsim" paper --out quadsim-out --video
fi
