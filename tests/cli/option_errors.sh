#!/bin/bash
# option_errors.sh QUADSIM WORK_DIR DATA_DIR
# A command-line option that makes a scenario invalid is bad input like any other: exit 2,
# one line on stderr naming the option (or the file's line it breaks, and the option),
# and nothing written.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 data=$3
rm -rf "$work" && mkdir -p "$work"
hover=$(dirname "$0")/../../assets/scenarios/hover.yaml
expect_error() {  # MESSAGE ARGS...
  local message=$1
  shift
  local err
  err=$("$quadsim" "$@" --out "$work/out" 2>&1 >/dev/null)
  local rc=$?
  [ "$rc" = 2 ] || fail "'$*' exited $rc, expected 2"
  [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "expected one line on stderr, got: $err"
  [ "$err" = "$message" ] || fail "stderr '$err', expected '$message'"
  [ ! -e "$work/out" ] || fail "bad input must not write outputs"
}
expect_error "command line --set airframe.mass_kg=-1: 'airframe.mass_kg' must be > 0 (got -1)" \
  run "$hover" --set airframe.mass_kg=-1
expect_error "command line --set airframe.mas_kg=1: unknown key path 'airframe.mas_kg'; did you mean 'airframe.mass_kg'?" \
  run "$hover" --set airframe.mas_kg=1
expect_error "$data/far_limit_analytical.yaml:7:19: 'world.ground.half_size_m' must be >= limits.max_position_m + the vehicle's radius = 200000 m (got 100000 m): the vehicle could leave the ground (with command line --backend bullet)" \
  run "$data/far_limit_analytical.yaml" --backend bullet
expect_error "command line --set duration_s=-3: 'duration_s' must be > 0 (got -3)" \
  compare "$hover" --set duration_s=-3
swarm=$(dirname "$0")/../../assets/scenarios/swarm/head_on.yaml
expect_error "--follow: $swarm has no vehicle named 'green' (it has red, blue)" \
  run "$swarm" --video --follow green
expect_error "command line --set vehicles[1].initial.p_W_m=[-2.8, 0, 2]: 'vehicles[1].initial.p_W_m' starts inside vehicle \"red\" (their collision shapes overlap)" \
  run "$swarm" --set "vehicles[1].initial.p_W_m=[-2.8, 0, 2]"
"$quadsim" run "$data/far_limit_analytical.yaml" --quiet --out "$work/ok" || fail "the file alone is valid"
"$quadsim" run "$hover" --quiet --no-plots --set airframe.mass_kg=0.5 --set 'initial.p_W_m=[0, 0, 2]' \
  --out "$work/set" || fail "--set with valid values should run"
echo "ok: option errors are reported like the file's own"
