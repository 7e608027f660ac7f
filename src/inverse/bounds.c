/* Bounded parameters (see bounds.h).  The logistic function is evaluated in
 * the form that does not overflow for large |z|, and the value is clamped
 * into the box so that round-off never leaves it. */
#include "inverse/bounds.h"

#include <math.h>

static double lower(const hfdea_bound *b) { return b->log ? log(b->min) : b->min; }
static double upper(const hfdea_bound *b) { return b->log ? log(b->max) : b->max; }

static double clamp(const hfdea_bound *b, double x) {
  return x < b->min ? b->min : x > b->max ? b->max : x;
}

double hfdea_bound_to_unit(const hfdea_bound *b, double x) {
  const double u = b->log ? log(x) : x;
  return (u - lower(b)) / (upper(b) - lower(b));
}

double hfdea_bound_from_unit(const hfdea_bound *b, double t) {
  const double u = lower(b) + t * (upper(b) - lower(b));
  return clamp(b, b->log ? exp(u) : u);
}

/* sig(z) = 1 / (1 + e^-z), without overflow. */
static double logistic(double z) {
  if (z >= 0) return 1.0 / (1.0 + exp(-z));
  const double e = exp(z);
  return e / (1.0 + e);
}

double hfdea_bound_to_z(const hfdea_bound *b, double x) {
  const double t = hfdea_bound_to_unit(b, x);
  return log(t / (1.0 - t));
}

double hfdea_bound_from_z(const hfdea_bound *b, double z) {
  return hfdea_bound_from_unit(b, logistic(z));
}

double hfdea_bound_dx_dz(const hfdea_bound *b, double z) {
  const double t = logistic(z), dt = t * (1.0 - t), span = upper(b) - lower(b);
  return b->log ? hfdea_bound_from_z(b, z) * span * dt : span * dt;
}
