/* The default output.history_interval and the history size warning (see
 * history_interval.h for the rule). */
#include "scenario/history_interval.h"

#include <math.h>
#include <stdio.h>

#include "hfdea/status.h"
#include "scenario/source.h"

/* Rounding targets within a decade: 1, 2 and 5 times a power of ten. */
static const double NICE_STEPS[] = {5.0, 2.0, 1.0};
/* x a hair below a 1-2-5 value (a division's round-off) still rounds to it (1). */
#define NICE_REL_TOL 1e-12
#define MEGABYTE 1e6
#define GIGABYTE 1e9

/* m x 10^e as the double nearest the decimal (5e-3 is 5 / 1000, not
 * 5 x 0.001, which is one ulp off): powers of ten to 10^22 are exact. */
static double decimal(double m, int e) {
  return e >= 0 ? m * pow(10.0, e) : m / pow(10.0, -e);
}

/* The largest 1, 2 or 5 x 10^k not above x (x > 0). */
static double nice_floor(double x) {
  const int e = (int)floor(log10(x));
  for (size_t i = 0; i < sizeof NICE_STEPS / sizeof NICE_STEPS[0]; i++)
    if (decimal(NICE_STEPS[i], e) <= x * (1.0 + NICE_REL_TOL)) return decimal(NICE_STEPS[i], e);
  return decimal(1.0, e);
}

/* Duration of a table protocol (s), or NAN if the table cannot be read. */
static double table_duration(const hfdea_protocol *p) {
  hfdea_source *src = NULL;
  if (hfdea_source_create(p, &src) != HFDEA_OK) {
    hfdea_error_clear(); /* the run reports the table's error */
    return NAN;
  }
  const double t = hfdea_source_end(src);
  hfdea_source_free(&src);
  return t;
}

double hfdea_history_interval_default(const hfdea_protocol *p) {
  double dt = NAN;
  switch (p->type) {
    case HFDEA_PROTOCOL_STAIRCASE: dt = p->dwell / HFDEA_HISTORY_ROWS_PER_SEGMENT; break;
    case HFDEA_PROTOCOL_RAMP:
      dt = fabs(p->max - p->start) / p->rate / HFDEA_HISTORY_ROWS_PER_SEGMENT;
      break;
    case HFDEA_PROTOCOL_SINE: dt = 1.0 / (p->frequency * HFDEA_HISTORY_ROWS_PER_PERIOD); break;
    case HFDEA_PROTOCOL_TABLE: dt = table_duration(p) / HFDEA_HISTORY_ROWS_PER_SEGMENT; break;
    case HFDEA_PROTOCOL_CHARGE: break;
  }
  return isfinite(dt) && dt > 0.0 ? nice_floor(dt) : HFDEA_HISTORY_FALLBACK;
}

double hfdea_history_bytes(double interval, double t_end, int n_breakpoints) {
  return (t_end / interval + n_breakpoints + 1.0) * HFDEA_HISTORY_ROW_BYTES;
}

int hfdea_history_warning(char *text, size_t n, double interval, double t_end, int n_breakpoints) {
  const double bytes = hfdea_history_bytes(interval, t_end, n_breakpoints);
  if (!(bytes > HFDEA_HISTORY_WARN_BYTES)) return 0;
  const int giga = bytes >= GIGABYTE;
  snprintf(text, n, "history.csv will take about %.3g %s (%.3g rows: one per %.3g s of "
           "output.history_interval over %.6g s); a larger interval, or leaving it to its "
           "default, keeps it small", bytes / (giga ? GIGABYTE : MEGABYTE), giga ? "GB" : "MB",
           bytes / HFDEA_HISTORY_ROW_BYTES, interval, t_end);
  return 1;
}
