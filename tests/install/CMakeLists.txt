# cmake --install, then a program outside the tree links libhfdea through the
# CMake package and through pkg-config.  Not under the sanitizer build (the
# consumer would need the sanitizer runtime).
if(HFDEA_SANITIZE)
  return()
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
          -DPYTHON=${HFDEA_PYTHON} -DPYTHON_DIR=${HFDEA_PYTHON_INSTALL_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install)
