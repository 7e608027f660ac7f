/* Units of `expect:` values and absolute tolerances through `hfdea check`:
 * a value and an abs_tol take the quantity's own dimension from its name's
 * unit suffix (blocked_force_N: a force), so 0.655 mN passes at the 0.65535
 * mN the analytic tube gives, an abs_tol of 0.1 uN is 1e-7 N and fails (off
 * by 3.5e-7 N), 0.001 mN is 1e-6 N and passes; a voltage written for a force,
 * a unit on a strain, a percentage as the absolute tolerance of a force are
 * load errors (exit 2) with file:line:col, the key, found and expected.
 * Before this rule 0.655 mV passed for the force and abs_tol: 1 % became
 * 0.01 N (review F6).
 * argv: the command (hfdea), tests/check, a scratch folder. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "check/check_spawn.h"
#include "spawn.h"
#include "workdir.h"

/* 1 if a line of `text` holds `needle` and starts with `word` (PASS, FAIL). */
static int verdict(const char *text, const char *word, const char *needle) {
  const char *at = strstr(text, needle);
  if (!at) {
    printf("missing: %s\n", needle);
    return 0;
  }
  while (at > text && at[-1] != '\n') at--;
  const int ok = !strncmp(at, word, strlen(word));
  if (!ok) printf("not %s: %s\n", word, needle);
  return ok;
}

static int check_file(const char *command, const char *src, const char *scratch,
                      const char *name, spawn_result *r) {
  return check_folder_file(command, src, scratch, "units", name, r);
}

/* The verdicts of in-units.yaml: its line, PASS or FAIL, and what follows. */
typedef struct verdict_case {
  int line;
  const char *word, *text;
} verdict_case;
static const verdict_case in_units_[] = {
    /* every number with the unit the quantity's name carries (bare SI before) */
    {14, "PASS", "steady.blocked_force_N at 2000 V = 0.00065535035 N (expected 0.000655 N ± 1%)"},
    {15, "PASS", "steady.blocked_force_N at 2000 V = 0.00065535035 N (expected 0.000655 N ± "
                 "1e-06 N)"},
    {16, "FAIL", "steady.blocked_force_N at 2000 V = 0.00065535035 N (expected 0.000655 N ± "
                 "1e-07 N; off by 3.5e-07 N)"},
    {17, "PASS", "steady.blocked_force_N at 2000 V = 0.00065535035 N (expected 0.0001 N ± "
                 "0.001 N)"},
    {18, "PASS", "steady.length_m at 2000 V = 0.022501984 m (expected 0.0225 m ± 1e-05 m)"},
    {19, "PASS", "steady.max_field_V_m at 2000 V = 29953462 V/m (expected 20000000 V/m ± 50%)"},
    {20, "PASS", "steady.axial_strain at 2000 V = 0 (expected 0 ± 1e-05)"},
};

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  spawn_result r;
  CHECK(check_file(argv[1], argv[2], argv[3], "in-units.yaml", &r) == 1);
  for (size_t i = 0; i < sizeof in_units_ / sizeof in_units_[0]; i++) {
    char want[256];
    snprintf(want, sizeof want, "units/in-units.yaml:%d %s", in_units_[i].line, in_units_[i].text);
    CHECK(verdict(r.out, in_units_[i].word, want));
  }
  CHECK(has(r.out, "6 passed, 1 failed\n"));
  spawn_free(&r);

  CHECK(check_file(argv[1], argv[2], argv[3], "bad-units.yaml", &r) == 2);
  CHECK(has(r.out, "invalid scenario (5 errors)"));
  CHECK(has(r.out, "units/bad-units.yaml:14:57: expect[0].value: wrong unit for "
                   "steady.blocked_force_N, a force (found 'mV', a voltage; expected a force "
                   "such as 5.9 mN or 1 N, in N, mN"));
  CHECK(has(r.out, "units/bad-units.yaml:15:74: expect[1].abs_tol: a percentage is not an absolute "
                   "tolerance (found '1 %' for steady.blocked_force_N, which is in N; expected "
                   "a tolerance in its unit such as 5.9 mN or 1 N, or rel_tol: 1 % for a "
                   "relative one)"));
  CHECK(has(r.out, "units/bad-units.yaml:16:54: expect[2].value: wrong unit for steady.axial_strain, "
                   "dimensionless (found 'kV', a voltage; expected a fraction"));
  CHECK(has(r.out, "units/bad-units.yaml:17:62: expect[3].value: wrong unit for "
                   "summary.hysteresis.loop_area_strain_V, in strain x V (found 'V', a voltage"));
  CHECK(has(r.out, "units/bad-units.yaml:18:59: expect[4].value: wrong unit for "
                   "steady.newton_iterations, dimensionless (found 's', a time"));
  CHECK(!strstr(r.out, "RUN ")); /* nothing ran */
  spawn_free(&r);
  CHECK_DONE();
}
