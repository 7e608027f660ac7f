/* One way to run many independent points: a list of point indices in, one
 * result (status and opaque bytes) per point out, in point order, whether
 * the points ran here one after the other, in a pool of worker processes on
 * this machine, or on the ranks of an MPI job.  The sweep study uses it; the
 * calibration study (finite-difference Jacobians) and the Python interface
 * are meant to.
 *
 * Why processes and not threads: the library's error trace is one per
 * process and PLplot is not thread-safe, so a point is only safe alone in
 * its process.  A pool worker is a fork() of the caller: it inherits the
 * caller's state (the scenario, the context), runs the points it is sent,
 * and sends each result back as bytes over a socket, as an MPI rank does to
 * rank 0 (study/distribute.h).  The caller's `run` function is the same in
 * every mode, so the results are the same bytes in every mode: a study that
 * builds its outputs from them writes the same files however it ran.
 *
 * Every point runs, also after a failed one: a failed point is a result too
 * (status < 0 with its message); the caller decides what failures mean.
 * A worker that dies (a crash, a kill) fails its point with a message
 * saying so; its other points go to the workers left, and when none is left
 * the points not run are failed.
 *
 * Stopping: a plan may carry a stop check (the caller's cancel flag, its
 * progress callback's answer), asked before each point is started and, in
 * the pool, at least every HFDEA_POINTS_STOP_POLL_MS while points run.
 * Once it says stop, no point is started again and the pool's busy workers
 * are killed (a point may run for minutes; the caller asked to stop now):
 * the points not finished fail with HFDEA_ERR_CANCELLED.  A killed point
 * leaves its folder unfinished, which --resume runs again.  Under MPI the
 * check is not asked (every rank must run its share).
 *
 * Modes, by precedence: an MPI job of more than one rank (each rank one
 * process: `jobs` is not used), else `jobs` > 1 workers, else this process
 * alone.  Under MPI the results are on rank 0 only. */
#ifndef HFDEA_STUDY_POINTS_H
#define HFDEA_STUDY_POINTS_H

#include <stddef.h>

#include "study/distribute.h"

/* Called on the process that gathers (rank 0) as each result arrives, in
 * the order they finish (serial: point order), e.g. for progress lines.
 *   ctx    in  the plan's ctx
 *   index  in  the point
 *   r      in  its result (data owned by the results array) */
typedef void (*hfdea_point_done_fn)(void *ctx, int index, const hfdea_point_result *r);

/* Asked whether to stop (nonzero: stop); ctx is the plan's. */
typedef int (*hfdea_points_stop_fn)(void *ctx);

enum { HFDEA_POINTS_STOP_POLL_MS = 100 }; /* ms between stop checks in the pool */

typedef struct hfdea_points_plan {
  int n;                    /* points 0 .. n - 1                                */
  hfdea_point_fn run;       /* runs one point (study/distribute.h)              */
  void *ctx;                /* passed to run and done; a worker gets a copy of
                               the caller's memory as it was at the fork        */
  int jobs;                 /* worker processes on this machine (<= 1: none)    */
  hfdea_point_done_fn done; /* NULL, or called per arrived result              */
  hfdea_points_stop_fn stop; /* NULL, or asked whether to stop (above)          */
} hfdea_points_plan;

/* Run every point of the plan and gather the results.
 *   p        in   the plan
 *   results  out  p->n entries (hfdea_point_results_free): on the gathering
 *                 process every point (ran = 1); on other MPI ranks none
 * Returns HFDEA_OK (whatever the points' statuses), HFDEA_ERR_MEMORY, or
 * HFDEA_ERR_INTERNAL / HFDEA_ERR_IO when the workers could not be started
 * or the communication failed. */
int hfdea_points_run(const hfdea_points_plan *p, hfdea_point_result *results);

/* The number of processors online (>= 1): the default of --jobs. */
int hfdea_points_default_jobs(void);

#endif /* HFDEA_STUDY_POINTS_H */
