/* Inputs the fuzzers (fuzz/) turned up, kept as regressions.
 *   table-jump-at-zero.csv  a protocol table whose first two rows share t = 0
 *                           (a jump at the start) wrote before the
 *                           breakpoint array: it is a valid table whose
 *                           source is right-continuous at 0.
 *   table-bad-row.csv       a bad row of a protocol table is bad input: exit 2
 *                           with file:line:col, and nothing is written.
 *   table-header-cr.csv     carriage returns inside a header row split it into
 *                           more names than it has commas: the table reader
 *                           (plots, check) wrote past its name array. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "robustness/robust.h"
#include "scenario/source.h"
#include "workdir.h"

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  const char *hfdea = argv[1], *src = argv[2], *bin = argv[3];
  hfdea_protocol p;
  memset(&p, 0, sizeof p);
  p.type = HFDEA_PROTOCOL_TABLE;
  snprintf(p.table_file, sizeof p.table_file, "%s/regressions/table-jump-at-zero.csv", src);
  hfdea_source *s = NULL;
  CHECK(hfdea_source_create(&p, &s) == HFDEA_OK);
  if (s) {
    CHECK(hfdea_source_voltage(s, 0.0) == 100.0);
    CHECK(hfdea_source_voltage(s, 0.07) == 0.0);
    const hfdea_breakpoint *bp;
    const int n = hfdea_source_breakpoints(s, &bp);
    CHECK(n == 2);
    for (int k = 0; k < n; k++) printf("breakpoint %d: t = %g s, jump %d\n", k, bp[k].t, bp[k].jump);
    CHECK(n == 2 && bp[0].t == 0.05 && bp[0].jump && bp[1].t == 0.1 && !bp[1].jump);
  }
  hfdea_source_free(&s);

  char csv[2100];
  snprintf(csv, sizeof csv, "%s/regressions/table-header-cr.csv", src);
  hfdea_table t;
  CHECK(hfdea_table_read(csv, &t) == HFDEA_OK);
  printf("table-header-cr.csv: %d names, %d rows\n", t.n_columns, t.n_rows);
  CHECK(t.n_columns == 3 && t.n_rows == 1);
  CHECK(t.n_columns == 3 && !strcmp(t.names[0], ".") && !strcmp(t.names[1], "05") &&
        !strcmp(t.names[2], "600"));
  hfdea_table_free(&t);

  /* through the command: the jump at 0 runs, the bad row is refused */
  char scenario[2100], table[2200], out[2100], scratch[2200];
  snprintf(scenario, sizeof scenario, "%s/../study/transient-base.yaml", src);
  const char *names[] = {"table-jump-at-zero.csv", "table-bad-row.csv"};
  for (int i = 0; i < 2; i++) {
    snprintf(table, sizeof table, "protocol.file=%s/regressions/%s", src, names[i]);
    snprintf(out, sizeof out, "%s/regression-%d", bin, i);
    snprintf(scratch, sizeof scratch, "%s.spawn", out);
    char *av[] = {(char *)hfdea, "run", scenario, "-o", out, "--quiet", "--set",
                  "protocol.type=table", "--set", table, NULL};
    spawn_result r;
    const int code = spawn_run(av, scratch, &r);
    printf("%s: exit %d %.200s\n", names[i], code, r.err);
    if (i == 0) {
      char hist[2200];
      snprintf(hist, sizeof hist, "%s/history.csv", out);
      double t_last = 0.0;
      CHECK(code == 0);
      CHECK(robust_parse_table(hist, 16, NULL, &t_last) == 101);
    } else {
      CHECK(code == 2);
      CHECK(strstr(r.err, "table-bad-row.csv:4:1: column 't_s': not a number (found 'x'; "
                          "expected a number: the time in s)") != NULL);
      CHECK(robust_file_size(out) < 0); /* nothing written */
    }
    spawn_free(&r);
  }
  CHECK_DONE();
}
