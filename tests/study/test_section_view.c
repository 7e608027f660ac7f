/* What section.png draws (study_io/section_view.c), checked against a hand
 * computation on small grids, not against pixels.
 *
 * 1. Positions: the reference at X + u_ref, the shown state at
 *    X + u_ref + s (u - u_ref), node by node, written out by hand for a
 *    3 x 5 grid with s = 5 (and s = 1: true positions).
 * 2. A partial electrode [0.25, 0.75] with both ends clamped: the covered
 *    outer-surface rows are exactly those with Z in [L/4, 3L/4]; the plotter
 *    is told both ends are clamped; zooms go to the clamped bottom end, both
 *    electrode edges and the clamped top end, bottom to top, each window
 *    around its feature's reference position and shifted so that the
 *    feature's drawn position lands on it.
 * 3. Sliding ends and a full electrode: every row covered, no clamp, one
 *    zoom at mid-length.
 * 4. A displacement that s = 5 would turn inside out (the wall thinned by
 *    60 %) is drawn at the largest scale that leaves a quarter of the wall:
 *    0.75 / 0.6 = 1.25, and the legend says so.
 * 5. The real thing: a clamped, partly covered fiber solved by the command
 *    writes a section.png (the plot of this data). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "study_io/section_view.h"
#include "workdir.h"

enum { NR = 3, NZ = 5, NN = NR * NZ };
static const double A = 100e-6, H = 50e-6, L = 4e-3; /* inner radius, wall, length */

typedef struct grid {
  double R[NN], Z[NN], ur0[NN], uz0[NN], ur[NN], uz[NN], phi[NN];
} grid;

/* The reference: a 10 % stretch (uz0 = 0.1 Z) and the wall moved in by
 * 1 um; the shown state: ur = ur0 + dr_i at i, uz = uz0 + 2e-3 Z. */
static void make_grid(grid *g, const double dr[NR]) {
  for (int j = 0; j < NZ; j++)
    for (int i = 0; i < NR; i++) {
      const int k = i + NR * j;
      g->R[k] = A + H * i / (NR - 1);
      g->Z[k] = L * j / (NZ - 1);
      g->ur0[k] = -1e-6;
      g->uz0[k] = 0.1 * g->Z[k];
      g->ur[k] = g->ur0[k] + dr[i];
      g->uz[k] = g->uz0[k] + 2e-3 * g->Z[k];
      g->phi[k] = 1000.0 * (NR - 1 - i) / (NR - 1);
    }
}

static hfdea_section_nodes nodes_of(const grid *g) {
  return (hfdea_section_nodes){NR, NZ, g->R, g->Z, g->ur0, g->uz0, g->ur, g->uz, g->phi};
}

static void test_positions(void) {
  const double dr[NR] = {3e-6, 2e-6, 1e-6}; /* the wall thins by 2 um */
  grid g;
  make_grid(&g, dr);
  const hfdea_section_nodes n = nodes_of(&g);
  hfdea_section_setup su = {.length = L, .wall = H, .coverage = {0.0, 1.0}, .scale = 5.0,
                            .voltage = 2000.0, .title = "t"};
  hfdea_section_view v;
  CHECK(hfdea_section_view_build(&n, &su, &v) == HFDEA_OK);
  const hfdea_plot_section_spec *sp = &v.spec;
  CHECK(v.scale == 5.0 && sp->nodes_r == NR && sp->nodes_z == NZ);
  /* node (i = 2, j = 3): R = 150 um, Z = 3 mm.  Reference: r = 150 - 1 = 149 um,
   * z = 3 + 0.3 = 3.3 mm.  Shown: r = 149 + 5 x 1 = 154 um, z = 3.3 + 5 x 6 um
   * = 3.33 mm. */
  const int k = 2 + NR * 3;
  CHECK_CLOSE(sp->r_ref[k], 149e-6, 1e-15);
  CHECK_CLOSE(sp->z_ref[k], 3.3e-3, 1e-15);
  CHECK_CLOSE(sp->r[k], 154e-6, 1e-15);
  CHECK_CLOSE(sp->z[k], 3.33e-3, 1e-15);
  /* node (0, 0): r_ref = 99 um, r = 99 + 15 = 114 um, z = z_ref = 0 */
  CHECK_CLOSE(sp->r_ref[0], 99e-6, 1e-15);
  CHECK_CLOSE(sp->r[0], 114e-6, 1e-15);
  CHECK(sp->z[0] == 0.0 && sp->z_ref[0] == 0.0);
  for (int q = 0; q < NN; q++) CHECK(sp->value[q] == g.phi[q]);
  CHECK(strstr(sp->state_text, "2 kV = 0 V + 5 × the voltage-induced displacement") != NULL);
  CHECK(strstr(sp->ref_text, "0 V, true position") != NULL);
  hfdea_section_view_release(&v);

  /* scale 1: the shown state where it is */
  su.scale = 1.0;
  CHECK(hfdea_section_view_build(&n, &su, &v) == HFDEA_OK);
  CHECK_CLOSE(v.spec.r[k], 150e-6, 1e-15);
  CHECK_CLOSE(v.spec.z[k], 3.306e-3, 1e-15);
  CHECK(strstr(v.spec.state_text, "true position") != NULL);
  hfdea_section_view_release(&v);

  /* bad input */
  su.scale = 0.0;
  CHECK(hfdea_section_view_build(&n, &su, &v) == HFDEA_ERR_INTERNAL);
  hfdea_error_clear();
}

static void test_features(void) {
  const double dr[NR] = {3e-6, 2e-6, 1e-6};
  grid g;
  make_grid(&g, dr);
  const hfdea_section_nodes n = nodes_of(&g);
  /* a 4 mm fiber of 50 um wall: zooms of a few walls fit between the features */
  const hfdea_section_setup su = {.length = L, .wall = H, .coverage = {0.25, 0.75},
                                  .clamped_bottom = 1, .clamped_top = 1, .scale = 5.0,
                                  .voltage = 2000.0};
  hfdea_section_view v;
  CHECK(hfdea_section_view_build(&n, &su, &v) == HFDEA_OK);
  const hfdea_plot_section_spec *sp = &v.spec;
  /* Z = 0, 1, 2, 3, 4 mm: rows 1..3 lie in [1 mm, 3 mm] */
  CHECK(sp->electrode_j0 == 1 && sp->electrode_j1 == 3);
  CHECK(sp->clamped_bottom == 1 && sp->clamped_top == 1);
  CHECK(sp->n_zooms == 4);
  static const int rows[4] = {0, 1, 3, 4};
  static const hfdea_plot_zoom_anchor anchors[4] = {HFDEA_PLOT_ZOOM_LOW, HFDEA_PLOT_ZOOM_CENTER,
                                                    HFDEA_PLOT_ZOOM_CENTER, HFDEA_PLOT_ZOOM_HIGH};
  static const char *const what[4] = {"bottom end (clamped)", "lower electrode edge",
                                      "upper electrode edge", "top end (clamped)"};
  for (int q = 0; q < 4 && q < sp->n_zooms; q++) {
    const hfdea_plot_section_zoom *zm = &sp->zoom[q];
    const int k = NR - 1 + NR * rows[q];
    /* the feature's reference position by hand: 1.1 Z; its drawn position
     * 1.1 Z + 5 x 2e-3 Z = 1.11 Z, so the shift is -0.01 Z */
    const double zr = 1.1 * g.Z[k];
    CHECK_CLOSE(zm->origin, zr, 1e-15);
    CHECK_CLOSE(zm->shift, -0.01 * g.Z[k], 1e-15);
    CHECK_CLOSE(sp->z[k] + zm->shift, zr, 1e-15);
    CHECK(zm->anchor == anchors[q]);
    CHECK(zm->z_min < zr + 1e-15 && zm->z_max > zr - 1e-15);
    CHECK(zm->z_max - zm->z_min < 0.5 * L); /* a zoom, not the fiber */
    CHECK(strncmp(zm->caption, what[q], strlen(what[q])) == 0);
    printf("zoom %d: %s; window %.4g..%.4g mm\n", q, zm->caption, zm->z_min * 1e3,
           zm->z_max * 1e3);
  }
  /* the end zooms start (end) just outside their face: room for the clamp */
  CHECK(sp->zoom[0].z_min < 0.0 && sp->zoom[3].z_max > 1.1 * L);
  hfdea_section_view_release(&v);

  /* features closer than a zoom share one: a 0.4 mm fiber */
  grid small;
  make_grid(&small, dr);
  for (int q = 0; q < NN; q++) {
    small.Z[q] *= 0.1;
    small.uz0[q] *= 0.1;
    small.uz[q] *= 0.1;
  }
  const hfdea_section_nodes ns = nodes_of(&small);
  hfdea_section_setup su_small = su;
  su_small.length = 0.1 * L;
  CHECK(hfdea_section_view_build(&ns, &su_small, &v) == HFDEA_OK);
  CHECK(v.spec.n_zooms < 4);
  CHECK(strstr(v.spec.zoom[0].caption, "bottom end (clamped) and lower electrode edge") != NULL);
  hfdea_section_view_release(&v);

  /* sliding ends, full electrode: all rows covered, one zoom at mid-length */
  const hfdea_section_setup su_full = {.length = L, .wall = H, .coverage = {0.0, 1.0},
                                       .scale = 5.0, .voltage = 2000.0};
  CHECK(hfdea_section_view_build(&n, &su_full, &v) == HFDEA_OK);
  CHECK(v.spec.electrode_j0 == 0 && v.spec.electrode_j1 == NZ - 1);
  CHECK(!v.spec.clamped_bottom && !v.spec.clamped_top);
  CHECK(v.spec.n_zooms == 1 && strstr(v.spec.zoom[0].caption, "mid-length") != NULL);
  CHECK_CLOSE(v.spec.zoom[0].origin, 1.1 * 2e-3, 1e-15);
  hfdea_section_view_release(&v);
}

static void test_limit(void) {
  /* the inner surface moves out by 30 um, the outer stays: the 50 um wall
   * thins by 60 %; 5 x would give -100 um.  The largest scale leaving a
   * quarter of the wall: (1 - 0.25) x 50 / 30 = 1.25 */
  const double dr[NR] = {30e-6, 15e-6, 0.0};
  grid g;
  make_grid(&g, dr);
  for (int q = 0; q < NN; q++) g.uz[q] = g.uz0[q]; /* no axial change */
  const hfdea_section_nodes n = nodes_of(&g);
  const hfdea_section_setup su = {.length = L, .wall = H, .coverage = {0.0, 1.0}, .scale = 5.0,
                                  .voltage = 4000.0};
  hfdea_section_view v;
  CHECK(hfdea_section_view_build(&n, &su, &v) == HFDEA_OK);
  printf("60 %% thinning: drawn at %.6g x; %s\n", v.scale, v.spec.state_text);
  CHECK_CLOSE(v.scale, 1.25, 1e-12);
  CHECK_CLOSE(v.spec.r[0], 99e-6 + 1.25 * 30e-6, 1e-15);
  CHECK_CLOSE(v.spec.r[NR - 1] - v.spec.r[0], 0.25 * H, 1e-15);
  CHECK(strstr(v.spec.state_text, "1.25 ×") != NULL && strstr(v.spec.state_text, "5 ×") != NULL);
  hfdea_section_view_release(&v);
}

/* The command draws it for a clamped fiber with a partial electrode. */
static void test_run(const char *hfdea, const char *scenario) {
  char *av[] = {(char *)hfdea, "run", (char *)scenario, "-o", "clamped", "--quiet",
                "--drop-unused", "--set", "study=static", "--set", "ends.top=clamped", "--set", "ends.bottom=clamped",
                "--set", "electrodes.outer_coverage=[0.1, 0.9]", "--set", "protocol.max=1 kV",
                "--set", "protocol.step=500 V", "--set", "mesh.axial_elements=12", NULL};
  spawn_result r;
  CHECK(spawn_run(av, "spawn-clamped", &r) == 0);
  if (r.exit_code) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  FILE *f = fopen("clamped/plots/section.png", "rb");
  CHECK(f != NULL);
  if (f) fclose(f);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_positions();
  test_features();
  test_limit();
  if (argc >= 3) test_run(argv[1], argv[2]);
  CHECK_DONE();
}
