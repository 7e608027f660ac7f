/* Physical and mathematical constants (SI). */
#ifndef HFDEA_CONSTANTS_H
#define HFDEA_CONSTANTS_H

#define HFDEA_PI 3.14159265358979323846
#define HFDEA_TWO_PI (2.0 * HFDEA_PI)
/* Vacuum permittivity, F/m (CODATA 2018). */
#define HFDEA_EPSILON0 8.8541878128e-12

#endif
