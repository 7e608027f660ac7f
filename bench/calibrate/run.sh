#!/bin/sh
# Wall time and evaluations per second of the paper's calibration (fiber I's
# permittivity from its measured 2 kV point, scenarios/fiber1-calibrate.yaml)
# on the axisymmetric (4 x 8 mesh) and long-fiber models, timed with
# farm-bench (the whole process, median of 5 runs).  From the top of the
# repository:
#   sh bench/calibrate/run.sh [BUILD_DIR]      (default build)
# The evaluations of a fit run one after the other today: --jobs awaits the
# points engine of the design studies (src/study/points.h), so there is no
# parallel row yet.
set -e
build=${1:-build}
hfdea="$(cd "$build" && pwd)/hfdea"
scenario=scenarios/fiber1-calibrate.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
one() { # NAME, then the --set/--unset options of the model
  name=$1
  shift
  "$hfdea" run "$scenario" -q -o "$work/$name" "$@"
  ev=$(awk -F'[:,]' '/^    "evaluations":/ { print $2 + 0; exit }' "$work/$name/summary.json")
  farm-bench -n 5 -- "$hfdea" run "$scenario" -q --force -o "$work/$name" "$@" > "$work/$name.txt"
  wall=$(awk '/^A wall s/ { print $5; exit }' "$work/$name.txt")
  cat "$work/$name.txt"
  awk "BEGIN { printf \"%s: %d evaluations, median wall %.3f s, %.1f evaluations/s\\n\", \"$name\", $ev, $wall, $ev / $wall }"
}
one axisymmetric
one long-fiber --set model=long-fiber --unset mesh.axial_elements
