# The library's in-memory results (include/hfdea/run.h): hfdea_run against
# the files of the same runs, runs that stop (pull-in, cancel), two runs on
# two threads.  Built into the ASan and valgrind builds like every test.
hfdea_add_test(api_run_memory SOURCES test_run_memory.c LABELS api
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
hfdea_add_test(api_run_stop SOURCES test_run_stop.c LABELS api
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
find_package(Threads REQUIRED)
target_link_libraries(api_run_stop PRIVATE Threads::Threads)
# Memcheck on the in-memory path (tables, the store, sub-runs, results):
# any error or leak fails.  Not under the sanitizer build.
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE AND NOT HFDEA_SANITIZE)
  add_test(NAME valgrind_api_run_memory
    COMMAND ${VALGRIND_EXECUTABLE} --error-exitcode=99 --leak-check=full --child-silent-after-fork=yes
            --errors-for-leak-kinds=definite,indirect,possible
            --show-leak-kinds=definite,indirect,possible --quiet
            --suppressions=${PROJECT_SOURCE_DIR}/tests/output/valgrind.supp
            $<TARGET_FILE:api_run_memory> ${CMAKE_CURRENT_BINARY_DIR}/work/valgrind_api_run_memory
            ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
  set_tests_properties(valgrind_api_run_memory PROPERTIES LABELS "api;valgrind")
endif()
