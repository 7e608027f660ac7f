/* hfdea check: run every scenario that has `expect:` and compare. */
#include "cli/check_command.h"

#include <stdlib.h>
#include <string.h>

#include "check/check.h"
#include "cli/cli.h"
#include "hfdea/status.h"
#include "core/words.h"

static const char *const check_options_[] = {"--work", "--keep", "--plots", "--verbose",
                                             "--help", NULL};

void cli_help_check(FILE *out) {
  fprintf(out,
          "hfdea check -- run scenarios with an expect: list and compare the results\n"
          "\n"
          "Usage:\n"
          "  hfdea check FILE|DIR... [--work DIR] [--keep] [--plots] [--verbose]\n"
          "\n"
          "Every FILE, and every *.yaml / *.yml file directly inside each DIR (sorted,\n"
          "not recursive), is loaded; a scenario without `expect:` is skipped. Each one\n"
          "runs into a fresh temporary directory, then every expectation is compared:\n"
          "  steady.<column>   steady.csv; `at` a voltage picks the row with that\n"
          "                    voltage_V (an error if none); no `at`: the last row\n"
          "  history.<column>  history.csv; `at` a time interpolates linearly between\n"
          "                    rows (an error outside the run); no `at`: the last row\n"
          "  summary.<key>     a number of summary.json by dotted path, e.g.\n"
          "                    summary.prestretch, summary.reference.length_m,\n"
          "                    summary.solver.steps, summary.events.0.last_converged\n"
          "It passes when |got - value| <= max(abs_tol, rel_tol |value|) (default:\n"
          "rel_tol %g). An unknown column or key is an ERROR naming the valid ones.\n"
          "A run that stops early (exit 3) fails unless the scenario expects\n"
          "summary.exit_status; its outputs so far are checked either way. Plots are\n"
          "off unless --plots: they cannot change a checked number.\n"
          "\n"
          "Output (stdout), one line each:\n"
          "  RUN  file: name (study, model)\n"
          "  PASS file:line quantity at X = got (expected value ± tol)\n"
          "  FAIL file:line quantity at X = got (expected value ± tol; off by d)\n"
          "  ERROR file:line quantity: why\n"
          "  SKIP file: no expect: list\n"
          "and last, on a line of its own: N passed, N failed\n"
          "\n"
          "Options:\n"
          "  --work DIR     make the run directories under DIR (default: $TMPDIR or /tmp)\n"
          "  --keep         keep the run directories (their paths are printed)\n"
          "  --plots        write plots when a scenario asks for them\n"
          "  -v, --verbose  let the studies print their messages and error traces\n"
          "  -h, --help     this help\n"
          "\n"
          "Examples:\n"
          "  hfdea check tests/scenarios\n"
          "  hfdea check fiber.yaml --keep --work out/check\n"
          "\n",
          HFDEA_CHECK_DEFAULT_REL_TOL);
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_CHECKS_FAILED, HFDEA_EXIT_BAD_INPUT,
                              HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
}

static int unknown_option(const char *option) {
  int n = 0;
  while (check_options_[n]) n++;
  const char *best = hfdea_closest_word(option, check_options_, n);
  fprintf(stderr, "hfdea check: unknown option '%s'", option);
  if (best) fprintf(stderr, "; did you mean '%s'?", best);
  fprintf(stderr, "\nTry 'hfdea check --help'.\n");
  return HFDEA_EXIT_BAD_INPUT;
}

int cli_check(int argc, char **argv, const cli_context *ctx) {
  hfdea_check_options o;
  memset(&o, 0, sizeof o);
  (void)ctx; /* the traces are what --verbose shows */
  const char **paths = calloc(argc > 0 ? (size_t)argc : 1, sizeof *paths);
  if (!paths) return HFDEA_EXIT_INTERNAL;
  int n = 0, only_paths = 0, rc = HFDEA_EXIT_OK, help = 0;
  for (int i = 1; i < argc && rc == HFDEA_EXIT_OK; i++) {
    const char *arg = argv[i];
    if (only_paths || arg[0] != '-') {
      paths[n++] = arg;
    } else if (!strcmp(arg, "--")) {
      only_paths = 1;
    } else if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
      help = 1;
    } else if (!strcmp(arg, "--keep")) {
      o.keep = 1;
    } else if (!strcmp(arg, "--plots")) {
      o.plots = 1;
    } else if (!strcmp(arg, "--verbose") || !strcmp(arg, "-v")) {
      o.verbose = 1;
    } else if (!strcmp(arg, "--work")) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        fprintf(stderr, "hfdea check: --work needs a directory\n");
        rc = HFDEA_EXIT_BAD_INPUT;
      } else {
        o.work_directory = argv[++i];
      }
    } else if (!strncmp(arg, "--work=", strlen("--work=")) && arg[strlen("--work=")]) {
      o.work_directory = arg + strlen("--work=");
    } else {
      rc = unknown_option(arg);
    }
  }
  if (rc == HFDEA_EXIT_OK && help) {
    cli_help_check(stdout);
  } else if (rc == HFDEA_EXIT_OK && n == 0) {
    fprintf(stderr, "hfdea check: no scenario file or directory given\n"
            "Try 'hfdea check --help'.\n");
    rc = HFDEA_EXIT_BAD_INPUT;
  } else if (rc == HFDEA_EXIT_OK) {
    int passed = 0, failed = 0;
    int st = hfdea_check_run(paths, n, &o, stdout, &passed, &failed);
    if (st == HFDEA_ERR_MEMORY || st == HFDEA_ERR_INTERNAL)
      rc = HFDEA_EXIT_INTERNAL;
    else if (st != HFDEA_OK)
      rc = HFDEA_EXIT_BAD_INPUT;
    else if (failed > 0)
      rc = HFDEA_EXIT_CHECKS_FAILED;
  }
  free(paths);
  return rc;
}
