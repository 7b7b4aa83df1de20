#!/bin/bash
# bad_input.sh QUADSIM DATA_DIR CASE [SUBCOMMAND]
# Looks CASE up in DATA_DIR/expected.txt (file <TAB> exit code <TAB> message), runs
# `quadsim SUBCOMMAND CASE` (run, or e.g. sweep) from DATA_DIR, and checks the exit code,
# that stderr is exactly one line, that it contains the message, and that nothing was
# written.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 data=$2 case=$3 subcommand=${4:-run}
row=$(awk -F '\t' -v c="$case" '$1 == c { print; exit }' "$data/expected.txt")
[ -n "$row" ] || fail "$case is not in expected.txt"
expect_rc=$(printf '%s' "$row" | cut -f 2)
expect_message=$(printf '%s' "$row" | cut -f 3-)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$data" || fail "no $data"
stderr=$("$quadsim" "$subcommand" "$case" --out "$out/run" 2>&1 >/dev/null)
rc=$?
[ "$rc" = "$expect_rc" ] || fail "exit code $rc, expected $expect_rc (stderr: $stderr)"
[ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ] || fail "expected one line on stderr, got: $stderr"
case $stderr in
  *"$expect_message"*) ;;
  *) fail "stderr '$stderr' does not contain '$expect_message'" ;;
esac
[ ! -e "$out/run" ] || fail "bad input must not write outputs"
echo "ok: $stderr"
