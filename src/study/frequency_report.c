/* The frequency-response study's reduction of its results (see
 * frequency_impl.h): the resonance -- refined around the grid maximum, by a
 * golden-section search of the small-signal gain or a parabola through the
 * time-domain grid -- the -3 dB bandwidth against the static gain and the
 * half-power points, the loss peak of each method (study/loss_peak.h) and
 * plots/loss.png, summary.json, the Bode plot of the axial strain, and the
 * lines of the console's end-of-run summary. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "core/search1d.h"
#include "hfdea/status.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/frequency_impl.h"

/* ---- resonance and bandwidth -------------------------------------------- */

/* The small-signal gain at f (search1d's callback, ctx: the run). */
static int gain_at(void *ctx, double f, double *g) { return hfdea_fr_small_signal_gain(ctx, f, g); }

/* ... and at f = exp(x). */
static int gain_at_log(void *ctx, double x, double *g) {
  return hfdea_fr_small_signal_gain(ctx, exp(x), g);
}

/* Bisection in log f on [lo, hi] for gain(f) = level, gain(lo) - level and
 * gain(hi) - level of opposite signs. */
static int bisect_level(fr_run *r, double lo, double hi, double level, double *f) {
  return hfdea_bisect_geometric(gain_at, r, lo, hi, level, REFINE_REL_TOL, REFINE_MAX_ITER, f);
}

/* First grid index i > 0 where g crosses `level` downward, from above, at or
 * after index `from`; -1 if none. */
static int first_drop(const double *g, int n, int from, double level) {
  for (int i = from + 1; i < n; i++)
    if (g[i - 1] >= level && g[i] < level) return i;
  return -1;
}

/* Log-linear interpolation of the crossing of `level` between grid i-1, i. */
static double interpolate_crossing(const double *f, const double *g, int i, double level) {
  const double t = (log(level) - log(g[i - 1])) / (log(g[i]) - log(g[i - 1]));
  return exp(log(f[i - 1]) + t * (log(f[i]) - log(f[i - 1])));
}

int hfdea_fr_features(fr_run *r, int method, fr_features *ft) {
  memset(ft, 0, sizeof *ft);
  const int n = r->done[method];
  if (n == 0) return HFDEA_OK;
  const fr_series *se = &r->series[method][0];
  double *g = calloc((size_t)n, sizeof(double));
  if (!g) HFDEA_ERROR(HFDEA_ERR_MEMORY, "features");
  int imax = 0;
  for (int i = 0; i < n; i++) {
    g[i] = cabs(se->out[OUT_AXIAL][i]);
    if (g[i] > g[imax]) imax = i;
  }
  const int ss = method == METHOD_SMALL_SIGNAL;
  int rc = HFDEA_OK;
  if (ss) rc = hfdea_fr_small_signal_gain(r, 0.0, &ft->gain_static);
  else ft->gain_static = g[0];
  ft->refinement = ss ? "golden-section search of the small-signal gain"
                      : "parabola through the three grid points around the maximum (log f, "
                        "log gain)";
  if (rc == HFDEA_OK && imax > 0 && imax < n - 1 && g[imax] > ft->gain_static) {
    ft->has_peak = 1;
    double lo = log(r->freq[imax - 1]), hi = log(r->freq[imax + 1]);
    if (ss) {
      /* golden section on log f: the bracket holds the grid maximum */
      double x_peak = 0.5 * (lo + hi);
      rc = hfdea_golden_max(gain_at_log, r, lo, hi, REFINE_REL_TOL, REFINE_MAX_ITER, &x_peak);
      ft->f_peak = exp(x_peak);
      double complex o1[N_OUT];
      if (rc == HFDEA_OK) rc = hfdea_fr_small_signal_at(r, HFDEA_TWO_PI * ft->f_peak, o1, NULL);
      if (rc == HFDEA_OK) {
        ft->gain_peak = cabs(o1[OUT_AXIAL]);
        ft->phase_peak_deg = carg(o1[OUT_AXIAL]) * DEG_PER_RAD;
      }
    } else {
      const double x0 = lo, x1 = log(r->freq[imax]), x2 = hi;
      const double y0 = log(g[imax - 1]), y1 = log(g[imax]), y2 = log(g[imax + 1]);
      const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
      const double curv = (d12 - d01) / (x2 - x0); /* y = y1 + d (x-x1) + curv (x-x0)(x-x1) */
      const double xp = 0.5 * (x0 + x1) - d01 / (2.0 * curv);
      const double yp = y0 + d01 * (xp - x0) + curv * (xp - x0) * (xp - x1);
      ft->f_peak = exp(xp);
      ft->gain_peak = exp(yp);
      ft->phase_peak_deg = carg(se->out[OUT_AXIAL][imax]) * DEG_PER_RAD;
    }
  }
  /* -3 dB bandwidth against the quasi-static gain */
  const double level = HALF_POWER * ft->gain_static;
  const int i3 = rc == HFDEA_OK ? first_drop(g, n, ft->has_peak ? imax : 0, level) : -1;
  if (i3 > 0) {
    ft->has_bandwidth = 1;
    if (ss) rc = bisect_level(r, r->freq[i3 - 1], r->freq[i3], level, &ft->bandwidth);
    else ft->bandwidth = interpolate_crossing(r->freq, g, i3, level);
  }
  /* half-power points of the resonance peak (small-signal only): bracketed
   * by the refined peak and the nearest grid point on each side below the
   * half-power level (a sharp peak can leave every grid point below it) */
  if (rc == HFDEA_OK && ss && ft->has_peak) {
    const double half = HALF_POWER * ft->gain_peak;
    int lo_i = -1, hi_i = -1; /* the last such point below, the first above */
    for (int i = 0; i < n; i++) {
      if (g[i] >= half) continue;
      if (r->freq[i] < ft->f_peak) lo_i = i;
      else if (hi_i < 0) hi_i = i;
    }
    if (lo_i >= 0 && hi_i >= 0) {
      ft->has_width = 1;
      rc = bisect_level(r, r->freq[lo_i], ft->f_peak, half, &ft->f_half_lo);
      if (rc == HFDEA_OK) rc = bisect_level(r, ft->f_peak, r->freq[hi_i], half, &ft->f_half_hi);
    }
  }
  free(g);
  return rc;
}

/* ---- loss peak (loss_peak.c) ---------------------------------------------- */

/* The small-signal axial-strain phasor at f: the loss peak's refinement. */
static int axial_phasor(void *ctx, double f, double complex *z) {
  double complex o1[N_OUT];
  HFDEA_CALL(hfdea_fr_small_signal_at(ctx, HFDEA_TWO_PI * f, o1, NULL));
  *z = o1[OUT_AXIAL];
  return HFDEA_OK;
}

int hfdea_fr_loss_peaks(fr_run *r, fr_summary *sm) {
  const double forcing = r->dc * r->a;
  int plotted = 0;
  for (int method = 0; method < N_METHODS; method++) {
    const int n = r->done[method], ss = method == METHOD_SMALL_SIGNAL;
    if (n == 0 || (ss && !r->ss)) continue;
    const double complex *z = r->series[method][0].out[OUT_AXIAL];
    const fr_features *ft = &sm->ft[method];
    HFDEA_CALL(hfdea_loss_peak_find(n, r->freq, z, forcing, ft->has_peak ? ft->f_peak : 0.0,
                                    ss ? axial_phasor : NULL, r, &sm->lp[method]));
    /* plots/loss.png of the small-signal peak, else the time-domain one */
    if (!r->s->output.plots || plotted) continue;
    char title[256];
    snprintf(title, sizeof title, "%s: storage and loss (%s, %g V + %g V)", r->s->name,
             hfdea_fr_method_names[method], r->dc, r->a);
    hfdea_study_plot_warn(r->con, hfdea_plot_loss(r->rd, title, n, r->freq, z, forcing,
                                                  &sm->lp[method]));
    plotted = 1;
  }
  return HFDEA_OK;
}

/* ---- summary.json --------------------------------------------------------- */

static void json_maybe(hfdea_json *j, const char *key, int has, double v) {
  hfdea_json_key(j, key);
  if (has) hfdea_json_number(j, v);
  else hfdea_json_null(j);
}

static void write_features(hfdea_json *j, const fr_features *ft) {
  json_maybe(j, "static_amplitude_axial_strain", 1, ft->gain_static);
  json_maybe(j, "resonance_frequency_Hz", ft->has_peak, ft->f_peak);
  json_maybe(j, "resonance_amplitude_axial_strain", ft->has_peak, ft->gain_peak);
  json_maybe(j, "resonance_phase_deg", ft->has_peak, ft->phase_peak_deg);
  json_maybe(j, "resonance_gain", ft->has_peak,
             ft->gain_static > 0.0 ? ft->gain_peak / ft->gain_static : NAN);
  hfdea_json_key(j, "resonance_refinement");
  hfdea_json_string(j, ft->refinement ? ft->refinement : "");
  json_maybe(j, "bandwidth_3dB_Hz", ft->has_bandwidth, ft->bandwidth);
}

static void write_agreement(hfdea_json *j, const fr_run *r) {
  const int n = r->done[METHOD_TIME_DOMAIN] < r->done[METHOD_SMALL_SIGNAL]
                    ? r->done[METHOD_TIME_DOMAIN] : r->done[METHOD_SMALL_SIGNAL];
  double amp = 0.0, ph = 0.0, f_amp = 0.0, f_ph = 0.0;
  for (int i = 0; i < n; i++) {
    const double complex zs = r->series[METHOD_SMALL_SIGNAL][0].out[OUT_AXIAL][i];
    const double complex zt = r->series[METHOD_TIME_DOMAIN][0].out[OUT_AXIAL][i];
    const double da = fabs(cabs(zt) / cabs(zs) - 1.0), dp = fabs(carg(zt / zs)) * DEG_PER_RAD;
    if (da > amp) {
      amp = da;
      f_amp = r->freq[i];
    }
    if (dp > ph) {
      ph = dp;
      f_ph = r->freq[i];
    }
  }
  hfdea_json_key(j, "agreement");
  hfdea_json_object(j);
  hfdea_json_key(j, "frequencies");
  hfdea_json_integer(j, n);
  hfdea_json_key(j, "max_amplitude_rel_diff");
  hfdea_json_number(j, amp);
  hfdea_json_key(j, "at_Hz");
  hfdea_json_number(j, f_amp);
  hfdea_json_key(j, "max_phase_diff_deg");
  hfdea_json_number(j, ph);
  hfdea_json_key(j, "phase_at_Hz");
  hfdea_json_number(j, f_ph);
  hfdea_json_close_object(j);
}

/* summary.json's small-signal block after its features: half-power
 * points, quality factor, the phasor solver's statistics. */
static void write_small_signal(hfdea_json *j, const fr_summary *sm, int method) {
  const fr_run *r = sm->r;
  const fr_features *ft = &sm->ft[method];
  json_maybe(j, "half_power_low_Hz", ft->has_width, ft->f_half_lo);
  json_maybe(j, "half_power_high_Hz", ft->has_width, ft->f_half_hi);
  json_maybe(j, "quality_factor", ft->has_width,
             ft->f_peak / (ft->f_half_hi - ft->f_half_lo));
  hfdea_json_key(j, "solver");
  hfdea_json_object(j);
  hfdea_json_key(j, "linear_solver");
  hfdea_json_string(j, "KLU complex (klu_zl), one symbolic analysis");
  if (r->ss) {
    hfdea_harmonic_stats st;
    hfdea_small_signal_stats(r->ss, &st);
    hfdea_json_key(j, "state_size");
    hfdea_json_integer(j, st.n);
    hfdea_json_key(j, "jacobian_nonzeros");
    hfdea_json_integer(j, st.nnz);
    hfdea_json_key(j, "symbolic_analyses");
    hfdea_json_integer(j, st.analyses);
    hfdea_json_key(j, "factorizations");
    hfdea_json_integer(j, st.factorizations);
    hfdea_json_key(j, "solves");
    hfdea_json_integer(j, st.solves);
    hfdea_json_key(j, "factor_nonzeros");
    hfdea_json_integer(j, st.factor_nnz);
    hfdea_json_key(j, "btf_blocks");
    hfdea_json_integer(j, st.blocks);
    hfdea_json_key(j, "last_rcond");
    hfdea_json_number(j, st.rcond);
    hfdea_json_key(j, "factor_seconds");
    hfdea_json_number(j, st.factor_seconds);
    hfdea_json_key(j, "solve_seconds");
    hfdea_json_number(j, st.solve_seconds);
  }
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, r->ss_wall);
  hfdea_json_close_object(j);
}

/* summary.json's time-domain block after its features: the periodicity
 * settings, cycles, distortion and the integrator's statistics. */
static void write_time_domain(hfdea_json *j, const fr_run *r, int method) {
  const hfdea_frequency_response *fr = &r->s->frequency_response;
  hfdea_json_key(j, "tolerance");
  hfdea_json_number(j, fr->tolerance);
  hfdea_json_key(j, "max_cycles");
  hfdea_json_integer(j, fr->cycles);
  hfdea_json_key(j, "cycles_total");
  hfdea_json_integer(j, r->td_cycles);
  hfdea_json_key(j, "frequencies_not_periodic");
  hfdea_json_integer(j, r->td_unconverged);
  double thd = 0.0;
  for (int i = 0; i < r->done[method]; i++) thd = fmax(thd, r->distortion[i]);
  hfdea_json_key(j, "max_distortion");
  hfdea_json_number(j, thd);
  hfdea_json_key(j, "solver");
  hfdea_json_object(j);
  hfdea_json_key(j, "integrator");
  hfdea_json_string(j, "IDA (variable-order BDF) with KLU");
  hfdea_json_key(j, "steps");
  hfdea_json_integer(j, r->td_steps);
  hfdea_json_key(j, "residual_evaluations");
  hfdea_json_integer(j, r->td_res);
  hfdea_json_key(j, "jacobian_evaluations");
  hfdea_json_integer(j, r->td_jac);
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, r->td_wall);
  hfdea_json_close_object(j);
}

int hfdea_fr_write_summary(FILE *f, void *ctx) {
  fr_summary *sm = ctx;
  fr_run *r = sm->r;
  const hfdea_frequency_response *fr = &r->s->frequency_response;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_summary_common(&j, r->s, &r->ref, r->status);
  hfdea_json_key(&j, "frequency_response");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "dc_V");
  hfdea_json_number(&j, r->dc);
  hfdea_json_key(&j, "amplitude_V");
  hfdea_json_number(&j, r->a);
  hfdea_json_key(&j, "operating_point");
  hfdea_json_object(&j);
  double e[4];
  hfdea_strains(&r->ref.obs, &r->op, e);
  static const char *const strain_names[4] = {HFDEA_STRAIN_COLUMN_NAMES};
  for (int k = 0; k < 4; k++) {
    hfdea_json_key(&j, strain_names[k]);
    hfdea_json_number(&j, e[k]);
  }
  hfdea_json_key(&j, "charge_C");
  hfdea_json_number(&j, r->op.charge);
  hfdea_json_key(&j, "max_field_V_m");
  hfdea_json_number(&j, r->op.max_field);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "frequencies");
  hfdea_json_integer(&j, r->nf);
  for (int method = 0; method < N_METHODS; method++) {
    if (!(fr->method == HFDEA_FR_BOTH ||
          (method == METHOD_SMALL_SIGNAL) == (fr->method == HFDEA_FR_SMALL_SIGNAL)))
      continue;
    hfdea_json_key(&j, method == METHOD_SMALL_SIGNAL ? "small_signal" : "time_domain");
    hfdea_json_object(&j);
    hfdea_json_key(&j, "frequencies_done");
    hfdea_json_integer(&j, r->done[method]);
    write_features(&j, &sm->ft[method]);
    hfdea_loss_peak_json(&j, &sm->lp[method]);
    if (method == METHOD_SMALL_SIGNAL) write_small_signal(&j, sm, method);
    else write_time_domain(&j, r, method);
    hfdea_json_close_object(&j);
  }
  if (fr->method == HFDEA_FR_BOTH) write_agreement(&j, r);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "rows");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "bode");
  hfdea_json_integer(&j, r->bode_rows);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "wall_seconds");
  hfdea_json_number(&j, hfdea_wall_clock() - r->wall_start);
  hfdea_json_key(&j, "events");
  hfdea_json_array(&j);
  if (r->event) {
    hfdea_json_object(&j);
    hfdea_json_key(&j, "type");
    hfdea_json_string(&j, hfdea_fr_event_type(r));
    hfdea_json_key(&j, "frequency_Hz"); /* null: at the operating point */
    if (r->event_frequency > 0.0) hfdea_json_number(&j, r->event_frequency);
    else hfdea_json_null(&j);
    hfdea_json_key(&j, "message");
    hfdea_json_string(&j, r->event_message);
    hfdea_json_close_object(&j);
  }
  hfdea_json_close_array(&j);
  hfdea_console_json_warnings(&j, r->con, r->first_warning);
  int rc = hfdea_summary_scenario(&j, r->s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* ---- Bode plot ------------------------------------------------------------ */

/* What the plot marks: the features of the small-signal sweep, else of the
 * time-domain one. */
static hfdea_plot_bode_features bode_features(const fr_run *r, const fr_summary *sm) {
  const fr_features *f = &sm->ft[r->done[METHOD_SMALL_SIGNAL] > 0 ? METHOD_SMALL_SIGNAL
                                                                  : METHOD_TIME_DOMAIN];
  return (hfdea_plot_bode_features){
      .resonance_Hz = f->has_peak ? f->f_peak : 0.0,
      .quality_factor = f->has_width ? f->f_peak / (f->f_half_hi - f->f_half_lo) : 0.0,
      .bandwidth_Hz = f->has_bandwidth ? f->bandwidth : 0.0,
      .static_amplitude = f->gain_static,
      .note = "2f: at twice the drive frequency (the Maxwell stress goes as V²)"};
}

int hfdea_fr_plot_bode(fr_run *r, const fr_summary *sm) {
  hfdea_plot_bode_series ser[2 * N_METHODS];
  double *buf = malloc(sizeof(double) * 2 * 2 * N_METHODS * (size_t)r->nf);
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "Bode plot");
  static const char *const labels[N_METHODS][2] = {
      {"small-signal, f", "small-signal, 2f (V²)"}, {"time-domain, f", "time-domain, 2f (V²)"}};
  int ns = 0;
  for (int method = 0; method < N_METHODS; method++)
    for (int hk = 0; hk < 2; hk++) {
      const int n = r->done[method];
      if (n == 0) continue;
      double *amp = buf + (size_t)ns * 2 * r->nf, *ph = amp + r->nf;
      int m = 0;
      double prev = 0.0;
      for (int i = 0; i < n; i++) {
        const double complex z = r->series[method][hk].out[OUT_AXIAL][i];
        if (!(cabs(z) > 0.0)) continue; /* a log axis cannot show 0 */
        amp[m] = cabs(z);
        ph[m] = hfdea_fr_unwrapped_phase(z, &prev, m > 0);
        m++;
      }
      if (m == 0) continue;
      ser[ns] = (hfdea_plot_bode_series){.n = m, .frequency_Hz = NULL, .amplitude = amp,
                                         .phase_deg = ph, .label = labels[method][hk],
                                         .style = method == METHOD_SMALL_SIGNAL
                                                      ? HFDEA_PLOT_LINE
                                                      : HFDEA_PLOT_POINTS};
      ns++;
    }
  /* frequencies of the kept points of each series */
  double *fq = malloc(sizeof(double) * (size_t)(ns ? ns : 1) * (size_t)r->nf);
  int rc = fq ? HFDEA_OK : HFDEA_RECORD(HFDEA_ERR_MEMORY, "plot");
  if (rc == HFDEA_OK) {
    int s_i = 0;
    for (int method = 0; method < N_METHODS; method++)
      for (int hk = 0; hk < 2; hk++) {
        const int n = r->done[method];
        if (n == 0) continue;
        int m = 0;
        for (int i = 0; i < n; i++)
          if (cabs(r->series[method][hk].out[OUT_AXIAL][i]) > 0.0)
            fq[(size_t)s_i * r->nf + m++] = r->freq[i];
        if (m == 0) continue;
        ser[s_i].frequency_Hz = fq + (size_t)s_i * r->nf;
        s_i++;
      }
    char path[HFDEA_PATH_LEN + 32], title[256];
    snprintf(title, sizeof title, "Axial strain response: %g V dc + %g V ac", r->dc, r->a);
    if (ns > 0) {
      rc = hfdea_study_plot_begin(r->rd, HFDEA_PLOT_BODE, path, sizeof path);
      const hfdea_plot_bode_features marks = bode_features(r, sm);
      if (rc == HFDEA_OK) rc = hfdea_plot_bode(title, ser, ns, &marks, path);
      rc = hfdea_study_plot_commit(r->rd, HFDEA_PLOT_BODE, rc);
    }
  }
  free(fq);
  free(buf);
  return rc;
}

/* The console's summary: the operating point and the resonance. */
void hfdea_fr_summary_lines(fr_run *r, const fr_summary *sm) {
  hfdea_run_summary *m = &r->con->summary;
  if (r->eq) {
    double e[4];
    hfdea_strains(&r->ref.obs, &r->op, e);
    hfdea_console_final(r->con, NAN, r->dc, e);
  }
  const int method = r->s->frequency_response.method == HFDEA_FR_TIME_DOMAIN
                         ? METHOD_TIME_DOMAIN : METHOD_SMALL_SIGNAL;
  const fr_features *ft = &sm->ft[method];
  if (r->done[method] == 0)
    m->note[0] = '\0';
  else if (ft->has_peak)
    snprintf(m->note, sizeof m->note, "resonance         %.6g Hz (%s), gain %.4g over the static "
             "gain", ft->f_peak, hfdea_fr_method_names[method], ft->gain_peak / ft->gain_static);
  else
    snprintf(m->note, sizeof m->note, "resonance         none in %.6g .. %.6g Hz (%s)",
             r->nf ? r->freq[0] : 0.0, r->nf ? r->freq[r->nf - 1] : 0.0, hfdea_fr_method_names[method]);
  if (r->event) hfdea_console_event(r->con, hfdea_fr_event_type(r), r->event_message);
}

const char *hfdea_fr_event_type(const fr_run *r) {
  return r->event == HFDEA_ERR_PHYSICS     ? HFDEA_EVENT_PHYSICAL
         : r->event == HFDEA_ERR_CANCELLED ? HFDEA_EVENT_CANCELLED
                                           : HFDEA_EVENT_SOLVER;
}
