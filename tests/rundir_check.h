/* Test helper: does a run directory's manifest (.hfdea-manifest, see
 * src/output/rundir.h) describe what is in the directory?  Read
 * independently of the library's reader: a line format this simple is
 * parsed here again, so a test does not check the code with itself.
 * Header-only (static functions), shared by the output, cli and
 * robustness tests. */
#ifndef HFDEA_TESTS_RUNDIR_CHECK_H
#define HFDEA_TESTS_RUNDIR_CHECK_H

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define RC_MANIFEST ".hfdea-manifest"
#define RC_MANIFEST_TEMP RC_MANIFEST ".tmp" /* the manifest mid-rewrite (atomic: temp, rename) */
enum { RC_PATH = 4096 };

typedef struct rc_list {
  int n, cap;
  char **items;
} rc_list;

static inline void rc_list_add(rc_list *l, const char *s) {
  if (l->n == l->cap) {
    l->cap = l->cap ? 2 * l->cap : 16;
    l->items = realloc(l->items, sizeof *l->items * (size_t)l->cap);
  }
  l->items[l->n++] = strdup(s);
}

static inline int rc_list_has(const rc_list *l, const char *s) {
  for (int i = 0; i < l->n; i++)
    if (!strcmp(l->items[i], s)) return 1;
  return 0;
}

static inline void rc_list_free(rc_list *l) {
  for (int i = 0; i < l->n; i++) free(l->items[i]);
  free(l->items);
  memset(l, 0, sizeof *l);
}

/* Every regular file and folder under root/rel, by path relative to root. */
static inline void rc_walk(const char *root, const char *rel, rc_list *files, rc_list *folders) {
  char dir[RC_PATH];
  snprintf(dir, sizeof dir, "%s%s%s", root, rel[0] ? "/" : "", rel);
  DIR *d = opendir(dir);
  if (!d) return;
  for (struct dirent *e; (e = readdir(d));) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    char sub[RC_PATH], path[RC_PATH + 300];
    snprintf(sub, sizeof sub, "%s%s%s", rel, rel[0] ? "/" : "", e->d_name);
    snprintf(path, sizeof path, "%s/%s", root, sub);
    struct stat st;
    if (lstat(path, &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      rc_list_add(folders, sub);
      rc_walk(root, sub, files, folders);
    } else {
      rc_list_add(files, sub);
    }
  }
  closedir(d);
}

/* The entries of dir's manifest by kind.  Returns 1 if it has one whose
 * first item is "hfdea-manifest 1". */
static inline int rc_read_manifest(const char *dir, rc_list *files, rc_list *folders, rc_list *runs) {
  char path[RC_PATH];
  snprintf(path, sizeof path, "%s/%s", dir, RC_MANIFEST);
  FILE *f = fopen(path, "r");
  if (!f) return 0;
  char line[RC_PATH];
  int items = 0, ok = 0;
  while (fgets(line, sizeof line, f)) {
    line[strcspn(line, "\r\n")] = '\0';
    if (!line[0] || line[0] == '#') continue;
    if (items++ == 0) ok = !strcmp(line, "hfdea-manifest 1");
    else if (!strncmp(line, "file ", 5)) rc_list_add(files, line + 5);
    else if (!strncmp(line, "folder ", 7)) rc_list_add(folders, line + 7);
    else if (!strncmp(line, "run ", 4)) rc_list_add(runs, line + 4);
  }
  fclose(f);
  return ok;
}

/* 1 if `path` lies inside one of the folders in `l` (or is one). */
static inline int rc_inside(const rc_list *l, const char *path) {
  for (int i = 0; i < l->n; i++) {
    const size_t n = strlen(l->items[i]);
    if (!strncmp(path, l->items[i], n) && (path[n] == '/' || path[n] == '\0')) return 1;
  }
  return 0;
}

/* A temporary of a listed file: NAME.tmp or NAME.tmp.tmp. */
static inline int rc_temp_of_listed(const rc_list *files, const char *path) {
  char base[RC_PATH];
  snprintf(base, sizeof base, "%s", path);
  for (int k = 0; k < 2; k++) {
    const size_t n = strlen(base);
    if (n < 4 || strcmp(base + n - 4, ".tmp") != 0) return 0;
    base[n - 4] = '\0';
    if (rc_list_has(files, base)) return 1;
  }
  return 0;
}

/* Does dir's manifest describe what is in dir?
 *   user    NULL-terminated paths (relative) of files that are the user's:
 *           they must be there and must not be listed (may be NULL)
 *   killed  0: exactly -- every file and folder there is listed (sub-runs
 *           by their own manifests), every listed one is there;
 *           1: a run killed at any moment -- also allowed are temporaries
 *           of listed files and of the manifest itself, the last listed file missing (listed just
 *           before it was to be created), empty unlisted folders (made just
 *           before they were to be listed)
 * Prints each disagreement to stderr; returns 1 if there is none. */
static inline int rc_manifest_consistent(const char *dir, const char *const *user, int killed) {
  rc_list files = {0}, folders = {0}, runs = {0}, have_files = {0}, have_folders = {0};
  int ok = rc_read_manifest(dir, &files, &folders, &runs);
  if (!ok) fprintf(stderr, "%s: no valid %s\n", dir, RC_MANIFEST);
  rc_walk(dir, "", &have_files, &have_folders);
  for (int i = 0; ok && user && user[i]; i++)
    if (!rc_list_has(&have_files, user[i]) || rc_list_has(&files, user[i])) {
      fprintf(stderr, "%s: the user's file %s is gone or listed\n", dir, user[i]);
      ok = 0;
    }
  for (int i = 0; ok && i < have_files.n; i++) {
    const char *p = have_files.items[i];
    int user_file = 0;
    for (int k = 0; user && user[k]; k++) user_file |= !strcmp(user[k], p);
    if (!strcmp(p, RC_MANIFEST) || user_file || rc_list_has(&files, p) || rc_inside(&runs, p) ||
        (killed && (rc_temp_of_listed(&files, p) || !strcmp(p, RC_MANIFEST_TEMP))))
      continue;
    fprintf(stderr, "%s: %s is there but not listed\n", dir, p);
    ok = 0;
  }
  for (int i = 0; ok && i < have_folders.n; i++) {
    const char *p = have_folders.items[i];
    char probe[RC_PATH + 8];
    snprintf(probe, sizeof probe, "%s/", p);
    int holds_user = 0;
    for (int k = 0; user && user[k]; k++) holds_user |= !strncmp(user[k], probe, strlen(probe));
    int empty = 1;
    for (int k = 0; k < have_files.n && empty; k++)
      empty = strncmp(have_files.items[k], probe, strlen(probe)) != 0;
    if (rc_list_has(&folders, p) || rc_inside(&runs, p) || holds_user || (killed && empty))
      continue;
    fprintf(stderr, "%s: folder %s is there but not listed\n", dir, p);
    ok = 0;
  }
  for (int i = 0; ok && i < files.n; i++)
    if (!rc_list_has(&have_files, files.items[i]) && !(killed && i == files.n - 1)) {
      fprintf(stderr, "%s: %s is listed but not there\n", dir, files.items[i]);
      ok = 0;
    }
  for (int i = 0; ok && i < folders.n; i++)
    if (!rc_list_has(&have_folders, folders.items[i])) {
      fprintf(stderr, "%s: folder %s is listed but not there\n", dir, folders.items[i]);
      ok = 0;
    }
  for (int i = 0; ok && i < runs.n; i++) {
    char sub[RC_PATH], man[RC_PATH + 32];
    snprintf(sub, sizeof sub, "%s/%s", dir, runs.items[i]);
    snprintf(man, sizeof man, "%s/%s", sub, RC_MANIFEST);
    struct stat st;
    if (stat(man, &st) == 0) ok = rc_manifest_consistent(sub, NULL, killed);
    else if (!killed) {
      fprintf(stderr, "%s: sub-run %s has no manifest\n", dir, runs.items[i]);
      ok = 0;
    }
  }
  rc_list_free(&files);
  rc_list_free(&folders);
  rc_list_free(&runs);
  rc_list_free(&have_files);
  rc_list_free(&have_folders);
  return ok;
}

/* 1 if dir holds a regular file `rel`. */
static inline int rc_exists(const char *dir, const char *rel) {
  char path[RC_PATH];
  snprintf(path, sizeof path, "%s/%s", dir, rel);
  struct stat st;
  return lstat(path, &st) == 0;
}

/* Write `text` into dir/rel. */
static inline void rc_write(const char *dir, const char *rel, const char *text) {
  char path[RC_PATH];
  snprintf(path, sizeof path, "%s/%s", dir, rel);
  FILE *f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

#endif /* HFDEA_TESTS_RUNDIR_CHECK_H */
