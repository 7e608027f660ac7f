/* Tolerance convergence of the IDA integration: the free oscillation of the
 * hanging mass after a voltage jump (long-fiber, elastic, no drag: the phase
 * error accumulates, the hardest case for the error control) is integrated
 * with rtol = 1e-4 .. 1e-9 (atol = 1e-3 rtol per unit natural scale) and
 * compared with a reference at rtol = 1e-10 (atol 1e-12: an atol near
 * 1e-13 or below asks for more than the residual's round-off allows and IDA
 * stalls with tiny steps).  Errors are of the length, relative to the static
 * change, sampled every T/20 over four periods T.  The error at the fixed
 * time t* = 3.3 T must fall at least 10x from rtol 1e-4 to 1e-6; the rms and
 * the max over the window at least 10x per 100x in rtol on average (the
 * least-squares slope of log error against log rtol over 1e-4 .. 1e-9 is at
 * least 1/2: pairwise ratios are erratic, 5x..290x per 100x, because the
 * error's phase and the step-size history vary with rtol), the rms never
 * growing by more than 2x from one rtol to the next (a round-off change of
 * the initial state once turned rms 6.5e-6 at 1e-6 into 7.3e-6 at 1e-7),
 * and the run at 1e-4 must already be a fair answer (error < 5 % of the
 * step). */
#include "check.h"
#include "fixtures.h"
#include "tr_common.h"
#include "workdir.h"

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double w0 = hfdea_wall_clock();
  hfdea_scenario s;
  fixture_long_fiber1(&s);
  s.load.hanging_mass = 1.0e-5;
  const double V1 = 200.0;
  hfdea_equilibrium *eq = NULL, *eq1 = NULL;
  hfdea_reference ref, ref1;
  hfdea_observables o, o1;
  CHECK(tr_static(&s, V1, &eq1, &ref1, &o1) == HFDEA_OK);
  double k = 0.0;
  CHECK(tr_axial_stiffness(eq1, ref1.hanging_mass, V1, o1.length, 1e-5, &k) == HFDEA_OK);
  const double T = 2.0 * TR_PI * sqrt((ref1.hanging_mass + tr_wall_mass(&s) / 3.0) / k);
  const double dl = o1.length - ref1.obs.length;
  hfdea_equilibrium_free(&eq1);
  CHECK(tr_static(&s, 0.0, &eq, &ref, &o) == HFDEA_OK);

  const double t_star = 3.3 * T, t_end = 4.0 * T, dt = 0.05 * T;
  const int i_star = 66 + 1; /* samples: pre-jump row, then k dt, k = 0.. */
  const tr_step st = {.V0 = 0.0, .V1 = V1, .rise = 0.0};
  tr_history href;
  CHECK(tr_run_step(eq, &ref.control, &st, 1e-10, 1e-12, 0.0, t_end, dt, &href) == HFDEA_OK);
  CHECK(fabs(href.t[i_star] - t_star) < 1e-9 * T);
  printf("period %.6e s, static change %.4e m; reference rtol 1e-10: %ld steps\n", T, dl,
         href.stats.steps);
  const double rtols[] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  enum { NR = sizeof rtols / sizeof rtols[0] };
  double err[NR], err_max[NR], err_rms[NR];
  for (int r = 0; r < NR; r++) {
    tr_history h;
    CHECK(tr_run_step(eq, &ref.control, &st, rtols[r], 1e-3 * rtols[r], 0.0, t_end, dt, &h) ==
          HFDEA_OK);
    CHECK(h.n == href.n);
    err[r] = fabs(h.length[i_star] - href.length[i_star]) / fabs(dl);
    err_max[r] = 0.0;
    double ss = 0.0;
    for (int i = 0; i < h.n && i < href.n; i++) {
      const double e = fabs(h.length[i] - href.length[i]) / fabs(dl);
      err_max[r] = fmax(err_max[r], e);
      ss += e * e;
    }
    err_rms[r] = sqrt(ss / href.n);
    if (getenv("TR_VERBOSE"))
      for (int i = 0; i < h.n && i < href.n; i++)
        printf("    t/T %.2f err %.3e\n", h.t[i] / T, (h.length[i] - href.length[i]) / fabs(dl));
    printf("rtol %.0e: error at t* %.3e, max over [0, 4T] %.3e, rms %.3e (of the static "
           "change); %ld steps, %.3f s\n",
           rtols[r], err[r], err_max[r], err_rms[r], h.stats.steps, h.wall_seconds);
    tr_history_free(&h);
  }
  /* least-squares slopes of log error against log rtol */
  double sx = 0, sy_rms = 0, sy_max = 0, sxx = 0, sxy_rms = 0, sxy_max = 0;
  for (int r = 0; r < NR; r++) {
    const double x = log10(rtols[r]);
    sx += x;
    sxx += x * x;
    sy_rms += log10(err_rms[r]);
    sy_max += log10(err_max[r]);
    sxy_rms += x * log10(err_rms[r]);
    sxy_max += x * log10(err_max[r]);
  }
  const double slope_rms = (NR * sxy_rms - sx * sy_rms) / (NR * sxx - sx * sx);
  const double slope_max = (NR * sxy_max - sx * sy_max) / (NR * sxx - sx * sx);
  printf("error ratio 1e-4/1e-6: %.1f at t*, %.1f max, %.1f rms; fitted slope of log error "
         "against log rtol: rms %.3f, max %.3f (1/2 = 10x per 100x)\n",
         err[0] / err[2], err_max[0] / err_max[2], err_rms[0] / err_rms[2], slope_rms,
         slope_max);
  CHECK(err[0] < 5e-2);
  CHECK(err[0] >= 10.0 * err[2]);         /* at the fixed time t* */
  CHECK(err_rms[0] >= 10.0 * err_rms[2]); /* over the window */
  CHECK(err_max[0] >= 10.0 * err_max[2]);
  CHECK(slope_rms >= 0.5);
  CHECK(slope_max >= 0.5);
  for (int r = 1; r < NR; r++) CHECK(err_rms[r] < 2.0 * err_rms[r - 1]);
  tr_history_free(&href);
  hfdea_equilibrium_free(&eq);
  printf("total %.2f s\n", hfdea_wall_clock() - w0);
  CHECK_DONE();
}
