#!/bin/bash
# compare.sh QUADSIM WORK_DIR SCENARIO
# `quadsim compare`: exit 0, the deviation table, deviation.csv, compare.json and the plot;
# Bullet's semi-implicit Euler against RK4 converges at first order: halving dt halves
# the maximum position deviation (ratio in [1.6, 2.4]), which stays under 5 mm.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3
rm -rf "$work"
"$quadsim" compare "$scenario" --out "$work" || fail "exit code $?"
for f in deviation.csv compare.json deviation.png; do [ -s "$work/$f" ] || fail "no $f"; done
json=$work/compare.json
field() { grep -A6 "\"quantity\": \"$1\"" "$json" | sed -n "s/.*\"$2\": \([^,]*\),\{0,1\}$/\1/p" | head -n 1; }
ratio=$(field position ratio)
max=$(field position max)
awk -v r="$ratio" 'BEGIN { exit !(r >= 1.6 && r <= 2.4) }' || fail "position ratio $ratio is not first order"
awk -v m="$max" 'BEGIN { exit !(m <= 5e-3) }' || fail "position deviation $max m exceeds 5 mm"
rows=$(($(wc -l < "$work/deviation.csv") - 1))
[ "$rows" -gt 100 ] || fail "only $rows deviation rows"
echo "ok: max position deviation $max m, ratio $ratio for dt/2"
