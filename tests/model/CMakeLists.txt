hfdea_add_test(model_jacobian_fd SOURCES test_jacobian_fd.c LABELS model)
