# bench_peer_hfdea: hfdea's side of the FEniCSx comparison (run.sh; not a ctest test).
add_executable(bench_peer_hfdea hfdea_fiber.c)
target_compile_definitions(bench_peer_hfdea PRIVATE
                           HFDEA_BENCH_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml")
# a bench sees the non-private headers of the floors it names (and below)
hfdea_floor_user(bench_peer_hfdea equilibrium)
target_link_libraries(bench_peer_hfdea PRIVATE hfdea ${MATH_LIBRARY})
