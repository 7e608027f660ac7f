/* hfdea command line -- private interface between main.c and the subcommands. */
#ifndef HFDEA_CLI_H
#define HFDEA_CLI_H

#include <stdio.h>

/* Exit codes of the command-line contract. */
enum {
  CLI_EXIT_OK = 0,
  CLI_EXIT_CHECKS_FAILED = 1,
  CLI_EXIT_BAD_INPUT = 2,
  CLI_EXIT_STOPPED = 3,
  CLI_EXIT_INTERNAL = 4
};

/* Subcommands: argv[0] is the subcommand name; return an exit code. */
int cli_run(int argc, char **argv);
int cli_validate(int argc, char **argv);

/* Help texts (to `out`). */
void cli_help_main(FILE *out);
void cli_help_run(FILE *out);
void cli_help_validate(FILE *out);

/* Report an unknown option of `command` with a "did you mean" among `known`
 * (NULL-terminated) and return CLI_EXIT_BAD_INPUT. */
int cli_unknown_option(const char *command, const char *option, const char *const *known);

#endif /* HFDEA_CLI_H */
