#!/bin/bash
# check_jobs.sh QUADSIM WORK_DIR PATH...
# `quadsim check -j 1` and `-j 2` on the same scenarios: same exit code, same table, same
# JUnit verdicts, byte-identical telemetry; and two shards run each scenario once.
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

# Two shards run every scenario once between them, with the verdicts of the whole (on six
# of the files, to keep the test short under the sanitizers).
mapfile -t some < <(find "$@" -name '*.yaml' | sort | head -n 6)
"$quadsim" check "${some[@]}" -j 2 --junit "$work/some.xml" > /dev/null
some_rc=$?
for i in 0 1; do
  "$quadsim" check "${some[@]}" -j 2 --shard $i/2 --junit "$work/shard$i.xml" > "$work/shard$i.txt"
  echo $? > "$work/shard_rc$i"
done
cases() { grep -o '<testcase [^>]*name="[^"]*"' "$@" | sed 's/.* name=//' | sort; }
diff <(cases "$work/some.xml") <(cases "$work/shard0.xml" "$work/shard1.xml") ||
  fail "the shards do not run each scenario once"
[ "$(cases "$work/shard0.xml" | wc -l)" = 3 ] || fail "shard 0/2 does not run 3 of the 6"
shard_rc=$(( $(cat "$work/shard_rc0") > $(cat "$work/shard_rc1") ? $(cat "$work/shard_rc0") : $(cat "$work/shard_rc1") ))
[ "$shard_rc" = "$some_rc" ] || fail "the shards' worst exit code $shard_rc, the whole's $some_rc"
echo "ok: --shard 0/2 and 1/2 run each of 6 scenarios once"
