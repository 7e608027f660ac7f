#!/bin/sh
# Wall time and evaluations per second of the paper's calibration (fiber I's
# permittivity from its measured 2 kV point, scenarios/fiber1-calibrate.yaml)
# on the axisymmetric (4 x 8 mesh) and long-fiber models, and of a
# two-parameter fit (bench/calibrate/fiber12-joint.yaml: eps_r and C10 from
# both fibers), each with --jobs 2 paired against --jobs 1 by bench/paired.sh (the
# whole process, median of 5 pairs).  From the top of the repository:
#   sh bench/calibrate/run.sh [BUILD_DIR]      (default build)
set -e
build=${1:-build}
hfdea="$(cd "$build" && pwd)/hfdea"
paired="$(cd "$(dirname "$0")/.." && pwd)/paired.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
one() { # NAME SCENARIO, then the --set/--unset options of the model
  name=$1 scenario=$2
  shift 2
  "$hfdea" run "$scenario" -q -o "$work/$name" "$@"
  ev=$(awk -F'[:,]' '/^    "evaluations":/ { print $2 + 0; exit }' "$work/$name/summary.json")
  sh "$paired" 5 "$hfdea run $scenario -q --force -o $work/$name-2 --jobs 2 $*" \
    "$hfdea run $scenario -q --force -o $work/$name-1 --jobs 1 $*" > "$work/$name.txt"
  w1=$(awk '/^B wall s/ { print $5; exit }' "$work/$name.txt")
  c1=$(awk '/^B cpu s/ { print $5; exit }' "$work/$name.txt")
  w2=$(awk '/^A wall s/ { print $5; exit }' "$work/$name.txt")
  c2=$(awk '/^A cpu s/ { print $5; exit }' "$work/$name.txt")
  ratio=$(awk '/^A\/B wall/ { print $4; exit }' "$work/$name.txt")
  head -1 "$work/$name.txt"
  awk "BEGIN { printf \"%s: %d evaluations; --jobs 1 wall %.3f s (cpu %.3f s), %.1f evaluations/s; --jobs 2 wall %.3f s (cpu %.3f s), %.1f evaluations/s; paired wall ratio jobs2/jobs1 %s\\n\", \"$name\", $ev, $w1, $c1, $ev / $w1, $w2, $c2, $ev / $w2, \"$ratio\" }"
}
one fiber1-axisymmetric scenarios/fiber1-calibrate.yaml
one fiber1-long-fiber scenarios/fiber1-calibrate.yaml --set model=long-fiber --unset mesh.axial_elements
one joint-axisymmetric bench/calibrate/fiber12-joint.yaml
one joint-long-fiber bench/calibrate/fiber12-joint.yaml --set model=long-fiber --unset mesh.axial_elements
