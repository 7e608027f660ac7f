# inverse: the numerics of study calibrate and study optimize (bounded
# Levenberg-Marquardt, fit statistics, the constrained pattern search); it
# knows nothing of fibers, only of a problem's evaluator.
hfdea_module(inverse
  SOURCES bounds.c dense.c lm.c pattern.c stats.c
  HEADERS bounds.h dense.h lm.h pattern.h stats.h
  USES core)
