/* Test helper: the one way tests start a program (the hfdea command):
 * spawn_start starts it with stdout and stderr to files or /dev/null (and an
 * optional address-space limit) and returns at once; spawn_run starts it,
 * waits and captures both streams.  Header-only (static inline functions: a
 * test that uses one of them does not warn about the others) so tests in
 * every folder can share it. */
#ifndef HFDEA_TEST_SPAWN_H
#define HFDEA_TEST_SPAWN_H

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct spawn_result {
  int exit_code; /* -1 if the program did not exit normally (crash, signal) */
  char *out;     /* captured stdout (NUL-terminated, malloc'ed)          */
  char *err;     /* captured stderr                                     */
} spawn_result;

/* Read a whole file into a new NUL-terminated string ("" if unreadable). */
static inline char *spawn_slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  if (!buf) return NULL;
  if (f) {
    size_t m;
    while ((m = fread(buf + n, 1, cap - n - 1, f)) > 0) {
      n += m;
      if (cap - n - 1 == 0) {
        cap *= 2;
        char *b = realloc(buf, cap);
        if (!b) break;
        buf = b;
      }
    }
    fclose(f);
  }
  buf[n] = '\0';
  return buf;
}

/* Start argv[0] with argv (NULL-terminated) and return its pid (-1 if the
 * fork failed) without waiting.
 *   out_path, err_path  in  files for stdout and stderr (truncated), NULL: /dev/null
 *   address_limit       in  bytes of address space for the child (RLIMIT_AS), 0: none */
static inline pid_t spawn_start(char *const argv[], const char *out_path, const char *err_path,
                                long address_limit) {
  fflush(NULL);
  pid_t pid = fork();
  if (pid == 0) {
    int fo = open(out_path ? out_path : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int fe = open(err_path ? err_path : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0) _exit(127);
    dup2(fo, 1);
    dup2(fe, 2);
    if (address_limit > 0) {
      struct rlimit lim = {(rlim_t)address_limit, (rlim_t)address_limit};
      if (setrlimit(RLIMIT_AS, &lim) != 0) _exit(127);
    }
    execv(argv[0], argv);
    _exit(127);
  }
  return pid;
}

/* Wait for child `pid`: its exit code, or -1 if it did not exit normally. */
static inline int spawn_wait(pid_t pid) {
  int status = 0;
  if (pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status))
    return WEXITSTATUS(status);
  return -1;
}

/* Run argv[0] with argv (NULL-terminated); `scratch` is a path prefix for the
 * capture files.  Returns the exit code (also in r->exit_code). */
static inline int spawn_run(char *const argv[], const char *scratch, spawn_result *r) {
  char out_path[4096 + 16], err_path[4096 + 16];
  snprintf(out_path, sizeof out_path, "%s.stdout", scratch);
  snprintf(err_path, sizeof err_path, "%s.stderr", scratch);
  r->exit_code = spawn_wait(spawn_start(argv, out_path, err_path, 0));
  r->out = spawn_slurp(out_path);
  r->err = spawn_slurp(err_path);
  remove(out_path);
  remove(err_path);
  return r->exit_code;
}

static inline void spawn_free(spawn_result *r) {
  free(r->out);
  free(r->err);
  r->out = r->err = NULL;
}

#endif /* HFDEA_TEST_SPAWN_H */
