# Sparse patterns of the element assembly; the Maxwell branches at a point.
hfdea_add_test(fem_csc_pattern SOURCES test_csc_pattern.c LABELS fem verification)
hfdea_add_test(fem_visco_qp SOURCES test_visco_qp.c LABELS fem verification)
