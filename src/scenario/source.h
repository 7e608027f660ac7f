/* The source voltage V_s(t) of a protocol, as a piecewise function with its
 * breakpoints: every kink or jump is a stop time of the integrator, and the
 * ends of the dwells are where steady values are read.  In the scenario floor:
 * it is the protocol read as a function of time, and the loader derives the
 * default history interval from it (history_interval.c). */
#ifndef HFDEA_SCENARIO_SOURCE_H
#define HFDEA_SCENARIO_SOURCE_H

#include "hfdea/scenario.h"

typedef struct hfdea_breakpoint {
  double t;          /* s                                                  */
  int jump;          /* V_s jumps here (value after = `value_after`)        */
  int dwell_end;     /* a steady level ends here: read the steady state     */
  double level;      /* V   the level whose dwell ends here (dwell_end)     */
} hfdea_breakpoint;

typedef struct hfdea_source hfdea_source;

/* Build the source of a transient protocol (staircase, ramp, sine, table).
 *   p    in   protocol (table files are read here: a time and a voltage
 *             column in the header's units, src/output/csv_read.h)
 *   out  out  source (hfdea_source_free)
 * Returns HFDEA_OK, HFDEA_ERR_IO (unreadable table), HFDEA_ERR_INPUT (bad
 * table, with file:line:col), HFDEA_ERR_UNSUPPORTED (charge protocol) or
 * HFDEA_ERR_MEMORY. */
int hfdea_source_create(const hfdea_protocol *p, hfdea_source **out);

/* V_s(t) in V; right-continuous at jumps. */
double hfdea_source_voltage(const hfdea_source *s, double t);

/* V_s(t) as the transient solver's source callback (ctx: the hfdea_source). */
double hfdea_source_callback(void *ctx, double t);

/* End of the protocol (s). */
double hfdea_source_end(const hfdea_source *s);

/* Breakpoints in increasing time, the last one at the end. */
int hfdea_source_breakpoints(const hfdea_source *s, const hfdea_breakpoint **bp);

void hfdea_source_free(hfdea_source **s);

#endif
