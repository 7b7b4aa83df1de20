#!/bin/bash
# mpi.sh QUADSIM QUADSIM_MPI DATA_DIR SCENARIOS WORK_DIR
# `mpirun -n 3 quadsim-mpi sweep` (ranks oversubscribing the cores, as root in CI) writes
# the bytes of `quadsim sweep -j 1`, its dispatch log names every sample once, and a bad
# spec gets its one message and exit 2 from every rank; `quadsim-mpi check` prints the
# table of `quadsim check`, with the same JUnit verdicts and exit code.
set -u
source "$(dirname "$0")/common.sh"
quadsim=$1 mpi=$2 data=$3 scenarios=$4 work=$5
spec=$data/sweeps/hover_small.yaml
rm -rf "$work" && mkdir -p "$work"
mpirun=(mpirun --allow-run-as-root --oversubscribe -n 3)

"$quadsim" sweep "$spec" -j 1 -o "$work/j1" -q --no-plots || fail "sweep -j 1 exit $?"
"${mpirun[@]}" "$mpi" sweep "$spec" -o "$work/mpi" -q --no-plots || fail "mpirun -n 3 exit $?"
for f in samples.csv summary.json report.md junit.xml; do
  cmp "$work/j1/$f" "$work/mpi/$f" || fail "$f differs between -j 1 and mpirun -n 3"
done
[ "$(cut -d' ' -f2 "$work/mpi/dispatch.log" | sort -n | uniq | wc -l)" = 12 ] || fail "dispatch.log: not 12 samples"
[ "$(wc -l < "$work/mpi/dispatch.log")" = 12 ] || fail "dispatch.log: a sample handed out twice"
echo "ok: mpirun -n 3 gives the bytes of -j 1; ranks used: $(cut -d' ' -f5 "$work/mpi/dispatch.log" | sort -u | tr '\n' ' ')"

stderr=$("${mpirun[@]}" "$mpi" sweep "$data/bad_sweeps/negative_std.yaml" -o "$work/bad" -q 2>&1 >/dev/null)
rc=$?
[ "$rc" = 2 ] || fail "bad spec: exit $rc, expected 2"
case $stderr in *"negative_std.yaml:4:56: 'vary[0].normal.std' must be >= 0 (got -0.01)"*) ;; *) fail "bad spec: $stderr" ;; esac
[ ! -e "$work/bad" ] || fail "a bad spec wrote outputs"
echo "ok: a bad spec is refused under mpirun"

"$quadsim" check "$scenarios" -j 2 --junit "$work/check.xml" > "$work/check.txt"
check_rc=$?
"${mpirun[@]}" "$mpi" check "$scenarios" --junit "$work/mpi_check.xml" > "$work/mpi_check.txt"
rc=$?
[ "$rc" = "$check_rc" ] || fail "quadsim-mpi check exit $rc, quadsim check $check_rc"
diff "$work/check.txt" "$work/mpi_check.txt" || fail "the tables differ"
verdicts() { sed 's/ time="[^"]*"//g' "$1"; }
diff <(verdicts "$work/check.xml") <(verdicts "$work/mpi_check.xml") || fail "the JUnit verdicts differ"
echo "ok: quadsim-mpi check prints quadsim check's table ($(tail -n 1 "$work/check.txt"))"

# SIGTERM to the ranks, as Slurm's scancel and a Kubernetes eviction send it to every
# process of the job (and SIGHUP, as a closed session does): no more samples are handed
# out, those running stop at their tick, and rank 0 writes the samples done, marked
# incomplete; every rank exits 128 + the signal, and so does mpirun. (SIGTERM to mpirun
# alone is passed on to the ranks the same way, but mpirun then exits 1 of its own.)
for signal in TERM HUP; do
  expected=$([ $signal = TERM ] && echo 143 || echo 129)
  out=$work/stop_$signal
  "${mpirun[@]}" "$mpi" sweep "$spec" --samples 400 -o "$out" -q --no-plots --telemetry &
  pid=$!
  for _ in $(seq 1200); do
    [ "$(ls "$out/samples" 2>/dev/null | wc -l)" -ge 6 ] && break
    sleep 0.05
  done
  pkill -$signal -P $pid -x quadsim-mpi
  wait $pid
  rc=$?
  [ "$rc" = "$expected" ] || fail "SIG$signal to the ranks: mpirun exit $rc, expected $expected"
  grep -q '"complete": false' "$out/summary.json" || fail "SIG$signal: summary.json not marked incomplete"
  [ -z "$(find "$out" -name '.*.partial')" ] || fail "SIG$signal: half-written outputs left"
  rows=$(($(wc -l < "$out/samples.csv") - 1))
  echo "ok: SIG$signal to the ranks after $rows of 4800 samples: exit $expected, complete outputs of the samples done"
done
