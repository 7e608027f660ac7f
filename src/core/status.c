/* Error trace: a short, bounded list of (file, line, function, message)
 * frames, innermost first.  It is the one piece of process state in hfdea and
 * is thread-local, so library users on several threads keep separate traces.
 * Also the exit codes of the command and what each means: the one table the
 * mapping, the help texts and the messages all read. */
#include "hfdea/status.h"

#include <stdarg.h>
#include <string.h>

enum { TRACE_DEPTH = 16, TRACE_MESSAGE = 512 };

typedef struct trace_frame {
  int code;
  int line;
  const char *file;
  const char *func;
  char message[TRACE_MESSAGE];
} trace_frame;

typedef struct error_trace {
  int depth;   /* frames recorded (<= TRACE_DEPTH) */
  int dropped; /* frames that did not fit          */
  trace_frame frame[TRACE_DEPTH];
} error_trace;

static _Thread_local error_trace trace_;

const char *hfdea_status_name(int code) {
  switch (code) {
    case HFDEA_OK: return "ok";
    case HFDEA_ERR_INPUT: return "bad input";
    case HFDEA_ERR_IO: return "input/output error";
    case HFDEA_ERR_MEMORY: return "out of memory";
    case HFDEA_ERR_SOLVER: return "solver failure";
    case HFDEA_ERR_PHYSICS: return "physical event";
    case HFDEA_ERR_INTERNAL: return "internal error";
    case HFDEA_ERR_UNSUPPORTED: return "unsupported";
    case HFDEA_ERR_CANCELLED: return "cancelled";
    default: return code > 0 ? "recoverable" : "unknown error";
  }
}

int hfdea_status_exit_code(int code) {
  switch (code) {
    case HFDEA_OK: return HFDEA_EXIT_OK;
    case HFDEA_ERR_INPUT:
    case HFDEA_ERR_IO:
    case HFDEA_ERR_UNSUPPORTED: return HFDEA_EXIT_BAD_INPUT;
    case HFDEA_ERR_SOLVER:
    case HFDEA_ERR_PHYSICS:
    case HFDEA_ERR_CANCELLED: return HFDEA_EXIT_STOPPED;
    default: return HFDEA_EXIT_INTERNAL;
  }
}

const char *hfdea_exit_code_meaning(int code) {
  static const char *const meaning[HFDEA_EXIT_CODE_COUNT] = {
      [HFDEA_EXIT_OK] = "ok",
      [HFDEA_EXIT_CHECKS_FAILED] = "checks failed: an expectation of `hfdea check` failed or "
                                   "could not be evaluated",
      [HFDEA_EXIT_BAD_INPUT] = "bad input (scenario file, arguments, data, output directory): "
                               "the message says file:line:column, the key, what was found "
                               "and what was expected; nothing was written",
      [HFDEA_EXIT_STOPPED] = "the simulation stopped on a physical event (pull-in, breakdown) "
                             "or a solver failure, or an optimization found no feasible "
                             "design: the outputs so far are kept and valid, summary.json "
                             "says what happened",
      [HFDEA_EXIT_INTERNAL] = "internal error or out of memory: run again with --debug and "
                              "report the output"};
  return code >= 0 && code < HFDEA_EXIT_CODE_COUNT ? meaning[code] : NULL;
}

static const char *base_name(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

int hfdea_error_push(int code, const char *file, int line, const char *func,
                     const char *fmt, ...) {
  if (trace_.depth >= TRACE_DEPTH) {
    trace_.dropped++;
    return code;
  }
  trace_frame *f = &trace_.frame[trace_.depth++];
  f->code = code;
  f->file = base_name(file);
  f->line = line;
  f->func = func;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(f->message, sizeof f->message, fmt, ap);
  va_end(ap);
  return code;
}

void hfdea_error_print(FILE *out) {
  if (trace_.depth == 0) return;
  fprintf(out, "error: %s\n", trace_.frame[0].message);
  for (int i = 0; i < trace_.depth; i++) {
    const trace_frame *f = &trace_.frame[i];
    fprintf(out, "  [%d] %s() at %s:%d%s%s\n", i, f->func, f->file, f->line,
            i == 0 ? "" : ": ", i == 0 ? "" : f->message);
  }
  if (trace_.dropped) fprintf(out, "  ... %d more frames\n", trace_.dropped);
  hfdea_error_clear();
}

void hfdea_error_report(FILE *out, int debug) {
  if (trace_.depth == 0) return;
  if (debug) {
    hfdea_error_print(out);
    return;
  }
  fprintf(out, "error: %s\n", trace_.frame[0].message);
  /* the code the caller got is the outermost frame's */
  if (trace_.frame[trace_.depth - 1].code == HFDEA_ERR_INTERNAL)
    fprintf(out, "  This is a bug in hfdea (found in %s() at %s:%d). Please run again with "
            "--debug (or HFDEA_DEBUG=1) and report the whole output.\n",
            trace_.frame[0].func, trace_.frame[0].file, trace_.frame[0].line);
  hfdea_error_clear();
}

const char *hfdea_error_message(void) {
  return trace_.depth ? trace_.frame[0].message : "";
}

void hfdea_error_clear(void) {
  trace_.depth = 0;
  trace_.dropped = 0;
}
