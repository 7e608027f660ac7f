# The floors of libhfdea, enforced by the build (docs/architecture.md).
#
# Every folder of src/ is one module: an OBJECT library with an explicit list
# of sources, the headers it offers to the floors above (HEADERS) and those
# only its own files may include (PRIVATE_HEADERS).  A module names the
# modules it uses (USES); they must already be defined, i.e. lie on a lower
# floor, so the order of add_subdirectory() in the top CMakeLists.txt is the
# order of the floors and a cycle cannot be written down.
#
# Why a farm of links rather than include directories: the sources include
# headers as "folder/header.h" from one root (src/).  Giving a module src/ as
# its include directory would let it reach every header of every floor.
# Instead each module compiles against its own folder under
#   ${PROJECT_BINARY_DIR}/floors/<module>/
# which holds a link to its own source folder (all its headers) and, for
# every module below it that it uses (directly or through another), links to
# that module's HEADERS only.  An include of a higher floor's header, or of a
# lower floor's private header, is then "No such file or directory" at
# compile time.  include/ (the public API) is visible to all.

# hfdea_floor_farm(DIR OWN USES...): fill DIR with the link farm of a module
# named OWN (may be empty: a test or bench has no own folder) over the
# modules USES and everything they use.  Sets HFDEA_FLOOR_CLOSURE in the
# caller's scope: USES and their closures, each once.
function(hfdea_floor_farm dir own)
  set(closure "")
  foreach(u ${ARGN})
    get_property(defined GLOBAL PROPERTY HFDEA_MODULE_${u}_DEFINED)
    if(NOT defined)
      message(FATAL_ERROR "hfdea floors: '${own}' uses '${u}', which is not a module on a "
                          "lower floor (defined before it in the top CMakeLists.txt)")
    endif()
    get_property(sub GLOBAL PROPERTY HFDEA_MODULE_${u}_CLOSURE)
    list(APPEND closure ${u} ${sub})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  if(own)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${own} ${dir}/${own} SYMBOLIC)
  endif()
  foreach(u ${closure})
    file(MAKE_DIRECTORY ${dir}/${u})
    get_property(headers GLOBAL PROPERTY HFDEA_MODULE_${u}_HEADERS)
    foreach(h ${headers})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${u}/${h} ${dir}/${u}/${h} SYMBOLIC)
    endforeach()
  endforeach()
  set(HFDEA_FLOOR_CLOSURE ${closure} PARENT_SCOPE)
endfunction()

# hfdea_module(NAME SOURCES... [HEADERS...] [PRIVATE_HEADERS...] [USES...]
#              [LIBS...] [DEFINITIONS...]): the module src/NAME as the object
# library hfdea_NAME.  LIBS are outside libraries whose headers it includes.
function(hfdea_module name)
  cmake_parse_arguments(M "" "" "SOURCES;HEADERS;PRIVATE_HEADERS;USES;LIBS;DEFINITIONS"
                        ${ARGN})
  foreach(h ${M_HEADERS} ${M_PRIVATE_HEADERS})
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${name}/${h})
      message(FATAL_ERROR "hfdea floors: src/${name}/${h} is listed but does not exist")
    endif()
  endforeach()
  set(farm ${PROJECT_BINARY_DIR}/floors/${name})
  hfdea_floor_farm(${farm} ${name} ${M_USES})
  set(target hfdea_${name})
  add_library(${target} OBJECT ${M_SOURCES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        C_VISIBILITY_PRESET hidden)
  target_include_directories(${target} PRIVATE ${farm} ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(${target} PRIVATE HFDEA_BUILDING_LIBRARY=1 ${M_DEFINITIONS})
  if(M_LIBS)
    target_link_libraries(${target} PRIVATE ${M_LIBS})
  endif()
  set_property(GLOBAL PROPERTY HFDEA_MODULE_${name}_DEFINED ON)
  set_property(GLOBAL PROPERTY HFDEA_MODULE_${name}_HEADERS ${M_HEADERS})
  set_property(GLOBAL PROPERTY HFDEA_MODULE_${name}_CLOSURE ${HFDEA_FLOOR_CLOSURE})
  set_property(GLOBAL APPEND PROPERTY HFDEA_MODULES ${name})
endfunction()

# hfdea_floor_user(TARGET USES...): a program above the library (the CLI, a
# bench) compiled against the non-private headers of USES and below.
function(hfdea_floor_user target)
  set(farm ${PROJECT_BINARY_DIR}/floors/-${target})
  hfdea_floor_farm(${farm} "" ${ARGN})
  target_include_directories(${target} PRIVATE ${farm} ${PROJECT_SOURCE_DIR}/include)
endfunction()
