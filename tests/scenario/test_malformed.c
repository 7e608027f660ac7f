/* Every malformed scenario is rejected by `hfdea run FILE -o DIR` with exit
 * code 2, a message naming FILE:line:column: and the key path stated on the
 * file's first line ("# expect: L:C key.path"), and nothing written to DIR.
 * Generated cases (binary garbage, a 10 MB file, an empty file, very deep
 * nesting, thousands of unknown keys) carry their expectations here.
 *
 * usage: test_malformed HFDEA_EXECUTABLE MALFORMED_DIR */
#define _XOPEN_SOURCE 700

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "spawn.h"
#include "workdir.h"

enum { BIG_FILE_BYTES = 10 * 1024 * 1024, DEEP_LEVELS = 100000, MANY_KEYS = 50000,
       MAX_FILES = 512, PATH_BYTES = 4096 };
#define TIME_LIMIT_S 20.0 /* no case may take longer (no hangs) */

static int failures_ = 0;

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

/* Run one case and check everything; `expect` is "L:C key.path". */
static void run_case(const char *hfdea, const char *file, const char *expect) {
  const char *base = strrchr(file, '/') ? strrchr(file, '/') + 1 : file;
  char outdir[PATH_BYTES], scratch[PATH_BYTES], want[PATH_BYTES], loc[64], key[256];
  snprintf(outdir, sizeof outdir, "malformed_out/%s.d", base);
  snprintf(scratch, sizeof scratch, "malformed_out/%s", base);
  if (sscanf(expect, "%63s %255s", loc, key) != 2) {
    printf("FAIL %s: bad expectation '%s'\n", base, expect);
    failures_++;
    return;
  }
  snprintf(want, sizeof want, "%s:%s: %s", base, loc, key);
  char *argv[] = {(char *)hfdea, "run", (char *)file, "-o", outdir, NULL};
  spawn_result r;
  clock_t t0 = clock();
  spawn_run(argv, scratch, &r);
  double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
  int ok = 1;
  if (r.exit_code != 2) {
    printf("FAIL %s: exit code %d, expected 2\n", base, r.exit_code);
    ok = 0;
  }
  if (!strstr(r.err, want)) {
    printf("FAIL %s: stderr lacks '%s'\n", base, want);
    ok = 0;
  }
  if (exists(outdir)) {
    printf("FAIL %s: the output directory was created\n", base);
    ok = 0;
  }
  if (secs > TIME_LIMIT_S) {
    printf("FAIL %s: took %.1f s\n", base, secs);
    ok = 0;
  }
  if (!ok) {
    printf("---- stderr of %s:\n%.2000s----\n", base, r.err);
    failures_++;
  } else {
    printf("ok   %s (%s)\n", base, want);
  }
  spawn_free(&r);
}

static int cmp_names(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

static void write_file(const char *path, const char *data, size_t n) {
  FILE *f = fopen(path, "wb");
  if (!f || fwrite(data, 1, n, f) != n) {
    printf("FAIL cannot write %s\n", path);
    failures_++;
  }
  if (f) fclose(f);
}

static void generated_cases(const char *hfdea) {
  /* a zero-byte file */
  write_file("malformed_out/gen_zero_bytes.yaml", "", 0);
  run_case(hfdea, "malformed_out/gen_zero_bytes.yaml", "1:1 file");

  /* binary garbage: bytes that are not UTF-8 from the first one */
  {
    enum { N = 4096 };
    char *g = malloc(N);
    unsigned x = 12345u;
    for (int i = 0; i < N; i++) {
      x = x * 1103515245u + 12345u;
      g[i] = (char)(0x80 | (x >> 16)); /* high bit set: never valid as a lead byte run */
    }
    g[0] = (char)0xFF;
    write_file("malformed_out/gen_binary.yaml", g, N);
    free(g);
    run_case(hfdea, "malformed_out/gen_binary.yaml", "1:1 yaml");
  }

  /* a 10 MB file of valid-looking YAML */
  {
    char *big = malloc(BIG_FILE_BYTES);
    const char *line = "description: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\n";
    size_t len = strlen(line);
    for (size_t i = 0; i < BIG_FILE_BYTES; i++) big[i] = line[i % len];
    write_file("malformed_out/gen_10mb.yaml", big, BIG_FILE_BYTES);
    free(big);
    run_case(hfdea, "malformed_out/gen_10mb.yaml", "1:1 file");
  }

  /* 100000 levels of nesting */
  {
    size_t n = 6 + 2 * (size_t)DEEP_LEVELS + 1;
    char *d = malloc(n);
    memcpy(d, "junk: ", 6);
    for (int i = 0; i < DEEP_LEVELS; i++) d[6 + i] = '[';
    for (int i = 0; i < DEEP_LEVELS; i++) d[6 + DEEP_LEVELS + i] = ']';
    d[n - 1] = '\n';
    write_file("malformed_out/gen_deep.yaml", d, n);
    free(d);
    run_case(hfdea, "malformed_out/gen_deep.yaml", "1:38 yaml");
  }

  /* many unknown keys: reported up to a cap, quickly */
  {
    FILE *f = fopen("malformed_out/gen_many_keys.yaml", "w");
    for (int i = 0; i < MANY_KEYS && f; i++) fprintf(f, "k%d: %d\n", i, i);
    if (f) fclose(f);
    run_case(hfdea, "malformed_out/gen_many_keys.yaml", "1:1 k0");
  }
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc != 3) {
    fprintf(stderr, "usage: %s HFDEA MALFORMED_DIR\n", argv[0]);
    return 2;
  }
  mkdir("malformed_out", 0755);
  DIR *dir = opendir(argv[2]);
  if (!dir) {
    printf("FAIL cannot open %s\n", argv[2]);
    return 1;
  }
  char *names[MAX_FILES];
  int n = 0;
  struct dirent *e;
  while ((e = readdir(dir)) && n < MAX_FILES) {
    size_t l = strlen(e->d_name);
    if (l > 5 && !strcmp(e->d_name + l - 5, ".yaml")) names[n++] = strdup(e->d_name);
  }
  closedir(dir);
  qsort(names, (size_t)n, sizeof names[0], cmp_names);
  int committed = 0;
  for (int i = 0; i < n; i++) {
    char path[PATH_BYTES], first[512] = "";
    snprintf(path, sizeof path, "%s/%s", argv[2], names[i]);
    FILE *f = fopen(path, "rb");
    if (f && fgets(first, sizeof first, f) && !strncmp(first, "# expect: ", 10)) {
      first[strcspn(first, "\r\n")] = '\0';
      run_case(argv[1], path, first + 10);
      committed++;
    } else {
      printf("FAIL %s: first line is not '# expect: L:C key.path'\n", names[i]);
      failures_++;
    }
    if (f) fclose(f);
    free(names[i]);
  }
  if (committed < 35) {
    printf("FAIL only %d committed malformed files (expected at least 35)\n", committed);
    failures_++;
  }
  generated_cases(argv[1]);
  printf("%d committed + generated cases, %d failed\n", committed, failures_);
  return failures_ ? 1 : 0;
}
