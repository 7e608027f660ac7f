/* The small helpers of include/hfdea/run.h for callers that show errors
 * and scenarios: where a diagnostic points, and the resolved scenario as
 * text.
 *
 * Why diagnostics are parsed rather than stored with fields: every message
 * of the scenario loader, the data-file reader and the input checks already
 * starts with its location in one of three shapes, and `hfdea validate`
 * prints exactly those lines; reading the location back from the line keeps
 * one source of truth for what a user sees:
 *   FILE:LINE:COL: KEY: what (found ...; expected ...)
 *   --set KEY: what ...
 *   FILE: KEY: what ...   (a check of the whole scenario, no line) */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/run.h"
#include "hfdea/status.h"

/* The prefix of a --set override's message. */
static const char SET_PREFIX[] = "--set ";

static void copy_part(char *out, size_t size, const char *from, size_t n) {
  if (size == 0) return;
  if (n >= size) n = size - 1;
  memcpy(out, from, n);
  out[n] = '\0';
}

/* A decimal number at *p followed by `end`: its value, *p moved past `end`;
 * -1 if there is none. */
static int number_then(const char **p, char end) {
  const char *q = *p;
  int v = 0, digits = 0;
  while (isdigit((unsigned char)*q) && digits < 9) v = 10 * v + (*q++ - '0'), digits++;
  if (digits == 0 || *q != end) return -1;
  *p = q + 1;
  return v;
}

/* The first "FILE:LINE:COL: " of m: the file's length, line and column;
 * 0 if m has none. */
static size_t find_line_col(const char *m, int *line, int *column) {
  for (const char *c = strchr(m, ':'); c; c = strchr(c + 1, ':')) {
    const char *p = c + 1;
    const int l = number_then(&p, ':');
    const int k = l >= 0 ? number_then(&p, ':') : -1;
    if (k >= 0 && *p == ' ') {
      *line = l;
      *column = k;
      return (size_t)(c - m);
    }
  }
  return 0;
}

int hfdea_diagnostics_where(const hfdea_diagnostics *d, int i, char *file, size_t file_size,
                            int *line, int *column, char *key, size_t key_size) {
  if (i < 0 || i >= hfdea_diagnostics_count(d))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "no diagnostic %d (found %d; expected 0 to %d)", i, i,
                hfdea_diagnostics_count(d) - 1);
  const char *m = hfdea_diagnostics_message(d, i), *rest = m;
  *line = *column = 0;
  copy_part(file, file_size, "", 0);
  copy_part(key, key_size, "", 0);
  const size_t nf = find_line_col(m, line, column);
  if (nf > 0) {
    copy_part(file, file_size, m, nf);
    rest = strchr(m + nf + 1, ' ') + 1; /* after "LINE:COL: " */
  } else if (!strncmp(m, SET_PREFIX, sizeof SET_PREFIX - 1)) {
    rest = m + sizeof SET_PREFIX - 1;
  } else {
    const char *colon = strstr(m, ": ");
    if (!colon) return HFDEA_OK; /* a message without a location */
    copy_part(file, file_size, m, (size_t)(colon - m));
    rest = colon + 2;
  }
  const char *colon = strstr(rest, ": ");
  if (colon) copy_part(key, key_size, rest, (size_t)(colon - rest));
  return HFDEA_OK;
}

int hfdea_scenario_yaml(const hfdea_scenario *s, char **text) {
  *text = NULL;
  size_t n = 0;
  FILE *f = open_memstream(text, &n);
  if (!f) HFDEA_ERROR(HFDEA_ERR_MEMORY, "scenario text");
  const int rc = hfdea_scenario_write_yaml(s, f);
  if (fclose(f) != 0 || rc != HFDEA_OK) {
    free(*text);
    *text = NULL;
    if (rc != HFDEA_OK) return rc;
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "scenario text");
  }
  return HFDEA_OK;
}

void hfdea_text_free(char *text) { free(text); }
