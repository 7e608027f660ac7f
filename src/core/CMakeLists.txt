# core: status and error trace, clocks, number text, units, "did you mean", index type.
hfdea_module(core
  SOURCES clock.c enum_names.c format.c search1d.c status.c units.c words.c
  HEADERS clock.h constants.h enum_names.h format.h index.h search1d.h units.h words.h)
