# study_io: what a study writes besides its tables (plots, VTK snapshots,
# checkpoints, the console) and the comparison with measured data.
hfdea_module(study_io
  SOURCES checkpoint.c compare.c console.c fields.c plots.c section_view.c
  HEADERS checkpoint.h compare.h console.h section_view.h study_io.h
  USES scenario output solver model core)
