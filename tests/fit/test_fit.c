/* src/fit: exact recovery of known constants from noise-free synthetic data,
 * sensible fits of noisy data, the stress formula against material.h, and
 * every bad-data error naming its file and line.
 * argv[1]: scenarios/data/uniaxial-sample.csv. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fit_synth.h"
#include "fit/fit.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "workdir.h"

enum { N_GRID = 21 };
#define STRETCH_STEP 0.05      /* λ = 1, 1.05, ..., 2 (the paper's Fig. 3 range) */
#define LINEAR_TOL 1e-12       /* relative error of exact least squares          */
#define GENT_TOL 1e-6          /* relative error of the Gent search              */
#define R2_TOL 1e-12
#define NOISE 0.01             /* ±1 % multiplicative, deterministic             */
#define NOISE_FREQ 7.0         /* noise factor 1 + NOISE sin(NOISE_FREQ i)        */

static double rel(double got, double want) { return fabs(got - want) / fabs(want); }

/* Data from `h` on the grid, through hfdea_uniaxial_stress (material.h). */
static void synth(const hfdea_hyperelastic *h, double noise, double *l, double *P,
                  hfdea_uniaxial_data *d) {
  fit_synth(h, N_GRID, 1.0, STRETCH_STEP, noise, NOISE_FREQ, l, P, d);
}

static void test_stress_formula(void) {
  const hfdea_hyperelastic mr = {.model = HFDEA_HYPER_MOONEY_RIVLIN, .C10 = 64.5e3, .C01 = 17.3e3};
  const hfdea_hyperelastic ye = {.model = HFDEA_HYPER_YEOH, .C10 = 60e3, .C20 = -2e3, .C30 = 500};
  const hfdea_hyperelastic ge = {.model = HFDEA_HYPER_GENT, .mu = 150e3, .Jm = 8};
  const hfdea_hyperelastic *hs[] = {&mr, &ye, &ge};
  for (int k = 0; k < 3; k++)
    for (double l = 0.6; l < 2.6; l += 0.1) {
      double P, m[3];
      const double lam[3] = {1.0 / sqrt(l), l, 1.0 / sqrt(l)}; /* (r, z, θ) */
      CHECK(hfdea_uniaxial_stress(hs[k], l, &P) == HFDEA_OK);
      CHECK(hfdea_principal_tensions(hs[k], lam, m) == HFDEA_OK);
      /* σ_z - σ_r = m_z - m_r and σ_r = 0, P = σ_z / λ */
      CHECK_REL(P, (m[1] - m[0]) / l, 1e-12, 1e3); /* floor: 1 kPa */
    }
  double P;
  CHECK(hfdea_uniaxial_stress(&mr, 1.7, &P) == HFDEA_OK);
  CHECK_REL(P, 2.0 * (1.7 - 1.0 / (1.7 * 1.7)) * (64.5e3 + 17.3e3 / 1.7), 1e-14, 1.0);
  CHECK(hfdea_uniaxial_stress(&mr, 0.0, &P) == HFDEA_ERR_INPUT);
  hfdea_error_clear();
  CHECK(hfdea_uniaxial_stress(&ge, 3.5, &P) == HFDEA_RECOVERABLE_INVERTED); /* I1-3 > 8 */
}

static void test_exact_recovery(void) {
  double l[N_GRID], P[N_GRID];
  hfdea_uniaxial_data d;
  hfdea_fit_result r;

  const hfdea_hyperelastic nh = {.model = HFDEA_HYPER_NEO_HOOKEAN, .mu = 171.6e3};
  synth(&nh, 0.0, l, P, &d);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_NEO_HOOKEAN, &r) == HFDEA_OK);
  CHECK(rel(r.h.mu, nh.mu) < LINEAR_TOL);
  CHECK_CLOSE(r.r_squared, 1.0, R2_TOL);
  CHECK(r.n_points == N_GRID && r.n_params == 1 && r.h.model == HFDEA_HYPER_NEO_HOOKEAN);
  printf("neo-hookean   rel err mu %.2e  1-R2 %.1e\n", rel(r.h.mu, nh.mu), 1 - r.r_squared);

  const hfdea_hyperelastic mr = {.model = HFDEA_HYPER_MOONEY_RIVLIN, .C10 = 64.5e3, .C01 = 17.3e3};
  synth(&mr, 0.0, l, P, &d);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_MOONEY_RIVLIN, &r) == HFDEA_OK);
  CHECK(rel(r.h.C10, mr.C10) < LINEAR_TOL);
  CHECK(rel(r.h.C01, mr.C01) < LINEAR_TOL);
  CHECK_CLOSE(r.r_squared, 1.0, R2_TOL);
  CHECK(r.rms_residual < 1e-9 && r.max_residual < 1e-9);
  printf("mooney-rivlin rel err C10 %.2e C01 %.2e  1-R2 %.1e  rms %.1e Pa\n",
         rel(r.h.C10, mr.C10), rel(r.h.C01, mr.C01), 1 - r.r_squared, r.rms_residual);

  const hfdea_hyperelastic ye = {.model = HFDEA_HYPER_YEOH, .C10 = 60e3, .C20 = -2e3, .C30 = 500};
  synth(&ye, 0.0, l, P, &d);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_YEOH, &r) == HFDEA_OK);
  CHECK(rel(r.h.C10, ye.C10) < LINEAR_TOL);
  CHECK(rel(r.h.C20, ye.C20) < LINEAR_TOL);
  CHECK(rel(r.h.C30, ye.C30) < LINEAR_TOL);
  CHECK_CLOSE(r.r_squared, 1.0, R2_TOL);
  printf("yeoh          rel err C10 %.2e C20 %.2e C30 %.2e  1-R2 %.1e\n", rel(r.h.C10, ye.C10),
         rel(r.h.C20, ye.C20), rel(r.h.C30, ye.C30), 1 - r.r_squared);

  const double jms[] = {3.0, 8.0, 50.0, 1000.0};
  for (int k = 0; k < 4; k++) {
    const hfdea_hyperelastic ge = {.model = HFDEA_HYPER_GENT, .mu = 150e3, .Jm = jms[k]};
    synth(&ge, 0.0, l, P, &d);
    CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_GENT, &r) == HFDEA_OK);
    CHECK(rel(r.h.mu, ge.mu) < GENT_TOL);
    CHECK(rel(r.h.Jm, ge.Jm) < GENT_TOL);
    CHECK_CLOSE(r.r_squared, 1.0, R2_TOL);
    printf("gent Jm=%-6g rel err mu %.2e Jm %.2e  1-R2 %.1e\n", jms[k], rel(r.h.mu, ge.mu),
           rel(r.h.Jm, ge.Jm), 1 - r.r_squared);
  }
  hfdea_error_clear();
}

static void test_noisy(void) {
  double l[N_GRID], P[N_GRID];
  hfdea_uniaxial_data d;
  hfdea_fit_result r;
  const hfdea_hyperelastic mr = {.model = HFDEA_HYPER_MOONEY_RIVLIN, .C10 = 64.5e3, .C01 = 17.3e3};
  synth(&mr, NOISE, l, P, &d);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_MOONEY_RIVLIN, &r) == HFDEA_OK);
  CHECK(r.r_squared < 1.0 && r.r_squared > 0.999);
  CHECK(rel(r.h.C10, mr.C10) < 0.05);
  CHECK(rel(r.h.C01, mr.C01) < 0.15);
  CHECK(r.rms_residual > 0.0 && r.max_residual >= r.rms_residual);
  printf("noisy MR: C10 %.6g (rel %.2e), C01 %.6g (rel %.2e), R2 %.8f\n", r.h.C10,
         rel(r.h.C10, mr.C10), r.h.C01, rel(r.h.C01, mr.C01), r.r_squared);
  /* more constants never fit worse */
  hfdea_fit_result nh, ye;
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_NEO_HOOKEAN, &nh) == HFDEA_OK);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_YEOH, &ye) == HFDEA_OK);
  CHECK(nh.r_squared < r.r_squared);
  CHECK(ye.r_squared < 1.0);
  /* Mooney-Rivlin softens in tension relative to neo-Hookean: Gent has nothing to
   * stiffen, and says so */
  const hfdea_hyperelastic soft = {.model = HFDEA_HYPER_MOONEY_RIVLIN, .C10 = 30e3, .C01 = 60e3};
  synth(&soft, 0.0, l, P, &d);
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_GENT, &r) == HFDEA_ERR_INPUT);
  CHECK(strstr(hfdea_error_message(), "no strain stiffening") != NULL);
  hfdea_error_clear();
}

/* the sample data shipped in scenarios/data */
static void test_sample(const char *path) {
  hfdea_uniaxial_data d;
  hfdea_fit_result r;
  CHECK(hfdea_uniaxial_read(path, &d) == HFDEA_OK);
  CHECK(d.n == N_GRID);
  if (d.n != N_GRID) return;
  CHECK(d.header_line > 1 && d.line[0] == d.header_line + 1);
  CHECK(!strcmp(d.stretch_column, "stretch") && !strcmp(d.stress_column, "nominal_stress_Pa"));
  CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_MOONEY_RIVLIN, &r) == HFDEA_OK);
  CHECK(r.r_squared < 1.0 && r.r_squared > 0.999);
  CHECK(rel(r.h.C10, 64.5e3) < 0.05 && rel(r.h.C01, 17.3e3) < 0.15);
  printf("sample MR: C10 %.6g C01 %.6g R2 %.8f rms %.4g Pa\n", r.h.C10, r.h.C01, r.r_squared,
         r.rms_residual);
  for (int m = HFDEA_HYPER_NEO_HOOKEAN; m <= HFDEA_HYPER_GENT; m++) {
    const int rc = hfdea_fit_uniaxial(&d, (hfdea_hyper_model)m, &r);
    printf("sample %-14s rc %d R2 %.8f\n", hfdea_hyper_model_name((hfdea_hyper_model)m), rc,
           r.r_squared);
    if (rc != HFDEA_OK) printf("  %s\n", hfdea_error_message());
    hfdea_error_clear();
  }
  hfdea_uniaxial_free(&d);
}

/* ---- files ------------------------------------------------------------------- */

static const char *write_file(const char *name, const char *text) {
  FILE *f = fopen(name, "w");
  CHECK(f != NULL);
  if (f) {
    fputs(text, f);
    fclose(f);
  }
  return name;
}

/* Reading `text` fails with `code` and a message containing `where` and `what`. */
static void expect_read_error(const char *text, int code, const char *where, const char *what) {
  hfdea_uniaxial_data d;
  const char *path = write_file("bad.csv", text);
  const int rc = hfdea_uniaxial_read(path, &d);
  CHECK(rc == code);
  const char *m = hfdea_error_message();
  if (!strstr(m, where) || !strstr(m, what)) {
    fprintf(stderr, "message '%s' lacks '%s' or '%s'\n", m, where, what);
    CHECK(0);
  }
  CHECK(d.n == 0 && d.stretch == NULL);
  hfdea_error_clear();
}

/* Reading works, fitting `model` fails with a message containing `where` and `what`. */
static void expect_fit_error(const char *text, hfdea_hyper_model model, const char *where,
                             const char *what) {
  hfdea_uniaxial_data d;
  hfdea_fit_result r;
  CHECK(hfdea_uniaxial_read(write_file("bad.csv", text), &d) == HFDEA_OK);
  CHECK(hfdea_fit_uniaxial(&d, model, &r) == HFDEA_ERR_INPUT);
  const char *m = hfdea_error_message();
  if (!strstr(m, where) || !strstr(m, what)) {
    fprintf(stderr, "message '%s' lacks '%s' or '%s'\n", m, where, what);
    CHECK(0);
  }
  hfdea_error_clear();
  hfdea_uniaxial_free(&d);
}

static void test_bad_files(void) {
  expect_read_error("# comment\nstrain_x,stress_Pa\n1.1,3\n", HFDEA_ERR_INPUT, "bad.csv:2:1:",
                    "column 'strain_x': the strain is dimensionless (found the unit 'x'");
  expect_read_error("# comment\nstress_Pa\n3\n", HFDEA_ERR_INPUT, "bad.csv:2:1:",
                    "no stretch column");
  expect_read_error("stretch\n1.1\n", HFDEA_ERR_INPUT, "bad.csv:1:", "no stress column");
  /* any other column, and a second stress or stretch, are refused (review F17: read past
   * without a word, the nominal stress fitted next to a disagreeing true one) */
  expect_read_error("stretch,stress_Pa,force_N\n1.1,3,2\n", HFDEA_ERR_INPUT, "bad.csv:1:",
                    "unknown column (found 'force_N'");
  expect_read_error("strain_pct,engineering_stress_kPa,true_stress_kPa\n10,3,3.3\n",
                    HFDEA_ERR_INPUT, "bad.csv:1:", "unknown column (found "
                    "'engineering_stress_kPa'");
  expect_read_error("stretch,nominal_stress_kPa,true_stress_kPa\n1.1,3,3.4\n", HFDEA_ERR_INPUT,
                    "bad.csv:1:", "column 'true_stress_kPa': a second stress column (found "
                    "'nominal_stress_kPa' and 'true_stress_kPa'; expected one");
  expect_read_error("stretch,strain,stress_Pa\n1.1,0.1,3\n", HFDEA_ERR_INPUT, "bad.csv:1:",
                    "a second stretch column");
  expect_read_error("stretch,stress_Pa\n1.1,3\n\n-0.5,2\n", HFDEA_ERR_INPUT, "bad.csv:4:1:",
                    "not a stretch (found -0.5; expected a stretch > 0)");
  expect_read_error("stretch,stress_Pa\n0,2\n", HFDEA_ERR_INPUT, "bad.csv:2:1:", "expected a stretch > 0");
  expect_read_error("strain,stress_Pa\n0.1,3\n-1,2\n", HFDEA_ERR_INPUT, "bad.csv:3:1:",
                    "expected a strain > -1");
  expect_read_error("stretch,stress_Pa\n1.1,3\n1.2, abc\n", HFDEA_ERR_INPUT, "bad.csv:3:6:",
                    "not a number (found 'abc'");
  expect_read_error("stretch,stress_Pa\n1.1x,3\n", HFDEA_ERR_INPUT, "bad.csv:2:1:",
                    "not a number (found '1.1x'");
  expect_read_error("stretch,stress_Pa\n1.1,3\n1.2,nan\n", HFDEA_ERR_INPUT, "bad.csv:3:5:",
                    "not a number");
  expect_read_error("stretch,stress_Pa\n1.1,\n", HFDEA_ERR_INPUT, "bad.csv:2:5:", "empty");
  expect_read_error("stress_Pa,stretch\n3,1.1\n4\n", HFDEA_ERR_INPUT, "bad.csv:3:2:",
                    "column 'stretch': empty");
  expect_read_error("# only comments\n\n", HFDEA_ERR_INPUT, "bad.csv:2:", "no header");
  hfdea_uniaxial_data d;
  CHECK(hfdea_uniaxial_read("/nonexistent/dir/x.csv", &d) == HFDEA_ERR_IO);
  CHECK(strstr(hfdea_error_message(), "/nonexistent/dir/x.csv") != NULL);
  hfdea_error_clear();

  expect_fit_error("# c\nstretch,stress_Pa\n1.5,1000\n", HFDEA_HYPER_MOONEY_RIVLIN,
                   "bad.csv:3:", "1 data point (lines 3-3); mooney-rivlin has 2 constants");
  expect_fit_error("stretch,stress_Pa\n1.5,1000\n1.6,1200\n", HFDEA_HYPER_YEOH, "bad.csv:3:",
                   "needs at least 3 points");
  expect_fit_error("stretch,stress_Pa\n", HFDEA_HYPER_NEO_HOOKEAN, "bad.csv:1:",
                   "0 data points");
  expect_fit_error("stretch,stress_Pa\n1.5,1000\n1.5,1100\n1,0\n", HFDEA_HYPER_MOONEY_RIVLIN,
                   "bad.csv: ", "do not determine the 2 constants");
  expect_fit_error("stretch,stress_Pa\n1.5,1000\n1.5,1100\n1.6,1200\n", HFDEA_HYPER_YEOH,
                   "bad.csv: ", "2 distinct stretches other than 1; expected at least 3");
  expect_fit_error("stretch,stress_Pa\n1.5,1000\n1.5,1100\n", HFDEA_HYPER_GENT, "bad.csv: ",
                   "do not determine the 2 constants of gent");
  expect_fit_error("stretch,stress_Pa\n1.5,7\n1.6,7\n", HFDEA_HYPER_NEO_HOOKEAN, "bad.csv: ",
                   "7 Pa at every point");
}

/* Column names, units (strain in percent, any pressure unit), comments,
 * CRLF, quotes, columns in any order. */
static void test_formats(void) {
  const hfdea_hyperelastic mr = {.model = HFDEA_HYPER_MOONEY_RIVLIN, .C10 = 64.5e3, .C01 = 17.3e3};
  const char *heads[] = {"strain,stress_kPa", "stretch,true_stress_MPa",
                         " \"stretch\" ,nominal_stress_Pa",
                         "nominal_stress_MPa,strain_pct", "strain_%,true_stress_GPa"};
  for (int k = 0; k < 5; k++) {
    FILE *f = fopen("formats.csv", "w");
    CHECK(f != NULL);
    if (!f) return;
    fprintf(f, "# units test\r\n%s\r\n", heads[k]);
    for (int i = 0; i < N_GRID; i++) {
      const double l = 1.0 + STRETCH_STEP * i;
      double P;
      CHECK(hfdea_uniaxial_stress(&mr, l, &P) == HFDEA_OK);
      if (i == 3) fprintf(f, "   # a comment between rows\r\n\r\n");
      if (k == 0) fprintf(f, "%.17g,%.17g\r\n", l - 1.0, P / 1e3);
      if (k == 1) fprintf(f, "%.17g,%.17g\r\n", l, P * l / 1e6);
      if (k == 2) fprintf(f, " %.17g ,%.17g\r\n", l, P);
      if (k == 3) fprintf(f, "%.17g,%.17g\r\n", P / 1e6, 100.0 * (l - 1.0));
      if (k == 4) fprintf(f, "%.17g,%.17g\r\n", 100.0 * (l - 1.0), P * l / 1e9);
    }
    fclose(f);
    hfdea_uniaxial_data d;
    hfdea_fit_result r;
    CHECK(hfdea_uniaxial_read("formats.csv", &d) == HFDEA_OK);
    CHECK(d.n == N_GRID && d.header_line == 2);
    if (d.n == N_GRID) CHECK(d.line[3] == 8 && d.line[N_GRID - 1] == N_GRID + 4);
    CHECK(hfdea_fit_uniaxial(&d, HFDEA_HYPER_MOONEY_RIVLIN, &r) == HFDEA_OK);
    CHECK(rel(r.h.C10, mr.C10) < 1e-10 && rel(r.h.C01, mr.C01) < 1e-10);
    printf("format %d (%s / %s): rel err C10 %.2e\n", k, d.stretch_column, d.stress_column,
           rel(r.h.C10, mr.C10));
    hfdea_uniaxial_free(&d);
  }
  hfdea_error_clear();
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_stress_formula();
  test_exact_recovery();
  test_noisy();
  if (argc > 1) test_sample(argv[1]);
  test_bad_files();
  test_formats();
  CHECK_DONE();
}
