/* Private to the frequency-response study: the state of a run, shared by
 * frequency_study.c, which runs the methods and writes bode.csv, and
 * frequency_report.c, which reduces what they found -- the resonance and
 * bandwidth, summary.json, the Bode plot, the console's summary -- so that
 * neither file grows past what one reads at once. */
#ifndef HFDEA_STUDY_FREQUENCY_IMPL_H
#define HFDEA_STUDY_FREQUENCY_IMPL_H

#include <complex.h>
#include <stdio.h>

#include "core/constants.h"
#include "output/output.h"
#include "solver/dae.h"
#include "solver/small_signal.h"
#include "solver/transient.h"
#include "study/loss_peak.h"
#include "study/study_impl.h"

/* Golden-section and bisection: stop at this relative width in frequency. */
#define REFINE_REL_TOL 1e-7
enum { REFINE_MAX_ITER = 200 };
#define HALF_POWER 0.70710678118654752440 /* 1/√2: the -3 dB ratio */
#define DEG_PER_RAD (180.0 / HFDEA_PI)

/* The outputs of a state, in the order of their bode.csv columns. */
enum { OUT_AXIAL, OUT_INNER, OUT_OUTER, OUT_CHARGE, OUT_HOLD, N_STATE_OUT };
enum { OUT_CURRENT = N_STATE_OUT, N_OUT };
enum { MAX_HARMONIC = 3 };
enum { METHOD_SMALL_SIGNAL, METHOD_TIME_DOMAIN, N_METHODS };
/* "small-signal", "time-domain" (bode.csv, summary.json, the console) */
extern const char *const hfdea_fr_method_names[N_METHODS];

/* One series of the study: a method and a harmonic over the frequencies. */
typedef struct fr_series {
  double complex *out[N_OUT]; /* phasors per frequency                     */
  double *phase_prev;         /* unwrapped phase of the last row (deg)      */
  int has_prev;
} fr_series;

typedef struct fr_run {
  const hfdea_scenario *s;
  const hfdea_run_options *opt;
  hfdea_rundir *rd;
  hfdea_console *con;
  int first_warning;            /* the console's warnings of this run start here */
  double dc, a;                 /* V                                         */
  double leak;                  /* σ/ε (1/s)                                 */
  int nf;
  double *freq;                 /* Hz                                        */
  hfdea_equilibrium *eq;
  hfdea_reference ref;
  hfdea_observables op;         /* the operating point                       */
  hfdea_model *m;
  double *x0;                   /* static state at dc (m->n)                  */
  hfdea_transient_params prm;   /* shared by both methods                     */
  /* small-signal */
  hfdea_dae *dae;               /* the DAE, linearized at the operating point */
  hfdea_small_signal *ss;       /* its phasor solves (solver/small_signal.h)  */
  double ss_wall;
  /* time-domain */
  long td_steps, td_res, td_jac, td_cycles, td_unconverged;
  double td_wall;
  /* results: series[method][harmonic - 1] */
  fr_series series[N_METHODS][MAX_HARMONIC];
  int done[N_METHODS];          /* frequencies finished per method            */
  double *distortion;           /* time-domain THD of the axial strain        */
  struct hfdea_out_table *bode;
  long bode_rows;
  int event, status;
  double event_frequency;
  char event_message[1024];
  double wall_start;
} fr_run;

typedef struct fr_features {
  int has_peak;            /* an interior maximum of the axial gain        */
  double f_peak, gain_peak, phase_peak_deg;
  double gain_static;      /* the quasi-static gain (ω = 0; time-domain: lowest f) */
  int has_bandwidth;
  double bandwidth;        /* Hz: where the gain falls to gain_static/√2   */
  int has_width;
  double f_half_lo, f_half_hi; /* Hz: the peak's half-power points        */
  const char *refinement;
} fr_features;

typedef struct fr_summary {
  fr_run *r;
  fr_features ft[N_METHODS];
  hfdea_loss_peak lp[N_METHODS]; /* below the resonance (study/loss_peak.h) */
} fr_summary;

/* Harmonic 1 (and 2 when o2 != NULL) of the small-signal solve at ω (rad/s):
 * output phasors (frequency_study.c). */
int hfdea_fr_small_signal_at(fr_run *r, double omega, double complex o1[N_OUT],
                             double complex o2[N_OUT]);
/* |axial strain| of harmonic 1 at frequency f (Hz). */
int hfdea_fr_small_signal_gain(fr_run *r, double f, double *gain);
/* Phase of z in degrees, unwrapped against *prev (the last row's) when
 * has_prev; *prev is updated. */
double hfdea_fr_unwrapped_phase(double complex z, double *prev, int has_prev);

/* frequency_report.c: the resonance and bandwidth of a method's results,
 * the loss peak of every method (after the features: it searches below the
 * resonance) with plots/loss.png, summary.json (ctx: an fr_summary), the
 * Bode plot, and the console's summary lines. */
int hfdea_fr_features(fr_run *r, int method, fr_features *ft);
int hfdea_fr_loss_peaks(fr_run *r, fr_summary *sm);
int hfdea_fr_write_summary(FILE *f, void *ctx);
/* The type of the event the run ended on, as summary.json names it. */
const char *hfdea_fr_event_type(const fr_run *r);

/* plots/bode.png, with the features of sm marked */
int hfdea_fr_plot_bode(fr_run *r, const fr_summary *sm);
void hfdea_fr_summary_lines(fr_run *r, const fr_summary *sm);

#endif /* HFDEA_STUDY_FREQUENCY_IMPL_H */
