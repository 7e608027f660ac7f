/* The long-fiber (1-D) and the axisymmetric (2-D, sliding ends, full
 * electrodes) transients agree on the axial-strain history after the same
 * small voltage jump (docs/physics.md §7, §9).  Both use the same radial mesh (2
 * Q2 elements), so their static states differ only by how the wall's weight
 * is carried; what differs in the dynamics is
 *  - the wall's inertia: the 2-D consistent mass is a continuous rod with an
 *    end mass (frequency from x tan x = β, β = m_wall/m), the 1-D model lumps
 *    m_wall/3 on w (Rayleigh); they differ by β²/90 in frequency, a phase
 *    drift 2π N β²/90 after N periods, and the 2-D model also rings in its
 *    rod modes (participation ~ β, damped by the wall damping);
 *  - self-weight: the 1-D section carries m + m_wall/2 at mid-length, the 2-D
 *    stretch varies along the fiber; the two lengths differ at second order,
 *    ~ (m_wall/2m)² times the relative nonlinearity of the tension-stretch law.
 * A short fiber (2 mm) with a heavy mass (β = 2e-3) makes both tiny: the
 * phase-drift estimate below is 7e-7 of the peak strain and the self-weight
 * term ~1e-6 x O(1); the strain histories over four periods must agree to
 * 1e-5 of the peak strain (the floor also covers the rtol 1e-9 integration
 * error, ~1e-9 l / Δl ≈ 4e-6 at worst).  A second, light load (16 mm, β =
 * 0.22) makes the rod-inertia difference visible: its measured size must
 * match the phase-drift estimate, Δl · 2π N (δω/ω) e^(-2π N ζ), to 15 % —
 * so the 2-D consistent mass carries the continuous rod's inertia, and the
 * 1-D model its Rayleigh lumping. */
#include "check.h"
#include "fixtures.h"
#include "tr_common.h"
#include "workdir.h"

typedef struct cmp_result {
  double max_diff, amplitude, drift_estimate;
} cmp_result;

static int compare(double length, double mass, double V1, int axial, double periods,
                   cmp_result *res) {
  hfdea_scenario s;
  tr_history h[2];
  hfdea_observables o0[2];
  double T = 0.0, mw = 0.0, l1 = 0.0;
  for (int model = 0; model < 2; model++) {
    fixture_fiber1(&s);
    s.model = model ? HFDEA_MODEL_AXISYMMETRIC : HFDEA_MODEL_LONG_FIBER;
    s.geometry.length = length;
    s.mesh.radial_elements = 2;
    s.mesh.axial_elements = axial;
    s.load.hanging_mass = mass;
    hfdea_equilibrium *eq = NULL;
    hfdea_reference ref;
    if (model == 0) {
      /* the period, from the 1-D model's k at the new level */
      hfdea_observables o1;
      HFDEA_CALL(tr_static(&s, V1, &eq, &ref, &o1));
      l1 = o1.length;
      double k = 0.0;
      HFDEA_CALL(tr_axial_stiffness(eq, mass, V1, o1.length, 1e-5, &k));
      mw = tr_wall_mass(&s);
      T = 2.0 * TR_PI * sqrt((mass + mw / 3.0) / k);
      hfdea_equilibrium_free(&eq);
    }
    HFDEA_CALL(tr_static(&s, 0.0, &eq, &ref, &o0[model]));
    const tr_step st = {.V0 = 0.0, .V1 = V1, .rise = 0.0};
    HFDEA_CALL(tr_run_step(eq, &ref.control, &st, 1e-9, 1e-12, 0.0, periods * T, T / 100.0,
                           &h[model]));
    printf("  %-12s l0 %.12e m, %ld steps, %.2f s\n", hfdea_model_name(s.model), o0[model].length,
           h[model].stats.steps, h[model].wall_seconds);
    hfdea_equilibrium_free(&eq);
  }
  const double beta = mw / mass;
  res->max_diff = res->amplitude = 0.0;
  double sdiff = 0.0;
  for (int i = 0; i < h[0].n && i < h[1].n; i++) {
    const double e1 = h[0].length[i] / o0[0].length - 1.0;
    const double e2 = h[1].length[i] / o0[1].length - 1.0;
    res->amplitude = fmax(res->amplitude, fabs(e1));
    res->max_diff = fmax(res->max_diff, fabs(e2 - e1));
    sdiff += e2 - e1;
  }
  res->max_diff /= res->amplitude;
  /* Phase drift of the free oscillation: the 2-D frequency is the rod's,
   * x tan x = β, ω = x √(k/m_wall), vs Rayleigh's x² = β/(1 + β/3); the
   * difference signal ≈ Δl · 2π N (δω/ω) e^(-2π N ζ) at its largest (N
   * periods), relative to the peak strain ≈ 2 Δl.  ζ from the 1-D history. */
  double lo = 0.0, hi = 0.5 * TR_PI - 1e-12;
  for (int it = 0; it < 200; it++) {
    const double x = 0.5 * (lo + hi);
    if (x * tan(x) > beta) hi = x;
    else lo = x;
  }
  const double dw = 0.5 * (lo + hi) / sqrt(beta / (1.0 + beta / 3.0)) - 1.0;
  int i1 = 0, iN = 0;
  while (i1 < h[0].n && h[0].t[i1] < T) i1++;
  while (iN < h[0].n && h[0].t[iN] < (periods - 1.0) * T) iN++;
  double *d = calloc((size_t)h[0].n + 1, sizeof(double));
  for (int i = 0; i < h[0].n; i++) d[i] = h[0].length[i] - l1;
  const double sg = l1 > o0[0].length ? 1.0 : -1.0;
  const double zeta = log(tr_extremum(d, 1, i1, sg, NULL) / tr_extremum(d, iN, h[0].n, sg, NULL)) /
                      (2.0 * TR_PI * (periods - 1.0));
  free(d);
  res->drift_estimate = 0.5 * 2.0 * TR_PI * periods * fabs(dw) * exp(-2.0 * TR_PI * periods * zeta);
  printf("  L %.1f mm, m %.3g kg, beta = m_wall/m %.3g, T %.4e s, %.1f periods: peak strain "
         "%.4e, max |e_2D - e_1D| / peak %.3e, mean diff / peak %+.2e; rod vs m_wall/3 "
         "frequency %+.2e, zeta %.2e, drift estimate %.3e (measured/estimate %.3f)\n",
         length * 1e3, mass, beta, T, periods, res->amplitude, res->max_diff,
         sdiff / h[0].n / res->amplitude, dw, zeta, res->drift_estimate,
         res->max_diff / res->drift_estimate);
  CHECK(h[0].n == h[1].n);
  tr_history_free(&h[0]);
  tr_history_free(&h[1]);
  return HFDEA_OK;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double w0 = hfdea_wall_clock();
  cmp_result heavy, light;
  printf("heavy mass, short fiber:\n");
  CHECK(compare(2e-3, 0.1e-3, 200.0, 4, 4.0, &heavy) == HFDEA_OK);
  CHECK(heavy.amplitude > 0.0);
  CHECK(heavy.max_diff < 1e-5);
  printf("light mass (wall inertia matters):\n");
  CHECK(compare(16e-3, 8e-6, 200.0, 8, 4.0, &light) == HFDEA_OK);
  CHECK(fabs(light.max_diff / light.drift_estimate - 1.0) < 0.15);
  printf("total %.2f s\n", hfdea_wall_clock() - w0);
  CHECK_DONE();
}
