#!/bin/bash
# keys.sh QUADSIM DOCS_DIR WORK_DIR
# The key tables of docs/scenarios.md, docs/controllers.md and docs/sitl.md are the fields' own
# (quadsim keys --check); a stale table is found and named, --update mends it, and a
# marker that names no table is bad input.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 docs=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$quadsim" keys --check "$docs/scenarios.md" "$docs/controllers.md" "$docs/sitl.md" ||
  fail "the docs' key tables differ from the fields: run quadsim keys --update docs/scenarios.md docs/controllers.md docs/sitl.md"
# A table edited by hand (a default changed) is stale.
sed 's/| `mass_kg` | kg | 0.468 |/| `mass_kg` | kg | 0.5 |/' "$docs/scenarios.md" > "$work/stale.md"
cmp -s "$docs/scenarios.md" "$work/stale.md" && fail "the edit did not change the copy"
err=$("$quadsim" keys --check "$work/stale.md" 2>&1)
[ $? = 1 ] || fail "a stale table should exit 1"
[ "$err" = "$work/stale.md: its key tables differ from the fields' (quadsim keys --update $work/stale.md)" ] ||
  fail "unexpected message: $err"
"$quadsim" keys --update "$work/stale.md" || fail "--update"
cmp -s "$docs/scenarios.md" "$work/stale.md" || fail "--update did not restore the table"
printf '<!-- keys: no such table -->\n<!-- /keys -->\n' > "$work/bad.md"
err=$("$quadsim" keys --check "$work/bad.md" 2>&1)
[ $? = 2 ] || fail "an unknown marker should exit 2"
[ "$err" = "no key table named 'no such table'" ] || fail "unexpected message: $err"
# Every key of the airframe is in its table, read from the same fields the reader uses.
"$quadsim" keys | grep -q '^| `motor.idle_throttle` | - | 0.05 | in \[0, 1) |' || fail "quadsim keys lacks the motor's keys"
echo "ok: the docs' key tables are the fields'"
