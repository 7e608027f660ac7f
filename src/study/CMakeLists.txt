# study: the static, transient, frequency and sweep studies and what they write.
set(HFDEA_STUDY_DEFINITIONS HFDEA_VERSION_STRING="${PROJECT_VERSION}")
set(HFDEA_STUDY_LIBS PkgConfig::PLPLOT)
if(HFDEA_HAVE_MPI)
  list(APPEND HFDEA_STUDY_DEFINITIONS HFDEA_HAVE_MPI=1)
  list(APPEND HFDEA_STUDY_LIBS MPI::MPI_C)
endif()
hfdea_module(study
  SOURCES checkpoint.c common.c compare.c console.c distribute.c fields.c
          frequency_report.c frequency_study.c inputs.c loss_peak.c plots.c response.c
          response_plots.c section_view.c settle.c static_study.c study.c sweep_study.c
          transient_study.c
  HEADERS checkpoint.h compare.h console.h distribute.h loss_peak.h response.h
          section_view.h settle.h
  PRIVATE_HEADERS frequency_impl.h study_impl.h
  USES equilibrium scenario output solver model core
  LIBS ${HFDEA_STUDY_LIBS} DEFINITIONS ${HFDEA_STUDY_DEFINITIONS})
