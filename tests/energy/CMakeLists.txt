hfdea_add_test(energy_conservation SOURCES test_energy.c LABELS transient verification)
