# Sparse patterns of the element assembly.
hfdea_add_test(fem_csc_pattern SOURCES test_csc_pattern.c LABELS fem verification)
