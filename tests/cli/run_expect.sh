#!/bin/bash
# run_expect.sh QUADSIM EXPECT_RC EXPECT_STATUS OUT_DIR SCENARIO [ARGS...]
# Runs `quadsim run` and checks the exit code and summary.json: status, exit_code, and
# that the expectations agree with the status (all passed for ok, some failed otherwise).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 expect_rc=$2 expect_status=$3 out=$4 scenario=$5
shift 5
rm -rf "$out"
"$quadsim" run "$scenario" --out "$out" --quiet "$@"
rc=$?
[ "$rc" = "$expect_rc" ] || fail "exit code $rc, expected $expect_rc"
summary=$out/summary.json
[ -f "$summary" ] || fail "no $summary"
ls "$out"/telemetry*.csv > /dev/null 2>&1 || fail "no telemetry*.csv"
[ "$(json_field "$summary" status)" = "$expect_status" ] || fail "status $(json_field "$summary" status), expected $expect_status"
[ "$(json_field "$summary" exit_code)" = "$expect_rc" ] || fail "summary exit_code differs from the exit code"
failed=$(grep -c '"passed": false' "$summary")
passed=$(grep -c '"passed": true' "$summary")
case $expect_status in
  ok) [ "$failed" = 0 ] || fail "status ok with $failed failed expectations" ;;
  failed_expectations) [ "$failed" -gt 0 ] || fail "status failed_expectations but none failed" ;;
esac
echo "ok: $scenario exit $rc, status $expect_status, expectations $passed passed / $failed failed"
