# Frequency response: the complex KLU solver, small-signal against
# time-domain, resonance of the hanging mass, V² forcing at 2f.
hfdea_add_test(frequency_harmonic_solver SOURCES test_harmonic_solver.c
  LABELS frequency verification)
hfdea_add_test(frequency_methods_agree SOURCES test_methods_agree.c
  LABELS frequency verification)
hfdea_add_test(frequency_resonance SOURCES test_resonance.c
  LABELS frequency verification)
hfdea_add_test(frequency_pure_ac SOURCES test_pure_ac.c
  LABELS frequency verification)
hfdea_add_test(frequency_cli SOURCES test_frequency_cli.c LABELS frequency study
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(frequency_cli hfdea_cli)
# Debye terms on a stiff wall: the small-signal charge per volt (both
# models), a step's charge and current, the relaxed static capacitance,
# against the relaxing cylindrical capacitor's closed forms.
hfdea_add_test(frequency_debye SOURCES test_debye.c LABELS frequency verification)
# Resistive electrodes along the fiber on a stiff wall: a step's charge and
# far-end potential, the small-signal admittance tanh(γL)/Z0, against the RC
# transmission line (core, outer electrode, both; feeds top, bottom, both).
hfdea_add_test(frequency_resistive_electrodes SOURCES test_resistive_electrodes.c
  LABELS frequency verification)
