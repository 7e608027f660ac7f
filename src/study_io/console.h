/* What a run prints while it runs and the summary it ends with.
 *
 * Where each thing goes, so that a batch log (stdout to a file) says what
 * happened and a terminal stays readable:
 *   stdout  a line per level (static), per dwell or segment (transient), per
 *           frequency, per sweep point; the end-of-run summary (output
 *           directory, prestretch, final strains, pull-in or event, warnings,
 *           wall time).  Written line by line and flushed, whether stdout is a
 *           terminal or not.
 *   stderr  the progress bar with its ETA (only when stderr is a terminal:
 *           hfdea_run_options.progress) and warnings.  Errors are not printed
 *           here: the caller reports the error trace (hfdea_error_report).
 * quiet silences both.  The bar is erased before a line is printed and drawn
 * again by the next progress call, so the two never share a line.  Under MPI
 * only rank 0 prints.
 *
 * The studies fill `summary` as they go (hfdea_console_reference, the final
 * state, the pull-in or the event); hfdea_study_run prints it at the end.
 * Not thread-safe. */
#ifndef HFDEA_STUDY_IO_CONSOLE_H
#define HFDEA_STUDY_IO_CONSOLE_H

#include "hfdea/scenario.h"
#include "hfdea/study.h"

enum {
  HFDEA_CONSOLE_WARNINGS = 16,     /* warnings kept for summary.json (more are counted) */
  HFDEA_CONSOLE_TEXT = 1024        /* longest warning, event or note kept               */
};

/* What is known about the pull-in when the run ends. */
typedef enum hfdea_pull_in_kind {
  HFDEA_PULL_IN_UNKNOWN = 0, /* not a static study                                   */
  HFDEA_PULL_IN_NONE,        /* static: every level converged, no peak               */
  HFDEA_PULL_IN_BRACKET,     /* voltage control stopped: between voltage[0] and [1]  */
  HFDEA_PULL_IN_PEAK,        /* charge control passed the peak voltage[0]            */
  HFDEA_PULL_IN_FOLD         /* charge control stopped at a fold: voltage[0] before it */
} hfdea_pull_in_kind;

typedef struct hfdea_run_summary {
  int has_reference;
  double prestretch;        /* 1   loaded length / reference length        */
  double hanging_mass;      /* kg                                          */
  int has_final;
  double final_time;        /* s of the final state; NaN for an equilibrium */
  double final_voltage;     /* V                                           */
  double final_strain[4];   /* axial, inner radial, outer radial, thickness */
  hfdea_pull_in_kind pull_in;
  double pull_in_voltage[2]; /* V  the bracket, or the peak twice           */
  double pull_in_charge;     /* C  at the peak                              */
  double highest_voltage;    /* V  the last (NONE) or highest level reached  */
  char event[HFDEA_CONSOLE_TEXT]; /* what stopped the run, "" if nothing     */
  char event_type[64];            /* its type as summary.json names it       */
  char note[HFDEA_CONSOLE_TEXT];  /* a study's own summary line, "" if none   */
} hfdea_run_summary;

typedef struct hfdea_console {
  int lines;               /* print lines and the summary to stdout          */
  int bar;                 /* draw the progress bar on stderr                 */
  int warn;                /* print warnings on stderr                        */
  int debug;               /* warnings carry the whole error trace            */
  double start;            /* s, wall clock when the run started              */
  double bar_start;        /* s, wall clock when the current task started     */
  double last_draw;        /* s, wall clock of the last redraw (0: now)        */
  int bar_chars;           /* characters of the bar now on the screen         */
  int n_warnings;          /* warnings so far (all, also those not kept)      */
  hfdea_progress_fn progress_fn; /* the caller's progress callback, or NULL  */
  void *progress_ctx;
  const volatile sig_atomic_t *cancel; /* the caller's cancel flag, or NULL   */
  int cancelled;           /* the callback asked to stop                      */
  char warnings[HFDEA_CONSOLE_WARNINGS][HFDEA_CONSOLE_TEXT];
  hfdea_run_summary summary;
} hfdea_console;

/* Set up the console of a run.
 *   c      out  the console
 *   opt    in   quiet, progress, debug (NULL: defaults)
 *   rank0  in   1 on the process that prints (MPI rank 0) */
void hfdea_console_init(hfdea_console *c, const hfdea_run_options *opt, int rank0);

/* One line to stdout (printf format, no newline needed), flushed. */
void hfdea_console_line(hfdea_console *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Start a task with a progress bar: the ETA counts from here. */
void hfdea_console_task(hfdea_console *c);

/* Draw the bar (at most every HFDEA_CONSOLE_PERIOD s unless `now`):
 *   fraction  in  0..1 of the task done
 *   now       in  1: draw whatever the time since the last draw
 *   fmt       in  what is being done ("t = 3.2 / 45 s  steps 1200") */
void hfdea_console_progress(hfdea_console *c, double fraction, int now, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* 1 if progress calls are shown (the bar or the caller's callback): a
 * study skips what it would only compute for them. */
int hfdea_console_shows_progress(const hfdea_console *c);

/* 1 if the caller asked the run to stop (its cancel flag is set or its
 * progress callback said stop), else 0. */
int hfdea_console_cancelled(const hfdea_console *c);

/* Whether the caller asked the run to stop (its cancel flag or progress
 * callback): HFDEA_OK, or HFDEA_ERR_CANCELLED with the message "cancelled by
 * the caller <where>" recorded.
 *   fmt  in  where the run is ("at t = 3.2 s", printf format) */
int hfdea_console_check_cancel(hfdea_console *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The event that stopped the run, for the end-of-run summary and the
 * caller (hfdea_result's events).
 *   type     in  as summary.json names it ("electromechanical_instability")
 *   message  in  what happened */
void hfdea_console_event(hfdea_console *c, const char *type, const char *message);

/* Erase the bar (the end of a task). */
void hfdea_console_progress_end(hfdea_console *c);

/* A warning: printed (unless quiet), counted, kept for summary.json. */
void hfdea_console_warning(hfdea_console *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The recorded error as a warning "<what>: <message>" (the whole trace with
 * debug), then the trace is cleared.  Used where a failure does not fail the
 * run (a plot). */
void hfdea_console_warn_error(hfdea_console *c, const char *what);

/* The loaded reference is known: print it and keep it for the summary.
 *   s         in  scenario (its length)
 *   length    in  m, loaded length at 0 V
 *   mass      in  kg, hanging mass */
void hfdea_console_reference(hfdea_console *c, const hfdea_scenario *s, double length,
                             double mass);

/* The final state so far (the summary's "final state"). */
void hfdea_console_final(hfdea_console *c, double time, double voltage, const double strain[4]);

/* Print the end-of-run summary.
 *   s       in  the scenario
 *   dir     in  the output directory
 *   status  in  the run's status (HFDEA_OK or the error) */
void hfdea_console_summary(hfdea_console *c, const hfdea_scenario *s, const char *dir,
                           int status);

/* summary.json's "warnings" of one study: the count and the kept messages
 * from warning number `first` on (a sweep point's own, in a shared console). */
struct hfdea_json;
void hfdea_console_json_warnings(struct hfdea_json *j, const hfdea_console *c, int first);

/* Decimals of a strain in % on every console line. */
#define HFDEA_CONSOLE_STRAIN_DIGITS 4

/* A strain (fraction) as "1.2345 %" into out (size n), never "-0.0000 %";
 * returns out. */
const char *hfdea_console_percent(char *out, size_t n, double strain);

#endif /* HFDEA_STUDY_IO_CONSOLE_H */
