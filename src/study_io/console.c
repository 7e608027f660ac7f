/* The console of a run (console.h): lines and the summary on stdout, the
 * progress bar and warnings on stderr.  The bar is rewritten in place with
 * '\r'; every redraw pads with spaces to the length of the previous one, so
 * a shorter line never shows the tail of a longer one. */
#include "study_io/console.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "output/schema.h"

/* Redraw the bar at most this often (s of wall time). */
#define CONSOLE_PERIOD 0.2
/* An ETA is shown once this fraction is done and this long has passed: an
 * earlier one extrapolates the set-up cost. */
#define ETA_MIN_FRACTION 0.01
#define ETA_MIN_SECONDS 1.0
#define SECONDS_PER_MINUTE 60.0
#define SECONDS_PER_HOUR 3600.0
#define GRAMS_PER_KG 1e3
#define PERCENT 100.0
enum { BAR_WIDTH = 24, LINE_LEN = 512 };

void hfdea_console_init(hfdea_console *c, const hfdea_run_options *opt, int rank0) {
  memset(c, 0, sizeof *c);
  const int quiet = !rank0 || (opt && opt->quiet);
  c->lines = !quiet;
  c->warn = !quiet;
  c->bar = !quiet && opt && opt->progress;
  c->debug = opt && opt->debug;
  c->progress_fn = opt ? opt->progress_fn : NULL;
  c->progress_ctx = opt ? opt->progress_ctx : NULL;
  c->cancel = opt ? opt->cancel : NULL;
  c->start = c->bar_start = hfdea_wall_clock();
  c->summary.final_time = NAN;
}

static void erase_bar(hfdea_console *c) {
  if (c->bar_chars == 0) return;
  fprintf(stderr, "\r%*s\r", c->bar_chars, "");
  fflush(stderr);
  c->bar_chars = 0;
  c->last_draw = 0.0; /* the next progress call draws it again at once */
}

void hfdea_console_line(hfdea_console *c, const char *fmt, ...) {
  if (!c->lines) return;
  erase_bar(c);
  va_list ap;
  va_start(ap, fmt);
  vfprintf(stdout, fmt, ap);
  va_end(ap);
  fputc('\n', stdout);
  fflush(stdout);
}

void hfdea_console_task(hfdea_console *c) {
  c->bar_start = hfdea_wall_clock();
  c->last_draw = 0.0;
}

/* "12 s", "4 min 05 s", "2 h 03 min" */
static void duration(char *out, size_t n, double s) {
  if (s < SECONDS_PER_MINUTE)
    snprintf(out, n, s < 10.0 ? "%.1f s" : "%.0f s", s);
  else if (s < SECONDS_PER_HOUR)
    snprintf(out, n, "%d min %02d s", (int)(s / SECONDS_PER_MINUTE),
             (int)fmod(s, SECONDS_PER_MINUTE));
  else
    snprintf(out, n, "%d h %02d min", (int)(s / SECONDS_PER_HOUR),
             (int)(fmod(s, SECONDS_PER_HOUR) / SECONDS_PER_MINUTE));
}

int hfdea_console_shows_progress(const hfdea_console *c) { return c->bar || c->progress_fn; }

void hfdea_console_progress(hfdea_console *c, double fraction, int now, const char *fmt, ...) {
  if (!hfdea_console_shows_progress(c)) return;
  const double t = hfdea_wall_clock();
  if (!now && c->last_draw > 0.0 && t - c->last_draw < CONSOLE_PERIOD) return;
  c->last_draw = t;
  const double f = fmin(1.0, fmax(0.0, fraction));
  char line[LINE_LEN], what[LINE_LEN / 2], wall[32], eta[48] = "";
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (c->progress_fn && c->progress_fn(c->progress_ctx, f, what) != 0) c->cancelled = 1;
  if (!c->bar) return;
  const double elapsed = t - c->bar_start;
  duration(wall, sizeof wall, elapsed);
  if (f >= ETA_MIN_FRACTION && elapsed >= ETA_MIN_SECONDS && f < 1.0) {
    char left[32];
    duration(left, sizeof left, elapsed * (1.0 - f) / f);
    snprintf(eta, sizeof eta, "  ETA %s", left);
  }
  char bar[BAR_WIDTH + 1];
  const int filled = (int)(BAR_WIDTH * f);
  for (int i = 0; i < BAR_WIDTH; i++) bar[i] = i < filled ? '#' : '.';
  bar[BAR_WIDTH] = '\0';
  const int len = snprintf(line, sizeof line, "[%s] %3.0f %%  %s  wall %s%s", bar, PERCENT * f,
                           what, wall, eta);
  const int shown = len < (int)sizeof line ? len : (int)sizeof line - 1;
  /* spaces over whatever is left of a longer previous line */
  fprintf(stderr, "\r%s%*s", line, c->bar_chars > shown ? c->bar_chars - shown : 0, "");
  fflush(stderr);
  c->bar_chars = shown > c->bar_chars ? shown : c->bar_chars;
}

void hfdea_console_progress_end(hfdea_console *c) { erase_bar(c); }

int hfdea_console_cancelled(const hfdea_console *c) {
  return c->cancelled || (c->cancel && *c->cancel);
}

int hfdea_console_check_cancel(hfdea_console *c, const char *fmt, ...) {
  if (!hfdea_console_cancelled(c)) return HFDEA_OK;
  c->cancelled = 1;
  char where[LINE_LEN / 2];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(where, sizeof where, fmt, ap);
  va_end(ap);
  HFDEA_ERROR(HFDEA_ERR_CANCELLED, "cancelled by the caller %s", where);
}

void hfdea_console_event(hfdea_console *c, const char *type, const char *message) {
  snprintf(c->summary.event, sizeof c->summary.event, "%s", message);
  snprintf(c->summary.event_type, sizeof c->summary.event_type, "%s", type);
}

void hfdea_console_warning(hfdea_console *c, const char *fmt, ...) {
  char text[HFDEA_CONSOLE_TEXT];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  if (c->n_warnings < HFDEA_CONSOLE_WARNINGS)
    memcpy(c->warnings[c->n_warnings], text, sizeof text);
  c->n_warnings++;
  if (!c->warn) return;
  erase_bar(c);
  fprintf(stderr, "warning: %s\n", text);
  fflush(stderr);
}

void hfdea_console_warn_error(hfdea_console *c, const char *what) {
  hfdea_console_warning(c, "%s: %s", what, hfdea_error_message());
  if (c->warn && c->debug) hfdea_error_print(stderr);
  hfdea_error_clear();
}

void hfdea_console_reference(hfdea_console *c, const hfdea_scenario *s, double length,
                             double mass) {
  hfdea_run_summary *m = &c->summary;
  m->has_reference = 1;
  m->prestretch = length / s->geometry.length;
  m->hanging_mass = mass;
  hfdea_console_line(c, "loaded state at 0 V: prestretch %.6g (hanging mass %.4g g)",
                     m->prestretch, mass * GRAMS_PER_KG);
}

void hfdea_console_final(hfdea_console *c, double time, double voltage, const double strain[4]) {
  hfdea_run_summary *m = &c->summary;
  m->has_final = 1;
  m->final_time = time;
  m->final_voltage = voltage;
  memcpy(m->final_strain, strain, sizeof m->final_strain);
}

const char *hfdea_console_percent(char *out, size_t n, double strain) {
  double v = PERCENT * strain;
  if (fabs(v) < 0.5 * pow(10.0, -HFDEA_CONSOLE_STRAIN_DIGITS)) v = 0.0;
  snprintf(out, n, "%.*f %%", HFDEA_CONSOLE_STRAIN_DIGITS, v);
  return out;
}

static void summary_pull_in(hfdea_console *c) {
  const hfdea_run_summary *m = &c->summary;
  switch (m->pull_in) {
    case HFDEA_PULL_IN_UNKNOWN: return;
    case HFDEA_PULL_IN_NONE:
      hfdea_console_line(c, "  pull-in           none up to %.6g V", m->highest_voltage);
      return;
    case HFDEA_PULL_IN_BRACKET:
      hfdea_console_line(c, "  pull-in           between %.6g V (last converged) and %.6g V "
                         "(first failed)", m->pull_in_voltage[0], m->pull_in_voltage[1]);
      return;
    case HFDEA_PULL_IN_PEAK:
      hfdea_console_line(c, "  pull-in           %.6g V at %.6g C (the peak of V along the "
                         "charge path; summary.json \"pull_in\")", m->pull_in_voltage[0],
                         m->pull_in_charge);
      return;
    case HFDEA_PULL_IN_FOLD:
      hfdea_console_line(c, "  pull-in           %.6g V at %.6g C (the charge path folds there: "
                         "the wall snaps; summary.json \"pull_in\")", m->pull_in_voltage[0],
                         m->pull_in_charge);
      return;
  }
}

void hfdea_console_summary(hfdea_console *c, const hfdea_scenario *s, const char *dir,
                           int status) {
  if (!c->lines) return;
  const hfdea_run_summary *m = &c->summary;
  char wall[32], e[4][32];
  duration(wall, sizeof wall, hfdea_wall_clock() - c->start);
  const int code = hfdea_status_exit_code(status);
  hfdea_console_line(c, "%s: %s study %s (exit %d) after %s", s->name, hfdea_study_name(s->study),
                     status == HFDEA_OK ? "finished" : "stopped", code, wall);
  hfdea_console_line(c, "  output directory  %s", dir);
  if (m->has_reference)
    hfdea_console_line(c, "  prestretch        %.6g (hanging mass %.4g g)", m->prestretch,
                       m->hanging_mass * GRAMS_PER_KG);
  if (m->has_final) {
    char when[64] = "";
    if (isfinite(m->final_time)) snprintf(when, sizeof when, "t = %.6g s, ", m->final_time);
    for (int k = 0; k < 4; k++) hfdea_console_percent(e[k], sizeof e[k], m->final_strain[k]);
    hfdea_console_line(c, "  final state       %s%.6g V: axial %s, inner radial %s, outer "
                       "radial %s, thickness %s", when, m->final_voltage, e[0], e[1], e[2], e[3]);
  }
  summary_pull_in(c);
  if (m->note[0]) hfdea_console_line(c, "  %s", m->note);
  if (status != HFDEA_OK)
    hfdea_console_line(c, "  event             %s", m->event[0] ? m->event : hfdea_error_message());
  if (c->n_warnings == 0)
    hfdea_console_line(c, "  warnings          none");
  else if (s->study == HFDEA_STUDY_SWEEP)
    hfdea_console_line(c, "  warnings          %d (printed on stderr; each point's %s lists "
                       "its own under \"warnings\")", c->n_warnings, HFDEA_FILE_SUMMARY);
  else
    hfdea_console_line(c, "  warnings          %d (printed on stderr; listed in %s/%s under "
                       "\"warnings\")", c->n_warnings, dir, HFDEA_FILE_SUMMARY);
}

void hfdea_console_json_warnings(hfdea_json *j, const hfdea_console *c, int first) {
  hfdea_json_key(j, "warnings");
  hfdea_json_object(j);
  hfdea_json_key(j, "count");
  hfdea_json_integer(j, c->n_warnings - first);
  hfdea_json_key(j, "messages");
  hfdea_json_array(j);
  for (int i = first; i < c->n_warnings && i < HFDEA_CONSOLE_WARNINGS; i++)
    hfdea_json_string(j, c->warnings[i]);
  hfdea_json_close_array(j);
  hfdea_json_close_object(j);
}
