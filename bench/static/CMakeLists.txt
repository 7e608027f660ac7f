# bench_static: static staircase of fiber I on several meshes (not a ctest test).
add_executable(bench_static bench_static.c)
target_include_directories(bench_static PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/tests ${KLU_INCLUDE_DIR})
target_compile_definitions(bench_static PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
target_link_libraries(bench_static PRIVATE hfdea ${KLU_LIBRARY} ${MATH_LIBRARY})
