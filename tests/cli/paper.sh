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
for f in s1_altitude s2_x s3_y s4_pitch s5_roll s6_yaw s2_x_pd_rotors fuzzy_z_surface; do
  [ -s "$work/plots/$f.png" ] || fail "no plots/$f.png"
done
surface=$work/plots/fuzzy_z_surface.csv
[ "$(head -n 1 "$surface")" = "error,rate,output" ] || fail "fuzzy_z_surface.csv has no header"
[ "$(($(wc -l < "$surface") - 1))" = $((49 * 49)) ] || fail "fuzzy_z_surface.csv is not a 49 x 49 grid"
echo "ok: paper study, 54 runs, every specification holds"
