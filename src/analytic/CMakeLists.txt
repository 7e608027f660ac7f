# analytic: the exact long tube.
hfdea_module(analytic SOURCES longtube.c HEADERS longtube.h USES material core)
