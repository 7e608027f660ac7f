# Tests mirror the source folders; each folder's CMakeLists.txt adds its own.
# hfdea_add_test(NAME SOURCES... [LABELS ...] [ARGS ...]) builds one test
# program against libhfdea (and its private headers) and registers it with
# ctest; the program's first argument is its work directory.
function(hfdea_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src
                             ${PROJECT_SOURCE_DIR}/tests ${KLU_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE hfdea ${MATH_LIBRARY})
  # the first argument is the test's work directory (tests/workdir.h): a
  # fresh one under the build tree, so nothing a test writes can land elsewhere
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)
  add_test(NAME ${name} COMMAND ${name} ${workdir} ${T_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(HFDEA_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
endfunction()

# One folder per source folder it tests (core .. cli), then the folders that
# test across floors (physics: analytic, energy, transient, frequency; the
# command's behaviour: robustness; the installed package; MPI; valgrind).
set(HFDEA_TEST_DIRS core inverse mesh material fem model solver output vtk scenario study check fit cli api
    analytic energy transient frequency robustness install mpi valgrind)
foreach(dir ${HFDEA_TEST_DIRS})
  add_subdirectory(${dir})
endforeach()
