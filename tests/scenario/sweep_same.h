/* Tests of src/scenario: whether two loaded scenarios have the same sweep
 * points.  The points live in an allocated table (hfdea_sweep.space) that
 * each load owns, so a struct comparison (memcmp) compares its address; the
 * tests compare the points through the public accessors instead and then
 * blank the pointer (sweep_same_strip). */
#ifndef TESTS_SCENARIO_SWEEP_SAME_H
#define TESTS_SCENARIO_SWEEP_SAME_H

#include <string.h>

#include "hfdea/scenario.h"

/* 1 if a and b give the same points: form, keys, every value bit for bit. */
static inline int sweep_same_points(const hfdea_scenario *a, const hfdea_scenario *b) {
  const int n = hfdea_sweep_point_count(a), nk = hfdea_sweep_key_count(a);
  if (hfdea_sweep_get_form(a) != hfdea_sweep_get_form(b) || n != hfdea_sweep_point_count(b) ||
      nk != hfdea_sweep_key_count(b))
    return 0;
  for (int k = 0; k < nk; k++)
    if (strcmp(hfdea_sweep_key(a, k), hfdea_sweep_key(b, k))) return 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nk; k++) {
      const double x = hfdea_sweep_value(a, i, k), y = hfdea_sweep_value(b, i, k);
      if (memcmp(&x, &y, sizeof x)) return 0;
    }
  return 1;
}

/* Blank the table's address in a copy about to be compared with memcmp. */
static inline void sweep_same_strip(hfdea_scenario *copy) { copy->sweep.space = NULL; }

#endif
