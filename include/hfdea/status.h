/* hfdea -- status codes and the one error-propagation macro.
 *
 * Every fallible function returns an `int`: HFDEA_OK (0) on success, a negative
 * hfdea_status on error, a positive value for a recoverable condition (for
 * example an inverted element, which tells IDA to cut the step).
 *
 * HFDEA_ERROR(code, fmt, ...) records (file, line, function, message) on a
 * small per-call-chain trace and returns `code`; HFDEA_CALL(expr) propagates a
 * negative code from `expr` while adding its own frame.  A user is shown the
 * innermost message only (hfdea_error_report); with --debug the CLI prints
 * the whole trace, so a failure deep in assembly reads as a short stack, not
 * a guess.
 *
 * The exit codes of the hfdea command are named here too, with the one table
 * of what each means (the help texts print it), because the mapping from a
 * status to an exit code is part of this interface.
 */
#ifndef HFDEA_STATUS_H
#define HFDEA_STATUS_H

#include "hfdea/export.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif
HFDEA_PUBLIC_BEGIN

typedef enum hfdea_status {
  HFDEA_OK = 0,
  HFDEA_ERR_INPUT = -1,     /* bad scenario, argument or data file (exit 2)     */
  HFDEA_ERR_IO = -2,        /* a file could not be read or written (exit 2)     */
  HFDEA_ERR_MEMORY = -3,    /* allocation failed (exit 4)                       */
  HFDEA_ERR_SOLVER = -4,    /* a solver failed to converge (exit 3)             */
  HFDEA_ERR_PHYSICS = -5,   /* a physical event ended the run (exit 3)          */
  HFDEA_ERR_INTERNAL = -6,  /* a bug: an invariant did not hold (exit 4)        */
  HFDEA_ERR_UNSUPPORTED = -7, /* a valid request this build cannot do (exit 2)   */
  HFDEA_ERR_CANCELLED = -8  /* the caller stopped the run (hfdea_run's cancel flag
                               or progress callback; exit 3): the results so far
                               are kept and valid                                */
} hfdea_status;

/* Exit codes of the hfdea command: the contract scripts rely on. */
typedef enum hfdea_exit_code {
  HFDEA_EXIT_OK = 0,            /* success                                  */
  HFDEA_EXIT_CHECKS_FAILED = 1, /* hfdea check: an expectation failed       */
  HFDEA_EXIT_BAD_INPUT = 2,     /* bad scenario, arguments, data, directory */
  HFDEA_EXIT_STOPPED = 3,       /* physical event or solver failure         */
  HFDEA_EXIT_INTERNAL = 4       /* internal error or out of memory          */
} hfdea_exit_code;
enum { HFDEA_EXIT_CODE_COUNT = 5 };

/* One line saying what exit code `code` means (static storage); NULL if
 * `code` is not one of hfdea_exit_code. */
const char *hfdea_exit_code_meaning(int code);

/* Recoverable (> 0) codes returned by residual/Jacobian callbacks. */
#define HFDEA_RECOVERABLE_INVERTED 1 /* J <= 0 somewhere: cut the step */

/* Short human name of a status code (static storage). */
const char *hfdea_status_name(int code);

/* Process exit code of the CLI contract for a (negative) status. */
int hfdea_status_exit_code(int code);

/* Record one frame of an error.  `code` is returned unchanged so the macros
 * below can `return` it.  The trace is thread-local: each thread has its
 * own (a run reports on the thread that made it). */
int hfdea_error_push(int code, const char *file, int line, const char *func,
                     const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Print the recorded trace (innermost first) to `out` and clear it. */
void hfdea_error_print(FILE *out);

/* Report the recorded error to a user on `out` and clear it:
 *   out    in  stream (the CLI: stderr)
 *   debug  in  1: every frame of the trace (hfdea_error_print);
 *              0: "error: <innermost message>" only -- except for an
 *              internal error (HFDEA_ERR_INTERNAL), which also names the
 *              function and file:line where it was found and asks to run
 *              again with --debug and report the output.
 * Nothing is printed when no error is recorded. */
void hfdea_error_report(FILE *out, int debug);

/* Message of the innermost (first recorded) frame, or "" (storage of the
 * calling thread's trace, valid until its next error call). */
const char *hfdea_error_message(void);

/* Forget the recorded trace (after an error was handled). */
void hfdea_error_clear(void);

#define HFDEA_ERROR(code, ...) \
  return hfdea_error_push((code), __FILE__, __LINE__, __func__, __VA_ARGS__)

/* Record an error frame here and evaluate to `code`, without returning: for
 * a status kept in a variable (rc = HFDEA_RECORD(...)) while the function
 * still cleans up, or an error made inside an expression. */
#define HFDEA_RECORD(code, ...) \
  hfdea_error_push((code), __FILE__, __LINE__, __func__, __VA_ARGS__)

#define HFDEA_CALL(expr)                                                  \
  do {                                                                    \
    int hfdea_call_rc_ = (expr);                                          \
    if (hfdea_call_rc_ < 0)                                               \
      return hfdea_error_push(hfdea_call_rc_, __FILE__, __LINE__, __func__, \
                              "%s", #expr);                               \
  } while (0)

HFDEA_PUBLIC_END
#ifdef __cplusplus
}
#endif
#endif /* HFDEA_STATUS_H */
