hfdea_add_test(model_jacobian_fd SOURCES test_jacobian_fd.c LABELS model)
hfdea_add_test(model_longtube_agreement SOURCES test_longtube_agreement.c LABELS model verification)
hfdea_add_test(model_patch SOURCES test_patch.c LABELS model verification)
hfdea_add_test(model_sealed_core SOURCES test_sealed.c LABELS model verification)
