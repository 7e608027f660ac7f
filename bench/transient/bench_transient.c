/* bench_transient: the transient staircase of the paper's fiber I (levels of
 * 250 V up to 2 kV, 5 s dwell, 1 ms rise, 0.6 g hanging) integrated by IDA +
 * KLU on several axisymmetric meshes and with the long-fiber model.
 *
 * Each case runs the library's transient study (hfdea_study_run) into
 * a temporary directory and reads the integrator statistics back from its
 * summary.json (the numbers of hfdea_transient_get_stats) and the axial
 * strain at the end of the last dwell from its steady.csv.
 *
 * Usage: bench_transient [--quick] [--dwell S] [--levels N] [--mesh RxA]...
 *                        [--long-fiber R | --no-long-fiber] [--scenario FILE]
 *                        [--out DIR]
 *   --quick          dwell 0.5 s instead of the scenario's 5 s
 *   --dwell S        dwell of each level, s
 *   --levels N       first N levels of the staircase (N = 1: 0 V only)
 *   --mesh RxA       axisymmetric mesh (repeatable; default 2x20 4x80 8x320);
 *                    --mesh none: no axisymmetric case
 *   --long-fiber R   radial elements of the long-fiber case (default 4)
 *   --no-long-fiber  skip the long-fiber case
 *   --out DIR        keep each case's outputs under DIR/<case> (default: a
 *                    temporary directory, removed afterwards)
 * Not a ctest test. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "output/output.h"
#include "output/schema.h"
#include "equilibrium/equilibrium.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "scenarios/fiber1-staircase.yaml"
#endif

enum { MAX_CASES = 16 };

typedef struct bench_case {
  hfdea_model_type model;
  int nr, nz;
  char label[32];
  /* results */
  int rc;
  char error[512];
  long n_state, nnz, steps, residual_evals, jacobian_evals, nonlinear_iterations;
  long nonlinear_failures, error_test_failures;
  double residual_s, jacobian_s, integration_s, wall_s, bench_wall_s;
  double strain_top;
  int have_strain;
  double mean_strain, min_strain, max_strain; /* over the 2nd half of the last dwell */
  int have_mean;
} bench_case;

static char *slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    buf = NULL;
  }
  if (buf) buf[n] = '\0';
  fclose(f);
  return buf;
}

/* The number after "key": inside the text from `from` on (NaN if missing). */
static double json_number(const char *from, const char *key) {
  char pat[96];
  snprintf(pat, sizeof pat, "\"%s\"", key);
  const char *p = from ? strstr(from, pat) : NULL;
  if (!p) return 0.0 / 0.0;
  p = strchr(p + strlen(pat), ':');
  return p ? strtod(p + 1, NULL) : 0.0 / 0.0;
}

/* Mean, min and max axial strain (column 4 of history.csv) for t >= t_from. */
static void read_history(const char *dir, double t_from, bench_case *b) {
  char path[HFDEA_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/history.csv", dir);
  FILE *f = fopen(path, "r");
  if (!f) return;
  char line[4096];
  double sum = 0.0, lo = 1e300, hi = -1e300;
  long n = 0;
  if (fgets(line, sizeof line, f)) /* header */
    while (fgets(line, sizeof line, f)) {
      char *p = line;
      const double t = strtod(p, &p);
      if (t < t_from) continue;
      double v = 0.0;
      for (int col = 1; col <= 3 && p; col++) {
        p = strchr(p, ',');
        if (p) v = strtod(++p, NULL);
      }
      if (!p) continue;
      sum += v;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
      n++;
    }
  fclose(f);
  if (n > 0) {
    b->mean_strain = sum / n;
    b->min_strain = lo;
    b->max_strain = hi;
    b->have_mean = 1;
  }
}

static int read_summary(const char *dir, bench_case *b) {
  char path[HFDEA_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  char *text = slurp(path);
  if (!text) return -1;
  const char *solver = strstr(text, "\"solver\"");
  b->n_state = (long)json_number(solver, "state_size");
  b->nnz = (long)json_number(solver, "jacobian_nonzeros");
  b->steps = (long)json_number(solver, "steps");
  b->residual_evals = (long)json_number(solver, "residual_evaluations");
  b->jacobian_evals = (long)json_number(solver, "jacobian_evaluations");
  b->nonlinear_iterations = (long)json_number(solver, "nonlinear_iterations");
  b->nonlinear_failures = (long)json_number(solver, "nonlinear_failures");
  b->error_test_failures = (long)json_number(solver, "error_test_failures");
  b->residual_s = json_number(solver, "residual_seconds");
  b->jacobian_s = json_number(solver, "jacobian_seconds");
  b->integration_s = json_number(solver, "integration_seconds");
  b->wall_s = json_number(solver, "wall_seconds");
  free(text);
  /* axial strain at the end of the last dwell: column 2 of steady.csv's last row */
  snprintf(path, sizeof path, "%s/steady.csv", dir);
  text = slurp(path);
  if (text) {
    size_t n = strlen(text);
    while (n > 0 && (text[n - 1] == '\n' || text[n - 1] == '\r')) text[--n] = '\0';
    char *last = strrchr(text, '\n');
    if (last && last[1] && last[1] != 'v') {
      char *comma = strchr(last + 1, ',');
      if (comma) {
        b->strain_top = strtod(comma + 1, NULL);
        b->have_strain = 1;
      }
    }
    free(text);
  }
  return 0;
}

static void remove_outputs(const char *dir) {
  static const char *const files[] = {HFDEA_FILE_SUMMARY, HFDEA_FILE_HISTORY, HFDEA_FILE_STEADY,
                                      HFDEA_FILE_MANIFEST};
  char path[HFDEA_PATH_LEN + 32];
  for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    unlink(path);
  }
  rmdir(dir);
}

static void usage(FILE *f) {
  fprintf(f,
          "usage: bench_transient [--quick] [--dwell S] [--levels N] [--mesh RxA|none]...\n"
          "                       [--long-fiber R | --no-long-fiber] [--scenario FILE] "
          "[--out DIR]\n");
}

int main(int argc, char **argv) {
  const char *scenario_path = HFDEA_BENCH_SCENARIO, *out_root = NULL;
  double dwell = 0.0;
  int levels = 0, lf_radial = 4, long_fiber = 1, n_meshes = 0, meshes[MAX_CASES][2];
  int no_axisymmetric = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--quick")) {
      dwell = 0.5;
    } else if (!strcmp(argv[i], "--dwell") && i + 1 < argc) {
      dwell = atof(argv[++i]);
    } else if (!strcmp(argv[i], "--levels") && i + 1 < argc) {
      levels = atoi(argv[++i]);
    } else if (!strcmp(argv[i], "--mesh") && i + 1 < argc && !strcmp(argv[i + 1], "none")) {
      no_axisymmetric = 1;
      i++;
    } else if (!strcmp(argv[i], "--mesh") && i + 1 < argc) {
      int r, a;
      if (sscanf(argv[++i], "%dx%d", &r, &a) != 2 || r < 1 || a < 1 ||
          n_meshes == MAX_CASES - 1) {
        usage(stderr);
        return 2;
      }
      meshes[n_meshes][0] = r;
      meshes[n_meshes++][1] = a;
    } else if (!strcmp(argv[i], "--long-fiber") && i + 1 < argc) {
      lf_radial = atoi(argv[++i]);
      long_fiber = lf_radial > 0;
    } else if (!strcmp(argv[i], "--no-long-fiber")) {
      long_fiber = 0;
    } else if (!strcmp(argv[i], "--scenario") && i + 1 < argc) {
      scenario_path = argv[++i];
    } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
      out_root = argv[++i];
    } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      return 0;
    } else {
      usage(stderr);
      return 2;
    }
  }
  if (no_axisymmetric) n_meshes = 0;
  else if (n_meshes == 0) {
    const int def[3][2] = {{2, 20}, {4, 80}, {8, 320}};
    memcpy(meshes, def, sizeof def);
    n_meshes = 3;
  }

  hfdea_scenario *base = NULL;
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (hfdea_scenario_load(scenario_path, NULL, 0, &base, diag) != HFDEA_OK) {
    fprintf(stderr, "bench_transient: cannot load %s\n", scenario_path);
    hfdea_diagnostics_print(diag, stderr);
    hfdea_error_print(stderr);
    hfdea_diagnostics_free(&diag);
    return 2;
  }
  hfdea_diagnostics_free(&diag);
  hfdea_protocol *p = &base->protocol;
  if (p->type != HFDEA_PROTOCOL_STAIRCASE) {
    fprintf(stderr, "bench_transient: %s: protocol is not a staircase\n", scenario_path);
    return 2;
  }
  base->study = HFDEA_STUDY_TRANSIENT;
  base->output.plots = 0;
  base->output.fields = HFDEA_FIELDS_NONE;
  base->output.checkpoint_interval = 0.0;
  if (dwell > 0.0) p->dwell = dwell;
  const int all_levels = (int)((p->max - p->start) / p->step + 0.5) + 1;
  if (levels > 0 && levels < all_levels) p->max = p->start + (levels - 1) * p->step;
  const int n_levels = (int)((p->max - p->start) / p->step + 0.5) + 1;
  const double t_end = n_levels * p->dwell + (n_levels - 1) * p->rise_time;

  char tmp_root[] = "/tmp/bench_transient.XXXXXX";
  if (!out_root) {
    if (!mkdtemp(tmp_root)) {
      perror("bench_transient: mkdtemp");
      return 4;
    }
  }
  const char *root = out_root ? out_root : tmp_root;

  bench_case cases[MAX_CASES];
  int nc = 0;
  for (int k = 0; k < n_meshes; k++) {
    cases[nc] = (bench_case){.model = HFDEA_MODEL_AXISYMMETRIC, .nr = meshes[k][0],
                             .nz = meshes[k][1]};
    snprintf(cases[nc].label, sizeof cases[nc].label, "%dx%d", meshes[k][0], meshes[k][1]);
    nc++;
  }
  if (long_fiber) {
    cases[nc] = (bench_case){.model = HFDEA_MODEL_LONG_FIBER, .nr = lf_radial};
    snprintf(cases[nc].label, sizeof cases[nc].label, "%dx-", lf_radial);
    nc++;
  }

  printf("bench_transient: %s\n", scenario_path);
  printf("  run: %d levels (%g V .. %g V, step %g V), dwell %g s, rise %g s, t_end %g s; "
         "rtol %g, atol %g, max_step %g s; history every %g s\n",
         n_levels, p->start, p->max, p->step, p->dwell, p->rise_time,
         t_end, base->solver.rtol,
         base->solver.atol, base->solver.max_step, base->output.history_interval);
  printf("  outputs: %s%s\n", root, out_root ? "" : " (removed at the end)");
  fflush(stdout);

  int failures = 0;
  for (int c = 0; c < nc; c++) {
    bench_case *b = &cases[c];
    hfdea_scenario s = *base;
    s.model = b->model;
    s.mesh.radial_elements = b->nr;
    if (b->model == HFDEA_MODEL_AXISYMMETRIC) s.mesh.axial_elements = b->nz;
    char dir[HFDEA_PATH_LEN];
    snprintf(dir, sizeof dir, "%s/%s-%s", root,
             b->model == HFDEA_MODEL_AXISYMMETRIC ? "axisymmetric" : "long-fiber", b->label);
    const hfdea_run_options opt = {.output_directory = dir, .quiet = 1, .progress = 0};
    const double t0 = hfdea_wall_clock();
    b->rc = hfdea_study_run(&s, &opt);
    b->bench_wall_s = hfdea_wall_clock() - t0;
    if (b->rc != HFDEA_OK) {
      snprintf(b->error, sizeof b->error, "%s: %s", hfdea_status_name(b->rc),
               hfdea_error_message());
      hfdea_error_clear();
      failures++;
    }
    if (read_summary(dir, b) != 0 && b->rc == HFDEA_OK) {
      snprintf(b->error, sizeof b->error, "no summary.json");
      b->rc = -1;
      failures++;
    }
    read_history(dir, t_end - 0.5 * p->dwell, b);
    if (!out_root) remove_outputs(dir);
    fprintf(stderr, "  done: %s %s  %.2f s%s%s\n",
            b->model == HFDEA_MODEL_AXISYMMETRIC ? "axisymmetric" : "long-fiber", b->label,
            b->bench_wall_s, b->rc == HFDEA_OK ? "" : "  STOPPED: ",
            b->rc == HFDEA_OK ? "" : b->error);
  }
  if (!out_root) rmdir(tmp_root);

  printf("\n%-12s %-6s %7s %8s %7s %7s %6s %7s %6s %9s %9s %9s %9s %6s %9s %12s %12s %s\n", "model",
         "mesh", "state", "nnz", "steps", "F-ev", "J-ev", "NLfail", "ETfail", "wall", "IDA",
         "assembly", "rest", "asm", "outside", "axial strain", "mean strain", "(min .. max)");
  printf("%-12s %-6s %7s %8s %7s %7s %6s %7s %6s %9s %9s %9s %9s %6s %9s %12s %12s %s\n", "", "RxA", "",
         "", "", "", "", "", "", "s", "s", "s", "s", "share", "s", "at t_end", "late dwell", "late dwell");
  for (int c = 0; c < nc; c++) {
    const bench_case *b = &cases[c];
    const double assembly = b->residual_s + b->jacobian_s;
    char strain[32] = "-", mean[32] = "-", range[64] = "";
    if (b->have_strain) snprintf(strain, sizeof strain, "%.6f", b->strain_top);
    if (b->have_mean) {
      snprintf(mean, sizeof mean, "%.6f", b->mean_strain);
      snprintf(range, sizeof range, "(%.6f .. %.6f)", b->min_strain, b->max_strain);
    }
    printf("%-12s %-6s %7ld %8ld %7ld %7ld %6ld %7ld %6ld %9.2f %9.2f %9.2f %9.2f %5.0f%% %9.2f "
           "%12s %12s %s\n",
           b->model == HFDEA_MODEL_AXISYMMETRIC ? "axisymmetric" : "long-fiber", b->label,
           b->n_state, b->nnz, b->steps, b->residual_evals, b->jacobian_evals,
           b->nonlinear_failures, b->error_test_failures, b->bench_wall_s, b->integration_s,
           assembly, b->integration_s - assembly,
           b->integration_s > 0 ? 100.0 * assembly / b->integration_s : 0.0,
           b->bench_wall_s - b->integration_s, strain, mean, range);
    if (b->rc != HFDEA_OK) printf("    ^ stopped early: %s\n", b->error);
  }
  printf("\nwall = the whole study (setup, loaded 0 V state by KINSOL, IDA, CSV output);\n"
         "IDA = wall time inside the integrator; assembly = residual + Jacobian seconds of\n"
         "the DAE (model assembly incl. mass and viscous terms); rest = IDA - assembly (KLU\n"
         "factorizations and solves, IDA's own work); asm share = assembly / IDA;\n"
         "outside = wall - IDA: model setup, the static initial state (KINSOL), the\n"
         "consistent states after each jump (IDACalcIC), and the observables and CSV row of\n"
         "every history sample (one per output.history_interval).  F-ev/J-ev: residual and\n"
         "Jacobian evaluations; NLfail/ETfail: nonlinear and error-test failures.\n"
         "Axial strain relative to the loaded 0 V state: at the end of the last dwell (%g V;\n"
         "steady.csv), and mean (min .. max) of history.csv over the second half of that\n"
         "dwell -- if the hanging mass still oscillates at the end of a dwell (little\n"
         "mass damping), the end value is a snapshot and the mean is the one to compare\n"
         "with bench_static.\n",
         p->max);
  hfdea_scenario_free(&base);
  return failures ? 1 : 0;
}
