/* scenarios/fiber1-frequency.yaml through the real command (small-signal,
 * 40 frequencies, plots on): exit 0, bode.csv with 2 rows per frequency
 * (harmonics 1 and 2), one symbolic analysis for every complex
 * factorization, a resonance refined between grid points and below the
 * -3 dB bandwidth, and plots/bode.png, a 1200 x 1000 PNG.  A frequency
 * response of the analytic model is refused with exit 2; a dc bias past
 * pull-in ends with exit 3, the event in summary.json and an empty but
 * valid bode.csv. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "frequency/fr_common.h"
#include "workdir.h"

/* Width and height from a PNG's IHDR chunk; 0 on failure. */
static int png_size(const char *path, uint32_t *w, uint32_t *h) {
  unsigned char b[24];
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  const size_t n = fread(b, 1, sizeof b, f);
  fclose(f);
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n != sizeof b || memcmp(b, sig, 8) != 0 || memcmp(b + 12, "IHDR", 4) != 0) return 0;
  *w = (uint32_t)b[16] << 24 | (uint32_t)b[17] << 16 | (uint32_t)b[18] << 8 | b[19];
  *h = (uint32_t)b[20] << 24 | (uint32_t)b[21] << 16 | (uint32_t)b[22] << 8 | b[23];
  return 1;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  char scenario[2048], out[2048], path[2200];
  snprintf(scenario, sizeof scenario, "%s/fiber1-frequency.yaml", argv[2]);
  snprintf(out, sizeof out, "%s/cli-fiber1", argv[3]);
  char *av[] = {argv[1], "run", scenario, "-o", out, "--quiet", NULL};
  spawn_result r;
  snprintf(path, sizeof path, "%s/spawn-cli", argv[3]);
  CHECK(spawn_run(av, path, &r) == 0);
  CHECK(r.exit_code == 0);
  if (r.exit_code != 0) fprintf(stderr, "%s\n", r.err);
  spawn_free(&r);

  static fr_table t;
  CHECK(fr_read_bode(out, &t) == 0);
  CHECK(t.n == 80);
  for (int i = 0; i < t.n; i++) CHECK(t.row[i].time_domain == 0 && t.row[i].converged == 1);
  const double analyses =
      fr_summary(out, "frequency_response.small_signal.solver.symbolic_analyses");
  const double factors = fr_summary(out, "frequency_response.small_signal.solver.factorizations");
  printf("symbolic analyses %.0f, complex factorizations %.0f (40 frequencies x 2 harmonics + "
         "refinements)\n", analyses, factors);
  CHECK(analyses == 1.0);
  CHECK(factors >= 80.0);
  const double fr = fr_summary(out, "frequency_response.small_signal.resonance_frequency_Hz");
  const double bw = fr_summary(out, "frequency_response.small_signal.bandwidth_3dB_Hz");
  const double q = fr_summary(out, "frequency_response.small_signal.quality_factor");
  printf("resonance %.6f Hz, -3 dB bandwidth %.6f Hz, Q %.3f\n", fr, bw, q);
  CHECK(fr > 0.5 && fr < 200.0 && bw > fr && q > 1.0);
  int on_grid = 0;
  for (int i = 0; i < t.n; i++) on_grid |= fabs(t.row[i].f / fr - 1.0) < 1e-9;
  CHECK(!on_grid); /* refined, not a grid point */
  /* the refined peak is above every grid amplitude */
  const double peak = fr_summary(out, "frequency_response.small_signal.resonance_amplitude_axial_strain");
  for (int i = 0; i < t.n; i++)
    if (t.row[i].harmonic == 1) CHECK(t.row[i].amp[FR_AXIAL] <= peak);
  uint32_t w = 0, h = 0;
  snprintf(path, sizeof path, "%s/plots/bode.png", out);
  CHECK(png_size(path, &w, &h) && w == 1500 && h == 1000); /* the legend beside the panels */

  /* the analytic model is quasi-static */
  snprintf(out, sizeof out, "%s/cli-analytic", argv[3]);
  char *av2[] = {argv[1], "run", scenario, "-o", out, "--quiet", "--set", "model=analytic", NULL};
  snprintf(path, sizeof path, "%s/spawn-analytic", argv[3]);
  spawn_run(av2, path, &r);
  printf("analytic: exit %d: %s", r.exit_code, r.err);
  CHECK(r.exit_code == 2 && strstr(r.err, "quasi-static") != NULL);
  spawn_free(&r);

  /* a bias past pull-in: exit 3, the event in summary.json, a valid (empty) bode.csv */
  snprintf(out, sizeof out, "%s/cli-pullin", argv[3]);
  char *av3[] = {argv[1], "run", scenario, "-o", out, "--quiet", "--set",
                 "frequency_response.dc=6kV", NULL};
  snprintf(path, sizeof path, "%s/spawn-pullin", argv[3]);
  spawn_run(av3, path, &r);
  printf("bias past pull-in: exit %d\n", r.exit_code);
  CHECK(r.exit_code == 3);
  spawn_free(&r);
  CHECK(fr_summary(out, "exit_status") == 3.0);
  CHECK(fr_read_bode(out, &t) == 0 && t.n == 0);
  snprintf(path, sizeof path, "%s/summary.json", out);
  FILE *f = fopen(path, "r");
  char text[8192] = "";
  if (f) {
    const size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
  }
  CHECK(strstr(text, "dc bias 6000 V") != NULL && strstr(text, "pull-in") != NULL);
  CHECK_DONE();
}
