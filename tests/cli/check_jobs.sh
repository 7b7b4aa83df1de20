#!/bin/bash
# check_jobs.sh QUADSIM WORK_DIR PATH...
# `quadsim check -j 1` and `-j 2` on the same scenarios: same exit code, same table, same
# JUnit verdicts, byte-identical telemetry.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2
shift 2
rm -rf "$work" && mkdir -p "$work"
for j in 1 2; do
  "$quadsim" check "$@" -j $j --out "$work/out$j" --junit "$work/junit$j.xml" > "$work/table$j.txt"
  echo $? > "$work/rc$j"
done
cmp -s "$work/rc1" "$work/rc2" || fail "exit codes differ: $(cat "$work/rc1") vs $(cat "$work/rc2")"
diff "$work/table1.txt" "$work/table2.txt" || fail "tables differ"
verdicts() { sed 's/ time="[^"]*"//g' "$1"; }
diff <(verdicts "$work/junit1.xml") <(verdicts "$work/junit2.xml") || fail "JUnit verdicts differ"
n=0
for f in "$work"/out1/*/telemetry*.csv; do
  other=$work/out2/${f#"$work"/out1/}
  cmp -s "$f" "$other" || fail "$f and $other differ"
  n=$((n + 1))
done
[ "$n" -gt 0 ] || fail "no telemetry written"
grep -q "<testsuite " "$work/junit1.xml" || fail "no testsuite in the JUnit file"
echo "ok: -j 1 and -j 2 agree on $n scenarios (exit $(cat "$work/rc1"))"
cat "$work/table1.txt"
