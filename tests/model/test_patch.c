/* Patch test: a tube hanging a mass, no voltage, no self-weight, on a
 * distorted mesh.  The exact solution is the homogeneous uniaxial stretch
 * u_r = (λr - 1) R, u_z = (λz - 1)(Z - L0), uniform p, which the Q2/Q1
 * element must reproduce to round-off; the stretch must satisfy the
 * uniaxial balance m g = π (B² - A²) P_zz(λz, λr). */
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "model/model_impl.h"
#include "model/section.h"
#include "solver/static_solver.h"
#include "workdir.h"

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int hm = HFDEA_HYPER_NEO_HOOKEAN; hm <= HFDEA_HYPER_OGDEN; hm++) {
    hfdea_scenario s;
    fixture_fiber1(&s);
    fixture_set_hyper(&s, (hfdea_hyper_model)hm);
    s.geometry.length = 1e-3;
    s.material.density = 0.0;
    s.mesh.radial_elements = 3;
    s.mesh.axial_elements = 4;
    s.mesh.axial_grading = 0.5;
    hfdea_model *m = NULL;
    CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
    CHECK(hfdea_model_axisymmetric_distort(m, 0.2) == HFDEA_OK);
    hfdea_static_solver *solver = NULL;
    CHECK(hfdea_static_solver_create(m, &solver) == HFDEA_OK);
    double *x = calloc((size_t)m->n, sizeof(double));
    hfdea_observables o;
    for (int k = 1; k <= 4; k++) {
      hfdea_control c = {.hanging_mass = 1.5e-3 * k / 4.0};
      CHECK(m->ops->set_control(m, &c) == HFDEA_OK);
      CHECK(hfdea_static_solver_solve(solver, x) == HFDEA_OK);
    }
    CHECK(m->ops->observe(m, x, &o) == HFDEA_OK);
    const double L0 = s.geometry.length;
    const double lz = o.length / L0;
    double lr_min = 1e300, lr_max = -1e300, lz_dev = 0.0, p_min = 1e300, p_max = -1e300;
    const int nn = hfdea_model_axisymmetric_node_count(m);
    for (int nd = 0; nd < nn; nd++) {
      hfdea_nodal_values v;
      CHECK(hfdea_model_axisymmetric_nodal(m, x, nd, &v) == HFDEA_OK);
      const double lr = 1.0 + v.ur / v.R;
      lr_min = fmin(lr_min, lr);
      lr_max = fmax(lr_max, lr);
      lz_dev = fmax(lz_dev, fabs(v.uz - (lz - 1.0) * (v.Z - L0)) / L0);
      if (v.has_pressure) {
        p_min = fmin(p_min, v.p);
        p_max = fmax(p_max, v.p);
      }
    }
    /* uniaxial balance with the material point: nominal P_zz at F = diag(λr, λz, λr) */
    hfdea_point_params prm = {.hyper = s.material.hyperelastic,
                              .bulk_modulus = s.material.bulk_modulus, .permittivity = 1.0};
    const double lr = 0.5 * (lr_min + lr_max);
    const double xpt[HFDEA_PT_NVAR] = {lr, 0, 0, lz, lr, 0, 0};
    hfdea_point_eval ev;
    CHECK(hfdea_point_enthalpy(&prm, xpt, 0.5 * (p_min + p_max), 0, &ev) == HFDEA_OK);
    const double area = 3.14159265358979323846 *
                        (s.geometry.outer_radius * s.geometry.outer_radius -
                         s.geometry.inner_radius * s.geometry.inner_radius);
    const double force = ev.dpsi[HFDEA_PT_FZZ] * area;
    printf("model %d: λz = %.12f, spread of λr %.2e, of p %.2e Pa, u_z deviation %.2e, "
           "P_rr = %.2e Pa, axial force %.12e N vs m g %.12e N\n",
           hm, lz, lr_max - lr_min, p_max - p_min, lz_dev, ev.dpsi[HFDEA_PT_FRR], force,
           1.5e-3 * 9.81);
    CHECK(lr_max - lr_min < 1e-12);
    CHECK(lz_dev < 1e-12);
    CHECK(p_max - p_min < 1e-9 * s.material.bulk_modulus);
    CHECK(fabs(ev.dpsi[HFDEA_PT_FRR]) < 1e-8 * hfdea_material_mu0(&s.material.hyperelastic));
    CHECK_REL(force, 1.5e-3 * 9.81, 1e-10, 0.0);
    CHECK_REL(o.clamp_force, 1.5e-3 * 9.81, 1e-10, 0.0);
    free(x);
    hfdea_static_solver_free(&solver);
    hfdea_model_free(&m);
  }
  CHECK_DONE();
}
