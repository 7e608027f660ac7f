# Install hfdea into a scratch prefix, then build and run a consumer program
# twice: through the CMake package (find_package(hfdea)) and through
# pkg-config.  Arguments: BUILD_DIR, SOURCE_DIR, WORK_DIR, SCENARIO.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/consumer)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
configure_file(${SOURCE_DIR}/CMakeLists.txt.consumer ${WORK_DIR}/consumer/CMakeLists.txt COPYONLY)
configure_file(${SOURCE_DIR}/consumer.c ${WORK_DIR}/consumer/consumer.c COPYONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/consumer -B ${WORK_DIR}/consumer/build
                        -DCMAKE_PREFIX_PATH=${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "configuring the consumer with find_package(hfdea) failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer/build RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "building the consumer against hfdea::hfdea failed:\n${out}")
endif()
execute_process(COMMAND ${WORK_DIR}/consumer/build/consumer ${SCENARIO} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
if(rc OR NOT out MATCHES "load rc 0, name fiber1-staircase")
  message(FATAL_ERROR "the CMake-linked consumer failed: ${out}")
endif()
message(STATUS "find_package(hfdea): ${out}")
# pkg-config
find_program(PKG_CONFIG pkg-config REQUIRED)
find_program(CC NAMES cc gcc REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
file(GLOB pc_dirs ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
string(REPLACE ";" ":" pc_path "${pc_dirs}")
set(ENV{PKG_CONFIG_PATH} "${pc_path}")
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs --static hfdea OUTPUT_VARIABLE flags
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc)
  message(FATAL_ERROR "pkg-config does not find hfdea in ${pc_path}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CC} ${SOURCE_DIR}/consumer.c ${flags} -o ${WORK_DIR}/consumer-pc
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "compiling with pkg-config flags failed: ${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/consumer-pc ${SCENARIO} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc OR NOT out MATCHES "load rc 0")
  message(FATAL_ERROR "the pkg-config-linked consumer failed: ${out}")
endif()
message(STATUS "pkg-config: ${out}")
