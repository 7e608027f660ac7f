/* hfdea -- private to src/scenario/: a sweep's points (hfdea_sweep_space) and
 * the sweepable keys.
 *
 * Why a table of its own: a design study varies several keys at once (a grid,
 * an explicit list, a Latin hypercube) over up to HFDEA_MAX_SWEEP_POINTS
 * points, which as fixed arrays would make the public scenario struct
 * megabytes large; the struct holds one pointer to this allocated table
 * instead.  The table keeps what the file wrote (the grid's lists, the
 * sample's ranges and seed) so the resolved scenario is written back in the
 * same form, the points expanded from it (n_points x n_keys SI values, in
 * point order), where each point was written (file:line:col of messages) and
 * the unit each key's values were written in (the console shows them so).
 *
 * A sweepable key is a numeric key of the key table or one number of a list
 * key: electrodes.outer_coverage[i], material.viscoelastic[i].shear_modulus
 * or .relaxation_time, material.hyperelastic.mu[i] and .alpha[i] (Ogden).
 * sweep_key_ref is such a path resolved against the key table. */
#ifndef HFDEA_SCENARIO_SWEEP_SPACE_H
#define HFDEA_SCENARIO_SWEEP_SPACE_H

#include <stdint.h>
#include <stdio.h>

#include "scenario/scenario_impl.h"

enum { SWEEP_UNIT_LEN = 16 };

struct hfdea_sweep_space {
  hfdea_sweep_form form;
  int n_keys;
  char key[HFDEA_MAX_SWEEP_KEYS][HFDEA_KEY_LEN]; /* full paths, in the file's order   */
  hfdea_source_loc key_loc[HFDEA_MAX_SWEEP_KEYS];/* where each key was written        */
  char unit[HFDEA_MAX_SWEEP_KEYS][SWEEP_UNIT_LEN]; /* unit of its first value ("" SI) */
  double unit_si[HFDEA_MAX_SWEEP_KEYS];         /* SI value of one such unit         */
  /* grid: each key's list, in the file's order (the first key varies slowest) */
  int n_axis[HFDEA_MAX_SWEEP_KEYS];
  double *axis[HFDEA_MAX_SWEEP_KEYS];
  /* sample: n points of a Latin hypercube over [lo, hi] per key */
  int sample_n;
  long sample_seed;
  double lo[HFDEA_MAX_SWEEP_KEYS], hi[HFDEA_MAX_SWEEP_KEYS];
  int log_scale[HFDEA_MAX_SWEEP_KEYS];
  /* the points */
  int n_points;
  double *values;            /* n_points x n_keys, row-major, SI            */
  hfdea_source_loc *loc;     /* n_points: where each point was written      */
};

/* A new, empty table (form VALUES).  NULL when out of memory. */
hfdea_sweep_space *hfdea_sweep_space_create(void);
/* Free *sp (may be NULL) and set it to NULL. */
void hfdea_sweep_space_free(hfdea_sweep_space **sp);

/* Append a key (path copied; it must fit HFDEA_KEY_LEN).  Returns its index,
 * or -1 when HFDEA_MAX_SWEEP_KEYS are there already. */
int hfdea_sweep_space_add_key(hfdea_sweep_space *sp, const char *path, hfdea_source_loc at);
/* Remember the unit written in `text` ("100 um" -> "um") as key k's display
 * unit, unless one is known already. */
void hfdea_sweep_space_note_unit(hfdea_sweep_space *sp, int k, const char *text);
/* Room for n points (values and locations, uninitialised).  HFDEA_ERR_MEMORY. */
int hfdea_sweep_space_alloc_points(hfdea_sweep_space *sp, int n);
/* Expand the grid's lists into their cartesian product (the first key varies
 * slowest, the last fastest); every point is located `at` (sweep.grid) for
 * messages.  HFDEA_ERR_MEMORY, or HFDEA_ERR_INPUT when the product has more
 * than HFDEA_MAX_SWEEP_POINTS points. */
int hfdea_sweep_space_expand_grid(hfdea_sweep_space *sp, hfdea_source_loc at);
/* Draw the sample's points: a Latin hypercube (each key's range cut into n
 * equal strata in the key's own scale, linear or logarithmic, one point per
 * stratum, strata paired by independent permutations) from a fixed generator
 * (splitmix64) seeded by sample_seed, so a seed always gives the same points. */
int hfdea_sweep_space_draw_sample(hfdea_sweep_space *sp, hfdea_source_loc at);

/* The resolved form as YAML flow text (the value of sweep.grid, .points or
 * .sample; SI numbers in the shortest exact form), and as JSON. */
void hfdea_sweep_space_write_yaml(const hfdea_sweep_space *sp, FILE *out);
struct hfdea_json;
void hfdea_sweep_space_write_json(const hfdea_sweep_space *sp, struct hfdea_json *j);

/* ---- sweepable keys ------------------------------------------------------- */

typedef enum { SWEEP_ELEMENT_NONE, SWEEP_ELEMENT_COVERAGE, SWEEP_ELEMENT_BRANCH,
               SWEEP_ELEMENT_TERM } sweep_element;

typedef struct sweep_key_ref {
  int k;                 /* key-table index (of the list key for an element) */
  sweep_element element; /* what kind of list element, or none               */
  int index;             /* the element's index                              */
  int member;            /* branch: 0 shear_modulus, 1 relaxation_time       */
  hfdea_dimension dim;   /* of the number                                    */
  int integer;           /* 1: an integer key                                */
} sweep_key_ref;

/* Resolve a sweepable key path by its form alone (the element indices within
 * the largest lists hfdea has).  Returns 1 and fills *ref, or 0. */
int hfdea_sweep_key_parse(const char *path, sweep_key_ref *ref);

/* Whether key `ref` can be set in scenario s: its key is meaningful there
 * (hfdea_key_active), used by the model and study, an element that exists
 * (a branch or Ogden term that s has), and a single number (the Ogden moduli
 * are set one by one).  Returns 1, or 0 with the reason in why ("not used by
 * model analytic ...").  `s` is the scenario a point starts from. */
int hfdea_sweep_key_settable(const hfdea_scenario *s, const char *path,
                             const sweep_key_ref *ref, char *why, size_t size);

/* The number key `ref` stands for in s (a double; ints: see hfdea_key_int). */
double *hfdea_sweep_key_slot(hfdea_scenario *s, const sweep_key_ref *ref);

/* The dimension of a sweepable key in s (protocol.max is a charge under a
 * charge protocol), or HFDEA_DIM_NONE for a path that is not one. */
hfdea_dimension hfdea_sweep_key_dimension(const hfdea_scenario *s, const char *path);

#endif /* HFDEA_SCENARIO_SWEEP_SPACE_H */
