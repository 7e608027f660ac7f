/* ParaView output: the axisymmetric section (.vtu) and the collection (.pvd).
 * Plain ASCII VTK XML, numbers with %.17g in the C locale, so the values
 * read back are the ones computed. */
#include "output/vtk.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "mesh/mesh.h"
#include "model/section.h"
#include "output/output.h"

enum {
  VTK_COMPONENTS = 3,  /* point coordinates and vectors are 3-D in VTK      */
  Q2_PER_SIDE = 3,     /* nodes along one side of a 9-node element           */
  Q2_CORNERS = 4,
  Q2_MIDS = 4,
  VALUES_PER_LINE = 6, /* ASCII layout only                                  */
  SUB_QUADS = 4,       /* a 9-node element is 2 x 2 bilinear sub-quads      */
  HEX_NODES = 8
};

/* VTK biquadratic-quad node n -> local mesh node k = kr + 3 kz: corners
 * (-,-), (+,-), (+,+), (-,+) (counter-clockwise in the r-z plane), the mid-edge
 * nodes of edges 0-1, 1-2, 2-3, 3-0, then the centre. */
static const int vtk_to_local[HFDEA_Q2_NODES] = {0, 2, 8, 6, 1, 5, 7, 3, 4};

/* The two VTK corners at the ends of VTK mid-edge node 4 + i. */
static const int vtk_mid_edge_corners[Q2_MIDS][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};

typedef struct section {
  int nr, nz, nodes_r, n_nodes;
  int segments;          /* 0: the r-z section; >= 3: revolved in 3-D         */
  int n_points;          /* n_nodes, or n_nodes x segments                     */
  hfdea_nodal_values *v; /* n_nodes                                      */
  double *p;             /* n_nodes: pressure, interpolated off corners  */
  /* gradient quantities, averaged over the elements around each node */
  double *e_r, *e_z;     /* true field, V/m                               */
  double *lam_r, *lam_z, *lam_t; /* stretches of the reference R, Z, θ fibres */
  double *sigma;         /* electrode charge density, C/m^2 (0 off electrodes) */
  double time;
} section;

/* Global node of element (er, ez), VTK node n. */
static int section_node(const section *sec, int er, int ez, int n) {
  const int k = vtk_to_local[n];
  const int i = 2 * er + k % Q2_PER_SIDE, j = 2 * ez + k / Q2_PER_SIDE;
  return i + sec->nodes_r * j;
}

/* Pressure at every node: the corner values, their mean along an edge at
 * the mid-edge nodes and over the element at the centre (the bilinear
 * interpolant at those points).  Shared nodes get the same value from every
 * element, since an edge's value depends only on its two corners. */
static void section_pressure(section *sec) {
  for (int ez = 0; ez < sec->nz; ez++)
    for (int er = 0; er < sec->nr; er++) {
      double pc[Q2_CORNERS], sum = 0.0;
      for (int c = 0; c < Q2_CORNERS; c++) {
        const hfdea_nodal_values *v = &sec->v[section_node(sec, er, ez, c)];
        pc[c] = v->has_pressure ? v->p : 0.0;
        sec->p[section_node(sec, er, ez, c)] = pc[c];
        sum += pc[c];
      }
      for (int i = 0; i < Q2_MIDS; i++)
        sec->p[section_node(sec, er, ez, Q2_CORNERS + i)] =
            0.5 * (pc[vtk_mid_edge_corners[i][0]] + pc[vtk_mid_edge_corners[i][1]]);
      sec->p[section_node(sec, er, ez, Q2_CORNERS + Q2_MIDS)] = sum / Q2_CORNERS;
    }
}

/* Field, stretches and electrode charge at every node: the Q2 gradient is
 * evaluated at the node in each element that holds it, and the element
 * values are averaged (they differ between elements by the discretization
 * error; interior nodes of an element have one value). */
static int section_gradients(section *sec, hfdea_model *m, const double *x) {
  const int n = sec->n_nodes;
  int *count = calloc((size_t)n, sizeof(int));
  if (!count) HFDEA_ERROR(HFDEA_ERR_MEMORY, "vtk gradients");
  double *arrays[] = {sec->e_r, sec->e_z, sec->lam_r, sec->lam_z, sec->lam_t, sec->sigma};
  for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
    for (int k = 0; k < n; k++) arrays[a][k] = 0.0;
  int rc = HFDEA_OK;
  for (int e = 0; e < sec->nr * sec->nz && rc == HFDEA_OK; e++)
    for (int local = 0; local < HFDEA_Q2_NODES && rc == HFDEA_OK; local++) {
      hfdea_point_values pv;
      rc = hfdea_model_axisymmetric_point(m, x, e, local, &pv);
      if (rc != HFDEA_OK) break;
      const int k = pv.node;
      sec->e_r[k] += pv.e_r;
      sec->e_z[k] += pv.e_z;
      sec->lam_r[k] += sqrt(pv.F_rr * pv.F_rr + pv.F_zr * pv.F_zr);
      sec->lam_z[k] += sqrt(pv.F_rz * pv.F_rz + pv.F_zz * pv.F_zz);
      sec->lam_t[k] += pv.F_tt;
      sec->sigma[k] += pv.charge_density;
      count[k]++;
    }
  for (int k = 0; k < n && rc == HFDEA_OK; k++)
    for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
      arrays[a][k] /= count[k] ? count[k] : 1;
  free(count);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "vtk gradients");
  return HFDEA_OK;
}

/* One point-data array: `n_comp` values per point from `get`.  Point P is
 * node P mod n_nodes at angle 2π (P div n_nodes) / segments. */
typedef double (*node_value)(const section *sec, int point, int comp);

/* Component c of the r-z vector (vr, vz) at point P: (vr, vz, 0) in the
 * section, (vr cos θ, vr sin θ, vz) when revolved. */
static double vector_component(const section *sec, int point, int c, double vr, double vz) {
  if (sec->segments == 0) return c == 0 ? vr : c == 1 ? vz : 0.0;
  if (c == 2) return vz;
  const double theta = HFDEA_TWO_PI * (double)(point / sec->n_nodes) / sec->segments;
  return vr * (c == 0 ? cos(theta) : sin(theta));
}

static const hfdea_nodal_values *value_at(const section *sec, int point) {
  return &sec->v[point % sec->n_nodes];
}
static double get_displacement(const section *sec, int point, int c) {
  const hfdea_nodal_values *v = value_at(sec, point);
  return vector_component(sec, point, c, v->ur, v->uz);
}
static double get_reference(const section *sec, int point, int c) {
  const hfdea_nodal_values *v = value_at(sec, point);
  return vector_component(sec, point, c, v->R, v->Z);
}
static double get_current(const section *sec, int point, int c) {
  const hfdea_nodal_values *v = value_at(sec, point);
  return vector_component(sec, point, c, v->R + v->ur, v->Z + v->uz);
}
static double get_field(const section *sec, int point, int c) {
  const int k = point % sec->n_nodes;
  return vector_component(sec, point, c, sec->e_r[k], sec->e_z[k]);
}
static double get_field_magnitude(const section *sec, int point, int c) {
  (void)c;
  const int k = point % sec->n_nodes;
  return hypot(sec->e_r[k], sec->e_z[k]);
}
static double get_potential(const section *sec, int point, int c) {
  (void)c;
  return value_at(sec, point)->phi;
}
static double get_pressure(const section *sec, int point, int c) {
  (void)c;
  return sec->p[point % sec->n_nodes];
}
static double get_hoop(const section *sec, int point, int c) {
  (void)c;
  return sec->lam_t[point % sec->n_nodes];
}
static double get_axial(const section *sec, int point, int c) {
  (void)c;
  return sec->lam_z[point % sec->n_nodes];
}
static double get_radial(const section *sec, int point, int c) {
  (void)c;
  return sec->lam_r[point % sec->n_nodes];
}
static double get_charge(const section *sec, int point, int c) {
  (void)c;
  return sec->sigma[point % sec->n_nodes];
}

static void write_array(FILE *f, const section *sec, const char *name, int n_comp,
                        node_value get) {
  fprintf(f, "        <DataArray type=\"Float64\"");
  if (name) fprintf(f, " Name=\"%s\"", name);
  fprintf(f, " NumberOfComponents=\"%d\" format=\"ascii\">\n", n_comp);
  int on_line = 0;
  for (int point = 0; point < sec->n_points; point++)
    for (int c = 0; c < n_comp; c++) {
      fprintf(f, "%s%.17g", on_line ? " " : "          ", get(sec, point, c));
      if (++on_line == VALUES_PER_LINE) {
        fputc('\n', f);
        on_line = 0;
      }
    }
  if (on_line) fputc('\n', f);
  fprintf(f, "        </DataArray>\n");
}

/* Revolved cells: each 9-node element is split into its 2 x 2 sub-quads,
 * and each sub-quad swept over one angular segment is an 8-node hexahedron.
 * Sub-quad (a, b) of the element has the local corners below (k = kr + 3 kz),
 * counter-clockwise in (r, z). */
static void sub_quad_corners(int a, int b, int corner[Q2_CORNERS]) {
  const int k0 = a + Q2_PER_SIDE * b;
  corner[0] = k0;
  corner[1] = k0 + 1;
  corner[2] = k0 + 1 + Q2_PER_SIDE;
  corner[3] = k0 + Q2_PER_SIDE;
}

static int n_cells_of(const section *sec) {
  return sec->segments ? sec->nr * sec->nz * SUB_QUADS * sec->segments : sec->nr * sec->nz;
}

static void write_cells(FILE *f, const section *sec) {
  const int n_cells = n_cells_of(sec);
  const int per_cell = sec->segments ? HEX_NODES : HFDEA_Q2_NODES;
  fprintf(f, "      <Cells>\n"
             "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (int ez = 0; ez < sec->nz; ez++)
    for (int er = 0; er < sec->nr; er++) {
      if (!sec->segments) {
        fprintf(f, "         ");
        for (int n = 0; n < HFDEA_Q2_NODES; n++)
          fprintf(f, " %d", section_node(sec, er, ez, n));
        fputc('\n', f);
        continue;
      }
      for (int seg = 0; seg < sec->segments; seg++)
        for (int b = 0; b < 2; b++)
          for (int a = 0; a < 2; a++) {
            int corner[Q2_CORNERS];
            sub_quad_corners(a, b, corner);
            const int s0 = seg * sec->n_nodes, s1 = ((seg + 1) % sec->segments) * sec->n_nodes;
            /* the (r, z) quad is counter-clockwise, so its normal is -e_θ: the
             * face at the later angle comes first, then the earlier one, so
             * the hexahedron has positive volume */
            fprintf(f, "         ");
            for (int side = 0; side < 2; side++)
              for (int c = 0; c < Q2_CORNERS; c++) {
                const int k = corner[c];
                const int node =
                    2 * er + k % Q2_PER_SIDE + sec->nodes_r * (2 * ez + k / Q2_PER_SIDE);
                fprintf(f, " %d", node + (side == 0 ? s1 : s0));
              }
            fputc('\n', f);
          }
    }
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (int e = 0; e < n_cells; e++) fprintf(f, "          %d\n", (e + 1) * per_cell);
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (int e = 0; e < n_cells; e++)
    fprintf(f, "          %d\n", sec->segments ? HFDEA_VTK_HEXAHEDRON : HFDEA_VTK_BIQUADRATIC_QUAD);
  fprintf(f, "        </DataArray>\n      </Cells>\n");
}

static int write_section(FILE *f, void *ctx) {
  const section *sec = ctx;
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "  <UnstructuredGrid>\n"
             "    <FieldData>\n"
             "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
             "format=\"ascii\">%.17g</DataArray>\n"
             "    </FieldData>\n"
             "    <Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n"
             "      <PointData Scalars=\"potential\" Vectors=\"displacement\">\n",
          sec->time, sec->n_points, n_cells_of(sec));
  write_array(f, sec, "displacement", VTK_COMPONENTS, get_displacement);
  write_array(f, sec, "potential", 1, get_potential);
  write_array(f, sec, "pressure", 1, get_pressure);
  write_array(f, sec, "electric_field", VTK_COMPONENTS, get_field);
  write_array(f, sec, "electric_field_magnitude", 1, get_field_magnitude);
  write_array(f, sec, "hoop_stretch", 1, get_hoop);
  write_array(f, sec, "axial_stretch", 1, get_axial);
  write_array(f, sec, "radial_stretch", 1, get_radial);
  write_array(f, sec, "surface_charge_density", 1, get_charge);
  write_array(f, sec, "reference_position", VTK_COMPONENTS, get_reference);
  fprintf(f, "      </PointData>\n      <Points>\n");
  write_array(f, sec, NULL, VTK_COMPONENTS, get_current);
  fprintf(f, "      </Points>\n");
  write_cells(f, sec);
  fprintf(f, "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

static int write_vtu(const char *path, const hfdea_scenario *s, hfdea_model *m,
                     const double *x, double time, int segments) {
  if (!path || !s || !m || !x) HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk section: NULL argument");
  if (s->model != HFDEA_MODEL_AXISYMMETRIC)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "VTK section output needs model axisymmetric (the scenario's model is %s)",
                hfdea_model_name(s->model));
  if (segments != 0 && (segments < HFDEA_VTK_MIN_SEGMENTS || segments > HFDEA_VTK_MAX_SEGMENTS))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk: %d segments is outside %d..%d", segments,
                HFDEA_VTK_MIN_SEGMENTS, HFDEA_VTK_MAX_SEGMENTS);
  section sec = {.nr = s->mesh.radial_elements, .nz = s->mesh.axial_elements, .time = time,
                 .segments = segments};
  if (sec.nr < 1 || sec.nz < 1)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk section: mesh of %d x %d elements", sec.nr, sec.nz);
  sec.nodes_r = 2 * sec.nr + 1;
  sec.n_nodes = sec.nodes_r * (2 * sec.nz + 1);
  sec.n_points = sec.n_nodes * (segments ? segments : 1);
  const int model_nodes = hfdea_model_axisymmetric_node_count(m);
  if (model_nodes != sec.n_nodes)
    HFDEA_ERROR(HFDEA_ERR_INPUT,
                "vtk section: the model has %d nodes, the scenario's %d x %d mesh %d",
                model_nodes, sec.nr, sec.nz, sec.n_nodes);
  enum { N_SCALARS = 7 }; /* p, e_r, e_z, λr, λz, λθ, σ */
  const size_t nn = (size_t)sec.n_nodes;
  sec.v = malloc(nn * sizeof *sec.v);
  double *buf = malloc(nn * N_SCALARS * sizeof(double));
  int rc = (sec.v && buf) ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    double **dst[N_SCALARS] = {&sec.p, &sec.e_r, &sec.e_z, &sec.lam_r, &sec.lam_z, &sec.lam_t,
                               &sec.sigma};
    for (int a = 0; a < N_SCALARS; a++) *dst[a] = buf + (size_t)a * nn;
  }
  for (int node = 0; node < sec.n_nodes && rc == HFDEA_OK; node++)
    rc = hfdea_model_axisymmetric_nodal(m, x, node, &sec.v[node]);
  if (rc == HFDEA_OK) {
    section_pressure(&sec);
    rc = section_gradients(&sec, m, x);
  }
  if (rc == HFDEA_OK) rc = hfdea_output_write_atomic(path, write_section, &sec);
  free(sec.v);
  free(buf);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "cannot write the VTK %s %s",
                                  segments ? "revolved body" : "section", path);
  return HFDEA_OK;
}

int hfdea_vtk_write_section(const char *path, const hfdea_scenario *s, hfdea_model *m,
                            const double *x, double time) {
  HFDEA_CALL(write_vtu(path, s, m, x, time, 0));
  return HFDEA_OK;
}

int hfdea_vtk_write_revolved(const char *path, const hfdea_scenario *s, hfdea_model *m,
                             const double *x, double time, int segments) {
  if (segments == 0) HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk revolved body: 0 segments");
  HFDEA_CALL(write_vtu(path, s, m, x, time, segments));
  return HFDEA_OK;
}

/* ---- collection ---------------------------------------------------------- */

typedef struct collection {
  const double *times;
  const char *const *files;
  int n;
} collection;

/* `s` as an XML attribute value. */
static void xml_attribute(FILE *f, const char *s) {
  for (; *s; s++) switch (*s) {
      case '&': fputs("&amp;", f); break;
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '"': fputs("&quot;", f); break;
      case '\'': fputs("&apos;", f); break;
      default: fputc(*s, f);
    }
}

static int write_collection(FILE *f, void *ctx) {
  const collection *c = ctx;
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "  <Collection>\n");
  for (int i = 0; i < c->n; i++) {
    fprintf(f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"", c->times[i]);
    xml_attribute(f, c->files[i]);
    fprintf(f, "\"/>\n");
  }
  fprintf(f, "  </Collection>\n</VTKFile>\n");
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

int hfdea_pvd_write(const char *path, const double *times, const char *const *files, int n) {
  if (!path || n < 0 || (n > 0 && (!times || !files)))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "pvd collection: bad arguments (n = %d)", n);
  for (int i = 0; i < n; i++) {
    if (!files[i]) HFDEA_ERROR(HFDEA_ERR_INPUT, "pvd collection: dataset %d has no file", i);
    if (!isfinite(times[i]))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "pvd collection: dataset %d (%s) has time %g", i, files[i],
                  times[i]);
  }
  collection c = {times, files, n};
  HFDEA_CALL(hfdea_output_write_atomic(path, write_collection, &c));
  return HFDEA_OK;
}
