/* Private to src/solver: SUNDIALS setup calls checked one by one.  Each
 * failure is reported by the call's own text and flag (an out-of-memory
 * return as HFDEA_ERR_MEMORY, any other as HFDEA_ERR_INTERNAL: a setup call
 * with valid arguments does not fail), instead of folding a chain of calls
 * into one "out of memory" -- a wrong argument must not look like a full
 * memory. */
#ifndef HFDEA_SOLVER_SUNDIALS_CALL_H
#define HFDEA_SOLVER_SUNDIALS_CALL_H

#include "hfdea/status.h"

/* `call` must return `success` (IDA_SUCCESS, KIN_SUCCESS, 0); on another flag
 * record "call: flag F" and return from the enclosing function.  `mem_fail`
 * is the package's out-of-memory flag (IDA_MEM_FAIL, KIN_MEM_FAIL). */
#define HFDEA_SUN_CALL(call, success, mem_fail)                                          \
  do {                                                                                  \
    const int hfdea_sun_flag_ = (call);                                                 \
    if (hfdea_sun_flag_ != (success))                                                   \
      HFDEA_ERROR(hfdea_sun_flag_ == (mem_fail) ? HFDEA_ERR_MEMORY : HFDEA_ERR_INTERNAL, \
                  "%s: flag %d", #call, hfdea_sun_flag_);                               \
  } while (0)

/* `ptr = make` must not be NULL (a constructor: NULL is out of memory). */
#define HFDEA_SUN_NEW(ptr, make)                                         \
  do {                                                                   \
    if (((ptr) = (make)) == NULL)                                        \
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s returned NULL", #make);          \
  } while (0)

#endif
