#!/bin/bash
# stop_signals.sh QUADSIM WORK_DIR SCENARIO SWEEP_SPEC
# SIGTERM (how Slurm and Kubernetes stop a job) and SIGHUP (a closed session) stop `run`,
# `check` and `sweep` as SIGINT does: the outputs complete and marked interrupted, no
# half-written file left, and the exit code 128 + the signal (143, 129).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3 spec=$4
rm -rf "$work" && mkdir -p "$work/suite"
# Two flights long enough (1e5 s) to be stopped part way, as a suite; their telemetry
# would take 60 GB each, more than a CI machine may have, hence --allow-large-output.
for name in first second; do
  sed "s/^name: .*/name: $name/; s/^duration_s: .*/duration_s: 100000/" "$scenario" > "$work/suite/$name.yaml"
done
for signal in TERM HUP; do
  expected=$([ $signal = TERM ] && echo 143 || echo 129)
  out=$work/run_$signal
  signal_once_writing $signal "$out" 0.2 "$quadsim" run "$work/suite/first.yaml" --quiet --no-plots --allow-large-output --out "$out"
  [ "$rc" = "$expected" ] || fail "run, SIG$signal: exit $rc, expected $expected"
  [ "$(json_field "$out/summary.json" status)" = interrupted ] || fail "run, SIG$signal: status is not interrupted"
  [ "$(json_field "$out/summary.json" exit_code)" = "$expected" ] || fail "run, SIG$signal: summary.json's exit_code"
  [ "$(json_field "$out/summary.json" stop_detail)" = "stopped by SIG$signal" ] || fail "run, SIG$signal: the status does not name it"
  [ -z "$(tail -c 1 "$out/telemetry.csv")" ] || fail "run, SIG$signal: the last row is not terminated"
  no_hidden_files "$out"

  out=$work/check_$signal
  signal_once_writing $signal "$out" 0.2 "$quadsim" check "$work/suite" -j 1 --quiet --allow-large-output --out "$out" --junit "$out/junit.xml"
  [ "$rc" = "$expected" ] || fail "check, SIG$signal: exit $rc, expected $expected"
  [ "$(json_field "$out/first/summary.json" status)" = interrupted ] || fail "check, SIG$signal: first is not interrupted"
  grep -q '<testsuite' "$out/junit.xml" || fail "check, SIG$signal: no JUnit"
  no_hidden_files "$out"

  out=$work/sweep_$signal
  "$quadsim" sweep "$spec" --samples 400 -j 2 -o "$out" -q --no-plots --telemetry &
  pid=$!
  for _ in $(seq 1200); do
    [ "$(ls "$out/samples" 2>/dev/null | wc -l)" -ge 4 ] && break
    sleep 0.05
  done
  kill -$signal $pid
  wait $pid
  rc=$?
  [ "$rc" = "$expected" ] || fail "sweep, SIG$signal: exit $rc, expected $expected"
  grep -q '"complete": false' "$out/summary.json" || fail "sweep, SIG$signal: summary.json not marked incomplete"
  no_hidden_files "$out"
  echo "ok: SIG$signal stops run, check and sweep with exit $expected and complete outputs"
done
