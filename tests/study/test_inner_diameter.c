/* The paper's Figure 8 in scenarios/fiber-inner-diameter.yaml, run through
 * the real command: at 2 kV, constant wall and 20 % prestretch, the axial
 * strain rises and levels off with the inner diameter, the outer radial
 * strain rises and the inner radial strain falls.  Also checks that the
 * prestretch really is 20 % in every run and the wall stays 93 um. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "output/output.h"
#include "workdir.h"

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  char scenario[2048], out[2048], path[2100];
  snprintf(scenario, sizeof scenario, "%s/fiber-inner-diameter.yaml", argv[2]);
  snprintf(out, sizeof out, "%s/inner-diameter", argv[3]);
  char *av[] = {argv[1], "run", scenario, "-o", out, "--quiet", "--set", "output.plots=false",
                NULL};
  spawn_result r;
  snprintf(path, sizeof path, "%s/spawn-d", argv[3]);
  CHECK(spawn_run(av, path, &r) == 0);
  spawn_free(&r);
  hfdea_table t;
  snprintf(path, sizeof path, "%s/sweep.csv", out);
  CHECK(hfdea_table_read(path, &t) == 0);
  const int cr = hfdea_table_column(&t, "geometry.inner_radius_m"),
            cv = hfdea_table_column(&t, "voltage_V"), ca = hfdea_table_column(&t, "axial_strain"),
            ci = hfdea_table_column(&t, "inner_radial_strain"),
            co = hfdea_table_column(&t, "outer_radial_strain");
  CHECK(cr == 0 && cv > 0 && ca > 0 && ci > 0 && co > 0);
  double R[16], ax[16], in[16], ou[16];
  int n = 0;
  for (int i = 0; i < t.n_rows && n < 16; i++) {
    const double *row = t.data + (size_t)i * t.n_columns;
    if (row[cv] != 2000.0) continue;
    R[n] = row[cr];
    ax[n] = row[ca];
    in[n] = row[ci];
    ou[n] = row[co];
    printf("inner radius %6.1f um: axial %.4f %%, inner radial %.4f %%, outer radial %.4f %%\n",
           R[n] * 1e6, 100 * ax[n], 100 * in[n], 100 * ou[n]);
    n++;
  }
  CHECK(n == 8);
  for (int i = 1; i < n; i++) {
    CHECK(ax[i] > ax[i - 1]); /* axial strain rises ...              */
    CHECK(ou[i] > ou[i - 1]); /* outer radial strain rises           */
    CHECK(in[i] < in[i - 1]); /* inner radial strain falls           */
  }
  /* ... and levels off: the slope over the last interval is a small
   * fraction of the slope over the first */
  const double first = (ax[1] - ax[0]) / (R[1] - R[0]);
  const double last = (ax[n - 1] - ax[n - 2]) / (R[n - 1] - R[n - 2]);
  printf("axial-strain slope: first interval %.4g /m, last %.4g /m\n", first, last);
  CHECK(last < 0.05 * first);
  hfdea_table_free(&t);
  /* every run holds 20 % prestretch and the 93 um wall */
  for (int k = 1; k <= 8; k++) {
    snprintf(path, sizeof path, "%s/sweep-%03d/summary.json", out, k);
    char *js = spawn_slurp(path);
    const char *p = strstr(js, "\"prestretch\":");
    CHECK(p != NULL);
    if (p) CHECK_CLOSE(strtod(p + 13, NULL), 1.2, 1e-8);
    const char *w = strstr(js, "\"wall_thickness\":");
    CHECK(w != NULL);
    if (w) CHECK_REL(strtod(w + 17, NULL), 93e-6, 1e-12, 0.0);
    free(js);
  }
  CHECK_DONE();
}
