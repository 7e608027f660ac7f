# Core helpers: shortest round-trip number text, the unit table and parser.
hfdea_add_test(test_core_format SOURCES test_format.c LABELS core)
hfdea_add_test(test_core_units SOURCES test_units.c LABELS core scenario)
