/* validate refuses what run refuses (issue 13).
 *
 * The source of truth is the code: every error site of the study layer and
 * the data readers (the .c files of src/study, src/study_io,
 * src/equilibrium, src/output/csv_read.c, src/scenario/source.c,
 * src/fit/fit_read.c, src/fit/fit_debye.c) that returns an input error carries a tag
 * "exit2: ID".  This test
 *   1. scans those files: a site without a tag fails, and so does a tag
 *      without a case below (a new exit-2 path must come with its case);
 *   2. runs each case: a bad input through `hfdea validate` and `hfdea run`,
 *      both exit 2 with the same stderr, which names the file, line, column
 *      and what is wrong, and run wrote nothing;
 *   3. cases that only `hfdea run --resume`, `hfdea fit` or `hfdea fit-dielectric` can reach run
 *      through those, and the reader's sites no consumer reaches yet
 *      (uncertainty columns) or that need an unreadable file (the tests run
 *      as root) through the library.
 * Tags "sink" (a function that passes on its callers' errors) and
 * "after-run" (a file read again after the run, its error in summary.json)
 * need no case.  What a model or study can run is a scenario rule now (the
 * capability table, src/scenario/capability.c): those cases meet the
 * loader's message, with the --set that caused it, before the study layer's
 * own check (which stays for library callers); a set "!KEY" is --unset KEY
 * (the static cases remove the transient base's dynamics settings, which a
 * static study refuses).
 *
 * usage: test_inputs WORKDIR HFDEA_EXECUTABLE SOURCE_DIR(tests/study) PROJECT_DIR */
#include <dirent.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "output/csv_read.h"
#include "workdir.h"

enum { MAX_IDS = 128, ID_LEN = 48, PATH = 4096, MAX_SETS = 8 };

typedef enum {
  BOTH,     /* validate and run: exit 2, the same stderr, nothing written */
  RESUME,   /* run --resume DIR only                                       */
  FIT,      /* hfdea fit DATA                                              */
  FIT_DIELECTRIC, /* hfdea fit-dielectric DATA [sets[0]: one option]       */
  LIBRARY   /* hfdea_data_read (see the header)                            */
} case_kind;

typedef struct input_case {
  const char *id;        /* the tag it reaches                                */
  case_kind kind;
  const char *scenario;  /* under tests/study                                 */
  const char *file_key;  /* the key given the data file (or, with %s, the whole
                            KEY=VALUE with the file's path at %s), or NULL    */
  const char *data;      /* the data file (NULL: none)                        */
  size_t data_len;       /* its length when it holds a NUL byte, else 0       */
  const char *sets[MAX_SETS];
  const char *want;      /* in the message                                    */
} input_case;

#define TRANSIENT "transient-base.yaml"
#define STATIC "compare/analytic.yaml"
#define TABLE "protocol.type=table"
#define CALIBRATE "calibrate-base.yaml"
#define CAL_DATA "calibrate.data=[{file: %s}]"

static const input_case cases_[] = {
    /* the shared reader, through the protocol table or compare: */
    {"csv-unknown-column", BOTH, TRANSIENT, "protocol.file", "time_s,volts_V\n0,0\n1,1\n", 0,
     {TABLE}, ":1:8: column 'volts_V': unknown column (found 'volts_V'; expected time_<unit>"},
    {"csv-no-unit", BOTH, TRANSIENT, "protocol.file", "time_s,voltage\n0,0\n1,1\n", 0, {TABLE},
     ":1:8: column 'voltage': no unit (found 'voltage'; expected voltage_<unit> (a voltage: V, "
     "mV, kV, MV))"},
    {"csv-unknown-unit", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_kv\n0,0\n1,1\n", 0,
     {TABLE}, ":1:8: column 'voltage_kv': unknown unit (found 'kv'; expected a voltage unit: V, "
     "mV, kV, MV; did you mean 'kV'?)"},
    {"csv-wrong-unit", BOTH, TRANSIENT, "protocol.file", "time_mm,voltage_V\n0,0\n1,1\n", 0,
     {TABLE}, ":1:1: column 'time_mm': wrong unit (found 'mm', a length unit; expected a time"},
    {"csv-unit-on-fraction", BOTH, STATIC, "compare.file", "voltage_V,axial_strain_mm\n1,1\n", 0,
     {NULL}, ":1:11: column 'axial_strain_mm': the axial_strain is dimensionless"},
    {"csv-sigma-refused", BOTH, STATIC, "compare.file",
     "voltage_V,axial_strain,sigma_axial_strain\n2000,0.04,0.001\n", 0, {NULL},
     ":1:24: column 'sigma_axial_strain': no uncertainty column is read for the axial_strain"},
    {"csv-duplicate-column", BOTH, TRANSIENT, "protocol.file",
     "time_s,voltage_V,voltage_kV\n0,0,0\n1,1,1\n", 0, {TABLE},
     ":1:18: column 'voltage_kV': a second voltage column (found 'voltage_V' at column 8"},
    {"csv-empty-name", BOTH, TRANSIENT, "protocol.file", "time_s,,voltage_V\n0,0,0\n", 0,
     {TABLE}, ":1:8: a column without a name"},
    {"csv-separator", BOTH, TRANSIENT, "protocol.file", "time_s;voltage_V\n0;0\n1;2,5\n", 0,
     {TABLE}, ":1:1: columns not separated by commas (found ';'"},
    {"csv-no-header", BOTH, TRANSIENT, "protocol.file", "0,0\n1,100\n", 0, {TABLE},
     ":1:1: no header row (found numbers on the first line"},
    {"csv-no-header", BOTH, TRANSIENT, "protocol.file", "# nothing but a comment\n", 0, {TABLE},
     ":1:1: no header row (found an empty file or only comments"},
    {"csv-extra-cells", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n1,2,5\n", 0,
     {TABLE}, ":3:5: more cells than columns (found '5' in cell 3"},
    {"csv-empty-cell", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n1,\n", 0,
     {TABLE}, ":3:3: column 'voltage_V': empty (found an empty cell; expected a number: the "
     "voltage in V)"},
    {"csv-decimal-comma", BOTH, TRANSIENT, "protocol.file",
     "time_s,voltage_kV\n0,0\n1,\"2,5\"\n", 0, {TABLE},
     ":3:4: column 'voltage_kV': decimal comma (found '2,5'"},
    {"csv-not-a-number", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n0.1,2 kV\n",
     0, {TABLE}, ":3:5: column 'voltage_V': not a number (found '2 kV'; expected a number: the "
     "voltage in V)"},
    {"csv-out-of-range", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n1,1e999\n", 0,
     {TABLE}, ":3:3: column 'voltage_V': out of range (found '1e999'"},
    {"csv-out-of-range", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_kV\n0,0\n1,1e-999\n",
     0, {TABLE}, ":3:3: column 'voltage_kV': out of range (found '1e-999'"},
    {"csv-nul-byte", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n1,\0\n", 25,
     {TABLE}, ":3:3: a NUL byte"},
    {"csv-stray-cr", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\r0,0\r1,1\r", 0,
     {TABLE}, ":1:17: a carriage return inside the line"},
    {"csv-too-many-rows", BOTH, TRANSIENT, "protocol.file", NULL, 0, {TABLE},
     ":1000002:1: too many rows (found more than 1000000"},
    /* the protocol table */
    {"table-missing-column", BOTH, TRANSIENT, "protocol.file", "time_s\n0\n1\n", 0, {TABLE},
     ":1:1: no voltage column (found 1 column; expected voltage_<unit>"},
    {"table-time-order", BOTH, TRANSIENT, "protocol.file",
     "time_ms,voltage_kV\n0,0\n20,1\n10,1\n", 0, {TABLE},
     ":4:1: column 'time_ms': the time decreases (found 0.01 s"},
    {"table-time-order", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n1,0\n2,1\n", 0,
     {TABLE}, ":2:1: column 'time_s': the first time is not 0 (found 1 s"},
    {"table-too-short", BOTH, TRANSIENT, "protocol.file", "time_s,voltage_V\n0,0\n", 0, {TABLE},
     ":1:1: the table spans no time (found 1 row up to 0 s"},
    /* compare: */
    {"compare-two-abscissae", BOTH, STATIC, "compare.file",
     "voltage_V,time_s,axial_strain\n1,2,3\n", 0, {NULL},
     ":1:11: column 'time_s': a second abscissa (found 'voltage_V' and 'time_s'"},
    {"compare-no-abscissa", BOTH, STATIC, "compare.file", "axial_strain\n0.01\n", 0, {NULL},
     ":1:1: no abscissa column (found 1 column; expected voltage_<unit>"},
    {"compare-no-strain", BOTH, STATIC, "compare.file", "voltage_kV\n2\n", 0, {NULL},
     ":1:1: no strain column (found only 'voltage_kV'"},
    {"compare-no-data", BOTH, STATIC, "compare.file", "voltage_V,axial_strain_pct\n2000,\n", 0,
     {NULL}, ":1:1: no measured number (found 1 data row"},
    {"compare-time-static", BOTH, STATIC, "compare.file", "time_ms,axial_strain\n40,0.001\n", 0,
     {NULL}, ":1:1: column 'time_ms': a time is compared with history.csv, which only a "
     "transient study writes (found study static"},
    {"compare-study", BOTH, TRANSIENT, "compare.file", "voltage_V,axial_strain\n2000,0.04\n", 0,
     {"study=frequency-response", "!output.history_interval"},
     "--set compare.file: compare.file: not used by study frequency-response"},
    /* calibrate: its measured files */
    {"calibrate-abscissa", BOTH, CALIBRATE, CAL_DATA, "axial_strain\n0.01\n", 0, {NULL},
     ":1:1: no abscissa column (found 1 column; expected one of voltage_<unit>"},
    {"calibrate-abscissa", BOTH, CALIBRATE, CAL_DATA, "voltage_V,time_s,axial_strain\n1,2,3\n",
     0, {NULL}, ":1:11: column 'time_s': a second abscissa (found 3 columns"},
    {"calibrate-column", BOTH, CALIBRATE, CAL_DATA, "voltage_V,current_uA\n2000,1\n", 0, {NULL},
     ":1:11: column 'current_uA': not in steady.csv (found 'current_uA' with a voltage abscissa"},
    {"calibrate-sigma", BOTH, CALIBRATE, CAL_DATA,
     "voltage_kV,axial_strain_pct,sigma_axial_strain_pct\n2,4.1,0\n", 0, {NULL},
     ":2:7: column 'sigma_axial_strain_pct': not a positive uncertainty (found 0"},
    {"calibrate-no-data", BOTH, CALIBRATE, CAL_DATA, "voltage_V,axial_strain_pct\n2000,\n", 0,
     {NULL}, ":1:1: no measured number (found 1 data row and 1 measured column"},
    {"calibrate-time-static", BOTH, CALIBRATE, CAL_DATA, "time_s,axial_strain\n1,0.01\n", 0,
     {NULL}, "--set calibrate.data: calibrate.data[0]: column 'time_s': a time is compared with "
     "history.csv, which only a transient study writes (found study static"},
    {"calibrate-data-scenario", BOTH, CALIBRATE,
     "calibrate.data=[{file: %s, set: {protocol.step: 0.7 V}}]",
     "voltage_V,axial_strain\n2000,0.04\n", 0, {NULL},
     "--set calibrate.data: calibrate.data[0]: this file's scenario is invalid: protocol.max: "
     "max is not reached in whole steps from start"},
    {"calibrate-data-scenario", BOTH, CALIBRATE, "calibrate.data=[{file: %s, set: {study: "
     "transient}}]", "voltage_V,axial_strain\n2000,0.04\n", 0, {NULL},
     "--set calibrate.data: calibrate.data[0].set.study: this file's scenario is invalid: "
     "study: transient is not available with model analytic"},
    /* what a study can run */
    {"analytic-transient", BOTH, TRANSIENT, NULL, NULL, 0, {"model=analytic"},
     "--set model: model: cannot be combined with study transient: model analytic is "
     "quasi-static"},
    {"analytic-frequency", BOTH, TRANSIENT, NULL, NULL, 0,
     {"model=analytic", "study=frequency-response"},
     "--set study: study: frequency-response is not available with model analytic: model "
     "analytic is quasi-static"},
    {"transient-charge-protocol", BOTH, TRANSIENT, NULL, NULL, 0,
     {"protocol.type=charge", "protocol.max=50 nC"}, "protocol.type"},
    {"static-protocol", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=static", "protocol.type=ramp", "protocol.rate=100 V/s", "!load.mass_damping",
      "!output.history_interval"},
     "--set protocol.type: protocol.type: ramp is not available with study static"},
    {"static-levels", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=static", "protocol.step=0.01 V", "protocol.max=600 V", "protocol.down=true",
      "!load.mass_damping", "!output.history_interval"},
     "transient-base.yaml: protocol: too many static levels (found 120001, up and down"},
    {"static-levels", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=sweep", "protocol.max=2 kV", "sweep.parameter=protocol.step",
      "sweep.values=[500 V, 0.02 V]", "sweep.inner_study=static", "!load.mass_damping",
      "!output.history_interval"},
     "too many static levels (found 100001; expected 1 to 100000: a larger protocol.step, or a "
     "transient study) (at sweep point 2: protocol.step = 0.02 V)"},
    {"static-charge-points", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=static", "protocol.type=charge", "protocol.max=50 nC", "protocol.points=1",
      "!load.mass_damping", "!output.history_interval"},
     "protocol.points"},
    {"checkpoint-study", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=static", "output.checkpoint_interval=1 s", "!load.mass_damping",
      "!output.history_interval"},
     "--set output.checkpoint_interval: output.checkpoint_interval: not used by study static"},
    {"sweep-value", BOTH, TRANSIENT, NULL, NULL, 0,
     {"study=sweep", "sweep.parameter=geometry.inner_radius", "sweep.values=[100 um, 300 um]",
      "sweep.inner_study=static", "!load.mass_damping", "!output.history_interval"},
     "geometry.inner_radius: must be smaller than outer_radius"},
    /* run --resume */
    {"resume-study", RESUME, STATIC, NULL, NULL, 0, {NULL},
     "--resume continues a transient study from its checkpoint or a sweep with its points not "
     "yet done (found study static"},
    {"resume-checkpoint", RESUME, TRANSIENT, NULL, "not a checkpoint\n", 0, {NULL},
     "not an hfdea checkpoint"},
    /* hfdea fit */
    {"fit-no-stretch", FIT, NULL, NULL, "stress_kPa\n2\n", 0, {NULL},
     ":1:1: no stretch column (found 1 column; expected stretch[_pct|_%], or strain"},
    {"fit-no-stress", FIT, NULL, NULL, "strain_pct\n10\n", 0, {NULL},
     ":1:1: no stress column (found 1 column; expected nominal_stress_<unit> (a pressure"},
    {"fit-two-columns", FIT, NULL, NULL, "strain_pct,stress_kPa,true_stress_kPa\n10,2,2.2\n", 0,
     {NULL}, ":1:23: column 'true_stress_kPa': a second stress column (found 'stress_kPa' and "
     "'true_stress_kPa'; expected one"},
    {"fit-stretch-range", FIT, NULL, NULL, "strain_pct,stress_kPa\n10,2\n-100,3\n", 0, {NULL},
     ":3:1: column 'strain_pct': not a strain (found -1, the stretch 0"},
    {"csv-no-unit", FIT, NULL, NULL, "stretch,stress\n1.1,100\n", 0, {NULL},
     ":1:9: column 'stress': no unit (found 'stress'; expected stress_<unit> (a pressure: Pa, "
     "kPa, MPa, GPa))"},
    /* hfdea fit-dielectric */
    {"drs-missing-column", FIT_DIELECTRIC, NULL, NULL, "frequency_Hz,permittivity_real\n1,3\n",
     0, {NULL}, ":1:1: no permittivity_imag column (expected permittivity_imag"},
    {"drs-frequency-range", FIT_DIELECTRIC, NULL, NULL,
     "frequency_kHz,permittivity_real,permittivity_imag\n1,3,0.1\n-2,2.9,0.1\n", 0, {NULL},
     ":3:1: column 'frequency_kHz': not a frequency (found -2000 Hz; expected a frequency > 0)"},
    {"drs-terms", FIT_DIELECTRIC, NULL, NULL,
     "frequency_Hz,permittivity_real,permittivity_imag\n1,3,0.1\n2,2.9,0.1\n", 0,
     {"--terms=9"}, ": 9 Debye terms (expected 1 to 8)"},
    {"drs-too-few", FIT_DIELECTRIC, NULL, NULL,
     "frequency_Hz,permittivity_real,permittivity_imag\n1,3,0.1\n1,2.9,0.1\n", 0, {NULL},
     ": 1 distinct frequencies cannot determine 1 Debye term (expected at least 2"},
    {"drs-all-zero", FIT_DIELECTRIC, NULL, NULL,
     "frequency_Hz,permittivity_real,permittivity_imag\n1,0,0\n2,0,0\n", 0, {NULL},
     ": every permittivity is 0"},
    {"drs-negative-loss", FIT_DIELECTRIC, NULL, NULL,
     "frequency_Hz,permittivity_real,permittivity_imag\n1,3,-0.1\n2,2.9,-0.2\n3,2.8,0.01\n",
     0, {NULL}, ":3:7: column 'permittivity_imag': negative loss (found -0.2 at 2 Hz; the "
     "column sums to a negative loss; expected the loss eps'' >= 0: the convention is eps* = "
     "eps' - i eps'', eps'' >= 0 for a lossy dielectric; a spectrum written as eps' + i eps'' "
     "has eps'' < 0: negate the column)"},
    /* the library */
    {"csv-sigma-alone", LIBRARY, NULL, NULL, "voltage_V,sigma_axial_strain_pct\n1,2\n", 0,
     {NULL}, ":1:11: column 'sigma_axial_strain_pct': an uncertainty without its values"},
    {"csv-unreadable", LIBRARY, NULL, NULL, NULL, 0, {NULL}, "cannot read the file"},
    {"csv-unreadable", LIBRARY, NULL, NULL, "", 0, {NULL}, "read error"},
};
enum { N_CASES = (int)(sizeof cases_ / sizeof cases_[0]) };

/* ---- 1. the tags in the source --------------------------------------------- */

typedef struct tag_list {
  int n;
  char id[MAX_IDS][ID_LEN];
} tag_list;

static void add_tag(tag_list *t, const char *id) {
  for (int i = 0; i < t->n; i++)
    if (!strcmp(t->id[i], id)) return;
  CHECK(t->n < MAX_IDS);
  if (t->n < MAX_IDS) snprintf(t->id[t->n++], ID_LEN, "%s", id);
}

/* An error site: a line that returns an input error. */
static int is_site(const char *line) {
  return strstr(line, "HFDEA_ERR_INPUT") || strstr(line, "HFDEA_ERR_UNSUPPORTED") ||
         strstr(line, "return data_fail(") || strstr(line, "return hfdea_data_error(");
}

/* The tags of one file; a site without a tag on its line or the two before fails. */
static void scan_file(const char *path, tag_list *tags) {
  char *text = spawn_slurp(path), *save = NULL;
  const char *prev[2] = {"", ""};
  int lineno = 0;
  CHECK(text && text[0]);
  for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
    lineno++; /* (blank lines are not counted: the message names the site's text) */
    const char *tag = strstr(line, "exit2: ");
    if (tag) {
      char id[ID_LEN];
      if (sscanf(tag + strlen("exit2: "), "%47[a-z0-9-]", id) == 1) add_tag(tags, id);
    }
    if (is_site(line) && !tag && !strstr(prev[0], "exit2: ") && !strstr(prev[1], "exit2: ")) {
      printf("%s: an input error without an 'exit2: ID' tag: %s\n", path, line);
      CHECK(0);
    }
    prev[1] = prev[0];
    prev[0] = line;
  }
  free(text);
}

/* Every .c file of src/FOLDER. */
static void scan_folder(const char *project, const char *folder, tag_list *tags) {
  char dir[PATH], path[2 * PATH];
  snprintf(dir, sizeof dir, "%s/src/%s", project, folder);
  DIR *d = opendir(dir);
  CHECK(d != NULL);
  for (struct dirent *e; d && (e = readdir(d));) {
    const size_t n = strlen(e->d_name);
    if (n < 3 || strcmp(e->d_name + n - 2, ".c")) continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    scan_file(path, tags);
  }
  if (d) closedir(d);
}

static void scan_sources(const char *project, tag_list *tags) {
  char path[2 * PATH];
  scan_folder(project, "study", tags);
  scan_folder(project, "study_io", tags);
  scan_folder(project, "equilibrium", tags);
  snprintf(path, sizeof path, "%s/src/output/csv_read.c", project);
  scan_file(path, tags);
  snprintf(path, sizeof path, "%s/src/scenario/source.c", project);
  scan_file(path, tags);
  snprintf(path, sizeof path, "%s/src/fit/fit_read.c", project);
  scan_file(path, tags);
  snprintf(path, sizeof path, "%s/src/fit/fit_debye.c", project);
  scan_file(path, tags);
}

/* Every tag has a case and every case a tag. */
static void cross_check(const tag_list *tags) {
  for (int i = 0; i < tags->n; i++) {
    const char *id = tags->id[i];
    if (!strcmp(id, "sink") || !strcmp(id, "after-run")) continue;
    int found = 0;
    for (int k = 0; k < N_CASES; k++) found |= !strcmp(cases_[k].id, id);
    if (!found) printf("exit2: %s has no case in tests/study/test_inputs.c\n", id);
    CHECK(found);
  }
  for (int k = 0; k < N_CASES; k++) {
    int found = 0;
    for (int i = 0; i < tags->n; i++) found |= !strcmp(cases_[k].id, tags->id[i]);
    if (!found) printf("case %s: no such tag in the sources\n", cases_[k].id);
    CHECK(found);
  }
  printf("%d tags, %d cases\n", tags->n, N_CASES);
}

/* ---- 2. and 3. the cases ------------------------------------------------------ */

/* The case's data file (absolute path into `path`), "" if none. */
static void write_data(const input_case *c, int k, char *path, size_t size) {
  char cwd[PATH - 32];
  path[0] = '\0';
  if (!c->data && strcmp(c->id, "csv-too-many-rows")) return;
  CHECK(getcwd(cwd, sizeof cwd) != NULL);
  snprintf(path, size, "%s/case-%02d.csv", cwd, k);
  FILE *f = fopen(path, "wb");
  CHECK(f != NULL);
  if (!f) return;
  if (c->data) {
    fwrite(c->data, 1, c->data_len ? c->data_len : strlen(c->data), f);
  } else { /* one row more than the reader takes */
    fputs("time_s,voltage_V\n", f);
    for (long i = 0; i <= HFDEA_DATA_MAX_ROWS; i++) fputs("0,0\n", f);
  }
  fclose(f);
}

/* argv of `hfdea CMD SCENARIO [extra...] --set ...` into av (strings in buf). */
static int command(const input_case *c, const char *hfdea, const char *src, const char *cmd,
                   const char *data, char **av, char buf[][PATH], const char *const *extra) {
  int n = 0, b = 0;
  av[n++] = (char *)hfdea;
  av[n++] = (char *)cmd;
  snprintf(buf[b], PATH, "%s/%s", src, c->scenario);
  av[n++] = buf[b++];
  for (; extra && *extra; extra++) av[n++] = (char *)*extra;
  if (c->file_key && data[0]) {
    av[n++] = "--set";
    if (strstr(c->file_key, "%s"))
      snprintf(buf[b], PATH, c->file_key, data);
    else
      snprintf(buf[b], PATH, "%s=%s", c->file_key, data);
    av[n++] = buf[b++];
  }
  for (int i = 0; i < MAX_SETS && c->sets[i]; i++) {
    const int unset = c->sets[i][0] == '!';
    av[n++] = unset ? "--unset" : "--set";
    av[n++] = (char *)c->sets[i] + unset;
  }
  av[n] = NULL;
  return n;
}

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

static void run_both(const input_case *c, int k, const char *hfdea, const char *src,
                     const char *data) {
  char *av[32], buf[MAX_SETS + 4][PATH], out[PATH], scratch[PATH];
  snprintf(out, sizeof out, "out-%02d", k);
  const char *run_extra[] = {"-o", out, "--quiet", NULL};
  spawn_result v, r;
  command(c, hfdea, src, "validate", data, av, buf, NULL);
  snprintf(scratch, sizeof scratch, "spawn-v-%02d", k);
  const int cv = spawn_run(av, scratch, &v);
  command(c, hfdea, src, "run", data, av, buf, run_extra);
  snprintf(scratch, sizeof scratch, "spawn-r-%02d", k);
  const int cr = spawn_run(av, scratch, &r);
  const int same = !strcmp(v.err, r.err), has = strstr(v.err, c->want) != NULL;
  printf("%-26s validate %d, run %d%s: %s", c->id, cv, cr, same ? "" : " (stderr differs)",
         v.err);
  if (!same) printf("  run: %s", r.err);
  if (!has) printf("  wanted: ...%s...\n", c->want);
  CHECK(cv == 2 && cr == 2 && same && has);
  CHECK(!exists(out)); /* run wrote nothing */
  spawn_free(&v);
  spawn_free(&r);
}

static void run_resume(const input_case *c, int k, const char *hfdea, const char *src) {
  char *av[32], buf[MAX_SETS + 4][PATH], dir[PATH], scratch[PATH], ck[2 * PATH];
  snprintf(dir, sizeof dir, "resume-%02d", k);
  CHECK(mkdir(dir, 0777) == 0 || exists(dir));
  if (c->data) { /* a file where the checkpoint belongs */
    snprintf(ck, sizeof ck, "%s/checkpoint", dir);
    FILE *f = fopen(ck, "w");
    CHECK(f != NULL);
    if (f) fputs(c->data, f), fclose(f);
  }
  const char *extra[] = {"--resume", dir, "--quiet", NULL};
  command(c, hfdea, src, "run", "", av, buf, extra);
  snprintf(scratch, sizeof scratch, "spawn-%02d", k);
  spawn_result r;
  const int code = spawn_run(av, scratch, &r);
  printf("%-26s run --resume %d: %s", c->id, code, r.err);
  CHECK(code == 2 && strstr(r.err, c->want) != NULL);
  snprintf(ck, sizeof ck, "%s/history.csv", dir);
  CHECK(!exists(ck));
  spawn_free(&r);
}

static void run_fit(const input_case *c, int k, const char *hfdea, const char *data) {
  char scratch[PATH];
  char *av[] = {(char *)hfdea, c->kind == FIT ? "fit" : "fit-dielectric", (char *)data,
                (char *)c->sets[0], NULL};
  snprintf(scratch, sizeof scratch, "spawn-%02d", k);
  spawn_result r;
  const int code = spawn_run(av, scratch, &r);
  printf("%-26s fit %d: %s", c->id, code, r.err);
  CHECK(code == 2 && strstr(r.err, c->want) != NULL);
  spawn_free(&r);
}

/* The reader's sites no consumer reaches: an uncertainty column (calibration
 * data will have them), a file that cannot be opened or read. */
static void run_library(const input_case *c, const char *data) {
  static const hfdea_data_quantity q[] = {
      {"voltage", HFDEA_DIM_VOLTAGE, 0, NULL},
      {"axial_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK | HFDEA_DATA_SIGMA, NULL}};
  static const hfdea_data_spec spec = {"voltage_V,axial_strain", q, 2, 0};
  const char *path = data[0] ? data : "no-such-dir/none.csv";
  if (c->data && !c->data[0]) path = "."; /* a directory opens, and its read fails */
  hfdea_data_table t;
  const int rc = hfdea_data_read(path, &spec, &t);
  printf("%-26s library %d: %s\n", c->id, rc, hfdea_error_message());
  CHECK(rc < 0 && strstr(hfdea_error_message(), c->want) != NULL);
  CHECK(t.n_rows == 0 && t.values == NULL);
  hfdea_error_clear();
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  const char *hfdea = argv[1], *src = argv[2], *project = argv[3];
  tag_list tags = {0};
  scan_sources(project, &tags);
  cross_check(&tags);
  for (int k = 0; k < N_CASES; k++) {
    const input_case *c = &cases_[k];
    char data[PATH];
    write_data(c, k, data, sizeof data);
    switch (c->kind) {
      case BOTH: run_both(c, k, hfdea, src, data); break;
      case RESUME: run_resume(c, k, hfdea, src); break;
      case FIT:
      case FIT_DIELECTRIC: run_fit(c, k, hfdea, data); break;
      case LIBRARY: run_library(c, c->data && c->data[0] ? data : ""); break;
    }
  }
  CHECK_DONE();
}
