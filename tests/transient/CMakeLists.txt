hfdea_add_test(transient_mass_oscillation SOURCES test_mass_oscillation.c LABELS transient verification)
hfdea_add_test(transient_sls_creep SOURCES test_sls_creep.c LABELS transient verification)
hfdea_add_test(transient_long_time_limit SOURCES test_long_time_limit.c LABELS transient verification)
hfdea_add_test(transient_rtol_convergence SOURCES test_rtol_convergence.c LABELS transient verification)
hfdea_add_test(transient_rc_charging SOURCES test_rc_charging.c LABELS transient verification)
hfdea_add_test(transient_1d_2d_agreement SOURCES test_1d_2d_agreement.c LABELS transient verification)
hfdea_add_test(transient_sls_softening SOURCES test_sls_softening.c LABELS transient verification)
# A held length and a prescribed electrode potential stay exact with Maxwell
# branches and Debye terms (the replaced rows take no internal terms).
hfdea_add_test(transient_replaced_rows SOURCES test_replaced_rows.c LABELS transient)
