# bench_peer_hfdea: hfdea's side of the FEniCSx comparison (run.sh; not a ctest test).
add_executable(bench_peer_hfdea hfdea_fiber.c)
target_include_directories(bench_peer_hfdea PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(bench_peer_hfdea PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
target_link_libraries(bench_peer_hfdea PRIVATE hfdea ${MATH_LIBRARY})
