# bench_mg: the multigrid preconditioner prototype against KLU on the held
# fiber's static Jacobian (not a ctest test; tests/solver/test_mg verifies
# the prototype's pieces from the same sources).
add_executable(bench_mg bench_mg.c mg.c mg_layout.c mg_sparse.c mg_gmres.c
               ${PROJECT_SOURCE_DIR}/bench/linsol/klu_time.c)
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_mg solver)
target_include_directories(bench_mg PRIVATE ${KLU_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/bench/linsol)
target_compile_definitions(bench_mg PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/bench/peer/fiber1-held.yaml")
target_link_libraries(bench_mg PRIVATE hfdea ${KLU_LIBRARY} ${MATH_LIBRARY})
