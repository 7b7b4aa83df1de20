#!/bin/bash
# paths.sh QUADSIM WORK_DIR
# One rule for every relative path on the command line (world/assets.hpp find_file): the
# current directory first, then the asset root; a missing file's message names both.
# Flag values are checked even when their feature is off; --version and
# --export-inputs alone write only what was asked.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$(realpath "$1") work=$2
assets=$(cd "$(dirname "$quadsim")/../assets" && pwd)  # the build tree's asset root, as quadsim finds it
rm -rf "$work" && mkdir -p "$work/scenarios" && cd "$work" || fail "no work folder"
# Flights of 0.2 s: their expectations fail (exit 1); what matters is which file flew.
ran() { "$quadsim" "$@"; [ $? -le 1 ]; }

# Not here: the asset root's (hover, 10 s).
ran run scenarios/hover.yaml --set duration_s=0.2 -q --no-plots -o shipped || fail "scenarios/hover.yaml from the assets"
[ "$(json_field shipped/summary.json scenario)" = "$assets/scenarios/hover.yaml" ] || fail "not the asset root's hover"
# Here: the current directory's copy wins.
sed 's/^name: .*/name: my_hover/' "$assets/scenarios/hover.yaml" > scenarios/hover.yaml
ran run scenarios/hover.yaml --set duration_s=0.2 -q --no-plots -o mine || fail "the local copy"
[ "$(json_field mine/summary.json name)" = my_hover ] || fail "the asset root's hover ran, not the local copy"
# A folder follows the rule too; a camera preset likewise.
ran check scenarios/../scenarios -q --set duration_s=0.2 || fail "check of the local folder"
ran run scenarios/hover.yaml --set duration_s=0.1 -q --no-plots --video --camera cameras/sensor_64x48.yaml -o cam ||
  fail "--camera cameras/sensor_64x48.yaml from the assets"
err=$("$quadsim" run scenarios/nowhere.yaml -q 2>&1)
[ $? = 2 ] || fail "a missing scenario: exit 2"
[ "$err" = "scenarios/nowhere.yaml: scenario file not found (looked for scenarios/nowhere.yaml, then $assets/scenarios/nowhere.yaml)" ] ||
  fail "the missing file's message: $err"
err=$("$quadsim" run scenarios/hover.yaml -q --camera cameras/none.yaml --video -o none 2>&1)
[ "$err" = "cameras/none.yaml: camera preset not found (looked for cameras/none.yaml, then $assets/cameras/none.yaml)" ] ||
  fail "the missing preset's message: $err"
echo "ok: the current directory first, then the asset root, for scenarios, folders and presets"

# Flags whose feature is off are still checked, before anything runs.
err=$("$quadsim" run scenarios/hover.yaml -q --follow lo -o follow 2>&1)
[ $? = 2 ] || fail "--follow lo without --video: exit 2"
[ "$err" = "--follow: scenarios/hover.yaml has no vehicle named 'lo' (it has vehicle)" ] || fail "--follow's message: $err"
[ ! -e follow ] || fail "the refused run wrote its folder"
# --export-inputs alone writes the table and nothing else.
mkdir export && (cd export && ran run "$assets/scenarios/hover.yaml" --set duration_s=0.2 -q --export-inputs in.csv) ||
  fail "--export-inputs"
[ "$(ls export)" = in.csv ] || fail "--export-inputs alone wrote more: $(ls export)"
# --version, and the same build in summary.json.
version=$("$quadsim" --version)
[[ "$version" == "quadsim "[0-9]*.[0-9]*.[0-9]*" "* ]] || fail "--version: $version"
[ "$(json_field mine/summary.json quadsim)" = "$version" ] || fail "summary.json's build is not --version's"
models=$(dirname "$quadsim")/quadsim-models
"$models" --help | grep -q "Exit codes" || fail "quadsim-models --help"
[ ! -e ./--help ] || fail "quadsim-models --help made a folder"
echo "ok: --follow checked without --video, --export-inputs alone, --version ($version), quadsim-models --help"
