/* Diagnostics: an ordered list of error messages (the "did you mean" helpers
 * are core/words.c: the CLI and the table readers use them too). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

enum { DIAG_MESSAGE = 2048 };

struct hfdea_diagnostics {
  int n, cap;
  int dropped;  /* messages past HFDEA_MAX_DIAGNOSTICS */
  char **msg;
};

hfdea_diagnostics *hfdea_diagnostics_create(void) {
  return calloc(1, sizeof(hfdea_diagnostics));
}

void hfdea_diagnostics_free(hfdea_diagnostics **d) {
  if (!d || !*d) return;
  for (int i = 0; i < (*d)->n; i++) free((*d)->msg[i]);
  free((*d)->msg);
  free(*d);
  *d = NULL;
}

int hfdea_diagnostics_count(const hfdea_diagnostics *d) { return d ? d->n : 0; }

const char *hfdea_diagnostics_message(const hfdea_diagnostics *d, int i) {
  return (d && i >= 0 && i < d->n) ? d->msg[i] : "";
}

void hfdea_diagnostics_print(const hfdea_diagnostics *d, FILE *out) {
  if (!d) return;
  for (int i = 0; i < d->n; i++) fprintf(out, "%s\n", d->msg[i]);
  if (d->dropped)
    fprintf(out, "... further errors not shown (stopped after the first %d)\n",
            HFDEA_MAX_DIAGNOSTICS);
}

void hfdea_diag_addf(hfdea_diagnostics *d, const char *fmt, ...) {
  if (!d) return;
  if (d->n >= HFDEA_MAX_DIAGNOSTICS) {
    d->dropped++;
    return;
  }
  if (d->n == d->cap) {
    int cap = d->cap ? 2 * d->cap : 16;
    char **m = realloc(d->msg, (size_t)cap * sizeof *m);
    if (!m) return;
    d->msg = m;
    d->cap = cap;
  }
  char buf[DIAG_MESSAGE];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  size_t len = strlen(buf) + 1;
  char *copy = malloc(len);
  if (!copy) return;
  memcpy(copy, buf, len);
  d->msg[d->n++] = copy;
}
