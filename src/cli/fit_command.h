/* hfdea fit -- hyperelastic constants from uniaxial tension data, and
 * hfdea fit-dielectric -- Debye terms from a dielectric spectrum (src/fit). */
#ifndef HFDEA_CLI_FIT_COMMAND_H
#define HFDEA_CLI_FIT_COMMAND_H

#include <stdio.h>

/* `hfdea fit DATA.csv [--model NAME|all]... [-o DIR] [--plot PNG]`;
 * argv[0] is "fit".  Prints the fits and ready `material:` YAML blocks to
 * stdout, messages to stderr.  Returns the exit code: 0 ok (at least one
 * requested model fitted), 2 bad arguments or data (the message names
 * file:line[:column]) or an unwritable output, 3 the Gent search failed,
 * 4 internal error. */
struct cli_context;
int cli_fit(int argc, char **argv, const struct cli_context *ctx);

/* Help text of `hfdea fit` (to `out`). */
void cli_help_fit(FILE *out);

/* `hfdea fit-dielectric DRS.csv [--terms N]` (fit_dielectric_command.c):
 * prints ε∞, the terms, R² and the scenario lines.  Returns 0 ok, 2 bad
 * arguments or data, 3 no fit found, 4 internal error. */
int cli_fit_dielectric(int argc, char **argv, const struct cli_context *ctx);
void cli_help_fit_dielectric(FILE *out);

#endif /* HFDEA_CLI_FIT_COMMAND_H */
