#!/bin/bash
# compare_against.sh QUADSIM WORK_DIR SCENARIO
# `quadsim run --export-inputs` and `quadsim compare --against`: the exported scenario
# replays the flight, so compared with the flight's own telemetry it deviates by nothing
# (exit 0 under a 1e-9 m tolerance); on the other backend it drifts (exit 1 under 1 um);
# renamed columns and quaternions read the same; every bad trajectory is one message and
# exit 2.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3
rm -rf "$work" && mkdir -p "$work"
"$quadsim" run "$scenario" --out "$work/flight" --no-plots -q --export-inputs "$work/replay.yaml" || fail "run: exit $?"
[ -s "$work/replay_inputs.csv" ] || fail "no replay_inputs.csv"
telemetry=$work/flight/telemetry.csv
"$quadsim" compare "$work/replay.yaml" --against "$telemetry" --tolerance 1e-9 --out "$work/same" --no-plots \
  > "$work/same.log" || fail "the replay deviates from its flight: $(cat "$work/same.log")"
"$quadsim" compare "$work/replay.yaml" --set backend=analytical --against "$telemetry" --tolerance 1e-6 \
  --out "$work/other" --no-plots > "$work/other.log"
rc=$?
[ "$rc" = 1 ] || fail "exit $rc on the other backend, expected 1 (tolerance exceeded)"
grep -q "exceeds the tolerance 1e-06 m" "$work/other.log" || fail "no tolerance message: $(cat "$work/other.log")"

# The same trajectory with renamed columns and a quaternion instead of Euler angles.
awk -F, 'BEGIN { OFS = "," }
  NR == 1 { print "time,px,py,pz,qw,qx,qy,qz"; next }
  { cr = cos($8 / 2); sr = sin($8 / 2); cp = cos($9 / 2); sp = sin($9 / 2); cy = cos($10 / 2); sy = sin($10 / 2)
    printf "%s,%s,%s,%s,%.17g,%.17g,%.17g,%.17g\n", $1, $2, $3, $4, cr * cp * cy + sr * sp * sy,
      sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy }' "$telemetry" > "$work/renamed.csv"
"$quadsim" compare "$work/replay.yaml" --against "$work/renamed.csv" --columns t=time,x=px,y=py,z=pz \
  --tolerance 1e-9 --out "$work/renamed" --no-plots > "$work/renamed.log" || fail "renamed: $(cat "$work/renamed.log")"

bad() {  # bad NAME MESSAGE: the trajectory work/NAME.csv gives exit 2 and one line with MESSAGE
  local stderr
  stderr=$("$quadsim" compare "$work/replay.yaml" --against "$work/$1.csv" --out "$work/bad_$1" 2>&1 >/dev/null)
  local rc=$?
  [ "$rc" = 2 ] || fail "$1: exit $rc, expected 2 ($stderr)"
  [ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ] || fail "$1: expected one line, got: $stderr"
  case $stderr in *"$2"*) ;; *) fail "$1: '$stderr' does not contain '$2'" ;; esac
  echo "ok: $stderr"
}
cut -d, -f1-3 "$telemetry" > "$work/no_z.csv"
bad no_z "no_z.csv:1:1: missing column 'z'; map another name with --columns z=NAME"
{ head -n 3 "$telemetry"; sed -n 2p "$telemetry"; sed -n '4,$p' "$telemetry"; } > "$work/backwards.csv"
bad backwards "backwards.csv:4:1: times must increase"
head -n 1001 "$telemetry" > "$work/short.csv"
bad short "short.csv: the trajectory spans [0, 0.999] s; it must cover the run, [0, 15] s"
sed '10s/^\([^,]*\),[^,]*,/\1,nan,/' "$telemetry" > "$work/nan.csv"
bad nan "nan.csv:10:"
grep -q "'nan' is not a finite number" <("$quadsim" compare "$work/replay.yaml" --against "$work/nan.csv" 2>&1) ||
  fail "the NaN is not named"
echo "ok: exported inputs replay the flight; --against compares, renames, reads quaternions and refuses bad files"
