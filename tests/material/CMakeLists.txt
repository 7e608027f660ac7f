hfdea_add_test(material_enthalpy SOURCES test_enthalpy.c LABELS material)
