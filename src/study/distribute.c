#include "study/distribute.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

#ifdef HFDEA_HAVE_MPI
#include <mpi.h>

/* Message tags of the gather (any distinct values). */
enum { TAG_COUNT = 7101, TAG_META = 7102, TAG_DATA = 7103, TAG_TEXT = 7104 };

/* MPI belongs to the caller (the hfdea command initializes it under a
 * launcher, src/cli/parallel.c): the library shares points over
 * MPI_COMM_WORLD only while the caller has MPI initialized, and never
 * initializes or finalizes it itself.  Asked on every call, so there is no
 * state to keep. */
static int use_mpi(void) {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Finalized(&finalized);
  return initialized && !finalized;
}

int hfdea_distribute_size(void) {
  int size = 1;
  if (use_mpi()) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

int hfdea_distribute_rank(void) {
  int rank = 0;
  if (use_mpi()) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}
#else
int hfdea_distribute_size(void) { return 1; }
int hfdea_distribute_rank(void) { return 0; }
#endif

/* keep_trace: leave a failed point's error trace (the study reports up to
 * it); else clear it, the message kept, for the next point. */
static void run_one(int i, int rank, hfdea_point_fn run, void *ctx, hfdea_point_result *r,
                    int keep_trace) {
  memset(r, 0, sizeof *r);
  r->ran = 1;
  r->rank = rank;
  r->status = run(ctx, i, &r->data, &r->size);
  if (!r->data) r->size = 0;
  if (r->status < 0) snprintf(r->message, sizeof r->message, "%s", hfdea_error_message());
  if (!keep_trace) hfdea_error_clear();
}

int hfdea_distribute_share_status(int status) {
  if (hfdea_distribute_size() == 1) return status;
#ifdef HFDEA_HAVE_MPI
  int shared = status;
  if (MPI_Bcast(&shared, 1, MPI_INT, 0, MPI_COMM_WORLD) != MPI_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "rank %d: broadcasting rank 0's status failed",
                hfdea_distribute_rank());
  return shared;
#else
  return status;
#endif
}

void hfdea_point_results_free(hfdea_point_result *results, int n) {
  for (int i = 0; i < n; i++) {
    free(results[i].data);
    results[i].data = NULL;
    results[i].size = 0;
  }
}

static int distribute(int n, hfdea_point_fn run, void *ctx, hfdea_point_result *results,
                      int stop_on_failure) {
  memset(results, 0, sizeof *results * (size_t)(n > 0 ? n : 0));
  const int size = hfdea_distribute_size(), rank = hfdea_distribute_rank();
  int count = 0; /* points this rank ran */
  for (int i = rank; i < n; i += size) {
    run_one(i, rank, run, ctx, &results[i], stop_on_failure);
    count++;
    if (stop_on_failure && results[i].status < 0) break;
  }
  if (size == 1) return HFDEA_OK;
#ifdef HFDEA_HAVE_MPI
  /* Gather on rank 0: from each other rank its count, then per point
   * (index, status, size), the data and the message.  Point order is
   * restored by the index, so the gathered array is the serial one. */
  int ok = 1;
  if (rank != 0) {
    ok = MPI_Send(&count, 1, MPI_INT, 0, TAG_COUNT, MPI_COMM_WORLD) == MPI_SUCCESS;
    for (int i = rank, k = 0; ok && k < count; i += size, k++) {
      hfdea_point_result *r = &results[i];
      int64_t meta[3] = {i, r->status, (int64_t)r->size};
      ok = MPI_Send(meta, 3, MPI_INT64_T, 0, TAG_META, MPI_COMM_WORLD) == MPI_SUCCESS &&
           MPI_Send(r->data, (int)r->size, MPI_BYTE, 0, TAG_DATA, MPI_COMM_WORLD) ==
               MPI_SUCCESS &&
           MPI_Send(r->message, (int)sizeof r->message, MPI_CHAR, 0, TAG_TEXT,
                    MPI_COMM_WORLD) == MPI_SUCCESS;
    }
    hfdea_point_results_free(results, n);
    memset(results, 0, sizeof *results * (size_t)n);
    if (!ok) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "rank %d: sending sweep results to rank 0 failed", rank);
    return HFDEA_OK;
  }
  for (int src = 1; ok && src < size; src++) {
    int m = 0;
    ok = MPI_Recv(&m, 1, MPI_INT, src, TAG_COUNT, MPI_COMM_WORLD, MPI_STATUS_IGNORE) ==
         MPI_SUCCESS;
    for (int k = 0; ok && k < m; k++) {
      int64_t meta[3];
      ok = MPI_Recv(meta, 3, MPI_INT64_T, src, TAG_META, MPI_COMM_WORLD, MPI_STATUS_IGNORE) ==
           MPI_SUCCESS;
      if (!ok) break;
      if (meta[0] < 0 || meta[0] >= n || meta[2] < 0 || meta[2] > INT32_MAX) {
        ok = 0;
        break;
      }
      hfdea_point_result *r = &results[meta[0]];
      r->ran = 1;
      r->rank = src;
      r->status = (int)meta[1];
      r->size = (size_t)meta[2];
      r->data = r->size ? malloc(r->size) : NULL;
      if (r->size && !r->data) {
        hfdea_point_results_free(results, n);
        HFDEA_ERROR(HFDEA_ERR_MEMORY, "%zu bytes of results from rank %d", r->size, src);
      }
      ok = MPI_Recv(r->data, (int)r->size, MPI_BYTE, src, TAG_DATA, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE) == MPI_SUCCESS &&
           MPI_Recv(r->message, (int)sizeof r->message, MPI_CHAR, src, TAG_TEXT,
                    MPI_COMM_WORLD, MPI_STATUS_IGNORE) == MPI_SUCCESS;
      r->message[sizeof r->message - 1] = '\0';
    }
  }
  if (!ok) {
    hfdea_point_results_free(results, n);
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "gathering results on rank 0 failed");
  }
  return HFDEA_OK;
#else
  return HFDEA_OK;
#endif
}

int hfdea_distribute_points(int n, hfdea_point_fn run, void *ctx, hfdea_point_result *results) {
  return distribute(n, run, ctx, results, 1);
}

int hfdea_distribute_points_all(int n, hfdea_point_fn run, void *ctx,
                                hfdea_point_result *results) {
  return distribute(n, run, ctx, results, 0);
}
