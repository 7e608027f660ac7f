/* A small streaming JSON writer: two-space indentation, %.17g numbers,
 * escaped strings, null for non-finite numbers. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"

static void newline_indent(hfdea_json *j) {
  fputc('\n', j->f);
  for (int i = 0; i < j->depth; i++) fputs("  ", j->f);
}

/* Separator and indentation before a value: none right after a key. */
static void before_value(hfdea_json *j) {
  if (j->after_key) {
    j->after_key = 0;
    return;
  }
  if (!j->first[j->depth]) fputc(',', j->f);
  j->first[j->depth] = 0;
  if (j->depth > 0) newline_indent(j);
}

static void open_container(hfdea_json *j, char c) {
  before_value(j);
  fputc(c, j->f);
  if (j->depth < HFDEA_JSON_MAX_DEPTH - 1) j->depth++;
  j->first[j->depth] = 1;
}

static void close_container(hfdea_json *j, char c) {
  const int empty = j->first[j->depth];
  if (j->depth > 0) j->depth--;
  if (!empty) newline_indent(j);
  fputc(c, j->f);
}

static void write_string(FILE *f, const char *s) {
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    switch (*p) {
      case '"': fputs("\\\"", f); break;
      case '\\': fputs("\\\\", f); break;
      case '\n': fputs("\\n", f); break;
      case '\t': fputs("\\t", f); break;
      case '\r': fputs("\\r", f); break;
      default:
        if (*p < 0x20) fprintf(f, "\\u%04x", *p);
        else fputc(*p, f);
    }
  }
  fputc('"', f);
}

void hfdea_json_begin(hfdea_json *j, FILE *f) {
  memset(j, 0, sizeof *j);
  j->f = f;
  j->first[0] = 1;
  open_container(j, '{');
}

void hfdea_json_key(hfdea_json *j, const char *key) {
  before_value(j);
  write_string(j->f, key);
  fputs(": ", j->f);
  j->after_key = 1;
}

void hfdea_json_object(hfdea_json *j) { open_container(j, '{'); }
void hfdea_json_array(hfdea_json *j) { open_container(j, '['); }
void hfdea_json_close_object(hfdea_json *j) { close_container(j, '}'); }
void hfdea_json_close_array(hfdea_json *j) { close_container(j, ']'); }

void hfdea_json_number(hfdea_json *j, double v) {
  before_value(j);
  if (isfinite(v)) fprintf(j->f, "%.17g", v);
  else fputs("null", j->f);
}

void hfdea_json_integer(hfdea_json *j, long long v) {
  before_value(j);
  fprintf(j->f, "%lld", v);
}

void hfdea_json_string(hfdea_json *j, const char *s) {
  before_value(j);
  write_string(j->f, s);
}

void hfdea_json_bool(hfdea_json *j, int v) {
  before_value(j);
  fputs(v ? "true" : "false", j->f);
}

void hfdea_json_raw(hfdea_json *j, const char *text) {
  before_value(j);
  fputs(text, j->f);
}

void hfdea_json_end(hfdea_json *j) {
  close_container(j, '}');
  fputc('\n', j->f);
}

int hfdea_output_write_atomic(const char *path, int (*write)(FILE *f, void *ctx), void *ctx) {
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
    HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  FILE *f = fopen(tmp, "w");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", tmp, strerror(errno));
  int rc = write(f, ctx);
  if (fclose(f) != 0 && rc == HFDEA_OK) rc = HFDEA_ERR_IO;
  if (rc != HFDEA_OK) {
    remove(tmp);
    HFDEA_ERROR(rc, "writing %s failed", path);
  }
  if (rename(tmp, path) != 0)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
  return HFDEA_OK;
}
