#!/bin/sh
# usage: mpi_sweep.sh HFDEA HAVE_MPI MPIRUN SCENARIO WORKDIR
. "$(dirname "$0")/mpi_common.sh"

# One process, a pool of 2 worker processes and 2 MPI ranks give the same
# sweep: points.csv, sweep.csv and every point's steady.csv byte for byte.
"$hfdea" run "$scenario" -q --jobs 1 -o "$work/serial"; s_rc=$?
"$hfdea" run "$scenario" -q --jobs 2 -o "$work/pool"; j_rc=$?
$launch "$hfdea" run "$scenario" -q -o "$work/mpi"; p_rc=$?
echo "serial exit $s_rc, --jobs 2 exit $j_rc, 2 ranks exit $p_rc"
[ "$s_rc" -eq 0 ] && [ "$j_rc" -eq 0 ] && [ "$p_rc" -eq 0 ] || fail=1
for other in pool mpi; do
  cmp "$work/serial/points.csv" "$work/$other/points.csv" || fail=1
  cmp "$work/serial/sweep.csv" "$work/$other/sweep.csv" || fail=1
  for d in "$work"/serial/sweep-*; do
    cmp "$d/steady.csv" "$work/$other/$(basename "$d")/steady.csv" || fail=1
  done
done
# rank 0 lists every point folder, also those rank 1 wrote, in the manifest;
# a second 2-rank run into the same directory cleans it first (rank 1 waits)
n_listed=$(grep -c '^run sweep-' "$work/mpi/.hfdea-manifest")
[ "$n_listed" -eq 6 ] || { echo "manifest lists $n_listed point folders"; fail=1; }
$launch "$hfdea" run "$scenario" -q -o "$work/mpi"; p_rc=$?
[ "$p_rc" -eq 0 ] || fail=1
cmp "$work/serial/points.csv" "$work/mpi/points.csv" || fail=1
n_serial=$(ls -d "$work"/serial/sweep-* | wc -l)
n_mpi=$(ls -d "$work"/mpi/sweep-* | wc -l)
[ "$n_serial" -eq 6 ] && [ "$n_mpi" -eq 6 ] || { echo "points: $n_serial serial, $n_mpi mpi"; fail=1; }

# sweep-pullin.yaml pulls in at its third point (run by rank 0 of 2; rank 1
# runs the second and fourth): the pull-in is that point's outcome, the sweep
# goes on and ends with exit 0, the same points.csv in every mode, and the
# statuses ok, ok, pullin, ok.
bad=$(dirname "$scenario")/sweep-pullin.yaml
"$hfdea" run "$bad" -q --jobs 1 -o "$work/serial-bad"; s_rc=$?
"$hfdea" run "$bad" -q --jobs 2 -o "$work/pool-bad"; j_rc=$?
$launch "$hfdea" run "$bad" -q -o "$work/mpi-bad"; p_rc=$?
echo "sweep with a pull-in: serial exit $s_rc, --jobs 2 exit $j_rc, 2 ranks exit $p_rc"
[ "$s_rc" -eq 0 ] && [ "$j_rc" -eq 0 ] && [ "$p_rc" -eq 0 ] || fail=1
cmp "$work/serial-bad/points.csv" "$work/pool-bad/points.csv" || fail=1
cmp "$work/serial-bad/points.csv" "$work/mpi-bad/points.csv" || fail=1
cmp "$work/serial-bad/sweep.csv" "$work/mpi-bad/sweep.csv" || fail=1
statuses=$(cut -d, -f3 "$work/serial-bad/points.csv" | tr '\n' ' ')
[ "$statuses" = "status ok ok pullin ok " ] || { echo "statuses: $statuses"; fail=1; }

[ "$fail" -eq 0 ] && echo "PASS: --jobs 2 and 2 ranks gave the serial points.csv and sweep.csv" \
  || echo "FAIL"
exit $fail
