/* dt_par.c -- parallel insertion of one BRIO round (POSIX threads).
 *
 * In the spirit of the partitioned parallel Delaunay kernels (Marot,
 * Pellerin & Remacle 2019; geogram's PDEL): the round's points are split into
 * one slab per thread along an axis, at quantiles of a sample of the points,
 * and every thread inserts the points of its slab in their (Hilbert) order.
 * A thread owns the tets whose vertices all lie in its slab; a point whose
 * walk or cavity would reach a tet the thread does not own is deferred
 * (dt_insert.c explains why threads never touch the same tet). The deferred
 * points, which lie near the slab boundaries, form the next sub-round, split
 * along the next axis; when few are left, or a sub-round makes little
 * progress, the calling thread inserts the rest alone.
 *
 * The tets produced do not depend on any of this: the perturbed Delaunay
 * tetrahedralization of the points is unique, and duplicates are decided
 * outside the threads (dt_buildstate). Only slots and rotations differ, and
 * dt_build puts them in canonical order.
 *
 * Memory: each thread allocates through the context under the round's lock
 * (scratch growth, lists) and takes tet slots from T's spare capacity in
 * chunks under the same lock; the capacity is reserved before each sub-round
 * from the rate of tets per point so far. A thread that finds no room defers
 * its point (the next sub-round reserves again). No thread ever reallocates
 * T's arrays. */
#define _POSIX_C_SOURCE 200809L
#include "dt_internal.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

struct dt_round {
  pthread_mutex_t lock;
  atomic_int stop; /* the progress callback asked to stop: every job ends */
};

void dt_run_threads(void *(*fn)(void *), void *jobs, size_t size, int nj) {
  pthread_t th[DT_MAXTHREADS];
  int started[DT_MAXTHREADS] = {0};
  char *J = jobs;
  for (int k = 1; k < nj; k++) started[k] = pthread_create(&th[k], NULL, fn, J + (size_t)k * size) == 0;
  fn(J);
  for (int k = 1; k < nj; k++) {
    if (started[k])
      pthread_join(th[k], NULL);
    else
      fn(J + (size_t)k * size);
  }
}

void dt_round_lock(struct dt_round *R) { pthread_mutex_lock(&R->lock); }
void dt_round_unlock(struct dt_round *R) { pthread_mutex_unlock(&R->lock); }

/* A BRIO round goes parallel from this many points, on a mesh of at least
 * DT_PAR_MESH points; a sub-round needs DT_PAR_SUB points. */
#define DT_PAR_MIN 8192u
#define DT_PAR_MESH 2048u
#define DT_PAR_SUB 1024u
/* Sample size for the slab boundaries. */
#define DT_PAR_SAMPLE 1023u

typedef struct dt_job {
  dt_buildstate *B;
  int k;                /* worker */
  const uint32_t *list; /* the sub-round's slots, or NULL: [lo, hi) */
  size_t nlist;
  uint32_t lo, hi;
  uint32_t *defer; /* slots deferred */
  size_t ndefer, cap_defer;
  size_t done; /* slots handled (inserted or duplicates) */
  int err;     /* 1 out of memory, 2 cancelled */
} dt_job;

static void *run_job(void *arg) {
  dt_job *j = arg;
  dt_buildstate *B = j->B;
  dt_tess *T = B->T;
  dt_worker *W = &B->w[j->k];
  size_t n = j->list ? j->nlist : j->hi - j->lo, kd = 0;
  if (!j->list) { /* first same-round duplicate at or after lo */
    size_t a = 0, b = B->nsdup;
    while (a < b) {
      size_t mid = (a + b) / 2;
      if (B->sdup[2 * mid] < j->lo)
        a = mid + 1;
      else
        b = mid;
    }
    kd = a;
  }
  struct dt_round *R = W->round;
  cdt3_ctx *ctx = T->ctx;
  for (size_t i = 0; i < n && !j->err; i++) {
    if (atomic_load_explicit(&R->stop, memory_order_relaxed)) break;
    /* progress from the calling thread (job 0) only, under the lock (the
     * callback shares the context with the other threads' allocations) */
    if (j->k == 0 && ctx->progress && !(++ctx->ticks & 255u)) {
      uint64_t done = B->inserted + j->done * (uint64_t)B->nw;
      dt_round_lock(R);
      cdt3_status cs = core_progress(ctx, done < B->total ? done : B->total, B->total);
      dt_round_unlock(R);
      if (cs) {
        j->err = 2;
        atomic_store_explicit(&R->stop, 1, memory_order_relaxed);
        break;
      }
    }
    uint32_t r = j->list ? j->list[i] : j->lo + (uint32_t)i;
    if (!j->list && kd < B->nsdup && B->sdup[2 * kd] == r) {
      kd++;
      continue;
    }
    if (!dt_own_v(T, W, r)) continue;
    int rc = DT_INS_DEFER;
    uint32_t v;
    if (W->last != DT_NONE) rc = dt_build_insert(T, W, r, &v);
    if (rc == DT_INS_DONE) {
      j->done++;
    } else if (rc == DT_INS_DUP) {
      j->done++;
      if (dt_pairs_add(T, W, &B->dup[j->k], r, v)) j->err = 1;
    } else if (rc == DT_INS_DEFER) {
      if (j->ndefer == j->cap_defer &&
          dt_wgrow(T, W, (void **)&j->defer, &j->cap_defer, j->ndefer + 1, sizeof(uint32_t)))
        j->err = 1;
      else
        j->defer[j->ndefer++] = r;
    } else {
      j->err = 1;
    }
  }
  return NULL;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Slab boundaries of the sub-round along its longest extent: quantiles of a
 * sample of its points, split[1..nw-1] (split[0] = -inf, split[nw] = +inf). */
static void choose_slabs(dt_buildstate *B, const dt_job *src, size_t n, int *axis, double *split) {
  const double *xyz = B->T->xyz;
  double s[3][DT_PAR_SAMPLE];
  size_t ns = n < DT_PAR_SAMPLE ? n : DT_PAR_SAMPLE;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < ns; i++) {
    size_t q = i * n / ns;
    uint32_t r = src->list ? src->list[q] : src->lo + (uint32_t)q;
    for (int k = 0; k < 3; k++) {
      s[k][i] = xyz[3 * (size_t)r + k];
      if (s[k][i] < lo[k]) lo[k] = s[k][i];
      if (s[k][i] > hi[k]) hi[k] = s[k][i];
    }
  }
  *axis = 0;
  for (int k = 1; k < 3; k++)
    if (hi[k] - lo[k] > hi[*axis] - lo[*axis]) *axis = k;
  qsort(s[*axis], ns, sizeof(double), cmp_double);
  split[0] = -INFINITY;
  split[B->nw] = INFINITY;
  for (int k = 1; k < B->nw; k++) split[k] = s[*axis][(size_t)k * ns / (size_t)B->nw];
}

/* A live finite tet owned by worker W, from which its walks start: main
 * (alone: nothing else runs) walks from live to points of W spread over its
 * share of the sub-round, from the middle outwards (the first points of a
 * slab in curve order lie on its boundary or outside the hull), until one
 * lies in a tet W owns (for a point beyond the hull: the finite tet behind
 * the ghost). DT_NONE when none of them does. */
#define DT_START_TRIES 16
static uint32_t find_start(dt_buildstate *B, const dt_job *src, size_t n, dt_worker *W,
                           uint32_t live) {
  dt_tess *T = B->T;
  size_t c = 0;
  for (size_t i = 0; i < n; i++)
    c += dt_own_v(T, W, src->list ? src->list[i] : src->lo + (uint32_t)i);
  if (!c) return DT_NONE;
  /* W's points of ranks (k + 1/2) c / DT_START_TRIES */
  uint32_t cand[DT_START_TRIES];
  size_t nc = 0, rank = 0;
  for (size_t i = 0; i < n && nc < DT_START_TRIES; i++) {
    uint32_t r = src->list ? src->list[i] : src->lo + (uint32_t)i;
    if (!dt_own_v(T, W, r)) continue;
    if (rank++ == ((2 * nc + 1) * c) / (2 * DT_START_TRIES)) cand[nc++] = r;
  }
  for (size_t k = 0; k < nc; k++) {
    size_t m = nc / 2, q = k % 2 ? m - (k + 1) / 2 : m + k / 2; /* middle first */
    if (q >= nc) continue;
    live = dt_walk_w(T, &B->w[0], T->xyz + 3 * (size_t)cand[q], live, T->seps3);
    uint32_t t = dt_is_ghost(T, live) ? T->adj[4 * (size_t)live + 3] >> 2 : live;
    if (dt_own_t(T, W, T->vert + 4 * (size_t)t)) return t;
  }
  return DT_NONE;
}

cdt3_status dt_par_level(dt_buildstate *B, uint32_t lo, uint32_t hi) {
  dt_tess *T = B->T;
  int nw = B->nw;
  if (hi - lo < DT_PAR_MIN || B->inserted < DT_PAR_MESH) return dt_build_seq(B, NULL, 0, lo, hi);
  dt_job jobs[DT_MAXTHREADS];
  struct dt_round R;
  if (pthread_mutex_init(&R.lock, NULL)) return dt_build_seq(B, NULL, 0, lo, hi);
  atomic_init(&R.stop, 0);
  memset(jobs, 0, sizeof jobs);
  uint32_t *list = NULL; /* the sub-round's slots (NULL: the range) */
  size_t nlist = hi - lo;
  uint32_t live = B->w[0].last;
  cdt3_status st = CDT3_OK;
  for (;;) {
    dt_job src = {B, 0, list, nlist, lo, hi, NULL, 0, 0, 0, 0};
    if (nlist < DT_PAR_SUB) {
      B->n_seq_tail += nlist;
      st = dt_build_seq(B, list, nlist, lo, hi);
      break;
    }
    int axis;
    double split[DT_MAXTHREADS + 1];
    choose_slabs(B, &src, nlist, &axis, split);
    if ((st = dt_build_reserve(B, nlist))) break;
    for (int k = 0; k < nw; k++) {
      dt_worker *W = &B->w[k];
      W->owner = 1;
      W->axis = axis;
      W->lo = split[k];
      W->hi = split[k + 1];
      W->round = &R;
      W->last = find_start(B, &src, nlist, W, live);
      dt_job *j = &jobs[k];
      j->B = B;
      j->k = k;
      j->list = list;
      j->nlist = nlist;
      j->lo = lo;
      j->hi = hi;
      j->ndefer = j->done = 0;
      j->err = 0;
    }
    /* disjoint slabs: a job whose thread cannot start does the same work after */
    dt_run_threads(run_job, jobs, sizeof jobs[0], nw);
    size_t done = 0, ndef = 0;
    int err = 0;
    for (int k = 0; k < nw; k++) {
      dt_worker *W = &B->w[k];
      W->owner = 0;
      W->round = NULL;
      done += jobs[k].done;
      ndef += jobs[k].ndefer;
      err = jobs[k].err > err ? jobs[k].err : err;
      if (jobs[k].done) live = W->last; /* made in this sub-round: live */
    }
    B->inserted += (uint32_t)done;
    B->n_par_rounds++;
    B->n_par_points += done;
    B->n_deferred += ndef;
    if (err) {
      st = err == 2 ? CDT3_ECANCEL : CDT3_ELIMIT;
      break;
    }
    if ((st = core_progress(T->ctx, B->inserted, B->total))) break;
    /* the deferred slots, by slab, each in its order */
    uint32_t *next = ndef ? core_malloc(T->ctx, ndef * sizeof(uint32_t)) : NULL;
    if (ndef && !next) {
      st = CDT3_ELIMIT;
      break;
    }
    size_t pos = 0;
    for (int k = 0; k < nw; k++) {
      if (jobs[k].ndefer) memcpy(next + pos, jobs[k].defer, jobs[k].ndefer * sizeof(uint32_t));
      pos += jobs[k].ndefer;
    }
    core_free(T->ctx, list);
    int stalled = done < nlist / 4;
    list = next;
    nlist = ndef;
    B->w[0].last = live;
    if (!nlist) break;
    if (stalled) {
      B->n_seq_tail += nlist;
      st = dt_build_seq(B, list, nlist, lo, hi);
      break;
    }
  }
  for (int k = 0; k < nw; k++) core_free(T->ctx, jobs[k].defer);
  core_free(T->ctx, list);
  pthread_mutex_destroy(&R.lock);
  return st;
}
