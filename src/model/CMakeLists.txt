# model: the discrete equations of one fiber (axisymmetric, long fiber).
hfdea_module(model
  SOURCES axisymmetric.c long_fiber.c model.c
  HEADERS model.h section.h PRIVATE_HEADERS model_impl.h
  USES fem mesh material core)
