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

# interrupt_once_writing WORK_DIR SETTLE_S CMD...: runs CMD in the background, sends it
# SIGINT SETTLE_S seconds after it has started writing WORK_DIR/telemetry.csv (the
# handler is installed before that), and sets rc to its exit code.
interrupt_once_writing() {
  local work=$1 settle=$2
  shift 2
  "$@" &
  local pid=$!
  for _ in $(seq 400); do
    ls "$work"/.telemetry.csv.*partial > /dev/null 2>&1 && break
    sleep 0.05
  done
  sleep "$settle"
  kill -INT $pid
  wait $pid
  rc=$?
}
