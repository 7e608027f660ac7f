/* hfdea fit -- hyperelastic constants from uniaxial tension data: a table of
 * the fits with R², ready `material:` YAML blocks, and optionally fit.csv,
 * fit.json and a PNG of the data with the fitted curves. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/fit_command.h"
#include "fit/fit.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "output/plot.h"
#include "core/words.h"

enum {
  FIT_N_MODELS = 6,        /* neo-hookean ... ogden (all_models_)         */
  FIT_CURVE_POINTS = 201,  /* points of each fitted curve on the plot     */
  FIT_TEXT = 160,          /* a formatted constant list                   */
  FIT_MESSAGE = 512,       /* a failed fit's reason                       */
  FIT_PLOT_WIDTH = 1500,   /* pixels of the fit and residual panels, and
                              the legend beside them                       */
  FIT_PLOT_HEIGHT = 1000
};
#define STRESS_KPA 1e3
#define STRESS_MPA 1e6
#define STRESS_GPA 1e9
#define SCENARIO_MAX_MODULUS 10e9 /* scenario bound on every modulus (keys.c) */
#define SCENARIO_MAX_JM 1e6       /* scenario bound on Gent's Jm               */
#define SCENARIO_MAX_LOCKING 1e3  /* scenario bound on Arruda-Boyce's locking_stretch */
#define SCENARIO_MAX_ALPHA 100.0  /* scenario bound on |alpha_p| of Ogden      */

static const hfdea_hyper_model all_models_[FIT_N_MODELS] = {
    HFDEA_HYPER_NEO_HOOKEAN, HFDEA_HYPER_MOONEY_RIVLIN, HFDEA_HYPER_YEOH,
    HFDEA_HYPER_GENT,        HFDEA_HYPER_ARRUDA_BOYCE,  HFDEA_HYPER_OGDEN};

typedef struct fit_args {
  const char *file;
  int n_files;
  int wanted[FIT_N_MODELS]; /* nonzero: fit all_models_[i]     */
  int ogden_terms;          /* terms of an Ogden fit (1..3)    */
  const char *output;       /* -o DIR or NULL                  */
  const char *plot;         /* --plot PNG or NULL              */
  int help;
} fit_args;

/* One requested model: its fit or why it failed. */
typedef struct fit_entry {
  hfdea_hyper_model model;
  int rc;                     /* HFDEA_OK or the failure        */
  hfdea_fit_result r;
  char message[FIT_MESSAGE];  /* failure reason, as recorded     */
  const char *short_message;  /* the same without "DATA.csv: "   */
} fit_entry;

typedef struct fit_run {
  const char *file;
  const hfdea_uniaxial_data *d;
  fit_entry e[FIT_N_MODELS];
  int n;
} fit_run;

void cli_help_fit(FILE *out) {
  fprintf(out,
          "hfdea fit -- fit hyperelastic constants to uniaxial tension data\n"
          "\n"
          "Usage:\n"
          "  hfdea fit DATA.csv [--model NAME|all]... [--ogden-terms N] [-o DIR]\n"
          "            [--plot PNG]\n"
          "\n"
          "Fits incompressible uniaxial tension data, nominal stress P against stretch l,\n"
          "  P(l) = 2 (l - l^-2) (dW/dI1 + dW/dI2 / l),\n"
          "with one or more strain energies W (the models of material.hyperelastic):\n"
          "  neo-hookean    {mu}             linear least squares (exact, QR)\n"
          "  mooney-rivlin  {C10, C01}       linear least squares (the paper's Table 2)\n"
          "  yeoh           {C10, C20, C30}  linear least squares\n"
          "  gent           {mu, Jm}         1-D search over Jm, mu exact for each Jm\n"
          "  arruda-boyce   {mu, locking_stretch}  the same search over locking_stretch\n"
          "                                   (mu is the initial shear modulus)\n"
          "  ogden          {mu_p, alpha_p}  N terms (--ogden-terms, default 2): mu_p exact\n"
          "                                   for each alpha_p, Levenberg-Marquardt on the\n"
          "                                   alpha_p from a grid of exponents;\n"
          "                                   W = sum 2 mu_p/alpha_p^2 (l1^a + l2^a + l3^a - 3),\n"
          "                                   initial shear modulus sum mu_p\n"
          "and prints, per model, the constants, R² = 1 - SS_res/SS_tot, the RMS and\n"
          "largest residual and the number of points, then a `material:` YAML block to\n"
          "paste into a scenario.\n"
          "\n"
          "DATA.csv: a header row, then one point per row (C locale numbers, comma\n"
          "separated; a decimal comma is refused). Lines starting with '#' and blank\n"
          "lines are skipped; CRLF and a UTF-8 byte order mark are fine. The header\n"
          "names each column with its unit (case-sensitive: mPa is not MPa):\n"
          "  stretch                        l\n"
          "  strain, strain_pct, strain_%%   the engineering strain l - 1, as a fraction\n"
          "                                 or in percent\n"
          "  nominal_stress_<unit>          nominal (engineering) stress, force per\n"
          "  stress_<unit>                  undeformed area; <unit> Pa, kPa, MPa or GPa\n"
          "  true_stress_<unit>             Cauchy stress s, converted P = s / l\n"
          "One stretch (or strain) and one stress column: any other column, a second\n"
          "stress or both a stretch and a strain are refused (exit 2, the column\n"
          "named), as is a stress without a unit.\n"
          "Example:\n"
          "  strain_pct,stress_kPa\n"
          "  0,0\n"
          "  10,44.3\n"
          "\n"
          "Options:\n"
          "  -m, --model NAME   neo-hookean, mooney-rivlin, yeoh, gent, arruda-boyce,\n"
          "                     ogden, or all (the default); repeatable\n"
          "  --ogden-terms N    terms of the ogden fit, 1 to 3 (default 2)\n"
          "  -o, --output DIR   also write DIR/fit.csv (data and fitted stresses),\n"
          "                     DIR/fit.json (constants and statistics) and DIR/fit.png\n"
          "  --plot PNG         draw the data, the fitted curves and their residuals into PNG\n"
          "  -h, --help         this help\n"
          "\n"
          "Examples:\n"
          "  hfdea fit scenarios/data/uniaxial-sample.csv\n"
          "  hfdea fit tensile.csv --model mooney-rivlin --plot fit.png\n"
          "\n");
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_BAD_INPUT, HFDEA_EXIT_STOPPED,
                              HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
  fprintf(out, "For hfdea fit: 0 means at least one requested model was fitted (the others\n"
               "say why not), 2 includes a model the data cannot determine, 3 means the Gent,\n"
               "Arruda-Boyce or Ogden search could not find its optimum.\n");
}

/* Print a library error: a one-line message for the user's mistakes, the
 * message (the trace with debug) for the rest.  Returns the exit code. */
static int report(int rc, int debug) {
  if (!debug && (rc == HFDEA_ERR_INPUT || rc == HFDEA_ERR_IO || rc == HFDEA_ERR_UNSUPPORTED)) {
    fprintf(stderr, "hfdea fit: %s\n", hfdea_error_message());
    hfdea_error_clear();
  } else {
    hfdea_error_report(stderr, debug);
  }
  return hfdea_status_exit_code(rc);
}

static int add_model(fit_args *a, const char *name) {
  if (!strcmp(name, "all")) {
    for (int i = 0; i < FIT_N_MODELS; i++) a->wanted[i] = 1;
    return HFDEA_EXIT_OK;
  }
  hfdea_hyper_model m;
  if (hfdea_fit_model_parse(name, &m) == HFDEA_OK) {
    for (int i = 0; i < FIT_N_MODELS; i++) a->wanted[i] |= all_models_[i] == m;
    return HFDEA_EXIT_OK;
  }
  const char *names[FIT_N_MODELS + 1];
  for (int i = 0; i < FIT_N_MODELS; i++) names[i] = hfdea_hyper_model_name(all_models_[i]);
  names[FIT_N_MODELS] = "all";
  const char *best = hfdea_closest_word(name, names, FIT_N_MODELS + 1);
  fprintf(stderr, "hfdea fit: unknown model '%s'", name);
  if (best) fprintf(stderr, "; did you mean '%s'?", best);
  fprintf(stderr, " (expected neo-hookean, mooney-rivlin, yeoh, gent, arruda-boyce, ogden or "
          "all)\n");
  return HFDEA_EXIT_BAD_INPUT;
}

static int parse_args(int argc, char **argv, fit_args *a) {
  static const char *const valued[] = {"--model", "-m", "--output", "-o", "--plot",
                                       "--ogden-terms"};
  static const char *const known[] = {"--model", "-m", "--output", "-o", "--plot", "--help",
                                      "-h", "--ogden-terms"};
  enum { N_VALUED = (int)(sizeof valued / sizeof valued[0]),
         N_KNOWN = (int)(sizeof known / sizeof known[0]) };
  memset(a, 0, sizeof *a);
  a->ogden_terms = HFDEA_FIT_OGDEN_DEFAULT_TERMS;
  int only_files = 0, any_model = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    if (only_files || arg[0] != '-' || !strcmp(arg, "-")) {
      if (a->n_files++ == 0) a->file = arg;
      continue;
    }
    if (!strcmp(arg, "--")) {
      only_files = 1;
      continue;
    }
    if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
      a->help = 1;
      continue;
    }
    const char *opt = NULL, *v = NULL;
    for (int k = 0; k < N_VALUED && !opt; k++) {
      const size_t n = strlen(valued[k]);
      if (!strcmp(arg, valued[k])) {
        opt = valued[k];
        if (i + 1 < argc) v = argv[++i];
      } else if (!strncmp(arg, valued[k], n) && arg[n] == '=') {
        opt = valued[k];
        v = arg + n + 1;
      }
    }
    if (!opt) {
      const char *best = hfdea_closest_word(arg, known, N_KNOWN);
      fprintf(stderr, "hfdea fit: unknown option '%s'", arg);
      if (best) fprintf(stderr, "; did you mean '%s'?", best);
      fprintf(stderr, "\nTry 'hfdea fit --help'.\n");
      return HFDEA_EXIT_BAD_INPUT;
    }
    if (!v || !v[0]) {
      fprintf(stderr, "hfdea fit: %s needs a value\nTry 'hfdea fit --help'.\n", opt);
      return HFDEA_EXIT_BAD_INPUT;
    }
    if (!strcmp(opt, "--model") || !strcmp(opt, "-m")) {
      if (add_model(a, v) != HFDEA_EXIT_OK) return HFDEA_EXIT_BAD_INPUT;
      any_model = 1;
    } else if (!strcmp(opt, "--ogden-terms")) {
      if (strlen(v) != 1 || v[0] < '1' || v[0] > '0' + HFDEA_MAX_OGDEN_TERMS) {
        fprintf(stderr, "hfdea fit: --ogden-terms: '%s' is not a number of terms (expected 1 "
                "to %d)\n", v, HFDEA_MAX_OGDEN_TERMS);
        return HFDEA_EXIT_BAD_INPUT;
      }
      a->ogden_terms = v[0] - '0';
    } else if (!strcmp(opt, "--output") || !strcmp(opt, "-o")) {
      a->output = v;
    } else {
      a->plot = v;
    }
  }
  if (!any_model)
    for (int i = 0; i < FIT_N_MODELS; i++) a->wanted[i] = 1;
  return HFDEA_EXIT_OK;
}

/* "64.5 kPa": a stress with the unit that keeps it readable (6 digits). */
static const char *stress_text(double pa, char *buf, size_t n) {
  const double m = fabs(pa);
  if (m >= STRESS_GPA) snprintf(buf, n, "%.6g GPa", pa / STRESS_GPA);
  else if (m >= STRESS_MPA) snprintf(buf, n, "%.6g MPa", pa / STRESS_MPA);
  else if (m >= STRESS_KPA) snprintf(buf, n, "%.6g kPa", pa / STRESS_KPA);
  else snprintf(buf, n, "%.6g Pa", pa);
  return buf;
}

/* The constants as "k1: v1, k2: v2" (sep ": ") or "k1 = v1, ..." (sep " = "). */
static void constants_text(const hfdea_hyperelastic *h, const char *sep, char *buf, size_t n) {
  char a[FIT_TEXT / 4], b[FIT_TEXT / 4], c[FIT_TEXT / 4];
  switch (h->model) {
    case HFDEA_HYPER_NEO_HOOKEAN:
      snprintf(buf, n, "mu%s%s", sep, stress_text(h->mu, a, sizeof a));
      break;
    case HFDEA_HYPER_MOONEY_RIVLIN:
      snprintf(buf, n, "C10%s%s, C01%s%s", sep, stress_text(h->C10, a, sizeof a), sep,
               stress_text(h->C01, b, sizeof b));
      break;
    case HFDEA_HYPER_YEOH:
      snprintf(buf, n, "C10%s%s, C20%s%s, C30%s%s", sep, stress_text(h->C10, a, sizeof a), sep,
               stress_text(h->C20, b, sizeof b), sep, stress_text(h->C30, c, sizeof c));
      break;
    case HFDEA_HYPER_GENT:
      snprintf(buf, n, "mu%s%s, Jm%s%.6g", sep, stress_text(h->mu, a, sizeof a), sep, h->Jm);
      break;
    case HFDEA_HYPER_ARRUDA_BOYCE:
      snprintf(buf, n, "mu%s%s, locking_stretch%s%.6g", sep, stress_text(h->mu, a, sizeof a),
               sep, h->locking_stretch);
      break;
    case HFDEA_HYPER_OGDEN: {
      char mu[FIT_TEXT] = "", al[FIT_TEXT] = "";
      size_t um = 0, ua = 0;
      for (int p = 0; p < h->n_terms; p++) {
        um += (size_t)snprintf(mu + um, sizeof mu - um, "%s%s", p ? ", " : "",
                               stress_text(h->mu_p[p], a, sizeof a));
        ua += (size_t)snprintf(al + ua, sizeof al - ua, "%s%.6g", p ? ", " : "", h->alpha_p[p]);
      }
      snprintf(buf, n, "mu%s[%s], alpha%s[%s]", sep, mu, sep, al);
      break;
    }
  }
}

/* Constants a scenario would refuse (keys.c bounds), as a YAML comment. */
static void print_scenario_notes(const hfdea_hyperelastic *h) {
  const double big = SCENARIO_MAX_MODULUS;
  switch (h->model) {
    case HFDEA_HYPER_NEO_HOOKEAN:
    case HFDEA_HYPER_GENT:
      if (!(h->mu > 0.0 && h->mu <= big)) printf("  # note: a scenario needs 0 < mu <= 10 GPa\n");
      if (h->model == HFDEA_HYPER_GENT && h->Jm > SCENARIO_MAX_JM)
        printf("  # note: a scenario needs Jm <= 1e6 (use neo-hookean: no stiffening seen)\n");
      break;
    case HFDEA_HYPER_MOONEY_RIVLIN:
      if (!(h->C10 > 0.0 && h->C10 <= big)) printf("  # note: a scenario needs 0 < C10 <= 10 GPa\n");
      if (!(h->C01 >= 0.0 && h->C01 <= big))
        printf("  # note: a scenario needs 0 <= C01 <= 10 GPa (try neo-hookean or yeoh)\n");
      break;
    case HFDEA_HYPER_YEOH:
      if (!(h->C10 > 0.0 && h->C10 <= big)) printf("  # note: a scenario needs 0 < C10 <= 10 GPa\n");
      if (!(fabs(h->C20) <= big && fabs(h->C30) <= big))
        printf("  # note: a scenario needs |C20|, |C30| <= 10 GPa\n");
      break;
    case HFDEA_HYPER_ARRUDA_BOYCE:
      if (!(h->mu > 0.0 && h->mu <= big)) printf("  # note: a scenario needs 0 < mu <= 10 GPa\n");
      if (!(h->locking_stretch <= SCENARIO_MAX_LOCKING))
        printf("  # note: a scenario needs locking_stretch <= 1000 (use neo-hookean: no "
               "stiffening seen)\n");
      break;
    case HFDEA_HYPER_OGDEN:
      for (int p = 0; p < h->n_terms; p++) {
        if (!(h->mu_p[p] > 0.0 && h->mu_p[p] <= big))
          printf("  # note: a scenario needs every 0 < mu_p <= 10 GPa (found mu_%d = %g Pa: "
                 "a term that softens; try fewer terms)\n", p + 1, h->mu_p[p]);
        if (!(h->alpha_p[p] != 0.0 && fabs(h->alpha_p[p]) <= SCENARIO_MAX_ALPHA))
          printf("  # note: a scenario needs 0 < |alpha_p| <= 100 (found alpha_%d = %g)\n", p + 1,
                 h->alpha_p[p]);
      }
      break;
  }
}

static void print_report(const fit_run *run) {
  const hfdea_uniaxial_data *d = run->d;
  double lmin = d->stretch[0], lmax = d->stretch[0], pmax = d->stress[0];
  for (int i = 1; i < d->n; i++) {
    lmin = fmin(lmin, d->stretch[i]);
    lmax = fmax(lmax, d->stretch[i]);
    pmax = fmax(pmax, d->stress[i]);
  }
  char s1[FIT_TEXT], s2[FIT_TEXT];
  printf("%s: %d points (lines %d-%d), stretch %.6g to %.6g, nominal stress up to %s "
         "(columns %s, %s)\n\n",
         run->file, d->n, d->line[0], d->line[d->n - 1], lmin, lmax,
         stress_text(pmax, s1, sizeof s1), d->stretch_column, d->stress_column);
  printf("%-14s %-12s %-14s %-14s %5s  %s\n", "model", "R²", "RMS residual", "max residual",
         "n", "constants");
  for (int k = 0; k < run->n; k++) {
    const fit_entry *e = &run->e[k];
    const char *name = hfdea_hyper_model_name(e->model);
    if (e->rc != HFDEA_OK) {
      printf("%-14s no fit: %s\n", name, e->short_message);
      continue;
    }
    char c[FIT_TEXT];
    constants_text(&e->r.h, " = ", c, sizeof c);
    /* "R²" is 3 bytes for 2 columns: the header pads one wider */
    printf("%-14s %-11.8f %-14s %-14s %5d  %s\n", name, e->r.r_squared,
           stress_text(e->r.rms_residual, s1, sizeof s1),
           stress_text(e->r.max_residual, s2, sizeof s2), e->r.n_points, c);
  }
  for (int k = 0; k < run->n; k++) {
    const fit_entry *e = &run->e[k];
    if (e->rc != HFDEA_OK) continue;
    char c[FIT_TEXT];
    constants_text(&e->r.h, ": ", c, sizeof c);
    printf("\n# %s fit of %s: R² = %.8f, RMS residual %s, %d points\n",
           hfdea_hyper_model_name(e->model), run->file, e->r.r_squared,
           stress_text(e->r.rms_residual, s1, sizeof s1), e->r.n_points);
    printf("material:\n  hyperelastic: {model: %s, %s}\n", hfdea_hyper_model_name(e->model), c);
    print_scenario_notes(&e->r.h);
  }
  fflush(stdout);
}

/* ---- files ------------------------------------------------------------------ */

static int write_csv(const fit_run *run, const char *path) {
  const char *cols[2 + FIT_N_MODELS];
  char names[FIT_N_MODELS][HFDEA_FIT_COLUMN_LEN];
  int nc = 0;
  cols[nc++] = "stretch";
  cols[nc++] = "nominal_stress_Pa";
  for (int k = 0; k < run->n; k++) {
    if (run->e[k].rc != HFDEA_OK) continue;
    char *s = names[nc - 2];
    snprintf(s, HFDEA_FIT_COLUMN_LEN, "%s_Pa", hfdea_hyper_model_name(run->e[k].model));
    for (char *p = s; *p; p++)
      if (*p == '-') *p = '_';
    cols[nc++] = s;
  }
  hfdea_csv *csv = NULL;
  HFDEA_CALL(hfdea_csv_open(path, cols, nc, &csv));
  int rc = HFDEA_OK;
  for (int i = 0; i < run->d->n && rc == HFDEA_OK; i++) {
    double row[2 + FIT_N_MODELS];
    int c = 0;
    row[c++] = run->d->stretch[i];
    row[c++] = run->d->stress[i];
    for (int k = 0; k < run->n; k++) {
      if (run->e[k].rc != HFDEA_OK) continue;
      double P = NAN;
      if (hfdea_uniaxial_stress(&run->e[k].r.h, run->d->stretch[i], &P) != HFDEA_OK) P = NAN;
      row[c++] = P;
    }
    rc = hfdea_csv_row(csv, row);
  }
  const int rc_close = hfdea_csv_close(&csv);
  HFDEA_CALL(rc);
  HFDEA_CALL(rc_close);
  return HFDEA_OK;
}

static void json_constant(hfdea_json *j, const char *key, double v) {
  hfdea_json_key(j, key);
  hfdea_json_number(j, v);
}

static int json_body(FILE *f, void *ctx) {
  const fit_run *run = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_json_key(&j, "data");
  hfdea_json_string(&j, run->file);
  hfdea_json_key(&j, "n_points");
  hfdea_json_integer(&j, run->d->n);
  hfdea_json_key(&j, "stretch_column");
  hfdea_json_string(&j, run->d->stretch_column);
  hfdea_json_key(&j, "stress_column");
  hfdea_json_string(&j, run->d->stress_column);
  hfdea_json_key(&j, "fits");
  hfdea_json_array(&j);
  for (int k = 0; k < run->n; k++) {
    const fit_entry *e = &run->e[k];
    const hfdea_hyperelastic *h = &e->r.h;
    hfdea_json_object(&j);
    hfdea_json_key(&j, "model");
    hfdea_json_string(&j, hfdea_hyper_model_name(e->model));
    if (e->rc != HFDEA_OK) {
      hfdea_json_key(&j, "error");
      hfdea_json_string(&j, e->message);
      hfdea_json_close_object(&j);
      continue;
    }
    switch (e->model) {
      case HFDEA_HYPER_NEO_HOOKEAN: json_constant(&j, "mu_Pa", h->mu); break;
      case HFDEA_HYPER_MOONEY_RIVLIN:
        json_constant(&j, "C10_Pa", h->C10);
        json_constant(&j, "C01_Pa", h->C01);
        break;
      case HFDEA_HYPER_YEOH:
        json_constant(&j, "C10_Pa", h->C10);
        json_constant(&j, "C20_Pa", h->C20);
        json_constant(&j, "C30_Pa", h->C30);
        break;
      case HFDEA_HYPER_GENT:
        json_constant(&j, "mu_Pa", h->mu);
        json_constant(&j, "Jm", h->Jm);
        break;
      case HFDEA_HYPER_ARRUDA_BOYCE:
        json_constant(&j, "mu_Pa", h->mu);
        json_constant(&j, "locking_stretch", h->locking_stretch);
        break;
      case HFDEA_HYPER_OGDEN:
        hfdea_json_key(&j, "mu_Pa");
        hfdea_json_array(&j);
        for (int p = 0; p < h->n_terms; p++) hfdea_json_number(&j, h->mu_p[p]);
        hfdea_json_close_array(&j);
        hfdea_json_key(&j, "alpha");
        hfdea_json_array(&j);
        for (int p = 0; p < h->n_terms; p++) hfdea_json_number(&j, h->alpha_p[p]);
        hfdea_json_close_array(&j);
        break;
    }
    json_constant(&j, "r_squared", e->r.r_squared);
    json_constant(&j, "rms_residual_Pa", e->r.rms_residual);
    json_constant(&j, "max_residual_Pa", e->r.max_residual);
    hfdea_json_key(&j, "n_points");
    hfdea_json_integer(&j, e->r.n_points);
    hfdea_json_close_object(&j);
  }
  hfdea_json_close_array(&j);
  hfdea_json_end(&j);
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

/* The fits on top (data as points, each model as a curve) and their
 * residuals below (fit - data at each point, same unit and colour): an R²
 * of 0.998 hides systematic misfits that the residuals show. */
static int write_plot(const fit_run *run, const char *png) {
  const hfdea_uniaxial_data *d = run->d;
  double lmin = d->stretch[0], lmax = d->stretch[0], pmax = 0.0;
  for (int i = 0; i < d->n; i++) {
    lmin = fmin(lmin, d->stretch[i]);
    lmax = fmax(lmax, d->stretch[i]);
    pmax = fmax(pmax, fabs(d->stress[i]));
  }
  const double scale = pmax >= STRESS_MPA ? STRESS_MPA : pmax >= STRESS_KPA ? STRESS_KPA : 1.0;
  const char *unit = scale == STRESS_MPA ? "MPa" : scale == STRESS_KPA ? "kPa" : "Pa";
  double *y = malloc(sizeof(double) * (size_t)d->n * (1 + FIT_N_MODELS));
  double cx[FIT_CURVE_POINTS], cy[FIT_N_MODELS][FIT_CURVE_POINTS];
  char labels[FIT_N_MODELS + 1][FIT_TEXT], ylabel[FIT_TEXT], rlabel[FIT_TEXT], title[FIT_TEXT];
  if (!y) HFDEA_ERROR(HFDEA_ERR_MEMORY, "plot: %d points", d->n);
  for (int i = 0; i < d->n; i++) y[i] = d->stress[i] / scale;
  for (int i = 0; i < FIT_CURVE_POINTS; i++)
    cx[i] = lmin + (lmax - lmin) * i / (FIT_CURVE_POINTS - 1);
  hfdea_plot_series s[FIT_N_MODELS + 1], res[FIT_N_MODELS];
  memset(s, 0, sizeof s);
  memset(res, 0, sizeof res);
  snprintf(labels[0], sizeof labels[0], "data (%d points)", d->n);
  s[0] = (hfdea_plot_series){d->n, d->stretch, y, labels[0], HFDEA_PLOT_POINTS,
                             HFDEA_PLOT_AXIS_LEFT, HFDEA_PLOT_COLOR_BLACK, 0, 0};
  int ns = 1;
  for (int k = 0; k < run->n; k++) {
    const fit_entry *e = &run->e[k];
    if (e->rc != HFDEA_OK) continue;
    const hfdea_plot_color color = (hfdea_plot_color)(HFDEA_PLOT_COLOR_BLUE + ns - 1);
    for (int i = 0; i < FIT_CURVE_POINTS; i++) {
      double P = NAN;
      if (hfdea_uniaxial_stress(&e->r.h, cx[i], &P) != HFDEA_OK) P = NAN;
      cy[ns - 1][i] = P / scale;
    }
    double *r = y + (size_t)ns * d->n;
    for (int i = 0; i < d->n; i++) {
      double P = NAN;
      if (hfdea_uniaxial_stress(&e->r.h, d->stretch[i], &P) != HFDEA_OK) P = NAN;
      r[i] = (P - d->stress[i]) / scale;
    }
    snprintf(labels[ns], sizeof labels[ns], "%s (R#u2#d = %.5f)",
             hfdea_hyper_model_name(e->model), e->r.r_squared);
    s[ns] = (hfdea_plot_series){FIT_CURVE_POINTS, cx, cy[ns - 1], labels[ns], HFDEA_PLOT_LINE,
                                HFDEA_PLOT_AXIS_LEFT, color, 0, 0};
    res[ns - 1] = (hfdea_plot_series){d->n, d->stretch, r, NULL, HFDEA_PLOT_LINE_POINTS,
                                      HFDEA_PLOT_AXIS_LEFT, color, 0, (ns - 1) % 4};
    ns++;
  }
  const char *base = strrchr(run->file, '/');
  snprintf(title, sizeof title, "uniaxial tension fit: %s", base ? base + 1 : run->file);
  snprintf(ylabel, sizeof ylabel, "nominal stress (%s)", unit);
  snprintf(rlabel, sizeof rlabel, "fit - data (%s)", unit);
  const hfdea_plot_mark zero = {.horizontal = 1, .at = 0.0, .color = HFDEA_PLOT_COLOR_GREY};
  hfdea_plot_spec panels[2];
  memset(panels, 0, sizeof panels);
  panels[0].title = title;
  panels[0].x_label = ns > 1 ? NULL : "stretch λ"; /* alone: no residual panel below */
  panels[0].y_label = ylabel;
  panels[0].series = s;
  panels[0].n_series = ns;
  panels[0].legend = ns > 1 ? HFDEA_PLOT_LEGEND_OUTSIDE : HFDEA_PLOT_LEGEND_AUTO; /* the data keep the box */
  panels[1].x_label = "stretch λ";
  panels[1].y_label = rlabel;
  panels[1].series = res;
  panels[1].n_series = ns - 1;
  panels[1].legend = HFDEA_PLOT_LEGEND_NONE;
  panels[1].marks = &zero;
  panels[1].n_marks = 1;
  const int rc = ns > 1 ? hfdea_plot_panels(panels, 2, FIT_PLOT_WIDTH, FIT_PLOT_HEIGHT, png)
                        : hfdea_plot_lines(&panels[0], png);
  free(y);
  HFDEA_CALL(rc);
  return HFDEA_OK;
}

static int write_outputs(const fit_run *run, const fit_args *a) {
  char path[HFDEA_PATH_LEN];
  if (a->output) {
    HFDEA_CALL(hfdea_output_mkdir(a->output));
    HFDEA_CALL(hfdea_output_path(path, sizeof path, a->output, "fit.csv"));
    HFDEA_CALL(write_csv(run, path));
    HFDEA_CALL(hfdea_output_path(path, sizeof path, a->output, "fit.json"));
    HFDEA_CALL(hfdea_output_write_atomic(path, json_body, (void *)run));
    if (!a->plot) {
      HFDEA_CALL(hfdea_output_path(path, sizeof path, a->output, "fit.png"));
      HFDEA_CALL(write_plot(run, path));
    }
  }
  if (a->plot) HFDEA_CALL(write_plot(run, a->plot));
  return HFDEA_OK;
}

int cli_fit(int argc, char **argv, const cli_context *ctx) {
  fit_args a;
  int rc = parse_args(argc, argv, &a);
  if (rc != HFDEA_EXIT_OK) return rc;
  if (a.help) {
    cli_help_fit(stdout);
    return HFDEA_EXIT_OK;
  }
  if (a.n_files != 1) {
    fprintf(stderr, "hfdea fit: %s (found %d files; expected exactly one DATA.csv)\n"
            "Try 'hfdea fit --help'.\n", a.n_files ? "one data file at a time" :
            "no data file given", a.n_files);
    return HFDEA_EXIT_BAD_INPUT;
  }
  hfdea_uniaxial_data d;
  int st = hfdea_uniaxial_read(a.file, &d);
  if (st != HFDEA_OK) return report(st, ctx->debug);
  if (d.n == 0) {
    fprintf(stderr, "hfdea fit: %s:%d: no data rows after the header (expected one point "
            "per row)\n", a.file, d.header_line);
    hfdea_uniaxial_free(&d);
    return HFDEA_EXIT_BAD_INPUT;
  }
  fit_run run = {a.file, &d, {{0}}, 0};
  int n_ok = 0, first_fail = HFDEA_OK;
  for (int i = 0; i < FIT_N_MODELS; i++) {
    if (!a.wanted[i]) continue;
    fit_entry *e = &run.e[run.n++];
    e->model = all_models_[i];
    e->rc = hfdea_fit_uniaxial_terms(&d, e->model, a.ogden_terms, &e->r);
    if (e->rc == HFDEA_OK) {
      n_ok++;
    } else if (e->rc == HFDEA_ERR_MEMORY || e->rc == HFDEA_ERR_INTERNAL) {
      rc = report(e->rc, ctx->debug);
      hfdea_uniaxial_free(&d);
      return rc;
    } else {
      snprintf(e->message, sizeof e->message, "%s", hfdea_error_message());
      /* the table drops the repeated "DATA.csv: " prefix */
      const size_t nf = strlen(a.file);
      e->short_message = e->message;
      if (!strncmp(e->message, a.file, nf) && !strncmp(e->message + nf, ": ", 2))
        e->short_message = e->message + nf + 2;
      const char *model_name = hfdea_hyper_model_name(e->model);
      const size_t nm = strlen(model_name);
      if (!strncmp(e->short_message, model_name, nm) && !strncmp(e->short_message + nm, ": ", 2))
        e->short_message += nm + 2;
      hfdea_error_clear();
      if (first_fail == HFDEA_OK) first_fail = e->rc;
    }
  }
  if (n_ok == 0) {
    for (int k = 0; k < run.n; k++)
      if (strstr(run.e[k].message, hfdea_hyper_model_name(run.e[k].model)))
        fprintf(stderr, "hfdea fit: %s\n", run.e[k].message);
      else
        fprintf(stderr, "hfdea fit: %s (%s)\n", run.e[k].message,
                hfdea_hyper_model_name(run.e[k].model));
    hfdea_uniaxial_free(&d);
    return hfdea_status_exit_code(first_fail);
  }
  print_report(&run);
  st = write_outputs(&run, &a);
  rc = st == HFDEA_OK ? HFDEA_EXIT_OK : report(st, ctx->debug);
  hfdea_uniaxial_free(&d);
  return rc;
}
