# solver: KINSOL statics, the transient DAE and IDA on it, harmonic balance, KLU.
hfdea_module(solver
  SOURCES dae.c dae_matrix.c dae_internal.c dae_linearize.c dae_stability.c harmonic.c
          klu_linsol.c small_signal.c static_krylov.c static_solver.c transient.c
          transient_interp.c transient_linsol.c
  HEADERS dae.h harmonic.h klu_linsol.h small_signal.h static_solver.h transient.h
  PRIVATE_HEADERS dae_impl.h static_krylov.h sundials_call.h transient_impl.h
  USES model core
  LIBS SUNDIALS::ida SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse
       SUNDIALS::sunlinsolklu ${HFDEA_KLU_LIBS})
target_include_directories(hfdea_solver PRIVATE ${KLU_INCLUDE_DIR})
