# bench_transient: transient staircase of fiber I on several meshes (not a ctest test).
add_executable(bench_transient bench_transient.c)
target_compile_definitions(bench_transient PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_transient equilibrium output)
target_link_libraries(bench_transient PRIVATE hfdea ${MATH_LIBRARY})
