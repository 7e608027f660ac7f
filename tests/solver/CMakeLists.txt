hfdea_add_test(solver_dae_jacobian SOURCES test_dae_jacobian.c LABELS solver verification)
hfdea_add_test(solver_continuation SOURCES test_continuation.c LABELS solver verification)
# ... and with resistive electrodes along the fiber (their line unknowns)
hfdea_add_test(solver_dae_jacobian_lines SOURCES test_dae_jacobian_lines.c LABELS solver verification)
