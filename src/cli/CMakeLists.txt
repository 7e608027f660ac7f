# cli: the hfdea command, the top floor (it may use every floor's non-private
# headers, and is the one place that starts and ends MPI).
add_executable(hfdea_cli check_command.c commands.c fit_command.c fit_dielectric_command.c help.c
               main.c parallel.c)
# build/hfdea, where the README and scripts run it
set_target_properties(hfdea_cli PROPERTIES OUTPUT_NAME hfdea
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
hfdea_floor_farm(${PROJECT_BINARY_DIR}/floors/cli cli check fit study scenario output core)
target_include_directories(hfdea_cli PRIVATE ${PROJECT_BINARY_DIR}/floors/cli
                           ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hfdea_cli PRIVATE HFDEA_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(hfdea_cli PRIVATE hfdea)
if(HFDEA_HAVE_MPI)
  target_compile_definitions(hfdea_cli PRIVATE HFDEA_HAVE_MPI=1)
  target_link_libraries(hfdea_cli PRIVATE MPI::MPI_C)
endif()
