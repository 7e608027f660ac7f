# The Python package `hfdea` (ctypes over libhfdea.so; python/hfdea/_lib.py
# says why).  The build tree gets build/python/hfdea/: the package's files
# and a link to the shared library beside them, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import hfdea"
# works after the normal build.  `cmake --install` puts the package where
# Debian's python3 finds it (HFDEA_PYTHON_INSTALL_DIR) with the path of the
# installed library in hfdea/_installed.py.  Its tests (python/tests, pytest)
# run under ctest.  Only with the shared library (not in sanitizer builds).
set(HFDEA_PYTHON_DEFAULT python3)
if(EXISTS /usr/bin/python3)
  set(HFDEA_PYTHON_DEFAULT /usr/bin/python3) # Debian's, with python3-numpy
endif()
set(HFDEA_PYTHON ${HFDEA_PYTHON_DEFAULT} CACHE FILEPATH
    "Python interpreter of the package's tests (needs numpy and pytest)")
execute_process(COMMAND ${HFDEA_PYTHON} -c
                "import sys; print('%d.%d' % sys.version_info[:2])"
                OUTPUT_VARIABLE HFDEA_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE python_rc)
if(python_rc)
  message(WARNING "hfdea: ${HFDEA_PYTHON} does not run: the Python package is not built")
  return()
endif()
# Debian: /usr/lib/python3/dist-packages for the system prefix, else
# PREFIX/lib/python3.X/dist-packages (on sys.path for /usr/local)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(python_dir_default lib/python3/dist-packages)
else()
  set(python_dir_default lib/python${HFDEA_PYTHON_VERSION}/dist-packages)
endif()
set(HFDEA_PYTHON_INSTALL_DIR ${python_dir_default} CACHE PATH
    "Where cmake --install puts the hfdea package (relative to the prefix)")

set(HFDEA_PYTHON_SOURCES __init__.py _errors.py _lib.py _progress.py _result.py _run.py
    _scenario.py)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/hfdea)
set(copied)
foreach(f ${HFDEA_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${package_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hfdea/${f} ${package_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hfdea/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(hfdea_python ALL DEPENDS ${copied}
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:hfdea_shared>
          ${package_dir}/libhfdea.so.0
  COMMENT "Python package in ${package_dir}")
add_dependencies(hfdea_python hfdea_shared)

install(FILES ${copied} DESTINATION ${HFDEA_PYTHON_INSTALL_DIR}/hfdea)
install(CODE "
  set(lib \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/libhfdea.so.${PROJECT_VERSION_MAJOR}\")
  file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${HFDEA_PYTHON_INSTALL_DIR}/hfdea/_installed.py\"
       \"\\\"\\\"\\\"Written by cmake --install: where the installed library is.\\\"\\\"\\\"\\nLIBRARY = '\${lib}'\\n\")")

if(HFDEA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
