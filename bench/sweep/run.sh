#!/bin/sh
# Speed-up of a sweep's worker pool: `hfdea run --jobs 2` against `--jobs 1`
# on the 12-point sweep of bench/mpi/sweep-bench.yaml (8 x 160 mesh), timed
# by bench/paired.sh with the runs paired (A B A B ...: the ratio is taken pair by
# pair, so a machine whose speed drifts still gives a fair ratio), then the
# identity of points.csv and sweep.csv between the two.  From the top of the
# repository:
#   sh bench/sweep/run.sh [BUILD_DIR] [RUNS]      (default build-bench, 3)
# Quote the median of the A/B ratio; its spread says how noisy the machine was.
set -e
build=${1:-build-bench}
runs=${2:-3}
hfdea="$build/hfdea"
scenario=bench/mpi/sweep-bench.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sh "$(dirname "$0")/../paired.sh" "$runs" "$hfdea run $scenario -q --force --jobs 2 -o $work/two" \
  "$hfdea run $scenario -q --force --jobs 1 -o $work/one"
cmp "$work/one/points.csv" "$work/two/points.csv"
cmp "$work/one/sweep.csv" "$work/two/sweep.csv"
echo "points.csv and sweep.csv identical for --jobs 1 and --jobs 2"
