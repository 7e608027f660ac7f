# check: hfdea check, the regression comparisons of a run's outputs.
hfdea_module(check SOURCES check.c HEADERS check.h USES scenario output core)
