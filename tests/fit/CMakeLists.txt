# Hyperelastic fits to uniaxial data (src/fit) and the `hfdea fit` command.
# The command is tested through the hfdea program (stdout/stderr captured).
hfdea_add_test(fit_uniaxial SOURCES test_fit.c LABELS fit
  ARGS ${PROJECT_SOURCE_DIR}/scenarios/data/uniaxial-sample.csv)
hfdea_add_test(fit_cli SOURCES test_fit_cli.c LABELS fit
  ARGS ${PROJECT_SOURCE_DIR}/scenarios/data/uniaxial-sample.csv
       ${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml $<TARGET_FILE:hfdea_cli>)
add_dependencies(fit_cli hfdea_cli)
hfdea_add_test(fit_models SOURCES test_fit_models.c LABELS fit verification)
# Debye terms from a dielectric spectrum (fit_debye.c) and `hfdea fit-dielectric`.
hfdea_add_test(fit_dielectric SOURCES test_fit_dielectric.c LABELS fit verification
  ARGS $<TARGET_FILE:hfdea_cli>)
add_dependencies(fit_dielectric hfdea_cli)
