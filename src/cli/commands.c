/* hfdea run / hfdea validate / hfdea keys: the commands that load one or more
 * scenarios (with --set and --unset overrides) and the key reference. */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli.h"
#include "hfdea/scenario.h"
#include "output/schema.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "scenario/scenario.h"

/* Set by the first Ctrl-C of `hfdea run`: the run's cancel flag
 * (hfdea_run_options.cancel).  A signal handler can only reach a flag like
 * this one, which is why it is the CLI's one piece of static state. */
static volatile sig_atomic_t interrupted_ = 0;

static void on_interrupt(int sig) {
  (void)sig;
  interrupted_ = 1; /* SA_RESETHAND: a second Ctrl-C kills as before */
}

/* The first SIGINT stops the run at its next check, which then ends as after
 * an event: the outputs so far, summary.json and the manifest written, exit 3. */
static void catch_interrupt(int on) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = on ? on_interrupt : SIG_DFL;
  sa.sa_flags = on ? SA_RESETHAND : 0;
  sigaction(SIGINT, &sa, NULL);
}

/* Parsed arguments shared by run and validate. */
typedef struct cli_args {
  const char **files;
  int n_files;
  hfdea_override *set;
  int n_set;
  const char *output;
  const char *resume; /* --resume DIR */
  int quiet;
  int force;          /* --force: write into a directory no hfdea run wrote */
  int jobs;           /* --jobs N: a sweep's worker processes (0: one per core) */
  int drop_unused;    /* --drop-unused: unset (and name) the given keys the
                         model or study does not use, instead of refusing them */
  int help;
} cli_args;

static void args_free(cli_args *a) {
  free(a->files);
  for (int i = 0; i < a->n_set; i++) free((char *)a->set[i].key);
  free(a->set);
  memset(a, 0, sizeof *a);
}

/* Split "KEY=VALUE" into a new override (key allocated, value points into arg). */
static int add_set(cli_args *a, const char *cmd, const char *arg) {
  const char *eq = arg ? strchr(arg, '=') : NULL;
  if (!eq || eq == arg) {
    fprintf(stderr, "hfdea %s: --set needs KEY=VALUE (found '%s'; expected e.g. --set "
            "geometry.inner_radius=\"150 um\")\n", cmd, arg ? arg : "");
    return HFDEA_EXIT_BAD_INPUT;
  }
  char *key = malloc((size_t)(eq - arg) + 1);
  if (!key) return HFDEA_EXIT_INTERNAL;
  memcpy(key, arg, (size_t)(eq - arg));
  key[eq - arg] = '\0';
  a->set[a->n_set].key = key;
  a->set[a->n_set].value = eq + 1;
  a->n_set++;
  return HFDEA_EXIT_OK;
}

/* Add "--unset KEY" (key copied). */
static int add_unset(cli_args *a, const char *cmd, const char *arg) {
  if (!arg || !arg[0] || strchr(arg, '=')) {
    fprintf(stderr, "hfdea %s: --unset needs a KEY or a section (found '%s'; expected e.g. "
            "--unset protocol.step or --unset mesh)\n", cmd, arg ? arg : "");
    return HFDEA_EXIT_BAD_INPUT;
  }
  size_t n = strlen(arg) + 1;
  char *key = malloc(n);
  if (!key) return HFDEA_EXIT_INTERNAL;
  memcpy(key, arg, n);
  a->set[a->n_set].key = key;
  a->set[a->n_set].value = HFDEA_UNSET;
  a->n_set++;
  return HFDEA_EXIT_OK;
}

/* 1 if argv[*i] is the option `name` with a value, as "NAME VALUE" (then *i
 * moves on to the value) or "NAME=VALUE" ("-s" only the first form);
 * *value is NULL when the value is missing. */
static int option_value(int argc, char **argv, int *i, const char *name, const char **value) {
  const char *arg = argv[*i];
  const size_t n = strlen(name);
  if (!strcmp(arg, name)) {
    *value = *i + 1 < argc ? argv[++*i] : NULL;
    return 1;
  }
  if (name[1] == '-' && !strncmp(arg, name, n) && arg[n] == '=') {
    *value = arg + n + 1;
    return 1;
  }
  return 0;
}

enum { CLI_MAX_JOBS = 1024 }; /* --jobs: more processes than any one machine runs well */

/* --jobs N: 1 .. CLI_MAX_JOBS worker processes.  0, or 1 after a message. */
static int parse_jobs(const char *cmd, const char *value, int *jobs) {
  char *end = NULL;
  const long n = value ? strtol(value, &end, 10) : 0;
  if (!value || end == value || *end || n < 1 || n > CLI_MAX_JOBS) {
    fprintf(stderr, "hfdea %s: --jobs: not a process count (found '%s'; expected a whole "
            "number from 1 to %d, e.g. --jobs 4)\n", cmd, value ? value : "", CLI_MAX_JOBS);
    return 1;
  }
  *jobs = (int)n;
  return 0;
}

/* Parse argv (argv[0] is the subcommand).  `with_run` enables -o and --quiet. */
static int parse_args(int argc, char **argv, int with_run, cli_args *a) {
  static const char *const run_opts[] = {"--set",   "--unset", "--drop-unused", "--output",
                                         "-o",      "--quiet", "-q",            "--resume",
                                         "--force", "--jobs",  "-j",            "--debug",
                                         "--help",  NULL};
  static const char *const validate_opts[] = {"--set",   "--unset", "--drop-unused",
                                              "--debug", "--help",  NULL};
  const char *cmd = argv[0];
  memset(a, 0, sizeof *a);
  a->files = calloc((size_t)argc, sizeof *a->files);
  a->set = calloc((size_t)argc, sizeof *a->set);
  if (!a->files || !a->set) return HFDEA_EXIT_INTERNAL;
  int only_files = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i], *value = NULL;
    if (only_files || arg[0] != '-' || !strcmp(arg, "-")) {
      a->files[a->n_files++] = arg;
    } else if (!strcmp(arg, "--")) {
      only_files = 1;
    } else if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
      a->help = 1;
    } else if (!strcmp(arg, "--drop-unused")) {
      a->drop_unused = 1;
    } else if (option_value(argc, argv, &i, "--set", &value) ||
               option_value(argc, argv, &i, "-s", &value) ||
               option_value(argc, argv, &i, "--unset", &value)) {
      const int unset = !strncmp(arg, "--unset", 7);
      if (!value) {
        fprintf(stderr, "hfdea %s: %s needs %s\n", cmd, arg, unset ? "a KEY" : "KEY=VALUE");
        return HFDEA_EXIT_BAD_INPUT;
      }
      int rc = unset ? add_unset(a, cmd, value) : add_set(a, cmd, value);
      if (rc) return rc;
    } else if (with_run && (!strcmp(arg, "-o") || !strcmp(arg, "--output"))) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        fprintf(stderr, "hfdea %s: %s needs a directory\n", cmd, arg);
        return HFDEA_EXIT_BAD_INPUT;
      }
      a->output = argv[++i];
    } else if (with_run && !strncmp(arg, "--output=", 9) && arg[9]) {
      a->output = arg + 9;
    } else if (with_run && !strcmp(arg, "--resume")) {
      if (i + 1 >= argc || !argv[i + 1][0]) {
        fprintf(stderr, "hfdea %s: --resume needs the output directory of the interrupted run\n",
                cmd);
        return HFDEA_EXIT_BAD_INPUT;
      }
      a->resume = argv[++i];
    } else if (with_run && !strncmp(arg, "--resume=", 9) && arg[9]) {
      a->resume = arg + 9;
    } else if (with_run && (!strcmp(arg, "--quiet") || !strcmp(arg, "-q"))) {
      a->quiet = 1;
    } else if (with_run && !strcmp(arg, "--force")) {
      a->force = 1;
    } else if (with_run && option_value(argc, argv, &i, "--jobs", &value)) {
      if (parse_jobs(cmd, value, &a->jobs)) return HFDEA_EXIT_BAD_INPUT;
    } else if (with_run && option_value(argc, argv, &i, "-j", &value)) {
      if (parse_jobs(cmd, value, &a->jobs)) return HFDEA_EXIT_BAD_INPUT;
    } else {
      return cli_unknown_option(cmd, arg, with_run ? run_opts : validate_opts);
    }
  }
  return HFDEA_EXIT_OK;
}

void cli_help_run(FILE *out) {
  fprintf(out,
          "hfdea run -- validate a scenario, run its study and write the outputs\n"
          "\n"
          "Usage:\n"
          "  hfdea run FILE [-o DIR] [--set KEY=VALUE]... [--unset KEY]...\n"
          "            [--drop-unused] [--quiet] [--force] [--jobs N] [--debug]\n"
          "  hfdea run FILE --resume DIR [--set KEY=VALUE]... [--quiet] [--debug]\n"
          "\n"
          "The whole scenario (with every override) is checked before anything is written:\n"
          "a bad input leaves the output directory untouched. The study named by `study:`\n"
          "(transient, static, frequency-response or sweep) then runs and writes\n"
          "history.csv, steady.csv, bode.csv or sweep.csv, summary.json, fields/ and\n"
          "plots/ into the output directory (default: output.directory of the file).\n"
          "\n"
          "The output directory belongs to the run. Its file %s lists every file\n"
          "the run wrote; the next run into the directory first deletes exactly those\n"
          "(a file of yours in it, such as notes.txt, stays), so the outputs of two runs\n"
          "never mix. A directory that is not empty and has no %s was not\n"
          "written by hfdea: it is refused (exit 2) unless --force is given.\n"
          "\n"
          "What is printed:\n"
          "  stdout  a line per level (static), per dwell or segment (transient), per\n"
          "          frequency and per sweep point, then a summary of the run: output\n"
          "          directory, prestretch, final strains, pull-in or the event that\n"
          "          stopped it, warnings, wall time. The same in a terminal and in a\n"
          "          batch log (stdout redirected to a file).\n"
          "  stderr  errors (the message only; the internal trace with --debug),\n"
          "          warnings, and in a terminal a progress bar with an ETA.\n"
          "\n"
          "Options:\n"
          "  -o, --output DIR     write the outputs into DIR instead of output.directory\n"
          "  --set KEY=VALUE      override one key as if written in the file, e.g.\n"
          "                       --set material.relative_permittivity=3.2\n"
          "                       --set geometry.inner_radius=\"150 um\"\n"
          "                       --set electrodes.outer_coverage=\"[0.1, 0.9]\"\n"
          "                       (repeatable; the same checks as the file)\n"
          "  --unset KEY          remove KEY, or the whole section KEY, from the file\n"
          "                       before the --set values apply: switch protocol type,\n"
          "                       model or study without editing the file, e.g.\n"
          "                       --set protocol.type=ramp --unset protocol.step\n"
          "                       --set protocol.rate=\"100 V/s\" (a key the model or\n"
          "                       study does not use is an error, never ignored)\n"
          "  --drop-unused        unset every key or block of the file that the chosen\n"
          "                       model or study does not use, naming each on stderr,\n"
          "                       instead of refusing them: switch study in one step,\n"
          "                       e.g. --set study=static --drop-unused\n"
          "  -j, --jobs N         a sweep runs its points in N worker processes (default:\n"
          "                       one per processor; under mpirun one per rank); a\n"
          "                       calibration the columns of each Jacobian, an\n"
          "                       optimization the points of each poll (default: one\n"
          "                       process; not under mpirun)\n"
          "  --resume DIR         continue the interrupted transient run in DIR from\n"
          "                       DIR/checkpoint (written every output.checkpoint_interval);\n"
          "                       FILE and --set must give the same scenario; the run ends\n"
          "                       with the outputs an uninterrupted run writes; or the\n"
          "                       interrupted sweep in DIR: the points whose folder\n"
          "                       finished are kept, the others run\n"
          "  --force              write into a non-empty directory that no hfdea run wrote:\n"
          "                       files of the same names are overwritten, nothing else is\n"
          "                       deleted\n"
          "  -q, --quiet          print nothing but errors (no lines, summary, warnings\n"
          "                       or progress bar)\n"
          "  --debug              errors and warnings with the internal trace (also\n"
          "                       HFDEA_DEBUG=1)\n"
          "  -h, --help           this help\n"
          "\n"
          "Examples:\n"
          "  hfdea run scenarios/fiber1-staircase.yaml\n"
          "  hfdea run scenarios/fiber1-staircase.yaml -o out/f1 --unset load.hanging_mass \\\n"
          "      --set load.prestretch=1.2\n"
          "  hfdea run scenarios/fiber1-staircase.yaml -o out/f1 > f1.log   (batch log)\n"
          "  hfdea run scenarios/fiber1-frequency.yaml --set frequency_response.method=both\n"
          "  mpirun -np 2 hfdea run scenarios/fiber-inner-diameter.yaml   (points over 2 ranks)\n"
          "  hfdea run fiber.yaml -o out/f1 --set output.checkpoint_interval=\"10 s\"\n"
          "  hfdea run fiber.yaml --resume out/f1 --set output.checkpoint_interval=\"10 s\"\n"
          "\n",
          HFDEA_FILE_MANIFEST, HFDEA_FILE_MANIFEST);
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_BAD_INPUT, HFDEA_EXIT_STOPPED,
                              HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
}

void cli_help_validate(FILE *out) {
  fprintf(out,
          "hfdea validate -- check scenario files and print them fully resolved\n"
          "\n"
          "Usage:\n"
          "  hfdea validate FILE... [--set KEY=VALUE]... [--unset KEY]... [--drop-unused]\n"
          "\n"
          "Each FILE is parsed and checked like `hfdea run` would before it computes\n"
          "(units, unknown keys, ranges, cross-field rules, and the data files it reads:\n"
          "protocol table, compare: data); every error of every file is printed to\n"
          "stderr as file:line:column: key.path: what (found ...; expected ...), for a\n"
          "data file as data.csv:line:column: column 'name': what.\n"
          "Each valid file is printed to stdout as YAML with every default filled in and\n"
          "every value in SI units, each number in the fewest digits that read back to\n"
          "the same value -- a scenario file that loads back to the same thing. Keys\n"
          "the model and study do not use are refused in the input and left out here.\n"
          "\n"
          "Options:\n"
          "  --set KEY=VALUE   override a key in every FILE (repeatable)\n"
          "  --unset KEY       remove a key or a whole section from every FILE first\n"
          "  --drop-unused     unset (and name on stderr) the keys and blocks the model\n"
          "                    or study does not use, instead of refusing them\n"
          "  --debug           errors with the internal trace (also HFDEA_DEBUG=1)\n"
          "  -h, --help        this help\n"
          "\n"
          "Examples:\n"
          "  hfdea validate scenarios/*.yaml\n"
          "  hfdea validate fiber.yaml --set protocol.max=\"3 kV\" > resolved.yaml\n"
          "  hfdea validate scenarios/fiber1-measured.yaml --set model=analytic --unset mesh \\\n"
          "      --unset material.bulk_modulus\n"
          "  hfdea keys        every key, its unit, default, range and the models and\n"
          "                    studies that use it\n"
          "\n");
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_BAD_INPUT, HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
}

/* --drop-unused: the overrides of `a` followed by an --unset of every given
 * key or block that the scenario's model or study does not use, each named on
 * stderr (nothing is ignored silently).  *ov is allocated (keys point into
 * `names` or `a`); returns an exit code. */
static int with_unused_unset(const char *file, const cli_args *a, hfdea_diagnostics *names,
                             hfdea_override **ov, int *n_ov) {
  *ov = NULL;
  *n_ov = a->n_set;
  int rc = hfdea_scenario_unused(file, a->set, a->n_set, names, NULL);
  hfdea_error_clear(); /* any other error: the real load below reports it */
  (void)rc;
  const int n = hfdea_diagnostics_count(names);
  *ov = calloc((size_t)(a->n_set + n + 1), sizeof **ov);
  if (!*ov) return HFDEA_EXIT_INTERNAL;
  for (int i = 0; i < a->n_set; i++) (*ov)[i] = a->set[i];
  for (int i = 0; i < n; i++) {
    char *entry = (char *)hfdea_diagnostics_message(names, i);
    fprintf(stderr, "%s: --drop-unused removes %s\n", file, entry);
    char *space = strchr(entry, ' ');
    if (space) *space = '\0'; /* the entry's key path */
    (*ov)[(*n_ov)++] = (hfdea_override){entry, HFDEA_UNSET};
  }
  return HFDEA_EXIT_OK;
}

/* Load one file and check its inputs as a run would (the data files, what
 * the study can run: hfdea_study_check_inputs), so validate refuses what run
 * refuses; print the diagnostics.  Returns an exit code. */
static int load_one(const char *file, const cli_args *a, const cli_context *ctx,
                    hfdea_scenario **s) {
  hfdea_diagnostics *d = hfdea_diagnostics_create(), *names = hfdea_diagnostics_create();
  hfdea_override *ov = a->set;
  int n_ov = a->n_set;
  if (!d || !names || (a->drop_unused && with_unused_unset(file, a, names, &ov, &n_ov))) {
    hfdea_diagnostics_free(&d);
    hfdea_diagnostics_free(&names);
    return HFDEA_EXIT_INTERNAL;
  }
  int rc = hfdea_scenario_load(file, ov, n_ov, s, d);
  if (rc == HFDEA_OK) {
    rc = hfdea_study_check_inputs(*s, d);
    if (rc != HFDEA_OK) hfdea_scenario_free(s);
  }
  if (rc != HFDEA_OK) {
    hfdea_diagnostics_print(d, stderr);
    if (hfdea_diagnostics_count(d) == 0 || rc == HFDEA_ERR_MEMORY || rc == HFDEA_ERR_INTERNAL)
      hfdea_error_report(stderr, ctx->debug);
    else
      hfdea_error_clear();
    int n = hfdea_diagnostics_count(d);
    if (rc == HFDEA_ERR_INPUT)
      fprintf(stderr, "%s: %d error%s\n", file, n, n == 1 ? "" : "s");
  }
  if (ov != a->set) free(ov);
  hfdea_diagnostics_free(&names);
  hfdea_diagnostics_free(&d);
  return rc == HFDEA_OK ? HFDEA_EXIT_OK : hfdea_status_exit_code(rc);
}

int cli_validate(int argc, char **argv, const cli_context *ctx) {
  cli_args a;
  int rc = parse_args(argc, argv, 0, &a);
  if (rc == HFDEA_EXIT_OK && a.help) {
    cli_help_validate(stdout);
  } else if (rc == HFDEA_EXIT_OK && a.n_files == 0) {
    fprintf(stderr, "hfdea validate: no scenario file given\nTry 'hfdea validate --help'.\n");
    rc = HFDEA_EXIT_BAD_INPUT;
  } else if (rc == HFDEA_EXIT_OK) {
    for (int i = 0; i < a.n_files; i++) {
      hfdea_scenario *s = NULL;
      int one = load_one(a.files[i], &a, ctx, &s);
      if (one == HFDEA_EXIT_OK) {
        if (a.n_files > 1) printf("%s# %s\n", i ? "---\n" : "", a.files[i]);
        if (hfdea_scenario_write_yaml(s, stdout) != HFDEA_OK) {
          hfdea_error_report(stderr, ctx->debug);
          one = HFDEA_EXIT_INTERNAL;
        }
      }
      hfdea_scenario_free(&s);
      if (one > rc) rc = one;
    }
    fflush(stdout);
  }
  args_free(&a);
  return rc;
}

int cli_run(int argc, char **argv, const cli_context *ctx) {
  cli_args a;
  int rc = parse_args(argc, argv, 1, &a);
  if (rc == HFDEA_EXIT_OK && a.help) {
    cli_help_run(stdout);
  } else if (rc == HFDEA_EXIT_OK && a.n_files != 1) {
    fprintf(stderr, "hfdea run: %s (found %d files; expected exactly one)\nTry 'hfdea run "
            "--help'.\n", a.n_files ? "one scenario at a time" : "no scenario file given",
            a.n_files);
    rc = HFDEA_EXIT_BAD_INPUT;
  } else if (rc == HFDEA_EXIT_OK && a.resume && a.output && strcmp(a.resume, a.output) != 0) {
    fprintf(stderr, "hfdea run: --resume %s continues in that directory; -o %s names another "
            "(give one of them)\n", a.resume, a.output);
    rc = HFDEA_EXIT_BAD_INPUT;
  } else if (rc == HFDEA_EXIT_OK) {
    hfdea_scenario *s = NULL;
    rc = load_one(a.files[0], &a, ctx, &s);
    if (rc == HFDEA_EXIT_OK) {
      hfdea_run_options opt;
      memset(&opt, 0, sizeof opt);
      opt.output_directory = a.resume ? a.resume : a.output;
      opt.resume = a.resume != NULL;
      opt.quiet = a.quiet;
      opt.progress = isatty(fileno(stderr)) && !a.quiet;
      opt.force = a.force;
      opt.debug = ctx->debug;
      opt.jobs = a.jobs;
      opt.cancel = &interrupted_;
      catch_interrupt(1);
      int st = hfdea_study_run(s, &opt);
      catch_interrupt(0);
      if (st != HFDEA_OK) {
        hfdea_error_report(stderr, ctx->debug);
        rc = hfdea_status_exit_code(st);
        if (st == HFDEA_ERR_MEMORY)
          fprintf(stderr, "hfdea run: out of memory. Try a coarser mesh (mesh.radial_elements, "
                  "mesh.axial_elements) or a machine with more memory; the outputs written so "
                  "far are kept.\n");
      }
    }
    hfdea_scenario_free(&s);
  }
  args_free(&a);
  return rc;
}

void cli_help_keys(FILE *out) {
  fprintf(out,
          "hfdea keys -- print the scenario reference (Markdown)\n"
          "\n"
          "Usage:\n"
          "  hfdea keys [--format md]\n"
          "\n"
          "Prints every scenario key with its type, unit, default, allowed values, the\n"
          "models and studies that use it and what it means, the rules about paths and\n"
          "units, and every accepted unit -- generated from the key table the loader\n"
          "uses, so it is always exact. docs/scenario-reference.md is this output.\n"
          "\n");
  static const int codes[] = {HFDEA_EXIT_OK, HFDEA_EXIT_BAD_INPUT, HFDEA_EXIT_INTERNAL};
  cli_help_exit_codes(out, codes, (int)(sizeof codes / sizeof codes[0]));
}

int cli_keys(int argc, char **argv, const cli_context *ctx) {
  (void)ctx; /* nothing here reports a trace */
  static const char *const opts[] = {"--format", "--help", NULL};
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      cli_help_keys(stdout);
      return HFDEA_EXIT_OK;
    }
    const char *format = NULL;
    if (!strcmp(argv[i], "--format"))
      format = i + 1 < argc ? argv[++i] : "";
    else if (!strncmp(argv[i], "--format=", 9))
      format = argv[i] + 9;
    if (format && !strcmp(format, "md")) continue;
    if (format) {
      fprintf(stderr, "hfdea keys: unknown format (found '%s'; expected --format md)\n",
              format);
      return HFDEA_EXIT_BAD_INPUT;
    }
    return cli_unknown_option("keys", argv[i], opts);
  }
  if (hfdea_scenario_write_reference(stdout) != HFDEA_OK || fflush(stdout) != 0) {
    hfdea_error_print(stderr);
    return HFDEA_EXIT_INTERNAL;
  }
  return HFDEA_EXIT_OK;
}
