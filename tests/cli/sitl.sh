#!/bin/bash
# sitl.sh QUADSIM STANDIN_BETAFLIGHT STANDIN_ARDUPILOT STANDIN_PX4 WORK_DIR SITL_SCENARIOS TWO_VEHICLES
# Every SITL scenario against its stack's stand-in firmware: exit 0, status ok, every
# exchange answered with no bad packet, and a rerun gives the same telemetry bytes; two
# vehicles, one on each stand-in, likewise. Then a firmware that never answers (exit 4 at
# t = 0), one that goes away in mid-flight (exit 4, the telemetry up to then complete), an
# ArduPilot that restarts in mid-flight (exit 4), and a port already taken (exit 2 and one
# message, nothing written).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 betaflight=$2 ardupilot=$3 px4=$4 work=$5 scenarios=$6 two=$7
rm -rf "$work" && mkdir -p "$work"
# Each scenario on ports of its own (from $2), Betaflight's as fast as the stand-in answers.
link_options() {
  case $1 in
    betaflight) echo --set controller.state_port=$(($2 + 1)) --set controller.rc_port=$(($2 + 2)) \
      --set controller.motor_port="$2" --set controller.real_time_factor=0 ;;
    ardupilot) echo --set controller.physics_port="$2" --set controller.rc_port=$(($2 + 1)) ;;
    px4) echo --set controller.port="$2" ;;
  esac
}
# The stand-in for stack $1 on those ports, in the background.
start_standin() {
  case $1 in
    betaflight) "$betaflight" --state-port $(($2 + 1)) --rc-port $(($2 + 2)) --motor-port "$2" --idle-exit-s 60 & ;;
    ardupilot) "$ardupilot" --physics-port "$2" --rc-port $(($2 + 1)) --idle-exit-s 60 & ;;
    px4) "$px4" --port "$2" --idle-exit-s 60 & ;;
  esac
}
# The counters that must be 0 when the stand-in answers every exchange.
clean_counters() {
  case $1 in
    betaflight) echo resends stale short_packet oversized non_finite ;;
    ardupilot) echo resends stale short_packet oversized bad_magic other_sender ;;
    px4) echo resends non_finite bad_crc unknown_message stray_bytes ;;
  esac
}
stack_of() { sed -n 's/^ *stack: //p' "$1" | head -1; }

base=19300
for scenario in "$scenarios"/*.yaml; do
  name=$(basename "$scenario" .yaml)
  stack=$(stack_of "$scenario")
  base=$((base + 10))
  start_standin "$stack" $base
  standin_pid=$!
  for run in 1 2; do
    # shellcheck disable=SC2046
    bash "$(dirname "$0")/run_expect.sh" "$quadsim" 0 ok "$work/$name$run" "$scenario" $(link_options "$stack" $base) > /dev/null ||
      { kill $standin_pid; fail "$name, run $run"; }
  done
  kill $standin_pid
  wait $standin_pid
  summary=$work/${name}1/summary.json
  duration=$(json_field "$summary" duration_s)
  rate=$(sed -n 's/^control_rate_hz: //p' "$scenario")
  ticks=$((${duration%.*} * rate))
  exchanges=$(grep -o '"exchanges": [0-9]*' "$summary" | grep -o '[0-9]*$')
  stale=$(grep -o '"stale": [0-9]*' "$summary" | grep -o '[0-9]*$')
  if [ "$stack" = px4 ]; then
    # PX4's start-up runs at real-time pace until the firmware first answers (docs/sitl.md):
    # on a loaded machine a sample there may go unanswered, its answer arriving with the
    # next sample's as a stale one. Every sample is answered once, by then or later.
    { [ $((exchanges + stale)) = "$ticks" ] && [ "$stale" -le 5 ]; } ||
      fail "$name: not one answer per control tick ($exchanges exchanges, $stale stale, $ticks ticks)"
  else
    [ "$exchanges" = "$ticks" ] || fail "$name: not one exchange per control tick ($exchanges of $ticks)"
  fi
  for counter in $(clean_counters "$stack"); do
    grep -q "\"$counter\": 0" "$summary" || fail "$name: $counter is not 0"
  done
  cmp -s "$work/${name}1/telemetry.csv" "$work/${name}2/telemetry.csv" || fail "$name: reruns differ"
  echo "ok: $name against the $stack stand-in, twice, the same bytes"
done

# Two vehicles, Betaflight's stand-in and ArduPilot's, one world in lockstep: twice, the
# same bytes for each.
start_standin betaflight 19430
red_pid=$!
start_standin ardupilot 19440
blue_pid=$!
for run in 1 2; do
  bash "$(dirname "$0")/run_expect.sh" "$quadsim" 0 ok "$work/two$run" "$two" > /dev/null ||
    { kill $red_pid $blue_pid; fail "two vehicles, run $run"; }
done
kill $red_pid $blue_pid
wait $red_pid $blue_pid
for vehicle in red blue; do
  cmp -s "$work/two1/telemetry_$vehicle.csv" "$work/two2/telemetry_$vehicle.csv" || fail "two vehicles: $vehicle's reruns differ"
done
[ "$(grep -c '"exchanges": 4000,' "$work/two1/summary.json")" = 2 ] || fail "two vehicles: not 4000 exchanges each"
echo "ok: two vehicles, on Betaflight's and ArduPilot's stand-ins, in lockstep, twice, the same bytes"

# Nobody on the other end.
scenario=$scenarios/betaflight_takeoff_hover_land.yaml
# shellcheck disable=SC2046
"$quadsim" run "$scenario" --out "$work/lost" --quiet $(link_options betaflight 19400) --set controller.timeout.connect_s=0.3 \
  2> "$work/lost.err"
rc=$?
[ "$rc" = 4 ] || fail "a silent firmware: exit $rc, expected 4"
[ "$(json_field "$work/lost/summary.json" status)" = controller_lost ] || fail "a silent firmware: not controller_lost"
expected="betaflight sent no servo_packet to 127.0.0.1:19400 within 0.3 s of wall time (fdm_packet to 127.0.0.1:19401, after 0 exchanges)"
[ "$(json_field "$work/lost/summary.json" stop_detail)" = "$expected" ] || fail "stop_detail: $(json_field "$work/lost/summary.json" stop_detail)"
[ "$(wc -l < "$work/lost/telemetry.csv")" = 2 ] || fail "a silent firmware: not the header and the t = 0 row"
grep -q "controller_lost at t = 0 s: $expected" "$work/lost.err" || fail "a silent firmware: $(cat "$work/lost.err")"
echo "ok: a silent firmware stops the run at t = 0: exit 4, controller_lost"

# The firmware gone in mid-flight: the run stops there, its telemetry complete up to then.
start_standin betaflight 19420
standin_pid=$!
# shellcheck disable=SC2046
"$quadsim" run "$scenario" --out "$work/gone" --quiet $(link_options betaflight 19420) --set controller.timeout.reply_s=0.3 \
  2> /dev/null &
quadsim_pid=$!
for _ in $(seq 400); do [ -n "$(find "$work/gone" -name '.telemetry*.partial' 2>/dev/null)" ] && break; sleep 0.01; done
sleep 0.05
kill $standin_pid
wait $quadsim_pid
rc=$?
[ "$rc" = 4 ] || fail "a firmware gone: exit $rc, expected 4"
detail=$(json_field "$work/gone/summary.json" stop_detail)
case $detail in
  "betaflight sent no servo_packet to 127.0.0.1:19420 within 0.3 s of wall time (fdm_packet to 127.0.0.1:19421, after "*" exchanges)") ;;
  *) fail "a firmware gone: $detail" ;;
esac
exchanges=${detail##*after }
exchanges=${exchanges%% *}
stopped=$(json_field "$work/gone/summary.json" sim_time_s)
[ "$exchanges" -gt 0 ] || fail "a firmware gone before the first exchange"
# One row per 1 ms tick (decimation 1) up to the stop, the header and t = 0.
rows=$(($(wc -l < "$work/gone/telemetry.csv") - 2))
[ "$rows" = "$(awk -v t="$stopped" 'BEGIN { printf "%d", t * 1000 + 0.5 }')" ] ||
  fail "a firmware gone at t = $stopped s: $rows rows after t = 0"
tail -c 1 "$work/gone/telemetry.csv" | od -c | grep -q '\\n' || fail "a firmware gone: the last row is cut"
echo "ok: a firmware gone after $exchanges exchanges stops the run at t = $stopped s, its $rows rows complete"

# Ctrl-C while waiting for a firmware that is not there ends the wait at once: exit 130,
# interrupted, not controller_lost, and long before connect_s (30 s).
mkdir -p "$work/sigint"
start=$(date +%s)
# shellcheck disable=SC2046
signal_once_writing INT "$work/sigint" 0.2 "$quadsim" run "$scenario" --out "$work/sigint" --quiet $(link_options betaflight 19450)
[ "$rc" = 130 ] || fail "SIGINT while waiting: exit $rc, expected 130"
[ "$(json_field "$work/sigint/summary.json" status)" = interrupted ] || fail "SIGINT while waiting: not interrupted"
[ $(($(date +%s) - start)) -lt 10 ] || fail "SIGINT while waiting: the wait went on"
echo "ok: SIGINT while waiting for the firmware stops the run at once: exit 130"

# The motor port taken (by the stand-in's state socket).
"$betaflight" --state-port 19410 --rc-port 19411 --motor-port 19412 --idle-exit-s 5 &
standin_pid=$!
sleep 0.2
# shellcheck disable=SC2046
"$quadsim" run "$scenario" --out "$work/taken" --quiet $(link_options betaflight 19410) 2> "$work/taken.err"
rc=$?
kill $standin_pid
[ "$rc" = 2 ] || fail "a taken port: exit $rc, expected 2"
[ "$(cat "$work/taken.err")" = "controller (sitl, betaflight): cannot bind UDP 127.0.0.1:19410: Address already in use" ] ||
  fail "a taken port: $(cat "$work/taken.err")"
[ ! -e "$work/taken/telemetry.csv" ] || fail "a taken port wrote telemetry"
echo "ok: a motor port already in use: exit 2, one message"

# A firmware never heard from: exit 4 at t = 0, the message says what to check.
silent_firmware() {  # stack port expected-detail
  # shellcheck disable=SC2046
  "$quadsim" run "$scenarios/$1_takeoff_hover_land.yaml" --out "$work/$1_lost" --quiet $(link_options "$1" "$2") \
    --set controller.timeout.connect_s=0.3 2> /dev/null
  rc=$?
  [ "$rc" = 4 ] || fail "a silent $1: exit $rc, expected 4"
  [ "$(json_field "$work/$1_lost/summary.json" stop_detail)" = "$3" ] ||
    fail "a silent $1: $(json_field "$work/$1_lost/summary.json" stop_detail)"
  echo "ok: a silent $1 stops the run at t = 0: exit 4, controller_lost"
}
silent_firmware ardupilot 19460 "ardupilot sent no servo packet to 127.0.0.1:19460 within 0.3 s of wall time (is it running with --model JSON, and its --sim-port-out 19460?)"
silent_firmware px4 19480 "px4 did not connect within 0.3 s of wall time (is it running, its simulator_mavlink on this port?) (TCP 127.0.0.1:19480, after 0 exchanges)"

# ArduPilot restarted in mid-flight (a new process on the same ports): its frame count
# starts again, and the run stops there: exit 4. Its stand-in repeats an unanswered frame
# every 0.1 s, so that the first exchange is not a second's wait.
scenario=$scenarios/ardupilot_takeoff_hover_land.yaml
restarting_standin() { "$ardupilot" --physics-port 19470 --rc-port 19471 --repeat-ms 100 --idle-exit-s 60 & }
restarting_standin
standin_pid=$!
# shellcheck disable=SC2046
"$quadsim" run "$scenario" --out "$work/ap_restart" --quiet $(link_options ardupilot 19470) 2> /dev/null &
quadsim_pid=$!
for _ in $(seq 400); do [ -n "$(find "$work/ap_restart" -name '.telemetry*.partial' 2>/dev/null)" ] && break; sleep 0.01; done
sleep 0.5
kill $standin_pid
wait $standin_pid
restarting_standin
standin_pid=$!
wait $quadsim_pid
rc=$?
kill $standin_pid
[ "$rc" = 4 ] || fail "a restarted ardupilot: exit $rc, expected 4"
detail=$(json_field "$work/ap_restart/summary.json" stop_detail)
case $detail in
  "ardupilot restarted: its frame_count went from "*" to 0 after "*" exchanges") ;;
  *) fail "a restarted ardupilot: $detail" ;;
esac
echo "ok: an ardupilot restarted in mid-flight stops the run: $detail"
