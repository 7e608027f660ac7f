/* VTK output of the axisymmetric section: fiber I (2 mm, 2 x 4 elements) at
 * 1 kV is written to section.vtu and fields.pvd in the working directory and
 * read back minimally (point and cell counts, a probe node).  The values of
 * the probe nodes go to section_probe.txt for the independent meshio reader
 * (check_vtu.py). */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "output/output.h"
#include "output/vtk.h"
#include "study/study_impl.h"

enum { NR = 2, NZ = 4, N_SNAPSHOTS = 2 };
static const double LENGTH = 2e-3;      /* m */
static const double VOLTAGE = 1000.0;   /* V */
static const double PHI_TOL = 1e-9;     /* V, electrode values are prescribed */
static const char *const VTU = "section.vtu";
static const char *const VTU0 = "section0.vtu";
static const char *const PVD = "fields.pvd";
static const char *const PROBE = "section_probe.txt";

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

int main(void) {
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.geometry.length = LENGTH;
  s.mesh.radial_elements = NR;
  s.mesh.axial_elements = NZ;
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
    CHECK(strstr(vtu, "</VTKFile>") != NULL);
    free(vtu);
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
    CHECK(fclose(f) == 0);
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
