/* Independent points of a study (sweep values, frequencies) distributed over
 * MPI ranks, results gathered on rank 0.
 *
 * Started by mpirun with N > 1 ranks (and built with HFDEA_MPI), rank r runs
 * points r, r + N, r + 2N, ... and sends each result, as opaque bytes, to
 * rank 0, which then holds the results of all points in point order and is
 * the only rank that writes the study's gathered outputs.  Without MPI, or
 * started without mpirun, the process is rank 0 of 1 and runs every point in
 * order: the serial path is the same code with one rank.
 *
 * MPI is the caller's: the library never calls MPI_Init or MPI_Finalize.
 * When the calling program has initialized MPI (the hfdea command does so
 * when a launcher started it, src/cli/parallel.c), points are shared over
 * MPI_COMM_WORLD; otherwise the process is rank 0 of 1. */
#ifndef HFDEA_DISTRIBUTE_H
#define HFDEA_DISTRIBUTE_H

#include <stddef.h>

/* The result of one point. */
typedef struct hfdea_point_result {
  int ran;          /* 1 if the point was run (by some rank)                    */
  int status;       /* the point's return code (HFDEA_OK, < 0 error, > 0 event) */
  int rank;         /* the rank that ran it                                     */
  void *data;       /* result bytes (malloc; owned by the result array) or NULL */
  size_t size;      /* bytes of data                                           */
  char message[256];/* innermost error message of a failed point, else ""       */
} hfdea_point_result;

/* Run one point.
 *   ctx    in      the caller's context (shared by all points of this rank)
 *   index  in      point index, 0 .. n - 1
 *   data   out     result bytes (malloc, ownership passes to the helper) or NULL
 *   size   out     bytes of *data
 * Returns the point's status; a negative status is a failed point. */
typedef int (*hfdea_point_fn)(void *ctx, int index, void **data, size_t *size);

/* Number of ranks and this process's rank (1 and 0 without MPI). */
int hfdea_distribute_size(void);
int hfdea_distribute_rank(void);

/* Run this rank's share of n points and gather every result on rank 0.
 * A rank stops running its points after its first failed one (negative
 * status): later points are not needed, since a study reports up to its first
 * failure.  With one rank this is the serial loop that stops at the first
 * failure.
 *   n        in   number of points (>= 0)
 *   run      in   the point function
 *   ctx      in   passed to run
 *   results  out  n entries: on rank 0 all points (ran = 0 for points not run),
 *                 on other ranks none (data freed after sending)
 * Returns HFDEA_OK, or HFDEA_ERR_MEMORY / HFDEA_ERR_INTERNAL (communication). */
int hfdea_distribute_points(int n, hfdea_point_fn run, void *ctx, hfdea_point_result *results);

/* As hfdea_distribute_points, but every rank runs all of its points, also
 * after a failed one (a failure is a result: the sweep study records it and
 * goes on), and the error trace is cleared after each point (its message is
 * in the result). */
int hfdea_distribute_points_all(int n, hfdea_point_fn run, void *ctx,
                                hfdea_point_result *results);

/* Rank 0's status, on every rank: a collective call (every rank of a
 * distributed study must make it), which also means that no rank goes on
 * before rank 0 has made the call -- the run directory is ready then.
 *   status  in  this rank's status (only rank 0's counts)
 * Returns rank 0's status (serial: `status`); HFDEA_ERR_INTERNAL if the
 * broadcast failed. */
int hfdea_distribute_share_status(int status);

/* Free the data of n results (not the array). */
void hfdea_point_results_free(hfdea_point_result *results, int n);

#endif
