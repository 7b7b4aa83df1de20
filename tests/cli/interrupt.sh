#!/bin/bash
# interrupt.sh QUADSIM WORK_DIR SCENARIO
# SIGINT part way through a long run: exit code 130, status interrupted, and a complete
# telemetry.csv (every row has every column and ends in a newline).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3
rm -rf "$work"
interrupt_once_writing "$work" 0.2 "$quadsim" run "$scenario" --quiet --out "$work"
[ "$rc" = 130 ] || fail "exit code $rc, expected 130"
[ "$(json_field "$work/summary.json" status)" = interrupted ] || fail "status is not interrupted"
csv=$work/telemetry.csv
[ -f "$csv" ] || fail "no telemetry.csv"
[ -z "$(tail -c 1 "$csv")" ] || fail "the last row is not terminated"
columns=$(head -n 1 "$csv" | awk -F, '{print NF}')
bad=$(awk -F, -v n="$columns" 'NF != n' "$csv" | wc -l)
[ "$bad" = 0 ] || fail "$bad rows do not have $columns columns"
rows=$(($(wc -l < "$csv") - 1))
[ "$rows" -gt 1 ] || fail "only $rows rows"
echo "ok: interrupted at t = $(json_field "$work/summary.json" sim_time_s) s with $rows complete rows"
