# Helpers for the CLI tests (sourced). Each test prints what it checked and exits 1 with
# a reason on the first mismatch.

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# json_field FILE KEY: the value of a top-level scalar member of summary.json, which
# quadsim writes one member per line ("key": value,).
json_field() {
  sed -n "s/^  \"$2\": \(.*\)$/\1/p" "$1" | sed 's/,$//; s/^"\(.*\)"$/\1/' | head -n 1
}

# signal_once_writing SIGNAL WORK_DIR SETTLE_S CMD...: runs CMD in the background, sends
# it SIGNAL SETTLE_S seconds after it has started writing a telemetry file anywhere below
# WORK_DIR (the handlers are installed before that), and sets rc to its exit code.
signal_once_writing() {
  local signal=$1 work=$2 settle=$3
  shift 3
  "$@" &
  local pid=$!
  for _ in $(seq 1200); do
    [ -n "$(find "$work" -name '.telemetry*.partial' 2>/dev/null | head -n 1)" ] && break
    sleep 0.05
  done
  sleep "$settle"
  kill -"$signal" $pid
  wait $pid
  rc=$?
}

interrupt_once_writing() { signal_once_writing INT "$@"; }

# no_hidden_files DIR: fails if a half-written output (.NAME.PID.N.partial) is left in DIR.
no_hidden_files() {
  local left
  left=$(find "$1" -name '.*.partial' | head -n 3)
  [ -z "$left" ] || fail "half-written outputs left: $left"
}
