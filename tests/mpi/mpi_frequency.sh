#!/bin/sh
# usage: mpi_frequency.sh HFDEA HAVE_MPI MPIRUN SCENARIO WORKDIR
# A frequency response (both methods) run by `mpirun -np 2` against the serial
# run: bode.csv identical byte for byte.  Skipped (77) without MPI or mpirun.
. "$(dirname "$0")/mpi_common.sh"
"$hfdea" run "$scenario" -q -o "$work/serial"; s_rc=$?
$launch "$hfdea" run "$scenario" -q -o "$work/mpi"; p_rc=$?
echo "serial exit $s_rc, 2 ranks exit $p_rc"
[ "$s_rc" -eq 0 ] && [ "$p_rc" -eq 0 ] || fail=1
cmp "$work/serial/bode.csv" "$work/mpi/bode.csv" || fail=1
rows=$(($(wc -l < "$work/mpi/bode.csv") - 1))
echo "bode.csv: $rows rows"
[ "$rows" -gt 0 ] || fail=1
[ "$fail" -eq 0 ] && echo "PASS: 2 ranks gave the serial bode.csv" || echo "FAIL"
exit $fail
