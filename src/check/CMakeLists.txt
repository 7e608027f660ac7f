# check: hfdea check, the regression comparisons of a run's outputs.
hfdea_module(check SOURCES check.c check_json.c HEADERS check.h PRIVATE_HEADERS check_impl.h
  USES scenario output core)
