/* The run directory (src/output/rundir.h) on its own: what a run writes is
 * listed in the manifest before it exists; the next run deletes exactly
 * that (a user's file and folder survive, a symbolic link is neither
 * followed nor removed, temporaries of a killed run go with their file); a
 * foreign directory is refused and left as it was, unless FORCE, which then
 * deletes nothing; a manifest with a path outside the directory is not
 * hfdea's; RESUME deletes nothing and writes only when the run does; a
 * non-writer (MPI rank > 0) never touches the disk; sub-runs (sweep points)
 * are cleaned with their parent (a killed point's manifest temporary too);
 * a run killed while it wrote its first manifest leaves a directory that
 * is still hfdea's, and one killed just after a mkdir leaves an empty folder
 * that the next run lists; a failed whole-file write leaves nothing.
 * The manifest is read back by tests/rundir_check.h, not by the library. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "hfdea/status.h"
#include "output/rundir.h"
#include "rundir_check.h"
#include "workdir.h"

static const hfdea_rundir_info info = {"test", "rundir-test", "static"};

static int write_text(FILE *f, void *ctx) {
  fputs((const char *)ctx, f);
  return HFDEA_OK;
}

static int write_fails(FILE *f, void *ctx) {
  (void)ctx;
  fputs("half a file", f);
  return HFDEA_ERR_IO;
}

/* Open dir, write a run's worth of files (the first run of the two). */
static void first_run(const char *dir) {
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  char path[RC_PATH];
  CHECK(hfdea_rundir_claim(rd, "history.csv", path, sizeof path) == HFDEA_OK);
  rc_write(dir, "history.csv", "time_s\n0\n");
  CHECK(hfdea_rundir_write(rd, "fields/0000.vtu", write_text, "vtu") == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "fields/0001.vtu", write_text, "vtu") == HFDEA_OK);
  CHECK(hfdea_rundir_begin(rd, "plots/a.png", path, sizeof path) == HFDEA_OK);
  CHECK(strstr(path, "plots/a.png.tmp") != NULL);
  rc_write(dir, "plots/a.png.tmp", "png");
  CHECK(!rc_exists(dir, "plots/a.png"));
  CHECK(hfdea_rundir_commit(rd, "plots/a.png", HFDEA_OK) == HFDEA_OK);
  CHECK(rc_exists(dir, "plots/a.png") && !rc_exists(dir, "plots/a.png.tmp"));
  CHECK(hfdea_rundir_write(rd, "summary.json", write_text, "{}\n") == HFDEA_OK);
  /* listed before they exist: what a run killed now would leave */
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  CHECK(hfdea_rundir_finish(rd, 0) == HFDEA_OK);
  hfdea_rundir_free(&rd);
  CHECK(rd == NULL);
  CHECK(rc_manifest_consistent(dir, NULL, 0));
}

static void two_runs(const char *dir) {
  first_run(dir);
  /* the user's things, a temporary of a killed write, a link to a file
   * outside that the manifest names (as a tampered one could) */
  rc_write(dir, "notes.txt", "mine");
  rc_write(dir, "fields/mine.txt", "mine too");
  rc_write(dir, "history.csv.tmp", "half");
  rc_write(dir, "../outside.txt", "outside");
  char link[RC_PATH], man[RC_PATH];
  snprintf(link, sizeof link, "%s/fields/0001.vtu", dir);
  remove(link);
  CHECK(symlink("../../outside.txt", link) == 0);
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(!rc_exists(dir, "history.csv") && !rc_exists(dir, "history.csv.tmp"));
  CHECK(!rc_exists(dir, "summary.json") && !rc_exists(dir, "plots/a.png"));
  CHECK(!rc_exists(dir, "plots") && !rc_exists(dir, "fields/0000.vtu"));
  CHECK(rc_exists(dir, "notes.txt") && rc_exists(dir, "fields/mine.txt"));
  CHECK(rc_exists(dir, "fields/0001.vtu") && rc_exists(dir, "../outside.txt"));
  remove(link);
  CHECK(hfdea_rundir_write(rd, "steady.csv", write_text, "voltage_V\n") == HFDEA_OK);
  /* fields/ was there already (the user's file is in it): not this run's */
  CHECK(hfdea_rundir_write(rd, "fields/0000.vtu", write_text, "vtu") == HFDEA_OK);
  const char *const user[] = {"notes.txt", "fields/mine.txt", NULL};
  CHECK(rc_manifest_consistent(dir, user, 0));
  snprintf(man, sizeof man, "%s/%s", dir, RC_MANIFEST);
  rc_list f = {0}, d = {0}, r = {0};
  CHECK(rc_read_manifest(dir, &f, &d, &r));
  CHECK(f.n == 2 && d.n == 0 && r.n == 0); /* steady.csv, fields/0000.vtu */
  rc_list_free(&f);
  rc_list_free(&d);
  rc_list_free(&r);
  hfdea_rundir_free(&rd);
}

static void foreign(const char *dir) {
  mkdir(dir, 0777);
  rc_write(dir, "data.csv", "mine");
  hfdea_rundir *rd = NULL;
  const int rc = hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd);
  CHECK(rc == HFDEA_ERR_INPUT && rd == NULL);
  const char *msg = hfdea_error_message();
  printf("foreign directory: %s\n", msg);
  CHECK(strstr(msg, "data.csv") && strstr(msg, "--force") && strstr(msg, "not empty"));
  hfdea_error_clear();
  CHECK(!rc_exists(dir, RC_MANIFEST) && rc_exists(dir, "data.csv"));
  /* FORCE: writes over files of its own names, deletes nothing */
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_FORCE, &info, 1, &rd) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "summary.json", write_text, "{}\n") == HFDEA_OK);
  hfdea_rundir_free(&rd);
  const char *const user[] = {"data.csv", NULL};
  CHECK(rc_manifest_consistent(dir, user, 0));
  /* and from then on it is a run directory like any other */
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(!rc_exists(dir, "summary.json") && rc_exists(dir, "data.csv"));
  hfdea_rundir_free(&rd);
}

static void tampered(const char *dir) {
  mkdir(dir, 0777);
  rc_write(dir, "keep.txt", "mine");
  rc_write(dir, RC_MANIFEST, "hfdea-manifest 1\nfile keep.txt\nfile ../keep.txt\n");
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_ERR_INPUT);
  printf("tampered manifest: %s\n", hfdea_error_message());
  CHECK(strstr(hfdea_error_message(), "../keep.txt") != NULL);
  hfdea_error_clear();
  CHECK(rc_exists(dir, "keep.txt"));
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_FORCE, &info, 1, &rd) == HFDEA_OK);
  CHECK(rc_exists(dir, "keep.txt")); /* not hfdea's manifest: nothing of it deleted */
  hfdea_rundir_free(&rd);
  rc_write(dir, RC_MANIFEST, "some other tool's file\n");
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_ERR_INPUT);
  hfdea_error_clear();
}

static void resume(const char *dir) {
  first_run(dir);
  char man[RC_PATH];
  snprintf(man, sizeof man, "%s/%s", dir, RC_MANIFEST);
  struct stat before, after;
  CHECK(stat(man, &before) == 0);
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_RESUME, &info, 1, &rd) == HFDEA_OK);
  CHECK(rc_exists(dir, "history.csv") && rc_exists(dir, "summary.json"));
  CHECK(stat(man, &after) == 0 && after.st_ino == before.st_ino); /* not rewritten yet */
  char path[RC_PATH];
  CHECK(hfdea_rundir_claim(rd, "history.csv", path, sizeof path) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "checkpoint", write_text, "ck") == HFDEA_OK);
  hfdea_rundir_free(&rd);
  rc_list f = {0}, d = {0}, r = {0};
  CHECK(rc_read_manifest(dir, &f, &d, &r));
  /* the first run's five files once each, and the new one */
  CHECK(f.n == 6 && rc_list_has(&f, "checkpoint") && rc_list_has(&f, "fields/0000.vtu"));
  rc_list_free(&f);
  rc_list_free(&d);
  rc_list_free(&r);
  char *text = NULL;
  FILE *m = fopen(man, "r");
  if (m) {
    text = calloc(1, RC_PATH);
    if (fread(text, 1, RC_PATH - 1, m) == 0) text[0] = '\0';
    fclose(m);
  }
  CHECK(text && strstr(text, "\nresumed ") && strstr(text, "\nstarted "));
  free(text);
  CHECK(rc_manifest_consistent(dir, NULL, 0));
}

static void not_writer(const char *dir) {
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 0, &rd) == HFDEA_OK);
  CHECK(!hfdea_rundir_writes(rd));
  CHECK(hfdea_rundir_write(rd, "summary.json", write_text, "{}") == HFDEA_OK);
  char path[RC_PATH];
  CHECK(hfdea_rundir_claim(rd, "history.csv", path, sizeof path) == HFDEA_ERR_INTERNAL);
  hfdea_error_clear();
  CHECK(hfdea_rundir_finish(rd, 0) == HFDEA_OK);
  hfdea_rundir_free(&rd);
  struct stat st;
  CHECK(stat(dir, &st) != 0); /* not even created */
}

static void sub_runs(const char *dir) {
  hfdea_rundir *rd = NULL, *pt = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  for (int i = 1; i <= 2; i++) {
    char name[16];
    snprintf(name, sizeof name, "sweep-%03d", i);
    CHECK(hfdea_rundir_open_run(rd, name, &info, &pt) == HFDEA_OK);
    CHECK(hfdea_rundir_write(pt, "steady.csv", write_text, "v\n") == HFDEA_OK);
    CHECK(hfdea_rundir_write(pt, "plots/x.png", write_text, "png") == HFDEA_OK);
    hfdea_rundir_free(&pt);
  }
  /* a point written by another process (another MPI rank) */
  char other[RC_PATH];
  snprintf(other, sizeof other, "%s/sweep-003", dir);
  CHECK(hfdea_rundir_open(other, HFDEA_RUNDIR_NEW, &info, 1, &pt) == HFDEA_OK);
  CHECK(hfdea_rundir_write(pt, "steady.csv", write_text, "v\n") == HFDEA_OK);
  hfdea_rundir_free(&pt);
  CHECK(hfdea_rundir_add_run(rd, "sweep-003") == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "sweep.csv", write_text, "v\n") == HFDEA_OK);
  hfdea_rundir_free(&rd);
  rc_write(dir, "sweep-002/mine.txt", "mine");
  rc_write(dir, "sweep-001/" RC_MANIFEST_TEMP, "killed mid-rewrite"); /* goes with its point */
  const char *const user[] = {"sweep-002/mine.txt", NULL};
  CHECK(rc_exists(dir, "sweep-001/steady.csv") && rc_exists(dir, "sweep-003/steady.csv"));
  /* the next run: every point's files and folders go, but the user's */
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(!rc_exists(dir, "sweep-001") && !rc_exists(dir, "sweep-003") &&
        !rc_exists(dir, "sweep.csv"));
  CHECK(rc_exists(dir, user[0]) && !rc_exists(dir, "sweep-002/steady.csv") &&
        !rc_exists(dir, "sweep-002/plots"));
  hfdea_rundir_free(&rd);
}

/* A run killed while it wrote its first manifest leaves only the
 * manifest's temporary: the directory is still hfdea's, not foreign. */
static void killed_first_manifest(const char *dir) {
  mkdir(dir, 0777);
  rc_write(dir, RC_MANIFEST_TEMP, "hfdea-manifest 1\n");
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "summary.json", write_text, "{}\n") == HFDEA_OK);
  hfdea_rundir_free(&rd);
  CHECK(rc_manifest_consistent(dir, NULL, 0)); /* the temporary was replaced */
}

/* A run killed between a folder's mkdir and the manifest's rewrite leaves
 * it empty and unlisted: the next run that writes into it lists it, and the
 * run after that removes it with its files. */
static void killed_folder(const char *dir) {
  char sub[RC_PATH];
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "history.csv", write_text, "time_s\n") == HFDEA_OK);
  snprintf(sub, sizeof sub, "%s/fields", dir);
  CHECK(mkdir(sub, 0777) == 0); /* the kill lands here */
  hfdea_rundir_free(&rd);
  CHECK(rc_manifest_consistent(dir, NULL, 1));
  CHECK(!rc_manifest_consistent(dir, NULL, 0)); /* fields/ is not listed */
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "fields/0000.vtu", write_text, "vtu") == HFDEA_OK);
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  hfdea_rundir_free(&rd);
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(!rc_exists(dir, "fields"));
  hfdea_rundir_free(&rd);
}

static void failed_write(const char *dir) {
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  CHECK(hfdea_rundir_write(rd, "summary.json", write_fails, NULL) == HFDEA_ERR_IO);
  hfdea_error_clear();
  CHECK(!rc_exists(dir, "summary.json") && !rc_exists(dir, "summary.json.tmp"));
  char path[RC_PATH];
  CHECK(hfdea_rundir_begin(rd, "plots/b.png", path, sizeof path) == HFDEA_OK);
  rc_write(dir, "plots/b.png.tmp", "half");
  CHECK(hfdea_rundir_commit(rd, "plots/b.png", HFDEA_ERR_IO) == HFDEA_ERR_IO);
  CHECK(!rc_exists(dir, "plots/b.png") && !rc_exists(dir, "plots/b.png.tmp"));
  /* a path out of the directory is a bug of the caller */
  CHECK(hfdea_rundir_claim(rd, "../x", path, sizeof path) == HFDEA_ERR_INTERNAL);
  hfdea_error_clear();
  hfdea_rundir_free(&rd);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  /* every case in a fresh directory: what a case leaves is its own */
  if (system("rm -rf rd-two rd-foreign rd-tampered rd-resume rd-none rd-sweep rd-fail "
             "rd-killed rd-killed-folder outside.txt") != 0)
    return 2;
  two_runs("rd-two");
  foreign("rd-foreign");
  tampered("rd-tampered");
  resume("rd-resume");
  not_writer("rd-none");
  sub_runs("rd-sweep");
  killed_first_manifest("rd-killed");
  killed_folder("rd-killed-folder");
  failed_write("rd-fail");
  CHECK_DONE();
}
