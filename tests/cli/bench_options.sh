#!/bin/bash
# bench_options.sh BENCH_DIR
# The benchmark programs reject options they do not know (exit != 0, a message naming the
# option, and no file written under the option's name).
set -u
source "$(dirname "$0")/common.sh"
bench=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || fail "no $work"
for program in bench_engine bench_env bench_models bench_render bench_sensors bench_sitl bench_swarm bench_sweep; do
  err=$("$bench/$program" --no-such-option 2>&1 >/dev/null)
  rc=$?
  [ "$rc" != 0 ] || fail "$program accepted --no-such-option"
  case $err in *no-such-option*) ;; *) fail "$program: the message names no option: $err" ;; esac
  [ -z "$(ls -A)" ] || fail "$program wrote $(ls -A)"
done
# bench_render is not a Google Benchmark program: their flags are unknown options to it.
err=$("$bench/bench_render" --benchmark_format=json 2>&1 >/dev/null)
[ $? != 0 ] || fail "bench_render accepted --benchmark_format=json"
case $err in *benchmark_format*) ;; *) fail "bench_render: the message names no option: $err" ;; esac
[ -z "$(ls -A)" ] || fail "bench_render wrote $(ls -A)"
echo "ok: unknown options are refused"
