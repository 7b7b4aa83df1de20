#!/bin/bash
# sweep.sh QUADSIM DATA_DIR WORK_DIR
# A sweep's outputs are the same bytes with -j 1, -j 2 and three shards merged; the merge
# refuses a shard missing, twice, or of another spec; a sample written out as a scenario
# flies the row samples.csv has for it; min_pass_rate sets the exit code; and each
# shipped sweep (assets/sweeps) runs a few samples per base.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 data=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
cd "$data" || fail "no $data"
spec=sweeps/hover_small.yaml  # relative: the shards' manifests name it absolute, and the bytes agree
rm -rf "$work" && mkdir -p "$work"
outputs="samples.csv summary.json report.md junit.xml"

"$quadsim" sweep "$spec" -j 1 -o "$work/j1" -q --no-plots || fail "sweep -j 1 exit $?"
"$quadsim" sweep "$spec" -j 2 -o "$work/j2" -q || fail "sweep -j 2 exit $?"
for f in $outputs; do cmp "$work/j1/$f" "$work/j2/$f" || fail "$f differs between -j 1 and -j 2"; done
for f in hist_z_rms_error.png pass_fail.png; do [ -s "$work/j2/plots/$f" ] || fail "no plots/$f"; done
echo "ok: -j 1 and -j 2 give the same bytes; plots written"

for i in 0 1 2; do "$quadsim" sweep "$spec" --shard $i/3 -o "$work/shard$i" -q || fail "shard $i exit $?"; done
"$quadsim" merge "$work/shard2" "$work/shard0" "$work/shard1" -o "$work/merged" -q --no-plots || fail "merge exit $?"
for f in $outputs; do cmp "$work/j1/$f" "$work/merged/$f" || fail "$f differs between -j 1 and 3 shards merged"; done
echo "ok: three shards merged give the same bytes"

expect_merge_error() {  # MESSAGE DIR...
  local message=$1 stderr rc
  shift
  stderr=$("$quadsim" merge "$@" -o "$work/refused" -q 2>&1 >/dev/null)
  rc=$?
  [ "$rc" = 2 ] || fail "merge $* exit $rc, expected 2"
  case $stderr in *"$message"*) ;; *) fail "merge $*: '$stderr' does not say '$message'" ;; esac
  [ ! -e "$work/refused" ] || fail "a refused merge wrote outputs"
  echo "ok: refused: $stderr"
}
expect_merge_error "shard 1/3 is missing" "$work/shard0" "$work/shard2"
expect_merge_error "shard 0/3 is given twice" "$work/shard0" "$work/shard0" "$work/shard1" "$work/shard2"
sed 's/^seed: 11/seed: 12/' "$spec" > "$work/other.yaml"
"$quadsim" sweep "$work/other.yaml" --shard 1/3 -o "$work/other1" -q || fail "other shard exit $?"
expect_merge_error "is of another sweep" "$work/shard0" "$work/other1" "$work/shard2"
cp -r "$work/shard1" "$work/rebuilt1"
sed -i 's/"build": "[^"]*"/"build": "quadsim 0.1.0 0123456789ab GNU 12.2.0 Release"/' "$work/rebuilt1/shard.json"
expect_merge_error "was run by another build" "$work/shard0" "$work/rebuilt1" "$work/shard2"

# Replay: sample 7's scenario file flies its row.
"$quadsim" sweep "$spec" --sample 7 --write-scenario "$work/sample7.yaml" > /dev/null || fail "write-scenario exit $?"
"$quadsim" run "$work/sample7.yaml" -o "$work/run7" -q --no-plots
run_rc=$?
column() {  # NAME: sample 7's value in samples.csv
  awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i } $1 == "7" { print $c }' \
    "$work/j1/samples.csv"
}
metric() {  # SIGNAL NAME: from the run's summary.json
  awk -v s="\"$1\": {" -v n="\"$2\":" 'index($0, s) { inside = 1; next } inside && index($0, n) {
    sub(/.*: /, ""); sub(/,$/, ""); print; exit }' "$work/run7/summary.json"
}
for m in rms_error max_error; do
  a=$(column "z.$m") b=$(metric z "$m")
  awk -v a="$a" -v b="$b" 'BEGIN { exit !(a == b && a != "") }' || fail "z.$m: samples.csv $a, replay $b"
done
[ "$(column outcome)" = "$(json_field "$work/run7/summary.json" status)" ] || fail "outcome differs in the replay"
[ "$run_rc" = "$( [ "$(column passed)" = 1 ] && echo 0 || echo 1)" ] || fail "replay exit $run_rc"
echo "ok: sample 7 replayed: z.rms_error $(column z.rms_error), $(column outcome)"

# min_pass_rate: the 95 % lower bound of a sweep that passes some samples is below 0.99.
{ cat "$spec"; echo "min_pass_rate: 0.99"; } > "$work/strict.yaml"
"$quadsim" sweep "$work/strict.yaml" -o "$work/strict" -q --no-plots
rc=$?
[ "$rc" = 1 ] || fail "min_pass_rate not met: exit $rc, expected 1"
grep -q '"requirement_met": false' "$work/strict/summary.json" || fail "summary.json does not say requirement_met false"
echo "ok: min_pass_rate unmet exits 1"

# Ctrl-C: the samples done are written, marked incomplete, and the exit code is 130.
# (--telemetry: a sample's folder appears as it starts, so the signal comes while samples
# run, however long the validation takes, e.g. under the sanitizers.)
"$quadsim" sweep "$spec" --samples 400 -j 2 -o "$work/interrupted" -q --no-plots --telemetry &
pid=$!
for _ in $(seq 1200); do
  [ "$(ls "$work/interrupted/samples" 2>/dev/null | wc -l)" -ge 4 ] && break
  sleep 0.05
done
kill -INT $pid
wait $pid
rc=$?
[ "$rc" = 130 ] || fail "interrupted sweep: exit $rc, expected 130"
grep -q '"complete": false' "$work/interrupted/summary.json" || fail "interrupted sweep: summary.json not marked incomplete"
rows=$(($(wc -l < "$work/interrupted/samples.csv") - 1))
[ "$rows" -gt 0 ] && [ "$rows" -lt 4800 ] || fail "interrupted sweep: $rows rows"
fields=$(head -n 1 "$work/interrupted/samples.csv" | awk -F, '{ print NF }')
awk -F, -v n="$fields" 'NR > 1 && NF < n - 2 { exit 1 }' "$work/interrupted/samples.csv" || fail "a row is cut short"
echo "ok: interrupted after $rows of 4800 samples: exit 130, outputs of the samples done"

for shipped in "$here"/../../assets/sweeps/*.yaml; do
  name=$(basename "$shipped" .yaml)
  "$quadsim" sweep "$shipped" --samples 2 -o "$work/shipped/$name" -q --no-plots
  rc=$?
  [ "$rc" = 0 ] || fail "$shipped --samples 2: exit $rc"
  grep -q '"complete": true' "$work/shipped/$name/summary.json" || fail "$shipped: incomplete"
done
echo "ok: the shipped sweeps run"
