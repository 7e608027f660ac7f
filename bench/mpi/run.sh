#!/bin/sh
# Speed-up of a sweep on 2 MPI ranks against the serial run, and the identity
# of sweep.csv.  From the top of the repository:
#   sh bench/mpi/run.sh [BUILD_DIR] [REPEAT]      (default build-bench, 3)
# Needs hfdea built with MPI (HFDEA_MPI=AUTO finds Debian's OpenMPI) and
# mpirun.  Wall times are of the whole command, the fastest of REPEAT runs.
set -e
build=${1:-build-bench}
repeat=${2:-3}
hfdea="$build/hfdea"
scenario=bench/mpi/sweep-bench.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
best_s=999999 best_p=999999
k=0
while [ "$k" -lt "$repeat" ]; do
  rm -rf "$work/serial" "$work/mpi"
  t0=$(now); "$hfdea" run "$scenario" -q -o "$work/serial"; t1=$(now)
  mpirun -np 2 --oversubscribe --allow-run-as-root "$hfdea" run "$scenario" -q -o "$work/mpi"
  t2=$(now)
  s=$(awk "BEGIN { print $t1 - $t0 }"); p=$(awk "BEGIN { print $t2 - $t1 }")
  echo "run $((k + 1)): serial $s s, 2 ranks $p s, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  best_s=$(awk "BEGIN { print ($s < $best_s) ? $s : $best_s }")
  best_p=$(awk "BEGIN { print ($p < $best_p) ? $p : $best_p }")
  cmp "$work/serial/sweep.csv" "$work/mpi/sweep.csv"
  k=$((k + 1))
done
echo "sweep.csv identical: yes ($(wc -l < "$work/serial/sweep.csv") lines)"
awk "BEGIN { printf \"fastest: serial %.3f s, 2 ranks %.3f s, speed-up %.2fx\\n\", $best_s, $best_p, $best_s / $best_p }"
