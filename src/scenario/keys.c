/* The key table of scenario schema version 1: for every key its type,
 * dimension, default, allowed range, when it is meaningful, which models and
 * studies use it, an example and what it means.
 *
 * This table is the one source of truth about scenario keys: the loader, the
 * `--set` overrides, hfdea_scenario_set_number, the capability checks
 * (capability.c), the writers, `hfdea keys` (docs/scenario-reference.md) and
 * the tests all iterate it.  A default, range or capability is changed here
 * and nowhere else; rules that involve several keys live in check.c and are
 * described in `rule_text`.
 *
 * Which models and studies use a key follows what the code reads:
 *   - analytic (src/analytic, src/equilibrium/equilibrium.c) is the exact,
 *     incompressible long tube at equilibrium: geometry, hyperelastic
 *     constants, permittivity, the core (open or sealed with an
 *     incompressible liquid), the load (hanging mass or prestretch, gravity,
 *     density for the wall's weight, fixed length) and the breakdown field;
 *     no bulk modulus, no mesh, no dynamics, static studies only;
 *   - long-fiber (src/model/long_fiber.c) adds compressibility, the radial
 *     mesh, dynamics (inertia, wall and mass damping, viscoelastic branches),
 *     the electrical circuit (series resistance, leakage) and the liquid's
 *     bulk modulus; it is a section far from the ends: no end conditions, no
 *     partial electrode, no axial mesh, no VTK fields;
 *   - axisymmetric (src/model/axisymmetric.c) uses every key;
 *   - a static study reads the levels (staircase or charge) and the
 *     breakdown field; rates, dwell times, damping, branches, the circuit and
 *     the integrator's tolerances act only in time (transient, frequency
 *     response); a small-signal response has no cycles, integrator or
 *     breakdown check; only a transient study writes history.csv and
 *     checkpoints. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "core/enum_names.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

static const char *const core_names_[] = {"open", "sealed", NULL};
static const char *const end_names_[] = {"sliding", "clamped", NULL};
static const char *const feed_names_[] = {"top", "bottom", "both", NULL};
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
#define MAX_CORE_CONDUCTIVITY 1e8 /* S/m: beyond any metal                  */
#define MAX_MASS 100.0          /* kg                                       */
#define MAX_GRAVITY 1000.0      /* m/s^2                                    */
#define MAX_DAMPING 1e6         /* N s/m                                    */
#define MAX_VOLTAGE 1e6         /* V: "voltage < 1 MV"                      */
#define MAX_TIME 1e6            /* s                                        */
#define MAX_RATE 1e12           /* V/s                                      */
#define MAX_FREQUENCY 1e9       /* Hz                                       */
#define MAX_CYCLES 1e6
#define MAX_JM 1e6
#define MAX_LOCKING_STRETCH 1e3 /* 1: N <= 1e6 chain segments, as Jm <= 1e6 */
#define MAX_OGDEN_ALPHA 100.0   /* 1: |alpha_p|; λ^100 overflows past λ ~ 1e3 */
#define MAX_RTOL 0.1
#define MAX_ATOL 1.0
#define MAX_FR_POINTS 10000
#define MAX_CHARGE_POINTS 100000
#define MAX_RADIAL 64
#define MAX_AXIAL 4096
#define MESH_ORDER 2
#define HFDEA_MAX_REVOLVE 360   /* angular segments of a revolved VTK body   */

/* Defaults (SI). */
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
#define DEF_SECTION_SCALE 5.0   /* the paper's Fig. 6 exaggeration          */
#define MAX_SECTION_SCALE 1e4
#define DEF_FR_DC 1000.0
#define DEF_FR_AMPLITUDE 50.0
#define DEF_FR_FROM 0.5
#define DEF_FR_TO 200.0
#define DEF_FR_POINTS 40
#define DEF_FR_CYCLES 20
#define DEF_FR_TOLERANCE 1e-4
#define MAX_FR_TOLERANCE 0.1
#define DEF_PULLIN_TOL 1e-4     /* 1: relative, of each sweep point's pull-in V */
#define MIN_PULLIN_TOL 1e-9     /* 1: the equilibrium solves resolve V to ~1e-10 */
#define MAX_PULLIN_TOL 0.1

enum {
  H_NH = 1u << HFDEA_HYPER_NEO_HOOKEAN, H_MR = 1u << HFDEA_HYPER_MOONEY_RIVLIN,
  H_YEOH = 1u << HFDEA_HYPER_YEOH, H_GENT = 1u << HFDEA_HYPER_GENT,
  H_AB = 1u << HFDEA_HYPER_ARRUDA_BOYCE, H_OGDEN = 1u << HFDEA_HYPER_OGDEN,
  P_ST = 1u << HFDEA_PROTOCOL_STAIRCASE, P_RAMP = 1u << HFDEA_PROTOCOL_RAMP,
  P_SINE = 1u << HFDEA_PROTOCOL_SINE, P_TABLE = 1u << HFDEA_PROTOCOL_TABLE,
  P_CHARGE = 1u << HFDEA_PROTOCOL_CHARGE
};

/* Capability shorthands. */
#define ALL {KEY_M_ALL, KEY_S_ALL}
/* acts only in time: transient, frequency response (both methods), in a sweep */
#define S_DYN (KEY_S_TRANSIENT | KEY_S_FREQUENCY | KEY_S_SWEEP)
/* the time integrator (IDA): transient and time-domain responses */
#define S_IDA (KEY_S_TRANSIENT | KEY_S_TIME_DOMAIN | KEY_S_SWEEP)
/* protocol levels: static and transient studies, in a sweep */
#define S_LEVELS (KEY_S_STATIC | KEY_S_TRANSIENT | KEY_S_SWEEP)
#define S_TIME_ONLY (KEY_S_TRANSIENT | KEY_S_SWEEP)
#define S_NOT_SMALL_SIGNAL (KEY_S_STATIC | KEY_S_TRANSIENT | KEY_S_TIME_DOMAIN | KEY_S_SWEEP)

/* Studies that need a model with unknowns in time (values of `study`). */
static const key_use study_use_[] = {
    {KEY_M_FEM, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}, {KEY_M_FEM, KEY_S_ALL},
    {KEY_M_ALL, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}};
static const char *const study_why_[] = {
    "model analytic is quasi-static (the long tube's equilibrium: no unknowns in time)", NULL,
    "model analytic is quasi-static (the long tube's equilibrium: no unknowns in time)", NULL,
    NULL, NULL};
/* The protocols each study steps through (values of protocol.type). */
static const key_use protocol_use_[] = {
    {KEY_M_ALL, S_LEVELS},    {KEY_M_ALL, S_TIME_ONLY}, {KEY_M_ALL, S_TIME_ONLY},
    {KEY_M_ALL, S_TIME_ONLY}, {KEY_M_ALL, KEY_S_STATIC | KEY_S_SWEEP}};
static const char *const protocol_why_[] = {
    NULL, "a static study steps through levels; a ramp is a time history",
    "a static study steps through levels; a sine is a time history",
    "a static study steps through levels; a table is a time history",
    "charge levels are static equilibria, traced past the pull-in peak"};
/* What a sweep can repeat (values of sweep.inner_study; other values are
 * refused by check.c). */
static const key_use inner_use_[] = {
    {KEY_M_FEM, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL},
    {KEY_M_ALL, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}, {KEY_M_ALL, KEY_S_ALL}};
/* The inner study of calibrate: and optimize: (other values: check_inverse). */
static const key_use calibrate_inner_use_[] = {
    {KEY_M_FEM, KEY_S_CALIBRATE}, {KEY_M_ALL, KEY_S_CALIBRATE}, {KEY_M_ALL, KEY_S_CALIBRATE},
    {KEY_M_ALL, KEY_S_CALIBRATE}, {KEY_M_ALL, KEY_S_CALIBRATE}, {KEY_M_ALL, KEY_S_CALIBRATE}};
static const key_use optimize_inner_use_[] = {
    {KEY_M_FEM, KEY_S_OPTIMIZE}, {KEY_M_ALL, KEY_S_OPTIMIZE}, {KEY_M_ALL, KEY_S_OPTIMIZE},
    {KEY_M_ALL, KEY_S_OPTIMIZE}, {KEY_M_ALL, KEY_S_OPTIMIZE}, {KEY_M_ALL, KEY_S_OPTIMIZE}};

#define OFF(m) offsetof(hfdea_scenario, m)
#define SZ(m) sizeof(((hfdea_scenario *)0)->m)
#define LO_OPEN KEYF_LO_OPEN
#define HI_OPEN KEYF_HI_OPEN
#define REQ KEYF_REQUIRED
#define CUSTOM KEYF_CUSTOM

/* The first members of an entry; the rest are named (designated). */
#define NUM(p, m, d) .path = p, .kind = KEY_NUMBER, .dim = d, .offset = OFF(m)
#define INT(p, m) .path = p, .kind = KEY_INT, .dim = HFDEA_DIM_NONE, .offset = OFF(m)
#define BOOL(p, m) .path = p, .kind = KEY_BOOL, .dim = HFDEA_DIM_NONE, .offset = OFF(m), .hi = 1
#define ENUM(p, m, nm) .path = p, .kind = KEY_ENUM, .dim = HFDEA_DIM_NONE, .offset = OFF(m), \
                       .names = nm
#define STR(p, k, m) .path = p, .kind = k, .dim = HFDEA_DIM_NONE, .offset = OFF(m), .size = SZ(m)
#define SPECIAL(p, k) .path = p, .kind = k, .dim = HFDEA_DIM_NONE
#define TERMS(p, m, d) .path = p, .kind = KEY_TERMS, .dim = d, .offset = OFF(m)

#define LEN HFDEA_DIM_LENGTH
#define PRESSURE HFDEA_DIM_PRESSURE
#define VOLT HFDEA_DIM_VOLTAGE
#define TIME HFDEA_DIM_TIME
#define PLAIN HFDEA_DIM_NONE
#define SWEEP_CTX "study=sweep;sweep.parameter=geometry.inner_radius;sweep.values=[150 um]"
#define SINE_CTX "protocol.type=sine;protocol.amplitude=100 V;protocol.frequency=1 Hz"
#define FR_CTX "study=frequency-response"
#define TD_CTX "study=frequency-response;frequency_response.method=time-domain"
#define CAL_PARAMS "[{key: material.relative_permittivity, min: 1.5, max: 8}]"
#define CAL_DATA "[{file: table.csv}]"
#define CAL_CTX "study=calibrate;calibrate.parameters=" CAL_PARAMS ";calibrate.data=" CAL_DATA
#define OPT_PARAMS "[{key: geometry.inner_radius, min: 50 um, max: 200 um}]"
#define OPT_OBJECTIVE "{quantity: axial_strain, at: 250 V, goal: maximize}"
#define OPT_CTX "study=optimize;optimize.parameters=" OPT_PARAMS ";optimize.objective=" \
                OPT_OBJECTIVE
#define MAX_STARTS 64
#define MAX_LM_ITERATIONS 10000
#define DEF_LM_ITERATIONS 100
#define DEF_FD_STEP 1e-7          /* relative, in the search coordinate        */
#define MAX_FD_STEP 0.1
#define DEF_OPT_TOLERANCE 1e-6    /* of each parameter's box                   */
#define MAX_OPT_TOLERANCE 0.5
#define DEF_OPT_EVALUATIONS 2000
#define MAX_OPT_EVALUATIONS 1e6

static const key_info keys_[] = {
    {INT("hfdea", schema_version), .def = 1, .lo = 1, .hi = 1, .flags = REQ, .use = ALL,
     .example = "1", .doc = "schema version of the file"},
    {STR("name", KEY_STRING, name), .flags = REQ, .use = ALL, .example = "other-name",
     .doc = "the scenario's name: the default output directory and plot titles",
     .rule_text = "letters, digits, '-', '_', '.'; not starting with '.'"},
    {STR("description", KEY_STRING, description), .use = ALL,
     .example = "\"another description\"", .doc = "free text, copied into summary.json",
     .default_text = "\"\""},
    {ENUM("study", study, hfdea_study_names_), .def = HFDEA_STUDY_TRANSIENT, .use = ALL,
     .value_use = study_use_, .value_why = study_why_, .example = "static",
     .doc = "what to compute: time history, equilibria at the protocol's levels, the "
            "response to a small sine, or a sweep of one key"},
    {ENUM("model", model, hfdea_model_names_), .def = HFDEA_MODEL_AXISYMMETRIC, .use = ALL,
     .example = "long-fiber",
     .doc = "2-D (r, z) finite elements; 1-D radial finite elements of a long fiber; or the "
            "exact long-tube solution (static only)"},

    {NUM("geometry.inner_radius", geometry.inner_radius, LEN), .hi = MAX_RADIUS,
     .flags = LO_OPEN | HI_OPEN | CUSTOM, .use = ALL, .example = "150 um",
     .doc = "reference (unstretched) inner radius A",
     .default_text = "(give two of the three)",
     .rule_text = "0 < A < B < 1 m; two of inner_radius, outer_radius, wall_thickness (three: "
                  "B - A = t within 1e-9)"},
    {NUM("geometry.outer_radius", geometry.outer_radius, LEN), .hi = MAX_RADIUS,
     .flags = LO_OPEN | HI_OPEN | CUSTOM, .use = ALL, .example = "250 um",
     .doc = "reference outer radius B", .default_text = "(give two of the three)",
     .rule_text = "A < B < 1 m"},
    {NUM("geometry.wall_thickness", geometry.wall_thickness, LEN), .hi = MAX_RADIUS,
     .flags = LO_OPEN | HI_OPEN | CUSTOM | KEYF_NO_YAML, .use = ALL, .example = "100 um",
     .doc = "reference wall thickness B - A (always B - A exactly once resolved)",
     .default_text = "(give two of the three)", .rule_text = "0 < t < B"},
    {NUM("geometry.length", geometry.length, LEN), .hi = MAX_LENGTH, .flags = LO_OPEN | REQ,
     .use = ALL, .example = "30 mm", .doc = "unstretched active length L0"},

    {ENUM("material.hyperelastic.model", material.hyperelastic.model, hfdea_hyper_model_names_),
     .flags = REQ, .use = ALL, .example = "gent", .context = "material.hyperelastic.Jm=50",
     .doc = "strain energy of the silicone; its constants below"},
    /* ogden: a list into mu_p (hfdea_key_is_list), each item in this range */
    {NUM("material.hyperelastic.mu", material.hyperelastic.mu, PRESSURE), .hi = MAX_MODULUS,
     .flags = LO_OPEN | REQ, .when = WHEN_HYPER, .mask = H_NH | H_GENT | H_AB | H_OGDEN,
     .use = ALL, .example = "120 kPa",
     .doc = "initial shear modulus (neo-hookean, gent, arruda-boyce: exactly, W'(I1 = 3) = "
            "mu/2); ogden: the list [mu_1, ...] of the terms' moduli, mu0 = sum of mu_p",
     .rule_text = "0 < mu <= 10 GPa; ogden: 1 to 3 moduli, each 0 < mu_p <= 10 GPa"},
    {NUM("material.hyperelastic.C10", material.hyperelastic.C10, PRESSURE), .hi = MAX_MODULUS,
     .flags = LO_OPEN | REQ, .when = WHEN_HYPER, .mask = H_MR | H_YEOH, .use = ALL,
     .example = "70 kPa", .doc = "first constant (mooney-rivlin, yeoh); mu0 = 2 (C10 + C01)"},
    {NUM("material.hyperelastic.C01", material.hyperelastic.C01, PRESSURE), .hi = MAX_MODULUS,
     .flags = REQ, .when = WHEN_HYPER, .mask = H_MR, .use = ALL, .example = "20 kPa",
     .doc = "second Mooney-Rivlin constant"},
    {NUM("material.hyperelastic.C20", material.hyperelastic.C20, PRESSURE), .lo = -MAX_MODULUS,
     .hi = MAX_MODULUS, .when = WHEN_HYPER, .mask = H_YEOH, .use = ALL, .example = "-1 kPa",
     .doc = "second Yeoh constant"},
    {NUM("material.hyperelastic.C30", material.hyperelastic.C30, PRESSURE), .lo = -MAX_MODULUS,
     .hi = MAX_MODULUS, .when = WHEN_HYPER, .mask = H_YEOH, .use = ALL, .example = "0.5 kPa",
     .doc = "third Yeoh constant"},
    {NUM("material.hyperelastic.Jm", material.hyperelastic.Jm, PLAIN), .hi = MAX_JM,
     .flags = LO_OPEN | REQ, .when = WHEN_HYPER, .mask = H_GENT, .use = ALL, .example = "80",
     .context = "material.hyperelastic.model=gent",
     .doc = "Gent locking parameter: I1 - 3 < Jm"},
    {NUM("material.hyperelastic.locking_stretch", material.hyperelastic.locking_stretch, PLAIN),
     .lo = 1, .hi = MAX_LOCKING_STRETCH, .flags = LO_OPEN | REQ, .when = WHEN_HYPER,
     .mask = H_AB, .use = ALL, .example = "3",
     .context = "material.hyperelastic.model=arruda-boyce",
     .doc = "Arruda-Boyce chain locking stretch sqrt(N): the chains lock at sqrt(I1/3) = "
            "locking_stretch (exact inverse Langevin)"},
    {TERMS("material.hyperelastic.alpha", material.hyperelastic.alpha_p, PLAIN),
     .lo = -MAX_OGDEN_ALPHA, .hi = MAX_OGDEN_ALPHA, .flags = REQ, .when = WHEN_HYPER,
     .mask = H_OGDEN, .use = ALL, .example = "[2.5]", .context = "material.hyperelastic.model=ogden",
     .doc = "Ogden exponents, one per modulus of mu: W = sum 2 mu_p/alpha_p^2 (l1^alpha_p + "
            "l2^alpha_p + l3^alpha_p - 3) of the isochoric principal stretches",
     .rule_text = "as many as mu; each 0 < |alpha_p| <= 100"},
    {NUM("material.bulk_modulus", material.bulk_modulus, PRESSURE), .hi = MAX_BULK,
     .flags = LO_OPEN | CUSTOM, .use = {KEY_M_FEM, KEY_S_ALL}, .example = "200 MPa",
     .doc = "bulk modulus of the nearly incompressible wall (analytic is exactly "
            "incompressible)",
     .default_text = "1000 mu0"},
    {NUM("material.density", material.density, HFDEA_DIM_DENSITY), .def = DEF_DENSITY,
     .hi = MAX_DENSITY, .use = ALL, .example = "970 kg/m^3",
     .doc = "density of the wall: its weight and inertia (0: weightless, massless wall)"},
    {NUM("material.relative_permittivity", material.relative_permittivity, PLAIN), .lo = 1,
     .hi = MAX_PERMITTIVITY, .flags = REQ, .use = ALL, .example = "3.2",
     .doc = "relative permittivity of the wall; with material.dielectric_relaxation its "
            "instantaneous (high-frequency) value eps_inf"},
    {SPECIAL("material.viscoelastic", KEY_BRANCHES), .flags = KEYF_OFF,
     .use = {KEY_M_FEM, S_DYN}, .example = "[{shear_modulus: 20 kPa, relaxation_time: 0.5 s}]",
     .doc = "Maxwell branches {shear_modulus, relaxation_time} in parallel with the "
            "hyperelastic wall; an equilibrium is their relaxed state",
     .default_text = "[] (elastic)",
     .rule_text = "at most 8 branches; 0 < G <= 10 GPa, 0 < tau <= 1e9 s"},
    {SPECIAL("material.dielectric_relaxation", KEY_DEBYE), .flags = KEYF_OFF, .use = ALL,
     .example = "[{delta_permittivity: 1.2, relaxation_time: 1 ms}]",
     .doc = "Debye terms {delta_permittivity, relaxation_time} of the wall's permittivity, "
            "eps(w) = eps_inf + sum delta/(1 + i w tau) with relative_permittivity the "
            "instantaneous eps_inf; each term a relaxing polarization (an internal variable "
            "of the transient and small-signal DAE); an equilibrium (a static study, the "
            "analytic model) is relaxed: eps_s = eps_inf + sum delta (docs/dielectric-relaxation.md)",
     .default_text = "[] (an ideal dielectric)",
     .rule_text = "at most 8 terms; 0 < delta <= 1e5, 0 < tau <= 1e9 s; not with "
                  "electrodes.leakage_conductivity"},
    {NUM("material.breakdown_field", material.breakdown_field, HFDEA_DIM_FIELD),
     .hi = MAX_FIELD, .flags = KEYF_OFF, .use = {KEY_M_ALL, S_NOT_SMALL_SIGNAL},
     .example = "80 V/um",
     .doc = "a true field this high anywhere in the wall ends the run (dielectric "
            "breakdown); 0: never"},
    {BOOL("material.wall_damping", material.wall_damping), .def = 1,
     .use = {KEY_M_FEM, S_DYN}, .example = "false",
     .doc = "damp the wall's own microsecond vibration modes (Kelvin-Voigt and bulk "
            "viscosity; README)"},

    {ENUM("core.type", core.type, core_names_), .def = HFDEA_CORE_OPEN, .use = ALL,
     .example = "sealed",
     .doc = "open: traction-free bore; sealed: a liquid fills the bore and keeps its volume"},
    {NUM("core.liquid_density", core.liquid_density, HFDEA_DIM_DENSITY), .def = DEF_DENSITY,
     .hi = MAX_DENSITY, .flags = LO_OPEN, .when = WHEN_SEALED, .use = ALL,
     .example = "1520 kg/m^3", .context = "core.type=sealed",
     .doc = "density of the core liquid (its weight hangs on the bottom cap)"},
    {NUM("core.liquid_bulk_modulus", core.liquid_bulk_modulus, PRESSURE), .hi = MAX_BULK,
     .flags = KEYF_OFF, .when = WHEN_SEALED, .use = {KEY_M_FEM, KEY_S_ALL},
     .example = "2 GPa", .context = "core.type=sealed",
     .doc = "bulk modulus of the core liquid; 0: incompressible"},

    {ENUM("ends.top", ends.top, end_names_), .def = HFDEA_END_SLIDING, .flags = KEYF_OFF,
     .use = {KEY_M_AXI, KEY_S_ALL}, .example = "clamped",
     .doc = "radial condition at the clamp: sliding (free) or clamped (u_r = 0)"},
    {ENUM("ends.bottom", ends.bottom, end_names_), .def = HFDEA_END_SLIDING, .flags = KEYF_OFF,
     .use = {KEY_M_AXI, KEY_S_ALL}, .example = "clamped",
     .doc = "radial condition at the bottom cap that carries the weight"},

    {SPECIAL("electrodes.outer_coverage", KEY_COVERAGE), .flags = KEYF_OFF,
     .use = {KEY_M_AXI, KEY_S_ALL}, .example = "[0.1, 0.9]",
     .doc = "the part of the length the outer electrode covers, as fractions of L0 measured "
            "from the bottom end (Z = 0, where the weight hangs; the clamp is at Z = L0; each "
            "may be written in %)",
     .default_text = "[0, 1]", .rule_text = "0 <= c0 < c1 <= 1"},
    {NUM("electrodes.series_resistance", electrodes.series_resistance,
         HFDEA_DIM_RESISTANCE), .hi = MAX_RESISTANCE, .flags = KEYF_OFF,
     .use = {KEY_M_FEM, S_DYN}, .example = "10 Mohm",
     .doc = "resistance between the source and the electrodes (RC charging)"},
    {NUM("electrodes.leakage_conductivity", electrodes.leakage_conductivity,
         HFDEA_DIM_CONDUCTIVITY), .hi = MAX_CONDUCTIVITY, .flags = KEYF_OFF,
     .use = {KEY_M_FEM, S_DYN}, .example = "1e-12 S/m",
     .doc = "conductivity of the wall: the charge leaks through it"},
    {NUM("electrodes.core_conductivity", electrodes.core_conductivity,
         HFDEA_DIM_CONDUCTIVITY), .hi = MAX_CORE_CONDUCTIVITY, .flags = KEYF_OFF,
     .use = {KEY_M_AXI, S_DYN}, .example = "0.5 S/m",
     .doc = "conductivity of the ionic-liquid core as a conductor along the fiber: "
            "resistance per length 1/(sigma pi a^2) of the deformed bore; the inner "
            "electrode's potential then varies along z (an RC line, "
            "docs/resistive-electrodes.md); 0: an ideal conductor"},
    {NUM("electrodes.outer_sheet_resistance", electrodes.outer_sheet_resistance,
         HFDEA_DIM_RESISTANCE), .hi = MAX_RESISTANCE, .flags = KEYF_OFF,
     .use = {KEY_M_AXI, S_DYN}, .example = "10 kohm",
     .doc = "sheet resistance of the outer electrode (ohm per square): resistance per "
            "length R_s/(2 pi b) along the fiber; 0: an ideal conductor"},
    {ENUM("electrodes.feed", electrodes.feed, feed_names_), .def = HFDEA_FEED_TOP,
     .flags = KEYF_OFF, .use = {KEY_M_AXI, S_DYN}, .example = "both",
     .context = "electrodes.core_conductivity=0.5 S/m",
     .doc = "where the source connects to resistive electrodes: the top (clamped) end, the "
            "bottom (weight's) end or both",
     .rule_text = "bottom or both need a resistive electrode"},

    {NUM("load.hanging_mass", load.hanging_mass, HFDEA_DIM_MASS), .hi = MAX_MASS,
     .flags = CUSTOM, .when = WHEN_MASS, .use = ALL, .example = "1 g",
     .doc = "the weight hung from the bottom cap", .default_text = "(this or prestretch)",
     .rule_text = "0 <= m <= 100 kg, and the stretch it gives at 0 V at most 10 (checked by the "
                  "run: exit 3); give hanging_mass or prestretch"},
    {NUM("load.prestretch", load.prestretch, PLAIN), .lo = 1, .hi = HFDEA_MAX_PRESTRETCH,
     .flags = LO_OPEN | CUSTOM, .when = WHEN_PRESTRETCH, .use = ALL, .example = "1.1",
     .doc = "instead of the mass: the axial stretch lambda of the loaded 0 V state (hfdea "
            "solves for the mass); a stretch ratio, so 20 % prestretch is 1.2",
     .default_text = "(this or hanging_mass)"},
    {NUM("load.gravity", load.gravity, HFDEA_DIM_ACCELERATION), .def = DEF_GRAVITY,
     .hi = MAX_GRAVITY, .flags = LO_OPEN, .use = ALL, .example = "9.80665",
     .doc = "gravitational acceleration"},
    {NUM("load.mass_damping", load.mass_damping, HFDEA_DIM_DAMPING), .hi = MAX_DAMPING,
     .flags = KEYF_OFF, .use = {KEY_M_FEM, S_DYN}, .example = "0.01 N s/m",
     .doc = "linear drag on the hanging mass",
     .rule_text = "0 <= c <= 1e6 N s/m; 0 with fixed_length"},
    {BOOL("load.fixed_length", load.fixed_length), .use = ALL,
     .example = "true",
     .doc = "hold the loaded length instead of letting the weight move: the holding "
            "(blocked) force"},

    {ENUM("protocol.type", protocol.type, hfdea_protocol_names_), .def = HFDEA_PROTOCOL_STAIRCASE,
     .use = {KEY_M_ALL, S_LEVELS}, .value_use = protocol_use_, .value_why = protocol_why_,
     .example = "ramp",
     .context = "protocol.rate=100 V/s",
     .doc = "the source voltage: levels, a ramp, a sine, a CSV table (t, V), or levels of "
            "the inner electrode's charge (static: traces past the pull-in peak)"},
    {NUM("protocol.start", protocol.start, VOLT), .lo = -MAX_VOLTAGE, .hi = MAX_VOLTAGE,
     .flags = HI_OPEN, .when = WHEN_PROTOCOL, .mask = P_ST | P_RAMP,
     .use = {KEY_M_ALL, S_LEVELS}, .example = "250 V", .doc = "first level (or ramp start)"},
    {NUM("protocol.step", protocol.step, VOLT), .def = DEF_STEP, .hi = MAX_VOLTAGE,
     .flags = LO_OPEN, .when = WHEN_PROTOCOL, .mask = P_ST, .use = {KEY_M_ALL, S_LEVELS},
     .example = "500 V", .doc = "voltage between levels",
     .rule_text = "0 < step <= 1 MV; (max - start)/step whole within 1e-9"},
    {NUM("protocol.max", protocol.max, VOLT), .def = DEF_MAX, .lo = -MAX_VOLTAGE,
     .hi = MAX_VOLTAGE, .flags = CUSTOM, .when = WHEN_PROTOCOL, .mask = P_ST | P_RAMP | P_CHARGE,
     .use = {KEY_M_ALL, S_LEVELS}, .example = "1 kV",
     .doc = "last level, or the ramp's end; for charge, the last charge (a charge, required)",
     .default_text = "2 kV (charge: required)",
     .rule_text = "start < max <= 1 MV; charge: 0 < Q <= 1 C"},
    {NUM("protocol.dwell", protocol.dwell, TIME), .def = DEF_DWELL, .hi = MAX_TIME,
     .flags = LO_OPEN, .when = WHEN_PROTOCOL, .mask = P_ST, .use = {KEY_M_ALL, S_TIME_ONLY},
     .example = "2 s", .doc = "hold time of each level (a static level is held forever)"},
    {NUM("protocol.rise_time", protocol.rise_time, TIME), .def = DEF_RISE, .hi = MAX_TIME,
     .when = WHEN_PROTOCOL, .mask = P_ST, .use = {KEY_M_ALL, S_TIME_ONLY}, .example = "10 ms",
     .doc = "linear rise between levels; 0: a jump", .rule_text = "0 <= rise < dwell"},
    {BOOL("protocol.down", protocol.down), .when = WHEN_PROTOCOL, .mask = P_ST,
     .use = {KEY_M_ALL, S_LEVELS}, .example = "true",
     .doc = "also step back down to start"},
    {NUM("protocol.rate", protocol.rate, HFDEA_DIM_RATE), .hi = MAX_RATE,
     .flags = LO_OPEN | REQ, .when = WHEN_PROTOCOL, .mask = P_RAMP,
     .use = {KEY_M_ALL, S_TIME_ONLY}, .example = "100 V/s", .context = "protocol.type=ramp",
     .doc = "slope of the ramp"},
    {NUM("protocol.dc", protocol.dc, VOLT), .lo = -MAX_VOLTAGE, .hi = MAX_VOLTAGE,
     .when = WHEN_PROTOCOL, .mask = P_SINE, .use = {KEY_M_ALL, S_TIME_ONLY},
     .example = "500 V", .context = SINE_CTX, .doc = "offset of the sine"},
    {NUM("protocol.amplitude", protocol.amplitude, VOLT), .hi = MAX_VOLTAGE,
     .flags = LO_OPEN | REQ, .when = WHEN_PROTOCOL, .mask = P_SINE,
     .use = {KEY_M_ALL, S_TIME_ONLY}, .example = "200 V",
     .context = "protocol.type=sine;protocol.frequency=1 Hz",
     .doc = "amplitude of the sine: V = dc + amplitude sin(2 pi f t)"},
    {NUM("protocol.frequency", protocol.frequency, HFDEA_DIM_FREQUENCY), .hi = MAX_FREQUENCY,
     .flags = LO_OPEN | REQ, .when = WHEN_PROTOCOL, .mask = P_SINE,
     .use = {KEY_M_ALL, S_TIME_ONLY}, .example = "2 Hz",
     .context = "protocol.type=sine;protocol.amplitude=100 V", .doc = "frequency of the sine"},
    {INT("protocol.cycles", protocol.cycles), .def = DEF_SINE_CYCLES, .lo = 1,
     .hi = MAX_CYCLES, .when = WHEN_PROTOCOL, .mask = P_SINE, .use = {KEY_M_ALL, S_TIME_ONLY},
     .example = "5", .context = SINE_CTX, .doc = "number of sine periods"},
    {STR("protocol.file", KEY_PATH, protocol.table_file), .flags = REQ, .when = WHEN_PROTOCOL,
     .mask = P_TABLE, .use = {KEY_M_ALL, S_TIME_ONLY}, .example = "table.csv",
     .context = "protocol.type=table",
     .doc = "CSV table of the source voltage (columns t, V), linear in between",
     .rule_text = "an existing file, relative to the scenario's folder"},
    {INT("protocol.points", protocol.points), .def = DEF_CHARGE_POINTS, .lo = 2,
     .hi = MAX_CHARGE_POINTS, .when = WHEN_PROTOCOL, .mask = P_CHARGE,
     .use = {KEY_M_ALL, KEY_S_STATIC | KEY_S_SWEEP}, .example = "30",
     .context = "protocol.type=charge;protocol.max=50 nC;study=static",
     .doc = "charge levels from 0 to max"},

    {INT("mesh.radial_elements", mesh.radial_elements), .def = DEF_RADIAL, .lo = 1,
     .hi = MAX_RADIAL, .use = {KEY_M_FEM, KEY_S_ALL}, .example = "6",
     .doc = "quadratic elements through the wall"},
    {INT("mesh.axial_elements", mesh.axial_elements), .def = DEF_AXIAL, .lo = 1,
     .hi = MAX_AXIAL, .use = {KEY_M_AXI, KEY_S_ALL}, .example = "40",
     .doc = "quadratic elements along the length"},
    {INT("mesh.order", mesh.order), .def = MESH_ORDER, .lo = MESH_ORDER, .hi = MESH_ORDER,
     .use = {KEY_M_FEM, KEY_S_ALL}, .example = "2",
     .doc = "element order: Q2 displacement and potential, Q1 pressure"},
    {NUM("mesh.axial_grading", mesh.axial_grading, PLAIN), .def = 1, .hi = 1, .flags = LO_OPEN,
     .use = {KEY_M_AXI, KEY_S_ALL}, .example = "0.5",
     .doc = "size of the end elements relative to the middle ones; 1: uniform"},

    {NUM("solver.rtol", solver.rtol, HFDEA_DIM_FRACTION), .def = DEF_RTOL, .hi = MAX_RTOL,
     .flags = LO_OPEN, .use = {KEY_M_FEM, S_IDA}, .example = "1e-5",
     .doc = "relative tolerance of the time integrator (IDA); static solves always reach a "
            "residual of 1e-10"},
    {NUM("solver.atol", solver.atol, PLAIN), .def = DEF_ATOL, .hi = MAX_ATOL, .flags = LO_OPEN,
     .use = {KEY_M_FEM, S_IDA}, .example = "1e-8",
     .doc = "absolute tolerance of the time integrator, on the scaled unknowns"},
    {NUM("solver.max_step", solver.max_step, TIME), .hi = MAX_TIME, .flags = KEYF_OFF,
     .use = {KEY_M_FEM, S_IDA}, .example = "1 ms",
     .doc = "largest time step of the integrator; 0: no limit"},

    {STR("output.directory", KEY_STRING, output.directory), .flags = CUSTOM, .use = ALL,
     .example = "out/elsewhere",
     .doc = "where the outputs go (`run -o DIR` overrides it)",
     .default_text = "out/<name>",
     .rule_text = "non-empty; relative to the working directory, not to the file"},
    {NUM("output.history_interval", output.history_interval, TIME), .def = DEF_HISTORY,
     .hi = MAX_TIME, .flags = LO_OPEN | CUSTOM, .use = {KEY_M_ALL, S_TIME_ONLY},
     .example = "10 ms", .doc = "time between rows of history.csv",
     .default_text = "staircase dwell / 2500, ramp or table duration / 2500, sine period / "
                     "200, rounded down to 1, 2 or 5 x 10^k"},
    {SPECIAL("output.fields", KEY_FIELDS), .flags = KEYF_OFF | KEYF_IF,
     .use = {KEY_M_AXI, S_LEVELS}, .example = "[0.5 s, 1 s, end]",
     .doc = "VTK snapshots of the section: at the end, at the end of every level (steps), "
            "at times, or none (off)",
     .default_text = "[end]",
     .rule_text = "end | steps | none | [t..., end]; times need a transient study (a static "
                  "study's levels are voltages), steps a staircase (or a static study)"},
    {INT("output.revolve", output.revolve), .hi = HFDEA_MAX_REVOLVE, .flags = KEYF_OFF,
     .use = {KEY_M_AXI, S_LEVELS}, .example = "32",
     .doc = "also write each snapshot revolved about the axis in this many segments; 0: "
            "section only",
     .rule_text = "0 or 3..360; needs output.fields"},
    {BOOL("output.plots", output.plots), .def = 1, .use = ALL, .example = "false",
     .doc = "write plots/*.png"},
    {NUM("output.checkpoint_interval", output.checkpoint_interval, TIME), .hi = MAX_TIME,
     .flags = KEYF_OFF, .use = {KEY_M_ALL, KEY_S_TRANSIENT}, .example = "1 s",
     .doc = "write a resumable checkpoint this often (simulated time); 0: none"},
    {NUM("output.section_scale", output.section_scale, PLAIN), .def = DEF_SECTION_SCALE,
     .hi = MAX_SECTION_SCALE, .flags = LO_OPEN | KEYF_IF, .use = {KEY_M_AXI, S_LEVELS},
     .example = "1",
     .doc = "how many times the voltage-induced displacement is drawn in section.png (1: "
            "true positions; lowered where it would invert the drawn wall)",
     .rule_text = "0 < value <= 10000; needs output.plots true"},

    {STR("compare.file", KEY_PATH, compare_file), .flags = REQ, .when = WHEN_COMPARE,
     .use = {KEY_M_ALL, KEY_S_STATIC | KEY_S_TRANSIENT}, .example = "table.csv",
     .doc = "measured points (CSV) to score the run against and draw on its plots",
     .default_text = "(required in compare:)",
     .rule_text = "an existing file, relative to the scenario's folder"},

    {ENUM("frequency_response.method", frequency_response.method, fr_names_),
     .def = HFDEA_FR_SMALL_SIGNAL, .use = {KEY_M_ALL, KEY_S_FREQUENCY}, .example = "both",
     .context = FR_CTX,
     .doc = "linearize about the operating point, integrate cycle by cycle, or both"},
    {NUM("frequency_response.dc", frequency_response.dc, VOLT), .def = DEF_FR_DC,
     .lo = -MAX_VOLTAGE, .hi = MAX_VOLTAGE, .use = {KEY_M_ALL, KEY_S_FREQUENCY},
     .example = "500 V", .context = FR_CTX, .doc = "the bias voltage (operating point)"},
    {NUM("frequency_response.amplitude", frequency_response.amplitude, VOLT),
     .def = DEF_FR_AMPLITUDE, .hi = MAX_VOLTAGE, .flags = LO_OPEN,
     .use = {KEY_M_ALL, KEY_S_FREQUENCY}, .example = "20 V", .context = FR_CTX,
     .doc = "amplitude of the sine about dc"},
    {NUM("frequency_response.frequencies.from", frequency_response.f_from,
         HFDEA_DIM_FREQUENCY), .def = DEF_FR_FROM, .hi = MAX_FREQUENCY, .flags = LO_OPEN,
     .use = {KEY_M_ALL, KEY_S_FREQUENCY}, .example = "1 Hz", .context = FR_CTX,
     .doc = "lowest frequency", .rule_text = "0 < from < to <= 1 GHz"},
    {NUM("frequency_response.frequencies.to", frequency_response.f_to, HFDEA_DIM_FREQUENCY),
     .def = DEF_FR_TO, .hi = MAX_FREQUENCY, .flags = LO_OPEN,
     .use = {KEY_M_ALL, KEY_S_FREQUENCY}, .example = "100 Hz", .context = FR_CTX,
     .doc = "highest frequency"},
    {INT("frequency_response.frequencies.points", frequency_response.points),
     .def = DEF_FR_POINTS, .lo = 1, .hi = MAX_FR_POINTS, .use = {KEY_M_ALL, KEY_S_FREQUENCY},
     .example = "20", .context = FR_CTX, .doc = "number of frequencies"},
    {ENUM("frequency_response.frequencies.spacing", frequency_response.spacing,
          spacing_names_), .def = HFDEA_SPACING_LOG, .use = {KEY_M_ALL, KEY_S_FREQUENCY},
     .example = "linear", .context = FR_CTX, .doc = "spacing of the frequencies"},
    {INT("frequency_response.cycles", frequency_response.cycles), .def = DEF_FR_CYCLES,
     .lo = 1, .hi = MAX_CYCLES, .use = {KEY_M_ALL, KEY_S_TIME_DOMAIN}, .example = "10",
     .context = TD_CTX, .doc = "time-domain: at most this many cycles per frequency"},
    {NUM("frequency_response.tolerance", frequency_response.tolerance, HFDEA_DIM_FRACTION),
     .def = DEF_FR_TOLERANCE, .hi = MAX_FR_TOLERANCE, .flags = LO_OPEN,
     .use = {KEY_M_ALL, KEY_S_TIME_DOMAIN}, .example = "1e-3", .context = TD_CTX,
     .doc = "time-domain: periodic when the extrapolated cycle-to-cycle change is below "
            "this"},

    {STR("sweep.parameter", KEY_KEYNAME, sweep.parameter), .flags = CUSTOM, .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP}, .example = "geometry.outer_radius",
     .context = "study=sweep;sweep.values=[250 um, 300 um]",
     .doc = "one key to vary (with values), instead of grid, points or sample",
     .default_text = "(one of parameter + values, grid, points, sample)",
     .rule_text = "a numeric key (or one number of a list key, e.g. "
                  "electrodes.outer_coverage[1]) the model and inner study use"},
    {SPECIAL("sweep.values", KEY_VALUES), .flags = CUSTOM, .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP}, .example = "[150 um, 160 um]",
     .context = "study=sweep;sweep.parameter=geometry.inner_radius",
     .doc = "the values of parameter, in its dimension", .default_text = "(with parameter)",
     .rule_text = "1..100000 values; each must give a valid scenario"},
    {SPECIAL("sweep.grid", KEY_GRID), .flags = CUSTOM, .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP},
     .example = "{geometry.outer_radius: [200 um, 300 um], load.prestretch: [1.1, 1.2]}",
     .context = "study=sweep", .doc = "the cartesian product of each key's values (the first "
                                      "key varies slowest, the last fastest)",
     .default_text = "(one of parameter + values, grid, points, sample)",
     .rule_text = "1..8 sweepable keys, each with a list of values; at most 100000 points, each "
                  "a valid scenario"},
    {SPECIAL("sweep.points", KEY_POINTS), .flags = CUSTOM, .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP},
     .example = "[{geometry.outer_radius: 200 um, load.prestretch: 1.1}, "
                "{geometry.outer_radius: 300 um, load.prestretch: 1.3}]",
     .context = "study=sweep", .doc = "an explicit list of points, each a map key -> value",
     .default_text = "(one of parameter + values, grid, points, sample)",
     .rule_text = "1..100000 maps of the same 1..8 keys"},
    {SPECIAL("sweep.sample", KEY_SAMPLE), .flags = CUSTOM, .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP},
     .example = "{n: 20, seed: 1, geometry.inner_radius: {min: 50 um, max: 200 um, log: true}}",
     .context = "study=sweep",
     .doc = "n points of a Latin hypercube over each key's [min, max] (log: true spaces a "
            "key logarithmically), the same points for the same seed",
     .default_text = "(one of parameter + values, grid, points, sample)",
     .rule_text = "n 1..100000, seed 0..1e9 (default 0); per key min < max (log: 0 < min); "
                  "real-valued keys only"},
    {STR("sweep.hold", KEY_KEYNAME, sweep.hold), .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP}, .example = "geometry.wall_thickness",
     .context = SWEEP_CTX,
     .doc = "sweeping one radius or the wall, keep this other one fixed (by default the "
            "outer radius stays, or for the wall the inner radius; required when the file "
            "gives the other one instead, which the default would change)",
     .default_text = "\"\"",
     .rule_text = "another of inner_radius, outer_radius, wall_thickness, not swept itself"},
    {ENUM("sweep.inner_study", sweep.inner_study, hfdea_study_names_), .def = HFDEA_STUDY_STATIC,
     .when = WHEN_SWEEP, .use = {KEY_M_ALL, KEY_S_SWEEP}, .value_use = inner_use_,
     .value_why = study_why_,
     .example = "transient", .context = SWEEP_CTX, .doc = "the study run at every point",
     .rule_text = "static | transient"},
    {NUM("sweep.pullin_tolerance", sweep.pullin_tolerance, HFDEA_DIM_FRACTION),
     .def = DEF_PULLIN_TOL, .lo = MIN_PULLIN_TOL, .hi = MAX_PULLIN_TOL, .flags = KEYF_IF,
     .when = WHEN_SWEEP, .use = {KEY_M_ALL, KEY_S_SWEEP}, .example = "1e-5",
     .context = SWEEP_CTX, .rule_text = "1e-9 <= value <= 0.1; needs sweep.inner_study static",
     .doc = "relative tolerance of each point's pull-in voltage, the peak of V along the "
            "equilibrium path, located by charge control (a static inner study; a transient "
            "one records the pull-in without locating it)"},
    {SPECIAL("sweep.report_at", KEY_VOLTAGES), .when = WHEN_SWEEP,
     .use = {KEY_M_ALL, KEY_S_SWEEP}, .example = "[1 kV, 2 kV]",
     .context = SWEEP_CTX,
     .doc = "voltages at which points.csv gives every point's design quantities (besides "
            "its top level)", .default_text = "[]",
     .rule_text = "0..16 distinct levels of a staircase protocol"},
    {SPECIAL("sweep.map", KEY_COLUMNS), .when = WHEN_SWEEP, .use = {KEY_M_ALL, KEY_S_SWEEP},
     .example = "[pullin_voltage_V, axial_strain_top]", .context = SWEEP_CTX,
     .doc = "points.csv columns to draw over the swept keys: a map over a grid of two keys, "
            "lines over one key", .default_text = "[pullin_voltage_V]",
     .rule_text = "1..8 numeric columns of points.csv"},

    {SPECIAL("calibrate.parameters", KEY_INVERSE), .flags = REQ, .when = WHEN_CALIBRATE,
     .use = {KEY_M_ALL, KEY_S_CALIBRATE},
     .example = "[{key: material.hyperelastic.C10, min: 10 kPa, max: 500 kPa, log: true}]",
     .context = "study=calibrate;calibrate.data=" CAL_DATA,
     .doc = "the numeric keys to fit, each with its bounds in its own unit (log: search "
            "ln of the value); each starts from the scenario's own value",
     .default_text = "(required in calibrate:)",
     .rule_text = "1..8 items {key, min, max[, log]}; min < value < max (min > 0 with log); "
                  "a numeric key the model and inner study use"},
    {SPECIAL("calibrate.data", KEY_INVERSE), .flags = REQ, .when = WHEN_CALIBRATE,
     .use = {KEY_M_ALL, KEY_S_CALIBRATE}, .example = "[{file: table.csv, weight: 2}]",
     .context = "study=calibrate;calibrate.parameters=" CAL_PARAMS,
     .doc = "measured CSV files (units in the header, sigma_ columns optional), each with "
            "`set:` overrides of its own scenario (a voltage abscissa is compared with "
            "steady.csv, a time with history.csv)",
     .default_text = "(required in calibrate:)",
     .rule_text = "1..8 items {file[, set: {key: value, ...}][, weight]}; at most 6 keys in "
                  "set; weight > 0"},
    {ENUM("calibrate.inner_study", inverse.inner_study, hfdea_study_names_),
     .def = HFDEA_STUDY_STATIC, .when = WHEN_CALIBRATE, .use = {KEY_M_ALL, KEY_S_CALIBRATE},
     .value_use = calibrate_inner_use_, .value_why = study_why_, .example = "transient",
     .context = CAL_CTX ";model=long-fiber",
     .doc = "the study every evaluation runs (a file's set: may change it)",
     .rule_text = "static | transient"},
    {INT("calibrate.multistart", inverse.multistart), .def = 1, .lo = 1, .hi = MAX_STARTS,
     .when = WHEN_CALIBRATE, .use = {KEY_M_ALL, KEY_S_CALIBRATE}, .example = "4",
     .context = CAL_CTX,
     .doc = "fits from this many starts: the scenario's values, then quasi-random points of "
            "the bounds; the best is kept"},
    {INT("calibrate.max_iterations", inverse.max_iterations), .def = DEF_LM_ITERATIONS,
     .lo = 1, .hi = MAX_LM_ITERATIONS, .when = WHEN_CALIBRATE,
     .use = {KEY_M_ALL, KEY_S_CALIBRATE}, .example = "20", .context = CAL_CTX,
     .doc = "Levenberg-Marquardt iterations (Jacobians) per start"},
    {NUM("calibrate.fd_step", inverse.fd_step, PLAIN), .def = DEF_FD_STEP, .hi = MAX_FD_STEP,
     .flags = LO_OPEN, .when = WHEN_CALIBRATE, .use = {KEY_M_ALL, KEY_S_CALIBRATE},
     .example = "1e-5", .context = CAL_CTX,
     .doc = "forward-difference step of the Jacobian, relative, in the search coordinate "
            "(raise it above the model's own noise: transient runs)"},

    {SPECIAL("optimize.objective", KEY_INVERSE), .flags = REQ, .when = WHEN_OPTIMIZE,
     .use = {KEY_M_ALL, KEY_S_OPTIMIZE},
     .example = "{quantity: thickness_strain, at: 1 kV, goal: minimize}",
     .context = "study=optimize;optimize.parameters=" OPT_PARAMS,
     .doc = "the design quantity to maximize or minimize, at a voltage level (else the top "
            "level); `hfdea keys` lists the quantities under optimize",
     .default_text = "(required in optimize:)",
     .rule_text = "{quantity, goal: maximize | minimize[, at]}"},
    {SPECIAL("optimize.parameters", KEY_INVERSE), .flags = REQ, .when = WHEN_OPTIMIZE,
     .use = {KEY_M_ALL, KEY_S_OPTIMIZE},
     .example = "[{key: geometry.wall_thickness, min: 40 um, max: 120 um}]",
     .context = "study=optimize;optimize.objective=" OPT_OBJECTIVE,
     .doc = "the design keys, each with its bounds (log: search ln of the value); the search "
            "starts from the scenario's own values",
     .default_text = "(required in optimize:)",
     .rule_text = "1..8 items {key, min, max[, log]}; min <= value <= max"},
    {SPECIAL("optimize.constraints", KEY_INVERSE), .when = WHEN_OPTIMIZE,
     .use = {KEY_M_ALL, KEY_S_OPTIMIZE},
     .example = "[{quantity: max_field_V_m, max: 60 V/um}]", .context = OPT_CTX,
     .doc = "design quantities held within limits (in their own units)", .default_text = "[]",
     .rule_text = "at most 8 items {quantity[, at], min and/or max}"},
    {ENUM("optimize.inner_study", inverse.inner_study, hfdea_study_names_),
     .def = HFDEA_STUDY_STATIC, .when = WHEN_OPTIMIZE, .use = {KEY_M_ALL, KEY_S_OPTIMIZE},
     .value_use = optimize_inner_use_, .value_why = study_why_, .example = "transient",
     .context = OPT_CTX ";model=long-fiber",
     .doc = "the study every evaluation runs", .rule_text = "static | transient"},
    {NUM("optimize.tolerance", inverse.tolerance, HFDEA_DIM_FRACTION),
     .def = DEF_OPT_TOLERANCE, .hi = MAX_OPT_TOLERANCE, .flags = LO_OPEN,
     .when = WHEN_OPTIMIZE, .use = {KEY_M_ALL, KEY_S_OPTIMIZE}, .example = "1e-4",
     .context = OPT_CTX,
     .doc = "the search stops when its poll step is below this fraction of every box"},
    {INT("optimize.max_evaluations", inverse.max_evaluations), .def = DEF_OPT_EVALUATIONS,
     .lo = 1, .hi = MAX_OPT_EVALUATIONS, .when = WHEN_OPTIMIZE,
     .use = {KEY_M_ALL, KEY_S_OPTIMIZE}, .example = "200", .context = OPT_CTX,
     .doc = "at most this many runs of the inner study"},

    {SPECIAL("expect", KEY_EXPECT), .use = ALL,
     .example = "[{quantity: steady.axial_strain, at: 2 kV, value: 0.015, rel_tol: 0.02}]",
     .doc = "values and trends `hfdea check` compares (README): each item is quantity "
            "(steady./history./sweep.<column> or summary.<key>), at (a voltage, or a time "
            "for history), then value with rel_tol (a fraction) and/or abs_tol (in the "
            "quantity's unit, from its name: blocked_force_N in N; no % unless "
            "dimensionless), or trend: increasing/decreasing",
     .default_text = "[]",
     .rule_text = "at most 64 items"},
};
enum { N_KEYS = (int)(sizeof keys_ / sizeof keys_[0]) };

static const char *const sections_[] = {
    "", "geometry", "material", "material.hyperelastic", "core", "ends", "electrodes",
    "load", "protocol", "mesh", "solver", "output", "compare", "frequency_response",
    "frequency_response.frequencies", "sweep", "calibrate", "optimize"};
enum { N_SECTIONS = (int)(sizeof sections_ / sizeof sections_[0]) };

int hfdea_key_count(void) { return N_KEYS; }
void hfdea_key_parent(const char *path, char *out, size_t size) {
  const char *dot = strrchr(path, '.');
  size_t n = dot ? (size_t)(dot - path) : 0;
  if (n >= size) n = size - 1;
  memcpy(out, path, n);
  out[n] = '\0';
}

const char *hfdea_key_last_part(const char *path) {
  const char *dot = strrchr(path, '.');
  return dot ? dot + 1 : path;
}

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

const char *const *hfdea_model_names(void) { return hfdea_model_names_; }
const char *const *hfdea_study_names(void) { return hfdea_study_names_; }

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
    case WHEN_CALIBRATE: return s->study == HFDEA_STUDY_CALIBRATE || s->inverse.has_calibrate;
    case WHEN_OPTIMIZE: return s->study == HFDEA_STUDY_OPTIMIZE || s->inverse.has_optimize;
  }
  return 0;
}

int hfdea_key_is_list(const hfdea_scenario *s, int i) {
  if (keys_[i].kind == KEY_TERMS) return 1;
  return s->material.hyperelastic.model == HFDEA_HYPER_OGDEN &&
         keys_[i].offset == OFF(material.hyperelastic.mu);
}

double *hfdea_key_terms(hfdea_scenario *s, int i) {
  hfdea_hyperelastic *h = &s->material.hyperelastic;
  return keys_[i].kind == KEY_TERMS ? h->alpha_p : h->mu_p;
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
      mask_names(k->mask, hfdea_hyper_model_names_, list, sizeof list);
      snprintf(buf, size, "not a constant of model %s (found %s; used only by %s: remove it or "
               "--unset %s)", hfdea_hyper_model_names_[s->material.hyperelastic.model],
               strrchr(k->path, '.') + 1, list, k->path);
      return;
    case WHEN_PROTOCOL:
      mask_names(k->mask, hfdea_protocol_names_, list, sizeof list);
      snprintf(buf, size, "not used by protocol type %s (found %s; used only by type %s: "
               "remove it or --unset %s)", hfdea_protocol_names_[s->protocol.type],
               strrchr(k->path, '.') + 1, list, k->path);
      return;
    case WHEN_SEALED:
      snprintf(buf, size, "only meaningful for a sealed core (found core.type open; expected "
               "core.type: sealed)");
      return;
    case WHEN_MASS: /* given with a prestretch, or swept while the file gives one */
      snprintf(buf, size, "not used with load.prestretch, which replaces the hanging mass "
               "(found load.prestretch; expected one of load.hanging_mass and "
               "load.prestretch: to use the mass, --unset load.prestretch)");
      return;
    case WHEN_PRESTRETCH: /* swept while the scenario gives a hanging mass */
      snprintf(buf, size, "used only in place of load.hanging_mass (found load.hanging_mass "
               "and no load.prestretch; expected a prestretch instead of the mass: "
               "--unset load.hanging_mass --set load.prestretch=1.2)");
      return;
    default:
      snprintf(buf, size, "not meaningful here");
      return;
  }
}

void hfdea_key_when_text(int i, char *buf, size_t size) {
  const key_info *k = &keys_[i];
  char list[128];
  buf[0] = '\0';
  switch (k->when) {
    case WHEN_HYPER:
      mask_names(k->mask, hfdea_hyper_model_names_, list, sizeof list);
      snprintf(buf, size, "Hyperelastic model %s only. ", list);
      return;
    case WHEN_PROTOCOL:
      mask_names(k->mask, hfdea_protocol_names_, list, sizeof list);
      snprintf(buf, size, "Protocol %s only. ", list);
      return;
    case WHEN_SEALED: snprintf(buf, size, "Sealed core only. "); return;
    case WHEN_SWEEP: snprintf(buf, size, "In `sweep:`. "); return;
    case WHEN_COMPARE: snprintf(buf, size, "In `compare:`. "); return;
    case WHEN_CALIBRATE: snprintf(buf, size, "In `calibrate:`. "); return;
    case WHEN_OPTIMIZE: snprintf(buf, size, "In `optimize:`. "); return;
    default: return;
  }
}

double *hfdea_key_number(hfdea_scenario *s, int i) {
  return (double *)(void *)((char *)s + keys_[i].offset);
}
int *hfdea_key_int(hfdea_scenario *s, int i) {
  return (int *)(void *)((char *)s + keys_[i].offset);
}
char *hfdea_key_string(hfdea_scenario *s, int i) { return (char *)s + keys_[i].offset; }

