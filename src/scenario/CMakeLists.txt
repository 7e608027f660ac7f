# scenario: the YAML loader, key table, checks, writers, the protocol's source.
hfdea_module(scenario
  SOURCES capability.c check.c convert.c diag.c history_interval.c inverse_check.c
          inverse_keys.c keys.c load.c reference.c set_number.c source.c sweep_columns.c
          sweep_convert.c sweep_finish.c sweep_space.c write.c yaml_tree.c
  HEADERS history_interval.h scenario.h source.h
  PRIVATE_HEADERS loader.h scenario_impl.h sweep_space.h
  USES output material core LIBS PkgConfig::YAML)
