#include <math.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "model/model_impl.h"

int hfdea_model_scales(const hfdea_scenario *s, hfdea_model *m) {
  const double H = s->geometry.outer_radius - s->geometry.inner_radius;
  const double mu0 = hfdea_material_mu0(&s->material.hyperelastic);
  /* the equilibria carry the relaxed permittivity (Debye terms relax to it) */
  const double eps = HFDEA_EPSILON0 * hfdea_static_relative_permittivity(&s->material);
  if (!(H > 0.0) || !(mu0 > 0.0) || !(eps > 0.0))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "model scales need a wall, a modulus and a permittivity");
  m->length_scale = H;
  m->stress_scale = mu0;
  m->voltage_scale = H * sqrt(mu0 / eps);
  /* Wall damping (docs/physics.md §4, hfdea's addition): a Kelvin-Voigt viscosity
   * η = μ0 τ_v on the deformation rate and a bulk viscosity κ τ_b on J̇.
   * Without them the wall's own undamped vibration modes (microseconds to a
   * tenth of a millisecond for these fibers) hold the integrator's steps at
   * nanoseconds for the whole run.  τ_v = B sqrt(ρ/μ0) damps the slowest
   * breathing mode of the tube to about half critical, τ_b = (2/π) H sqrt(ρ/κ)
   * the thickness (dilatational) mode; the hanging-mass mode (~10 Hz) sees
   * a damping ratio of order 1e-3, real silicones have ~100 times more. */
  const double kappa = s->material.bulk_modulus, rho = s->material.density;
  const int damp = s->material.wall_damping && rho > 0.0;
  m->bulk_damping_time = damp && kappa > 0.0 ? 2.0 * H * sqrt(rho / kappa) / HFDEA_PI : 0.0;
  m->wall_damping_time = damp ? s->geometry.outer_radius * sqrt(rho / mu0) : 0.0;
  return HFDEA_OK;
}

int hfdea_model_create(const hfdea_scenario *s, hfdea_model **out) {
  *out = NULL;
  switch (s->model) {
    case HFDEA_MODEL_AXISYMMETRIC: HFDEA_CALL(hfdea_model_axisymmetric_create(s, out)); break;
    case HFDEA_MODEL_LONG_FIBER: HFDEA_CALL(hfdea_model_long_fiber_create(s, out)); break;
    case HFDEA_MODEL_ANALYTIC:
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "the analytic model has no discrete unknowns");
  }
  return HFDEA_OK;
}

void hfdea_model_free(hfdea_model **m) {
  if (!m || !*m) return;
  (*m)->ops->destroy(*m);
  *m = NULL;
}
