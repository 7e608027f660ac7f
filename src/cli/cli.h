/* hfdea command line -- private interface between main.c and the subcommands.
 * The exit codes are hfdea_exit_code (include/hfdea/status.h), with the one
 * table of their meanings that every help text prints. */
#ifndef HFDEA_CLI_H
#define HFDEA_CLI_H

#include <stdio.h>

#include "hfdea/status.h"

/* What every subcommand is told by main(). */
typedef struct cli_context {
  int debug; /* --debug or HFDEA_DEBUG=1: errors and warnings with their whole trace */
} cli_context;

/* Subcommands: argv[0] is the subcommand name; return an exit code. */
int cli_run(int argc, char **argv, const cli_context *ctx);
int cli_validate(int argc, char **argv, const cli_context *ctx);
int cli_keys(int argc, char **argv, const cli_context *ctx);

/* "Exit codes:" and the meaning of each of `codes` (n of them), from the
 * table of hfdea_exit_code_meaning, to `out`. */
void cli_help_exit_codes(FILE *out, const int *codes, int n);

/* Help texts (to `out`). */
void cli_help_main(FILE *out);
void cli_help_run(FILE *out);
void cli_help_validate(FILE *out);
void cli_help_keys(FILE *out);

/* Report an unknown option of `command` with a "did you mean" among `known`
 * (NULL-terminated) and return HFDEA_EXIT_BAD_INPUT. */
int cli_unknown_option(const char *command, const char *option, const char *const *known);

/* Start MPI when an MPI launcher started this process (built with MPI;
 * parallel.c), to be finalized at exit.  Returns 0, or -1 if MPI_Init
 * failed. */
int cli_parallel_begin(void);

#endif /* HFDEA_CLI_H */
