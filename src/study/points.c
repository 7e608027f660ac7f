/* Running many points (points.h): this process alone, a pool of forked
 * workers, or MPI ranks (study/distribute.c).
 *
 * The pool.  Each worker is a fork() of the caller joined to it by one
 * AF_UNIX stream socket pair.  The caller sends a worker a point index (an
 * int32; -1 says stop), the worker runs the point and sends one frame back:
 * int64 [index, status, data bytes, message bytes], the message, the data.
 * The caller keeps every worker busy (the next point goes to whichever
 * worker answers first), so points of uneven cost balance by themselves.
 * Sends use MSG_NOSIGNAL: a worker that died makes a send fail, never a
 * SIGPIPE that would kill the caller.  A worker leaves with _exit(), so it
 * runs none of the caller's exit handlers (MPI_Finalize, stdio buffers the
 * caller still holds). */
#define _GNU_SOURCE /* MSG_NOSIGNAL */

#include "study/points.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hfdea/status.h"

enum {
  FRAME_INTS = 4,      /* index, status, data bytes, message bytes         */
  STOP_INDEX = -1,     /* the point index that tells a worker to leave     */
  MAX_FRAME_BYTES = INT32_MAX
};

typedef struct worker {
  pid_t pid;
  int fd;       /* the caller's end of the socket pair; -1 once closed  */
  int point;    /* the point it is running, or -1 when idle             */
} worker;

/* ---- bytes over a socket ------------------------------------------------- */

/* Send all n bytes.  0, or -1 (the peer is gone or the socket failed). */
static int send_all(int fd, const void *buf, size_t n) {
  const char *p = buf;
  while (n > 0) {
    const ssize_t w = send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    p += w;
    n -= (size_t)w;
  }
  return 0;
}

/* Receive exactly n bytes.  0, or -1 at the end of the stream or an error. */
static int recv_all(int fd, void *buf, size_t n) {
  char *p = buf;
  while (n > 0) {
    const ssize_t r = recv(fd, p, n, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return -1;
    p += r;
    n -= (size_t)r;
  }
  return 0;
}

/* Point i did not finish: the caller asked to stop. */
static void cancelled(hfdea_point_result *r, int i) {
  free(r->data);
  memset(r, 0, sizeof *r);
  r->ran = 1;
  r->status = HFDEA_ERR_CANCELLED;
  snprintf(r->message, sizeof r->message, "point %d: not finished: the run was cancelled", i + 1);
}

static int stop_asked(const hfdea_points_plan *p) { return p->stop && p->stop(p->ctx); }

/* ---- one point in this process ------------------------------------------- */

/* Run point i here into r; the error trace is left empty for the next. */
static void run_here(const hfdea_points_plan *p, int i, hfdea_point_result *r) {
  memset(r, 0, sizeof *r);
  r->ran = 1;
  r->status = p->run(p->ctx, i, &r->data, &r->size);
  if (!r->data) r->size = 0;
  if (r->status < 0) snprintf(r->message, sizeof r->message, "%s", hfdea_error_message());
  hfdea_error_clear();
}

/* ---- a worker ------------------------------------------------------------- */

/* The worker's loop: points in, frames out, until told to stop or the
 * caller is gone.  Never returns. */
static void worker_main(const hfdea_points_plan *p, int fd) {
  int32_t index;
  while (recv_all(fd, &index, sizeof index) == 0 && index != STOP_INDEX) {
    hfdea_point_result r;
    run_here(p, index, &r);
    const size_t msg = strlen(r.message);
    const int64_t head[FRAME_INTS] = {index, r.status, (int64_t)r.size, (int64_t)msg};
    const int ok = send_all(fd, head, sizeof head) == 0 && send_all(fd, r.message, msg) == 0 &&
                   (r.size == 0 || send_all(fd, r.data, r.size) == 0);
    free(r.data);
    if (!ok) break;
  }
  close(fd);
  fflush(NULL);
  _exit(0);
}

/* Start worker w.  HFDEA_ERR_IO when the socket or the fork failed. */
static int worker_start(const hfdea_points_plan *p, worker *ws, int w) {
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot create a socket pair for worker %d: %s", w + 1,
                strerror(errno));
  fflush(NULL); /* nothing buffered is written twice */
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(sv[0]);
    close(sv[1]);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot start worker process %d: %s", w + 1, strerror(errno));
  }
  if (pid == 0) {
#ifdef __linux__
    /* a worker ends with the caller (a killed sweep leaves no point running
     * that a --resume would run again beside it) */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1); /* the caller died before the line above */
#endif
    close(sv[0]);
    for (int k = 0; k < w; k++)
      if (ws[k].fd >= 0) close(ws[k].fd); /* the other workers' sockets are not ours */
    worker_main(p, sv[1]);
  }
  close(sv[1]);
  ws[w] = (worker){pid, sv[0], -1};
  return HFDEA_OK;
}

/* Send worker w its next point (next is advanced) or tell it to stop. */
static void worker_feed(worker *wk, int *next, int n) {
  int32_t index = *next < n ? *next : STOP_INDEX;
  if (send_all(wk->fd, &index, sizeof index) != 0) {
    wk->point = -1; /* gone: noticed when its socket ends */
    return;
  }
  wk->point = index;
  if (index != STOP_INDEX) (*next)++;
}

/* Wait for worker w's process and say how it ended, into buf. */
static void worker_reap(worker *wk, char *buf, size_t n) {
  int st = 0;
  pid_t got;
  do got = waitpid(wk->pid, &st, 0);
  while (got < 0 && errno == EINTR);
  if (got < 0) snprintf(buf, n, "its process could not be waited for");
  else if (WIFSIGNALED(st)) snprintf(buf, n, "killed by signal %d", WTERMSIG(st));
  else snprintf(buf, n, "exited with status %d", WIFEXITED(st) ? WEXITSTATUS(st) : -1);
  wk->pid = -1;
}

/* The frame worker w sent.  0, or -1 when the worker is gone (its socket
 * ended) or sent nonsense; HFDEA_ERR_MEMORY through *rc. */
static int worker_receive(worker *wk, int n, hfdea_point_result *results, int *rc) {
  int64_t head[FRAME_INTS];
  if (recv_all(wk->fd, head, sizeof head) != 0) return -1;
  if (head[0] != wk->point || head[0] < 0 || head[0] >= n || head[2] < 0 ||
      head[2] > MAX_FRAME_BYTES || head[3] < 0 || head[3] >= (int64_t)sizeof results->message)
    return -1;
  hfdea_point_result *r = &results[head[0]];
  memset(r, 0, sizeof *r);
  r->ran = 1;
  r->status = (int)head[1];
  r->size = (size_t)head[2];
  if (recv_all(wk->fd, r->message, (size_t)head[3]) != 0) return -1;
  r->message[head[3]] = '\0';
  if (r->size) {
    r->data = malloc(r->size);
    if (!r->data) {
      *rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "%zu bytes of a point's result", r->size);
      r->size = 0;
      return -1;
    }
    if (recv_all(wk->fd, r->data, r->size) != 0) {
      free(r->data);
      r->data = NULL;
      r->size = 0;
      return -1;
    }
  }
  return 0;
}

/* Worker w is gone: its point fails with what happened to it (cancelled:
 * stop_pool killed it). */
static void worker_lost(worker *wk, int w, hfdea_point_result *results, int stopping) {
  char how[128];
  close(wk->fd);
  wk->fd = -1;
  worker_reap(wk, how, sizeof how);
  if (wk->point >= 0 && stopping) {
    cancelled(&results[wk->point], wk->point);
  } else if (wk->point >= 0) {
    hfdea_point_result *r = &results[wk->point];
    free(r->data);
    memset(r, 0, sizeof *r);
    r->ran = 1;
    r->status = HFDEA_ERR_INTERNAL;
    snprintf(r->message, sizeof r->message, "point %d: worker process %d ended without its "
             "result (%s)", wk->point + 1, w + 1, how);
  }
  wk->point = -1;
}

/* Fail every point that was never sent to a worker (all workers gone). */
static void fail_unsent(int from, int n, hfdea_point_result *results) {
  for (int i = from; i < n; i++) {
    hfdea_point_result *r = &results[i];
    memset(r, 0, sizeof *r);
    r->ran = 1;
    r->status = HFDEA_ERR_INTERNAL;
    snprintf(r->message, sizeof r->message, "point %d: no worker process left to run it",
             i + 1);
  }
}

/* Stop: no point is sent again (the unsent ones are cancelled) and the busy
 * workers are killed (worker_lost cancels their points). */
static void stop_pool(worker *ws, int n_workers, int *next, int n,
                      hfdea_point_result *results) {
  for (int i = *next; i < n; i++) cancelled(&results[i], i);
  *next = n;
  for (int w = 0; w < n_workers; w++)
    if (ws[w].fd >= 0 && ws[w].point >= 0 && ws[w].pid > 0) kill(ws[w].pid, SIGKILL);
}

/* The caller's side of the pool: feed, gather, until every worker is done. */
static int pool_serve(const hfdea_points_plan *p, worker *ws, int n_workers,
                      hfdea_point_result *results) {
  struct pollfd *pf = malloc(sizeof *pf * (size_t)n_workers);
  int *who = malloc(sizeof *who * (size_t)n_workers);
  if (!pf || !who) {
    free(pf);
    free(who);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "pool of %d workers", n_workers);
  }
  int next = 0, rc = HFDEA_OK, stopping = 0;
  for (int w = 0; w < n_workers; w++) worker_feed(&ws[w], &next, p->n);
  for (;;) {
    if (!stopping && stop_asked(p)) {
      stopping = 1;
      stop_pool(ws, n_workers, &next, p->n, results);
    }
    int m = 0;
    for (int w = 0; w < n_workers; w++)
      if (ws[w].fd >= 0) {
        pf[m] = (struct pollfd){ws[w].fd, POLLIN, 0};
        who[m++] = w;
      }
    if (m == 0) break;
    if (poll(pf, (nfds_t)m, p->stop ? HFDEA_POINTS_STOP_POLL_MS : -1) < 0) {
      if (errno == EINTR) continue;
      rc = HFDEA_RECORD(HFDEA_ERR_IO, "waiting for the workers: %s", strerror(errno));
      break;
    }
    for (int k = 0; k < m; k++) {
      if (!(pf[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      worker *wk = &ws[who[k]];
      if (wk->point < 0 || worker_receive(wk, p->n, results, &rc) != 0) {
        worker_lost(wk, who[k], results, stopping); /* also one that left when told to */
        continue;
      }
      if (p->done) p->done(p->ctx, wk->point, &results[wk->point]);
      worker_feed(wk, &next, p->n);
    }
  }
  if (next < p->n) fail_unsent(next, p->n, results);
  free(pf);
  free(who);
  return rc;
}

static int run_pool(const hfdea_points_plan *p, int n_workers, hfdea_point_result *results) {
  worker *ws = calloc((size_t)n_workers, sizeof *ws);
  if (!ws) HFDEA_ERROR(HFDEA_ERR_MEMORY, "pool of %d workers", n_workers);
  int started = 0, rc = HFDEA_OK;
  while (started < n_workers && rc == HFDEA_OK) {
    rc = worker_start(p, ws, started);
    if (rc == HFDEA_OK) started++;
  }
  if (rc == HFDEA_OK) {
    rc = pool_serve(p, ws, started, results);
  }
  for (int w = 0; w < started; w++) {
    char how[128];
    if (ws[w].fd >= 0) close(ws[w].fd); /* a worker still waiting reads the end */
    if (ws[w].pid > 0) worker_reap(&ws[w], how, sizeof how);
  }
  free(ws);
  return rc;
}

int hfdea_points_default_jobs(void) {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n >= 1 ? (int)n : 1;
}

int hfdea_points_run(const hfdea_points_plan *p, hfdea_point_result *results) {
  memset(results, 0, sizeof *results * (size_t)(p->n > 0 ? p->n : 0));
  if (p->n <= 0) return HFDEA_OK;
  if (hfdea_distribute_size() > 1) {
    HFDEA_CALL(hfdea_distribute_points_all(p->n, p->run, p->ctx, results));
    if (hfdea_distribute_rank() == 0 && p->done)
      for (int i = 0; i < p->n; i++) p->done(p->ctx, i, &results[i]);
    return HFDEA_OK;
  }
  const int workers = p->jobs < p->n ? p->jobs : p->n;
  if (workers > 1) return run_pool(p, workers, results);
  for (int i = 0; i < p->n; i++) {
    if (stop_asked(p)) {
      cancelled(&results[i], i);
      continue;
    }
    run_here(p, i, &results[i]);
    if (p->done) p->done(p->ctx, i, &results[i]);
  }
  return HFDEA_OK;
}
