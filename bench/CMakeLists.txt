# Benchmarks: programs that print timings.  Never run by ctest.
foreach(dir static transient frequency scaling peer linsol mg)
  add_subdirectory(${dir})
endforeach()
