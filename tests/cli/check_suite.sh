#!/bin/bash
# check_suite.sh QUADSIM WORK_DIR BAD_FILE
# A suite as CI runs it: one malformed file among good ones still runs the others, is one
# errored JUnit case carrying its file:line:column message, and makes the exit code 2; a
# case with several failed expectations has exactly one <failure> listing them all; a
# sharded check names its shard on its first line, in its closing count and as its JUnit
# suite's name. The JUnit file is read by Python's XML parser, as strict readers do.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 bad=$3
rm -rf "$work" && mkdir -p "$work/suite"
cat > "$work/suite/a_pass.yaml" <<'YAML'
name: a_pass
duration_s: 2
initial: {p_W_m: [0, 0, 1]}
expectations:
  - no_collision: true
YAML
cat > "$work/suite/b_fail.yaml" <<'YAML'
name: b_fail
duration_s: 2
initial: {p_W_m: [0, 0, 1]}
reference: {type: axes, x: 0, y: 0, z: 2, psi: 0}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [5, 0, 1], tolerance_m: 0.01}
  - metric: {signal: z, name: rms_error, max: 0.0001}
YAML
cp "$bad" "$work/suite/c_bad.yaml"
expected_message=$(sed -n "s/^$(basename "$bad")\t[0-9]*\t//p" "$(dirname "$bad")/expected.txt" | sed "s/$(basename "$bad")/c_bad.yaml/")

"$quadsim" check "$work/suite" -j 2 --out "$work/out" --junit "$work/junit.xml" > "$work/table.txt" 2> "$work/err.txt"
rc=$?
[ "$rc" = 2 ] || fail "a suite with a bad file: exit $rc, expected 2"
[ -f "$work/out/a_pass/summary.json" ] && [ -f "$work/out/b_fail/summary.json" ] || fail "the good files did not run"
grep -q "^ERROR .*c_bad.yaml" "$work/table.txt" || fail "the table has no ERROR line for the bad file"
grep -qF "$work/suite/c_bad.yaml:${expected_message#c_bad.yaml:}" "$work/err.txt" ||
  fail "stderr lacks the bad file's message: $(cat "$work/err.txt")"
python3 - "$work/junit.xml" "$work/suite/c_bad.yaml:${expected_message#c_bad.yaml:}" <<'PY' || fail "the JUnit file"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suite = root.find("testsuite")
cases = {c.get("name"): c for c in suite.findall("testcase")}
assert sorted(cases) == ["a_pass", "b_fail", "c_bad"], sorted(cases)
assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("3", "1", "1"), suite.attrib
assert len(cases["a_pass"]) == 0, "a_pass has children"
bad = cases["c_bad"]
assert [e.tag for e in bad] == ["error"], [e.tag for e in bad]
assert bad[0].text == sys.argv[2], (bad[0].text, sys.argv[2])
fail = cases["b_fail"]
assert [e.tag for e in fail] == ["failure"], [e.tag for e in fail]
assert fail[0].get("message") == "2 of 3 expectations failed", fail[0].get("message")
lines = fail[0].text.strip().split("\n")
assert len(lines) == 2 and lines[0].startswith("final_position") and lines[1].startswith("z.rms_error"), lines
print("ok: one <error> for c_bad (" + bad[0].text + "), one <failure> for b_fail listing " + str(len(lines)))
PY

"$quadsim" check "$work/suite" --shard 1/2 --junit "$work/shard.xml" > "$work/shard.txt" 2>&1
[ "$(head -n 1 "$work/shard.txt")" = "shard 1 of 2 (--shard): 1 of the 3 scenarios" ] ||
  fail "first line: $(head -n 1 "$work/shard.txt")"
tail -n 1 "$work/shard.txt" | grep -qF "0 of 1 scenarios passed (shard 1 of 2 (--shard))" ||
  fail "closing line: $(tail -n 1 "$work/shard.txt")"
SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=2 "$quadsim" check "$work/suite" --junit "$work/slurm.xml" \
  > "$work/slurm.txt" 2>&1
[ $? = 2 ] || fail "the Slurm shard holds the bad file: exit 2 expected"
[ "$(head -n 1 "$work/slurm.txt")" = "shard 0 of 2 (SLURM_ARRAY_TASK_ID): 2 of the 3 scenarios" ] ||
  fail "Slurm first line: $(head -n 1 "$work/slurm.txt")"
grep -q '<testsuite name="quadsim check shard 0 of 2 (SLURM_ARRAY_TASK_ID)" tests="2"' "$work/slurm.xml" ||
  fail "the Slurm shard's JUnit suite name"
echo "ok: a sharded check names its shard first, last and in JUnit"
