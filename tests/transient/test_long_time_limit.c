/* Long-time limit (docs/physics.md §5, §9): the state at the end of each dwell of
 * a staircase equals the static KINSOL equilibrium at that level.  The
 * transient study (hfdea_study_run) runs the staircase with drag on the
 * mass (critical for the 0 V tangent stiffness, so every dwell settles to
 * ~1e-9) and tight tolerances; its steady.csv is compared, level by level,
 * with static solves continued from the same loaded reference: axial strain
 * to 1e-6 relative (also the radial strains and the charge), and every row
 * says settled = 1.
 *
 * Runs: long-fiber with a 1 ms rise, long-fiber with true jumps (IDACalcIC
 * re-initialization), and the axisymmetric model (2 mm, small mesh, sliding
 * ends) with true jumps, plus one Maxwell branch in the long-fiber jump run
 * (the dwell is then 30 times a bound of the creep time, lengthened by the
 * drag, so the branch relaxes too). */
#include <unistd.h>

#include "check.h"
#include "fixtures.h"
#include "material/material.h"
#include "output/output.h"
#include "study/study_impl.h"
#include "tr_common.h"
#include "workdir.h"

enum { MAX_ROWS = 64, N_COLS = HFDEA_STEADY_COLUMNS };

/* Read a numeric CSV with a header line; returns the row count or -1. */
static int read_csv(const char *path, double rows[][N_COLS], int max_rows) {
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[8192];
  int n = 0;
  if (!fgets(line, sizeof line, f)) {
    fclose(f);
    return -1;
  }
  while (n < max_rows && fgets(line, sizeof line, f)) {
    char *p = line;
    for (int c = 0; c < N_COLS; c++) {
      rows[n][c] = strtod(p, &p);
      if (*p == ',') p++;
    }
    n++;
  }
  fclose(f);
  return n;
}

static int column(const char *name) {
  for (int c = 0; c < N_COLS; c++)
    if (strcmp(hfdea_steady_columns[c], name) == 0) return c;
  return -1;
}

static void run_case(const char *label, hfdea_scenario *s) {
  const double w0 = hfdea_wall_clock();
  /* drag: critical for the tangent stiffness at 0 V */
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  hfdea_observables o;
  CHECK(tr_static(s, 0.0, &eq, &ref, &o) == HFDEA_OK);
  double k = 0.0;
  CHECK(tr_axial_stiffness(eq, ref.hanging_mass, 0.0, o.length, 1e-5, &k) == HFDEA_OK);
  hfdea_equilibrium_free(&eq);
  const double M = s->load.hanging_mass + tr_wall_mass(s) / 3.0;
  s->load.mass_damping = 2.0 * sqrt(k * M);
  const double omega = sqrt(k / M);
  s->study = HFDEA_STUDY_TRANSIENT;
  s->protocol.dwell = 25.0 / omega; /* critically damped: (1 + 25) e^-25 ~ 4e-10 */
  /* with a branch the slowest mode is the creep, lengthened by the drag: its
   * time constant is below τ_r + c/k + 1/ω, τ_r = τ (μ0 + G)/μ0 */
  const double mu0 = hfdea_material_mu0(&s->material.hyperelastic);
  for (int b = 0; b < s->material.n_branches; b++) {
    const hfdea_maxwell_branch *br = &s->material.branch[b];
    const double slow = br->relaxation_time * (mu0 + br->shear_modulus) / mu0 +
                        s->load.mass_damping / k + 1.0 / omega;
    s->protocol.dwell = fmax(s->protocol.dwell, 30.0 * slow);
  }
  s->output.history_interval = s->protocol.dwell / 4.0;
  char dir[256];
  snprintf(dir, sizeof dir, "out_long_time_limit_%s", label);
  hfdea_run_options opt = {.output_directory = dir, .quiet = 1};
  int rc = hfdea_study_run(s, &opt);
  CHECK(rc == HFDEA_OK);
  if (rc != HFDEA_OK) hfdea_error_print(stderr);
  char path[512];
  snprintf(path, sizeof path, "%s/steady.csv", dir);
  static double rows[MAX_ROWS][N_COLS];
  const int n = read_csv(path, rows, MAX_ROWS);
  const int n_levels = (int)lround((s->protocol.max - s->protocol.start) / s->protocol.step) + 1;
  printf("%s: omega %.4g rad/s, drag %.4g N s/m, dwell %.4g s, %d steady rows (want %d)\n",
         label, omega, s->load.mass_damping, s->protocol.dwell, n, n_levels);
  CHECK(n == n_levels);
  /* static solves level by level, continued from the same loaded reference */
  CHECK(tr_static(s, 0.0, &eq, &ref, &o) == HFDEA_OK);
  const int cV = column("voltage_V"), cE = column("axial_strain"),
            cI = column("inner_radial_strain"), cO = column("outer_radial_strain"),
            cQ = column("charge_C"), cS = column("settled");
  CHECK(cV >= 0 && cE >= 0 && cI >= 0 && cO >= 0 && cQ >= 0 && cS >= 0);
  double worst = 0.0;
  for (int i = 0; i < n; i++) {
    const double V = rows[i][cV];
    hfdea_observables os;
    CHECK(tr_static_to(eq, &ref.control, V, &os) == HFDEA_OK);
    double e[4];
    hfdea_strains(&ref.obs, &os, e);
    const double de = rows[i][cE] - e[0];
    printf("  %7.1f V: axial strain transient %.12e static %.12e rel %+.2e | inner %+.2e "
           "outer %+.2e charge %+.2e\n",
           V, rows[i][cE], e[0], e[0] != 0.0 ? de / e[0] : de,
           e[1] != 0.0 ? rows[i][cI] / e[1] - 1.0 : rows[i][cI],
           e[2] != 0.0 ? rows[i][cO] / e[2] - 1.0 : rows[i][cO],
           V != 0.0 ? rows[i][cQ] / os.charge - 1.0 : rows[i][cQ] - os.charge);
    /* dwells long enough to reach the static state to 1e-6 are settled,
     * judged from only the end of each (a history row per quarter dwell) */
    CHECK(rows[i][cS] == 1.0);
    if (V == 0.0) {
      CHECK_CLOSE(rows[i][cE], e[0], 1e-10);
      continue;
    }
    worst = fmax(worst, fabs(de / e[0]));
    CHECK_REL(rows[i][cE], e[0], 1e-6, 0.0);
    CHECK_REL(rows[i][cI], e[1], 1e-6, 0.0);
    CHECK_REL(rows[i][cO], e[2], 1e-6, 0.0);
    CHECK_REL(rows[i][cQ], os.charge, 1e-6, 0.0);
  }
  hfdea_equilibrium_free(&eq);
  printf("  worst relative axial-strain difference %.2e; %.2f s\n", worst,
         hfdea_wall_clock() - w0);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double t0 = hfdea_wall_clock();
  hfdea_scenario s;
  fixture_long_fiber1(&s);
  s.protocol.start = 0.0;
  s.protocol.step = 250.0;
  s.protocol.max = 1000.0;
  s.protocol.rise_time = 1e-3;
  s.solver.rtol = 1e-9;
  s.solver.atol = 1e-12;
  run_case("long_fiber_rise", &s);

  s.protocol.rise_time = 0.0;
  s.material.n_branches = 1;
  s.material.branch[0] = (hfdea_maxwell_branch){50e3, 0.02};
  run_case("long_fiber_jump_visco", &s);

  fixture_fiber1(&s);
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  s.geometry.length = 2e-3;
  s.mesh.radial_elements = 2;
  s.mesh.axial_elements = 4;
  s.load.hanging_mass = 0.1e-3;
  s.protocol.start = 0.0;
  s.protocol.step = 500.0;
  s.protocol.max = 1000.0;
  s.protocol.rise_time = 0.0;
  s.solver.rtol = 1e-9;
  s.solver.atol = 1e-12;
  run_case("axisymmetric_jump", &s);
  printf("total %.2f s\n", hfdea_wall_clock() - t0);
  CHECK_DONE();
}
