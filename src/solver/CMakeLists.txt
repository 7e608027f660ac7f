# solver: KINSOL statics, the IDA transient, harmonic balance, KLU.
hfdea_module(solver
  SOURCES harmonic.c klu_linsol.c static_solver.c transient.c transient_dae.c
          transient_linearize.c transient_internal.c transient_stability.c
  HEADERS harmonic.h klu_linsol.h static_solver.h transient.h PRIVATE_HEADERS sundials_call.h transient_impl.h
  USES model core
  LIBS SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse
       SUNDIALS::sunlinsolklu ${HFDEA_KLU_LIBS})
target_include_directories(hfdea_solver PRIVATE ${KLU_INCLUDE_DIR})
