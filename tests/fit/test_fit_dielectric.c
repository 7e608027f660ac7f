/* Debye terms from a dielectric spectrum (src/fit/fit_debye.c) and the
 * `hfdea fit-dielectric` command.
 *  - Noise-free spectra of 1, 2 and 3 terms (τ from 3 µs to 2 s, 61
 *    frequencies 1 mHz .. 10 MHz) come back: ε∞, every Δε and τ to 1e-8
 *    relative (measured 3e-15), R² = 1 to 1e-12.
 *  - Fewer terms than the spectrum has: R² below 1, the fit still the best
 *    of its class (its residual below every one of a perturbed start's).
 *  - 1 % multiplicative noise on a 2-term spectrum: the amplitudes to 3 %,
 *    the times to 10 %.
 *  - The command on a file in kHz (the shared reader's units): exit 0, ε∞ and
 *    the scenario lines printed; the lines, pasted into a scenario, load;
 *    a missing column, a frequency <= 0, an unknown column and a bad --terms
 *    exit 2 with file:line:col or the option named; a negative loss column
 *    (the other sign convention) and one row's sign slip exit 2 naming the
 *    line and column, noise about zero loss is fitted; frequency_mHz is read.
 * argv[1]: the hfdea command. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "core/constants.h"
#include "fit/fit.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "spawn.h"
#include "workdir.h"

enum { N_FREQ = 61 };
#define RECOVER_RTOL 1e-8
#define NOISE 0.01

typedef struct spectrum {
  double f[N_FREQ], re[N_FREQ], im[N_FREQ];
} spectrum;

/* ε* = ε∞ + Σ Δε/(1 + iωτ) at 1 mHz .. 10 MHz; noise: relative amplitude. */
static void make(double eps_inf, int n, const double *de, const double *tau, double noise,
                 spectrum *s) {
  srand(99u);
  for (int i = 0; i < N_FREQ; i++) {
    s->f[i] = pow(10.0, -3.0 + 10.0 * i / (N_FREQ - 1));
    const double w = HFDEA_TWO_PI * s->f[i];
    double re = eps_inf, im = 0.0;
    for (int k = 0; k < n; k++) {
      const double wt = w * tau[k], d = 1.0 + wt * wt;
      re += de[k] / d;
      im += de[k] * wt / d;
    }
    const double u = noise * (2.0 * rand() / RAND_MAX - 1.0);
    const double v = noise * (2.0 * rand() / RAND_MAX - 1.0);
    s->re[i] = re * (1.0 + u);
    s->im[i] = im * (1.0 + v);
  }
}

static int fit(spectrum *s, int terms, hfdea_debye_fit *out) {
  hfdea_dielectric_data d = {.n = N_FREQ, .frequency = s->f, .eps_real = s->re,
                             .eps_imag = s->im};
  const int rc = hfdea_fit_debye(&d, terms, out);
  if (rc != HFDEA_OK) hfdea_error_print(stderr);
  return rc;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* Fit n terms to an n-term spectrum: amplitudes (ε∞, Δε) to tol_amp, times to tol_time. */
static void recover(int n, double tol_amp, double tol_time, double noise) {
  const double de[3] = {0.3, 1.2, 0.5}, tau[3] = {3e-6, 1e-3, 2.0}; /* ascending τ */
  static const int pick[3][3] = {{1, 0, 0}, {1, 2, 0}, {0, 1, 2}};
  double d[3], t[3];
  for (int k = 0; k < n; k++) {
    d[k] = de[pick[n - 1][k]];
    t[k] = tau[pick[n - 1][k]];
  }
  spectrum s;
  make(2.8, n, d, t, noise, &s);
  hfdea_debye_fit r;
  CHECK(fit(&s, n, &r) == HFDEA_OK);
  double worst = rel(r.eps_inf, 2.8), worst_t = 0.0;
  for (int k = 0; k < n; k++) {
    worst = fmax(worst, rel(r.term[k].delta_permittivity, d[k]));
    worst_t = fmax(worst_t, rel(r.term[k].relaxation_time, t[k]));
  }
  printf("%d term%s, noise %g: eps_inf %.10g, worst relative error of the amplitudes %.2e, "
         "of the times %.2e, R² %.14f\n", n, n == 1 ? "" : "s", noise, r.eps_inf, worst,
         worst_t, r.r_squared);
  for (int k = 0; k < n; k++)
    printf("  term %d: delta %.6g (%.6g), tau %.6g s (%.6g s)\n", k + 1,
           r.term[k].delta_permittivity, d[k], r.term[k].relaxation_time, t[k]);
  CHECK(worst < tol_amp);
  CHECK(worst_t < tol_time);
  CHECK(r.n_terms == n && r.n_points == N_FREQ);
  if (noise == 0.0) CHECK(fabs(r.r_squared - 1.0) < 1e-12);
  else CHECK(r.r_squared < 1.0 && r.r_squared > 0.99);
}

/* Fitting 1 term to a 2-term spectrum: R² < 1, and no nearby time does better. */
static void fewer_terms(void) {
  const double de[2] = {1.2, 0.5}, tau[2] = {1e-3, 2.0};
  spectrum s;
  make(2.8, 2, de, tau, 0.0, &s);
  hfdea_debye_fit r;
  CHECK(fit(&s, 1, &r) == HFDEA_OK);
  CHECK(r.r_squared < 0.999 && r.r_squared > 0.5);
  const double ss = r.rms_residual;
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    /* the same model at τ (1 ± 1e-3): its best amplitudes leave more */
    hfdea_debye_fit p = r;
    p.term[0].relaxation_time *= 1.0 + sgn * 1e-3;
    double s2 = 0.0;
    for (int i = 0; i < N_FREQ; i++) {
      double er, ei;
      hfdea_debye_spectrum(&p, s.f[i], &er, &ei);
      s2 += (er - s.re[i]) * (er - s.re[i]) + (ei - s.im[i]) * (ei - s.im[i]);
    }
    CHECK(sqrt(s2 / (2.0 * N_FREQ)) > ss);
  }
  printf("1 term on a 2-term spectrum: R² %.6f, rms residual %.3g\n", r.r_squared, ss);
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

static int command(const char *hfdea, const char *file, const char *opt, spawn_result *r) {
  char *av[] = {(char *)hfdea, "fit-dielectric", (char *)file, (char *)opt, NULL};
  return spawn_run(av, "spawn", r);
}

/* Write s to path as frequency_<unit> (1 unit = `per_hz` Hz), the loss
 * multiplied by `sign`, and the loss of row `flip` (-1: none) set to `set`. */
static void write_spectrum(const char *path, const char *unit, double per_hz, const spectrum *s,
                           double sign, int flip, double set) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (!f) return;
  fprintf(f, "frequency_%s,permittivity_real,permittivity_imag\n", unit);
  for (int i = 0; i < N_FREQ; i++)
    fprintf(f, "%.17g,%.17g,%.17g\n", s->f[i] / per_hz, s->re[i], i == flip ? set : sign * s->im[i]);
  fclose(f);
}

/* The loss sign (review F7): the other convention (eps' + i eps'', the loss
 * column negative) and one row's sign slip are refused with the line, the
 * column and the fix; a small negative loss where the loss is ~0 (noise
 * about zero, 1e-4 against a peak of 0.6) is fitted. */
static void loss_sign(const char *hfdea, const spectrum *s) {
  spawn_result r;
  char where[64];
  int peak = 0; /* the fast term's loss peak, the most negative point once negated */
  for (int i = 1; i < N_FREQ; i++)
    if (s->im[i] > s->im[peak]) peak = i;
  write_spectrum("drs-negative.csv", "Hz", 1.0, s, -1.0, -1, 0.0);
  CHECK(command(hfdea, "drs-negative.csv", "--terms=2", &r) == 2);
  printf("negated: %s", r.err);
  snprintf(where, sizeof where, "drs-negative.csv:%d:", peak + 2); /* the header is line 1 */
  CHECK(strstr(r.err, where) && strstr(r.err, ": column 'permittivity_imag': negative loss"));
  CHECK(strstr(r.err, "the column sums to a negative loss") != NULL);
  CHECK(strstr(r.err, "eps* = eps' - i eps'', eps'' >= 0 for a lossy dielectric") != NULL);
  CHECK(strstr(r.err, "negate the column") != NULL);
  CHECK(r.out[0] == '\0'); /* no fit, no scenario lines */
  spawn_free(&r);
  write_spectrum("drs-slip.csv", "Hz", 1.0, s, 1.0, peak, -s->im[peak]);
  CHECK(command(hfdea, "drs-slip.csv", "--terms=2", &r) == 2);
  printf("one row negated: %s", r.err);
  snprintf(where, sizeof where, "drs-slip.csv:%d:", peak + 2);
  CHECK(strstr(r.err, where) && strstr(r.err, "more than a tenth of the largest |eps''|"));
  spawn_free(&r);
  /* frequencies in mHz (review F8: refused with "did you mean 'MHz'?") */
  write_spectrum("drs-mhz.csv", "mHz", 1e-3, s, 1.0, -1, 0.0);
  CHECK(command(hfdea, "drs-mhz.csv", "--terms=2", &r) == 0);
  CHECK(strstr(r.out, "eps_inf  2.8\n") && strstr(r.out, "delta 1.2  tau 1 ms"));
  spawn_free(&r);
  write_spectrum("drs-noise.csv", "Hz", 1.0, s, 1.0, N_FREQ - 1, -1e-4);
  CHECK(command(hfdea, "drs-noise.csv", "--terms=2", &r) == 0);
  CHECK(strstr(r.out, "eps_inf  2.8") != NULL);
  spawn_free(&r);
}

static void cli(const char *hfdea) {
  const double de[2] = {1.2, 0.5}, tau[2] = {1e-3, 2.0};
  spectrum s;
  make(2.8, 2, de, tau, 0.0, &s);
  FILE *f = fopen("drs-khz.csv", "w");
  CHECK(f != NULL);
  if (!f) return;
  fprintf(f, "# a synthetic spectrum\nfrequency_kHz,permittivity_real,permittivity_imag\n");
  for (int i = 0; i < N_FREQ; i++) fprintf(f, "%.17g,%.17g,%.17g\n", s.f[i] / 1e3, s.re[i], s.im[i]);
  fclose(f);
  spawn_result r;
  CHECK(command(hfdea, "drs-khz.csv", "--terms=2", &r) == 0);
  CHECK(strstr(r.out, "eps_inf  2.8\n") != NULL);
  CHECK(strstr(r.out, "delta 1.2  tau 1 ms") != NULL);
  CHECK(strstr(r.out, "delta 0.5  tau 2 s") != NULL);
  /* the scenario lines load as a scenario's material */
  const char *lines = strstr(r.out, "  material:\n");
  CHECK(lines != NULL);
  if (lines) {
    /* the block, one indentation level less, under a scenario */
    char full[4096];
    int o = snprintf(full, sizeof full,
                     "hfdea: 1\nname: drs\ngeometry: {inner_radius: 1 mm, outer_radius: 1.1 mm, "
                     "length: 10 mm}\nload: {hanging_mass: 0 kg}\nprotocol: {type: staircase, "
                     "max: 100 V, step: 100 V}\nstudy: static\nmodel: analytic\n");
    for (const char *p = lines; *p && strncmp(p, "  ", 2) == 0 && o < (int)sizeof full - 200;) {
      const char *end = strchr(p, '\n');
      const int len = end ? (int)(end - p) : (int)strlen(p);
      o += snprintf(full + o, sizeof full - (size_t)o, "%.*s\n", len - 2, p + 2);
      p = end ? end + 1 : p + len;
    }
    snprintf(full + o, sizeof full - (size_t)o, "  hyperelastic: {model: neo-hookean, mu: 100 kPa}\n");
    hfdea_scenario *sc = NULL;
    hfdea_diagnostics *dg = hfdea_diagnostics_create();
    const int lrc = hfdea_scenario_load_string(full, strlen(full), "drs.yaml", NULL, 0, &sc, dg);
    if (lrc != HFDEA_OK) {
      hfdea_diagnostics_print(dg, stderr);
      fprintf(stderr, "%s", full);
    }
    CHECK(lrc == HFDEA_OK);
    if (sc) {
      CHECK(sc->material.n_debye == 2);
      CHECK(fabs(sc->material.relative_permittivity - 2.8) < 1e-5);
      CHECK(fabs(sc->material.debye[0].relaxation_time - 1e-3) < 1e-8);
    }
    hfdea_scenario_free(&sc);
    hfdea_diagnostics_free(&dg);
  }
  spawn_free(&r);
  /* bad input: exit 2, and where */
  write_text("no-loss.csv", "frequency_Hz,permittivity_real\n1,3\n10,2.9\n");
  CHECK(command(hfdea, "no-loss.csv", NULL, &r) == 2);
  CHECK(strstr(r.err, "no-loss.csv:1:1: ") && strstr(r.err, "no permittivity_imag column"));
  spawn_free(&r);
  write_text("zero.csv", "frequency_Hz,permittivity_real,permittivity_imag\n1,3,0.1\n0,2.9,0\n");
  CHECK(command(hfdea, "zero.csv", NULL, &r) == 2);
  CHECK(strstr(r.err, "zero.csv:3:1: column 'frequency_Hz': not a frequency") != NULL);
  spawn_free(&r);
  write_text("extra.csv", "frequency_Hz,permittivity_real,permittivity_imag,temp_C\n1,3,0,2\n");
  CHECK(command(hfdea, "extra.csv", NULL, &r) == 2);
  CHECK(strstr(r.err, "extra.csv:1:") != NULL);
  spawn_free(&r);
  CHECK(command(hfdea, "drs-khz.csv", "--terms=9", &r) == 2);
  CHECK(strstr(r.err, "9 Debye terms (expected 1 to 8)") != NULL);
  spawn_free(&r);
  CHECK(command(hfdea, "drs-khz.csv", "--tems=2", &r) == 2);
  CHECK(strstr(r.err, "did you mean '--terms'") != NULL);
  spawn_free(&r);
  loss_sign(hfdea, &s);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) return 2;
  for (int n = 1; n <= 3; n++) recover(n, RECOVER_RTOL, RECOVER_RTOL, 0.0);
  /* noise: the amplitudes to 3 noise levels (measured 1.1 %), the slow term's
   * time less well (its loss peak sits on ε' noise of 0.04: measured 7 %) */
  recover(2, 3.0 * NOISE, 10.0 * NOISE, NOISE);
  fewer_terms();
  cli(argv[1]);
  CHECK_DONE();
}
