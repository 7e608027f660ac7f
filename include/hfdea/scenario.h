/* hfdea -- a scenario: the typed, validated, SI form of a YAML scenario file
 * (schema version 1; every key, unit and rule is in docs/scenario-reference.md,
 * which `hfdea keys` generates from the key table).
 *
 * Every quantity is in SI units.  After hfdea_scenario_load() returns HFDEA_OK
 * every default is filled in and every cross-field rule holds, so the rest of
 * hfdea reads the struct as `const` and never re-checks it.
 */
#ifndef HFDEA_SCENARIO_H
#define HFDEA_SCENARIO_H

#include "hfdea/export.h"

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif
HFDEA_PUBLIC_BEGIN

/* The documented limits of a scenario: the fixed-size arrays of the struct
 * below hold at most this many entries, and the loader refuses a file that
 * gives more (naming the key, what it found and this limit), so a program
 * that fills the struct itself must stay within them too. */
enum {
  HFDEA_MAX_BRANCHES = 8,       /* viscoelastic Maxwell branches (material.viscoelastic) */
  HFDEA_MAX_DEBYE_TERMS = 8,    /* Debye terms (material.dielectric_relaxation)          */
  HFDEA_MAX_OGDEN_TERMS = 3,    /* terms of an Ogden strain energy                      */
  HFDEA_MAX_SWEEP_POINTS = 100000, /* points of a sweep, any form (sweep.values, .grid,
                                      .points, .sample; held outside the struct)      */
  HFDEA_MAX_SWEEP_KEYS = 8,     /* keys a sweep varies at once                          */
  HFDEA_MAX_REPORT_AT = 16,     /* voltages of sweep.report_at                          */
  HFDEA_MAX_SWEEP_MAPS = 8,     /* columns of sweep.map                                 */
  HFDEA_MAX_FIELD_TIMES = 64,   /* explicit VTK snapshot times (output.fields)          */
  HFDEA_MAX_EXPECT = 64,        /* items of hfdea check's expect: list                 */
  HFDEA_KEY_LEN = 96,           /* a dotted key path such as geometry.length, with NUL */
  HFDEA_PATH_LEN = 1024,        /* a file path, with NUL                                */
  HFDEA_MAX_INVERSE_PARAMETERS = 8, /* keys searched by calibrate: / optimize:         */
  HFDEA_MAX_CALIBRATE_DATA = 8, /* measured files of calibrate.data                     */
  HFDEA_MAX_DATA_SETS = 6,      /* keys of one file's set: (calibrate.data[i].set)     */
  HFDEA_SET_TEXT_LEN = 160,     /* one of them as "key=value", with NUL                */
  HFDEA_MAX_CONSTRAINTS = 8,    /* items of optimize.constraints                       */
  HFDEA_QUANTITY_LEN = 48       /* a design quantity's name, with NUL                  */
};

/* The largest stretch ratio of the loaded fiber at 0 V (load.prestretch's
 * upper bound, and the limit of what load.hanging_mass may produce): no
 * elastomer holds more, so a larger one is a slip of units (a mass in grams
 * written bare is read as kilograms). */
#define HFDEA_MAX_PRESTRETCH 10.0

typedef enum { HFDEA_HYPER_NEO_HOOKEAN, HFDEA_HYPER_MOONEY_RIVLIN, HFDEA_HYPER_YEOH,
               HFDEA_HYPER_GENT, HFDEA_HYPER_ARRUDA_BOYCE,
               HFDEA_HYPER_OGDEN } hfdea_hyper_model;
typedef enum { HFDEA_CORE_OPEN, HFDEA_CORE_SEALED } hfdea_core_type;
typedef enum { HFDEA_END_SLIDING, HFDEA_END_CLAMPED } hfdea_end_type;
typedef enum { HFDEA_FEED_TOP, HFDEA_FEED_BOTTOM, HFDEA_FEED_BOTH } hfdea_feed_end;
typedef enum { HFDEA_PROTOCOL_STAIRCASE, HFDEA_PROTOCOL_RAMP, HFDEA_PROTOCOL_SINE,
               HFDEA_PROTOCOL_TABLE, HFDEA_PROTOCOL_CHARGE } hfdea_protocol_type;
typedef enum { HFDEA_STUDY_TRANSIENT, HFDEA_STUDY_STATIC, HFDEA_STUDY_FREQUENCY_RESPONSE,
               HFDEA_STUDY_SWEEP, HFDEA_STUDY_CALIBRATE,
               HFDEA_STUDY_OPTIMIZE } hfdea_study_type;
typedef enum { HFDEA_MODEL_AXISYMMETRIC, HFDEA_MODEL_LONG_FIBER,
               HFDEA_MODEL_ANALYTIC } hfdea_model_type;
typedef enum { HFDEA_FR_SMALL_SIGNAL, HFDEA_FR_TIME_DOMAIN, HFDEA_FR_BOTH } hfdea_fr_method;
typedef enum { HFDEA_SPACING_LOG, HFDEA_SPACING_LINEAR } hfdea_spacing;
typedef enum { HFDEA_FIELDS_NONE, HFDEA_FIELDS_END, HFDEA_FIELDS_STEPS,
               HFDEA_FIELDS_TIMES } hfdea_fields_mode;

/* Where a value came from in its file (1-based; 0 when it is a default). */
typedef struct hfdea_source_loc {
  int line;
  int column;
} hfdea_source_loc;

/* Hyperelastic constants; only those of `model` are meaningful, the others 0.
 * Initial shear modulus mu0 (hfdea_material_mu0): mu (neo-hookean, gent,
 * arruda-boyce), 2 (C10 + C01) (mooney-rivlin, yeoh), Σ mu_p (ogden). */
typedef struct hfdea_hyperelastic {
  hfdea_hyper_model model;
  double mu;   /* Pa   neo-hookean, gent, arruda-boyce                     */
  double C10;  /* Pa   mooney-rivlin, yeoh                                 */
  double C01;  /* Pa   mooney-rivlin                                       */
  double C20;  /* Pa   yeoh                                                */
  double C30;  /* Pa   yeoh                                                */
  double Jm;   /* 1    gent locking parameter (Ī1 - 3 < Jm)                */
  double locking_stretch; /* 1 arruda-boyce chain locking stretch √N (> 1) */
  /* ogden: W = Σ_p (2 mu_p / alpha_p²) (λ̄1^alpha_p + λ̄2^alpha_p + λ̄3^alpha_p - 3) */
  int n_terms;                              /* 1..HFDEA_MAX_OGDEN_TERMS     */
  double mu_p[HFDEA_MAX_OGDEN_TERMS];       /* Pa  (> 0 each)               */
  double alpha_p[HFDEA_MAX_OGDEN_TERMS];    /* 1   (!= 0 each)              */
} hfdea_hyperelastic;

typedef struct hfdea_maxwell_branch {
  double shear_modulus;    /* Pa */
  double relaxation_time;  /* s  */
} hfdea_maxwell_branch;

/* A Debye term of the wall's permittivity: ε*(ω) = ε∞ + Σ Δε/(1 + iωτ). */
typedef struct hfdea_debye_term {
  double delta_permittivity; /* 1  Δε, relative (> 0) */
  double relaxation_time;    /* s  τ                  */
} hfdea_debye_term;

typedef struct hfdea_material {
  hfdea_hyperelastic hyperelastic;
  double bulk_modulus;           /* Pa                                    */
  double density;                /* kg/m^3                                */
  double relative_permittivity;  /* 1 (>= 1); with Debye terms the
                                    instantaneous (high-frequency) ε∞/ε0  */
  int n_branches;
  hfdea_maxwell_branch branch[HFDEA_MAX_BRANCHES];
  int n_debye;                   /* 0: an ideal dielectric                 */
  hfdea_debye_term debye[HFDEA_MAX_DEBYE_TERMS];
  double breakdown_field;        /* V/m; 0 = no breakdown event           */
  int wall_damping;              /* 1: damp the wall's own vibration modes  */
} hfdea_material;

typedef struct hfdea_geometry {
  double inner_radius;   /* m, reference A                               */
  double outer_radius;   /* m, reference B                               */
  double wall_thickness; /* m, B - A (always filled in)                  */
  double length;         /* m, unstretched active length L0              */
} hfdea_geometry;

typedef struct hfdea_core {
  hfdea_core_type type;
  double liquid_density;       /* kg/m^3 (sealed)                       */
  double liquid_bulk_modulus;  /* Pa (sealed; 0 = incompressible)       */
} hfdea_core;

typedef struct hfdea_ends {
  hfdea_end_type top;
  hfdea_end_type bottom;
} hfdea_ends;

typedef struct hfdea_electrodes {
  double outer_coverage[2];      /* fractions of L0, 0 <= c0 < c1 <= 1  */
  double series_resistance;      /* ohm                                  */
  double leakage_conductivity;   /* S/m                                  */
  /* resistive electrodes along the fiber (0: ideal conductors) */
  double core_conductivity;      /* S/m  the ionic-liquid core            */
  double outer_sheet_resistance; /* ohm per square, the outer electrode   */
  hfdea_feed_end feed;           /* where the source connects             */
} hfdea_electrodes;

typedef struct hfdea_load {
  double hanging_mass;   /* kg; when prestretch_given it is solved for     */
  double prestretch;     /* 1; > 1 when given, else 0                      */
  int prestretch_given;  /* 1: `prestretch:` was given instead of the mass */
  double gravity;        /* m/s^2                                          */
  double mass_damping;   /* N s/m                                          */
  int fixed_length;      /* 1: hold the loaded length (blocked force)      */
} hfdea_load;

/* The source voltage V_s(t).  Only the members of `type` are meaningful. */
typedef struct hfdea_protocol {
  hfdea_protocol_type type;
  /* staircase */
  double start;      /* V                                                  */
  double step;       /* V (> 0)                                             */
  double max;        /* V  (staircase, ramp); C for charge                 */
  double dwell;      /* s  hold time of each level                         */
  double rise_time;  /* s  linear rise between levels, 0 = jump            */
  int down;          /* 1: also step back down to start                    */
  /* ramp */
  double rate;       /* V/s                                                */
  /* sine: V = dc + amplitude sin(2 pi frequency t) */
  double dc, amplitude, frequency; /* V, V, Hz                            */
  int cycles;
  /* table: CSV with a time and a voltage column, units from the header
   * (time_s,voltage_kV; src/output/csv_read.h); path resolved against the
   * scenario's folder */
  char table_file[HFDEA_PATH_LEN];
  /* charge (static only): inner-electrode charge from 0 to `max` in `points` */
  int points;
} hfdea_protocol;

typedef struct hfdea_mesh_params {
  int radial_elements;
  int axial_elements;
  int order;             /* 2 (Q2 displacement/potential, Q1 pressure)  */
  double axial_grading;  /* ratio end-element / middle-element size, (0, 1]; 1 = uniform */
} hfdea_mesh_params;

typedef struct hfdea_solver_params {
  double rtol;      /* 1                                               */
  double atol;      /* scaled per field by the model                    */
  double max_step;  /* s; 0 = no limit                                  */
} hfdea_solver_params;

typedef struct hfdea_output {
  char directory[HFDEA_PATH_LEN];
  double history_interval;       /* s                                   */
  hfdea_fields_mode fields;
  int n_field_times;
  double field_times[HFDEA_MAX_FIELD_TIMES]; /* s, increasing (HFDEA_FIELDS_TIMES) */
  int fields_end;                /* also write at the end (with TIMES) */
  int revolve;                   /* 0: section only; >= 3: also the body revolved
                                    in this many angular segments (3-D .vtu) */
  int plots;
  double checkpoint_interval;    /* s; 0 = none                         */
  double section_scale;          /* section.png draws the voltage-induced
                                    displacement times this (1 = true scale) */
} hfdea_output;

typedef struct hfdea_frequency_response {
  hfdea_fr_method method;
  double dc;          /* V  */
  double amplitude;   /* V  */
  double f_from, f_to;/* Hz, 0 < from < to                            */
  int points;
  hfdea_spacing spacing;
  int cycles;         /* time-domain: at most this many cycles per frequency */
  double tolerance;   /* time-domain: periodic when the remaining change of the
                         response, relative, is below this (1)              */
} hfdea_frequency_response;

/* How a sweep's points are given (the sweep: section holds one of them). */
typedef enum { HFDEA_SWEEP_VALUES,  /* parameter + values: one key          */
               HFDEA_SWEEP_GRID,    /* grid: the cartesian product of lists */
               HFDEA_SWEEP_POINTS,  /* points: an explicit list of maps     */
               HFDEA_SWEEP_SAMPLE   /* sample: a Latin hypercube            */
} hfdea_sweep_form;

/* The points of a sweep: their keys and values (SI), and how they were
 * written (for messages, the resolved scenario and the console).  Opaque:
 * read it with hfdea_sweep_point_count and the functions below. */
typedef struct hfdea_sweep_space hfdea_sweep_space;

typedef struct hfdea_sweep {
  char parameter[HFDEA_KEY_LEN]; /* one-key form: a numeric key path, e.g.
                                    geometry.inner_radius; "" for the others */
  char hold[HFDEA_KEY_LEN];      /* "" or a radius kept fixed while another varies */
  hfdea_study_type inner_study;  /* static or transient                     */
  double pullin_tolerance;       /* 1  relative tolerance of each point's
                                    located pull-in voltage (static)        */
  int n_report_at;
  double report_at[HFDEA_MAX_REPORT_AT]; /* V  levels reported per point    */
  int n_maps;
  char maps[HFDEA_MAX_SWEEP_MAPS][HFDEA_KEY_LEN]; /* points.csv columns drawn */
  hfdea_sweep_space *space;      /* the points; owned by the scenario that
                                    hfdea_scenario_load returned (a copy of
                                    the struct shares it and must not free it) */
} hfdea_sweep;

/* ---- inverse problems: study calibrate and study optimize -------------------
 * One block serves both (only one can be the scenario's study).  The
 * parameters are numeric keys (as sweep.parameter takes them) searched in
 * [min, max]; their starting values are the scenario's own. */
typedef struct hfdea_inverse_parameter {
  char key[HFDEA_KEY_LEN];  /* a numeric key the model and inner study use */
  double min, max;          /* SI, in the key's dimension; min < max       */
  int log;                  /* 1: searched in ln(value) (min > 0)          */
  hfdea_source_loc loc;     /* of the list item, for messages              */
} hfdea_inverse_parameter;

/* One measured file of a calibration and the scenario it is compared with. */
typedef struct hfdea_calibrate_data {
  char file[HFDEA_PATH_LEN];  /* resolved against the scenario's folder        */
  double weight;              /* 1: residuals times sqrt(weight)               */
  int n_set;
  char set[HFDEA_MAX_DATA_SETS][HFDEA_SET_TEXT_LEN]; /* "key=value", as --set  */
  hfdea_source_loc set_loc[HFDEA_MAX_DATA_SETS];     /* of each value          */
  hfdea_source_loc loc;       /* of the list item                              */
} hfdea_calibrate_data;

typedef enum { HFDEA_GOAL_MINIMIZE, HFDEA_GOAL_MAXIMIZE } hfdea_goal;

/* A design quantity of a run (src/scenario/inverse_keys.c lists them):
 * optimize's objective or one of its constraints. */
typedef struct hfdea_design_quantity {
  char quantity[HFDEA_QUANTITY_LEN]; /* axial_strain, blocked_force_N, ...     */
  int has_at;
  double at;                 /* V: the level it is read at (else the top one) */
  hfdea_goal goal;           /* objective only                                */
  int has_min, has_max;      /* constraint: min <= value <= max               */
  double min, max;           /* SI, in the quantity's unit                     */
  hfdea_source_loc loc;      /* of the mapping                                */
} hfdea_design_quantity;

typedef struct hfdea_inverse {
  int has_calibrate, has_optimize;   /* the calibrate: / optimize: block given */
  hfdea_study_type inner_study;      /* static or transient                   */
  int n_parameters;
  hfdea_inverse_parameter parameter[HFDEA_MAX_INVERSE_PARAMETERS];
  /* calibrate */
  int n_data;
  hfdea_calibrate_data data[HFDEA_MAX_CALIBRATE_DATA];
  int multistart;                    /* starts (1: the scenario's values)     */
  int max_iterations;                /* Levenberg-Marquardt iterations        */
  double fd_step;                    /* relative finite-difference step       */
  /* optimize */
  hfdea_design_quantity objective;
  int n_constraints;
  hfdea_design_quantity constraint[HFDEA_MAX_CONSTRAINTS];
  double tolerance;                  /* of each box (pattern search)          */
  int max_evaluations;
} hfdea_inverse;

typedef struct hfdea_scenario {
  char source_path[HFDEA_PATH_LEN]; /* the file it was read from ("" if none) */
  int schema_version;               /* 1                                      */
  char name[128];
  char description[512];
  hfdea_geometry geometry;
  hfdea_material material;
  hfdea_core core;
  hfdea_ends ends;
  hfdea_electrodes electrodes;
  hfdea_load load;
  hfdea_protocol protocol;
  hfdea_study_type study;
  hfdea_model_type model;
  hfdea_mesh_params mesh;
  hfdea_solver_params solver;
  hfdea_output output;
  int has_compare;
  char compare_file[HFDEA_PATH_LEN]; /* resolved against the scenario's folder */
  hfdea_frequency_response frequency_response;
  int has_sweep;
  hfdea_sweep sweep;
  hfdea_inverse inverse;            /* study calibrate or optimize           */
  /* hfdea check's `expect:` list (at most HFDEA_MAX_EXPECT), or NULL: owned
   * by the loaded scenario (hfdea_scenario_free), shared by copies of the
   * struct; the checker reads it through its own interface. */
  struct hfdea_expectations *expectations;
} hfdea_scenario;

/* ---- diagnostics: every error of a file, in order ------------------------- */

typedef struct hfdea_diagnostics hfdea_diagnostics;

/* Create an empty list.  Returns NULL on allocation failure. */
hfdea_diagnostics *hfdea_diagnostics_create(void);
/* Free `*d` (may be NULL) and set it to NULL. */
void hfdea_diagnostics_free(hfdea_diagnostics **d);
/* Number of errors recorded. */
int hfdea_diagnostics_count(const hfdea_diagnostics *d);
/* The i-th message, formatted "file:line:col: key.path: what (found ...; expected ...)". */
const char *hfdea_diagnostics_message(const hfdea_diagnostics *d, int i);
/* Print every message, one per line, to `out`. */
void hfdea_diagnostics_print(const hfdea_diagnostics *d, FILE *out);

/* ---- loading ------------------------------------------------------------- */

/* One `--set KEY=VALUE` override: `value` is YAML scalar text ("150 um", "3.2",
 * "mooney-rivlin", "true"), validated exactly like the file.  A NULL `value`
 * (HFDEA_UNSET) makes it `--unset KEY` instead: the key, or the whole section
 * KEY, is removed from the file before the other overrides apply; a key the
 * file does not have is no error, an unknown one is. */
typedef struct hfdea_override {
  const char *key;    /* dotted path, e.g. material.relative_permittivity */
  const char *value;  /* the value, or HFDEA_UNSET                        */
} hfdea_override;

/* The `value` of an override that removes its key (`--unset KEY`). */
#define HFDEA_UNSET ((const char *)0)

/* Read, validate and resolve a scenario file.
 *   path       in   the YAML file
 *   overrides  in   n_overrides `--set` overrides, applied after the file (may be NULL)
 *   out        out  on HFDEA_OK, a new scenario owned by the caller (hfdea_scenario_free);
 *                   on error, *out is NULL
 *   diag       out  receives every error (may be NULL: then they are lost)
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (invalid file or override: see diag),
 * HFDEA_ERR_IO (unreadable file) or HFDEA_ERR_MEMORY. */
int hfdea_scenario_load(const char *path, const hfdea_override *overrides, int n_overrides,
                        hfdea_scenario **out, hfdea_diagnostics *diag);

/* The keys and blocks that the file or an override gives but the scenario's
 * model or study does not use: what hfdea_scenario_load refuses as unused and
 * `hfdea run --drop-unused` removes (each one printed) before loading again
 * with them unset.  Every other error is reported as hfdea_scenario_load
 * reports it.
 *   path, overrides, n_overrides  in   as hfdea_scenario_load
 *   unused  out  one entry per key or block, "KEY (not used by study static)":
 *                the key path up to the first space
 *   diag    out  every other error (may be NULL)
 * Returns what hfdea_scenario_load would return once the listed keys are
 * unset: HFDEA_OK, HFDEA_ERR_INPUT, HFDEA_ERR_IO or HFDEA_ERR_MEMORY. */
int hfdea_scenario_unused(const char *path, const hfdea_override *overrides, int n_overrides,
                          hfdea_diagnostics *unused, hfdea_diagnostics *diag);

/* As hfdea_scenario_load, from YAML text in memory; `name` stands for the file
 * name in messages. */
int hfdea_scenario_load_string(const char *text, size_t length, const char *name,
                               const hfdea_override *overrides, int n_overrides,
                               hfdea_scenario **out, hfdea_diagnostics *diag);

/* Free `*s` (may be NULL) and set it to NULL. */
void hfdea_scenario_free(hfdea_scenario **s);

/* Set one numeric key (the keys that `--set` and `sweep.parameter` accept, e.g.
 * "geometry.inner_radius") to `value` in SI, keeping the key named by `hold`
 * (may be NULL or "") fixed, then re-run every cross-field check.
 * Returns HFDEA_OK or HFDEA_ERR_INPUT (unknown key, a key the scenario's model
 * and study do not use, or the result is invalid; see diag). */
int hfdea_scenario_set_number(hfdea_scenario *s, const char *key, double value,
                              const char *hold, hfdea_diagnostics *diag);

/* Set n numeric keys at once (each as hfdea_scenario_set_number), then re-run
 * every cross-field check once: a sweep point that changes two radii is
 * judged as a whole, not through an invalid intermediate.
 *   keys, values  in  n key paths and their SI values (n <= HFDEA_MAX_SWEEP_KEYS)
 *   hold          in  as hfdea_scenario_set_number
 * Returns HFDEA_OK or HFDEA_ERR_INPUT (see diag); s is unchanged on error. */
int hfdea_scenario_set_numbers(hfdea_scenario *s, int n, const char *const *keys,
                               const double *values, const char *hold,
                               hfdea_diagnostics *diag);

/* 1 if `key` names a numeric key a sweep or hfdea_scenario_set_number can set,
 * else 0: a numeric scalar key ("geometry.inner_radius") or one number of a
 * list key ("electrodes.outer_coverage[1]", "material.viscoelastic[0].
 * shear_modulus", "material.hyperelastic.mu[1]" of an Ogden solid).  Whether
 * the element exists in a given scenario is checked when it is set. */
int hfdea_scenario_key_is_numeric(const char *key);

/* ---- a sweep's points (study sweep; 0 / NULL without a sweep) ------------- */

/* The form the points were given in. */
hfdea_sweep_form hfdea_sweep_get_form(const hfdea_scenario *s);
/* Number of points, and of keys each point sets. */
int hfdea_sweep_point_count(const hfdea_scenario *s);
int hfdea_sweep_key_count(const hfdea_scenario *s);
/* Key k's path (static storage of the scenario), or NULL. */
const char *hfdea_sweep_key(const hfdea_scenario *s, int k);
/* The SI value of key k at point i (0-based). */
double hfdea_sweep_value(const hfdea_scenario *s, int i, int k);
/* "25 um": the value of key k at point i in the unit the file wrote that key's
 * values in (SI when it wrote plain numbers), into buf (size n). */
void hfdea_sweep_format_value(const hfdea_scenario *s, int i, int k, char *buf, size_t n);
/* The unit key k's values are shown in ("um"; the SI unit, or "" for a
 * dimensionless key, when the file wrote plain numbers), and in *si the SI
 * value of one such unit (static storage of the scenario). */
const char *hfdea_sweep_key_unit(const hfdea_scenario *s, int k, double *si);

/* Write the resolved scenario as a YAML scenario file that loads back to an
 * identical struct (every value in SI, each number in the fewest digits that
 * read back to the same double).  Keys the scenario's model and study do not
 * use are left out. */
int hfdea_scenario_write_yaml(const hfdea_scenario *s, FILE *out);

/* Write the resolved scenario as one JSON object (the style of summary.json:
 * two spaces per level, one member per line, arrays of plain values on one
 * line), without a final newline.
 *   indent  in  nesting depth of the object in the document it goes into:
 *               its members are indented 2 (indent + 1) spaces, its closing
 *               brace 2 indent (0 for a file of its own) */
int hfdea_scenario_write_json(const hfdea_scenario *s, FILE *out, int indent);

/* Names of enum values as written in scenario files (static storage). */
const char *hfdea_hyper_model_name(hfdea_hyper_model m);
const char *hfdea_study_name(hfdea_study_type s);
const char *hfdea_model_name(hfdea_model_type m);
const char *hfdea_protocol_name(hfdea_protocol_type p);

/* ---- units --------------------------------------------------------------- */

typedef enum {
  HFDEA_DIM_NONE, HFDEA_DIM_LENGTH, HFDEA_DIM_MASS, HFDEA_DIM_TIME, HFDEA_DIM_FREQUENCY,
  HFDEA_DIM_VOLTAGE, HFDEA_DIM_PRESSURE, HFDEA_DIM_RESISTANCE, HFDEA_DIM_CONDUCTIVITY,
  HFDEA_DIM_FIELD, HFDEA_DIM_FORCE, HFDEA_DIM_CHARGE, HFDEA_DIM_DAMPING,
  HFDEA_DIM_DENSITY, HFDEA_DIM_ACCELERATION, HFDEA_DIM_RATE /* V/s */,
  HFDEA_DIM_CURRENT, HFDEA_DIM_CAPACITANCE /* data file columns only (no key has them) */,
  HFDEA_DIM_FRACTION /* dimensionless, also written in % (coverage, tolerances) */
} hfdea_dimension;

/* Parse "<number>" or "<number> <unit>" into SI.
 *   text      in   the scalar text
 *   expected  in   the dimension the key wants (HFDEA_DIM_NONE: a plain number)
 *   value     out  the SI value
 *   why       out  on error, a message naming what was found and what was expected
 * Returns HFDEA_OK or HFDEA_ERR_INPUT.  NaN and infinities are rejected. */
int hfdea_parse_quantity(const char *text, hfdea_dimension expected, double *value,
                         char *why, size_t why_size);

/* Name of a dimension ("length", ...) and its SI unit ("m", ...) (static storage). */
const char *hfdea_dimension_name(hfdea_dimension d);
const char *hfdea_dimension_si_unit(hfdea_dimension d);

HFDEA_PUBLIC_END
#ifdef __cplusplus
}
#endif
#endif /* HFDEA_SCENARIO_H */
