# The structured wall mesh.
hfdea_add_test(mesh_structure SOURCES test_mesh.c LABELS mesh verification)
