/* The scenario floor's interface to the floors above it (studies, the
 * checker, the CLI); not public API.  The public half is hfdea/scenario.h;
 * the loader's own tables and phases stay in scenario_impl.h and loader.h,
 * which only src/scenario/ can include. */
#ifndef HFDEA_SCENARIO_FLOOR_H
#define HFDEA_SCENARIO_FLOOR_H

#include <stdio.h>

#include "hfdea/scenario.h"

/* Largest number of protocol levels or sweep points a scenario may give. */
enum { HFDEA_MAX_LEVELS = 100000 };

/* Append one formatted message to `d` (may be NULL: dropped). */
void hfdea_diag_addf(hfdea_diagnostics *d, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Write docs/scenario-reference.md (the key table, the units, the rules) to
 * `out` (reference.c).  Returns HFDEA_OK or HFDEA_ERR_IO. */
int hfdea_scenario_write_reference(FILE *out);

/* Write the resolved scenario as a JSON object, the next value of `j` (after
 * a key or inside an array), in the writer's style (summary.json).
 * HFDEA_ERR_IO if the stream failed. */
struct hfdea_json;
int hfdea_scenario_json(const hfdea_scenario *s, struct hfdea_json *j);

#endif
