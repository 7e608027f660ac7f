# material: strain energies, the electro-elastic enthalpy, Maxwell branches and Debye terms at a point.
hfdea_module(material
  SOURCES arruda_boyce.c dielectric.c enthalpy.c hyperelastic.c ogden.c viscoelastic.c
  HEADERS material.h PRIVATE_HEADERS point_algebra_impl.h USES core)
