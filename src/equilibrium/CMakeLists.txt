# equilibrium: one interface over the models' static solves and the long tube.
hfdea_module(equilibrium
  SOURCES continuation.c equilibrium.c HEADERS equilibrium.h
  USES solver analytic model material core)
