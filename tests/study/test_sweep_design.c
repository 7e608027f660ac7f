/* Design studies (issue 17): a grid sweep whose points pull in is a result,
 * and its pull-in voltages are located to the stated tolerance.
 *
 * Pull-in: a grid of inner radius x permittivity (wall held) of a hanging
 * Mooney-Rivlin tube, driven past the instability of every point by a
 * staircase, for the analytic and the long-fiber models.  Each point's
 * pullin_voltage_V in points.csv must be the long tube's own peak within the
 * tolerance.  The reference is found here without charge control: the
 * equilibrium is parameterized by the axial stretch lz -- at each lz the
 * voltage V(lz) that makes the length-controlled tube's axial force equal
 * the weight (bisection in V of hfdea_longtube_solve_length) -- and V(lz) is
 * maximized by a scan and a golden-section search to 1e-7 in lz (V is flat
 * there: 1e-14 in V).  The
 * analytic points are held to their sweep.pullin_tolerance (1e-7, and
 * located values lie below the peak: they are solved states), the long-fiber
 * points to the default 1e-4 plus the FEM's own error against the exact tube
 * (FEM_REL_TOL: 4 quadratic radial elements, bulk modulus 1e5 mu).
 *
 * Statuses: the same grid to a protocol.max between the points' pull-in
 * voltages ends with exit 0, the points above it `ok` with an empty
 * pullin_voltage_V, those below `pullin`; with a breakdown field, the
 * points `breakdown`; summary.json counts them.  A sweep none of whose
 * points reaches a level (an Arruda-Boyce tube prestretched beyond what its
 * locking stretch allows) fails with exit 3 and records every point as
 * failed. */
#include <stdlib.h>
#include <string.h>

#include "analytic/longtube.h"
#include "check.h"
#include "spawn.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "workdir.h"

/* Bytes of a file, -1 if it is not there. */
static long file_size(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fclose(f);
  return n;
}

#define MR_C10 64.5e3           /* Pa, fiber I (the paper's Table 2) */
#define MR_C01 17.3e3           /* Pa */
#define WALL 93e-6           /* m, held */
#define MASS 0.5e-3          /* kg */
#define GRAVITY 9.81         /* m/s^2 */
#define ANALYTIC_TOL 1e-7    /* sweep.pullin_tolerance of the analytic run */
#define DEFAULT_TOL 1e-4     /* the default, for the long-fiber run */
#define FEM_REL_TOL 2e-5     /* long-fiber model against the exact tube (measured 3e-6) */
#define LZ_TOL 1e-7          /* golden section in the axial stretch (V flat: 1e-14 in V) */
#define V_BISECT_REL 1e-13   /* bisection in V at one stretch, relative */
#define STATUS_LEVEL 250.0   /* V, the status grid's protocol.max is a multiple */
#define V_HIGH 3e4           /* V, above every voltage of this tube family */
enum { N_POINTS = 4, LZ_SCAN = 100, LINE = 4096, MAX_CELLS = 64 };

static const double radii[2] = {100e-6, 200e-6};
static const double perms[2] = {2.8, 3.6};

/* ---- the reference: V(lz) of the long tube, maximized ---------------------- */

static hfdea_longtube_params tube(double A, double eps_r) {
  hfdea_longtube_params p = {0};
  p.hyper.model = HFDEA_HYPER_MOONEY_RIVLIN;
  p.hyper.C10 = MR_C10;
  p.hyper.C01 = MR_C01;
  p.A = A;
  p.B = A + WALL;
  p.permittivity = eps_r * HFDEA_EPSILON0;
  return p;
}

/* The axial force of the tube held at stretch lz under voltage V (NaN: no
 * state on the path). */
static double force_at(const hfdea_longtube_params *p, double V, double lz) {
  hfdea_longtube_state st;
  if (hfdea_longtube_solve_length(p, V, lz, NULL, &st) != HFDEA_OK) {
    hfdea_error_clear();
    return NAN;
  }
  return st.axial_force;
}

/* The voltage at which the tube at stretch lz carries the weight: the force
 * falls as V rises, so bisection; NaN if lz is shorter than the 0 V state. */
static double voltage_at(const hfdea_longtube_params *p, double lz) {
  const double F = MASS * GRAVITY;
  if (!(force_at(p, 0.0, lz) > F)) return NAN;
  double lo = 0.0, hi = V_HIGH;
  while (hi - lo > V_BISECT_REL * hi) {
    const double mid = 0.5 * (lo + hi), f = force_at(p, mid, lz);
    if (f > F) lo = mid; /* still pulling harder than the weight: more voltage */
    else hi = mid;       /* below the weight, or past the state's existence */
  }
  return 0.5 * (lo + hi);
}

/* The first maximum of V(lz) beyond the 0 V stretch. */
static double reference_pullin(double A, double eps_r) {
  const hfdea_longtube_params p = tube(A, eps_r);
  hfdea_longtube_state st0;
  CHECK(hfdea_longtube_solve_force(&p, 0.0, MASS * GRAVITY, NULL, &st0) == HFDEA_OK);
  const double l0 = st0.lambda_z, span = 1.0;
  double best = l0, v_best = 0.0, a = l0, b = l0 + span;
  for (int k = 1; k <= LZ_SCAN; k++) {
    const double l = l0 + span * k / LZ_SCAN, v = voltage_at(&p, l);
    if (v < v_best) {
      a = best - span / LZ_SCAN;
      b = l;
      break;
    }
    best = l;
    v_best = v;
  }
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double vc = voltage_at(&p, c), vd = voltage_at(&p, d);
  while (b - a > LZ_TOL) {
    if (vc > vd) {
      b = d, d = c, vd = vc;
      c = b - g * (b - a), vc = voltage_at(&p, c);
    } else {
      a = c, c = d, vc = vd;
      d = a + g * (b - a), vd = voltage_at(&p, d);
    }
  }
  return fmax(vc, vd);
}

/* ---- running the sweep and reading points.csv ------------------------------- */

/* The grid scenario for `model` with `extra` lines appended (YAML). */
static void scenario(char *buf, size_t n, const char *model, double tol, double vmax,
                     const char *extra) {
  const int fem = strcmp(model, "analytic") != 0;
  snprintf(buf, n,
           "hfdea: 1\nname: design-grid\n"
           "geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}\n"
           "material:\n  hyperelastic: {model: mooney-rivlin, C10: %.17g, C01: %.17g}\n"
           "  density: 0\n  relative_permittivity: 2.8\n%s"
           "load: {hanging_mass: %.17g, gravity: %.17g}\n"
           "protocol: {type: staircase, start: 0 V, step: 250 V, max: %.17g}\n"
           "study: sweep\nmodel: %s\n%s"
           "sweep:\n  grid:\n    geometry.inner_radius: [100 um, 200 um]\n"
           "    material.relative_permittivity: [2.8, 3.6]\n"
           "  hold: geometry.wall_thickness\n  inner_study: static\n"
           "  pullin_tolerance: %.17g\n"
           "output: {plots: false, fields: none}\n%s",
           MR_C10, MR_C01, fem ? "  bulk_modulus: 1.636e10\n" : "", MASS, GRAVITY, vmax, model,
           fem ? "mesh: {radial_elements: 4}\n" : "", tol, extra);
}

typedef struct row {
  double radius, perm, pullin;
  char status[16];
} row;

/* Split a CSV line in place into at most max cells; their count. */
static int split(char *line, char **cell, int max) {
  int n = 0;
  line[strcspn(line, "\r\n")] = '\0';
  for (char *p = line; n < max;) {
    cell[n++] = p;
    p = strchr(p, ',');
    if (!p) break;
    *p++ = '\0';
  }
  return n;
}

static int find(char **names, int n, const char *name) {
  for (int c = 0; c < n; c++)
    if (!strcmp(names[c], name)) return c;
  return -1;
}

/* points.csv's rows (the swept values, status, pullin_voltage_V); count.
 * The header must begin point, the keys, status, pullin_voltage_V. */
static int read_points(const char *dir, row *rows, int max) {
  char path[HFDEA_PATH_LEN + 32], head[LINE], line[LINE];
  snprintf(path, sizeof path, "%s/points.csv", dir);
  FILE *f = fopen(path, "r");
  CHECKF(f != NULL, "no %s", path);
  if (!f) return 0;
  char *names[MAX_CELLS], *cell[MAX_CELLS];
  const int nn = fgets(head, sizeof head, f) ? split(head, names, MAX_CELLS) : 0;
  const int cr = find(names, nn, "geometry.inner_radius_m"),
            ce = find(names, nn, "material.relative_permittivity"),
            cs = find(names, nn, "status"), cv = find(names, nn, "pullin_voltage_V");
  CHECK(nn > 0 && !strcmp(names[0], "point") && cr == 1 && cs == (ce < 0 ? 2 : 3) &&
        cv == cs + 1);
  int n = 0;
  while (cs >= 0 && cv >= 0 && n < max && fgets(line, sizeof line, f)) {
    CHECK(split(line, cell, MAX_CELLS) == nn);
    rows[n].radius = strtod(cell[cr], NULL);
    rows[n].perm = ce < 0 ? NAN : strtod(cell[ce], NULL);
    snprintf(rows[n].status, sizeof rows[n].status, "%s", cell[cs]);
    rows[n].pullin = cell[cv][0] ? strtod(cell[cv], NULL) : NAN;
    n++;
  }
  fclose(f);
  return n;
}

/* Run `text` with the real hfdea command into dir; its exit code. */
static int run(const char *cli, const char *text, const char *dir) {
  char file[HFDEA_PATH_LEN + 16];
  snprintf(file, sizeof file, "%s.yaml", dir);
  FILE *f = fopen(file, "w");
  if (f) fputs(text, f);
  if (f) fclose(f);
  char *argv[] = {(char *)cli, "run", file, "-q", "--force", "-o", (char *)dir, NULL};
  spawn_result r;
  const int code = spawn_run(argv, dir, &r);
  if (code != 0 && code != 3) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  return code;
}

/* The reference of grid point i, computed once. */
static double ref_of(int i) {
  static double ref[N_POINTS];
  if (!(ref[i] > 0.0)) ref[i] = reference_pullin(radii[i / 2], perms[i % 2]);
  return ref[i];
}

static void check_pullin(const char *cli, const char *model, double tol, double allowed) {
  char text[LINE], dir[64];
  snprintf(dir, sizeof dir, "pullin-%s", model);
  scenario(text, sizeof text, model, tol, 10e3, "");
  CHECKF(run(cli, text, dir) == 0, "%s grid did not exit 0", model);
  row rows[N_POINTS];
  CHECK(read_points(dir, rows, N_POINTS) == N_POINTS);
  for (int i = 0; i < N_POINTS; i++) {
    /* the grid's order: the first key slowest */
    CHECK(rows[i].radius == radii[i / 2] && rows[i].perm == perms[i % 2]);
    const double ref = ref_of(i);
    const double err = rows[i].pullin / ref - 1.0;
    printf("%-10s A = %3.0f um, eps_r = %.1f: located %.9f V, tube's peak %.9f V, %+.2e "
           "(allowed %.1e)\n", model, radii[i / 2] * 1e6, perms[i % 2], rows[i].pullin, ref,
           err, allowed);
    CHECK(!strcmp(rows[i].status, "pullin"));
    CHECK(fabs(err) <= allowed);
    /* a located voltage is a solved state's: below the exact peak */
    if (!strcmp(model, "analytic")) CHECK(err <= 1e-12);
  }
}

/* A protocol.max between the points' pull-in voltages: ok and pullin; a
 * breakdown field every point reaches before its pull-in: breakdown. */
static void check_statuses(const char *cli) {
  char text[LINE];
  row rows[N_POINTS];
  double ref[N_POINTS];
  for (int i = 0; i < N_POINTS; i++) ref[i] = ref_of(i);
  /* a protocol.max just above the second pull-in voltage: two pull in */
  double sorted[N_POINTS];
  memcpy(sorted, ref, sizeof sorted);
  for (int i = 1; i < N_POINTS; i++)
    for (int j = i; j > 0 && sorted[j] < sorted[j - 1]; j--) {
      const double t = sorted[j];
      sorted[j] = sorted[j - 1];
      sorted[j - 1] = t;
    }
  const double vmax = STATUS_LEVEL * ceil(sorted[1] / STATUS_LEVEL);
  CHECKF(vmax > sorted[1] && vmax < sorted[2], "no level between %g and %g V", sorted[1],
         sorted[2]);
  scenario(text, sizeof text, "analytic", DEFAULT_TOL, vmax, "");
  CHECK(run(cli, text, "statuses") == 0);
  CHECK(read_points("statuses", rows, N_POINTS) == N_POINTS);
  int n_ok = 0, n_pullin = 0;
  for (int i = 0; i < N_POINTS; i++) {
    const int pulls = ref[i] < vmax;
    CHECKF(!strcmp(rows[i].status, pulls ? "pullin" : "ok"), "point %d: %s at %g V (peak %g V)",
           i + 1, rows[i].status, vmax, ref[i]);
    CHECK(pulls ? fabs(rows[i].pullin / ref[i] - 1.0) <= DEFAULT_TOL : isnan(rows[i].pullin));
    n_ok += !pulls;
    n_pullin += pulls;
  }
  CHECK(n_ok > 0 && n_pullin > 0);
  char *summary = spawn_slurp("statuses/summary.json");
  char want[128];
  snprintf(want, sizeof want, "\"ok\": %d,\n    \"pullin\": %d,\n    \"breakdown\": 0,\n"
           "    \"failed\": 0", n_ok, n_pullin);
  CHECKF(summary && strstr(summary, want), "summary.json lacks %s", want);
  free(summary);
  /* a field every point passes on its way to the pull-in (above 50 MV/m
   * there, measured) */
  scenario(text, sizeof text, "analytic", DEFAULT_TOL, 10e3, "");
  char *mat = strstr(text, "  density: 0\n");
  char patched[LINE];
  snprintf(patched, sizeof patched, "%.*s  breakdown_field: 30 MV/m\n%s", (int)(mat - text),
           text, mat);
  CHECK(run(cli, patched, "breakdown") == 0);
  CHECK(read_points("breakdown", rows, N_POINTS) == N_POINTS);
  for (int i = 0; i < N_POINTS; i++) CHECK(!strcmp(rows[i].status, "breakdown"));
}

/* No point reaches a level: exit 3, every point failed, the table written. */
static void check_all_failed(const char *cli) {
  const char text[] =
      "hfdea: 1\nname: design-none\n"
      "geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}\n"
      "material:\n  hyperelastic: {model: arruda-boyce, mu: 100 kPa, locking_stretch: 1.3}\n"
      "  density: 0\n  relative_permittivity: 2.8\n"
      "load: {prestretch: 2.5}\n"
      "protocol: {type: staircase, start: 0 V, step: 500 V, max: 1 kV}\n"
      "study: sweep\nmodel: analytic\n"
      "sweep:\n  grid: {geometry.inner_radius: [100 um, 200 um]}\n"
      "  hold: geometry.wall_thickness\n"
      "output: {plots: false, fields: none}\n";
  CHECK(run(cli, text, "none") == 3);
  row rows[2];
  CHECK(read_points("none", rows, 2) == 2);
  CHECK(!strcmp(rows[0].status, "failed") && !strcmp(rows[1].status, "failed"));
  char *summary = spawn_slurp("none/summary.json");
  CHECK(summary && strstr(summary, "\"failed\": 2") && strstr(summary, "\"exit_status\": 3"));
  free(summary);
}

/* The Fig. 8 scenario (scenarios/fiber-design-map.yaml) on a 3 x 2 grid: a
 * map per sweep.map column, listed in the manifest; its one-key cut gives
 * the line instead.  The pull-in voltage falls with the prestretch at every
 * radius (the wall thins), and the strain at 2 kV rises with the radius at
 * every prestretch (the paper's Fig. 8 trend). */
static void check_plots(const char *cli, const char *scenarios) {
  char file[HFDEA_PATH_LEN + 64];
  snprintf(file, sizeof file, "%s/fiber-design-map.yaml", scenarios);
  char *av[] = {(char *)cli, "run", file, "-q", "--force", "-o", "map", "--set",
                "sweep.grid={geometry.inner_radius: [25 um, 150 um, 600 um], "
                "load.prestretch: [1.1, 1.3]}", NULL};
  spawn_result r;
  CHECK(spawn_run(av, "map", &r) == 0);
  spawn_free(&r);
  char *manifest = spawn_slurp("map/.hfdea-manifest");
  CHECK(manifest && strstr(manifest, "file plots/map_axial_strain_at_2000V.png") &&
        strstr(manifest, "file plots/map_pullin_voltage_V.png"));
  free(manifest);
  CHECK(file_size("map/plots/map_axial_strain_at_2000V.png") > 0 &&
        file_size("map/plots/map_pullin_voltage_V.png") > 0);
  hfdea_table t;
  CHECK(hfdea_table_read("map/points.csv", &t) == HFDEA_OK);
  const int cv = hfdea_table_column(&t, "pullin_voltage_V");
  const int ce = hfdea_table_column(&t, "axial_strain_at_2000V");
  CHECK(t.n_rows == 6 && cv >= 0 && ce >= 0);
  for (int a = 0; t.n_rows == 6 && cv >= 0 && ce >= 0 && a < 3; a++) {
    CHECK(t.data[(2 * a + 1) * t.n_columns + cv] < t.data[2 * a * t.n_columns + cv]);
    if (a) for (int p = 0; p < 2; p++)
      CHECK(t.data[(2 * a + p) * t.n_columns + ce] > t.data[(2 * a - 2 + p) * t.n_columns + ce]);
  }
  hfdea_table_free(&t);
  char *line[] = {(char *)cli, "run", file, "-q", "--force", "-o", "line", "--set",
                  "sweep.grid={geometry.inner_radius: [25 um, 600 um]}", "--set",
                  "sweep.map=[pullin_voltage_V]", NULL};
  CHECK(spawn_run(line, "line", &r) == 0);
  spawn_free(&r);
  CHECK(file_size("line/plots/sweep_pullin_voltage_V.png") > 0);
  /* up to 2 kV no point pulls in: no empty frame of pullin_voltage_V (review F17), the
   * summary's warning says why; the strain's line is still drawn */
  char *none[] = {(char *)cli, "run", file, "-q", "--force", "-o", "none", "--set",
                  "sweep.grid={geometry.inner_radius: [25 um, 600 um]}", "--set",
                  "sweep.map=[pullin_voltage_V, axial_strain_at_2000V]", "--set",
                  "protocol.max=2 kV", NULL};
  CHECK(spawn_run(none, "none", &r) == 0);
  spawn_free(&r);
  CHECK(file_size("none/plots/sweep_pullin_voltage_V.png") < 0);
  CHECK(file_size("none/plots/sweep_axial_strain_at_2000V.png") > 0);
  char *json = spawn_slurp("none/summary.json");
  CHECK(json && strstr(json, "sweep.map pullin_voltage_V: no point has a value (no point "
                             "pulled in up to its protocol.max)"));
  free(json);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 3) {
    fprintf(stderr, "usage: %s WORKDIR HFDEA SCENARIOS\n", argv[0]);
    return 2;
  }
  const char *cli = argv[1];
  check_pullin(cli, "analytic", ANALYTIC_TOL, ANALYTIC_TOL);
  check_pullin(cli, "long-fiber", DEFAULT_TOL, DEFAULT_TOL + FEM_REL_TOL);
  check_statuses(cli);
  check_all_failed(cli);
  check_plots(cli, argv[2]);
  CHECK_DONE();
}
