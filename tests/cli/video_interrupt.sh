#!/bin/bash
# video_interrupt.sh QUADSIM WORK_DIR SCENARIO CAMERA
# SIGINT during `run --video`: exit 130, and flight.mp4 is finalized and playable (it
# decodes, with as many frames as sim time had reached) beside a complete telemetry.csv.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3 camera=$4
rm -rf "$work"
interrupt_once_writing "$work" 0.5 "$quadsim" run "$scenario" --quiet --out "$work" --video --camera "$camera"
[ "$rc" = 130 ] || fail "exit code $rc, expected 130"
mp4=$work/flight.mp4
[ -f "$mp4" ] || fail "no flight.mp4 after the interruption"
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
  -of default=nw=1:nk=1 "$mp4") || fail "flight.mp4 does not decode"
[ "$frames" -gt 0 ] || fail "flight.mp4 has no frames"
t=$(json_field "$work/summary.json" sim_time_s)
expected=$(awk -v t="$t" 'BEGIN { printf "%d", int(t * 30 + 0.999999) }')
diff=$((frames - expected))
[ "${diff#-}" -le 1 ] || fail "$frames frames for $t s of sim time, expected about $expected"
[ -z "$(tail -c 1 "$work/telemetry.csv")" ] || fail "the last telemetry row is not terminated"
echo "ok: interrupted at $t s; flight.mp4 plays with $frames frames"
