#!/bin/sh
# The peer comparison: fiber I's static staircase in hfdea and in FEniCSx
# (dolfinx 0.5, Debian's python3-dolfinx-real) on three matched meshes, then
# the table (compare.py).  Run from the top of the repository, as root (it
# installs dolfinx when missing).  Not part of CI or ctest.
#
#   sh bench/peer/run.sh [BUILD_DIR]          (default build-bench)
#   MESHES="2x20 4x80" REPEAT=3 sh bench/peer/run.sh
set -e
# Both codes on one core: hfdea is single-threaded; a threaded BLAS under
# MUMPS would only oversubscribe the shared cores.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
build=${1:-build-bench}
meshes=${MESHES:-"2x20 4x80 8x320"}
repeat=${REPEAT:-2}
# FEniCSx as a competent user runs it: with an optimized BLAS under MUMPS
# (Debian's default libblas3 is the reference BLAS; OpenBLAS, one thread
# here, made the 16x344 clamped solve 1.5x faster)
if ! /usr/bin/python3 -c "import dolfinx" >/dev/null 2>&1 ||
   ! [ -e /usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3 ]; then
  apt-get update && apt-get install -y --no-install-recommends python3-dolfinx-real libopenblas0-pthread
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j2 --target bench_peer_hfdea >/dev/null
out="$build/peer"
mkdir -p "$out"
# FFCx compiles the forms on first use and caches them: a tiny run warms the
# cache, so the setup times below are those of a user's second run (jit_s
# shows what compilation still cost).
/usr/bin/python3 bench/peer/fenicsx_fiber.py 1 2 >/dev/null 2>&1 || true
# The two codes alternate, mesh by mesh and round by round, so that a change
# of load on a shared machine hits both; compare.py keeps the fastest run.
: > "$out/hfdea.txt"
: > "$out/fenicsx.txt"
k=0
while [ "$k" -lt "$repeat" ]; do
  for m in $meshes; do
    "$build/bench/peer/bench_peer_hfdea" --mesh "$m" >> "$out/hfdea.txt"
    /usr/bin/python3 bench/peer/fenicsx_fiber.py "${m%x*}" "${m#*x}" 2>/dev/null \
      | grep '^code=' >> "$out/fenicsx.txt"
  done
  k=$((k + 1))
done
# The reference of disc.error: FEniCSx once on a mesh twice as fine in both
# directions as the finest matched one (REFERENCE= to skip it).
reference=${REFERENCE-"16x640"}
if [ -n "$reference" ]; then
  /usr/bin/python3 bench/peer/fenicsx_fiber.py "${reference%x*}" "${reference#*x}" 2>/dev/null \
    | grep '^code=' | sed 's/^code=fenicsx/code=reference/' >> "$out/fenicsx.txt"
fi
echo "machine: $(getconf _NPROCESSORS_ONLN) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 bench/peer/compare.py "$out/hfdea.txt" "$out/fenicsx.txt"
