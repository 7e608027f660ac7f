# bench_linsol: sparse direct solvers on the static Jacobian (not a ctest test).
find_library(UMFPACK_LIBRARY umfpack)
find_library(CHOLMOD_LIBRARY cholmod)
if(UMFPACK_LIBRARY AND CHOLMOD_LIBRARY)
  add_executable(bench_linsol bench_linsol.c klu_time.c)
  # a bench sees the non-private headers of the floors it names (and below)
  hfdea_floor_user(bench_linsol model)
  target_include_directories(bench_linsol PRIVATE ${KLU_INCLUDE_DIR})
  target_compile_definitions(bench_linsol PRIVATE
                             HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/bench/peer/fiber1-held.yaml")
  target_link_libraries(bench_linsol PRIVATE hfdea ${UMFPACK_LIBRARY} ${CHOLMOD_LIBRARY}
                        ${KLU_LIBRARY} ${MATH_LIBRARY})
endif()
