/* Frequency-response study: V_s(t) = dc + amplitude sin(2πft).
 *
 * The operating point is the loaded static equilibrium at dc (KINSOL).  Two
 * methods, which check each other:
 *
 *  small-signal  The DAE (solver/dae.h, no integrator) linearized about the
 *                operating point y0 (ẏ0 = 0): harmonic 1 from
 *                (J0 + iω J1) Y1 = -a ∂F/∂V and the second-order response
 *                at 2f, the outputs' phasors by the same expansion
 *                (solver/small_signal.c does the solves, this study the
 *                outputs o(y) -- strains against the reference, charge,
 *                holding force -- and the source current (iω + σ/ε) Q).
 *  time-domain   The transient solver from the operating point, cycle by
 *                cycle, until the cycle-to-cycle change of the response is
 *                below frequency_response.tolerance (or `cycles` cycles); the
 *                harmonics 1, 2, 3 of the last cycle by Fourier projection.
 *
 * bode.csv gets one row per frequency, method and harmonic (phases unwrapped
 * along frequency), summary.json the resonance (refined around the maximum),
 * the -3 dB bandwidth, the loss peak below the resonance and the solver
 * statistics, plots/bode.png the Bode plot and plots/loss.png the storage and
 * loss parts (those: frequency_report.c, the loss peak study/loss_peak.c). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/schema.h"
#include "solver/small_signal.h"
#include "solver/transient.h"
#include "study/distribute.h"
#include "scenario/source.h"
#include "study/frequency_impl.h"

/* Fourier samples per cycle (the rectangle rule is exact for harmonics below
 * half of this on a periodic signal). */
enum { SAMPLES_PER_CYCLE = 64 };
/* Cycles before the convergence test may stop a frequency. */
enum { MIN_CYCLES = 3 };
/* Largest contraction per cycle assumed when the remaining transient is
 * extrapolated from the last two cycle-to-cycle changes (1). */
#define MAX_CONTRACTION 0.9
/* At most this fraction of a period per IDA step, so that a cycle is never
 * stepped over at the start (1). */
#define MAX_STEP_PER_PERIOD 0.1
static const char *const bode_columns[] = {HFDEA_BODE_COLUMN_NAMES};
enum { N_BODE = sizeof bode_columns / sizeof bode_columns[0], BODE_METHOD_COLUMN = 1 };
static const char *const bode_units[N_BODE] = {
    "Hz", "", "1", "1", "deg", "1", "deg", "1", "deg", "C", "deg", "N", "deg", "A", "deg",
    "S", "1", "1", "1"};
static const hfdea_table_spec bode_spec = {bode_columns, bode_units, N_BODE, BODE_METHOD_COLUMN};

const char *const hfdea_fr_method_names[N_METHODS] = {"small-signal", "time-domain"};

/* The small-signal outputs of a DAE state y (solver/small_signal.h's o(y)):
 * ctx is the run. */
static int state_outputs(void *ctx, const double *y, double *out) {
  fr_run *r = ctx;
  hfdea_observables o;
  HFDEA_CALL(hfdea_dae_observe_state(r->dae, r->dc, y, &o));
  double e[4];
  hfdea_strains(&r->ref.obs, &o, e);
  out[OUT_AXIAL] = e[0];
  out[OUT_INNER] = e[1];
  out[OUT_OUTER] = e[2];
  out[OUT_CHARGE] = o.charge;
  out[OUT_HOLD] = o.hold_force;
  return HFDEA_OK;
}

/* ---- small-signal ------------------------------------------------------- */

/* The DAE linearized at the operating point (solver/small_signal.c). */
static int small_signal_setup(fr_run *r) {
  const double t0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_dae_create(r->m, r->x0, &r->prm, &r->dae));
  HFDEA_CALL(hfdea_small_signal_create(r->dae, r->x0, r->dc, r->a, N_STATE_OUT, state_outputs,
                                       r, &r->ss));
  r->ss_wall += hfdea_wall_clock() - t0;
  return HFDEA_OK;
}

/* Harmonic 1 (and 2 when o2 != NULL) at ω (rad/s): output phasors, the
 * source current from the charge's. */
int hfdea_fr_small_signal_at(fr_run *r, double omega, double complex o1[N_OUT],
                             double complex o2[N_OUT]) {
  const double t0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_small_signal_at(r->ss, omega, o1, o2));
  o1[OUT_CURRENT] = (I * omega + r->leak) * o1[OUT_CHARGE];
  if (o2) o2[OUT_CURRENT] = (2.0 * I * omega + r->leak) * o2[OUT_CHARGE];
  r->ss_wall += hfdea_wall_clock() - t0;
  return HFDEA_OK;
}

/* |axial strain| of harmonic 1 at frequency f (Hz): the refined searches. */
int hfdea_fr_small_signal_gain(fr_run *r, double f, double *gain) {
  double complex o1[N_OUT];
  HFDEA_CALL(hfdea_fr_small_signal_at(r, HFDEA_TWO_PI * f, o1, NULL));
  *gain = cabs(o1[OUT_AXIAL]);
  return HFDEA_OK;
}

/* ---- time-domain -------------------------------------------------------- */

/* V_s at the operating point, for the linearized DAE. */
static double constant_voltage(void *ctx, double t) {
  (void)t;
  return *(const double *)ctx;
}

/* s: an upper bound of the slowest decay time of the wall's own relaxation
 * (0 for none): a Maxwell branch of time tau creeps, under the weight's
 * force, with the retardation time tau (1 + sum G / mu0) at most; a Debye
 * term relaxes at its tau under voltage control. */
static double slowest_retardation(const hfdea_scenario *s) {
  const hfdea_material *m = &s->material;
  double g = 0.0, tau = 0.0;
  for (int k = 0; k < m->n_branches; k++) {
    g += m->branch[k].shear_modulus;
    tau = fmax(tau, m->branch[k].relaxation_time);
  }
  const double mu0 = hfdea_material_mu0(&m->hyperelastic);
  tau *= mu0 > 0.0 ? 1.0 + g / mu0 : 1.0;
  for (int k = 0; k < m->n_debye; k++) tau = fmax(tau, m->debye[k].relaxation_time);
  return tau;
}

static int time_outputs(hfdea_transient *tr, const hfdea_reference *ref, double out[N_OUT]) {
  hfdea_transient_observables o;
  HFDEA_CALL(hfdea_transient_observe(tr, &o));
  double e[4];
  hfdea_strains(&ref->obs, &o.o, e);
  out[OUT_AXIAL] = e[0];
  out[OUT_INNER] = e[1];
  out[OUT_OUTER] = e[2];
  out[OUT_CHARGE] = o.o.charge;
  out[OUT_HOLD] = o.o.hold_force;
  out[OUT_CURRENT] = o.current;
  return HFDEA_OK;
}

/* The result of one frequency: plain data, so that a rank can send it. */
typedef struct ss_result {
  double complex o1[N_OUT], o2[N_OUT]; /* harmonics 1 and 2 */
} ss_result;

typedef struct td_result {
  double complex h[MAX_HARMONIC][N_OUT]; /* harmonics 1..3 of the last cycle */
  int cycles, converged;
  long steps, residual_evals, jacobian_evals;
  double wall;
} td_result;

/* Run frequency f until the response is periodic (or `cycles` cycles). */
static int time_domain_at(fr_run *r, double f, td_result *res) {
  const double t_wall = hfdea_wall_clock();
  double complex(*h)[N_OUT] = res->h;
  int *converged = &res->converged;
  const int max_cycles = r->s->frequency_response.cycles;
  /* the sine protocol of the transient study: V_s = dc + a sin(2πft) */
  const hfdea_protocol sine = {.type = HFDEA_PROTOCOL_SINE, .dc = r->dc, .amplitude = r->a,
                               .frequency = f, .cycles = max_cycles};
  hfdea_source *src = NULL;
  HFDEA_CALL(hfdea_source_create(&sine, &src));
  hfdea_transient_params prm = r->prm;
  prm.source = hfdea_source_callback;
  prm.source_ctx = src;
  const double T = 1.0 / f;
  const double cap = MAX_STEP_PER_PERIOD * T;
  prm.max_step = prm.max_step > 0.0 ? fmin(prm.max_step, cap) : cap;
  hfdea_transient *tr = NULL;
  const int crc = hfdea_transient_create(r->m, r->x0, 0.0, &prm, &tr);
  if (crc != HFDEA_OK) {
    hfdea_source_free(&src);
    return crc;
  }
  const double tol = r->s->frequency_response.tolerance;
  /* the slowest relaxation's contraction per cycle: the early cycles show
   * only the fast transients (the mass's ringing), so their measured ratio
   * would extrapolate the slow creep away */
  const double tau_slow = slowest_retardation(r->s);
  const double rho_slow = tau_slow > 0.0 ? exp(-T / tau_slow) : 0.0;
  double complex prev[2] = {0}, cur[2];
  double change_prev = -1.0;
  int rc = HFDEA_OK;
  *converged = 0;
  int c = 0;
  for (; c < max_cycles && rc == HFDEA_OK && !*converged; c++) {
    double complex acc[MAX_HARMONIC][N_OUT] = {{0}};
    for (int j = 1; j <= SAMPLES_PER_CYCLE && rc == HFDEA_OK; j++) {
      const double phase = HFDEA_TWO_PI * j / SAMPLES_PER_CYCLE;
      double t_reached, out[N_OUT] = {0};
      rc = hfdea_transient_advance(tr, (c + (double)j / SAMPLES_PER_CYCLE) * T, &t_reached);
      if (rc == HFDEA_OK) rc = time_outputs(tr, &r->ref, out);
      /* z = Σ Im(X_k e^{ikωt}): X_k = (2/M) Σ z (sin kθ + i cos kθ) */
      for (int k = 0; k < MAX_HARMONIC && rc == HFDEA_OK; k++)
        for (int q = 0; q < N_OUT; q++)
          acc[k][q] += out[q] * (sin((k + 1) * phase) + I * cos((k + 1) * phase));
    }
    if (rc != HFDEA_OK) break;
    for (int k = 0; k < MAX_HARMONIC; k++)
      for (int q = 0; q < N_OUT; q++) h[k][q] = acc[k][q] * (2.0 / SAMPLES_PER_CYCLE);
    /* converged when the transient left in the (harmonic 1, 2) axial
     * response, extrapolated from the last two changes, is below tol */
    cur[0] = h[0][OUT_AXIAL];
    cur[1] = h[1][OUT_AXIAL];
    const double size = sqrt(pow(cabs(cur[0]), 2) + pow(cabs(cur[1]), 2));
    const double change = sqrt(pow(cabs(cur[0] - prev[0]), 2) + pow(cabs(cur[1] - prev[1]), 2));
    if (c > 0 && change_prev > 0.0 && c + 1 >= MIN_CYCLES) {
      const double rho = fmax(fmin(change / change_prev, MAX_CONTRACTION), rho_slow);
      const double remaining = change * rho / (1.0 - rho);
      if (remaining <= tol * size) *converged = 1;
    }
    if (c > 0) change_prev = change;
    prev[0] = cur[0];
    prev[1] = cur[1];
  }
  res->cycles = c;
  hfdea_transient_stats st;
  hfdea_transient_get_stats(tr, &st);
  res->steps = st.steps;
  res->residual_evals = st.residual_evals;
  res->jacobian_evals = st.jacobian_evals;
  hfdea_transient_free(&tr);
  hfdea_source_free(&src);
  res->wall = hfdea_wall_clock() - t_wall;
  return rc;
}

/* ---- bode.csv rows ------------------------------------------------------ */

/* Phase in degrees, unwrapped against the previous row of the series. */
double hfdea_fr_unwrapped_phase(double complex z, double *prev, int has_prev) {
  double p = carg(z) * DEG_PER_RAD;
  if (has_prev) p += 360.0 * round((*prev - p) / 360.0);
  *prev = p;
  return p;
}

static int bode_row(fr_run *r, int method, int harmonic, int i, double distortion, int cycles,
                    int converged) {
  fr_series *se = &r->series[method][harmonic - 1];
  double row[N_BODE];
  row[0] = r->freq[i];
  row[1] = 0.0;
  row[2] = harmonic;
  static const int order[N_OUT] = {OUT_AXIAL, OUT_INNER, OUT_OUTER, OUT_CHARGE, OUT_HOLD,
                                   OUT_CURRENT};
  for (int k = 0; k < N_OUT; k++) {
    const double complex z = se->out[order[k]][i];
    row[3 + 2 * k] = cabs(z);
    row[4 + 2 * k] = hfdea_fr_unwrapped_phase(z, &se->phase_prev[order[k]], se->has_prev);
  }
  se->has_prev = 1;
  row[15] = cabs(se->out[OUT_CURRENT][i]) / r->a;
  row[16] = distortion;
  row[17] = cycles;
  row[18] = converged;
  HFDEA_CALL(hfdea_out_table_row(r->bode, row, hfdea_fr_method_names[method]));
  r->bode_rows++;
  return HFDEA_OK;
}

/* Frequency i of a method is done: its console line and the progress bar. */
static void progress(fr_run *r, int method, int i, int cycles) {
  const double complex z = r->series[method][0].out[OUT_AXIAL][i];
  char amp[32], cyc[32] = "";
  if (cycles > 0) snprintf(cyc, sizeof cyc, "  (%d cycles)", cycles);
  hfdea_console_line(r->con, "%s %3d/%d  %10.5g Hz  axial strain amplitude %s  phase %7.2f deg%s",
                     hfdea_fr_method_names[method], i + 1, r->nf, r->freq[i],
                     hfdea_console_percent(amp, sizeof amp, cabs(z)), carg(z) * DEG_PER_RAD, cyc);
  hfdea_console_progress(r->con, (double)(i + 1) / r->nf, 1, "%s: %d / %d frequencies (%.4g Hz)",
                         hfdea_fr_method_names[method], i + 1, r->nf, r->freq[i]);
}

/* The caller asked the run to stop: after frequency i of a method. */
static int check_cancel(fr_run *r, int method, int i) {
  const int rc = hfdea_console_check_cancel(r->con, "after %s frequency %d of %d",
                                            hfdea_fr_method_names[method], i + 1, r->nf);
  if (rc != HFDEA_OK && i + 1 < r->nf) r->event_frequency = r->freq[i + 1];
  return rc;
}

/* Store the result of frequency i and write its bode.csv rows (rank 0). */
static int record_small_signal(fr_run *r, int i, const ss_result *res) {
  for (int k = 0; k < N_OUT; k++) {
    r->series[METHOD_SMALL_SIGNAL][0].out[k][i] = res->o1[k];
    r->series[METHOD_SMALL_SIGNAL][1].out[k][i] = res->o2[k];
  }
  r->done[METHOD_SMALL_SIGNAL] = i + 1;
  HFDEA_CALL(bode_row(r, METHOD_SMALL_SIGNAL, 1, i,
                      cabs(res->o2[OUT_AXIAL]) / cabs(res->o1[OUT_AXIAL]), 0, 1));
  HFDEA_CALL(bode_row(r, METHOD_SMALL_SIGNAL, 2, i, NAN, 0, 1));
  progress(r, METHOD_SMALL_SIGNAL, i, 0);
  return HFDEA_OK;
}

static int record_time_domain(fr_run *r, int i, const td_result *res) {
  for (int k = 0; k < MAX_HARMONIC; k++)
    for (int q = 0; q < N_OUT; q++) r->series[METHOD_TIME_DOMAIN][k].out[q][i] = res->h[k][q];
  const double a1 = cabs(res->h[0][OUT_AXIAL]);
  r->distortion[i] =
      a1 > 0.0 ? hypot(cabs(res->h[1][OUT_AXIAL]), cabs(res->h[2][OUT_AXIAL])) / a1 : INFINITY;
  if (!res->converged) r->td_unconverged++;
  r->td_steps += res->steps;
  r->td_res += res->residual_evals;
  r->td_jac += res->jacobian_evals;
  r->td_cycles += res->cycles;
  r->td_wall += res->wall;
  r->done[METHOD_TIME_DOMAIN] = i + 1;
  for (int k = 1; k <= MAX_HARMONIC; k++)
    HFDEA_CALL(bode_row(r, METHOD_TIME_DOMAIN, k, i, k == 1 ? r->distortion[i] : NAN,
                        res->cycles, res->converged));
  progress(r, METHOD_TIME_DOMAIN, i, res->cycles);
  return HFDEA_OK;
}

/* One frequency of one method, for hfdea_distribute_points. */
typedef struct fr_point_ctx {
  fr_run *r;
  int method;
} fr_point_ctx;

static int frequency_point(void *ctx, int i, void **data, size_t *size) {
  const fr_point_ctx *pc = ctx;
  fr_run *r = pc->r;
  const size_t bytes = pc->method == METHOD_SMALL_SIGNAL ? sizeof(ss_result) : sizeof(td_result);
  void *res = calloc(1, bytes);
  if (!res) HFDEA_ERROR(HFDEA_ERR_MEMORY, "frequency point");
  int rc;
  if (pc->method == METHOD_SMALL_SIGNAL) {
    ss_result *ss = res;
    rc = hfdea_fr_small_signal_at(r, HFDEA_TWO_PI * r->freq[i], ss->o1, ss->o2);
  } else {
    rc = time_domain_at(r, r->freq[i], res);
  }
  *data = res;
  *size = bytes;
  return rc;
}

/* Every frequency of one method.  Serial: frequency by frequency, each row
 * written and flushed as it comes.  Under mpirun: the frequencies shared
 * over the ranks (hfdea_distribute_points), rank 0 writing the gathered
 * rows in frequency order up to the first failure, the same bytes as the
 * serial run (every frequency starts from the same operating point). */
static int run_method(fr_run *r, int method) {
  fr_point_ctx pc = {r, method};
  int rc = HFDEA_OK;
  if (hfdea_distribute_size() == 1) {
    for (int i = 0; i < r->nf && rc == HFDEA_OK; i++) {
      void *data = NULL;
      size_t size = 0;
      rc = frequency_point(&pc, i, &data, &size);
      if (rc == HFDEA_OK)
        rc = method == METHOD_SMALL_SIGNAL ? record_small_signal(r, i, data)
                                           : record_time_domain(r, i, data);
      else r->event_frequency = r->freq[i];
      free(data);
      if (rc == HFDEA_OK) rc = check_cancel(r, method, i);
    }
    return rc;
  }
  hfdea_point_result *res = calloc((size_t)r->nf, sizeof *res);
  if (!res) HFDEA_ERROR(HFDEA_ERR_MEMORY, "frequency results");
  rc = hfdea_distribute_points(r->nf, frequency_point, &pc, res);
  for (int i = 0; i < r->nf && rc == HFDEA_OK && hfdea_distribute_rank() == 0; i++) {
    const hfdea_point_result *p = &res[i];
    if (!p->ran) break; /* after a failure on its rank */
    if (p->status != HFDEA_OK) {
      r->event_frequency = r->freq[i];
      if (p->rank == 0) rc = p->status; /* its trace is this process's */
      else {
        hfdea_error_clear();
        rc = HFDEA_RECORD(p->status,
                              "frequency %.9g Hz (rank %d): %s", r->freq[i], p->rank,
                              p->message);
      }
      break;
    }
    rc = method == METHOD_SMALL_SIGNAL ? record_small_signal(r, i, p->data)
                                       : record_time_domain(r, i, p->data);
  }
  hfdea_point_results_free(res, r->nf);
  free(res);
  return rc;
}

/* ---- the study ------------------------------------------------------------ */

static int operating_point(fr_run *r) {
  HFDEA_CALL(hfdea_equilibrium_create(r->s, &r->eq));
  HFDEA_CALL(hfdea_loaded_reference(r->eq, r->s, &r->ref));
  hfdea_console_reference(r->con, r->s, r->ref.obs.length, r->ref.hanging_mass);
  r->op = r->ref.obs;
  if (r->dc != 0.0) {
    hfdea_path p = {.from = r->ref.control, .to = r->ref.control};
    p.to.voltage = r->dc;
    double s_good, s_bad;
    char why[512] = "";
    int rc = hfdea_follow(r->eq, &p, &r->op, &s_good, &s_bad, why, sizeof why);
    if (rc != HFDEA_OK) {
      snprintf(r->event_message, sizeof r->event_message,
               "no static equilibrium at the dc bias %g V (last converged %g V): %s. Is the "
               "bias beyond pull-in? Try a lower frequency_response.dc.",
               r->dc, s_good * r->dc, why);
      HFDEA_ERROR(rc, "%s", r->event_message);
    }
  }
  r->m = hfdea_equilibrium_model(r->eq);
  r->x0 = malloc(sizeof(double) * (size_t)r->m->n);
  if (!r->x0) HFDEA_ERROR(HFDEA_ERR_MEMORY, "operating point");
  memcpy(r->x0, hfdea_equilibrium_state(r->eq), sizeof(double) * (size_t)r->m->n);
  return HFDEA_OK;
}

static int allocate(fr_run *r) {
  const hfdea_frequency_response *fr = &r->s->frequency_response;
  r->nf = fr->points;
  r->freq = malloc(sizeof(double) * (size_t)r->nf);
  r->distortion = calloc((size_t)r->nf, sizeof(double));
  if (!r->freq || !r->distortion)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "frequency grid");
  for (int i = 0; i < r->nf; i++) {
    const double t = r->nf > 1 ? (double)i / (r->nf - 1) : 0.0;
    r->freq[i] = fr->spacing == HFDEA_SPACING_LOG
                     ? fr->f_from * pow(fr->f_to / fr->f_from, t)
                     : fr->f_from + (fr->f_to - fr->f_from) * t;
  }
  for (int method = 0; method < N_METHODS; method++)
    for (int k = 0; k < MAX_HARMONIC; k++) {
      fr_series *se = &r->series[method][k];
      se->phase_prev = calloc(N_OUT, sizeof(double));
      if (!se->phase_prev) HFDEA_ERROR(HFDEA_ERR_MEMORY, "frequency series");
      for (int q = 0; q < N_OUT; q++)
        if (!(se->out[q] = calloc((size_t)r->nf, sizeof(double complex))))
          HFDEA_ERROR(HFDEA_ERR_MEMORY, "frequency series");
    }
  return HFDEA_OK;
}

static void release(fr_run *r) {
  hfdea_small_signal_free(&r->ss);
  hfdea_dae_free(&r->dae);
  free(r->x0);
  free(r->freq);
  free(r->distortion);
  for (int method = 0; method < N_METHODS; method++)
    for (int k = 0; k < MAX_HARMONIC; k++) {
      free(r->series[method][k].phase_prev);
      for (int q = 0; q < N_OUT; q++) free(r->series[method][k].out[q]);
    }
  hfdea_equilibrium_free(&r->eq);
}

static int run(fr_run *r) {
  const hfdea_scenario *s = r->s;
  const hfdea_frequency_response *fr = &s->frequency_response;
  HFDEA_CALL(hfdea_study_can_run(s, HFDEA_STUDY_FREQUENCY_RESPONSE));
  HFDEA_CALL(allocate(r));
  if (hfdea_rundir_writes(r->rd)) { /* the only rank that writes */
    HFDEA_CALL(hfdea_rundir_table_open(r->rd, HFDEA_FILE_BODE, &bode_spec, HFDEA_TABLE_STREAM,
                                       &r->bode));
  }
  HFDEA_CALL(operating_point(r));
  r->prm = (hfdea_transient_params){
      .control = r->ref.control,
      .rtol = s->solver.rtol,
      .atol = s->solver.atol,
      .max_step = s->solver.max_step,
      .series_resistance = s->electrodes.series_resistance,
      .leakage_rate = r->leak,
      .breakdown_field = s->material.breakdown_field,
      .source = constant_voltage,
      .source_ctx = &r->dc};
  r->prm.control.voltage = r->dc;
  if (fr->method != HFDEA_FR_TIME_DOMAIN) {
    HFDEA_CALL(small_signal_setup(r));
    HFDEA_CALL(run_method(r, METHOD_SMALL_SIGNAL));
  }
  if (fr->method != HFDEA_FR_SMALL_SIGNAL) HFDEA_CALL(run_method(r, METHOD_TIME_DOMAIN));
  return HFDEA_OK;
}

int hfdea_study_frequency(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt) {
  fr_run r = {.s = s, .opt = opt, .rd = rd, .con = con, .first_warning = con->n_warnings};
  r.wall_start = hfdea_wall_clock();
  r.dc = s->frequency_response.dc;
  r.a = s->frequency_response.amplitude;
  r.leak = s->electrodes.leakage_conductivity /
           (HFDEA_EPSILON0 * s->material.relative_permittivity);
  hfdea_console_task(con);
  int rc = run(&r);
  hfdea_console_progress_end(con);
  if (!hfdea_rundir_writes(rd)) { /* rank 0 reports and writes */
    release(&r);
    return rc;
  }
  if (rc == HFDEA_ERR_PHYSICS || rc == HFDEA_ERR_SOLVER || rc == HFDEA_ERR_CANCELLED) {
    /* a physical event or solver failure: the rows so far are kept */
    r.event = rc;
    if (!r.event_message[0]) /* else the operating point's own message */
      snprintf(r.event_message, sizeof r.event_message, "%s", hfdea_error_message());
  }
  const int crc = hfdea_rundir_table_close(rd, &r.bode, HFDEA_OK);
  if (rc == HFDEA_OK) rc = crc;
  r.status = hfdea_status_exit_code(rc);
  fr_summary sm = {.r = &r};
  int frc = HFDEA_OK;
  for (int method = 0; method < N_METHODS && r.eq && frc == HFDEA_OK; method++)
    if (r.done[method] > 0 && (method == METHOD_TIME_DOMAIN || r.ss))
      frc = hfdea_fr_features(&r, method, &sm.ft[method]);
  if (frc == HFDEA_OK && r.eq) frc = hfdea_fr_loss_peaks(&r, &sm);
  if (frc != HFDEA_OK) hfdea_error_clear(); /* features are optional: reported as null */
  if (hfdea_study_plots_wanted(s, rd) && (r.done[0] > 0 || r.done[1] > 0))
    hfdea_study_plot_warn(con, hfdea_fr_plot_bode(&r, &sm));
  int src = HFDEA_OK;
  if (r.eq) src = hfdea_rundir_write(rd, HFDEA_FILE_SUMMARY, hfdea_fr_write_summary, &sm);
  hfdea_fr_summary_lines(&r, &sm);
  release(&r);
  if (rc != HFDEA_OK) return rc;
  HFDEA_CALL(src);
  return HFDEA_OK;
}
