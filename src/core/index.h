/* The index type of every sparse structure (CSC patterns, model unknowns,
 * Jacobian slots).  In core so that the FEM assembly below the models and the
 * solvers above them share it without the lower floor including the model. */
#ifndef HFDEA_CORE_INDEX_H
#define HFDEA_CORE_INDEX_H

#include <stdint.h>

typedef int64_t hfdea_index; /* = sunindextype on Debian's 64-bit-index SUNDIALS */

#endif
