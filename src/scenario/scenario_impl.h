/* hfdea -- private interface of src/scenario/: the key table, the YAML node
 * tree, diagnostics helpers and the shared cross-field checks.
 *
 * Nothing here is public API; tests (tests/scenario/) and the CLI include it to
 * iterate the key table (so new keys are covered by the --set tests
 * automatically) and to reuse the scenario limits. */
#ifndef HFDEA_SCENARIO_IMPL_H
#define HFDEA_SCENARIO_IMPL_H

#include <stddef.h>
#include <stdio.h>

#include "core/units.h"
#include "hfdea/scenario.h"
#include "scenario/scenario.h"

/* The expect: list a scenario points at (convert.c fills it, load.c frees
 * it with the scenario). */
struct hfdea_expectations {
  int n;
  hfdea_expect item[]; /* n */
};

/* ---- limits ----------------------------------------------------------------- */
enum {
  HFDEA_MAX_FILE_BYTES = 4 * 1024 * 1024, /* larger scenario files are refused      */
  HFDEA_MAX_DEPTH = 32,                   /* YAML nesting deeper than this is junk   */
  HFDEA_MAX_NODES = 200000,               /* YAML nodes per document                 */
  HFDEA_MAX_DIAGNOSTICS = 100             /* errors kept per load (then "too many") */
};

/* Bounds of a viscoelastic branch (its list items have no key-table entry). */
#define HFDEA_MAX_BRANCH_MODULUS 1e10 /* Pa */
#define HFDEA_MAX_BRANCH_TIME 1e9     /* s  (a Debye term's relaxation time too) */
/* Bound of a Debye term's delta_permittivity (as relative_permittivity's). */
#define HFDEA_MAX_DEBYE_DELTA 1e5

/* ---- diagnostics ------------------------------------------------------------ */

/* ---- units ------------------------------------------------------------------ */

/* ---- YAML node tree ----------------------------------------------------------- */

typedef enum { YN_SCALAR, YN_MAP, YN_SEQ } yn_type;

typedef struct ynode {
  yn_type type;
  int line, column;      /* 1-based start of the node                        */
  int quoted;            /* scalar was single- or double-quoted              */
  char *text;            /* scalar text (NUL-terminated), NULL otherwise     */
  struct ynode **kid;       /* MAP: key0, value0, key1, value1, ...; SEQ: items */
  int n_kids, cap_kids;
} ynode;

/* Parse YAML text into a node tree.
 *   text, length  in   the YAML text (need not be NUL-terminated)
 *   where         in   prefix of messages: "file" (line:col appended) or "--set KEY"
 *   with_lines    in   1: messages read "where:line:col: ..."; 0: "where: ..."
 *   root          out  the document's root node, or NULL for an empty document
 *   diag          out  receives syntax errors
 * Returns HFDEA_OK, HFDEA_ERR_INPUT or HFDEA_ERR_MEMORY. */
int hfdea_yn_parse(const char *text, size_t length, const char *where, int with_lines,
                   ynode **root, hfdea_diagnostics *diag);

/* Free a node tree and set `*n` to NULL. */
void hfdea_yn_free(ynode **n);

/* ---- the key table ------------------------------------------------------------ */

typedef enum {
  KEY_NUMBER,    /* double in `dim`                                  */
  KEY_INT,       /* int                                              */
  KEY_BOOL,      /* int 0/1                                          */
  KEY_ENUM,      /* int, names in `names`                            */
  KEY_STRING,    /* char[`size`]                                      */
  KEY_PATH,      /* char[`size`], a file resolved against the folder */
  KEY_KEYNAME,   /* char[`size`], a numeric key path (sweep)         */
  KEY_COVERAGE,  /* electrodes.outer_coverage: [c0, c1]              */
  KEY_FIELDS,    /* output.fields                                    */
  KEY_VALUES,    /* sweep.values                                     */
  KEY_GRID,      /* sweep.grid: {key: [values], ...}                 */
  KEY_POINTS,    /* sweep.points: [{key: value, ...}, ...]           */
  KEY_SAMPLE,    /* sweep.sample: {n, seed, key: {min, max, log}}    */
  KEY_VOLTAGES,  /* sweep.report_at: [voltages]                      */
  KEY_COLUMNS,   /* sweep.map: [points.csv column names]             */
  KEY_BRANCHES,  /* material.viscoelastic                            */
  KEY_DEBYE,     /* material.dielectric_relaxation                   */
  KEY_TERMS,     /* material.hyperelastic.alpha: 1..3 numbers (ogden) */
  KEY_EXPECT,    /* expect                                           */
  KEY_INVERSE    /* calibrate.parameters, .data; optimize.parameters,
                    .objective, .constraints (inverse_keys.c)         */
} key_kind;

/* When a key is meaningful ("active") within the scenario's own choices
 * (hyperelastic model, core, protocol type, ...); inactive keys must not be
 * given.  Which MODEL and STUDY use a key is the separate capability below. */
typedef enum {
  WHEN_ALWAYS,
  WHEN_HYPER,    /* `mask` has bit (1 << material.hyperelastic.model) */
  WHEN_SEALED,   /* core.type == sealed                               */
  WHEN_PROTOCOL, /* `mask` has bit (1 << protocol.type)               */
  WHEN_SWEEP,    /* a sweep: section was given                        */
  WHEN_COMPARE,  /* a compare: section was given                      */
  WHEN_MASS,     /* load.prestretch not given                         */
  WHEN_PRESTRETCH, /* load.prestretch given                           */
  WHEN_CALIBRATE, /* study calibrate, or a calibrate: section given    */
  WHEN_OPTIMIZE   /* study optimize, or an optimize: section given     */
} key_when;

enum {
  KEYF_REQUIRED = 1u << 0,  /* must be given when active                    */
  KEYF_LO_OPEN = 1u << 1,   /* value > lo (else value >= lo)                 */
  KEYF_HI_OPEN = 1u << 2,   /* value < hi (else value <= hi)                 */
  KEYF_NO_YAML = 1u << 3,   /* derived: not written by write_yaml            */
  KEYF_CUSTOM = 1u << 4,    /* required/default handled by custom code       */
  KEYF_OFF = 1u << 5,       /* the default means "this effect is off" (0 ohm,
                               sliding ends, full coverage, no branches, ...):
                               that value may be given with any model and
                               study, because each of them represents it     */
  KEYF_IF = 1u << 6         /* used by its models and studies only when the
                               scenario's other choices let it act (plots
                               drawn, levels in time, ...): capability.c's
                               hfdea_key_idle says when it does nothing     */
};

/* ---- capabilities: which models and studies use a key ------------------------
 *
 * Rule: a key given in the file or by --set must be used by the scenario's
 * model and study; otherwise it is an input error (a setting hfdea cannot
 * honour is refused, never ignored).  A key that is not given takes its
 * default, whatever the model.  KEYF_OFF keys may also be given at their
 * default ("off") value anywhere.
 *
 * Study bits: a frequency response counts as small-signal, time-domain or
 * both, after its method.  Inside a sweep the keys of the inner study are
 * used, provided their mask has KEY_S_SWEEP too (compare and checkpoints are
 * not available inside a sweep); a mask of KEY_S_SWEEP alone marks the
 * sweep's own keys.  Calibrate and optimize repeat their inner study the
 * same way: their own keys have the mask KEY_S_CALIBRATE (KEY_S_OPTIMIZE)
 * alone, the inner study's keys need KEY_S_SWEEP too. */
enum {
  KEY_M_AXI = 1u << HFDEA_MODEL_AXISYMMETRIC,
  KEY_M_LONG = 1u << HFDEA_MODEL_LONG_FIBER,
  KEY_M_ANALYTIC = 1u << HFDEA_MODEL_ANALYTIC,
  KEY_M_FEM = KEY_M_AXI | KEY_M_LONG,
  KEY_M_ALL = KEY_M_FEM | KEY_M_ANALYTIC
};
enum {
  KEY_S_STATIC = 1u << 0,
  KEY_S_TRANSIENT = 1u << 1,
  KEY_S_SMALL_SIGNAL = 1u << 2, /* frequency response, small-signal (or both) */
  KEY_S_TIME_DOMAIN = 1u << 3,  /* frequency response, time-domain (or both)  */
  KEY_S_SWEEP = 1u << 4,
  KEY_S_CALIBRATE = 1u << 5,
  KEY_S_OPTIMIZE = 1u << 6,
  KEY_S_FREQUENCY = KEY_S_SMALL_SIGNAL | KEY_S_TIME_DOMAIN,
  KEY_S_ALL = KEY_S_STATIC | KEY_S_TRANSIENT | KEY_S_FREQUENCY | KEY_S_SWEEP
};

/* Models and studies that use a key, or one value of an enum key. */
typedef struct key_use {
  unsigned models;  /* KEY_M_* */
  unsigned studies; /* KEY_S_* */
} key_use;

typedef struct key_info {
  const char *path;          /* dotted path, e.g. "geometry.inner_radius"    */
  key_kind kind;
  hfdea_dimension dim;       /* KEY_NUMBER (protocol.max: voltage or charge) */
  size_t offset;             /* offsetof(hfdea_scenario, member)             */
  size_t size;               /* strings: capacity                            */
  double def;                /* default (numbers, ints, bools, enums)        */
  double lo, hi;             /* allowed range of numbers and ints            */
  unsigned flags;            /* KEYF_*                                       */
  key_when when;
  unsigned mask;
  const char *const *names;  /* KEY_ENUM: value names, NULL-terminated       */
  const char *example;       /* a valid value ("150 um")                     */
  const char *context;       /* ";"-separated overrides the example needs, or NULL */
  key_use use;               /* models and studies that use the key          */
  const key_use *value_use;  /* KEY_ENUM: per value (parallel to names), or NULL:
                                values restricted further than the key       */
  const char *const *value_why; /* with value_use: why each restricted value is
                                   (NULL entries: no comment), for messages  */
  const char *doc;           /* what it means, for docs/scenario-reference.md */
  const char *default_text;  /* the default when computed (NULL: from `def`)  */
  const char *rule_text;     /* the allowed values when not a plain range    */
} key_info;

/* Number of keys, the i-th key, and a key by path (index or -1). */
int hfdea_key_count(void);
const key_info *hfdea_key_get(int i);
/* Parent of a dotted key path into out (size bytes; "" for a top-level key). */
void hfdea_key_parent(const char *path, char *out, size_t size);
/* Last part of a dotted key path ("length" of "geometry.length"). */
const char *hfdea_key_last_part(const char *path);
int hfdea_key_find(const char *path);

/* Sections (mappings) of the schema: "" is the root. */
int hfdea_section_count(void);
const char *hfdea_section_get(int i);
int hfdea_section_find(const char *path);

/* 1 if key i is meaningful in scenario s (its `when`). */
int hfdea_key_active(const hfdea_scenario *s, int i);
/* The dimension of key i in s (protocol.max: charge for a charge protocol). */
hfdea_dimension hfdea_key_dimension(const hfdea_scenario *s, int i);
/* 1 if key i takes the list of one number per Ogden term in s: alpha, and
 * mu when the model is ogden (mu is a single modulus for the other models);
 * its values are hfdea_key_terms(s, i)[0 .. n_terms). */
int hfdea_key_is_list(const hfdea_scenario *s, int i);
double *hfdea_key_terms(hfdea_scenario *s, int i);
/* Why key i is inactive, e.g. "used only by protocol type ramp" (into buf). */
void hfdea_key_inactive_reason(const hfdea_scenario *s, int i, char *buf, size_t size);

/* "Protocol staircase or ramp only. " -- key i's `when` for the reference, or "". */
void hfdea_key_when_text(int i, char *buf, size_t size);

/* Names of enum values as the key table writes them (NULL-terminated lists). */
const char *const *hfdea_model_names(void);
const char *const *hfdea_study_names(void);

/* 1 if the model and study of s use key i (its `use`; capability.c), and,
 * for a KEYF_IF key, the other choices of s let it act. */
int hfdea_key_used(const hfdea_scenario *s, int i);
/* 1 if KEYF_IF key i does nothing in s although its model and study use it;
 * then why and expected (each may be NULL) receive the reason and what
 * would make it act ("output.plots true"), for messages. */
int hfdea_key_idle(const hfdea_scenario *s, int i, char *why, size_t why_size, char *expected,
                   size_t expected_size);
/* 1 if `use` covers the model and study of s. */
int hfdea_use_covers(const hfdea_scenario *s, key_use use);
/* 1 if key i holds its "off" value in s (KEYF_OFF keys only). */
int hfdea_key_is_off(const hfdea_scenario *s, int i);
/* "model axisymmetric or long-fiber" / "study transient or ..." naming the
 * models (studies) of `use` that s lacks, into buf. */
void hfdea_use_describe(const key_use *use, int models, char *buf, size_t size);
/* The study of s as named in messages ("frequency-response (small-signal)"). */
void hfdea_scenario_study_text(const hfdea_scenario *s, char *buf, size_t size);


/* Pointers to the member of key i (of the right type for its kind). */
double *hfdea_key_number(hfdea_scenario *s, int i);
int *hfdea_key_int(hfdea_scenario *s, int i);
char *hfdea_key_string(hfdea_scenario *s, int i);

/* ---- shared checks ------------------------------------------------------------ */

/* Where each key's value came from, for messages. */
typedef enum { SRC_DEFAULT, SRC_FILE, SRC_SET } src_origin;

typedef struct key_src {
  src_origin origin;
  int line, column;  /* SRC_FILE                                   */
  const ynode *node;    /* the value node (file or parsed override)   */
  const char *set;   /* SRC_SET: the key as typed after --set      */
} key_src;

typedef struct check_ctx {
  hfdea_diagnostics *diag;
  const char *file;          /* file name for messages; NULL: no location   */
  const key_src *src;        /* per key (hfdea_key_count()); NULL: none     */
  const key_src *sec;        /* per section (hfdea_section_count()); or NULL */
  const unsigned char *bad;  /* per key: 1 = already reported; or NULL      */
  hfdea_diagnostics *unused; /* non-NULL: given keys and blocks the model or
                                study does not use are listed here ("KEY (not
                                used by study static)") instead of reported
                                (--drop-unused, hfdea_scenario_unused)       */
  int n_errors;
} check_ctx;

/* Report an error about key `k` (its location prefix, then its path, then the
 * formatted text).  `k` < 0: the file itself. */
void hfdea_check_report(check_ctx *c, int k, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* As hfdea_check_report, at the value source `o` (a section's, say) under
 * the name `path`. */
void hfdea_check_report_at(check_ctx *c, const key_src *o, const char *path, const char *fmt,
                           ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Every given key must be used by the model and study of s, every enum value
 * must fit them (capability.c).  Reports through `c` (which needs src and
 * sec), marks the keys it reports in `bad`; returns the number of errors. */
int hfdea_check_capabilities(const hfdea_scenario *s, check_ctx *c, unsigned char *bad);

/* The default of key i as the reference and messages show it ("2 kV",
 * "1000 mu0", "[0, 1]"), and the value that means "off" of a KEYF_OFF key, as
 * a value one can write (its default; "none" for output.fields, "[]" for the
 * branches) (reference.c). */
void hfdea_key_default_text(int i, char *buf, size_t size);
void hfdea_key_off_text(int i, char *buf, size_t size);

/* Every range and cross-field rule that the struct alone decides.  Errors are
 * reported through `c`; returns the number of errors found. */
int hfdea_check_scenario(const hfdea_scenario *s, check_ctx *c);

/* A string as a double-quoted YAML scalar (write.c). */
void hfdea_yaml_write_string(FILE *out, const char *text);

/* ---- calibrate: and optimize: (inverse_keys.c) ---------------------------------- */

/* Write the value of KEY_INVERSE key k (YAML flow text, or the JSON value). */
void hfdea_inverse_write_yaml(FILE *out, const hfdea_scenario *s, int k);
struct hfdea_json;
void hfdea_inverse_write_json(struct hfdea_json *j, const hfdea_scenario *s, int k);

/* The rules of calibrate: and optimize: against the resolved scenario: the
 * block the study needs, its inner study, every parameter a numeric key the
 * model and inner study use with the scenario's value inside [min, max], the
 * design quantities available.  Reports through c; returns the count. */
int hfdea_check_inverse(const hfdea_scenario *s, check_ctx *c);


#endif /* HFDEA_SCENARIO_IMPL_H */
