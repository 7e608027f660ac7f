/* The names of a run directory: every file and folder a run writes, and the
 * columns of its tables (each name carries its unit: voltage_V, time_s,
 * clamp_force_N; a strain is a fraction), named once here because the
 * studies that write them, the plots and checks that read them back and the
 * run directory's manifest must agree on them.
 * The exit codes are the other half of the output contract; they live with
 * the statuses (include/hfdea/status.h, hfdea_exit_code). */
#ifndef HFDEA_OUTPUT_SCHEMA_H
#define HFDEA_OUTPUT_SCHEMA_H

/* Tables (CSV, header row, C locale). */
#define HFDEA_FILE_HISTORY "history.csv" /* transient: one row per output time  */
#define HFDEA_FILE_STEADY "steady.csv"   /* one row per level / end of a dwell   */
#define HFDEA_FILE_BODE "bode.csv"       /* frequency response                   */
#define HFDEA_FILE_SWEEP "sweep.csv"     /* a sweep's gathered steady rows       */
#define HFDEA_FILE_POINTS "points.csv"   /* a sweep: one row per point, its outcome
                                            and design quantities               */
#define HFDEA_FILE_POINT "point.csv"     /* inside a point's folder: its status
                                            and located pull-in (one row)       */

/* Columns that are read back by name (plots, step responses, checks,
 * comparisons with measured data, settling). */
#define HFDEA_COL_TIME "time_s"
#define HFDEA_COL_VOLTAGE "voltage_V"
#define HFDEA_COL_AXIAL_STRAIN "axial_strain"
#define HFDEA_COL_INNER_RADIAL_STRAIN "inner_radial_strain"
#define HFDEA_COL_OUTER_RADIAL_STRAIN "outer_radial_strain"
#define HFDEA_COL_THICKNESS_STRAIN "thickness_strain"
#define HFDEA_COL_SETTLING_MEASURE "settling_measure"
/* The four strains, in the order every table and plot shows them. */
#define HFDEA_STRAIN_COLUMN_NAMES                                              \
  HFDEA_COL_AXIAL_STRAIN, HFDEA_COL_INNER_RADIAL_STRAIN, HFDEA_COL_OUTER_RADIAL_STRAIN, \
      HFDEA_COL_THICKNESS_STRAIN

/* steady.csv: the contract's 16 columns, then settling_measure and settled
 * (src/study/settle.h; a static level is an equilibrium: 0 and 1). */
enum { HFDEA_STEADY_COLUMNS = 18, HFDEA_STEADY_SETTLED = 17 };
#define HFDEA_STEADY_COLUMN_NAMES                                                  \
  HFDEA_COL_VOLTAGE, HFDEA_STRAIN_COLUMN_NAMES, "length_m", "charge_C", "capacitance_F",  \
      "inner_charge_density_C_m2", "outer_charge_density_C_m2", "max_field_V_m",           \
      "clamp_force_N", "hold_force_N", "blocked_force_N", "lumen_pressure_Pa",             \
      "newton_iterations", HFDEA_COL_SETTLING_MEASURE, "settled"

/* history.csv: one row per output time. */
#define HFDEA_HISTORY_COLUMN_NAMES                                                       \
  HFDEA_COL_TIME, "voltage_source_V", "voltage_electrode_V", HFDEA_STRAIN_COLUMN_NAMES,  \
      "length_m", "mass_velocity_m_s", "charge_C", "current_A", "capacitance_F",         \
      "max_field_V_m", "clamp_force_N", "hold_force_N", "lumen_pressure_Pa"
/* ... and with resistive electrodes (electrodes.core_conductivity or
 * outer_sheet_resistance) one more: the electrode voltage at the far end */
#define HFDEA_COL_FAR_VOLTAGE "voltage_far_end_V"

/* bode.csv: one row per frequency, method and harmonic. */
#define HFDEA_BODE_COLUMN_NAMES                                                           \
  "frequency_Hz", "method", "harmonic", "amplitude_axial_strain", "phase_deg",            \
      "amplitude_inner_radial_strain", "phase_inner_radial_deg",                          \
      "amplitude_outer_radial_strain", "phase_outer_radial_deg", "amplitude_charge_C",    \
      "phase_charge_deg", "amplitude_hold_force_N", "phase_hold_force_deg",               \
      "amplitude_current_A", "phase_current_deg", "admittance_S", "distortion", "cycles", \
      "converged"

/* The run's report (JSON). */
#define HFDEA_FILE_SUMMARY "summary.json"

/* The "type" of an event in summary.json's "events" (what stopped a run). */
#define HFDEA_EVENT_INSTABILITY "electromechanical_instability" /* pull-in: static, or
                                                        a transient's rate-dependent one  */
#define HFDEA_EVENT_BREAKDOWN "dielectric_breakdown"  /* the breakdown field reached    */
#define HFDEA_EVENT_PHYSICAL "physical_event"         /* a stall of a stable wall, an
                                                         element inverted               */
#define HFDEA_EVENT_SOLVER "solver_failure"           /* the solver failed              */
#define HFDEA_EVENT_CANCELLED "cancelled"             /* the caller stopped the run
                                                         (include/hfdea/study.h: cancel) */

/* Transient restart state (src/study_io/checkpoint.h). */
#define HFDEA_FILE_CHECKPOINT "checkpoint"

/* VTK snapshots: fields/NNNN.vtu (and NNNN-3d.vtu) and their collections. */
#define HFDEA_DIR_FIELDS "fields"
#define HFDEA_FILE_FIELDS_PVD "fields.pvd"
#define HFDEA_FILE_FIELDS_3D_PVD "fields-3d.pvd"
#define HFDEA_FIELD_FORMAT "%04d.vtu"       /* snapshot k, inside fields/ */
#define HFDEA_FIELD_3D_FORMAT "%04d-3d.vtu" /* its revolved twin          */

/* PNG figures, inside plots/ (src/study_io/plots.c: hfdea_study_plot_begin). */
#define HFDEA_DIR_PLOTS "plots"
#define HFDEA_PLOT_BODE "bode.png"                   /* frequency response            */
#define HFDEA_PLOT_LOSS "loss.png"                   /* its storage, loss and lag     */
#define HFDEA_PLOT_STEP_RESPONSE "step_response.png" /* transient staircase: creep    */
#define HFDEA_PLOT_HYSTERESIS "hysteresis.png"       /* transient: strain-voltage loop */
#define HFDEA_PLOT_STRAIN_VOLTAGE "strain_voltage.png" /* steady strains (Fig. 4/5)     */
#define HFDEA_PLOT_CHARGE_DENSITY "charge_density.png" /* inner vs outer (Fig. 7)       */
#define HFDEA_PLOT_FORCE_VOLTAGE "force_voltage.png"   /* held length: the forces       */
#define HFDEA_PLOT_STRAIN_HISTORY "strain_history.png" /* transient: strains and V(t)   */
#define HFDEA_PLOT_SECTION "section.png"               /* the deformed section (Fig. 6) */
#define HFDEA_PLOT_SWEEP "sweep.png"                   /* top-level strains (Fig. 8)    */
#define HFDEA_PLOT_SWEEP_LEVELS "sweep_levels.png"     /* axial strain per level        */
#define HFDEA_PLOT_FORCE_STROKE "force_stroke.png"     /* hanging-mass sweep            */

/* A sweep's figures of a points.csv column (sweep.map), inside plots/: the
 * map over a grid of two keys, the line over one key. */
#define HFDEA_PLOT_SWEEP_MAP_FORMAT "map_%s.png"
#define HFDEA_PLOT_SWEEP_LINE_FORMAT "sweep_%s.png"

/* study calibrate: the residual of every measured point, the scenario with
 * the fitted values, and per measured file i + 1 the folder of its runs (the
 * fitted run when the study ends) and its plot of measured vs fitted. */
#define HFDEA_FILE_RESIDUALS "residuals.csv"
#define HFDEA_FILE_CALIBRATED "calibrated.yaml"
#define HFDEA_CALIBRATE_DATA_FORMAT "data-%d"
#define HFDEA_PLOT_CALIBRATION_FORMAT "calibration-%d.png"

/* study optimize: the accepted points of the search, the scenario at the
 * optimum, the folder of its runs (the optimum's when it ends), and the
 * objective's history. */
#define HFDEA_FILE_OPTIMIZE_PATH "path.csv"
#define HFDEA_FILE_OPTIMIZED "optimized.yaml"
#define HFDEA_OPTIMUM_DIR "optimum"
#define HFDEA_PLOT_OBJECTIVE "objective.png"

/* Folder of sweep point i + 1, a run directory of its own. */
#define HFDEA_SWEEP_POINT_FORMAT "sweep-%03d"

/* What the run wrote (src/output/rundir.h). */
#define HFDEA_FILE_MANIFEST ".hfdea-manifest"

/* A file written whole goes to NAME + this suffix first, then is renamed
 * onto NAME; a table's header goes through NAME.tmp the same way, so a run
 * leaves at most NAME.tmp and NAME.tmp.tmp behind when it is killed. */
#define HFDEA_TEMP_SUFFIX ".tmp"

#endif /* HFDEA_OUTPUT_SCHEMA_H */
