/* hfdea -- the command-line entry point: subcommand dispatch, help, version,
 * and the options every subcommand shares (--debug). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/check_command.h"
#include "cli/cli.h"
#include "cli/fit_command.h"
#include "hfdea/study.h"
#include "core/words.h"

typedef struct command {
  const char *name;
  int (*run)(int argc, char **argv, const cli_context *ctx);
  void (*help)(FILE *out);
} command;


static const command commands_[] = {
    {"run", cli_run, cli_help_run},
    {"validate", cli_validate, cli_help_validate},
    {"check", cli_check, cli_help_check},
    {"fit", cli_fit, cli_help_fit},
    {"fit-dielectric", cli_fit_dielectric, cli_help_fit_dielectric},
    {"keys", cli_keys, cli_help_keys},
};
enum { N_COMMANDS = (int)(sizeof commands_ / sizeof commands_[0]) };

void cli_help_main(FILE *out) {
  fprintf(out,
          "hfdea %s -- simulate hollow-fiber dielectric elastomer actuators\n"
          "\n"
          "A scenario file (YAML) describes one fiber: geometry, material, load, the\n"
          "voltage protocol and the study to run. hfdea validates it, runs the study and\n"
          "writes CSV histories, steady-state curves, summary.json, VTK fields and plots.\n"
          "\n"
          "Usage:\n"
          "  hfdea run FILE [-o DIR] [--set KEY=VALUE]... [--unset KEY]... [--quiet]\n"
          "  hfdea run FILE --resume DIR [--set KEY=VALUE]...\n"
          "  hfdea validate FILE... [--set KEY=VALUE]... [--unset KEY]...\n"
          "  hfdea check FILE|DIR... [--work DIR] [--keep]\n"
          "  hfdea fit DATA.csv [--model NAME|all]... [-o DIR] [--plot PNG]\n"
          "  hfdea fit-dielectric DRS.csv [--terms N]\n"
          "  hfdea keys [--format md]\n"
          "  hfdea COMMAND --help\n"
          "  hfdea --help | --version\n"
          "\n"
          "Every command takes --debug (or HFDEA_DEBUG=1 in the environment): an error\n"
          "or warning then shows the whole internal trace (function, file:line) a bug\n"
          "report needs; without it only the message is printed.\n"
          "\n"
          "Commands:\n"
          "  run        validate a scenario, then run its study and write the outputs\n"
          "  validate   check scenario files and print each one fully resolved (YAML)\n"
          "  check      run the scenarios that have expect: and report PASS/FAIL per value\n"
          "  fit        fit hyperelastic constants to uniaxial tension data (R²)\n"
          "  fit-dielectric  fit Debye terms to a dielectric spectrum (R²)\n"
          "  keys       print the scenario reference: every key, unit, default, range\n"
          "             and the models and studies that use it (Markdown)\n"
          "\n"
          "Examples:\n"
          "  hfdea validate scenarios/fiber1-staircase.yaml\n"
          "  hfdea run scenarios/fiber1-staircase.yaml -o out/fiber1\n"
          "  hfdea run fiber.yaml --set geometry.inner_radius=\"150 um\" --set load.gravity=9.8\n"
          "\n",
          hfdea_version());
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_CHECKS_FAILED, HFDEA_EXIT_BAD_INPUT,
                              HFDEA_EXIT_STOPPED, HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
}

/* Take --debug out of argv (before a "--"); with HFDEA_DEBUG set (not "0"
 * or empty) it is on too. */
static void shared_options(int *argc, char **argv, cli_context *ctx) {
  const char *env = getenv("HFDEA_DEBUG");
  ctx->debug = env && env[0] && strcmp(env, "0") != 0;
  int k = 1;
  for (int i = 1, args_only = 0; i < *argc; i++) {
    if (!args_only && !strcmp(argv[i], "--")) args_only = 1;
    if (!args_only && !strcmp(argv[i], "--debug")) {
      ctx->debug = 1;
      continue;
    }
    argv[k++] = argv[i];
  }
  argv[k] = NULL;
  *argc = k;
}

int cli_unknown_option(const char *cmd, const char *option, const char *const *known) {
  int n = 0;
  while (known[n]) n++;
  const char *best = hfdea_closest_word(option, known, n);
  fprintf(stderr, "hfdea %s: unknown option '%s'", cmd, option);
  if (best) fprintf(stderr, "; did you mean '%s'?", best);
  fprintf(stderr, "\nTry 'hfdea %s --help'.\n", cmd);
  return HFDEA_EXIT_BAD_INPUT;
}

int main(int argc, char **argv) {
  cli_context ctx;
  shared_options(&argc, argv, &ctx);
  if (cli_parallel_begin() != 0) {
    fprintf(stderr, "hfdea: MPI_Init failed under the MPI launcher\n");
    return HFDEA_EXIT_INTERNAL;
  }
  if (argc < 2) {
    cli_help_main(stderr);
    return HFDEA_EXIT_BAD_INPUT;
  }
  const char *cmd = argv[1];
  if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
    if (!strcmp(cmd, "help") && argc > 2) {
      for (int i = 0; i < N_COMMANDS; i++)
        if (!strcmp(argv[2], commands_[i].name)) {
          commands_[i].help(stdout);
          return HFDEA_EXIT_OK;
        }
    }
    cli_help_main(stdout);
    return HFDEA_EXIT_OK;
  }
  if (!strcmp(cmd, "--version") || !strcmp(cmd, "-V")) {
    printf("hfdea %s\n", hfdea_version());
    return HFDEA_EXIT_OK;
  }
  for (int i = 0; i < N_COMMANDS; i++)
    if (!strcmp(cmd, commands_[i].name)) return commands_[i].run(argc - 1, argv + 1, &ctx);
  const char *names[N_COMMANDS + 3];
  int n = 0;
  for (int i = 0; i < N_COMMANDS; i++) names[n++] = commands_[i].name;
  names[n++] = "--help";
  names[n++] = "--version";
  names[n] = NULL;
  const char *best = hfdea_closest_word(cmd, names, n);
  fprintf(stderr, "hfdea: unknown %s '%s'", cmd[0] == '-' ? "option" : "command", cmd);
  if (best) fprintf(stderr, "; did you mean '%s'?", best);
  fprintf(stderr, "\nCommands: run, validate, check, fit, fit-dielectric, keys. Try 'hfdea --help'.\n");
  return HFDEA_EXIT_BAD_INPUT;
}
