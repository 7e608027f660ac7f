/* Test fixture: two loaded scenarios are the same scenario when everything
 * but what legitimately differs between loads (the source path, the source
 * locations of the expectations and of the calibrate:/optimize: items, where
 * the expectation list and the sweep's table of points live) is equal byte for
 * byte; the sweep points are compared by value (form, keys, every value bit
 * for bit).  Shared by the loader and capability tests (round trips). */
#ifndef HFDEA_TEST_SCENARIO_SAME_H
#define HFDEA_TEST_SCENARIO_SAME_H

#include <string.h>

#include "hfdea/scenario.h"
#include "scenario/scenario.h"

/* Forget where the items of calibrate: / optimize: were written. */
static inline void scenario_same_strip_inverse(hfdea_inverse *v) {
  for (int i = 0; i < HFDEA_MAX_INVERSE_PARAMETERS; i++)
    memset(&v->parameter[i].loc, 0, sizeof v->parameter[i].loc);
  for (int i = 0; i < HFDEA_MAX_CALIBRATE_DATA; i++) {
    memset(&v->data[i].loc, 0, sizeof v->data[i].loc);
    memset(v->data[i].set_loc, 0, sizeof v->data[i].set_loc);
  }
  for (int i = 0; i < HFDEA_MAX_CONSTRAINTS; i++)
    memset(&v->constraint[i].loc, 0, sizeof v->constraint[i].loc);
  memset(&v->objective.loc, 0, sizeof v->objective.loc);
}

/* 1 if a and b give the same sweep points. */
static inline int scenario_same_points(const hfdea_scenario *a, const hfdea_scenario *b) {
  const int n = hfdea_sweep_point_count(a), nk = hfdea_sweep_key_count(a);
  if (hfdea_sweep_get_form(a) != hfdea_sweep_get_form(b) || n != hfdea_sweep_point_count(b) ||
      nk != hfdea_sweep_key_count(b))
    return 0;
  for (int k = 0; k < nk; k++)
    if (strcmp(hfdea_sweep_key(a, k), hfdea_sweep_key(b, k))) return 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nk; k++) {
      const double u = hfdea_sweep_value(a, i, k), v = hfdea_sweep_value(b, i, k);
      if (memcmp(&u, &v, sizeof u)) return 0;
    }
  return 1;
}

/* 1 if a and b are the same scenario (above), else 0. */
static inline int scenario_same(const hfdea_scenario *a, const hfdea_scenario *b) {
  static hfdea_scenario x, y; /* large: not on the stack */
  x = *a;
  y = *b;
  memset(x.source_path, 0, sizeof x.source_path);
  memset(y.source_path, 0, sizeof y.source_path);
  x.expectations = y.expectations = NULL;
  x.sweep.space = y.sweep.space = NULL;
  scenario_same_strip_inverse(&x.inverse);
  scenario_same_strip_inverse(&y.inverse);
  if (memcmp(&x, &y, sizeof x) != 0 || !scenario_same_points(a, b)) return 0;
  const int n = hfdea_scenario_expect_count(a);
  if (hfdea_scenario_expect_count(b) != n) return 0;
  for (int i = 0; i < n; i++) {
    hfdea_expect e = *hfdea_scenario_expect(a, i), f = *hfdea_scenario_expect(b, i);
    memset(&e.loc, 0, sizeof e.loc);
    memset(&f.loc, 0, sizeof f.loc);
    if (memcmp(&e, &f, sizeof e) != 0) return 0;
  }
  return 1;
}

#endif
