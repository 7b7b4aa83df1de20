#!/bin/bash
# video.sh QUADSIM WORK_DIR SCENARIO CAMERA DURATION_S [RUN_ARGS...]
# `run --video`: flight.mp4 is H.264 yuv420p at 30 fps with exactly DURATION_S * 30
# frames (frames come from sim time, not from the physics step) and that duration.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2 scenario=$3 camera=$4 duration=$5
shift 5
rm -rf "$work"
"$quadsim" run "$scenario" --quiet --out "$work" --video --camera "$camera" "$@" || fail "run failed"
mp4=$work/flight.mp4
[ -f "$mp4" ] || fail "no flight.mp4"
probe() { ffprobe -v error -select_streams v:0 -count_frames -show_entries "$1" -of default=nw=1:nk=1 "$mp4"; }
frames=$(probe stream=nb_read_frames)
expected=$(awk -v d="$duration" 'BEGIN { printf "%d", d * 30 }')
[ "$frames" = "$expected" ] || fail "$frames frames, expected $expected"
[ "$(probe stream=codec_name)" = h264 ] || fail "codec $(probe stream=codec_name)"
[ "$(probe stream=pix_fmt)" = yuv420p ] || fail "pixel format $(probe stream=pix_fmt)"
[ "$(probe stream=r_frame_rate)" = 30/1 ] || fail "frame rate $(probe stream=r_frame_rate)"
seconds=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$mp4")
awk -v s="$seconds" -v d="$duration" 'BEGIN { exit !(s >= d - 1/30 && s <= d + 1/30) }' || fail "duration $seconds s"
echo "ok: $frames frames, $seconds s, h264 yuv420p 30 fps"
