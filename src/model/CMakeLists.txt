# model: the discrete equations of one fiber (axisymmetric, long fiber).
hfdea_module(model
  SOURCES axi_debye.c axi_lines.c axi_observe.c axisymmetric.c common.c long_fiber.c model.c
  HEADERS model.h section.h PRIVATE_HEADERS axisymmetric_impl.h model_impl.h
  USES fem mesh material core)
