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
