# study: the static, transient, frequency, sweep, calibrate and optimize studies.
set(HFDEA_STUDY_DEFINITIONS HFDEA_VERSION_STRING="${PROJECT_VERSION}")
set(HFDEA_STUDY_LIBS "")
if(HFDEA_HAVE_MPI)
  list(APPEND HFDEA_STUDY_DEFINITIONS HFDEA_HAVE_MPI=1)
  list(APPEND HFDEA_STUDY_LIBS MPI::MPI_C)
endif()
hfdea_module(study
  SOURCES calibrate_data.c calibrate_report.c calibrate_study.c common.c distribute.c
          frequency_report.c frequency_study.c inputs.c instability.c instability_watch.c
          inverse_run.c loss_peak.c
          optimize_study.c points.c pullin.c response.c response_plots.c settle.c
          static_study.c study.c sweep_plots.c sweep_point.c sweep_study.c sweep_table.c
          transient_study.c
  HEADERS distribute.h loss_peak.h points.h pullin.h response.h settle.h study_run.h
  PRIVATE_HEADERS calibrate_data.h calibrate_impl.h frequency_impl.h instability.h inverse_run.h
                  study_impl.h sweep_impl.h
  USES study_io equilibrium inverse scenario output solver model core
  LIBS ${HFDEA_STUDY_LIBS} DEFINITIONS ${HFDEA_STUDY_DEFINITIONS})
