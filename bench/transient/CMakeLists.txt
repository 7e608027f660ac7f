# bench_transient: transient staircase of fiber I on several meshes (not a ctest test).
add_executable(bench_transient bench_transient.c)
target_include_directories(bench_transient PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/tests ${KLU_INCLUDE_DIR})
target_compile_definitions(bench_transient PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
target_link_libraries(bench_transient PRIVATE hfdea ${MATH_LIBRARY})
