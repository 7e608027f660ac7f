/* Small-signal against time-domain at small amplitude (1 kV bias, 10 V
 * sine) on the long-fiber fiber I with a damped hanging mass (ζ ≈ 0.2), over
 * a band across the resonance and at the resonance itself (the frequency the
 * small-signal run refined): harmonic 1 of every output (axial, inner and
 * outer radial strain, charge, current) within 1 % in amplitude and 1° in
 * phase, and harmonic 2 (the small-signal second-order response) within 1 %
 * and 1° too.  Also the summary's `agreement` block says the same.  With a
 * series resistance (an RC circuit) too, and there the admittance tends to
 * 1/R_s at high frequency.  Then
 * the axisymmetric FEM model on a coarse mesh, below, near and above the
 * resonance (harmonic 1 within 1 % and 1°; harmonic 2 within 5 % and 5°,
 * the time-domain run's accuracy at rtol 1e-7).  With the paper's slow
 * Maxwell branches (1 s, 10 s) at 2 Hz a time-domain row that says it
 * converged is within 3 tolerances of the small-signal one (it stopped
 * after 3 cycles at 4.6 tolerances when the periodicity test ignored them). */
#include "check.h"
#include "frequency/fr_common.h"
#include "workdir.h"

static const char *const names[FR_QUANTITIES] = {"axial", "inner", "outer", "charge", "hold",
                                                 "current"};

/* Compare both methods on every frequency of a run; returns the worst
 * amplitude (relative) and phase (deg) differences of harmonic h. */
static void compare(const fr_table *t, int harmonic, double *amp, double *phase) {
  *amp = *phase = 0.0;
  for (int i = 0;; i++) {
    const fr_row *s = fr_find(t, 0, harmonic, i), *d = fr_find(t, 1, harmonic, i);
    if (!s || !d) break;
    CHECK(s->f == d->f);
    CHECK(d->converged == 1);
    for (int q = 0; q < FR_QUANTITIES; q++) {
      if (q == FR_HOLD) continue; /* the mass hangs free: no held force */
      const double da = fabs(d->amp[q] / s->amp[q] - 1.0);
      const double dp = fabs(fr_phase_diff(d->phase[q], s->phase[q]));
      printf("  f %8.4f Hz  h%d %-7s  amp %.6e vs %.6e (%.1e)  phase %9.3f vs %9.3f deg "
             "(%.1e)  %d cycles\n",
             s->f, harmonic, names[q], s->amp[q], d->amp[q], da, s->phase[q], d->phase[q], dp,
             d->cycles);
      *amp = fmax(*amp, da);
      *phase = fmax(*phase, dp);
    }
  }
}

/* A converged time-domain row against the small-signal one, in units of the
 * periodicity tolerance (measured 0.99 of it with the slow branches: the worst output). */
#define SLOW_AGREE_TOLERANCES 3.0

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const char *dir = "."; /* the work directory (tests/workdir.h) */
  char band[4096], peak[4096];
  snprintf(band, sizeof band, "%s/agree-band", dir);
  snprintf(peak, sizeof peak, "%s/agree-peak", dir);
  CHECK(fr_run(FR_BASE, NULL, 0, band, NULL) == HFDEA_OK);
  static fr_table t;
  CHECK(fr_read_bode(band, &t) == 0);
  CHECK(t.n == 6 * (2 + 3)); /* 6 frequencies: 2 small-signal + 3 time-domain harmonics */
  double a1, p1, a2, p2;
  compare(&t, 1, &a1, &p1);
  compare(&t, 2, &a2, &p2);
  printf("band 2-30 Hz: harmonic 1 worst %.2e in amplitude, %.2e deg; harmonic 2 %.2e, %.2e "
         "deg\n", a1, p1, a2, p2);
  CHECK(a1 < 0.01 && p1 < 1.0);
  CHECK(a2 < 0.01 && p2 < 1.0);
  CHECK(fr_summary(band, "frequency_response.agreement.max_amplitude_rel_diff") < 0.01);
  CHECK(fr_summary(band, "frequency_response.agreement.max_phase_diff_deg") < 1.0);

  /* at the resonance the small-signal run found */
  const double fr = fr_summary(band, "frequency_response.small_signal.resonance_frequency_Hz");
  printf("small-signal resonance %.6f Hz (time-domain grid estimate %.6f Hz)\n", fr,
         fr_summary(band, "frequency_response.time_domain.resonance_frequency_Hz"));
  CHECK(fr > 5.0 && fr < 12.0);
  char f_text[64], f2_text[64];
  snprintf(f_text, sizeof f_text, "%.17g Hz", fr);
  snprintf(f2_text, sizeof f2_text, "%.17g Hz", fr * (1.0 + 1e-9));
  const hfdea_override at_peak[] = {{"frequency_response.frequencies.points", "1"},
                                    {"frequency_response.frequencies.from", f_text},
                                    {"frequency_response.frequencies.to", f2_text}};
  CHECK(fr_run(FR_BASE, at_peak, 3, peak, NULL) == HFDEA_OK);
  CHECK(fr_read_bode(peak, &t) == 0);
  compare(&t, 1, &a1, &p1);
  compare(&t, 2, &a2, &p2);
  printf("at resonance: harmonic 1 %.2e in amplitude, %.2e deg; harmonic 2 %.2e, %.2e deg\n",
         a1, p1, a2, p2);
  CHECK(a1 < 0.01 && p1 < 1.0);
  CHECK(a2 < 0.01 && p2 < 1.0);
  /* the peak is a true maximum: the phase passes near -90° there */
  const fr_row *s = fr_find(&t, 0, 1, 0);
  CHECK(s && s->phase[FR_AXIAL] < -60.0 && s->phase[FR_AXIAL] > -90.0);

  /* a series resistance (the charge is a state, V_s enters through the RC
   * row): R_s C ≈ 0.14 s, so the current rolls over to V̂/R_s at high
   * frequency, in phase with the voltage */
  char rc_dir[4096];
  snprintf(rc_dir, sizeof rc_dir, "%s/agree-rc", dir);
  /* periodic to 1e-5: at 100 Hz the axial response is so small that 1e-6
   * lies at the noise of IDA's rtol 1e-8 (whether 300 cycles reach it
   * changed with a 1e-14 relative change of the operating point) */
  const hfdea_override series[] = {{"electrodes.series_resistance", "2e10 ohm"},
                                   {"frequency_response.frequencies.to", "100 Hz"},
                                   {"frequency_response.frequencies.points", "4"},
                                   {"frequency_response.tolerance", "1e-5"}};
  CHECK(fr_run(FR_BASE, series, 4, rc_dir, NULL) == HFDEA_OK);
  CHECK(fr_read_bode(rc_dir, &t) == 0);
  compare(&t, 1, &a1, &p1);
  const fr_row *top = fr_find(&t, 0, 1, 3);
  printf("series resistance: harmonic 1 %.2e in amplitude, %.2e deg; at %.0f Hz the "
         "admittance is %.6e S against 1/R_s = %.6e S, current phase %.3f deg\n",
         a1, p1, top ? top->f : 0.0, top ? top->admittance : 0.0, 1.0 / 2e10,
         top ? top->phase[FR_CURRENT] : 0.0);
  CHECK(a1 < 0.01 && p1 < 1.0);
  CHECK(top && fabs(top->admittance * 2e10 - 1.0) < 0.01 && fabs(top->phase[FR_CURRENT]) < 1.0);

  /* the axisymmetric FEM model (2 x 4 Q2 elements): below, at and above the
   * resonance */
  char fem[4096], f3[64];
  snprintf(fem, sizeof fem, "%s/agree-fem", dir);
  snprintf(f3, sizeof f3, "%.17g Hz", 3.0 * fr);
  const hfdea_override axisym[] = {{"model", "axisymmetric"},
                                   {"mesh.radial_elements", "2"},
                                   {"mesh.axial_elements", "4"},
                                   {"solver.rtol", "1e-7"},
                                   {"frequency_response.tolerance", "1e-5"},
                                   {"frequency_response.frequencies.points", "3"},
                                   {"frequency_response.frequencies.from", "3 Hz"},
                                   {"frequency_response.frequencies.to", f3}};
  CHECK(fr_run(FR_BASE, axisym, 8, fem, NULL) == HFDEA_OK);
  CHECK(fr_read_bode(fem, &t) == 0);
  compare(&t, 1, &a1, &p1);
  compare(&t, 2, &a2, &p2);
  printf("axisymmetric 3 Hz .. 3 f_r: harmonic 1 %.2e in amplitude, %.2e deg; harmonic 2 %.2e, "
         "%.2e deg\n", a1, p1, a2, p2);
  CHECK(a1 < 0.01 && p1 < 1.0);
  /* harmonic 2 at 3 f_r is 6e-4 of harmonic 1 and 2e-6 of the static
   * strain, about what IDA resolves at rtol 1e-7: a looser bound */
  CHECK(a2 < 0.05 && p2 < 5.0);

  /* the paper's slow branches (1 s, 10 s) at 2 Hz: the first cycles show
   * only the mass's fast ringing, so a periodicity test that extrapolates
   * from them stopped after 3 cycles, "converged" 4.6e-4 from the answer at
   * a tolerance of 1e-4.  A time-domain row that says converged must be
   * within a few tolerances of the small-signal one. */
  char slow[4096];
  snprintf(slow, sizeof slow, "%s/agree-slow", dir);
  const hfdea_override branches[] = {
      {"material.viscoelastic", "[{shear_modulus: 24.5 kPa, relaxation_time: 1 s}, "
                                "{shear_modulus: 8.2 kPa, relaxation_time: 10 s}]"},
      {"solver.rtol", "1e-6"},
      {"frequency_response.amplitude", "5 V"},
      {"frequency_response.tolerance", "1e-4"},
      {"frequency_response.cycles", "20"},
      {"frequency_response.frequencies.points", "1"},
      {"frequency_response.frequencies.from", "2 Hz"},
      {"frequency_response.frequencies.to", "20 Hz"}};
  CHECK(fr_run(FR_BASE, branches, 8, slow, NULL) == HFDEA_OK);
  CHECK(fr_read_bode(slow, &t) == 0);
  compare(&t, 1, &a1, &p1);
  const fr_row *td = fr_find(&t, 1, 1, 0);
  printf("slow branches at 2 Hz: %d cycles, converged %d, harmonic 1 %.2e in amplitude\n",
         td ? td->cycles : -1, td ? td->converged : -1, a1);
  CHECK(td && (!td->converged || a1 <= SLOW_AGREE_TOLERANCES * 1e-4));
  CHECK_DONE();
}
