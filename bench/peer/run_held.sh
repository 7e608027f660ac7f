#!/bin/sh
# The issue-16 peer comparison: fiber I held at 12.48 % prestretch
# (fiber1-held.yaml: er 4.7, kappa 1e4 mu0, 0 to 2 kV in 250 V steps) in
# three cases -- sliding ends, clamped ends, clamped ends with the outer
# electrode on [0.2, 0.8] of the length -- on four meshes (~5k, 20k, 75k,
# 290k unknowns), in hfdea (`hfdea run`, the whole process) and in FEniCSx
# (fenicsx_fiber.py --held, its solve time).  Then compare_held.py prints
# the table.  Run from the top of the repository, as root (it installs
# dolfinx when missing).  Not part of CI or ctest.
#
#   sh bench/peer/run_held.sh [BUILD_DIR]           (default build-bench; BUILD_TYPE=Release)
#   MESHES="4x86 8x172" CASES="sliding" sh bench/peer/run_held.sh
#   REPEAT=3 sh bench/peer/run_held.sh   (A B A B ...: each code REPEAT times per
#                                         mesh, in turn; the table gives medians)
set -e
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
build=${1:-build-bench}
meshes=${MESHES:-"4x86 8x172 16x344 32x688"}
cases=${CASES:-"sliding clamped partial"}
repeat=${REPEAT:-1}
# FEniCSx as a competent user runs it: with an optimized BLAS under MUMPS
# (Debian's default libblas3 is the reference BLAS; OpenBLAS, one thread
# here, made the 16x344 clamped solve 1.5x faster)
if ! /usr/bin/python3 -c "import dolfinx" >/dev/null 2>&1 ||
   ! [ -e /usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3 ]; then
  apt-get update && apt-get install -y --no-install-recommends python3-dolfinx-real libopenblas0-pthread
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build" -j2 --target hfdea_cli >/dev/null
out="$build/peer-held"
mkdir -p "$out"
/usr/bin/python3 bench/peer/fenicsx_fiber.py 1 2 --held 1.1 >/dev/null 2>&1 || true # FFCx cache
: > "$out/runs.txt"
for c in $cases; do
  case $c in
    sliding) hset=""; fset="" ;;
    clamped) hset="--set ends.top=clamped --set ends.bottom=clamped"; fset="--ends clamped" ;;
    partial) hset="--set ends.top=clamped --set ends.bottom=clamped --set electrodes.outer_coverage=[0.2,0.8]"
             fset="--ends clamped --coverage 0.2 0.8" ;;
  esac
  for m in $meshes; do
   for rep in $(seq "$repeat"); do
    nr=${m%x*}
    nz=${m#*x}
    # hfdea: the whole process, its outputs in a fresh directory
    rm -rf "$out/run"
    t=$( { /usr/bin/time -f "%e %M" "$build/hfdea" run bench/peer/fiber1-held.yaml -o "$out/run" \
           --quiet --set mesh.radial_elements="$nr" --set mesh.axial_elements="$nz" $hset \
           >/dev/null; } 2>&1 | tail -1)
    /usr/bin/python3 - "$out/run" "$c" "$m" "$t" >> "$out/runs.txt" <<'PY'
import csv, json, sys
d, case, mesh, t = sys.argv[1:]
rows = list(csv.DictReader(open(d + "/steady.csv")))
s = json.load(open(d + "/summary.json"))["solver"]
print("code=hfdea case=%s mesh=%s dofs=%s newton=%s wall_s=%s peak_kb=%s inner=%s outer=%s "
      "blocked=%s" % (case, mesh, s["unknowns"], s["newton_iterations"], t.split()[0],
                      t.split()[1], rows[-1]["inner_radial_strain"],
                      rows[-1]["outer_radial_strain"], rows[-1]["blocked_force_N"]))
PY
    line=$( { /usr/bin/time -f "peak_kb=%M" /usr/bin/python3 bench/peer/fenicsx_fiber.py "$nr" "$nz" \
              --held 1.1248 --eps-r 4.7 --kappa 1e4 $fset 2>&1; } | grep -E '^code=|^peak_kb=' | tr '\n' ' ')
    echo "$line case=$c load=$(cut -d' ' -f1 /proc/loadavg)" >> "$out/runs.txt"
   done
  done
done
echo "machine: $(getconf _NPROCESSORS_ONLN) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 bench/peer/compare_held.py "$out/runs.txt"
