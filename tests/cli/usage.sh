#!/bin/bash
# usage.sh QUADSIM WORK_DIR
# --help on the program and each subcommand names every option; usage errors and an
# unwritable output are bad input (exit code 2).
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 work=$2
scenario=$(dirname "$0")/../../assets/scenarios/hover.yaml
help_has() {
  local text
  text=$("$quadsim" $1 --help) || fail "'$1 --help' failed"
  shift
  for word in "$@"; do
    case $text in *"$word"*) ;; *) fail "--help lacks $word" ;; esac
  done
}
help_has "" run check
help_has run --out --backend --controller --seed --quiet "Exit codes"
help_has check --jobs --junit --out --quiet "Exit codes"
help_has gallery DIR "Exit codes"
err=$("$quadsim" gallery /proc/quadsim-cannot-write 2>&1)
[ $? = 2 ] || fail "an unwritable gallery directory should exit 2"
case $err in *"/proc/quadsim-cannot-write"*) ;; *) fail "the message should name the directory: $err" ;; esac
"$quadsim" > /dev/null 2>&1; [ $? = 2 ] || fail "no subcommand should exit 2"
"$quadsim" run "$scenario" --backend ode > /dev/null 2>&1; [ $? = 2 ] || fail "--backend ode should exit 2"
"$quadsim" check "$scenario" -j 0 > /dev/null 2>&1; [ $? = 2 ] || fail "-j 0 should exit 2"
err=$("$quadsim" run "$scenario" --quiet --out /proc/quadsim-cannot-write 2>&1)
[ $? = 2 ] || fail "an unwritable --out should exit 2"
case $err in *"/proc/quadsim-cannot-write"*) ;; *) fail "the message should name the directory: $err" ;; esac
err=$("$quadsim" check "$(dirname "$0")/../data/bad" 2>&1 > /dev/null)
[ $? = 2 ] || fail "check on the bad corpus should exit 2"
[ "$(printf '%s\n' "$err" | wc -l)" -ge 15 ] || fail "check should report every bad file"
"$quadsim" run "$scenario" --quiet --out "$work/override" --backend analytical --controller fuzzy --seed 5 ||
  fail "the overridden hover should pass"
for pair in backend=analytical controller=fuzzy seed=5; do
  [ "$(json_field "$work/override/summary.json" "${pair%=*}")" = "${pair#*=}" ] || fail "summary.json lacks $pair"
done
echo "ok: help, usage errors, unwritable outputs and command-line overrides"
