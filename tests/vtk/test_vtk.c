/* VTK output of the axisymmetric section: fiber I (2 mm, 4 x 4 elements,
 * weightless wall so that the state is the uniform long tube) at 1 kV is
 * written to section.vtu, revolved.vtu (8 segments) and fields.pvd in the
 * working directory and read back minimally (point and cell counts, a probe
 * node).  The gradient quantities at the mid-height surface nodes are
 * recomputed here by averaging the element values around the node and
 * compared with the analytic long tube (field V/(r ln(b/a)), stretches λz and
 * b/B, charge ε E(a)); the values go to section_probe.txt for the
 * independent meshio reader (check_vtu.py). */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analytic/longtube.h"
#include "check.h"
#include "core/constants.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "model/section.h"
#include "output/output.h"
#include "output/vtk.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

enum { NR = 4, NZ = 4, N_SNAPSHOTS = 2 };
/* A partial electrode's middle against the full electrode, on this coarse
 * 4 x 4 mesh of a 20 mm fiber (5 mm elements): measured 12.5, 7.9 and 12.5 %
 * for the three coverages below; read at mid-length instead, [0.6, 1] gives
 * the bare wall's ~0. */
#define MID_ELECTRODE_RTOL 0.2
static const double LENGTH = 2e-3;      /* m */
static const double VOLTAGE = 1000.0;   /* V */
static const double PHI_TOL = 1e-9;     /* V, electrode values are prescribed */
static const char *const VTU = "section.vtu";
static const char *const VTU0 = "section0.vtu";
static const char *const PVD = "fields.pvd";
static const char *const PROBE = "section_probe.txt";
static const char *const REVOLVED = "revolved.vtu";
enum { SEGMENTS = 8 };
/* FEM (4 Q2 elements across the wall, bulk modulus 1000 mu0) against the
 * incompressible long tube: relative agreement of stretches and radii */
static const double STRETCH_REL_TOL = 2e-3;
/* the nodal field is the average of the two elements' Q2 gradients at the node */
static const double FIELD_REL_TOL = 5e-3;

/* Gradient values at `node`: the mean over the elements holding it. */
typedef struct nodal_gradients {
  double e_r, e_z, lam_r, lam_z, lam_t, sigma;
  int electrode, n;
} nodal_gradients;

static void average_at(hfdea_model *m, const double *x, int node, nodal_gradients *g) {
  memset(g, 0, sizeof *g);
  for (int e = 0; e < NR * NZ; e++)
    for (int k = 0; k < 9; k++) {
      hfdea_point_values pv;
      CHECK(hfdea_model_axisymmetric_point(m, x, e, k, &pv) == HFDEA_OK);
      if (pv.node != node) continue;
      g->e_r += pv.e_r;
      g->e_z += pv.e_z;
      g->lam_r += hypot(pv.F_rr, pv.F_zr);
      g->lam_z += hypot(pv.F_rz, pv.F_zz);
      g->lam_t += pv.F_tt;
      g->sigma += pv.charge_density;
      g->electrode = pv.electrode;
      g->n++;
    }
  CHECK(g->n > 0);
  const double n = g->n ? g->n : 1;
  g->e_r /= n;
  g->e_z /= n;
  g->lam_r /= n;
  g->lam_z /= n;
  g->lam_t /= n;
  g->sigma /= n;
}

/* The whole of a small text file (free()), or NULL. */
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

/* Integer value of attribute `name="..."` (first occurrence), or -1. */
static int xml_int_attribute(const char *text, const char *name) {
  char key[64];
  snprintf(key, sizeof key, "%s=\"", name);
  const char *p = strstr(text, key);
  return p ? atoi(p + strlen(key)) : -1;
}

static int count(const char *text, const char *what) {
  int n = 0;
  for (const char *p = text; (p = strstr(p, what)) != NULL; p += strlen(what)) n++;
  return n;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.geometry.length = LENGTH;
  s.mesh.radial_elements = NR;
  s.mesh.axial_elements = NZ;
  s.material.density = 0.0; /* no weight of the wall: the state is uniform along Z */
  const int nodes_r = 2 * NR + 1, nodes_z = 2 * NZ + 1;

  hfdea_equilibrium *e = NULL;
  CHECK(hfdea_equilibrium_create(&s, &e) == HFDEA_OK);
  hfdea_reference ref;
  CHECK(hfdea_loaded_reference(e, &s, &ref) == HFDEA_OK);
  hfdea_model *m = hfdea_equilibrium_model(e);
  CHECK(m != NULL);
  CHECK(hfdea_model_axisymmetric_node_count(m) == nodes_r * nodes_z);

  /* snapshot 0: the loaded reference at 0 V */
  const int j_mid = nodes_z / 2;
  const int inner = 0 + nodes_r * j_mid, outer = nodes_r - 1 + nodes_r * j_mid;
  hfdea_nodal_values vi0, vo0;
  CHECK(hfdea_model_axisymmetric_nodal(m, hfdea_equilibrium_state(e), inner, &vi0) == HFDEA_OK);
  CHECK(hfdea_model_axisymmetric_nodal(m, hfdea_equilibrium_state(e), outer, &vo0) == HFDEA_OK);
  CHECK(hfdea_vtk_write_section(VTU0, &s, m, hfdea_equilibrium_state(e), 0.0) == HFDEA_OK);
  const double times[N_SNAPSHOTS] = {0.0, 1.0};
  const char *const files[N_SNAPSHOTS] = {VTU0, VTU};
  CHECK(hfdea_pvd_write(PVD, times, files, 1) == HFDEA_OK);

  /* snapshot 1: 1 kV */
  hfdea_path p = {.from = ref.control, .to = ref.control};
  p.to.voltage = VOLTAGE;
  hfdea_observables o;
  double s_good = 0.0, s_bad = 0.0;
  CHECK(hfdea_follow(e, &p, &o, &s_good, &s_bad, NULL, 0) == HFDEA_OK);
  const double *x = hfdea_equilibrium_state(e);
  CHECK(hfdea_vtk_write_section(VTU, &s, m, x, times[1]) == HFDEA_OK);
  CHECK(hfdea_pvd_write(PVD, times, files, N_SNAPSHOTS) == HFDEA_OK);
  CHECK(access("section.vtu.tmp", F_OK) != 0 && access("fields.pvd.tmp", F_OK) != 0);
  CHECK(hfdea_vtk_write_revolved(REVOLVED, &s, m, x, times[1], SEGMENTS) == HFDEA_OK);
  CHECK(hfdea_vtk_write_revolved("refused.vtu", &s, m, x, 0.0, 2) == HFDEA_ERR_INPUT);
  hfdea_error_clear();

  /* read back: counts and structure */
  char *vtu = slurp(VTU);
  CHECK(vtu != NULL);
  if (vtu) {
    const int n_points = xml_int_attribute(vtu, "NumberOfPoints");
    const int n_cells = xml_int_attribute(vtu, "NumberOfCells");
    printf("section.vtu: %d points (%d x %d nodes), %d cells (%d x %d)\n", n_points, nodes_r,
           nodes_z, n_cells, NR, NZ);
    CHECK(n_points == nodes_r * nodes_z);
    CHECK(n_cells == NR * NZ);
    CHECK(strstr(vtu, "Name=\"displacement\" NumberOfComponents=\"3\"") != NULL);
    CHECK(strstr(vtu, "Name=\"potential\"") != NULL);
    CHECK(strstr(vtu, "Name=\"pressure\"") != NULL);
    CHECK(strstr(vtu, "Name=\"reference_position\" NumberOfComponents=\"3\"") != NULL);
    CHECK(strstr(vtu, "Name=\"electric_field\" NumberOfComponents=\"3\"") != NULL);
    CHECK(strstr(vtu, "Name=\"hoop_stretch\"") && strstr(vtu, "Name=\"axial_stretch\"") &&
          strstr(vtu, "Name=\"radial_stretch\"") &&
          strstr(vtu, "Name=\"surface_charge_density\""));
    CHECK(strstr(vtu, "</VTKFile>") != NULL);
    free(vtu);
  }
  char *rev = slurp(REVOLVED);
  CHECK(rev != NULL);
  if (rev) {
    CHECK(xml_int_attribute(rev, "NumberOfPoints") == nodes_r * nodes_z * SEGMENTS);
    CHECK(xml_int_attribute(rev, "NumberOfCells") == 4 * NR * NZ * SEGMENTS);
    free(rev);
  }
  char *pvd = slurp(PVD);
  CHECK(pvd != NULL);
  if (pvd) {
    CHECK(count(pvd, "<DataSet ") == N_SNAPSHOTS);
    CHECK(strstr(pvd, "file=\"section.vtu\"") && strstr(pvd, "file=\"section0.vtu\""));
    free(pvd);
  }

  /* probe nodes: inner and outer surface at mid-height, and an element centre */
  const int centre = 1 + nodes_r * 1; /* centre of element (0, 0) */
  hfdea_nodal_values vi, vo, vc, corner[4];
  CHECK(hfdea_model_axisymmetric_nodal(m, x, inner, &vi) == HFDEA_OK);
  CHECK(hfdea_model_axisymmetric_nodal(m, x, outer, &vo) == HFDEA_OK);
  CHECK(hfdea_model_axisymmetric_nodal(m, x, centre, &vc) == HFDEA_OK);
  const int corners[4] = {0, 2, 2 * nodes_r, 2 + 2 * nodes_r};
  double p_centre = 0.0;
  for (int c = 0; c < 4; c++) {
    CHECK(hfdea_model_axisymmetric_nodal(m, x, corners[c], &corner[c]) == HFDEA_OK);
    CHECK(corner[c].has_pressure);
    p_centre += 0.25 * corner[c].p;
  }
  CHECK(!vc.has_pressure);
  CHECK_CLOSE(vi.phi, VOLTAGE, PHI_TOL);
  CHECK_CLOSE(vo.phi, 0.0, PHI_TOL);
  /* the wall thins under voltage */
  const double h0 = vo0.R + vo0.ur - vi0.R - vi0.ur, h1 = vo.R + vo.ur - vi.R - vi.ur;
  printf("wall thickness at mid-height: %.6e m at 0 V, %.6e m at 1 kV\n", h0, h1);
  CHECK(h1 < h0);
  printf("inner node %d: R = %.6e m, Z = %.6e m, ur = %.6e m, uz = %.6e m, phi = %.6f V\n",
         inner, vi.R, vi.Z, vi.ur, vi.uz, vi.phi);
  printf("outer node %d: ur = %.6e m, uz = %.6e m, phi = %.6f V\n", outer, vo.ur, vo.uz, vo.phi);
  printf("element (0,0) centre node %d: interpolated pressure %.6e Pa\n", centre, p_centre);

  /* gradient quantities at the mid-height surface nodes vs the long tube */
  hfdea_longtube_params lt = {.hyper = s.material.hyperelastic,
                              .A = s.geometry.inner_radius, .B = s.geometry.outer_radius,
                              .permittivity = HFDEA_EPSILON0 * s.material.relative_permittivity};
  hfdea_longtube_state an;
  CHECK(hfdea_longtube_solve_force(&lt, VOLTAGE, s.load.hanging_mass * s.load.gravity, NULL,
                                   &an) == HFDEA_OK);
  nodal_gradients gi, go, gc;
  average_at(m, x, inner, &gi);
  average_at(m, x, outer, &go);
  average_at(m, x, centre, &gc);
  const double a = vi.R + vi.ur, b = vo.R + vo.ur;
  const double e_a = VOLTAGE / (a * log(b / a)), e_b = VOLTAGE / (b * log(b / a));
  const double eps = lt.permittivity;
  printf("long tube at 1 kV: lambda_z %.6f, b/B %.6f, a/A %.6f, E(a) %.6e V/m, "
         "sigma(a) %.6e C/m^2, sigma(b) %.6e C/m^2\n", an.lambda_z, an.b / lt.B, an.a / lt.A,
         an.max_field, an.inner_charge_density, an.outer_charge_density);
  printf("FEM inner node (%d elements): lambda_z %.6f, lambda_theta %.6f, lambda_r %.6f, "
         "e = (%.6e, %.3e) V/m, sigma %.6e C/m^2\n", gi.n, gi.lam_z, gi.lam_t, gi.lam_r, gi.e_r,
         gi.e_z, gi.sigma);
  printf("FEM outer node: lambda_theta %.6f, e_r %.6e V/m, sigma %.6e C/m^2; "
         "V/(r ln(b/a)) at the FEM radii: %.6e, %.6e V/m\n", go.lam_t, go.e_r, go.sigma, e_a,
         e_b);
  CHECK(gi.n == 2 && go.n == 2 && gc.n == 1); /* on an element boundary / inside one */
  CHECK_REL(gi.lam_z, an.lambda_z, STRETCH_REL_TOL, 1.0);
  CHECK_REL(go.lam_z, an.lambda_z, STRETCH_REL_TOL, 1.0);
  CHECK_REL(go.lam_t, an.b / lt.B, STRETCH_REL_TOL, 1.0);
  CHECK_REL(gi.lam_t, an.a / lt.A, STRETCH_REL_TOL, 1.0);
  CHECK_REL(gi.lam_t, a / vi.R, 1e-12, 1.0); /* λθ = r/R exactly */
  /* incompressible long tube: λr = 1/(λθ λz) */
  CHECK_REL(gi.lam_r, 1.0 / (an.lambda_z * an.a / lt.A), 5 * STRETCH_REL_TOL, 1.0);
  CHECK_REL(gi.e_r, e_a, FIELD_REL_TOL, 1.0);
  CHECK_REL(go.e_r, e_b, FIELD_REL_TOL, 1.0);
  CHECK(fabs(gi.e_z) <= 1e-6 * e_a && fabs(gc.e_z) <= 1e-6 * e_a); /* radial field */
  CHECK_REL(gi.sigma, eps * e_a, FIELD_REL_TOL, 1.0);
  CHECK_REL(go.sigma, -eps * e_b, FIELD_REL_TOL, 1.0);
  CHECK_REL(gi.sigma, an.inner_charge_density, 2 * FIELD_REL_TOL, 1.0);
  CHECK(gi.electrode == 1 && go.electrode == 2 && gc.electrode == 0 && gc.sigma == 0.0);
  /* the inner electrode carries the larger density, by the radius ratio */
  CHECK_REL(gi.sigma / -go.sigma, b / a, FIELD_REL_TOL, 1.0);

  FILE *f = fopen(PROBE, "w");
  CHECK(f != NULL);
  if (f) {
    fprintf(f, "n_points %d\nn_cells %d\n", nodes_r * nodes_z, NR * NZ);
    fprintf(f, "voltage %.17g\n", VOLTAGE);
    fprintf(f, "inner_node %d\ninner_ur %.17g\ninner_uz %.17g\ninner_phi %.17g\n", inner, vi.ur,
            vi.uz, vi.phi);
    fprintf(f, "inner_R %.17g\ninner_Z %.17g\n", vi.R, vi.Z);
    fprintf(f, "outer_node %d\nouter_ur %.17g\nouter_uz %.17g\nouter_phi %.17g\n", outer, vo.ur,
            vo.uz, vo.phi);
    fprintf(f, "centre_node %d\ncentre_pressure %.17g\n", centre, p_centre);
    fprintf(f, "inner_e_r %.17g\ninner_lam_z %.17g\ninner_lam_t %.17g\ninner_lam_r %.17g\n"
            "inner_sigma %.17g\n", gi.e_r, gi.lam_z, gi.lam_t, gi.lam_r, gi.sigma);
    fprintf(f, "outer_e_r %.17g\nouter_lam_t %.17g\nouter_sigma %.17g\n", go.e_r, go.lam_t,
            go.sigma);
    fprintf(f, "analytic_e_a %.17g\nanalytic_e_b %.17g\nanalytic_lambda_z %.17g\n"
            "analytic_b_over_B %.17g\npermittivity %.17g\n", e_a, e_b, an.lambda_z,
            an.b / lt.B, eps);
    fprintf(f, "segments %d\n", SEGMENTS);
    CHECK(fclose(f) == 0);
  }

  /* a partial outer electrode: charge only on the covered outer nodes; the
   * fractions count from the bottom end Z = 0 (the one-sided [0, 0.5] is
   * charged at the bottom, bare at the clamp) */
  const double coverages[][2] = {{0.25, 0.75}, {0.0, 0.5}, {0.6, 1.0}};
  const int covered_rows[] = {5, 5, 4}; /* outer nodes at Z / L0 = k / 8 inside */
  for (size_t c = 0; c < sizeof coverages / sizeof coverages[0]; c++) {
    hfdea_scenario part = s;
    part.electrodes.outer_coverage[0] = coverages[c][0];
    part.electrodes.outer_coverage[1] = coverages[c][1];
    hfdea_equilibrium *ep = NULL;
    hfdea_reference rp;
    CHECK(hfdea_equilibrium_create(&part, &ep) == HFDEA_OK);
    CHECK(hfdea_loaded_reference(ep, &part, &rp) == HFDEA_OK);
    hfdea_path pp = {.from = rp.control, .to = rp.control};
    pp.to.voltage = VOLTAGE;
    hfdea_observables op;
    CHECK(hfdea_follow(ep, &pp, &op, &s_good, &s_bad, NULL, 0) == HFDEA_OK);
    hfdea_model *mp = hfdea_equilibrium_model(ep);
    int covered = 0, bare = 0;
    for (int j = 0; j < nodes_z; j++) {
      const int node = nodes_r - 1 + nodes_r * j;
      nodal_gradients g;
      average_at(mp, hfdea_equilibrium_state(ep), node, &g);
      const double zf = (double)j / (nodes_z - 1); /* uniform mesh: Z / L0 */
      if (zf >= coverages[c][0] - 1e-9 && zf <= coverages[c][1] + 1e-9) {
        CHECK(g.electrode == 2 && g.sigma < 0.0);
        covered++;
      } else {
        CHECK(g.electrode == 0 && g.sigma == 0.0);
        bare++;
      }
    }
    printf("partial outer electrode [%g, %g] (from Z = 0): %d covered outer nodes charged, "
           "%d bare ones at 0\n", coverages[c][0], coverages[c][1], covered, bare);
    CHECK(covered == covered_rows[c] && bare == nodes_z - covered_rows[c]);
    /* the radial strain is read in the middle of the electrode (not at
     * mid-length: bare wall or the singular edge for a one-sided one), where
     * the wall is the full electrode's under the same force */
    const double e_part = op.inner_radius / rp.obs.inner_radius - 1.0;
    const double e_full = o.inner_radius / ref.obs.inner_radius - 1.0;
    printf("  inner radial strain %.6g (full electrode %.6g)\n", e_part, e_full);
    CHECK(fabs(e_part - e_full) <= MID_ELECTRODE_RTOL * fabs(e_full));
    hfdea_equilibrium_free(&ep);
  }

  /* a model other than axisymmetric is refused */
  hfdea_scenario lf = s;
  lf.model = HFDEA_MODEL_LONG_FIBER;
  CHECK(hfdea_vtk_write_section("refused.vtu", &lf, m, x, 0.0) == HFDEA_ERR_UNSUPPORTED);
  printf("refused: %s\n", hfdea_error_message());
  hfdea_error_clear();
  CHECK(access("refused.vtu", F_OK) != 0);
  /* a mesh that does not match the model is refused */
  hfdea_scenario bad = s;
  bad.mesh.axial_elements = NZ + 1;
  CHECK(hfdea_vtk_write_section("refused.vtu", &bad, m, x, 0.0) == HFDEA_ERR_INPUT);
  hfdea_error_clear();
  CHECK(hfdea_pvd_write(PVD, NULL, NULL, -1) == HFDEA_ERR_INPUT);
  hfdea_error_clear();

  hfdea_equilibrium_free(&e);
  CHECK_DONE();
}
