# bench_frequency: a 100-frequency small-signal sweep against one time-domain
# frequency point of fiber I (not a ctest test).
add_executable(bench_frequency bench_frequency.c)
target_compile_definitions(bench_frequency PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-frequency.yaml")
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_frequency check)
target_link_libraries(bench_frequency PRIVATE hfdea ${MATH_LIBRARY})
