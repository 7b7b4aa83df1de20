#!/bin/bash
# determinism.sh QUADSIM WORK_DIR SCENARIO
# The same scenario and seed give the same telemetry bytes; another seed (the scenario
# has sensor noise) gives different ones.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3
rm -rf "$work"
for run in a b; do "$quadsim" run "$scenario" --seed 7 --quiet --out "$work/$run" || fail "run $run failed"; done
"$quadsim" run "$scenario" --seed 8 --quiet --out "$work/c" || fail "run c failed"
cmp "$work/a/telemetry.csv" "$work/b/telemetry.csv" || fail "same seed, different telemetry"
! cmp -s "$work/a/telemetry.csv" "$work/c/telemetry.csv" || fail "different seeds, same telemetry"
echo "ok: seed 7 twice is byte-identical ($(wc -c < "$work/a/telemetry.csv") bytes); seed 8 differs"
