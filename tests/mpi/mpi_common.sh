# Sourced by the mpi_*.sh tests: arguments HFDEA HAVE_MPI MPIRUN SCENARIO
# WORKDIR, the skip (exit 77) without MPI or mpirun, the 2-rank launcher, a
# fresh work directory and fail=0.
hfdea=$1 have_mpi=$2 mpirun=$3 scenario=$4 work=$5
case "$have_mpi" in
  ON|on|1|TRUE|true) ;;
  *) echo "SKIP: hfdea was built without MPI (HFDEA_MPI=OFF or no MPI found)"; exit 77 ;;
esac
if [ -z "$mpirun" ] || ! command -v "$mpirun" >/dev/null 2>&1; then
  echo "SKIP: mpirun not found (install openmpi-bin to run this test)"; exit 77
fi
# Open MPI refuses root without this; more ranks than cores is fine here.
launch="$mpirun -np 2 --oversubscribe --allow-run-as-root"
rm -rf "$work" && mkdir -p "$work" || exit 1
fail=0
