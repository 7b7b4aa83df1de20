#!/bin/bash
# examples.sh BUILD_DIR EXAMPLES_DIR WORK_DIR CXX_FLAGS
# Installs the build into WORK_DIR/prefix, builds each consumer example in EXAMPLES_DIR as a
# standalone CMake project against it (find_package(quadsim)), and runs them: the hover
# example must hold its set point, run_scenario must pass the installed hover scenario
# and report a bad file as bad input.
set -u
source "$(dirname "$0")/common.sh"
build=$1 examples=$2 work=$3 flags=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || fail "cmake --install failed"
[ -f "$work/prefix/include/quadsim/quadsim.hpp" ] || fail "no umbrella header installed"
[ -f "$work/prefix/share/quadsim/assets/meshes/quadcopter.glb" ] || fail "no assets installed"
[ ! -e "$work/prefix/include/quadsim/engine/detail" ] || fail "engine-internal headers were installed"
for example in hover run_scenario; do
  cmake -S "$examples/$example" -B "$work/$example" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS="$flags" > "$work/$example.configure.log" 2>&1 || { cat "$work/$example.configure.log"; fail "configuring $example"; }
  cmake --build "$work/$example" -j 2 > "$work/$example.build.log" 2>&1 || { cat "$work/$example.build.log"; fail "building $example"; }
done
# Run from elsewhere: the assets are found through the installed package, not the source tree.
cd "$work" || fail "no $work"
"$work/hover/hover" || fail "the hover example did not hold its set point"
"$work/run_scenario/run_scenario" > run.txt || { cat run.txt; fail "run_scenario on the installed hover scenario"; }
grep -q "hover: ok" run.txt || fail "run_scenario did not report ok: $(cat run.txt)"
printf 'duration_s: -1\n' > bad.yaml
err=$("$work/run_scenario/run_scenario" bad.yaml 2>&1 >/dev/null)
[ $? = 2 ] || fail "a bad scenario should exit 2"
[ "$err" = "bad.yaml:1:13: 'duration_s' must be > 0 (got -1)" ] || fail "unexpected message: $err"
echo "ok: both examples build against the installed package and run"
cat run.txt
