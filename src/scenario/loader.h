/* hfdea -- private interface between the scenario loader's phases: the
 * loader's state (load.c drives it), the conversion of one key's YAML value
 * into the typed struct (convert.c), and the message helpers both use.
 * Nothing outside src/scenario/ includes this. */
#ifndef HFDEA_SCENARIO_LOADER_H
#define HFDEA_SCENARIO_LOADER_H

#include "scenario/scenario_impl.h"

enum { MSG_LEN = 768, WHY_LEN = 512, FULL_KEY = 2 * HFDEA_KEY_LEN, LIST_LEN = 512,
       MAX_CANDIDATES = 128 };

#define WIDE_INT 1000000000L      /* parse bound of integers; ranges come from table */

typedef struct loader {
  check_ctx c;
  char folder[HFDEA_PATH_LEN];  /* the scenario file's folder: data paths start here */
  key_src *src;                 /* per key: where its value came from              */
  key_src *sec;                 /* per section                                     */
  unsigned char *bad;           /* per key: already reported                       */
  ynode **trees;                /* parsed --set values (owned)                     */
  int n_trees, cap_trees;
  hfdea_scenario *s;            /* the scenario being built (owned until returned)  */
  int selectors_bad;            /* model, study, method or inner study failed: which
                                   keys are used cannot be judged                   */
} loader;

/* Report an error about node n (from origin o, may be NULL: the file) under
 * `path`: "file:line:col: path: what" or "--set KEY: path: what". */
void hfdea_ld_error(loader *L, const key_src *o, const ynode *n, const char *path,
                    const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* "a mapping", "a list" or "a single value" (for messages). */
const char *hfdea_ld_node_kind(const ynode *n);

/* Join n words with ", " into buf. */
void hfdea_ld_list_words(const char **w, int n, char *buf, size_t size);

/* What key k expects in s, for messages ("a length, e.g. 150 um"). */
void hfdea_ld_expected_text(const hfdea_scenario *s, int k, char *buf, size_t size);

/* Convert the given value of key k (L->src[k].node) into L->s.  Errors are
 * reported; returns HFDEA_OK or HFDEA_ERR_INPUT. */
int hfdea_ld_convert(loader *L, int k);

/* Resolve a data file's path `text` against the scenario's folder into
 * `out` (size n); 0 when it is no existing file (not reported). */
int hfdea_ld_resolve_file(const loader *L, const char *text, char *out, size_t n);

/* Convert a KEY_INVERSE key (inverse_keys.c). */
int hfdea_ld_convert_inverse(loader *L, int k);

/* Store the default of key k (keys without custom rules). */
void hfdea_ld_set_default(loader *L, int k);

/* One number of a list value (node n of the value from o) in dimension d,
 * reported under `path` on error.  Returns HFDEA_OK or HFDEA_ERR_INPUT. */
int hfdea_ld_item_number(loader *L, const key_src *o, const ynode *n, const char *path,
                         hfdea_dimension d, double *v);

/* The members of one list-item mapping: val[j] gets the value of names[j]
 * (NULL if absent); an unknown or duplicate member is reported.  Returns
 * HFDEA_OK or HFDEA_ERR_INPUT. */
int hfdea_ld_item_members(loader *L, const key_src *o, const ynode *map, const char *path,
                          const char *const *names, int n_names, const ynode **val);

/* ---- a sweep's keys (sweep_convert.c) ---------------------------------------- */

/* Convert sweep.values, .grid, .points, .sample, .report_at or .map (key k). */
int hfdea_ld_convert_sweep(loader *L, int k);

/* After every key is converted: exactly one form of points, each swept key
 * settable in the scenario (used by the model and inner study, an element
 * that exists), the hold rule, the report_at levels and map columns; then
 * every point applied to the scenario must give a valid one.  Reports with
 * the locations of the keys and points.  Returns HFDEA_OK or HFDEA_ERR_MEMORY. */
int hfdea_ld_finish_sweep(loader *L);

#endif /* HFDEA_SCENARIO_LOADER_H */
