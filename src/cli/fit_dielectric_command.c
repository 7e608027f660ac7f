/* hfdea fit-dielectric -- Debye terms from a dielectric spectrum: the fitted
 * instantaneous permittivity and terms with R², and the `material:` lines a
 * scenario takes them in (relative_permittivity is ε∞, each term one item of
 * dielectric_relaxation).  The fit itself is src/fit/fit_debye.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/fit_command.h"
#include "core/constants.h"
#include "fit/fit.h"
#include "hfdea/status.h"

#define MAX_DEBYE_DELTA 1e5 /* scenario bound on a term's delta_permittivity (keys.c) */
#define MAX_DEBYE_TIME 1e9  /* s, scenario bound on its relaxation_time              */

void cli_help_fit_dielectric(FILE *out) {
  fprintf(out,
          "Usage: hfdea fit-dielectric DRS.csv [--terms N]\n"
          "\n"
          "Fit Debye terms to a dielectric spectrum (broadband dielectric spectroscopy):\n"
          "  eps*(w) = eps_inf + sum_k delta_k / (1 + i w tau_k),   w = 2 pi f,\n"
          "with eps* = eps' - i eps'' the relative permittivity. The amplitudes are exact\n"
          "least squares for any relaxation times (variable projection); the times are\n"
          "found by a scan of the measured band and Levenberg-Marquardt. Prints eps_inf,\n"
          "each term, R² (over the real and loss parts together) and the scenario lines:\n"
          "relative_permittivity is eps_inf, material.dielectric_relaxation the terms.\n"
          "\n"
          "DRS.csv: a header naming the columns with their units, one frequency per row:\n"
          "  frequency_<unit>     Hz, kHz, MHz, mHz\n"
          "  permittivity_real    eps', the relative permittivity's real part\n"
          "  permittivity_imag    eps'' >= 0, the loss (eps* = eps' - i eps'')\n"
          "Blank lines and lines starting with # are skipped; another column is refused.\n"
          "\n"
          "Options:\n"
          "  --terms N    Debye terms to fit, 1 to %d (default 1)\n"
          "  -h, --help   this text\n"
          "\n"
          "Example:\n"
          "  hfdea fit-dielectric silicone-drs.csv --terms 2\n"
          "\n", HFDEA_MAX_DEBYE_TERMS);
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_BAD_INPUT, HFDEA_EXIT_STOPPED,
                              HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
  fprintf(out, "For hfdea fit-dielectric: 2 also means the spectrum cannot determine the\n"
               "terms asked for, 3 that no fit was found.\n");
}

/* The options; returns an exit code (HFDEA_EXIT_OK to go on). */
static int parse(int argc, char **argv, const char **file, int *terms, int *help) {
  static const char *const known[] = {"--terms", "--help", "-h", NULL};
  int n_files = 0;
  *terms = 1;
  *help = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i], *v = NULL;
    if (arg[0] != '-' || !strcmp(arg, "-")) {
      if (n_files++ == 0) *file = arg;
      continue;
    }
    if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
      *help = 1;
      return HFDEA_EXIT_OK;
    }
    if (!strcmp(arg, "--terms")) v = i + 1 < argc ? argv[++i] : NULL;
    else if (!strncmp(arg, "--terms=", 8)) v = arg + 8;
    else {
      char name[64]; /* "--tems=2" is matched as "--tems" */
      snprintf(name, sizeof name, "%.*s", (int)strcspn(arg, "="), arg);
      return cli_unknown_option("fit-dielectric", name, known);
    }
    char *end = NULL;
    const long t = v ? strtol(v, &end, 10) : 0;
    /* the range is the fit's to refuse, with the file named */
    if (!v || !*v || *end || t < 0 || t > HFDEA_MAX_DEBYE_TERMS + 1) {
      fprintf(stderr, "hfdea fit-dielectric: --terms: '%s' is not a number of terms (expected "
              "1 to %d)\n", v ? v : "", HFDEA_MAX_DEBYE_TERMS);
      return HFDEA_EXIT_BAD_INPUT;
    }
    *terms = (int)t;
  }
  if (n_files != 1) {
    fprintf(stderr, "hfdea fit-dielectric: %s (found %d files; expected exactly one DRS.csv)\n"
            "Try 'hfdea fit-dielectric --help'.\n",
            n_files ? "one spectrum at a time" : "no spectrum given", n_files);
    return HFDEA_EXIT_BAD_INPUT;
  }
  return HFDEA_EXIT_OK;
}

/* "1.5 ms": a time in the unit that keeps it readable. */
static const char *time_text(double s, char *buf, size_t n) {
  static const struct { double scale; const char *unit; } u[] = {
      {1.0, "s"}, {1e-3, "ms"}, {1e-6, "us"}, {1e-9, "ns"}};
  int k = 0;
  while (k < 3 && fabs(s) < u[k].scale) k++;
  snprintf(buf, n, "%.6g %s", s / u[k].scale, u[k].unit);
  return buf;
}

static void print_fit(const char *file, const hfdea_debye_fit *f) {
  char t[64];
  printf("%s: %d point%s, %d Debye term%s\n", file, f->n_points, f->n_points == 1 ? "" : "s",
         f->n_terms, f->n_terms == 1 ? "" : "s");
  printf("  eps_inf  %.6g\n", f->eps_inf);
  for (int k = 0; k < f->n_terms; k++)
    printf("  term %d   delta %.6g  tau %s  (loss peak at %.6g Hz)\n", k + 1,
           f->term[k].delta_permittivity, time_text(f->term[k].relaxation_time, t, sizeof t),
           1.0 / (HFDEA_TWO_PI * f->term[k].relaxation_time));
  double eps_s = f->eps_inf;
  for (int k = 0; k < f->n_terms; k++) eps_s += f->term[k].delta_permittivity;
  printf("  eps_s    %.6g (static: eps_inf + sum delta)\n", eps_s);
  printf("  R² = %.10f, rms residual %.4g, max residual %.4g\n", f->r_squared,
         f->rms_residual, f->max_residual);
  printf("\nScenario lines:\n  material:\n    relative_permittivity: %.6g\n"
         "    dielectric_relaxation:\n", f->eps_inf);
  for (int k = 0; k < f->n_terms; k++)
    printf("      - {delta_permittivity: %.6g, relaxation_time: %s}\n",
           f->term[k].delta_permittivity, time_text(f->term[k].relaxation_time, t, sizeof t));
  int notes = 0;
  if (!(f->eps_inf >= 1.0))
    printf("%s  relative_permittivity %.6g < 1 is refused by a scenario\n",
           notes++ ? "" : "Notes:\n", f->eps_inf);
  for (int k = 0; k < f->n_terms; k++)
    if (!(f->term[k].delta_permittivity > 0.0 &&
          f->term[k].delta_permittivity <= MAX_DEBYE_DELTA &&
          f->term[k].relaxation_time <= MAX_DEBYE_TIME))
      printf("%s  term %d is outside a scenario's range (0 < delta <= 1e5, tau <= 1e9 s): "
             "a scenario refuses it; fit fewer terms\n", notes++ ? "" : "Notes:\n", k + 1);
}

int cli_fit_dielectric(int argc, char **argv, const cli_context *ctx) {
  const char *file = NULL;
  int terms, help;
  int rc = parse(argc, argv, &file, &terms, &help);
  if (rc != HFDEA_EXIT_OK) return rc;
  if (help) {
    cli_help_fit_dielectric(stdout);
    return HFDEA_EXIT_OK;
  }
  hfdea_dielectric_data d;
  int st = hfdea_dielectric_read(file, &d);
  hfdea_debye_fit fit;
  if (st == HFDEA_OK) st = hfdea_fit_debye(&d, terms, &fit);
  if (st == HFDEA_OK) print_fit(file, &fit);
  hfdea_dielectric_free(&d);
  if (st == HFDEA_OK) return HFDEA_EXIT_OK;
  if (!ctx->debug && (st == HFDEA_ERR_INPUT || st == HFDEA_ERR_IO)) {
    fprintf(stderr, "hfdea fit-dielectric: %s\n", hfdea_error_message());
    hfdea_error_clear();
  } else {
    hfdea_error_report(stderr, ctx->debug);
  }
  return hfdea_status_exit_code(st);
}
