#!/bin/bash
# paper.sh QUADSIM WORK_DIR
# `quadsim paper`: exit 0 (every specification of the study holds: the paper scenarios'
# expectations, robustness to noise and to a 20 % mass error, Bullet against analytical
# within 5 %), the wind rows reported apart, report.md and report.json with every run and
# the three claims judged, and
# the figures, with the fuzzy altitude controller's control surface as CSV and PNG.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2
rm -rf "$work"
"$quadsim" paper --out "$work" --jobs 2 > "$work.log" 2>&1
rc=$?
cat "$work.log"
[ "$rc" = 0 ] || fail "exit code $rc, expected 0"
json=$work/report.json
[ -f "$work/report.md" ] || fail "no report.md"
[ "$(json_field "$json" all_specifications_hold)" = true ] || fail "report.json: not every specification holds"
runs=$(grep -c '"variant":' "$json")
[ "$runs" = 54 ] || fail "$runs runs in report.json, expected 54 (12 nominal + 42 for S1-S3)"
wind_rows=$(grep -c '"wind_specification_holds":' "$json")
[ "$wind_rows" = 18 ] || fail "$wind_rows wind rows, expected 18 (S1-S3, PD and fuzzy, wind, turbulence, gust)"
grep -q '"wind_specifications_hold": \(true\|false\)' "$json" || fail "report.json does not say whether the wind rows hold"
grep -q '^## Wind (S1-S3)' "$work/report.md" || fail "report.md has no wind table"
failing=$(grep -c '"specification_holds": false' "$json")
[ "$failing" = 0 ] || fail "$failing runs fail their specification"
disagree=$(grep -c '"agrees": false' "$json")
[ "$disagree" = 0 ] || fail "$disagree metrics disagree between the backends"
claims=$(grep -c '"holds":' "$json")
[ "$claims" = 3 ] || fail "$claims claims judged, expected 3"
# report.md read back: the two verdicts on lines of their own, each claim that does not
# hold with its reason and numbers, and the wind offset's closed form against the rows.
md=$work/report.md
grep -q "^The paper's specifications hold: yes (" "$md" || fail "report.md: no line for the paper's specifications"
wind_line=$(grep "^This project's wind specifications hold: " "$md") || fail "report.md: no line for the wind specifications"
failing_wind=$(grep -c '"wind_specification_holds": false' "$json")
[[ "$wind_line" == *"($failing_wind of 18 rows fail;"* ]] || fail "the wind line does not count the $failing_wind failing rows: $wind_line"
not_holding=$(grep -c '^- .*: \*\*does not hold\*\* (' "$md")
with_reason=$(grep -c '^- .*: \*\*does not hold\*\* (.*)\. Why: .*[0-9]' "$md")
[ "$not_holding" -ge 1 ] && [ "$with_reason" = "$not_holding" ] ||
  fail "$with_reason of $not_holding claims that do not hold give a reason with numbers"
grep -q '^- Fuzzy has less overshoot.*Why: erratum E12' "$md" || fail "the altitude claim does not name E12"
offsets=$(awk -F' \\| ' '/^\| (pd|fuzzy) \| [0-9.]+ \| [35] \|/ {
  e = $4; m = $5 + 0; if (m <= 0 || (e - m) / m > 0.01 || (m - e) / m > 0.01) bad++; n++ }
  END { print n + 0, bad + 0 }' "$md")
[ "$offsets" = "4 0" ] || fail "the wind offset's closed form and the measured rows (rows, disagreeing by > 1 %): $offsets"
for f in s1_altitude s2_x s3_y s4_pitch s5_roll s6_yaw s2_x_pd_rotors fuzzy_z_surface; do
  [ -s "$work/plots/$f.png" ] || fail "no plots/$f.png"
done
surface=$work/plots/fuzzy_z_surface.csv
[ "$(head -n 1 "$surface")" = "error,rate,output" ] || fail "fuzzy_z_surface.csv has no header"
[ "$(($(wc -l < "$surface") - 1))" = $((49 * 49)) ] || fail "fuzzy_z_surface.csv is not a 49 x 49 grid"
echo "ok: paper study, 54 runs, the paper's specifications hold; report.md gives each failing claim its reason and the wind offset its closed form"
