# output: the run directory, CSV and JSON writers, the table reader, VTK, plots.
hfdea_module(output
  SOURCES csv.c csv_number.c csv_read.c json.c out_table.c plot.c plot_figures.c plot_map.c plot_png.c plot_section.c
          rundir.c rundir_table.c vtk.c
  HEADERS csv_read.h out_table.h output.h plot.h rundir.h schema.h vtk.h PRIVATE_HEADERS csv_number.h plot_impl.h
  USES model mesh core LIBS PkgConfig::PLPLOT PkgConfig::PNG)
