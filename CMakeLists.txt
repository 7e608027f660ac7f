cmake_minimum_required(VERSION 3.25)
project(hfdea VERSION 0.1.0 LANGUAGES C
        DESCRIPTION "Simulator of hollow-fiber dielectric elastomer actuators")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HFDEA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HFDEA_BUILD_TESTS "Build the test suite" ON)
option(HFDEA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(HFDEA_FUZZ "Build the libFuzzer targets in fuzz/ (needs CC=clang)" OFF)
set(HFDEA_MPI AUTO CACHE STRING
    "Distribute sweep points over MPI ranks: AUTO (when MPI is found), ON (required), OFF")
set_property(CACHE HFDEA_MPI PROPERTY STRINGS AUTO ON OFF)

include(GNUInstallDirs)

# ---- dependencies: Debian packages only ------------------------------------
find_package(SUNDIALS 6.4 REQUIRED
             COMPONENTS ida kinsol nvecserial sunmatrixsparse sunlinsolklu)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# the plots' PNG files (src/output/plot_png.c)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(COLAMD_LIBRARY colamd REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_library(MATH_LIBRARY m REQUIRED)
# MPI is optional: without it (or with HFDEA_MPI=OFF) the build is serial and
# `mpirun hfdea` is refused by the test; with it, sweeps split their points.
set(HFDEA_HAVE_MPI OFF)
if(HFDEA_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS C)
  set(HFDEA_HAVE_MPI ON)
elseif(HFDEA_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS C)
  if(MPI_C_FOUND)
    set(HFDEA_HAVE_MPI ON)
  endif()
elseif(NOT HFDEA_MPI STREQUAL "OFF")
  message(FATAL_ERROR "HFDEA_MPI must be AUTO, ON or OFF, not '${HFDEA_MPI}'")
endif()
message(STATUS "hfdea: sweeps over MPI ranks: ${HFDEA_HAVE_MPI}")

add_compile_options(-Wall -Wextra -Werror)
# POSIX.1-2008 for clock_gettime, mkdir, fsync and friends; the code is C11 otherwise.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(HFDEA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HFDEA_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HFDEA_FUZZ needs clang (libFuzzer): configure with CC=clang")
  endif()
  # everything instrumented for coverage and checked by ASan/UBSan; only the
  # fuzz targets link libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- libhfdea: one object library per floor --------------------------------
# The floors, ground first (cmake/HfdeaFloors.cmake; docs/architecture.md): a
# module may include the non-private headers of the modules it names and of
# what they use, nothing above it.  Each folder's CMakeLists.txt lists its
# sources and headers.  The objects are compiled once (position-independent,
# symbols hidden unless HFDEA_EXPORT marks them public), and two libraries
# are linked from them:
#   hfdea         static: the CLI, tests and benches link it;
#   hfdea_shared  libhfdea.so.MAJOR: what `pkg-config --libs hfdea`, the CMake
#                 package and Python load; only include/hfdea/ is exported.
# The shared library is skipped in sanitizer and fuzz builds (their runtimes
# belong to the executables).
set(HFDEA_KLU_LIBS ${KLU_LIBRARY} ${AMD_LIBRARY} ${COLAMD_LIBRARY} ${BTF_LIBRARY}
    ${SUITESPARSECONFIG_LIBRARY})
set(HFDEA_LIB_DEPS
  SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse
  SUNDIALS::sunlinsolklu PkgConfig::YAML PkgConfig::PLPLOT PkgConfig::PNG ${HFDEA_KLU_LIBS})
if(HFDEA_HAVE_MPI)
  list(APPEND HFDEA_LIB_DEPS MPI::MPI_C)
endif()
include(cmake/HfdeaFloors.cmake)
set(HFDEA_FLOORS core inverse mesh material fem analytic model solver output scenario equilibrium
    study_io study check fit api)
foreach(floor ${HFDEA_FLOORS})
  add_subdirectory(src/${floor})
endforeach()
set(HFDEA_OBJECTS "")
foreach(floor ${HFDEA_FLOORS})
  list(APPEND HFDEA_OBJECTS $<TARGET_OBJECTS:hfdea_${floor}>)
endforeach()

add_library(hfdea STATIC ${HFDEA_OBJECTS})
set_target_properties(hfdea PROPERTIES EXPORT_NAME hfdea_static)
target_include_directories(hfdea
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hfdea PRIVATE ${HFDEA_LIB_DEPS} PUBLIC ${MATH_LIBRARY})
set(HFDEA_INSTALL_TARGETS hfdea)
set(HFDEA_BUILD_SHARED OFF)
if(NOT HFDEA_SANITIZE AND NOT HFDEA_FUZZ)
  set(HFDEA_BUILD_SHARED ON)
  add_library(hfdea_shared SHARED ${HFDEA_OBJECTS})
  set_target_properties(hfdea_shared PROPERTIES OUTPUT_NAME hfdea EXPORT_NAME hfdea
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(hfdea_shared
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # every symbol resolved at link time: a missing dependency fails here, not
  # in a user's program
  target_link_options(hfdea_shared PRIVATE -Wl,-z,defs)
  target_link_libraries(hfdea_shared PRIVATE ${HFDEA_LIB_DEPS} PUBLIC ${MATH_LIBRARY})
  add_library(hfdea::hfdea ALIAS hfdea_shared)
  list(APPEND HFDEA_INSTALL_TARGETS hfdea_shared)
else()
  add_library(hfdea::hfdea ALIAS hfdea)
endif()
set(HFDEA_PC_MPI_LIBS "")
if(HFDEA_HAVE_MPI)
  foreach(lib ${MPI_C_LIBRARIES})
    string(APPEND HFDEA_PC_MPI_LIBS " ${lib}")
  endforeach()
endif()

# ---- the hfdea command ---------------------------------------------------------
add_subdirectory(src/cli)

# ---- install: library, headers, CMake package config, pkg-config ------------
install(TARGETS ${HFDEA_INSTALL_TARGETS} hfdea_cli EXPORT hfdeaTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/hfdea DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hfdeaTargets NAMESPACE hfdea::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hfdea)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hfdeaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hfdeaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hfdea)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hfdeaConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hfdeaConfig.cmake
              ${PROJECT_BINARY_DIR}/hfdeaConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hfdea)
file(RELATIVE_PATH HFDEA_PC_TO_PREFIX
     /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/hfdea.pc.in ${PROJECT_BINARY_DIR}/hfdea.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hfdea.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- tests and benchmarks ------------------------------------------------------
if(HFDEA_BUILD_TESTS)
  enable_testing()
endif()
# The Python package over the shared library (python/CMakeLists.txt); before
# tests/, whose install test imports the installed package.
if(HFDEA_BUILD_SHARED)
  add_subdirectory(python)
endif()
if(HFDEA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HFDEA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HFDEA_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
