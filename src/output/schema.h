/* The names of a run directory: every file and folder a run writes, named
 * once here because the studies that write them, the plots and checks that
 * read them back and the run directory's manifest must agree on them.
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

/* The run's report (JSON). */
#define HFDEA_FILE_SUMMARY "summary.json"

/* Transient restart state (src/study/checkpoint.h). */
#define HFDEA_FILE_CHECKPOINT "checkpoint"

/* VTK snapshots: fields/NNNN.vtu (and NNNN-3d.vtu) and their collections. */
#define HFDEA_DIR_FIELDS "fields"
#define HFDEA_FILE_FIELDS_PVD "fields.pvd"
#define HFDEA_FILE_FIELDS_3D_PVD "fields-3d.pvd"
#define HFDEA_FIELD_FORMAT "%04d.vtu"       /* snapshot k, inside fields/ */
#define HFDEA_FIELD_3D_FORMAT "%04d-3d.vtu" /* its revolved twin          */

/* PNG figures, inside plots/ (src/study/plots.c: hfdea_study_plot_begin). */
#define HFDEA_DIR_PLOTS "plots"
#define HFDEA_PLOT_BODE "bode.png"                   /* frequency response            */
#define HFDEA_PLOT_LOSS "loss.png"                   /* its storage, loss and lag     */
#define HFDEA_PLOT_STEP_RESPONSE "step_response.png" /* transient staircase: creep    */
#define HFDEA_PLOT_HYSTERESIS "hysteresis.png"       /* transient: strain-voltage loop */

/* A sweep's figures of a points.csv column (sweep.map), inside plots/: the
 * map over a grid of two keys, the line over one key. */
#define HFDEA_PLOT_SWEEP_MAP_FORMAT "map_%s.png"
#define HFDEA_PLOT_SWEEP_LINE_FORMAT "sweep_%s.png"

/* Folder of sweep point i + 1, a run directory of its own. */
#define HFDEA_SWEEP_POINT_FORMAT "sweep-%03d"

/* What the run wrote (src/output/rundir.h). */
#define HFDEA_FILE_MANIFEST ".hfdea-manifest"

/* A file written whole goes to NAME + this suffix first, then is renamed
 * onto NAME; a table's header goes through NAME.tmp the same way, so a run
 * leaves at most NAME.tmp and NAME.tmp.tmp behind when it is killed. */
#define HFDEA_TEMP_SUFFIX ".tmp"

#endif /* HFDEA_OUTPUT_SCHEMA_H */
