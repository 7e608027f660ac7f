/* Holding force two ways, through the real command: the blocked force of
 * scenarios/fiber1-holding-force.yaml (the 0.6 g loaded length held, 2 kV)
 * must equal the force read off the force-stroke lines of
 * scenarios/fiber1-force-stroke.yaml: on the 2 kV line, the weight m* that
 * gives the 0.6 g length at 0 V, interpolated linearly between the swept
 * masses, and F_blocked = (0.6 g - m*) g.  The plots are drawn
 * (force_voltage.png, force_stroke.png, sweep_levels.png).
 * usage: test_holding_force HFDEA_EXECUTABLE SCENARIOS_DIR BINARY_DIR */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "workdir.h"

static const double MASS = 0.6e-3;   /* kg, the held load            */
static const double GRAVITY = 9.81;  /* m/s^2, as the scenarios      */
static const double VOLTAGE = 2000.0;
/* linear interpolation over 0.1 g of a gently convex line */
static const double INTERPOLATION_REL_TOL = 0.02;

static int run(const char *hfdea, const char *yaml, const char *out, const char *scratch) {
  char *a[] = {(char *)hfdea, "run", (char *)yaml, "-o", (char *)out, "--quiet", NULL};
  spawn_result r;
  const int code = spawn_run(a, scratch, &r);
  if (code) printf("%s: exit %d\n%s", yaml, code, r.err);
  spawn_free(&r);
  return code;
}

static double at(const hfdea_table *t, int row, const char *col) {
  const int c = hfdea_table_column(t, col);
  CHECK(c >= 0);
  return c >= 0 ? t->data[(size_t)row * t->n_columns + c] : NAN;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  char yaml[2048], out_h[2048], out_s[2048], path[2300];
  snprintf(yaml, sizeof yaml, "%s/fiber1-holding-force.yaml", argv[2]);
  snprintf(out_h, sizeof out_h, "%s/holding-force", argv[3]);
  snprintf(path, sizeof path, "%s/spawn-hf", argv[3]);
  CHECK(run(argv[1], yaml, out_h, path) == 0);
  snprintf(yaml, sizeof yaml, "%s/fiber1-force-stroke.yaml", argv[2]);
  snprintf(out_s, sizeof out_s, "%s/force-stroke", argv[3]);
  snprintf(path, sizeof path, "%s/spawn-fs", argv[3]);
  CHECK(run(argv[1], yaml, out_s, path) == 0);

  hfdea_table h, s;
  snprintf(path, sizeof path, "%s/steady.csv", out_h);
  CHECK(hfdea_table_read(path, &h) == HFDEA_OK);
  const double blocked = at(&h, h.n_rows - 1, "blocked_force_N");
  const double held_length = at(&h, 0, "length_m");
  CHECK(at(&h, h.n_rows - 1, "voltage_V") == VOLTAGE);
  snprintf(path, sizeof path, "%s/sweep.csv", out_s);
  CHECK(hfdea_table_read(path, &s) == HFDEA_OK);
  /* the 2 kV line: (mass, length) per run */
  double m[32], len[32];
  int n = 0;
  for (int r = 0; r < s.n_rows && n < 32; r++)
    if (at(&s, r, "voltage_V") == VOLTAGE) {
      m[n] = at(&s, r, "load.hanging_mass_kg");
      len[n++] = at(&s, r, "length_m");
    }
  CHECK(n >= 2);
  double m_star = NAN;
  for (int i = 0; i + 1 < n; i++)
    if (held_length >= len[i] && held_length <= len[i + 1])
      m_star = m[i] + (m[i + 1] - m[i]) * (held_length - len[i]) / (len[i + 1] - len[i]);
  const double from_lines = (MASS - m_star) * GRAVITY;
  printf("held length %.6f mm: blocked force %.4f mN (fixed length), %.4f mN from the 2 kV "
         "force-stroke line (m* = %.4f g)\n", held_length * 1e3, blocked * 1e3,
         from_lines * 1e3, m_star * 1e3);
  CHECK(blocked > 0.0);
  CHECK_REL(from_lines, blocked, INTERPOLATION_REL_TOL, 0.0);
  hfdea_table_free(&h);
  hfdea_table_free(&s);
  struct stat st;
  snprintf(path, sizeof path, "%s/plots/force_voltage.png", out_h);
  CHECK(stat(path, &st) == 0 && st.st_size > 0);
  snprintf(path, sizeof path, "%s/plots/force_stroke.png", out_s);
  CHECK(stat(path, &st) == 0 && st.st_size > 0);
  snprintf(path, sizeof path, "%s/plots/sweep_levels.png", out_s);
  CHECK(stat(path, &st) == 0 && st.st_size > 0);
  CHECK_DONE();
}
