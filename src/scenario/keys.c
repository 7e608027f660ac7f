/* The key table of scenario schema version 1: every key's type, dimension,
 * default, allowed range and when it is meaningful.  The loader, the `--set`
 * overrides, hfdea_scenario_set_number, the writers and the tests all iterate
 * this one table.
 *
 * Defaults (filled in for every meaningful key that the file does not give):
 *
 *   key                                   default            range / rule
 *   ------------------------------------  -----------------  -------------------------------
 *   hfdea                                 (required)         1
 *   name                                  (required)         [A-Za-z0-9._-]+
 *   description                           ""
 *   study                                 transient          transient|static|frequency-response|sweep
 *   model                                 axisymmetric       axisymmetric|long-fiber|analytic
 *   geometry.inner_radius/outer_radius/   (two required)     0 < A < B < 1 m; three given: B-A=t
 *     wall_thickness                                         within 1e-9 relative
 *   geometry.length                       (required)         0 < L0 <= 10 m
 *   material.hyperelastic.model           (required)         neo-hookean|mooney-rivlin|yeoh|gent
 *   material.hyperelastic.mu              (required)         neo-hookean, gent: 0 < mu <= 10 GPa
 *   material.hyperelastic.C10             (required)         mooney-rivlin, yeoh: 0 < C10 <= 10 GPa
 *   material.hyperelastic.C01             (required)         mooney-rivlin: 0 <= C01 <= 10 GPa
 *   material.hyperelastic.C20, C30        0 Pa               yeoh: |C| <= 10 GPa
 *   material.hyperelastic.Jm              (required)         gent: 0 < Jm <= 1e6
 *   material.bulk_modulus                 1000 mu0           0 < K <= 1e12 Pa (mu0 = 2(C10+C01))
 *   material.density                      1000 kg/m^3        0 <= rho <= 1e5 kg/m^3 (0: a
 *                                                              weightless, massless wall)
 *   material.relative_permittivity        (required)         1 <= eps_r <= 1e5
 *   material.viscoelastic                 [] (elastic)       <= 8 branches, G > 0, tau > 0
 *   material.breakdown_field              0 (no breakdown)   0 <= E <= 1e12 V/m
 *   material.wall_damping                 true               damp the wall's vibration modes
 *   core.type                             open               open|sealed
 *   core.liquid_density                   1000 kg/m^3        sealed: 0 < rho <= 1e5
 *   core.liquid_bulk_modulus              0 (incompressible) sealed: 0 <= K <= 1e12 Pa
 *   ends.top, ends.bottom                 sliding            sliding|clamped
 *   electrodes.outer_coverage             [0, 1]             0 <= c0 < c1 <= 1
 *   electrodes.series_resistance          0 ohm              0 <= R <= 1e15 ohm
 *   electrodes.leakage_conductivity       0 S/m              0 <= sigma <= 1e3 S/m
 *   load.hanging_mass | load.prestretch   (one required)     0 <= m <= 100 kg | 1 < lambda <= 10
 *   load.gravity                          9.81 m/s^2         0 < g <= 1000
 *   load.mass_damping                     0 N s/m            0 <= c <= 1e6; 0 with fixed_length
 *   load.fixed_length                     false
 *   protocol.type                         staircase          staircase|ramp|sine|table|charge
 *   protocol.start                        0 V                staircase, ramp: |V| < 1 MV
 *   protocol.step                         250 V              staircase: 0 < step <= 1 MV
 *   protocol.max                          2 kV               staircase, ramp: start < max <= 1 MV,
 *                                         (charge: required)   (max-start)/step whole within 1e-9;
 *                                                              charge: 0 < Q <= 1 C
 *   protocol.dwell                        5 s                staircase: 0 < dwell <= 1e6 s
 *   protocol.rise_time                    1 ms               staircase: 0 <= rise < dwell
 *   protocol.down                         false              staircase
 *   protocol.rate                         (required)         ramp: 0 < rate <= 1e12 V/s
 *   protocol.dc                           0 V                sine: |dc| <= 1 MV
 *   protocol.amplitude                    (required)         sine: 0 < a <= 1 MV
 *   protocol.frequency                    (required)         sine: 0 < f <= 1 GHz
 *   protocol.cycles                       10                 sine: 1..1e6
 *   protocol.file                         (required)         table: an existing file
 *   protocol.points                       60                 charge: 2..100000 (study static)
 *   mesh.radial_elements                  4                  1..64
 *   mesh.axial_elements                   80                 1..4096
 *   mesh.order                            2                  2
 *   mesh.axial_grading                    1                  (0, 1]
 *   solver.rtol                           1e-6               (0, 0.1]
 *   solver.atol                           1e-10              (0, 1]
 *   solver.max_step                       0 s (no limit)     [0, 1e6] s
 *   output.directory                      out/<name>         non-empty
 *   output.history_interval               1 ms               (0, 1e6] s
 *   output.fields                         [end]              end | steps | none | [t..., end]
 *   output.revolve                        0 (section only)   0 or 3..360 segments; needs fields
 *   output.plots                          true
 *   output.checkpoint_interval            0 s (none)         [0, 1e6] s
 *   compare.file                          (required)         an existing file (if compare: given)
 *   frequency_response.method             small-signal       small-signal|time-domain|both
 *   frequency_response.dc                 1 kV               |dc| <= 1 MV
 *   frequency_response.amplitude          50 V               (0, 1 MV]
 *   frequency_response.frequencies.from   0.5 Hz             0 < from < to <= 1 GHz
 *   frequency_response.frequencies.to     200 Hz
 *   frequency_response.frequencies.points 40                 1..10000
 *   frequency_response.frequencies.spacing log               log|linear
 *   frequency_response.cycles             20                 1..1e6
 *   frequency_response.tolerance          1e-4               (0, 0.1]
 *   sweep.parameter                       (required)         a numeric key (if sweep: given)
 *   sweep.values                          (required)         1..256 values in its dimension
 *   sweep.hold                            ""                 a numeric key other than parameter
 *   sweep.inner_study                     static             static|transient
 *   expect                                []                 <= 64 items
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

static const char *const hyper_names_[] = {"neo-hookean", "mooney-rivlin", "yeoh", "gent",
                                           NULL};
static const char *const core_names_[] = {"open", "sealed", NULL};
static const char *const end_names_[] = {"sliding", "clamped", NULL};
static const char *const protocol_names_[] = {"staircase", "ramp", "sine", "table", "charge",
                                              NULL};
static const char *const study_names_[] = {"transient", "static", "frequency-response",
                                           "sweep", NULL};
static const char *const model_names_[] = {"axisymmetric", "long-fiber", "analytic", NULL};
static const char *const fr_names_[] = {"small-signal", "time-domain", "both", NULL};
static const char *const spacing_names_[] = {"log", "linear", NULL};

/* Named bounds (SI). */
#define MAX_RADIUS 1.0          /* m: a hollow *fiber*                      */
#define MAX_LENGTH 10.0         /* m                                        */
#define MAX_MODULUS 1e10        /* Pa                                       */
#define MAX_BULK 1e12           /* Pa                                       */
#define MAX_DENSITY 1e5         /* kg/m^3                                   */
#define MAX_PERMITTIVITY 1e5    /* 1                                        */
#define MAX_FIELD 1e12          /* V/m                                      */
#define MAX_RESISTANCE 1e15     /* ohm                                      */
#define MAX_CONDUCTIVITY 1e3    /* S/m                                      */
#define MAX_MASS 100.0          /* kg                                       */
#define MAX_PRESTRETCH 10.0     /* 1                                        */
#define MAX_GRAVITY 1000.0      /* m/s^2                                    */
#define MAX_DAMPING 1e6         /* N s/m                                    */
#define MAX_VOLTAGE 1e6         /* V: "voltage < 1 MV"                      */
#define MAX_TIME 1e6            /* s                                        */
#define MAX_RATE 1e12           /* V/s                                      */
#define MAX_FREQUENCY 1e9       /* Hz                                       */
#define MAX_CYCLES 1e6
#define MAX_JM 1e6
#define MAX_RTOL 0.1
#define MAX_ATOL 1.0
#define MAX_FR_POINTS 10000
#define MAX_CHARGE_POINTS 100000
#define MAX_RADIAL 64
#define MAX_AXIAL 4096
#define MESH_ORDER 2
#define HFDEA_MAX_REVOLVE 360   /* angular segments of a revolved VTK body   */

/* Defaults (SI), see the table above. */
#define DEF_DENSITY 1000.0
#define DEF_GRAVITY 9.81
#define DEF_STEP 250.0
#define DEF_MAX 2000.0
#define DEF_DWELL 5.0
#define DEF_RISE 1e-3
#define DEF_SINE_CYCLES 10
#define DEF_CHARGE_POINTS 60
#define DEF_RADIAL 4
#define DEF_AXIAL 80
#define DEF_RTOL 1e-6
#define DEF_ATOL 1e-10
#define DEF_HISTORY 1e-3
#define DEF_FR_DC 1000.0
#define DEF_FR_AMPLITUDE 50.0
#define DEF_FR_FROM 0.5
#define DEF_FR_TO 200.0
#define DEF_FR_POINTS 40
#define DEF_FR_CYCLES 20
#define DEF_FR_TOLERANCE 1e-4
#define MAX_FR_TOLERANCE 0.1

enum {
  H_NH = 1u << HFDEA_HYPER_NEO_HOOKEAN, H_MR = 1u << HFDEA_HYPER_MOONEY_RIVLIN,
  H_YEOH = 1u << HFDEA_HYPER_YEOH, H_GENT = 1u << HFDEA_HYPER_GENT,
  P_ST = 1u << HFDEA_PROTOCOL_STAIRCASE, P_RAMP = 1u << HFDEA_PROTOCOL_RAMP,
  P_SINE = 1u << HFDEA_PROTOCOL_SINE, P_TABLE = 1u << HFDEA_PROTOCOL_TABLE,
  P_CHARGE = 1u << HFDEA_PROTOCOL_CHARGE
};

#define OFF(m) offsetof(hfdea_scenario, m)
#define SZ(m) sizeof(((hfdea_scenario *)0)->m)
#define LO_OPEN KEYF_LO_OPEN
#define HI_OPEN KEYF_HI_OPEN
#define REQ KEYF_REQUIRED
#define CUSTOM KEYF_CUSTOM

/* path, kind, dim, offset, size, def, lo, hi, flags, when, mask, names, example, context */
#define NUM(p, m, d, def, lo, hi, fl, w, mk, ex, cx) \
  {p, KEY_NUMBER, d, OFF(m), 0, def, lo, hi, fl, w, mk, NULL, ex, cx}
#define INT(p, m, def, lo, hi, fl, w, mk, ex, cx) \
  {p, KEY_INT, HFDEA_DIM_NONE, OFF(m), 0, def, lo, hi, fl, w, mk, NULL, ex, cx}
#define BOOL(p, m, def, w, mk, ex, cx) \
  {p, KEY_BOOL, HFDEA_DIM_NONE, OFF(m), 0, def, 0, 1, 0, w, mk, NULL, ex, cx}
#define ENUM(p, m, def, names, fl, w, mk, ex, cx) \
  {p, KEY_ENUM, HFDEA_DIM_NONE, OFF(m), 0, def, 0, 0, fl, w, mk, names, ex, cx}
#define STR(p, kind, m, fl, w, mk, ex, cx) \
  {p, kind, HFDEA_DIM_NONE, OFF(m), SZ(m), 0, 0, 0, fl, w, mk, NULL, ex, cx}
#define SPECIAL(p, kind, w, ex, cx) \
  {p, kind, HFDEA_DIM_NONE, 0, 0, 0, 0, 0, 0, w, 0, NULL, ex, cx}

#define A WHEN_ALWAYS
#define SWEEP_CTX "sweep.parameter=geometry.inner_radius;sweep.values=[150 um]"
#define SINE_CTX "protocol.type=sine;protocol.amplitude=100 V;protocol.frequency=1 Hz"

static const key_info keys_[] = {
    INT("hfdea", schema_version, 1, 1, 1, REQ, A, 0, "1", ""),
    STR("name", KEY_STRING, name, REQ, A, 0, "other-name", ""),
    STR("description", KEY_STRING, description, 0, A, 0, "\"another description\"", ""),
    ENUM("study", study, HFDEA_STUDY_TRANSIENT, study_names_, 0, A, 0, "static", ""),
    ENUM("model", model, HFDEA_MODEL_AXISYMMETRIC, model_names_, 0, A, 0, "long-fiber", ""),

    NUM("geometry.inner_radius", geometry.inner_radius, HFDEA_DIM_LENGTH, 0, 0, MAX_RADIUS,
        LO_OPEN | HI_OPEN | CUSTOM, A, 0, "150 um", ""),
    NUM("geometry.outer_radius", geometry.outer_radius, HFDEA_DIM_LENGTH, 0, 0, MAX_RADIUS,
        LO_OPEN | HI_OPEN | CUSTOM, A, 0, "250 um", ""),
    NUM("geometry.wall_thickness", geometry.wall_thickness, HFDEA_DIM_LENGTH, 0, 0,
        MAX_RADIUS, LO_OPEN | HI_OPEN | CUSTOM | KEYF_NO_YAML, A, 0, "100 um", ""),
    NUM("geometry.length", geometry.length, HFDEA_DIM_LENGTH, 0, 0, MAX_LENGTH, LO_OPEN | REQ,
        A, 0, "30 mm", ""),

    ENUM("material.hyperelastic.model", material.hyperelastic.model, 0, hyper_names_, REQ, A,
         0, "gent", "material.hyperelastic.Jm=50"),
    NUM("material.hyperelastic.mu", material.hyperelastic.mu, HFDEA_DIM_PRESSURE, 0, 0,
        MAX_MODULUS, LO_OPEN | REQ, WHEN_HYPER, H_NH | H_GENT, "120 kPa", ""),
    NUM("material.hyperelastic.C10", material.hyperelastic.C10, HFDEA_DIM_PRESSURE, 0, 0,
        MAX_MODULUS, LO_OPEN | REQ, WHEN_HYPER, H_MR | H_YEOH, "70 kPa", ""),
    NUM("material.hyperelastic.C01", material.hyperelastic.C01, HFDEA_DIM_PRESSURE, 0, 0,
        MAX_MODULUS, REQ, WHEN_HYPER, H_MR, "20 kPa", ""),
    NUM("material.hyperelastic.C20", material.hyperelastic.C20, HFDEA_DIM_PRESSURE, 0,
        -MAX_MODULUS, MAX_MODULUS, 0, WHEN_HYPER, H_YEOH, "-1 kPa", ""),
    NUM("material.hyperelastic.C30", material.hyperelastic.C30, HFDEA_DIM_PRESSURE, 0,
        -MAX_MODULUS, MAX_MODULUS, 0, WHEN_HYPER, H_YEOH, "0.5 kPa", ""),
    NUM("material.hyperelastic.Jm", material.hyperelastic.Jm, HFDEA_DIM_NONE, 0, 0, MAX_JM,
        LO_OPEN | REQ, WHEN_HYPER, H_GENT, "80", "material.hyperelastic.model=gent"),
    NUM("material.bulk_modulus", material.bulk_modulus, HFDEA_DIM_PRESSURE, 0, 0, MAX_BULK,
        LO_OPEN | CUSTOM, A, 0, "200 MPa", ""),
    NUM("material.density", material.density, HFDEA_DIM_DENSITY, DEF_DENSITY, 0, MAX_DENSITY,
        0, A, 0, "970 kg/m^3", ""),
    NUM("material.relative_permittivity", material.relative_permittivity, HFDEA_DIM_NONE, 0,
        1, MAX_PERMITTIVITY, REQ, A, 0, "3.2", ""),
    SPECIAL("material.viscoelastic", KEY_BRANCHES, A,
            "[{shear_modulus: 20 kPa, relaxation_time: 0.5 s}]", ""),
    NUM("material.breakdown_field", material.breakdown_field, HFDEA_DIM_FIELD, 0, 0,
        MAX_FIELD, 0, A, 0, "80 V/um", ""),
    BOOL("material.wall_damping", material.wall_damping, 1, A, 0, "false", ""),

    ENUM("core.type", core.type, HFDEA_CORE_OPEN, core_names_, 0, A, 0, "sealed", ""),
    NUM("core.liquid_density", core.liquid_density, HFDEA_DIM_DENSITY, DEF_DENSITY, 0,
        MAX_DENSITY, LO_OPEN, WHEN_SEALED, 0, "1520 kg/m^3", "core.type=sealed"),
    NUM("core.liquid_bulk_modulus", core.liquid_bulk_modulus, HFDEA_DIM_PRESSURE, 0, 0,
        MAX_BULK, 0, WHEN_SEALED, 0, "2 GPa", "core.type=sealed"),

    ENUM("ends.top", ends.top, HFDEA_END_SLIDING, end_names_, 0, A, 0, "clamped", ""),
    ENUM("ends.bottom", ends.bottom, HFDEA_END_SLIDING, end_names_, 0, A, 0, "clamped", ""),

    SPECIAL("electrodes.outer_coverage", KEY_COVERAGE, A, "[0.1, 0.9]", ""),
    NUM("electrodes.series_resistance", electrodes.series_resistance, HFDEA_DIM_RESISTANCE, 0,
        0, MAX_RESISTANCE, 0, A, 0, "10 Mohm", ""),
    NUM("electrodes.leakage_conductivity", electrodes.leakage_conductivity,
        HFDEA_DIM_CONDUCTIVITY, 0, 0, MAX_CONDUCTIVITY, 0, A, 0, "1e-12 S/m", ""),

    NUM("load.hanging_mass", load.hanging_mass, HFDEA_DIM_MASS, 0, 0, MAX_MASS, CUSTOM,
        WHEN_MASS, 0, "1 g", ""),
    NUM("load.prestretch", load.prestretch, HFDEA_DIM_NONE, 0, 1, MAX_PRESTRETCH,
        LO_OPEN | CUSTOM, WHEN_PRESTRETCH, 0, "1.2", ""),
    NUM("load.gravity", load.gravity, HFDEA_DIM_ACCELERATION, DEF_GRAVITY, 0, MAX_GRAVITY,
        LO_OPEN, A, 0, "9.80665", ""),
    NUM("load.mass_damping", load.mass_damping, HFDEA_DIM_DAMPING, 0, 0, MAX_DAMPING, 0, A, 0,
        "0.01 N s/m", ""),
    BOOL("load.fixed_length", load.fixed_length, 0, A, 0, "true", ""),

    ENUM("protocol.type", protocol.type, HFDEA_PROTOCOL_STAIRCASE, protocol_names_, 0, A, 0,
         "ramp", "protocol.rate=100 V/s"),
    NUM("protocol.start", protocol.start, HFDEA_DIM_VOLTAGE, 0, -MAX_VOLTAGE, MAX_VOLTAGE,
        HI_OPEN, WHEN_PROTOCOL, P_ST | P_RAMP, "250 V", ""),
    NUM("protocol.step", protocol.step, HFDEA_DIM_VOLTAGE, DEF_STEP, 0, MAX_VOLTAGE, LO_OPEN,
        WHEN_PROTOCOL, P_ST, "500 V", ""),
    NUM("protocol.max", protocol.max, HFDEA_DIM_VOLTAGE, DEF_MAX, -MAX_VOLTAGE, MAX_VOLTAGE,
        CUSTOM, WHEN_PROTOCOL, P_ST | P_RAMP | P_CHARGE, "1 kV", ""),
    NUM("protocol.dwell", protocol.dwell, HFDEA_DIM_TIME, DEF_DWELL, 0, MAX_TIME, LO_OPEN,
        WHEN_PROTOCOL, P_ST, "2 s", ""),
    NUM("protocol.rise_time", protocol.rise_time, HFDEA_DIM_TIME, DEF_RISE, 0, MAX_TIME, 0,
        WHEN_PROTOCOL, P_ST, "10 ms", ""),
    BOOL("protocol.down", protocol.down, 0, WHEN_PROTOCOL, P_ST, "true", ""),
    NUM("protocol.rate", protocol.rate, HFDEA_DIM_RATE, 0, 0, MAX_RATE, LO_OPEN | REQ,
        WHEN_PROTOCOL, P_RAMP, "100 V/s", "protocol.type=ramp"),
    NUM("protocol.dc", protocol.dc, HFDEA_DIM_VOLTAGE, 0, -MAX_VOLTAGE, MAX_VOLTAGE, 0,
        WHEN_PROTOCOL, P_SINE, "500 V", SINE_CTX),
    NUM("protocol.amplitude", protocol.amplitude, HFDEA_DIM_VOLTAGE, 0, 0, MAX_VOLTAGE,
        LO_OPEN | REQ, WHEN_PROTOCOL, P_SINE, "200 V",
        "protocol.type=sine;protocol.frequency=1 Hz"),
    NUM("protocol.frequency", protocol.frequency, HFDEA_DIM_FREQUENCY, 0, 0, MAX_FREQUENCY,
        LO_OPEN | REQ, WHEN_PROTOCOL, P_SINE, "2 Hz",
        "protocol.type=sine;protocol.amplitude=100 V"),
    INT("protocol.cycles", protocol.cycles, DEF_SINE_CYCLES, 1, MAX_CYCLES, 0, WHEN_PROTOCOL,
        P_SINE, "5", SINE_CTX),
    STR("protocol.file", KEY_PATH, protocol.table_file, REQ, WHEN_PROTOCOL, P_TABLE,
        "table.csv", "protocol.type=table"),
    INT("protocol.points", protocol.points, DEF_CHARGE_POINTS, 2, MAX_CHARGE_POINTS, 0,
        WHEN_PROTOCOL, P_CHARGE, "30", "protocol.type=charge;protocol.max=50 nC;study=static"),

    INT("mesh.radial_elements", mesh.radial_elements, DEF_RADIAL, 1, MAX_RADIAL, 0, A, 0, "6",
        ""),
    INT("mesh.axial_elements", mesh.axial_elements, DEF_AXIAL, 1, MAX_AXIAL, 0, A, 0, "40",
        ""),
    INT("mesh.order", mesh.order, MESH_ORDER, MESH_ORDER, MESH_ORDER, 0, A, 0, "2", ""),
    NUM("mesh.axial_grading", mesh.axial_grading, HFDEA_DIM_NONE, 1, 0, 1, LO_OPEN, A, 0,
        "0.5", ""),

    NUM("solver.rtol", solver.rtol, HFDEA_DIM_NONE, DEF_RTOL, 0, MAX_RTOL, LO_OPEN, A, 0,
        "1e-5", ""),
    NUM("solver.atol", solver.atol, HFDEA_DIM_NONE, DEF_ATOL, 0, MAX_ATOL, LO_OPEN, A, 0,
        "1e-8", ""),
    NUM("solver.max_step", solver.max_step, HFDEA_DIM_TIME, 0, 0, MAX_TIME, 0, A, 0, "1 ms",
        ""),

    STR("output.directory", KEY_STRING, output.directory, CUSTOM, A, 0, "out/elsewhere", ""),
    NUM("output.history_interval", output.history_interval, HFDEA_DIM_TIME, DEF_HISTORY, 0,
        MAX_TIME, LO_OPEN, A, 0, "10 ms", ""),
    SPECIAL("output.fields", KEY_FIELDS, A, "[0.5 s, 1 s, end]", ""),
    INT("output.revolve", output.revolve, 0, 0, HFDEA_MAX_REVOLVE, 0, A, 0, "32", ""),
    BOOL("output.plots", output.plots, 1, A, 0, "false", ""),
    NUM("output.checkpoint_interval", output.checkpoint_interval, HFDEA_DIM_TIME, 0, 0,
        MAX_TIME, 0, A, 0, "1 s", ""),

    STR("compare.file", KEY_PATH, compare_file, REQ, WHEN_COMPARE, 0, "table.csv", ""),

    ENUM("frequency_response.method", frequency_response.method, HFDEA_FR_SMALL_SIGNAL,
         fr_names_, 0, A, 0, "both", ""),
    NUM("frequency_response.dc", frequency_response.dc, HFDEA_DIM_VOLTAGE, DEF_FR_DC,
        -MAX_VOLTAGE, MAX_VOLTAGE, 0, A, 0, "500 V", ""),
    NUM("frequency_response.amplitude", frequency_response.amplitude, HFDEA_DIM_VOLTAGE,
        DEF_FR_AMPLITUDE, 0, MAX_VOLTAGE, LO_OPEN, A, 0, "20 V", ""),
    NUM("frequency_response.frequencies.from", frequency_response.f_from,
        HFDEA_DIM_FREQUENCY, DEF_FR_FROM, 0, MAX_FREQUENCY, LO_OPEN, A, 0, "1 Hz", ""),
    NUM("frequency_response.frequencies.to", frequency_response.f_to, HFDEA_DIM_FREQUENCY,
        DEF_FR_TO, 0, MAX_FREQUENCY, LO_OPEN, A, 0, "100 Hz", ""),
    INT("frequency_response.frequencies.points", frequency_response.points, DEF_FR_POINTS, 1,
        MAX_FR_POINTS, 0, A, 0, "20", ""),
    ENUM("frequency_response.frequencies.spacing", frequency_response.spacing,
         HFDEA_SPACING_LOG, spacing_names_, 0, A, 0, "linear", ""),
    INT("frequency_response.cycles", frequency_response.cycles, DEF_FR_CYCLES, 1, MAX_CYCLES,
        0, A, 0, "10", ""),
    NUM("frequency_response.tolerance", frequency_response.tolerance, HFDEA_DIM_NONE,
        DEF_FR_TOLERANCE, 0, MAX_FR_TOLERANCE, LO_OPEN, A, 0, "1e-3", ""),

    STR("sweep.parameter", KEY_KEYNAME, sweep.parameter, REQ, WHEN_SWEEP, 0,
        "geometry.outer_radius", "sweep.values=[250 um, 300 um]"),
    SPECIAL("sweep.values", KEY_VALUES, WHEN_SWEEP, "[150 um, 160 um]",
            "sweep.parameter=geometry.inner_radius"),
    STR("sweep.hold", KEY_KEYNAME, sweep.hold, 0, WHEN_SWEEP, 0, "geometry.wall_thickness",
        SWEEP_CTX),
    ENUM("sweep.inner_study", sweep.inner_study, HFDEA_STUDY_STATIC, study_names_, 0,
         WHEN_SWEEP, 0, "transient", SWEEP_CTX),

    SPECIAL("expect", KEY_EXPECT, A,
            "[{quantity: steady.axial_strain, at: 2 kV, value: 0.015, rel_tol: 0.02}]", ""),
};
enum { N_KEYS = (int)(sizeof keys_ / sizeof keys_[0]) };

static const char *const sections_[] = {
    "", "geometry", "material", "material.hyperelastic", "core", "ends", "electrodes",
    "load", "protocol", "mesh", "solver", "output", "compare", "frequency_response",
    "frequency_response.frequencies", "sweep"};
enum { N_SECTIONS = (int)(sizeof sections_ / sizeof sections_[0]) };

int hfdea_key_count(void) { return N_KEYS; }
const key_info *hfdea_key_get(int i) { return (i >= 0 && i < N_KEYS) ? &keys_[i] : NULL; }

int hfdea_key_find(const char *path) {
  for (int i = 0; i < N_KEYS; i++)
    if (!strcmp(keys_[i].path, path)) return i;
  return -1;
}

int hfdea_section_count(void) { return N_SECTIONS; }
const char *hfdea_section_get(int i) { return (i >= 0 && i < N_SECTIONS) ? sections_[i] : NULL; }

int hfdea_section_find(const char *path) {
  for (int i = 0; i < N_SECTIONS; i++)
    if (!strcmp(sections_[i], path)) return i;
  return -1;
}

int hfdea_key_active(const hfdea_scenario *s, int i) {
  const key_info *k = &keys_[i];
  switch (k->when) {
    case WHEN_ALWAYS: return 1;
    case WHEN_HYPER: return (k->mask >> s->material.hyperelastic.model) & 1u;
    case WHEN_SEALED: return s->core.type == HFDEA_CORE_SEALED;
    case WHEN_PROTOCOL: return (k->mask >> s->protocol.type) & 1u;
    case WHEN_SWEEP: return s->has_sweep;
    case WHEN_COMPARE: return s->has_compare;
    case WHEN_MASS: return !s->load.prestretch_given;
    case WHEN_PRESTRETCH: return s->load.prestretch_given;
  }
  return 0;
}

hfdea_dimension hfdea_key_dimension(const hfdea_scenario *s, int i) {
  if (!strcmp(keys_[i].path, "protocol.max") && s->protocol.type == HFDEA_PROTOCOL_CHARGE)
    return HFDEA_DIM_CHARGE;
  return keys_[i].dim;
}

/* Names of the set bits of `mask` in `names`, "a, b or c". */
static void mask_names(unsigned mask, const char *const *names, char *buf, size_t size) {
  size_t used = 0;
  int count = 0, total = 0;
  buf[0] = '\0';
  for (int b = 0; names[b]; b++) total += (mask >> b) & 1u;
  for (int b = 0; names[b] && used < size; b++) {
    if (!((mask >> b) & 1u)) continue;
    count++;
    const char *sep = count == 1 ? "" : (count == total ? " or " : ", ");
    int w = snprintf(buf + used, size - used, "%s%s", sep, names[b]);
    if (w < 0) return;
    used += (size_t)w;
  }
}

void hfdea_key_inactive_reason(const hfdea_scenario *s, int i, char *buf, size_t size) {
  const key_info *k = &keys_[i];
  char list[128];
  switch (k->when) {
    case WHEN_HYPER:
      mask_names(k->mask, hyper_names_, list, sizeof list);
      snprintf(buf, size, "not a constant of model %s (found %s; used only by %s)",
               hyper_names_[s->material.hyperelastic.model], strrchr(k->path, '.') + 1, list);
      return;
    case WHEN_PROTOCOL:
      mask_names(k->mask, protocol_names_, list, sizeof list);
      snprintf(buf, size, "not used by protocol type %s (found %s; used only by type %s)",
               protocol_names_[s->protocol.type], strrchr(k->path, '.') + 1, list);
      return;
    case WHEN_SEALED:
      snprintf(buf, size, "only meaningful for a sealed core (found core.type open; expected "
               "core.type: sealed)");
      return;
    case WHEN_MASS:
    case WHEN_PRESTRETCH:
      snprintf(buf, size, "give either load.hanging_mass or load.prestretch, not both");
      return;
    default:
      snprintf(buf, size, "not meaningful here");
      return;
  }
}

double *hfdea_key_number(hfdea_scenario *s, int i) {
  return (double *)(void *)((char *)s + keys_[i].offset);
}
int *hfdea_key_int(hfdea_scenario *s, int i) {
  return (int *)(void *)((char *)s + keys_[i].offset);
}
char *hfdea_key_string(hfdea_scenario *s, int i) { return (char *)s + keys_[i].offset; }

/* names[i] of a NULL-terminated list, or "?" when i is out of range. */
static const char *name_at(const char *const *names, int i) {
  for (int j = 0; names[j]; j++)
    if (j == i) return names[j];
  return "?";
}

const char *hfdea_hyper_model_name(hfdea_hyper_model m) { return name_at(hyper_names_, (int)m); }
const char *hfdea_study_name(hfdea_study_type s) { return name_at(study_names_, (int)s); }
const char *hfdea_model_name(hfdea_model_type m) { return name_at(model_names_, (int)m); }
const char *hfdea_protocol_name(hfdea_protocol_type p) {
  return name_at(protocol_names_, (int)p);
}

int hfdea_scenario_key_is_numeric(const char *key) {
  if (!key) return 0;
  int i = hfdea_key_find(key);
  if (i < 0) return 0;
  if (keys_[i].kind != KEY_NUMBER && keys_[i].kind != KEY_INT) return 0;
  return strcmp(key, "hfdea") != 0;
}
