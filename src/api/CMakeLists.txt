# api: hfdea_run and its result handle (include/hfdea/run.h), the top floor
# of the library: a run of study/ with its results kept by output/.
hfdea_module(api
  SOURCES result.c run.c text.c PRIVATE_HEADERS result_impl.h
  USES study study_io output scenario core)
