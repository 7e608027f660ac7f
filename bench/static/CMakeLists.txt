# bench_static: static staircase of fiber I on several meshes (not a ctest test).
add_executable(bench_static bench_static.c)
target_compile_definitions(bench_static PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_static equilibrium)
target_include_directories(bench_static PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(bench_static PRIVATE hfdea ${KLU_LIBRARY} ${MATH_LIBRARY})
