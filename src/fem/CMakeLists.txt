# fem: shape functions, element kernels, CSC patterns.
hfdea_module(fem
  SOURCES bmatrix.c csc_pattern.c debye_qp.c radial_element.c shape.c visco_qp.c wall_element.c
  HEADERS bmatrix.h csc_pattern.h debye_qp.h radial_element.h shape.h visco_qp.h wall_element.h
  USES material mesh core)
