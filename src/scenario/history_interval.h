/* output.history_interval when the scenario does not give it, and the
 * warning when a history.csv would be too large.
 *
 * Why derived: one fixed default cannot suit both a 45 s staircase and a
 * 100 s ramp (1 ms wrote 36 MB for the ramp).  The default keeps a history
 * at a few thousand rows per segment of the protocol, the resolution a plot
 * or a fit needs, whatever its duration:
 *
 *   staircase  dwell / 2500
 *   ramp       (max - start) / rate / 2500
 *   table      the table's duration / 2500
 *   sine       period / 200  (the 2f and 3f harmonics get 100 and 67 rows a period)
 *   charge     1 ms (static only: no history)
 *
 * rounded down to 1, 2 or 5 times a power of ten (2 ms for the default 5 s
 * dwell: 2500 rows a level), so a segment gets 2500 to 6250 rows (200 to 500
 * a period).  It is resolved when the scenario is loaded: `hfdea validate`
 * prints it and summary.json records it.  A sweep keeps the value resolved
 * from the file. */
#ifndef HFDEA_SCENARIO_HISTORY_INTERVAL_H
#define HFDEA_SCENARIO_HISTORY_INTERVAL_H

#include <stddef.h>

#include "hfdea/scenario.h"

#define HFDEA_HISTORY_ROWS_PER_SEGMENT 2500.0 /* rows per dwell, ramp or table (1)  */
#define HFDEA_HISTORY_ROWS_PER_PERIOD 200.0   /* rows per period of a sine (1)       */
#define HFDEA_HISTORY_FALLBACK 1e-3           /* s: charge protocols, unusable input */
#define HFDEA_HISTORY_WARN_BYTES 100e6        /* warn above this history size (bytes) */
/* Bytes of a history row as written (16 columns of %.17g with separators
 * and padding): 6.67 MB / 22506 rows = 296 for the main job. */
#define HFDEA_HISTORY_ROW_BYTES 300.0

/* The default interval of protocol p (s, > 0).  A table is read (its path
 * already resolved); a protocol whose values cannot give an interval (a bad
 * table, a key in error) gets HFDEA_HISTORY_FALLBACK: its own error is
 * reported where it is checked. */
double hfdea_history_interval_default(const hfdea_protocol *p);

/* Estimated bytes of history.csv for a run of t_end seconds with n_breakpoints
 * protocol breakpoints at `interval` (a row per interval and per breakpoint). */
double hfdea_history_bytes(double interval, double t_end, int n_breakpoints);

/* The warning (one line, into text of size n) when that estimate exceeds
 * HFDEA_HISTORY_WARN_BYTES; returns 1 if there is one (the run prints it
 * through its console, which also keeps it for summary.json), else 0. */
int hfdea_history_warning(char *text, size_t n, double interval, double t_end, int n_breakpoints);

#endif
