#!/bin/bash
# output_space.sh QUADSIM WORK_DIR SCENARIO SWEEP_SPEC
# Outputs that would not fit are refused before anything is written, with exit 2 and the
# estimate: beyond the free space of the output folder's file system (a small tmpfs,
# mounted in a private mount namespace, so nothing outside sees it), or beyond the
# process's file-size limit (ulimit -f); --allow-large-output runs anyway. A run that
# fits writes no more than its estimate.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3 spec=$4

if [ "${5:-}" != --inside ]; then
  rm -rf "$work" && mkdir -p "$work"
  # 1e9 s of telemetry: 1e12 rows of ~600 B.
  err=$("$quadsim" run "$scenario" --set duration_s=1e9 -q -o "$work/huge" 2>&1)
  [ $? = 2 ] || fail "a 1e9 s run: exit 2 expected"
  [[ "$err" == "the outputs would take about 600 TB ($work/huge/telemetry.csv: 600 TB (1000000000001 rows of ~600 B)), but $work has "*" free; --allow-large-output runs it anyway" ]] ||
    fail "the 1e9 s run's message: $err"
  [ ! -e "$work/huge" ] || fail "the refused run wrote its folder"
  # hover.yaml: 10 s at 1 kHz, 10001 rows: 6 MB, beyond 1024 blocks of 1 KiB.
  err=$(ulimit -f 1024; "$quadsim" run "$scenario" -q --no-plots -o "$work/limited" 2>&1)
  [ $? = 2 ] || fail "beyond ulimit -f: exit 2 expected"
  [ "$err" = "cannot write $work/limited/telemetry.csv: 6 MB (10001 rows of ~600 B): beyond this process's file-size limit of 1.05 MB (ulimit -f); --allow-large-output runs it anyway" ] ||
    fail "the ulimit message: $err"
  echo "ok: a 1e9 s run and a run beyond ulimit -f are refused with their estimates"
  namespace=(unshare --mount --propagation private)
  [ "$(id -u)" = 0 ] || namespace=(unshare --mount --map-root-user --propagation private)
  exec "${namespace[@]}" bash "$0" "$@" --inside
fi

# Inside a private mount namespace: an 8 MB tmpfs.
mkdir -p "$work/small"
mount -t tmpfs -o size=8m tmpfs "$work/small" || fail "cannot mount a tmpfs in a private mount namespace"
small=$work/small
err=$("$quadsim" run "$scenario" -q --no-plots --video -o "$small/video" 2>&1)
[ $? = 2 ] || fail "telemetry and video beyond 8 MB: exit 2 expected"
[[ "$err" == "the outputs would take about 9.4 MB ($small/video/telemetry.csv: 6 MB (10001 rows of ~600 B), $small/video/flight.mp4: 3.39 MB (300 frames of 1280x720)), but $small has 8."*" MB free; --allow-large-output runs it anyway" ]] ||
  fail "the video run's message: $err"
[ -z "$(ls -A "$small")" ] || fail "the refused run wrote something: $(ls -A "$small")"
"$quadsim" run "$scenario" -q --no-plots --video --allow-large-output -o "$small/video" ||
  fail "with --allow-large-output the run that fits in fact should pass"
[ -s "$small/video/flight.mp4" ] || fail "no video"
size=$(stat -c %s "$small/video/telemetry.csv")
[ "$size" -le 6000600 ] || fail "telemetry.csv is $size B, beyond its estimate of 6000600 B"
echo "ok: refused at 9.4 MB against 8 MB free; with --allow-large-output it runs (telemetry $size B <= 6000600 B estimated)"
rm -rf "$small/video"

mkdir -p "$work/suite"
for name in one two; do sed "s/^name: .*/name: $name/" "$scenario" > "$work/suite/$name.yaml"; done
err=$("$quadsim" check "$work/suite" -q -o "$small/check" 2>&1)
[ $? = 2 ] || fail "check beyond 8 MB: exit 2 expected"
[[ "$err" == "the outputs would take about 12 MB ($small/check/one/telemetry.csv: 6 MB (10001 rows of ~600 B), $small/check/two/telemetry.csv: 6 MB (10001 rows of ~600 B)), but $small has "* ]] ||
  fail "check's message: $err"
err=$("$quadsim" sweep "$spec" -q --no-plots --telemetry -o "$small/sweep" 2>&1)
[ $? = 2 ] || fail "sweep --telemetry beyond 8 MB: exit 2 expected"
[[ "$err" == "the outputs would take about 10.8 MB (12 files like $small/sweep/samples/000000/telemetry.csv: 10.8 MB (1501 rows of ~600 B)), but $small has "* ]] ||
  fail "sweep's message: $err"
"$quadsim" sweep "$spec" -q --no-plots -o "$small/sweep" || [ $? = 1 ] || fail "the sweep without telemetry fits"
echo "ok: check and sweep --telemetry are refused with their estimates; the sweep without telemetry runs"
