# Benchmarks: programs that print timings.  Never run by ctest.
foreach(dir static transient frequency scaling peer)
  add_subdirectory(${dir})
endforeach()
