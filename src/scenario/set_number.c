/* Sweeps change numeric keys of a resolved scenario: hfdea_scenario_set_numbers
 * sets several keys in SI at once (keeping a held radius), then re-runs every
 * rule the struct alone decides, so a sweep point is exactly as valid as a
 * file that gave its values.  A key the model and study do not use is
 * refused, as it would be in a file.
 *
 * The radii are the one coupled set: of inner_radius, outer_radius and
 * wall_thickness, two fix the third.  The keys a point sets come first; a
 * radius it does not set stays as the scenario had it, except the held one
 * (`hold`) which keeps its value while the others move -- so sweeping the
 * inner radius with the wall held moves the outer radius with it.  Setting
 * all the radii at once is resolved in the same way, whatever the keys'
 * order. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "scenario/loader.h"
#include "scenario/sweep_space.h"

enum { RADIUS_INNER, RADIUS_OUTER, RADIUS_WALL, N_RADII };
static const char *const radius_keys[N_RADII] = {"geometry.inner_radius",
                                                 "geometry.outer_radius",
                                                 "geometry.wall_thickness"};

static int radius_of(const char *key) {
  for (int r = 0; r < N_RADII; r++)
    if (key && !strcmp(key, radius_keys[r])) return r;
  return -1;
}

/* The two radii that fix the geometry, from those set (given[r]) and held. */
static void resolve_radii(hfdea_geometry *g, const int given[N_RADII], const double set[N_RADII],
                          int held) {
  const double start[N_RADII] = {g->inner_radius, g->outer_radius, g->wall_thickness};
  double v[N_RADII];
  int fixed[N_RADII];
  for (int r = 0; r < N_RADII; r++) {
    v[r] = given[r] ? set[r] : start[r];
    fixed[r] = given[r];
  }
  /* a set radius is joined by the held one, else by the one that stays by
   * default: the outer radius for the inner one, else the inner radius */
  int n_fixed = fixed[0] + fixed[1] + fixed[2];
  if (n_fixed == 1 && held >= 0 && !fixed[held]) fixed[held] = 1, n_fixed++;
  if (n_fixed == 1) fixed[given[RADIUS_INNER] ? RADIUS_OUTER : RADIUS_INNER] = 1;
  if (!fixed[RADIUS_OUTER]) v[RADIUS_OUTER] = v[RADIUS_INNER] + v[RADIUS_WALL];
  else if (!fixed[RADIUS_INNER]) v[RADIUS_INNER] = v[RADIUS_OUTER] - v[RADIUS_WALL];
  g->inner_radius = v[RADIUS_INNER];
  g->outer_radius = v[RADIUS_OUTER];
  g->wall_thickness = g->outer_radius - g->inner_radius; /* the invariant, exactly */
}

/* Set one key that is not a radius in t.  Returns HFDEA_OK or
 * HFDEA_ERR_INPUT with the reason in diag. */
static int set_one(hfdea_scenario *t, const char *key, double value, hfdea_diagnostics *diag) {
  if (!strcmp(key, "load.hanging_mass")) {
    t->load.prestretch_given = 0;
    t->load.prestretch = 0;
    t->load.hanging_mass = value;
    return HFDEA_OK;
  }
  if (!strcmp(key, "load.prestretch")) {
    t->load.prestretch_given = 1;
    t->load.hanging_mass = 0;
    t->load.prestretch = value;
    return HFDEA_OK;
  }
  sweep_key_ref ref;
  char why[LIST_LEN];
  hfdea_sweep_key_parse(key, &ref);
  if (!hfdea_sweep_key_settable(t, key, &ref, why, sizeof why)) {
    hfdea_diag_addf(diag, "%s: %s", key, why);
    return HFDEA_ERR_INPUT;
  }
  if (ref.integer) {
    if (value != floor(value) || fabs(value) > (double)WIDE_INT) {
      hfdea_diag_addf(diag, "%s: not an integer (found %.17g; expected a whole number)", key,
                      value);
      return HFDEA_ERR_INPUT;
    }
    *hfdea_key_int(t, ref.k) = (int)value;
    return HFDEA_OK;
  }
  *hfdea_sweep_key_slot(t, &ref) = value;
  return HFDEA_OK;
}

int hfdea_scenario_set_numbers(hfdea_scenario *s, int n, const char *const *keys,
                               const double *values, const char *hold,
                               hfdea_diagnostics *diag) {
  if (!hold) hold = "";
  if (hold[0] && !hfdea_scenario_key_is_numeric(hold)) {
    hfdea_diag_addf(diag, "%s: cannot hold '%s' (not a numeric scenario key)",
                    n > 0 && keys[0] ? keys[0] : "sweep", hold);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "not a numeric key: %s", hold);
  }
  if (n < 0 || n > HFDEA_MAX_SWEEP_KEYS) {
    hfdea_diag_addf(diag, "sweep: %d keys at once (expected 0 to %d)", n, HFDEA_MAX_SWEEP_KEYS);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%d keys at once", n);
  }
  for (int i = 0; i < n; i++) {
    if (!keys[i] || !hfdea_scenario_key_is_numeric(keys[i])) {
      hfdea_diag_addf(diag, "%s: not a numeric scenario key (expected e.g. "
                      "geometry.inner_radius)", keys[i] ? keys[i] : "(null)");
      HFDEA_ERROR(HFDEA_ERR_INPUT, "not a numeric key: %s", keys[i] ? keys[i] : "(null)");
    }
    if (!isfinite(values[i])) {
      hfdea_diag_addf(diag, "%s: not a finite number (found %g)", keys[i], values[i]);
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: not finite", keys[i]);
    }
  }
  hfdea_scenario *t = malloc(sizeof *t);
  if (!t) HFDEA_ERROR(HFDEA_ERR_MEMORY, "out of memory");
  memcpy(t, s, sizeof *t);
  int rc = HFDEA_OK, given[N_RADII] = {0};
  double radius[N_RADII] = {0};
  for (int i = 0; i < n && rc == HFDEA_OK; i++) {
    const int r = radius_of(keys[i]);
    if (r >= 0) {
      given[r] = 1;
      radius[r] = values[i];
    } else {
      rc = set_one(t, keys[i], values[i], diag);
    }
  }
  if (rc == HFDEA_OK && (given[0] || given[1] || given[2]))
    resolve_radii(&t->geometry, given, radius, radius_of(hold));
  if (rc == HFDEA_OK) {
    check_ctx c;
    memset(&c, 0, sizeof c);
    c.diag = diag;
    if (hfdea_check_scenario(t, &c) > 0) rc = HFDEA_ERR_INPUT;
  }
  if (rc == HFDEA_OK) memcpy(s, t, sizeof *s);
  free(t);
  if (rc) HFDEA_ERROR(rc, "%s = %g makes the scenario invalid", n > 0 ? keys[0] : "(none)",
                      n > 0 ? values[0] : 0.0);
  return HFDEA_OK;
}

int hfdea_scenario_set_number(hfdea_scenario *s, const char *key, double value,
                              const char *hold, hfdea_diagnostics *diag) {
  const char *keys[1] = {key};
  return hfdea_scenario_set_numbers(s, 1, keys, &value, hold, diag);
}

const char *hfdea_key_unit(const hfdea_scenario *s, const char *key) {
  const hfdea_dimension d = hfdea_sweep_key_dimension(s, key);
  return d == HFDEA_DIM_NONE || d == HFDEA_DIM_FRACTION ? "1" : hfdea_dimension_si_unit(d);
}

void hfdea_key_column(const hfdea_scenario *s, const char *key, char *buf, size_t size) {
  const char *u = hfdea_key_unit(s, key);
  if (!strcmp(u, "1")) {
    snprintf(buf, size, "%s", key);
    return;
  }
  size_t n = (size_t)snprintf(buf, size, "%s_", key);
  if (n >= size) return; /* truncated: as much of the name as fits */
  for (const char *p = u; *p && n + 1 < size; p++)
    if (*p != '^') buf[n++] = *p == '/' || *p == ' ' ? '_' : *p;
  if (n < size) buf[n] = '\0';
}
