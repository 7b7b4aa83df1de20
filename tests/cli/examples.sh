#!/bin/bash
# examples.sh BUILD_DIR EXAMPLES_DIR WORK_DIR CXX_FLAGS
# Installs the build into WORK_DIR/prefix, builds each consumer example in EXAMPLES_DIR as a
# standalone CMake project against it (find_package(quadsim)), and runs them: the hover
# example must hold its set point, run_scenario and custom_controller must load no
# rendering library (OSMesa, FFmpeg, FreeType, libpng), run_scenario must pass the installed hover scenario
# and report a bad file as bad input, and custom_controller must fly every shipped
# collision scenario and its own windy gap with its PID, passing, with JUnit, and report
# its own parameters' errors at their lines.
set -u
source "$(dirname "$0")/common.sh"
build=$1 examples=$2 work=$3 flags=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || fail "cmake --install failed"
[ -f "$work/prefix/include/quadsim/quadsim.hpp" ] || fail "no umbrella header installed"
[ -f "$work/prefix/share/quadsim/assets/meshes/quadcopter.glb" ] || fail "no assets installed"
[ ! -e "$work/prefix/include/quadsim/engine/detail" ] || fail "engine-internal headers were installed"
for example in hover run_scenario custom_controller; do
  cmake -S "$examples/$example" -B "$work/$example" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS="$flags" > "$work/$example.configure.log" 2>&1 || { cat "$work/$example.configure.log"; fail "configuring $example"; }
  cmake --build "$work/$example" -j 2 > "$work/$example.build.log" 2>&1 || { cat "$work/$example.build.log"; fail "building $example"; }
done
# Loading and running scenarios (quadsim::run) and suites (quadsim::batch) bring no renderer.
for program in run_scenario/run_scenario custom_controller/custom_controller; do
  render_libs=$(ldd "$work/$program" | grep -Eo 'lib(OSMesa|GL|avcodec|avformat|avutil|swscale|freetype|png16)\.so[.0-9]*' | sort -u)
  [ -z "$render_libs" ] || fail "$program links rendering libraries: $render_libs"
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
# Your controller under the scenario tests: the shipped collision scenarios, flown by the
# example's PID instead of their PD, and its own windy gap, which the PD fails.
pid="$work/custom_controller/custom_controller"
"$pid" --junit pid.xml -j 2 "$work/prefix/share/quadsim/assets/scenarios/collision" "$examples/custom_controller/wind_gap_pid.yaml" \
  > pid.txt || { cat pid.txt; fail "custom_controller: the PID did not pass every scenario"; }
grep -q "^8 of 8 scenarios passed with the pid$" pid.txt || fail "custom_controller: $(tail -1 pid.txt)"
[ "$(grep -c '<testcase' pid.xml)" = 8 ] || fail "custom_controller: JUnit has not 8 test cases"
grep -q '<failure' pid.xml && fail "custom_controller: JUnit has failures"
grep -q 'wind_gap_pid' pid.xml || fail "custom_controller: JUnit lacks the windy gap"
# The windy gap flown by the PD, through the command line: it sits off the centre line and
# hits a wall.
sed 's/type: pid/type: pd/; /position_ki_1_s3/d' "$examples/custom_controller/wind_gap_pid.yaml" > wind_gap_pd.yaml
"$build/apps/quadsim" run wind_gap_pd.yaml --out pd_out --no-plots --quiet 2> pd.err
[ $? = 1 ] || fail "the PD should fail the windy gap"
grep -q '"detail": "contact with wall_left' pd_out/summary.json || fail "the PD should touch wall_left: $(cat pd.err)"
printf 'controller:\n  type: pid\n  position_kp_1_s2: -1\n' > bad_pid.yaml
err=$("$pid" bad_pid.yaml 2>&1 >/dev/null)
[ $? = 2 ] || fail "custom_controller: a bad parameter should exit 2"
[ "$err" = "bad_pid.yaml:3:21: 'controller.position_kp_1_s2' must be > 0 (got -1)" ] || fail "unexpected message: $err"
printf 'controller: {type: pid, attitude_kp_1_s2: 10}\n' > slow_pid.yaml
err=$("$pid" slow_pid.yaml 2>&1 >/dev/null)
[ "$err" = "slow_pid.yaml:1:43: 'controller.attitude_kp_1_s2' must be at least 4 position_kp_1_s2 (the inner loop is the faster)" ] ||
  fail "unexpected message: $err"
printf 'controller: {type: pid, position_kp: 1}\n' > typo_pid.yaml
err=$("$pid" typo_pid.yaml 2>&1 >/dev/null)
[ "$err" = "typo_pid.yaml:1:25: unknown key 'position_kp' in 'controller'; did you mean 'position_kp_1_s2'?" ] ||
  fail "unexpected message: $err"
echo "ok: the examples build against the installed package and run"
cat run.txt pid.txt
