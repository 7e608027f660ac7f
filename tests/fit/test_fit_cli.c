/* `hfdea fit`: the command run as a child process with stdout and stderr
 * captured: the table, the
 * YAML block (pasted into a real scenario, it loads), the output files, and
 * exit code 2 with file:line for bad data and arguments.
 * argv[1]: scenarios/data/uniaxial-sample.csv, argv[2]: scenarios/fiber1-staircase.yaml,
 * argv[3]: the hfdea command. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "spawn.h"
#include "fit/fit.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "workdir.h"

enum { MAX_ARGS = 16 };

static const char *hfdea_binary_; /* argv[3]: the hfdea command */

/* `hfdea fit ARGS...`; returns the exit code, output in r. */
static int run_fit(const char *const *args, spawn_result *r) {
  char *argv[MAX_ARGS + 1];
  int argc = 0;
  argv[argc++] = (char *)hfdea_binary_;
  argv[argc++] = "fit";
  for (; args[argc - 2] && argc < MAX_ARGS; argc++) argv[argc] = (char *)args[argc - 2];
  argv[argc] = NULL;
  return spawn_run(argv, "cli", r);
}

static void expect(const char *const *args, int code, const char *in_out, const char *in_err) {
  spawn_result r;
  run_fit(args, &r);
  CHECK(r.exit_code == code);
  if (in_out) CHECK(strstr(r.out, in_out) != NULL);
  if (in_err) CHECK(strstr(r.err, in_err) != NULL);
  if (r.exit_code != code || (in_out && !strstr(r.out, in_out)) ||
      (in_err && !strstr(r.err, in_err)))
    fprintf(stderr, "args[0] %s: exit %d\n--- stdout\n%s--- stderr\n%s---\n", args[0],
            r.exit_code, r.out, r.err);
  spawn_free(&r);
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

static long file_size(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static int is_png(const char *path) {
  unsigned char sig[8] = {0};
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  const size_t n = fread(sig, 1, sizeof sig, f);
  fclose(f);
  return n == sizeof sig && sig[0] == 0x89 && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}

/* The height in a PNG's IHDR chunk (bytes 20..23), -1 if unreadable. */
static long png_height(const char *path) {
  unsigned char h[24] = {0};
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  const size_t n = fread(h, 1, sizeof h, f);
  fclose(f);
  if (n != sizeof h) return -1;
  return (long)h[20] << 24 | (long)h[21] << 16 | (long)h[22] << 8 | (long)h[23];
}

/* The printed hyperelastic line, pasted into a real scenario, loads to the fit. */
static void test_yaml_pastes(const char *sample, const char *scenario) {
  spawn_result r;
  const char *args[] = {sample, "--model", "mooney-rivlin", NULL};
  CHECK(run_fit(args, &r) == 0);
  const char *line = strstr(r.out, "  hyperelastic: {model: mooney-rivlin, C10: ");
  CHECK(line != NULL);
  char *text = spawn_slurp(scenario);
  const char *old = text ? strstr(text, "  hyperelastic:") : NULL;
  CHECK(old != NULL);
  if (line && old) {
    const size_t new_len = (size_t)(strchr(line, '\n') - line);
    const char *old_end = strchr(old, '\n');
    const size_t n = strlen(text) + new_len + 1;
    char *edited = malloc(n);
    snprintf(edited, n, "%.*s%.*s%s", (int)(old - text), text, (int)new_len, line, old_end);
    hfdea_scenario *s = NULL;
    CHECK(hfdea_scenario_load_string(edited, strlen(edited), "pasted.yaml", NULL, 0, &s, NULL) ==
          HFDEA_OK);
    if (s) {
      const hfdea_hyperelastic *h = &s->material.hyperelastic;
      double c10 = 0, c01 = 0;
      CHECK(sscanf(line, "  hyperelastic: {model: mooney-rivlin, C10: %lf kPa, C01: %lf kPa}",
                   &c10, &c01) == 2);
      CHECK(h->model == HFDEA_HYPER_MOONEY_RIVLIN);
      CHECK_REL(h->C10, c10 * 1e3, 1e-12, 1.0);
      CHECK_REL(h->C01, c01 * 1e3, 1e-12, 1.0);
      CHECK(fabs(h->C10 - 64.5e3) < 0.05 * 64.5e3);
      printf("pasted: %.*s -> C10 %.6g Pa, C01 %.6g Pa\n", (int)new_len, line, h->C10, h->C01);
    } else {
      hfdea_error_print(stderr);
    }
    hfdea_scenario_free(&s);
    free(edited);
  }
  free(text);
  spawn_free(&r);
}

/* Ogden (3 terms) and Arruda-Boyce data written to a file: the command
 * recovers the constants to the 6 printed digits, the YAML block loads, and
 * fit.json lists the Ogden constants as arrays. */
static void test_new_models(const char *scenario) {
  const hfdea_hyperelastic og = {.model = HFDEA_HYPER_OGDEN, .n_terms = 3,
                                 .mu_p = {10e3, 409.5e3, 3e3}, .alpha_p = {-2.0, 1.3, 5.0}};
  const hfdea_hyperelastic ab = {.model = HFDEA_HYPER_ARRUDA_BOYCE, .mu = 150e3,
                                 .locking_stretch = 2.5};
  const hfdea_hyperelastic *hs[] = {&og, &ab};
  const char *const names[] = {"ogden", "arruda-boyce"};
  char *text = spawn_slurp(scenario);
  const char *old = text ? strstr(text, "  hyperelastic:") : NULL;
  CHECK(old != NULL);
  for (int k = 0; k < 2 && old; k++) {
    FILE *f = fopen("synthetic.csv", "w");
    CHECK(f != NULL);
    if (!f) break;
    fprintf(f, "stretch,nominal_stress_Pa\n");
    for (int i = 0; i <= 30; i++) {
      const double l = 0.8 + 0.06 * i;
      double P;
      CHECK(hfdea_uniaxial_stress(hs[k], l, &P) == HFDEA_OK);
      fprintf(f, "%.17g,%.17g\n", l, P);
    }
    fclose(f);
    spawn_result r;
    const char *args[] = {"synthetic.csv", "--model", names[k], "--ogden-terms", "3", "-o",
                          "new", NULL};
    CHECK(run_fit(args, &r) == 0);
    printf("%s", r.out);
    char want[64];
    snprintf(want, sizeof want, "  hyperelastic: {model: %s, ", names[k]);
    const char *line = strstr(r.out, want);
    CHECK(line != NULL);
    if (line) {
      const size_t new_len = (size_t)(strchr(line, '\n') - line);
      const size_t n = strlen(text) + new_len + 1;
      char *edited = malloc(n);
      snprintf(edited, n, "%.*s%.*s%s", (int)(old - text), text, (int)new_len, line,
               strchr(old, '\n'));
      hfdea_scenario *s = NULL;
      CHECK(hfdea_scenario_load_string(edited, strlen(edited), "pasted.yaml", NULL, 0, &s,
                                       NULL) == HFDEA_OK);
      const hfdea_hyperelastic *h = s ? &s->material.hyperelastic : NULL;
      CHECK(h && h->model == hs[k]->model);
      if (h && k == 0) {
        CHECK(h->n_terms == 3);
        for (int p = 0; p < 3; p++) {
          CHECK_REL(h->mu_p[p], og.mu_p[p], 1e-5, 0.0);  /* 6 printed digits */
          CHECK_REL(h->alpha_p[p], og.alpha_p[p], 1e-5, 0.0);
        }
      }
      if (h && k == 1) {
        CHECK_REL(h->mu, ab.mu, 1e-5, 0.0);
        CHECK_REL(h->locking_stretch, ab.locking_stretch, 1e-5, 0.0);
      }
      hfdea_scenario_free(&s);
      free(edited);
    }
    char *json = spawn_slurp("new/fit.json");
    CHECK(json && strstr(json, k == 0 ? "\"alpha\": [" : "\"locking_stretch\": "));
    free(json);
    spawn_free(&r);
  }
  free(text);
  const char *bad_terms[] = {"synthetic.csv", "--ogden-terms", "4", NULL};
  expect(bad_terms, 2, NULL, "--ogden-terms: '4' is not a number of terms (expected 1 to 3)");
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) {
    fprintf(stderr, "usage: %s uniaxial-sample.csv fiber1-staircase.yaml hfdea\n", argv[0]);
    return 2;
  }
  hfdea_binary_ = argv[3];
  const char *sample = argv[1];

  /* default: every model, the table and a YAML block each */
  {
    spawn_result r;
    const char *args[] = {sample, NULL};
    CHECK(run_fit(args, &r) == 0);
    printf("%s", r.out);
    CHECK(strstr(r.out, "21 points") != NULL);
    const char *names[] = {"neo-hookean ", "mooney-rivlin ", "yeoh ", "gent ", "arruda-boyce ",
                           "ogden "};
    for (int k = 0; k < 6; k++) CHECK(strstr(r.out, names[k]) != NULL);
    CHECK(strstr(r.out, "material:\n  hyperelastic: {model: mooney-rivlin, C10: ") != NULL);
    CHECK(strstr(r.out, "  hyperelastic: {model: neo-hookean, mu: ") != NULL);
    CHECK(strstr(r.out, " kPa") != NULL);
    spawn_free(&r);
  }
  test_yaml_pastes(sample, argv[2]);
  test_new_models(argv[2]);

  /* output files */
  {
    remove("out/fit.csv");
    remove("out/fit.json");
    remove("out/fit.png");
    remove("alone.png");
    const char *args[] = {sample, "-m", "mooney-rivlin", "--model=neo-hookean", "-o", "out", NULL};
    expect(args, 0, "R²", NULL);
    char *csv = spawn_slurp("out/fit.csv");
    CHECK(!strncmp(csv, "stretch,nominal_stress_Pa,neo_hookean_Pa,mooney_rivlin_Pa\n", 57));
    free(csv);
    char *json = spawn_slurp("out/fit.json");
    CHECK(strstr(json, "\"C10_Pa\"") && strstr(json, "\"r_squared\"") && !strstr(json, "yeoh"));
    free(json);
    CHECK(is_png("out/fit.png") && file_size("out/fit.png") > 1000);
    const char *args2[] = {sample, "--plot", "alone.png", NULL};
    expect(args2, 0, NULL, NULL);
    CHECK(is_png("alone.png"));
    /* the fits and, below them, a panel of their residuals: a taller page */
    CHECK(png_height("alone.png") == 1000);
  }

  /* help and arguments */
  {
    const char *help[] = {"--help", NULL};
    expect(help, 0, "stress_kPa", NULL);
    const char *none[] = {NULL};
    expect(none, 2, NULL, "no data file given");
    const char *two[] = {sample, sample, NULL};
    expect(two, 2, NULL, "one data file at a time");
    const char *model[] = {sample, "--model", "mooney", NULL};
    expect(model, 2, NULL, "did you mean 'mooney-rivlin'");
    const char *opt[] = {sample, "--modle", "yeoh", NULL};
    expect(opt, 2, NULL, "did you mean '--model'");
    const char *val[] = {sample, "--plot", NULL};
    expect(val, 2, NULL, "--plot needs a value");
    const char *missing[] = {"/nonexistent/x.csv", NULL};
    expect(missing, 2, NULL, "/nonexistent/x.csv: cannot read");
  }

  /* bad data: exit 2 and file:line */
  {
    write_text("bad.csv", "# header next\nstretch,stress_Pa\n1.1,100\n1.2,abc\n");
    const char *a1[] = {"bad.csv", NULL};
    expect(a1, 2, NULL, "hfdea fit: bad.csv:4:5: column 'stress_Pa': not a number (found 'abc'");
    write_text("bad.csv", "stretch,stress\n1.1,100\n");
    expect(a1, 2, NULL, "bad.csv:1:9: column 'stress': no unit (found 'stress'; expected "
           "stress_<unit> (a pressure: Pa, kPa, MPa, GPa)");
    write_text("bad.csv", "stretch\n1.1\n");
    expect(a1, 2, NULL, "bad.csv:1:1: no stress column");
    write_text("bad.csv", "stretch,nominal_stress_kPa,true_stress_kPa\n1.1,3,3.4\n");
    expect(a1, 2, NULL, "bad.csv:1:28: column 'true_stress_kPa': a second stress column");
    write_text("bad.csv", "stretch,stress_Pa\n1.1,100\n-1,3\n");
    expect(a1, 2, NULL, "bad.csv:3:1: column 'stretch': not a stretch (found -1; expected a stretch > 0)");
    write_text("bad.csv", "stretch,stress_Pa\n");
    expect(a1, 2, NULL, "bad.csv:1: no data rows");
    write_text("bad.csv", "stretch,stress_Pa\n1.1,100\n");
    const char *a2[] = {"bad.csv", "--model", "yeoh", NULL};
    expect(a2, 2, NULL, "bad.csv:2: 1 data point");
    /* all models: those that cannot be fitted say why, the others still fit */
    write_text("bad.csv", "stretch,stress_Pa\n1.1,100\n1.3,400\n");
    const char *a3[] = {"bad.csv", NULL};
    expect(a3, 0, "yeoh           no fit: bad.csv:3: 2 data points (lines 2-3)", NULL);
    /* Gent alone on softening (Mooney-Rivlin-like) data */
    write_text("soft.csv", "stretch,stress_Pa\n1.2,80900\n1.5,147800\n2.0,210000\n");
    const char *a4[] = {"soft.csv", "--model", "gent", NULL};
    expect(a4, 2, NULL, "no strain stiffening");
  }
  CHECK_DONE();
}
