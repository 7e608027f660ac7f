/* Shared parameters of the long-tube tests: the paper's fibers (Table 1, 2). */
#ifndef HFDEA_TESTS_ANALYTIC_FIXTURES_H
#define HFDEA_TESTS_ANALYTIC_FIXTURES_H

#include "analytic/longtube.h"
#include "core/constants.h"
#include "material/material.h"

#define PAPER_C10 64.5e3           /* Pa, Mooney-Rivlin (Table 2)        */
#define PAPER_C01 17.3e3           /* Pa                                  */
#define PAPER_EPS_R 2.8            /* relative permittivity               */
#define PAPER_MASS 0.6e-3          /* kg hanging weight                   */
#define GRAVITY 9.81               /* m/s²                                */
#define PAPER_FORCE (PAPER_MASS * GRAVITY)
#define UM 1e-6

static inline hfdea_longtube_params paper_fiber(int which /* 1 or 2 */) {
  hfdea_longtube_params p = {0};
  p.hyper.model = HFDEA_HYPER_MOONEY_RIVLIN;
  p.hyper.C10 = PAPER_C10;
  p.hyper.C01 = PAPER_C01;
  p.A = (which == 1 ? 142.0 : 222.0) * UM;
  p.B = (which == 1 ? 235.0 : 303.0) * UM;
  p.permittivity = PAPER_EPS_R * HFDEA_EPSILON0;
  return p;
}

static inline hfdea_longtube_params neo_hookean_tube(double A, double B, double mu) {
  hfdea_longtube_params p = {0};
  p.hyper.model = HFDEA_HYPER_NEO_HOOKEAN;
  p.hyper.mu = mu;
  p.A = A;
  p.B = B;
  p.permittivity = PAPER_EPS_R * HFDEA_EPSILON0;
  return p;
}

#endif
