#!/bin/bash
# octave_round_trip.sh QUADSIM WORK_DIR SCENARIO MODEL.m SECONDS
# The round trip of docs/compare.md with the paper's Newton-Euler model in GNU Octave
# (examples/octave): export the scenario's inputs, integrate their first SECONDS with
# ode45, and compare. The analytical backend integrates the same ODE: within 1e-5 m.
# Bullet is first order in dt: the dt/2 ratio of its position deviation falls toward 2
# as dt shrinks (1, 0.5, 0.25 ms).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3 model=$4 seconds=$5
command -v octave-cli > /dev/null || fail "octave-cli not found (apps/setup.sh test installs Debian's octave)"
rm -rf "$work" && mkdir -p "$work"
"$quadsim" run "$scenario" --out "$work/flight" --no-plots -q --export-inputs "$work/replay.yaml" || fail "run: exit $?"
rows=$(awk -v s="$seconds" -F, 'NR > 1 && $1 > s + 1e-9 { print NR - 1; exit }' "$work/replay_inputs.csv")
head -n "$rows" "$work/replay_inputs.csv" > "$work/inputs.csv"
start=$(date +%s)
octave-cli --norc --no-window-system "$model" "$work/inputs.csv" "$work/octave.csv" 0 0 5 > "$work/octave.log" 2>&1
[ -s "$work/octave.csv" ] || fail "octave wrote no trajectory: $(cat "$work/octave.log")"
echo "octave: $(($(date +%s) - start)) s for $seconds s of flight"

position_field() {  # position_field DIR FIELD: from compare.json
  grep -A6 '"quantity": "position"' "$1/compare.json" | sed -n "s/.*\"$2\": \([^,]*\),\{0,1\}$/\1/p" | head -n 1
}
"$quadsim" compare "$work/replay.yaml" --set backend=analytical --set duration_s="$seconds" --against "$work/octave.csv" \
  --tolerance 1e-5 --out "$work/analytical" --no-plots || fail "the analytical backend is not within 1e-5 m of Octave"
echo "ok: analytical against Octave, max position deviation $(position_field "$work/analytical" max) m"
previous=100
for rate in 1000 2000 4000; do
  "$quadsim" compare "$work/replay.yaml" --set duration_s="$seconds" --set physics_rate_hz=$rate \
    --against "$work/octave.csv" --out "$work/bullet_$rate" --no-plots > /dev/null || fail "bullet at $rate Hz: exit $?"
  ratio=$(position_field "$work/bullet_$rate" ratio)
  echo "bullet at $rate Hz: max position deviation $(position_field "$work/bullet_$rate" max) m, dt/2 ratio $ratio"
  awk -v r="$ratio" -v p="$previous" 'BEGIN { exit !(r > 1.8 && r < p) }' || fail "ratio $ratio after $previous"
  previous=$ratio
done
awk -v r="$previous" 'BEGIN { exit !(r < 2.5) }' || fail "the ratio $previous at 4 kHz is not near first order"
echo "ok: Bullet against Octave is first order in dt"
