# fit: hyperelastic constants from uniaxial data, Debye terms from a dielectric spectrum.
hfdea_module(fit
  SOURCES fit.c fit_debye.c fit_locking.c fit_ogden.c fit_read.c
  HEADERS fit.h PRIVATE_HEADERS fit_impl.h USES output material core)
