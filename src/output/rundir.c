/* The run directory (rundir.h): its manifest, the clean-up of the previous
 * run, path joining and folder creation, atomic whole-file writes, rank
 * gating.  Deleting is the dangerous part, so it is narrow: only regular
 * files and empty folders a valid manifest names, found with lstat (a
 * symbolic link is never followed nor removed), and only after every input
 * check of the run has passed (hfdea_study_run opens the directory last). */
#include "output/rundir.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/schema.h"

enum {
  RUNDIR_PATH = 4096,     /* longest full path of a file in the directory        */
  RUNDIR_REL = 1024,      /* longest relative path in a manifest                 */
  RUNDIR_TEXT = 256,      /* longest header value (scenario name, version, ...)  */
  RUNDIR_STAMP = 64,      /* "2025-01-01T12:00:00Z exit 3"                      */
  MANIFEST_VERSION = 1,   /* the format this code reads and writes               */
  SUB_RUN_DEPTH = 4,      /* sub-runs inside sub-runs cleaned at most this deep  */
  FOREIGN_SHOWN = 3       /* names quoted when a foreign directory is refused    */
};
static const char MANIFEST_MAGIC[] = "hfdea-manifest";

typedef enum entry_kind { ENTRY_FILE, ENTRY_FOLDER, ENTRY_RUN, ENTRY_KINDS } entry_kind;
static const char *const entry_words[ENTRY_KINDS] = {"file", "folder", "run"};

typedef struct entry {
  entry_kind kind;
  char *path; /* relative, owned */
} entry;

/* What a manifest holds: read from disk, or this run's. */
typedef struct manifest {
  char version[RUNDIR_TEXT], scenario[RUNDIR_TEXT], study[RUNDIR_TEXT];
  char started[RUNDIR_STAMP], resumed[RUNDIR_STAMP], finished[RUNDIR_STAMP];
  entry *entries;
  int n, cap;
} manifest;

struct hfdea_rundir {
  char dir[RUNDIR_PATH];       /* "" for a run without files                  */
  hfdea_rundir_mode mode;
  int writer;
  int files;   /* 1: the run has a directory on disk; 0: it keeps its results only */
  int written; /* the manifest on disk is this run's (RESUME: after the first write) */
  manifest m;
  hfdea_out_store *store;      /* the results kept in memory, or NULL           */
  hfdea_out_store *closed;     /* tables written to files and closed, their rows
                                  kept to be read back (rundir_table.c), or NULL */
  hfdea_rundir *parent;        /* a sub-run's parent: gets the store at the end */
  char rel[RUNDIR_REL];        /* ... under this name                           */
};

/* ---- small pieces ------------------------------------------------------- */

static void copy_text(char *out, size_t n, const char *text) {
  snprintf(out, n, "%s", text ? text : "");
  /* one line per item: no control characters in a header value */
  for (char *p = out; *p; p++)
    if ((unsigned char)*p < 0x20 || *p == 0x7f) *p = '?';
}

static void utc_now(char *out, size_t n) {
  const time_t now = time(NULL);
  struct tm tm;
  if (gmtime_r(&now, &tm)) strftime(out, n, "%Y-%m-%dT%H:%M:%SZ", &tm);
  else snprintf(out, n, "unknown");
}

/* 1 if `p` is a path the manifest may hold: relative, no '.', '..' or empty
 * part, printable, short. */
static int valid_rel(const char *p) {
  const size_t len = strlen(p);
  if (len == 0 || len >= RUNDIR_REL || p[0] == '/' || p[len - 1] == '/') return 0;
  for (const char *c = p; *c; c++)
    if ((unsigned char)*c < 0x20 || *c == 0x7f || *c == '\\') return 0;
  for (const char *part = p; part;) {
    const char *slash = strchr(part, '/');
    const size_t n = slash ? (size_t)(slash - part) : strlen(part);
    if (n == 0 || (n == 1 && part[0] == '.') || (n == 2 && part[0] == '.' && part[1] == '.'))
      return 0;
    part = slash ? slash + 1 : NULL;
  }
  return 1;
}

static int join(char *out, size_t n, const char *dir, const char *rel, const char *suffix) {
  const int len = snprintf(out, n, "%s/%s%s", dir, rel, suffix);
  if (len < 0 || (size_t)len >= n)
    HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s/%s%s", dir, rel, suffix);
  return HFDEA_OK;
}

static void manifest_release(manifest *m) {
  for (int i = 0; i < m->n; i++) free(m->entries[i].path);
  free(m->entries);
  memset(m, 0, sizeof *m);
}

static int manifest_find(const manifest *m, entry_kind kind, const char *rel) {
  for (int i = 0; i < m->n; i++)
    if (m->entries[i].kind == kind && !strcmp(m->entries[i].path, rel)) return i;
  return -1;
}

static int manifest_append(manifest *m, entry_kind kind, const char *rel) {
  if (m->n == m->cap) {
    const int cap = m->cap ? 2 * m->cap : 16;
    entry *e = realloc(m->entries, sizeof *e * (size_t)cap);
    if (!e) HFDEA_ERROR(HFDEA_ERR_MEMORY, "manifest of %d entries", cap);
    m->entries = e;
    m->cap = cap;
  }
  char *copy = strdup(rel);
  if (!copy) HFDEA_ERROR(HFDEA_ERR_MEMORY, "manifest entry");
  m->entries[m->n++] = (entry){kind, copy};
  return HFDEA_OK;
}

/* ---- the manifest on disk ------------------------------------------------ */

static int write_manifest_text(FILE *f, void *ctx) {
  const manifest *m = ctx;
  fprintf(f, "# hfdea run directory manifest: the files, folders and sub-runs the run\n"
             "# below wrote here (paths relative to this directory).  The next `hfdea\n"
             "# run` into this directory deletes exactly these before it starts, and\n"
             "# nothing else.\n");
  fprintf(f, "%s %d\nversion %s\nscenario %s\nstudy %s\nstarted %s\n", MANIFEST_MAGIC,
          MANIFEST_VERSION, m->version, m->scenario, m->study, m->started);
  if (m->resumed[0]) fprintf(f, "resumed %s\n", m->resumed);
  if (m->finished[0]) fprintf(f, "finished %s\n", m->finished);
  for (int i = 0; i < m->n; i++)
    fprintf(f, "%s %s\n", entry_words[m->entries[i].kind], m->entries[i].path);
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

static int save(hfdea_rundir *rd) {
  if (!rd->files) return HFDEA_OK; /* nothing on disk to list */
  char path[RUNDIR_PATH];
  HFDEA_CALL(join(path, sizeof path, rd->dir, HFDEA_FILE_MANIFEST, ""));
  HFDEA_CALL(hfdea_output_write_atomic(path, write_manifest_text, &rd->m));
  rd->written = 1;
  return HFDEA_OK;
}

/* One "key value" line of a manifest into m.  0 if it is not valid. */
static int parse_item(manifest *m, const char *key, const char *value, int *ok) {
  struct {
    const char *key;
    char *field;
    size_t size;
  } header[] = {{"version", m->version, sizeof m->version},
                {"scenario", m->scenario, sizeof m->scenario},
                {"study", m->study, sizeof m->study},
                {"started", m->started, sizeof m->started},
                {"resumed", m->resumed, sizeof m->resumed},
                {"finished", m->finished, sizeof m->finished}};
  *ok = 1;
  for (size_t i = 0; i < sizeof header / sizeof header[0]; i++)
    if (!strcmp(key, header[i].key)) {
      copy_text(header[i].field, header[i].size, value);
      return HFDEA_OK;
    }
  for (int k = 0; k < ENTRY_KINDS; k++)
    if (!strcmp(key, entry_words[k])) {
      if (!valid_rel(value)) {
        *ok = 0;
        return HFDEA_OK;
      }
      return manifest_append(m, (entry_kind)k, value);
    }
  return HFDEA_OK; /* a key of a later format version: nothing to delete by it */
}

/* Read DIR/.hfdea-manifest.
 *   exists  out  0 if there is none (m empty, HFDEA_OK)
 * HFDEA_ERR_INPUT naming the line if it is not an hfdea manifest. */
static int read_manifest(const char *dir, manifest *m, int *exists) {
  memset(m, 0, sizeof *m);
  *exists = 0;
  char path[RUNDIR_PATH];
  HFDEA_CALL(join(path, sizeof path, dir, HFDEA_FILE_MANIFEST, ""));
  FILE *f = fopen(path, "r");
  if (!f) {
    if (errno == ENOENT) return HFDEA_OK;
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot read %s: %s", path, strerror(errno));
  }
  *exists = 1;
  char *line = NULL, bad[RUNDIR_TEXT] = "";
  size_t cap = 0;
  int number = 0, items = 0, rc = HFDEA_OK, ok = 1;
  ssize_t len;
  while (rc == HFDEA_OK && ok && (len = getline(&line, &cap, f)) >= 0) {
    number++;
    while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
    if (len == 0 || line[0] == '#') continue;
    char *space = strchr(line, ' ');
    const char *value = space ? space + 1 : "";
    if (space) *space = '\0';
    if (items++ == 0) ok = !strcmp(line, MANIFEST_MAGIC) && atoi(value) == MANIFEST_VERSION;
    else rc = parse_item(m, line, value, &ok);
    if (!ok) snprintf(bad, sizeof bad, "%s%s%.200s", line, space ? " " : "", value);
  }
  free(line);
  fclose(f);
  if (rc == HFDEA_OK && ok && items == 0) {
    ok = 0;
    snprintf(bad, sizeof bad, "(no items)");
  }
  if (rc != HFDEA_OK || !ok) manifest_release(m);
  HFDEA_CALL(rc);
  if (!ok)
    HFDEA_ERROR(HFDEA_ERR_INPUT,
                "%s:%d: not an hfdea manifest (found '%s'; expected '%s %d' first, then "
                "items with relative paths)", path, number, bad, MANIFEST_MAGIC,
                MANIFEST_VERSION);
  return HFDEA_OK;
}

/* ---- cleaning up the previous run ------------------------------------------ */

static void remove_regular(const char *path) {
  struct stat st;
  if (lstat(path, &st) == 0 && S_ISREG(st.st_mode)) unlink(path);
}

static int clean(const char *dir, const manifest *m, int depth);

/* A sub-run: its own manifest's entries, its manifest, then the folder if
 * that leaves it empty. */
static int clean_run(const char *dir, const char *rel, int depth) {
  char sub[RUNDIR_PATH], path[RUNDIR_PATH];
  struct stat st;
  HFDEA_CALL(join(sub, sizeof sub, dir, rel, ""));
  if (lstat(sub, &st) != 0 || !S_ISDIR(st.st_mode) || depth >= SUB_RUN_DEPTH) return HFDEA_OK;
  manifest m;
  int exists = 0;
  if (read_manifest(sub, &m, &exists) != HFDEA_OK) {
    hfdea_error_clear(); /* not hfdea's after all: keep what is in it */
    return HFDEA_OK;
  }
  int rc = exists ? clean(sub, &m, depth + 1) : HFDEA_OK;
  manifest_release(&m);
  HFDEA_CALL(rc);
  if (exists) {
    HFDEA_CALL(join(path, sizeof path, sub, HFDEA_FILE_MANIFEST, ""));
    remove_regular(path);
  }
  /* a kill during the sub-run's manifest rewrite leaves its temporary */
  HFDEA_CALL(join(path, sizeof path, sub, HFDEA_FILE_MANIFEST, HFDEA_TEMP_SUFFIX));
  remove_regular(path);
  rmdir(sub); /* fails, as it should, if anything else is in it */
  return HFDEA_OK;
}

/* Delete what m lists, newest first (files before the folders holding them). */
static int clean(const char *dir, const manifest *m, int depth) {
  char path[RUNDIR_PATH];
  static const char *const suffixes[] = {"", HFDEA_TEMP_SUFFIX,
                                         HFDEA_TEMP_SUFFIX HFDEA_TEMP_SUFFIX};
  for (int i = m->n - 1; i >= 0; i--) {
    const entry *e = &m->entries[i];
    if (e->kind == ENTRY_RUN) {
      HFDEA_CALL(clean_run(dir, e->path, depth));
    } else if (e->kind == ENTRY_FOLDER) {
      HFDEA_CALL(join(path, sizeof path, dir, e->path, ""));
      struct stat st;
      if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode)) rmdir(path);
    } else {
      for (size_t k = 0; k < sizeof suffixes / sizeof suffixes[0]; k++) {
        HFDEA_CALL(join(path, sizeof path, dir, e->path, suffixes[k]));
        remove_regular(path);
      }
    }
  }
  return HFDEA_OK;
}

/* What a directory holds besides a manifest: its entry count and the first
 * names (sorted) for the message. */
static int list_foreign(const char *dir, int *count, char *names, size_t n) {
  *count = 0;
  names[0] = '\0';
  DIR *d = opendir(dir);
  if (!d) HFDEA_ERROR(HFDEA_ERR_IO, "cannot list %s: %s", dir, strerror(errno));
  char shown[FOREIGN_SHOWN][RUNDIR_TEXT];
  int n_shown = 0;
  for (struct dirent *e; (e = readdir(d));) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    if (!strcmp(e->d_name, HFDEA_FILE_MANIFEST HFDEA_TEMP_SUFFIX))
      continue; /* hfdea's: a run killed while it wrote its first manifest */
    (*count)++;
    char name[RUNDIR_TEXT], path[RUNDIR_PATH];
    struct stat st;
    const int len = snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    const int folder = len > 0 && (size_t)len < sizeof path && lstat(path, &st) == 0 &&
                       S_ISDIR(st.st_mode);
    snprintf(name, sizeof name, "%.*s%s", RUNDIR_TEXT - 2, e->d_name, folder ? "/" : "");
    /* keep the FOREIGN_SHOWN smallest names, sorted (insertion) */
    int at = n_shown;
    while (at > 0 && strcmp(name, shown[at - 1]) < 0) at--;
    if (at >= FOREIGN_SHOWN) continue;
    if (n_shown < FOREIGN_SHOWN) n_shown++;
    for (int k = n_shown - 1; k > at; k--) memcpy(shown[k], shown[k - 1], sizeof shown[k]);
    memcpy(shown[at], name, sizeof name);
  }
  closedir(d);
  size_t used = 0;
  for (int k = 0; k < n_shown && used < n; k++)
    used += (size_t)snprintf(names + used, n - used, "%s%s", k ? ", " : "", shown[k]);
  if (*count > n_shown && used < n)
    snprintf(names + used, n - used, " and %d more", *count - n_shown);
  return HFDEA_OK;
}

/* NEW / FORCE: make the directory the new run's. */
static int take_over(hfdea_rundir *rd) {
  HFDEA_CALL(hfdea_output_mkdir(rd->dir));
  manifest old;
  int exists = 0;
  int rc = read_manifest(rd->dir, &old, &exists);
  if (rc == HFDEA_ERR_INPUT && rd->mode == HFDEA_RUNDIR_FORCE) {
    hfdea_error_clear(); /* --force: not ours, so nothing of it is deleted */
    exists = 0;
    rc = HFDEA_OK;
  } else if (rc == HFDEA_ERR_INPUT) {
    char why[RUNDIR_PATH];
    snprintf(why, sizeof why, "%s", hfdea_error_message());
    hfdea_error_clear(); /* one message: what is wrong, and what to do */
    HFDEA_ERROR(rc, "%s. Nothing in %s was deleted or overwritten. Use --force to write into "
                "it anyway (deleting nothing), or -o another directory", why, rd->dir);
  }
  HFDEA_CALL(rc);
  if (!exists && rd->mode == HFDEA_RUNDIR_NEW) {
    int count = 0;
    char names[FOREIGN_SHOWN * RUNDIR_TEXT + 32];
    HFDEA_CALL(list_foreign(rd->dir, &count, names, sizeof names));
    if (count > 0)
      HFDEA_ERROR(HFDEA_ERR_INPUT,
                  "output directory %s is not empty (it holds %s) and has no %s, so hfdea did "
                  "not write it; nothing in it was changed. Use --force to write this run into "
                  "it anyway (files of the same names are overwritten, nothing else is "
                  "deleted), or -o another directory", rd->dir, names, HFDEA_FILE_MANIFEST);
  }
  if (exists) {
    rc = clean(rd->dir, &old, 0);
    manifest_release(&old);
    HFDEA_CALL(rc);
  }
  return save(rd);
}

/* RESUME: continue the manifest there (if any); the disk is left alone
 * until the resumed run writes. */
static int continue_run(hfdea_rundir *rd) {
  manifest old;
  int exists = 0;
  HFDEA_CALL(read_manifest(rd->dir, &old, &exists));
  if (!exists) return HFDEA_OK;
  /* this run's header, the old run's start and files */
  memcpy(rd->m.started, old.started, sizeof old.started);
  rd->m.entries = old.entries;
  rd->m.n = old.n;
  rd->m.cap = old.cap;
  return HFDEA_OK;
}

/* ---- the interface ------------------------------------------------------- */

int hfdea_rundir_open(const char *path, hfdea_rundir_mode mode, const hfdea_rundir_info *info,
                      int writer, hfdea_rundir **out) {
  *out = NULL;
  if (!path || !path[0]) HFDEA_ERROR(HFDEA_ERR_INPUT, "no output directory given");
  hfdea_rundir *rd = calloc(1, sizeof *rd);
  if (!rd) HFDEA_ERROR(HFDEA_ERR_MEMORY, "run directory");
  if (snprintf(rd->dir, sizeof rd->dir, "%s", path) >= (int)sizeof rd->dir) {
    free(rd);
    HFDEA_ERROR(HFDEA_ERR_IO, "output directory path too long: %s", path);
  }
  rd->mode = mode;
  rd->writer = writer;
  rd->files = 1;
  copy_text(rd->m.version, sizeof rd->m.version, info ? info->version : "");
  copy_text(rd->m.scenario, sizeof rd->m.scenario, info ? info->scenario : "");
  copy_text(rd->m.study, sizeof rd->m.study, info ? info->study : "");
  utc_now(rd->m.started, sizeof rd->m.started);
  int rc = HFDEA_OK;
  if (writer && mode == HFDEA_RUNDIR_RESUME) {
    rc = continue_run(rd);
    if (rc == HFDEA_OK) utc_now(rd->m.resumed, sizeof rd->m.resumed);
  } else if (writer) {
    rc = take_over(rd);
  }
  if (rc != HFDEA_OK) {
    hfdea_rundir_free(&rd);
    return rc; /* the trace says why */
  }
  *out = rd;
  return HFDEA_OK;
}

/* List (kind, rel) and rewrite the manifest, unless it is listed already. */
static int add_entry(hfdea_rundir *rd, entry_kind kind, const char *rel) {
  if (!valid_rel(rel))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "'%s' is not a path inside the output directory", rel);
  if (manifest_find(&rd->m, kind, rel) >= 0 && rd->written) return HFDEA_OK;
  if (manifest_find(&rd->m, kind, rel) < 0) HFDEA_CALL(manifest_append(&rd->m, kind, rel));
  return save(rd);
}

/* 1 if path is a folder with nothing in it. */
static int empty_folder(const char *path) {
  DIR *d = opendir(path);
  if (!d) return 0;
  int empty = 1;
  for (struct dirent *e; empty && (e = readdir(d));)
    empty = !strcmp(e->d_name, ".") || !strcmp(e->d_name, "..");
  closedir(d);
  return empty;
}

/* Create the folders of rel (its parents), listing those made now, and an
 * empty one found there: a run killed between its mkdir and the manifest's
 * rewrite leaves it unlisted, and it holds nothing of the user's.  A folder
 * with something in it is not this run's and stays unlisted. */
static int make_folders(hfdea_rundir *rd, const char *rel) {
  char prefix[RUNDIR_REL], path[RUNDIR_PATH];
  for (const char *slash = strchr(rel, '/'); slash; slash = strchr(slash + 1, '/')) {
    const size_t n = (size_t)(slash - rel);
    if (n >= sizeof prefix) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "path too long: %s", rel);
    memcpy(prefix, rel, n);
    prefix[n] = '\0';
    HFDEA_CALL(join(path, sizeof path, rd->dir, prefix, ""));
    if (mkdir(path, 0777) == 0 ||
        (errno == EEXIST && manifest_find(&rd->m, ENTRY_FOLDER, prefix) < 0 &&
         empty_folder(path))) {
      HFDEA_CALL(add_entry(rd, ENTRY_FOLDER, prefix));
    } else {
      struct stat st;
      if (errno != EEXIST || stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        HFDEA_ERROR(HFDEA_ERR_IO, "cannot create the folder %s: %s", path,
                    errno == EEXIST ? "a file of that name is in the way" : strerror(errno));
    }
  }
  return HFDEA_OK;
}

int hfdea_rundir_open_memory(const hfdea_rundir_info *info, hfdea_rundir **out) {
  *out = NULL;
  hfdea_rundir *rd = calloc(1, sizeof *rd);
  if (rd) rd->store = hfdea_out_store_create();
  if (!rd || !rd->store) {
    free(rd);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "run results");
  }
  rd->writer = 1;
  copy_text(rd->m.version, sizeof rd->m.version, info ? info->version : "");
  copy_text(rd->m.scenario, sizeof rd->m.scenario, info ? info->scenario : "");
  copy_text(rd->m.study, sizeof rd->m.study, info ? info->study : "");
  *out = rd;
  return HFDEA_OK;
}

int hfdea_rundir_keep(hfdea_rundir *rd) {
  if (!rd->store && !(rd->store = hfdea_out_store_create()))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "run results");
  return HFDEA_OK;
}

int hfdea_rundir_open_run(hfdea_rundir *parent, const char *rel, const hfdea_rundir_info *info,
                          hfdea_rundir **out) {
  *out = NULL;
  char path[RUNDIR_PATH];
  if (!valid_rel(rel) || strchr(rel, '/'))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "'%s' is not a folder name", rel);
  if (!parent->files) {
    HFDEA_CALL(hfdea_rundir_open_memory(info, out));
  } else {
    HFDEA_CALL(join(path, sizeof path, parent->dir, rel, ""));
    if (parent->writer) HFDEA_CALL(add_entry(parent, ENTRY_RUN, rel));
    const hfdea_rundir_mode mode =
        parent->mode == HFDEA_RUNDIR_FORCE ? HFDEA_RUNDIR_FORCE : HFDEA_RUNDIR_NEW;
    HFDEA_CALL(hfdea_rundir_open(path, mode, info, 1, out));
    if (parent->store && hfdea_rundir_keep(*out) != HFDEA_OK) {
      hfdea_rundir_free(out);
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "results of %s", rel);
    }
  }
  if (parent->store) { /* its results go to the parent's when it is freed */
    (*out)->parent = parent;
    snprintf((*out)->rel, sizeof (*out)->rel, "%s", rel);
  }
  return HFDEA_OK;
}

int hfdea_rundir_add_run(hfdea_rundir *rd, const char *rel) {
  if (!rd->writer) return HFDEA_OK;
  HFDEA_CALL(add_entry(rd, ENTRY_RUN, rel));
  return HFDEA_OK;
}

int hfdea_rundir_add_runs(hfdea_rundir *rd, const char *const *rel, int n) {
  if (!rd->writer || n <= 0) return HFDEA_OK;
  for (int i = 0; i < n; i++) {
    if (!valid_rel(rel[i]) || strchr(rel[i], '/'))
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "'%s' is not a folder name", rel[i]);
    if (manifest_find(&rd->m, ENTRY_RUN, rel[i]) < 0)
      HFDEA_CALL(manifest_append(&rd->m, ENTRY_RUN, rel[i]));
  }
  return save(rd);
}

int hfdea_rundir_run_finished(const hfdea_rundir *rd, const char *rel, int *exit_status) {
  char sub[RUNDIR_PATH];
  *exit_status = 0;
  if (!valid_rel(rel) || join(sub, sizeof sub, rd->dir, rel, "") != HFDEA_OK) {
    hfdea_error_clear();
    return 0;
  }
  manifest m;
  int exists = 0;
  if (read_manifest(sub, &m, &exists) != HFDEA_OK) {
    hfdea_error_clear(); /* not a finished run of ours */
    return 0;
  }
  const char *exit_word = strstr(m.finished, " exit ");
  const int finished = exists && m.finished[0] && exit_word;
  if (finished) *exit_status = atoi(exit_word + strlen(" exit "));
  manifest_release(&m);
  return finished;
}

int hfdea_rundir_writes(const hfdea_rundir *rd) { return rd->writer; }

int hfdea_rundir_has_files(const hfdea_rundir *rd) { return rd->writer && rd->files; }

hfdea_out_store *hfdea_rundir_store(const hfdea_rundir *rd) { return rd->store; }

hfdea_out_store *hfdea_rundir_closed(const hfdea_rundir *rd) { return rd->closed; }

int hfdea_rundir_keep_closed(hfdea_rundir *rd, struct hfdea_out_table *t) {
  if (!rd->closed && !(rd->closed = hfdea_out_store_create())) {
    hfdea_out_table_free(&t);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "a closed table's rows");
  }
  return hfdea_out_store_add_table(rd->closed, t); /* frees t on failure */
}

void hfdea_rundir_forget_closed(hfdea_rundir *rd, const char *rel) {
  hfdea_out_store_remove_table(rd->closed, rel);
}

hfdea_out_store *hfdea_rundir_take_store(hfdea_rundir *rd) {
  hfdea_out_store *st = rd->store;
  rd->store = NULL;
  return st;
}

const char *hfdea_rundir_dir(const hfdea_rundir *rd) { return rd->dir; }

int hfdea_rundir_path(const hfdea_rundir *rd, const char *rel, char *out, size_t n) {
  return join(out, n, rd->dir, rel, "");
}

int hfdea_rundir_claim(hfdea_rundir *rd, const char *rel, char *out, size_t n) {
  if (!rd->writer)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%s: this process does not write the output directory", rel);
  if (!rd->files)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%s: the run has no output directory", rel);
  HFDEA_CALL(join(out, n, rd->dir, rel, ""));
  HFDEA_CALL(make_folders(rd, rel));
  HFDEA_CALL(add_entry(rd, ENTRY_FILE, rel));
  return HFDEA_OK;
}

int hfdea_rundir_begin(hfdea_rundir *rd, const char *rel, char *tmp, size_t n) {
  HFDEA_CALL(hfdea_rundir_claim(rd, rel, tmp, n));
  HFDEA_CALL(join(tmp, n, rd->dir, rel, HFDEA_TEMP_SUFFIX));
  return HFDEA_OK;
}

int hfdea_rundir_commit(hfdea_rundir *rd, const char *rel, int rc) {
  if (!rd->writer || !rd->files) return rc;
  char tmp[RUNDIR_PATH], path[RUNDIR_PATH];
  HFDEA_CALL(join(tmp, sizeof tmp, rd->dir, rel, HFDEA_TEMP_SUFFIX));
  HFDEA_CALL(join(path, sizeof path, rd->dir, rel, ""));
  if (rc != HFDEA_OK) {
    remove(tmp);
    return rc;
  }
  if (rename(tmp, path) != 0)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
  return HFDEA_OK;
}

/* The text a whole-file writer made, for hfdea_output_write_atomic. */
typedef struct kept_bytes {
  const char *text;
  size_t n;
} kept_bytes;

static int write_bytes(FILE *f, void *ctx) {
  const kept_bytes *b = ctx;
  return fwrite(b->text, 1, b->n, f) == b->n ? HFDEA_OK : HFDEA_ERR_IO;
}

/* Keep `rel` in the store: write(f, ctx) into memory once, then (with
 * files) the same bytes into the file, so the two are the same text. */
static int write_kept(hfdea_rundir *rd, const char *rel, int (*write)(FILE *f, void *ctx),
                      void *ctx) {
  char *text = NULL;
  size_t n = 0;
  FILE *f = open_memstream(&text, &n);
  if (!f) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s in memory", rel);
  int rc = write(f, ctx);
  if (fclose(f) != 0 && rc == HFDEA_OK)
    rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "%s in memory", rel);
  if (rc == HFDEA_OK) rc = hfdea_out_store_add_text(rd->store, rel, text, n);
  if (rc == HFDEA_OK && rd->files) {
    char path[RUNDIR_PATH];
    kept_bytes b = {text, n};
    rc = hfdea_rundir_claim(rd, rel, path, sizeof path);
    if (rc == HFDEA_OK) rc = hfdea_output_write_atomic(path, write_bytes, &b);
  }
  free(text);
  return rc;
}

int hfdea_rundir_write(hfdea_rundir *rd, const char *rel, int (*write)(FILE *f, void *ctx),
                       void *ctx) {
  if (!rd->writer) return HFDEA_OK;
  if (rd->store) return write_kept(rd, rel, write, ctx);
  char path[RUNDIR_PATH];
  HFDEA_CALL(hfdea_rundir_claim(rd, rel, path, sizeof path));
  HFDEA_CALL(hfdea_output_write_atomic(path, write, ctx));
  return HFDEA_OK;
}

int hfdea_rundir_finish(hfdea_rundir *rd, int exit_status) {
  if (!rd->writer || !rd->written) return HFDEA_OK;
  char now[RUNDIR_STAMP / 2];
  utc_now(now, sizeof now);
  snprintf(rd->m.finished, sizeof rd->m.finished, "%s exit %d", now, exit_status);
  HFDEA_CALL(save(rd));
  return HFDEA_OK;
}

void hfdea_rundir_free(hfdea_rundir **rd) {
  if (!rd || !*rd) return;
  /* a sub-run's results become its parent's (out of memory: they are lost,
   * as the parent's copy of the point's rows is already made) */
  if ((*rd)->parent && (*rd)->parent->store && (*rd)->store &&
      hfdea_out_store_add_child((*rd)->parent->store, (*rd)->rel, &(*rd)->store) != HFDEA_OK)
    hfdea_error_clear();
  hfdea_out_store_free(&(*rd)->store);
  hfdea_out_store_free(&(*rd)->closed);
  manifest_release(&(*rd)->m);
  free(*rd);
  *rd = NULL;
}
