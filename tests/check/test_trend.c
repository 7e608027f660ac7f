/* Trend expectations through `hfdea check`: over the levels of steady.csv and
 * over the runs of a sweep, a right trend PASSes, a wrong one FAILs (naming
 * the value that breaks it), an unknown column or a level a run lacks is an
 * ERROR, and every misuse of `trend` in the file is a load error (exit 2)
 * with file:line:col and the key path.
 * argv: the command (hfdea, or the stand-in driver), tests/check, a scratch folder. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "check/check_spawn.h"
#include "spawn.h"
#include "workdir.h"

static int check_file(const char *command, const char *src, const char *scratch,
                      const char *name, spawn_result *r) {
  return check_folder_file(command, src, scratch, "trend", name, r);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  spawn_result r;
  CHECK(check_file(argv[1], argv[2], argv[3], "steady-trend.yaml", &r) == 1);
  CHECK(has(r.out, "PASS ") && has(r.out, "steady-trend.yaml:16 steady.axial_strain increasing "
                                           "over 5 levels (0 ... 0.0143345"));
  CHECK(has(r.out, "FAIL ") && has(r.out, "steady-trend.yaml:17 steady.thickness_strain not "
                                           "increasing over 5 levels: value 2 is -0.00176"));
  CHECK(has(r.out, "ERROR ") &&
        has(r.out, "steady-trend.yaml:18: steady.axial_stain: unknown column 'axial_stain'"));
  CHECK(has(r.out, "steady-trend.yaml:19 steady.thickness_strain decreasing over 5 levels"));
  CHECK(has(r.out, "2 passed, 2 failed\n"));
  spawn_free(&r);

  CHECK(check_file(argv[1], argv[2], argv[3], "sweep-trend.yaml", &r) == 1);
  CHECK(has(r.out, "PASS ") && has(r.out, "sweep-trend.yaml:19 sweep.axial_strain at 2000 V "
                                           "increasing over 3 runs"));
  CHECK(has(r.out, "FAIL ") && has(r.out, "sweep-trend.yaml:20 sweep.inner_radial_strain at "
                                           "2000 V not increasing over 3 runs: value 2"));
  CHECK(has(r.out, "ERROR ") && has(r.out, "sweep-trend.yaml:21: sweep.axial_strain: run 1 of "
                                            "the sweep (geometry.inner_radius_m = 5e-05) has no row "
                                            "at 2500 V in sweep.csv"));
  CHECK(has(r.out, "sweep-trend.yaml:22 sweep.outer_radial_strain increasing over 3 runs"));
  CHECK(has(r.out, "2 passed, 2 failed\n"));
  spawn_free(&r);

  CHECK(check_file(argv[1], argv[2], argv[3], "bad-trend.yaml", &r) == 2);
  CHECK(has(r.out, "invalid scenario (6 errors)"));
  CHECK(has(r.out, "bad-trend.yaml:12:44: expect[0].trend: not a trend (found 'upward'"));
  CHECK(has(r.out, "bad-trend.yaml:13:63: expect[1].value: not used with a trend"));
  CHECK(has(r.out, "bad-trend.yaml:14:5: expect[2].trend: required for a sweep quantity"));
  CHECK(has(r.out, "bad-trend.yaml:15:43: expect[3].trend: a summary value has no trend"));
  CHECK(has(r.out, "bad-trend.yaml:16:41: expect[4].at: not used with a steady trend"));
  CHECK(has(r.out, "bad-trend.yaml:17:40: expect[5].at: wrong kind of 'at' (found 2 s, a time; "
                   "expected a voltage)"));
  spawn_free(&r);
  CHECK_DONE();
}
