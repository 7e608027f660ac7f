#!/bin/sh
# The cost per time step of issue 19's internal variables and of the
# rate-dependent pull-in's detection (bench/README.md, "Physics").
#   sh bench/physics/run.sh HFDEA [OUT]
# HFDEA: the hfdea executable (a Release build); OUT: scratch directory
# (default /tmp/hfdea-bench-physics).  Each case runs once and prints its
# whole-process CPU seconds (GNU time), the integrator's steps
# (summary.json) and their ratio; time each case repeatedly, paired against
# another build, to quote numbers.
set -eu
HFDEA=$1
OUT=${2:-/tmp/hfdea-bench-physics}
HERE=$(dirname "$0")
mkdir -p "$OUT"
DEBYE='material.dielectric_relaxation=[{delta_permittivity: 1.2, relaxation_time: 1 ms}, {delta_permittivity: 0.5, relaxation_time: 10 ms}]'

one() { # name scenario [hfdea run arguments...]
  name=$1 file=$2
  shift 2
  /usr/bin/time -o "$OUT/$name.time" -f '%U %S' "$HFDEA" run "$HERE/$file" -o "$OUT/$name" \
    --quiet --force "$@" >/dev/null 2>&1 || true # the pull-in exits 3
  cpu=$(tail -n 1 "$OUT/$name.time" | awk '{print $1 + $2}')
  steps=$(sed -n 's/.*"steps": \([0-9]*\).*/\1/p' "$OUT/$name/summary.json" | head -n 1)
  awk -v n="$name" -v c="$cpu" -v s="$steps" \
    'BEGIN { printf "%-14s cpu %6.2f s  steps %6d  %7.1f us/step\n", n, c, s, 1e6 * c / s }'
}

one elastic fiber1-elastic.yaml
one debye-2 fiber1-elastic.yaml --set "$DEBYE"
one core-line fiber1-elastic.yaml --set electrodes.core_conductivity=0.5S/m
one both-lines fiber1-elastic.yaml --set electrodes.core_conductivity=0.5S/m \
  --set electrodes.outer_sheet_resistance=10kohm
one ramp-below ramp-pullin.yaml --set protocol.max=460V
one ramp-pullin ramp-pullin.yaml # exit 3: the pull-in
