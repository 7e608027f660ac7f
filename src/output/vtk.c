/* ParaView output: the axisymmetric section (.vtu) and the collection (.pvd).
 * Plain ASCII VTK XML, numbers with %.17g in the C locale, so the values
 * read back are the ones computed. */
#include "output/vtk.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hfdea/status.h"
#include "mesh/mesh.h"
#include "model/model_impl.h"
#include "output/output.h"

enum {
  VTK_COMPONENTS = 3,  /* point coordinates and vectors are 3-D in VTK      */
  Q2_PER_SIDE = 3,     /* nodes along one side of a 9-node element           */
  Q2_CORNERS = 4,
  Q2_MIDS = 4,
  VALUES_PER_LINE = 6  /* ASCII layout only                                  */
};

/* VTK biquadratic-quad node n -> local mesh node k = kr + 3 kz: corners
 * (-,-), (+,-), (+,+), (-,+) (counter-clockwise in the r-z plane), the mid-edge
 * nodes of edges 0-1, 1-2, 2-3, 3-0, then the centre. */
static const int vtk_to_local[HFDEA_Q2_NODES] = {0, 2, 8, 6, 1, 5, 7, 3, 4};

/* The two VTK corners at the ends of VTK mid-edge node 4 + i. */
static const int vtk_mid_edge_corners[Q2_MIDS][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};

typedef struct section {
  int nr, nz, nodes_r, n_nodes;
  hfdea_nodal_values *v; /* n_nodes                                      */
  double *p;             /* n_nodes: pressure, interpolated off corners  */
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

/* One point-data array: `n_comp` values per node from `get`. */
typedef double (*node_value)(const section *sec, int node, int comp);

static double get_displacement(const section *sec, int node, int c) {
  const hfdea_nodal_values *v = &sec->v[node];
  return c == 0 ? v->ur : c == 1 ? v->uz : 0.0;
}
static double get_reference(const section *sec, int node, int c) {
  const hfdea_nodal_values *v = &sec->v[node];
  return c == 0 ? v->R : c == 1 ? v->Z : 0.0;
}
static double get_current(const section *sec, int node, int c) {
  const hfdea_nodal_values *v = &sec->v[node];
  return c == 0 ? v->R + v->ur : c == 1 ? v->Z + v->uz : 0.0;
}
static double get_potential(const section *sec, int node, int c) {
  (void)c;
  return sec->v[node].phi;
}
static double get_pressure(const section *sec, int node, int c) {
  (void)c;
  return sec->p[node];
}

static void write_array(FILE *f, const section *sec, const char *name, int n_comp,
                        node_value get) {
  fprintf(f, "        <DataArray type=\"Float64\"");
  if (name) fprintf(f, " Name=\"%s\"", name);
  fprintf(f, " NumberOfComponents=\"%d\" format=\"ascii\">\n", n_comp);
  int on_line = 0;
  for (int node = 0; node < sec->n_nodes; node++)
    for (int c = 0; c < n_comp; c++) {
      fprintf(f, "%s%.17g", on_line ? " " : "          ", get(sec, node, c));
      if (++on_line == VALUES_PER_LINE) {
        fputc('\n', f);
        on_line = 0;
      }
    }
  if (on_line) fputc('\n', f);
  fprintf(f, "        </DataArray>\n");
}

static int write_section(FILE *f, void *ctx) {
  const section *sec = ctx;
  const int n_cells = sec->nr * sec->nz;
  fprintf(f, "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "  <UnstructuredGrid>\n"
             "    <FieldData>\n"
             "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
             "format=\"ascii\">%.17g</DataArray>\n"
             "    </FieldData>\n"
             "    <Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n"
             "      <PointData Scalars=\"potential\" Vectors=\"displacement\">\n",
          sec->time, sec->n_nodes, n_cells);
  write_array(f, sec, "displacement", VTK_COMPONENTS, get_displacement);
  write_array(f, sec, "potential", 1, get_potential);
  write_array(f, sec, "pressure", 1, get_pressure);
  write_array(f, sec, "reference_position", VTK_COMPONENTS, get_reference);
  fprintf(f, "      </PointData>\n      <Points>\n");
  write_array(f, sec, NULL, VTK_COMPONENTS, get_current);
  fprintf(f, "      </Points>\n      <Cells>\n"
             "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (int ez = 0; ez < sec->nz; ez++)
    for (int er = 0; er < sec->nr; er++) {
      fprintf(f, "         ");
      for (int n = 0; n < HFDEA_Q2_NODES; n++) fprintf(f, " %d", section_node(sec, er, ez, n));
      fputc('\n', f);
    }
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (int e = 0; e < n_cells; e++) fprintf(f, "          %d\n", (e + 1) * HFDEA_Q2_NODES);
  fprintf(f, "        </DataArray>\n"
             "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (int e = 0; e < n_cells; e++) fprintf(f, "          %d\n", HFDEA_VTK_BIQUADRATIC_QUAD);
  fprintf(f, "        </DataArray>\n      </Cells>\n    </Piece>\n"
             "  </UnstructuredGrid>\n</VTKFile>\n");
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

int hfdea_vtk_write_section(const char *path, const hfdea_scenario *s, hfdea_model *m,
                            const double *x, double time) {
  if (!path || !s || !m || !x) HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk section: NULL argument");
  if (s->model != HFDEA_MODEL_AXISYMMETRIC)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "VTK section output needs model axisymmetric (the scenario's model is %s)",
                hfdea_model_name(s->model));
  section sec = {.nr = s->mesh.radial_elements, .nz = s->mesh.axial_elements, .time = time};
  if (sec.nr < 1 || sec.nz < 1)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "vtk section: mesh of %d x %d elements", sec.nr, sec.nz);
  sec.nodes_r = 2 * sec.nr + 1;
  sec.n_nodes = sec.nodes_r * (2 * sec.nz + 1);
  const int model_nodes = hfdea_model_axisymmetric_node_count(m);
  if (model_nodes != sec.n_nodes)
    HFDEA_ERROR(HFDEA_ERR_INPUT,
                "vtk section: the model has %d nodes, the scenario's %d x %d mesh %d",
                model_nodes, sec.nr, sec.nz, sec.n_nodes);
  sec.v = malloc((size_t)sec.n_nodes * sizeof *sec.v);
  sec.p = malloc((size_t)sec.n_nodes * sizeof *sec.p);
  int rc = (sec.v && sec.p) ? HFDEA_OK : HFDEA_ERR_MEMORY;
  for (int node = 0; node < sec.n_nodes && rc == HFDEA_OK; node++)
    rc = hfdea_model_axisymmetric_nodal(m, x, node, &sec.v[node]);
  if (rc == HFDEA_OK) {
    section_pressure(&sec);
    rc = hfdea_output_write_atomic(path, write_section, &sec);
  }
  free(sec.v);
  free(sec.p);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "cannot write the VTK section %s", path);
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
