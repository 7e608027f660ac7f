/* MPI for the hfdea command: the program, not the library, starts and ends
 * MPI (the library shares sweep and frequency points over MPI_COMM_WORLD
 * only while its caller has MPI initialized, src/study/distribute.h).
 *
 * MPI_Init is called only when the environment shows that an MPI launcher
 * started the process, so a plain `hfdea run` never pays for it; MPI is
 * finalized when the program exits (also through exit()). */
#include "cli/cli.h"

#ifdef HFDEA_HAVE_MPI
#include <mpi.h>
#include <stdlib.h>

/* Environment variables that MPI launchers set in the processes they start
 * (Open MPI's mpirun, PMIx and PMI-based launchers such as MPICH's hydra). */
static const char *const launcher_vars_[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"};

static void finalize_at_exit(void) {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

int cli_parallel_begin(void) {
  int initialized = 0, launched = 0;
  MPI_Initialized(&initialized);
  for (size_t i = 0; i < sizeof launcher_vars_ / sizeof *launcher_vars_; i++)
    launched = launched || getenv(launcher_vars_[i]) != NULL;
  if (initialized || !launched) return 0;
  if (MPI_Init(NULL, NULL) != MPI_SUCCESS) return -1;
  atexit(finalize_at_exit);
  return 0;
}
#else
int cli_parallel_begin(void) { return 0; }
#endif
