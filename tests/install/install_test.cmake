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
# the plain line a user types links the shared library, its dependencies
# hidden behind it; --static still works for a fully static program
foreach(mode shared static)
  if(mode STREQUAL "shared")
    set(pc_args --cflags --libs hfdea)
  else()
    set(pc_args --cflags --libs --static hfdea)
  endif()
  execute_process(COMMAND ${PKG_CONFIG} ${pc_args} OUTPUT_VARIABLE flags
                  RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc)
    message(FATAL_ERROR "pkg-config does not find hfdea in ${pc_path}")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags}")
  if(mode STREQUAL "static")
    # prefer the archive: the consumer must then need none of the .so
    list(TRANSFORM flags REPLACE "^-lhfdea$" "${prefix}/${LIBDIR}/libhfdea.a")
  endif()
  execute_process(COMMAND ${CC} ${SOURCE_DIR}/consumer.c ${flags} -o ${WORK_DIR}/consumer-${mode}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "compiling with `pkg-config ${pc_args}` failed: ${err}")
  endif()
  set(ENV{LD_LIBRARY_PATH} ${prefix}/${LIBDIR})
  execute_process(COMMAND ${WORK_DIR}/consumer-${mode} ${SCENARIO} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out)
  unset(ENV{LD_LIBRARY_PATH})
  if(rc OR NOT out MATCHES "load rc 0")
    message(FATAL_ERROR "the pkg-config (${mode}) consumer failed: ${out}")
  endif()
  message(STATUS "pkg-config (${mode}): ${out}")
endforeach()
# the shared library exports the public API and nothing of src/
find_program(NM nm REQUIRED)
file(GLOB so_files ${prefix}/${LIBDIR}/libhfdea.so.*.*)
list(GET so_files 0 so_file)
execute_process(COMMAND ${NM} -D --defined-only ${so_file} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "nm -D ${so_file} failed")
endif()
if(NOT syms MATCHES " T hfdea_scenario_load\n" OR NOT syms MATCHES " T hfdea_study_run\n"
   OR NOT syms MATCHES " T hfdea_run\n" OR NOT syms MATCHES " T hfdea_result_table_data\n"
   OR NOT syms MATCHES " T hfdea_diagnostics_where\n")
  message(FATAL_ERROR "libhfdea.so does not export the public API:\n${syms}")
endif()
if(syms MATCHES " T hfdea_key_find\n" OR syms MATCHES " T hfdea_equilibrium_create\n"
   OR syms MATCHES " T hfdea_out_table_create\n" OR syms MATCHES " T hfdea_rundir_open_memory\n")
  message(FATAL_ERROR "libhfdea.so exports private symbols (src/ interfaces):\n${syms}")
endif()
execute_process(COMMAND readelf -d ${so_file} OUTPUT_VARIABLE dyn)
if(NOT dyn MATCHES "SONAME.*libhfdea\\.so\\.[0-9]+\\]")
  message(FATAL_ERROR "libhfdea.so has no versioned SONAME:\n${dyn}")
endif()
# the Python package, installed where Debian's python3 finds it under the
# prefix, loads the installed library (hfdea/_installed.py) and runs
if(PYTHON AND PYTHON_DIR)
  set(ENV{PYTHONPATH} ${prefix}/${PYTHON_DIR})
  set(ENV{PYTHONDONTWRITEBYTECODE} 1)
  execute_process(COMMAND ${PYTHON} -c
    "import hfdea, hfdea._lib as L; s = hfdea.Scenario.load('${SCENARIO}'); print(hfdea.__version__, L.lib._name, s.resolved.count('inner_radius'))"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK_DIR})
  unset(ENV{PYTHONPATH})
  if(rc OR NOT out MATCHES "^[0-9.]+ ${prefix}/")
    message(FATAL_ERROR "the installed Python package does not load the installed library: "
                        "${out}${err}")
  endif()
  message(STATUS "python: ${out}")
endif()
