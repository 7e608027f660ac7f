hfdea_add_test(solver_dae_jacobian SOURCES test_dae_jacobian.c LABELS solver verification)
hfdea_add_test(solver_continuation SOURCES test_continuation.c LABELS solver verification)
# ... and with resistive electrodes along the fiber (their line unknowns)
hfdea_add_test(solver_dae_jacobian_lines SOURCES test_dae_jacobian_lines.c LABELS solver verification)
hfdea_add_test(solver_small_signal SOURCES test_small_signal.c LABELS solver frequency verification)
hfdea_add_test(solver_static_krylov SOURCES test_static_krylov.c LABELS solver verification)
# the output between IDA's steps: the observed part interpolated, bit for bit as IDA's own
hfdea_add_test(solver_transient_interp SOURCES test_transient_interp.c LABELS solver verification)
# the multigrid prototype of bench/mg (issue 16), built from its sources
set(HFDEA_MG_SOURCES ${PROJECT_SOURCE_DIR}/bench/mg/mg.c ${PROJECT_SOURCE_DIR}/bench/mg/mg_layout.c
    ${PROJECT_SOURCE_DIR}/bench/mg/mg_sparse.c ${PROJECT_SOURCE_DIR}/bench/mg/mg_gmres.c)
hfdea_add_test(solver_mg SOURCES test_mg.c ${HFDEA_MG_SOURCES} LABELS solver verification)
target_include_directories(solver_mg PRIVATE ${PROJECT_SOURCE_DIR}/bench/mg)
