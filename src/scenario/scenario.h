/* The scenario floor's interface to the floors above it (studies, the
 * checker, the CLI); not public API.  The public half is hfdea/scenario.h;
 * the loader's own tables and phases stay in scenario_impl.h and loader.h,
 * which only src/scenario/ can include. */
#ifndef HFDEA_SCENARIO_FLOOR_H
#define HFDEA_SCENARIO_FLOOR_H

#include <stdio.h>

#include "hfdea/scenario.h"

/* Largest number of protocol levels or sweep points a scenario may give. */
enum { HFDEA_MAX_LEVELS = 100000 };

/* ---- hfdea check's expectations (the loader parses them, src/check reads
 * them; not in the public struct, which only points at them) ---------- */

/* A trend expectation: the values must rise (or fall) strictly. */
typedef enum hfdea_trend {
  HFDEA_TREND_NONE = 0,   /* a value expectation                        */
  HFDEA_TREND_INCREASING,
  HFDEA_TREND_DECREASING
} hfdea_trend;

/* One expectation of `hfdea check`. */
typedef struct hfdea_expect {
  char quantity[HFDEA_KEY_LEN];  /* steady.<col> | history.<col> | sweep.<col> |
                                    summary.<key>                               */
  hfdea_trend trend;             /* NONE: compare `value`; else the trend        */
  int has_at;
  double at;                     /* SI: V for steady, s for history            */
  char at_unit_dimension[16];    /* "voltage" | "time" | "" as written          */
  double value;                  /* the expected value (trend NONE)             */
  double rel_tol;                /* < 0 when not given                          */
  double abs_tol;                /* < 0 when not given                          */
  hfdea_source_loc loc;          /* of the list item, for messages             */
} hfdea_expect;

/* Number of expectations of s (0 without an expect: list). */
int hfdea_scenario_expect_count(const hfdea_scenario *s);
/* Expectation i (0 .. count - 1) of s. */
const hfdea_expect *hfdea_scenario_expect(const hfdea_scenario *s, int i);

/* Append one formatted message to `d` (may be NULL: dropped). */
void hfdea_diag_addf(hfdea_diagnostics *d, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Write docs/scenario-reference.md (the key table, the units, the rules) to
 * `out` (reference.c).  Returns HFDEA_OK or HFDEA_ERR_IO. */
int hfdea_scenario_write_reference(FILE *out);

/* ---- calibrate: and optimize: (inverse_keys.c) ---------------------------- */

/* The study a calibration or optimization repeats, a sweep's inner study, or
 * the scenario's own study. */
hfdea_study_type hfdea_scenario_inner_study(const hfdea_scenario *s);

/* The value (SI) of numeric key `key` in s: a parameter's start.  Returns
 * HFDEA_OK, or HFDEA_ERR_INTERNAL for a key that is not a numeric scalar. */
int hfdea_scenario_get_number(const hfdea_scenario *s, const char *key, double *value);

/* v, a value of numeric key `key` in s, as "150 um"-style text (buf). */
void hfdea_scenario_format_value(const hfdea_scenario *s, const char *key, double v, char *buf,
                                 size_t size);

/* A design quantity optimize can read from a run. */
typedef struct hfdea_design_quantity_info {
  const char *name;       /* as written: "axial_strain", "pullin_voltage_V"      */
  hfdea_dimension dim;    /* of its limits (HFDEA_DIM_FRACTION: a strain)        */
  const char *column;     /* the steady.csv column it is read from, or NULL      */
  const char *doc;        /* what it is                                          */
} hfdea_design_quantity_info;

/* The design quantities: count, the i-th, index by name (or -1). */
int hfdea_design_quantity_count(void);
const hfdea_design_quantity_info *hfdea_design_quantity_get(int i);
int hfdea_design_quantity_find(const char *name);
/* The SI unit of design quantity `name` ("V"; "1" for a strain or a name
 * that is not one). */
const char *hfdea_design_quantity_unit(const char *name);

/* The SI unit of the sweepable key `key` in scenario s ("m" for
 * geometry.inner_radius; "1" for a dimensionless one or a path that is not
 * such a key; static storage): the unit of a sweep table's swept column. */
const char *hfdea_key_unit(const hfdea_scenario *s, const char *key);

/* The column a table (points.csv, sweep.csv, path.csv) names numeric key
 * `key` by: the key with its SI unit like every other column,
 * "geometry.inner_radius_m", "load.hanging_mass_kg" ('/' and ' ' written
 * '_', '^' dropped: "material.density_kg_m3"); a dimensionless key bare
 * ("load.prestretch", "electrodes.outer_coverage[1]").  Into buf (size
 * bytes, HFDEA_KEY_COLUMN_LEN suffices). */
enum { HFDEA_KEY_COLUMN_LEN = HFDEA_KEY_LEN + 16 };
void hfdea_key_column(const hfdea_scenario *s, const char *key, char *buf, size_t size);


/* Write the resolved scenario as a JSON object, the next value of `j` (after
 * a key or inside an array), in the writer's style (summary.json).
 * HFDEA_ERR_IO if the stream failed. */
struct hfdea_json;
int hfdea_scenario_json(const hfdea_scenario *s, struct hfdea_json *j);

/* ---- a sweep's table of points (points.csv; sweep_columns.c) ---------------- */

/* The design quantities points.csv gives per point at its top level and at
 * each sweep.report_at voltage, in this order (blocked force only with
 * load.fixed_length: the only case where the study gives it). */
typedef enum {
  HFDEA_SWEEP_Q_AXIAL, HFDEA_SWEEP_Q_INNER, HFDEA_SWEEP_Q_OUTER, HFDEA_SWEEP_Q_BLOCKED,
  HFDEA_SWEEP_Q_CAPACITANCE, HFDEA_SWEEP_Q_FIELD, HFDEA_SWEEP_Q_ENERGY, HFDEA_SWEEP_Q_COUNT
} hfdea_sweep_quantity;

/* What a result column of points.csv holds. */
typedef enum {
  HFDEA_SWEEP_COL_PULLIN_VOLTAGE, /* the located pull-in voltage (V)            */
  HFDEA_SWEEP_COL_PULLIN_STRAIN,  /* a strain at the pull-in (quantity 0..2)    */
  HFDEA_SWEEP_COL_TOP_VOLTAGE,    /* the highest level reached (V)              */
  HFDEA_SWEEP_COL_LEVEL           /* a quantity at the top (level -1) or at
                                     report_at[level]                          */
} hfdea_sweep_column_kind;

typedef struct hfdea_sweep_column {
  char name[HFDEA_KEY_LEN];       /* e.g. axial_strain_at_2000V, capacitance_F_top */
  hfdea_sweep_column_kind kind;
  int level;                      /* LEVEL: -1 top, else the report_at index     */
  hfdea_sweep_quantity quantity;  /* LEVEL, PULLIN_STRAIN                        */
} hfdea_sweep_column;

/* The default of sweep.map. */
#define HFDEA_SWEEP_DEFAULT_MAP "pullin_voltage_V"
/* Most result columns: the pull-in's 4, top voltage, and a block per level. */
enum { HFDEA_SWEEP_MAX_COLUMNS = 5 + (HFDEA_MAX_REPORT_AT + 1) * HFDEA_SWEEP_Q_COUNT };

/* The result columns of points.csv for scenario s (after `point`, the swept
 * keys and `status`), in order.  Returns how many (<= max) were written. */
int hfdea_sweep_columns(const hfdea_scenario *s, hfdea_sweep_column *cols, int max);

/* Name of a design quantity as in points.csv ("electrostatic_energy_density_J_m3"). */
const char *hfdea_sweep_quantity_name(hfdea_sweep_quantity q);

/* The SI unit of a result column ("V", "J/m^3"; "1" for a strain). */
const char *hfdea_sweep_column_unit(const hfdea_sweep_column *c);

#endif
