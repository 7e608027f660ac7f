hfdea_add_test(material_enthalpy SOURCES test_enthalpy.c LABELS material)
hfdea_add_test(material_viscoelastic SOURCES test_viscoelastic.c LABELS material)
