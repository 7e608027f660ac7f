/* Checkpoint files of the transient study: serialization, checksum, atomic
 * write, verified read (layout in checkpoint.h). */
#include "study_io/checkpoint.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hfdea/status.h"
#include "output/schema.h"

static const char checkpoint_magic[8] = {'H', 'F', 'D', 'E', 'A', 'C', 'K', 'P'};
#define BYTE_ORDER_MARKER UINT32_C(0x01020304)
#define FNV1A64_PRIME UINT64_C(0x100000001b3)
/* Largest checkpoint read back (bytes): far above any model hfdea builds,
 * small enough that a corrupted length cannot ask for absurd memory. */
#define CHECKPOINT_MAX_BYTES ((size_t)1 << 31)
/* Lines of context quoted when the scenarios differ (characters). */
enum { DIFF_QUOTE = 160 };

uint64_t hfdea_fnv1a64(uint64_t h, const void *data, size_t n) {
  const unsigned char *p = data;
  for (size_t i = 0; i < n; i++) {
    h ^= p[i];
    h *= FNV1A64_PRIME;
  }
  return h;
}

int hfdea_checkpoint_scenario_text(const hfdea_scenario *s, char **text, size_t *length) {
  *text = NULL;
  *length = 0;
  hfdea_scenario *copy = malloc(sizeof *copy);
  if (!copy) HFDEA_ERROR(HFDEA_ERR_MEMORY, "scenario copy");
  memcpy(copy, s, sizeof *copy);
  memset(copy->output.directory, 0, sizeof copy->output.directory);
  FILE *mem = open_memstream(text, length);
  if (!mem) {
    free(copy);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "scenario text");
  }
  int rc = hfdea_scenario_write_json(copy, mem, 1);
  if (fclose(mem) != 0 && rc == HFDEA_OK) rc = HFDEA_ERR_MEMORY;
  free(copy);
  if (rc != HFDEA_OK) {
    free(*text);
    *text = NULL;
    HFDEA_ERROR(rc, "cannot serialize the scenario for the checkpoint");
  }
  return HFDEA_OK;
}

/* ---- writing -------------------------------------------------------------- */

static void put(FILE *f, const void *p, size_t n) { fwrite(p, 1, n, f); }
static void put_i64(FILE *f, long v) {
  const int64_t w = v;
  put(f, &w, sizeof w);
}
static void put_f64(FILE *f, double v) { put(f, &v, sizeof v); }

/* The checkpoint body (everything but the checksum) into a memory buffer. */
static int serialize(const hfdea_checkpoint *c, char **buf, size_t *len) {
  FILE *f = open_memstream(buf, len);
  if (!f) HFDEA_ERROR(HFDEA_ERR_MEMORY, "checkpoint buffer");
  const uint32_t version = HFDEA_CHECKPOINT_VERSION, order = BYTE_ORDER_MARKER;
  const uint64_t n_text = c->scenario_length;
  put(f, checkpoint_magic, sizeof checkpoint_magic);
  put(f, &version, sizeof version);
  put(f, &order, sizeof order);
  put(f, &n_text, sizeof n_text);
  put(f, c->scenario, c->scenario_length);
  put_i64(f, c->n_state);
  put_f64(f, c->t);
  put_f64(f, c->history_t);
  const long progress[] = {c->breakpoint,   c->next_output, c->next_field, c->next_checkpoint,
                           c->history_rows, c->steady_rows, c->n_fields};
  for (size_t i = 0; i < sizeof progress / sizeof progress[0]; i++) put_i64(f, progress[i]);
  const hfdea_transient_stats *st = &c->stats;
  const long counters[] = {st->steps,          st->residual_evals,     st->jacobian_evals,
                           st->nonlinear_iterations, st->nonlinear_failures,
                           st->error_test_failures};
  for (size_t i = 0; i < sizeof counters / sizeof counters[0]; i++) put_i64(f, counters[i]);
  for (int k = 0; k < 3; k++) put_f64(f, c->settle[k]);
  for (long k = 0; k < c->n_fields; k++) put_f64(f, c->field_stamps[k]);
  put(f, c->y, sizeof(double) * (size_t)c->n_state);
  put(f, c->yp, sizeof(double) * (size_t)c->n_state);
  const int bad = ferror(f);
  if (fclose(f) != 0 || bad) {
    free(*buf);
    *buf = NULL;
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "checkpoint buffer");
  }
  return HFDEA_OK;
}

int hfdea_checkpoint_write(const char *path, const hfdea_checkpoint *c) {
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s" HFDEA_TEMP_SUFFIX, path) >= (int)sizeof tmp)
    HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  char *buf = NULL;
  size_t len = 0;
  HFDEA_CALL(serialize(c, &buf, &len));
  const uint64_t sum = hfdea_fnv1a64(HFDEA_FNV1A64_INIT, buf, len);
  FILE *f = fopen(tmp, "wb");
  if (!f) {
    free(buf);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", tmp, strerror(errno));
  }
  int ok = fwrite(buf, 1, len, f) == len && fwrite(&sum, sizeof sum, 1, f) == 1;
  free(buf);
  /* on disk before the rename: the new name never points at a partial file */
  ok = ok && fflush(f) == 0 && fsync(fileno(f)) == 0;
  const int err = errno;
  if (fclose(f) != 0) ok = 0;
  if (!ok) {
    remove(tmp);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write the checkpoint %s: %s", tmp, strerror(err));
  }
  if (rename(tmp, path) != 0)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
  return HFDEA_OK;
}

/* ---- reading -------------------------------------------------------------- */

typedef struct reader {
  const unsigned char *p;
  size_t n, at;
  int short_read; /* a field ran past the end */
} reader;

static void get(reader *r, void *out, size_t n) {
  if (r->short_read || n > r->n - r->at) {
    r->short_read = 1;
    memset(out, 0, n);
    return;
  }
  memcpy(out, r->p + r->at, n);
  r->at += n;
}
static long get_i64(reader *r) {
  int64_t v;
  get(r, &v, sizeof v);
  return (long)v;
}
static double get_f64(reader *r) {
  double v;
  get(r, &v, sizeof v);
  return v;
}

/* A new array of n doubles from the reader (NULL if n is impossible). */
static double *get_f64_array(reader *r, long n) {
  if (n < 0 || (size_t)n > (r->n - r->at) / sizeof(double)) {
    r->short_read = 1;
    return NULL;
  }
  double *v = malloc(sizeof(double) * (size_t)(n ? n : 1));
  if (v) get(r, v, sizeof(double) * (size_t)n);
  return v;
}

static int slurp(const char *path, unsigned char **buf, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "cannot read the checkpoint %s: %s", path, strerror(errno));
  struct stat st;
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode) ||
      (size_t)st.st_size > CHECKPOINT_MAX_BYTES) {
    fclose(f);
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: not a checkpoint file (not a regular file of at most %zu "
                "bytes)", path, CHECKPOINT_MAX_BYTES);
  }
  *len = (size_t)st.st_size;
  *buf = malloc(*len ? *len : 1);
  if (!*buf) {
    fclose(f);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "checkpoint of %zu bytes", *len);
  }
  const size_t got = fread(*buf, 1, *len, f);
  fclose(f);
  if (got != *len) {
    free(*buf);
    *buf = NULL;
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot read the checkpoint %s", path);
  }
  return HFDEA_OK;
}

static int parse(const char *path, const unsigned char *buf, size_t len, hfdea_checkpoint *c) {
  const size_t header = sizeof checkpoint_magic + 2 * sizeof(uint32_t);
  if (len < header || memcmp(buf, checkpoint_magic, sizeof checkpoint_magic) != 0)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: not an hfdea checkpoint (no HFDEACKP signature)", path);
  reader r = {buf, len - sizeof(uint64_t), sizeof checkpoint_magic, 0};
  uint32_t version, order;
  get(&r, &version, sizeof version);
  get(&r, &order, sizeof order);
  if (version != HFDEA_CHECKPOINT_VERSION)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: checkpoint format version %u, this hfdea reads version %d "
                "(resume with the hfdea that wrote it, or start the run again)", path,
                (unsigned)version, HFDEA_CHECKPOINT_VERSION);
  if (order != BYTE_ORDER_MARKER)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: the checkpoint was written on a machine of another byte "
                "order", path);
  if (len < header + 2 * sizeof(uint64_t))
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: the checkpoint is truncated (%zu bytes)", path, len);
  uint64_t stored;
  memcpy(&stored, buf + len - sizeof stored, sizeof stored);
  const uint64_t sum = hfdea_fnv1a64(HFDEA_FNV1A64_INIT, buf, len - sizeof stored);
  if (sum != stored)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: the checkpoint is corrupted (checksum %016llx, stored "
                "%016llx); it cannot be resumed: start the run again", path,
                (unsigned long long)sum, (unsigned long long)stored);
  uint64_t n_text;
  get(&r, &n_text, sizeof n_text);
  if (r.short_read || n_text > r.n - r.at)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: the checkpoint is truncated (scenario text)", path);
  c->scenario = malloc((size_t)n_text + 1);
  if (!c->scenario) HFDEA_ERROR(HFDEA_ERR_MEMORY, "checkpoint scenario");
  get(&r, c->scenario, (size_t)n_text);
  c->scenario[n_text] = '\0';
  c->scenario_length = (size_t)n_text;
  c->n_state = get_i64(&r);
  c->t = get_f64(&r);
  c->history_t = get_f64(&r);
  c->breakpoint = get_i64(&r);
  c->next_output = get_i64(&r);
  c->next_field = get_i64(&r);
  c->next_checkpoint = get_i64(&r);
  c->history_rows = get_i64(&r);
  c->steady_rows = get_i64(&r);
  c->n_fields = get_i64(&r);
  hfdea_transient_stats *st = &c->stats;
  st->steps = get_i64(&r);
  st->residual_evals = get_i64(&r);
  st->jacobian_evals = get_i64(&r);
  st->nonlinear_iterations = get_i64(&r);
  st->nonlinear_failures = get_i64(&r);
  st->error_test_failures = get_i64(&r);
  for (int k = 0; k < 3; k++) c->settle[k] = get_f64(&r);
  if (!r.short_read) c->field_stamps = get_f64_array(&r, c->n_fields);
  if (!r.short_read) c->y = get_f64_array(&r, c->n_state);
  if (!r.short_read) c->yp = get_f64_array(&r, c->n_state);
  if (r.short_read || r.at != r.n || c->n_state <= 0 || c->breakpoint < 0 ||
      c->next_output < 1 || c->next_field < 0 || c->next_checkpoint < 1 ||
      c->history_rows < 1 || c->steady_rows < 0 || c->n_fields < 0)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: the checkpoint is inconsistent (sizes or counters out of "
                "range)", path);
  if (!c->field_stamps || !c->y || !c->yp) HFDEA_ERROR(HFDEA_ERR_MEMORY, "checkpoint state");
  return HFDEA_OK;
}

int hfdea_checkpoint_read(const char *path, hfdea_checkpoint *c) {
  memset(c, 0, sizeof *c);
  unsigned char *buf = NULL;
  size_t len = 0;
  HFDEA_CALL(slurp(path, &buf, &len));
  int rc = parse(path, buf, len, c);
  free(buf);
  if (rc != HFDEA_OK) {
    hfdea_checkpoint_release(c);
    return rc;
  }
  return HFDEA_OK;
}

/* Copy line `line` (no newline, at most DIFF_QUOTE chars) of text into out. */
static void quote_line(const char *text, size_t length, size_t start, char *out, size_t n) {
  size_t k = 0;
  while (start < length && (text[start] == ' ')) start++;
  while (start + k < length && text[start + k] != '\n' && k + 1 < n) {
    out[k] = text[start + k];
    k++;
  }
  out[k] = '\0';
}

int hfdea_checkpoint_match(const hfdea_checkpoint *c, const char *path, const char *text,
                           size_t length) {
  if (c->scenario_length == length && memcmp(c->scenario, text, length) == 0) return HFDEA_OK;
  /* the first differing line names the key */
  size_t i = 0, line_start = 0;
  int line = 1;
  while (i < length && i < c->scenario_length && text[i] == c->scenario[i]) {
    if (text[i] == '\n') {
      line++;
      line_start = i + 1;
    }
    i++;
  }
  char was[DIFF_QUOTE], now[DIFF_QUOTE];
  quote_line(c->scenario, c->scenario_length, line_start, was, sizeof was);
  quote_line(text, length, line_start, now, sizeof now);
  /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
  HFDEA_ERROR(HFDEA_ERR_INPUT,
              "%s: the checkpoint was written for another scenario: at line %d of the resolved "
              "scenario it has '%s', this run has '%s'. Resume with the same file and --set "
              "options, or start a new run in another directory", path, line, was, now);
}

void hfdea_checkpoint_release(hfdea_checkpoint *c) {
  free(c->scenario);
  free(c->field_stamps);
  free(c->y);
  free(c->yp);
  memset(c, 0, sizeof *c);
}
