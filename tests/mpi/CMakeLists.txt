# A sweep run by `mpirun -np 2 hfdea run` and with --jobs 2 against the same
# sweep run in one process (and again into the same directory: rank 0 cleans
# it, its manifest lists the point folders of both ranks): points.csv,
# sweep.csv and every point's steady.csv must be identical byte for byte, also
# for a sweep whose third point pulls in (exit 0, that point's status pullin).  Skipped (exit 77) when hfdea is built without
# MPI or mpirun is not installed.
find_program(HFDEA_MPIRUN NAMES mpirun mpiexec)
if(NOT HFDEA_MPIRUN)
  set(HFDEA_MPIRUN "")
endif()
add_test(NAME mpi_sweep
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh $<TARGET_FILE:hfdea_cli>
          "${HFDEA_HAVE_MPI}" "${HFDEA_MPIRUN}"
          ${CMAKE_CURRENT_SOURCE_DIR}/sweep.yaml ${CMAKE_CURRENT_BINARY_DIR}/work)
# The frequency points of a frequency response (both methods), likewise.
add_test(NAME mpi_frequency
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_frequency.sh $<TARGET_FILE:hfdea_cli>
          "${HFDEA_HAVE_MPI}" "${HFDEA_MPIRUN}"
          ${PROJECT_SOURCE_DIR}/tests/scenarios/fiber1-frequency.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/work-frequency)
set_tests_properties(mpi_sweep mpi_frequency PROPERTIES LABELS "mpi" SKIP_RETURN_CODE 77)
if(HFDEA_SANITIZE)
  # Open MPI's own start-up allocations are reported as leaks; hfdea's are not
  # (every other test runs LeakSanitizer on the same code).
  set_tests_properties(mpi_sweep mpi_frequency PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
