/* The plots of a run, drawn from its own output tables (so they show exactly
 * what the CSV files hold) into <dir>/plots/. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "model/model_impl.h"
#include "output/output.h"
#include "output/plot.h"
#include "study/compare.h"
#include "study/study_impl.h"

/* Exaggeration of the voltage-induced deformation in the section (the paper's Fig. 6). */
#define SECTION_EXAGGERATION 5.0

static int plot_path(char *buf, size_t n, const char *dir, const char *file) {
  char sub[HFDEA_PATH_LEN + 16];
  HFDEA_CALL(hfdea_output_path(sub, sizeof sub, dir, "plots"));
  HFDEA_CALL(hfdea_output_mkdir(sub));
  HFDEA_CALL(hfdea_output_path(buf, n, sub, file));
  return HFDEA_OK;
}

typedef struct strain_columns {
  double *x, *axial, *inner, *outer, *thickness;
} strain_columns;

static void strain_columns_free(strain_columns *c) {
  free(c->x);
  free(c->axial);
  free(c->inner);
  free(c->outer);
  free(c->thickness);
}

static int read_strains(const hfdea_table *t, const char *x_name, strain_columns *c,
                        hfdea_plot_strains *s) {
  *c = (strain_columns){hfdea_table_copy_column(t, x_name, 1.0),
                        hfdea_table_copy_column(t, "axial_strain", 1.0),
                        hfdea_table_copy_column(t, "inner_radial_strain", 1.0),
                        hfdea_table_copy_column(t, "outer_radial_strain", 1.0),
                        hfdea_table_copy_column(t, "thickness_strain", 1.0)};
  if (!c->x || !c->axial || !c->inner || !c->outer || !c->thickness) {
    strain_columns_free(c);
    HFDEA_ERROR(HFDEA_ERR_IO, "the table lacks the strain columns");
  }
  *s = (hfdea_plot_strains){t->n_rows, c->x, c->axial, c->inner, c->outer, c->thickness};
  return HFDEA_OK;
}

/* The scenario's measured points (compare:) when their abscissa is time
 * (`history`) or voltage, as plot overlays; n = 0 otherwise.  The sets point
 * into c (hfdea_compare_release). */
static int measured_sets(const hfdea_scenario *s, int history, hfdea_compare *c,
                         hfdea_plot_measured sets[HFDEA_COMPARE_QUANTITIES], int *n) {
  *n = 0;
  memset(c, 0, sizeof *c);
  if (!s->has_compare) return HFDEA_OK;
  char why[1024];
  if (hfdea_compare_load(s->compare_file, c, why, sizeof why) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s", why);
  if (c->history != history) return HFDEA_OK;
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++)
    if (c->has[q])
      sets[(*n)++] = (hfdea_plot_measured){.n = c->n, .x = c->x, .strain = c->y[q],
                                           .quantity = (hfdea_plot_quantity)q};
  return HFDEA_OK;
}

int hfdea_study_plot_steady(const hfdea_scenario *s, const char *dir) {
  char path[HFDEA_PATH_LEN + 64], title[256];
  hfdea_table t;
  HFDEA_CALL(hfdea_output_path(path, sizeof path, dir, "steady.csv"));
  HFDEA_CALL(hfdea_table_read(path, &t));
  if (t.n_rows == 0) {
    hfdea_table_free(&t);
    return HFDEA_OK;
  }
  strain_columns c;
  hfdea_plot_strains st;
  int rc = read_strains(&t, "voltage_V", &c, &st);
  snprintf(title, sizeof title, "%s: steady strains", s->name);
  if (rc == HFDEA_OK) rc = plot_path(path, sizeof path, dir, "strain_voltage.png");
  hfdea_compare cmp = {0};
  hfdea_plot_measured meas[HFDEA_COMPARE_QUANTITIES];
  int n_meas = 0;
  if (rc == HFDEA_OK) rc = measured_sets(s, 0, &cmp, meas, &n_meas);
  if (rc == HFDEA_OK) rc = hfdea_plot_strain_voltage(title, &st, meas, n_meas, path);
  hfdea_compare_release(&cmp);
  double *qin = hfdea_table_copy_column(&t, "inner_charge_density_C_m2", 1.0);
  double *qout = hfdea_table_copy_column(&t, "outer_charge_density_C_m2", 1.0);
  snprintf(title, sizeof title, "%s: surface charge density", s->name);
  if (rc == HFDEA_OK) rc = plot_path(path, sizeof path, dir, "charge_density.png");
  if (rc == HFDEA_OK) rc = hfdea_plot_charge_density(title, t.n_rows, c.x, qin, qout, path);
  free(qin);
  free(qout);
  strain_columns_free(&c);
  hfdea_table_free(&t);
  return rc;
}

int hfdea_study_plot_history(const hfdea_scenario *s, const char *dir) {
  char path[HFDEA_PATH_LEN + 64], title[256];
  hfdea_table t;
  HFDEA_CALL(hfdea_output_path(path, sizeof path, dir, "history.csv"));
  HFDEA_CALL(hfdea_table_read(path, &t));
  if (t.n_rows < 2) {
    hfdea_table_free(&t);
    return HFDEA_OK;
  }
  strain_columns c;
  hfdea_plot_strains st;
  int rc = read_strains(&t, "time_s", &c, &st);
  double *v = hfdea_table_copy_column(&t, "voltage_source_V", 1.0);
  snprintf(title, sizeof title, "%s: strain history", s->name);
  if (rc == HFDEA_OK) rc = plot_path(path, sizeof path, dir, "strain_history.png");
  hfdea_compare cmp = {0};
  hfdea_plot_measured meas[HFDEA_COMPARE_QUANTITIES];
  int n_meas = 0;
  if (rc == HFDEA_OK) rc = measured_sets(s, 1, &cmp, meas, &n_meas);
  if (rc == HFDEA_OK) rc = hfdea_plot_strain_history(title, &st, v, meas, n_meas, path);
  hfdea_compare_release(&cmp);
  free(v);
  strain_columns_free(&c);
  hfdea_table_free(&t);
  return rc;
}

int hfdea_study_plot_section(const hfdea_scenario *s, const char *dir, hfdea_model *m,
                             const double *x_ref, const double *x, double voltage) {
  if (s->model != HFDEA_MODEL_AXISYMMETRIC) return HFDEA_OK;
  const int n = hfdea_model_axisymmetric_node_count(m);
  const int nodes_r = 2 * s->mesh.radial_elements + 1, nodes_z = 2 * s->mesh.axial_elements + 1;
  if (n != nodes_r * nodes_z) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "node count %d", n);
  double *buf = malloc(sizeof(double) * 5 * (size_t)n);
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section plot");
  double *r = buf, *z = buf + n, *phi = buf + 2 * n, *r0 = buf + 3 * n, *z0 = buf + 4 * n;
  int rc = HFDEA_OK;
  for (int k = 0; k < n && rc == HFDEA_OK; k++) {
    hfdea_nodal_values a, b;
    rc = hfdea_model_axisymmetric_nodal(m, x_ref, k, &a);
    if (rc == HFDEA_OK) rc = hfdea_model_axisymmetric_nodal(m, x, k, &b);
    /* the loaded 0 V state, plus the voltage-induced change exaggerated */
    r0[k] = a.R + a.ur;
    z0[k] = a.Z + a.uz;
    r[k] = r0[k] + SECTION_EXAGGERATION * (b.ur - a.ur);
    z[k] = z0[k] + SECTION_EXAGGERATION * (b.uz - a.uz);
    phi[k] = b.phi;
  }
  char path[HFDEA_PATH_LEN + 64], title[256];
  snprintf(title, sizeof title, "%s: potential over the deformed section at %.4g V", s->name,
           voltage);
  /* a window around mid-length: the wall is thin and long */
  /* a window around mid-length of a few radii, and at least two elements */
  const double zmid = 0.5 * (z0[0] + z0[n - 1]);
  const double element = fabs(z0[2 * nodes_r] - z0[0]);
  const double half = fmax(3.0 * s->geometry.outer_radius, 2.0 * element);
  hfdea_plot_section_spec spec = {.title = title, .nodes_r = nodes_r, .nodes_z = nodes_z,
                                  .r = r, .z = z, .value = phi, .r_ref = r0, .z_ref = z0,
                                  .z_min = zmid - half, .z_max = zmid + half,
                                  .exaggeration = SECTION_EXAGGERATION};
  if (rc == HFDEA_OK) rc = plot_path(path, sizeof path, dir, "section.png");
  if (rc == HFDEA_OK) rc = hfdea_plot_section(&spec, path);
  free(buf);
  return rc;
}

void hfdea_study_plot_warn(int rc) {
  if (rc == HFDEA_OK) return;
  fprintf(stderr, "warning: a plot could not be drawn (the data files are complete):\n");
  hfdea_error_print(stderr);
}
