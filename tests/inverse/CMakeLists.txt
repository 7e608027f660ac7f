# The inverse-problem numerics (src/inverse): Levenberg-Marquardt with its
# statistics, and the constrained pattern search, on closed-form problems.
hfdea_add_test(inverse_lm SOURCES test_lm.c LABELS inverse verification)
hfdea_add_test(inverse_pattern SOURCES test_pattern.c LABELS inverse verification)
