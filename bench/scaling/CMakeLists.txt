# bench_scaling: cost of one static Newton iteration against the problem size
# (not a ctest test).
add_executable(bench_scaling bench_scaling.c)
target_compile_definitions(bench_scaling PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_scaling equilibrium)
target_include_directories(bench_scaling PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(bench_scaling PRIVATE hfdea ${KLU_LIBRARY} ${MATH_LIBRARY})
