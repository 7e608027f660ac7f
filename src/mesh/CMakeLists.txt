# mesh: the structured (r, z) mesh of the wall.
hfdea_module(mesh SOURCES mesh.c HEADERS mesh.h USES core)
