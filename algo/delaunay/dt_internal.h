/* dt_internal.h -- shared internals of the delaunay module (not for other
 * modules: use delaunay.h). */
#ifndef CDT3_DT_INTERNAL_H
#define CDT3_DT_INTERNAL_H

#include "delaunay.h"

/* A cache hint (the cavity search is bound by memory latency, and the four
 * neighbours of a tet can be fetched in parallel). */
#if defined(__GNUC__) || defined(__clang__)
#define DT_PREFETCH(p) __builtin_prefetch(p)
#else
#define DT_PREFETCH(p) ((void)0)
#endif

/* Scratch bits of flags[] (zero between calls). */
#define DT_F_CAVITY 0x10u /* in the current cavity */
#define DT_F_OUTSIDE 0x20u /* tested: not in conflict with the current point */
#define DT_F_SEEN 0x40u   /* visited by a search (edge / face look-ups) */
#define DT_F_CONSTRAINTS 0x0Fu
/* Marks of the phase-1 cavity search in vert[4t] (see dt_cavity.c). */
#define DT_M_CAVITY 0x80000000u
#define DT_M_OUTSIDE 0x40000000u
#define DT_M_ID 0x3FFFFFFFu

/* One boundary face of a cavity: its vertices as listed by the inner tet
 * (the inner tet's apex on their positive side), the outer neighbour, the
 * constraint bit. Phase 1 sets neither inner nor flag (its fill uses inner
 * as scratch). */
typedef struct dt_bface {
  uint32_t v[3];
  uint32_t outer; /* 4u + j */
  uint32_t inner; /* 4t + i, the cavity side */
  uint32_t flag;
} dt_bface;

typedef struct dt_hslot {
  uint64_t key;
  uint32_t val, stamp;
} dt_hslot;

typedef struct dt_scratch {
  uint32_t *stack;
  size_t cap_stack;
  uint32_t *cav; /* cavity tets */
  size_t ncav, cap_cav;
  size_t ncavghost; /* ghosts among them (phase 1's search counts them) */
  uint8_t *cfrom;   /* phase 1: per cavity tet, the faces its search looks
                       across (bit i: face i); cap_cfrom <= cap_cav */
  size_t cap_cfrom;
  uint32_t *outl; /* tets marked DT_F_OUTSIDE */
  size_t nout, cap_outl;
  dt_bface *bf;
  size_t nbf, cap_bf;
  uint32_t *newt; /* ids of the tets created by the last retriangulation */
  size_t cap_newt;
  /* directed-edge hash for gluing new tets: key (u << 32 | w) -> 4t + i;
   * a slot is in use when its stamp is the current one (no clearing) */
  struct dt_hslot *hash;
  uint32_t hcap, hshift, stamp;
  /* phase 1's gluing (dt_insert.c, NULL until first used): the boundary
   * vertices of one cavity get local ids 0..DT_GLUE_MAX-1 through an open
   * table of DT_GLUE_VSLOTS vertex keys (v + 2; 0 empty, all emptied again
   * after each insertion, gpos lists the slots in use), and a directed edge
   * (a, b) of local ids is entry a * DT_GLUE_MAX + b of gedge */
  struct dt_glue *glue;
} dt_scratch;

#define DT_GLUE_MAX 64
#define DT_GLUE_VSLOTS 256
typedef struct dt_glue {
  uint32_t vkey[DT_GLUE_VSLOTS];
  uint8_t vlid[DT_GLUE_VSLOTS];
  uint8_t gpos[DT_GLUE_MAX + 1];
  uint32_t gedge[DT_GLUE_MAX * DT_GLUE_MAX];
} dt_glue;

/* Runs fn on each of the nj jobs (job k at (char *)jobs + k * size), job 0
 * on the calling thread, the others on POSIX threads (dt_par.c); a job whose
 * thread cannot start runs on the calling thread after job 0. */
void dt_run_threads(void *(*fn)(void *), void *jobs, size_t size, int nj);

struct dt_round;
/* The round's lock (dt_par.c): allocation from the context and slot chunks. */
void dt_round_lock(struct dt_round *R);
void dt_round_unlock(struct dt_round *R);

/* The state of one inserting thread: scratch arrays, predicate and event
 * counters, the walk's random numbers, and (during dt_build) a private pool of
 * tet slots and the region it owns. T->w is the worker of the later phases'
 * edits (dt_insert, dt_replace, look-ups); dt_build has its own, one per
 * thread, whose counters it adds to T->w's at the end. */
typedef struct dt_worker {
  dt_scratch s;
  pred_stats pst;
  uint64_t rng;
  uint64_t n_walk_steps, n_cavity_tets, n_new_tets, n_inserted;
  uint32_t last; /* a live finite tet this worker made last (DT_NONE: none) */
  /* pool 0: slots come from T's free list and T->ntets (dt_new_slot); pool 1:
   * from this worker's free list, then its fresh range [fresh, fresh_end),
   * refilled from T by chunks; T->nghost changes collect in dghost. */
  int pool;
  uint32_t free_head, nfree, fresh, fresh_end;
  int64_t dghost;
  /* Ownership (owner != 0, a parallel round): vertex v is this worker's when
   * lo <= xyz[3v + axis] < hi (INF is everybody's), a tet when all its
   * vertices are. */
  int owner, axis;
  double lo, hi;
  struct dt_round *round; /* shared state of the round (NULL: no other thread) */
} dt_worker;

/* Outcome of one phase-1 insertion (dt_build_insert). */
enum { DT_INS_DONE = 0, DT_INS_DUP = 1, DT_INS_DEFER = 2, DT_INS_ERROR = 3 };

/* ---- dt_core.c */
/* Recomputes seps3 / seps5 from the box. */
void dt_box_update(dt_tess *T);
static inline int dt_in_box(const dt_tess *T, const double *p) {
  return p[0] >= T->box_lo[0] && p[0] <= T->box_hi[0] && p[1] >= T->box_lo[1] &&
         p[1] <= T->box_hi[1] && p[2] >= T->box_lo[2] && p[2] <= T->box_hi[2];
}
/* Allocates T->w (the later phases' worker) when missing. */
cdt3_status dt_scratch_init(dt_tess *T);
/* Initialises W (zeroed, rng from seed) and frees what it owns. */
void dt_worker_init(dt_worker *W, uint64_t seed, int pool);
void dt_worker_free(cdt3_ctx *ctx, dt_worker *W);
/* Adds W's counters to T->w's (then reported by dt_report). */
void dt_worker_merge_counts(dt_tess *T, const dt_worker *W);
/* Makes room for `more` additional tet slots (small requests grow the arrays
 * by 1/8, large ones are taken as given). */
cdt3_status dt_reserve_tets(dt_tess *T, size_t more);
/* Makes the capacity at least total slots. */
cdt3_status dt_reserve_total(dt_tess *T, size_t total);
/* A free slot (from the free list or the end); capacity must be reserved. */
uint32_t dt_new_slot(dt_tess *T);
void dt_kill_slot(dt_tess *T, uint32_t t);
/* Grows a scratch array of elt-sized items to hold need (through the
 * context's allocator, under the round's lock when other threads run). */
cdt3_status dt_grow(dt_tess *T, void **p, size_t *cap, size_t need, size_t elt);
cdt3_status dt_wgrow(dt_tess *T, dt_worker *W, void **p, size_t *cap, size_t need, size_t elt);
/* bytes from the context's allocator on W's path (NULL: out of memory) */
void *dt_walloc(dt_tess *T, dt_worker *W, size_t bytes);
/* The tie-break rank of vertex v of the tets: during dt_build v is a build
 * slot (gid maps it to its rank), afterwards a point id. */
static inline uint32_t dt_gid(const dt_tess *T, uint32_t v) { return T->gid ? T->gid[v] : dt_rank(T, v); }

/* orient3d of p against triangle abc with the staged filter (seps: the
 * static bound valid for these points, or INFINITY); counts its stage. */
static inline int dt_orient_pt(pred_stats *pst, const double *a, const double *b, const double *c,
                               const double *p, double seps) {
  int s = pred_orient3d_filter_s(a, b, c, p, seps);
  if (s) {
    pst->n[PRED_K_ORIENT3D][PRED_S_FILTER]++;
    return s == PRED_ZERO ? 0 : s;
  }
  return pred_orient3d_exact(pst, a, b, c, p);
}

/* Ownership (see dt_worker): v is W's. */
static inline int dt_own_v(const dt_tess *T, const dt_worker *W, uint32_t v) {
  if (v == DT_INF) return 1;
  double c = T->xyz[3 * (size_t)v + W->axis];
  return c >= W->lo && c < W->hi;
}

/* All four vertices of tv are W's (tv[0] may carry the search marks). */
static inline int dt_own_t(const dt_tess *T, const dt_worker *W, const uint32_t *tv) {
  return dt_own_v(T, W, tv[0] & DT_M_ID) && dt_own_v(T, W, tv[1]) && dt_own_v(T, W, tv[2]) &&
         dt_own_v(T, W, tv[3]);
}

/* The walk's random numbers (xorshift; W->rng is never 0). */
static inline uint32_t dt_walk_rand(dt_worker *W) {
  uint64_t x = W->rng;
  x ^= x << 13;
  x ^= x >> 7;
  x ^= x << 17;
  W->rng = x;
  return (uint32_t)(x >> 32);
}

/* Visibility walk: cross a face that has p strictly on its other side, never
 * the one just entered through, faces tried from a random start (the
 * stochastic walk of Devillers, Pion & Teillaud: terminates with probability
 * 1 in any triangulation, always in a Delaunay one). Returns the tet reached
 * (finite containing p, or a ghost whose hull face sees p); with owner,
 * DT_NONE when it would enter a tet W does not own. */
static inline uint32_t dt_walk_in(dt_tess *T, dt_worker *W, const double *p, uint32_t t, double seps,
                                  int owner) {
  const uint32_t *vert = T->vert, *adj = T->adj;
  const double *xyz = T->xyz;
  int from = -1;
  uint64_t steps = 0;
  for (;;) {
    const uint32_t *tv = vert + 4 * (size_t)t;
    if (tv[3] == DT_INF) break;
    uint32_t r = dt_walk_rand(W);
    int k;
    for (k = 0; k < 4; k++) {
      int i = (int)((r + (uint32_t)k) & 3);
      if (i == from) continue;
      const uint8_t *f = dt_face_vert[i];
      if (dt_orient_pt(&W->pst, xyz + 3 * (size_t)tv[f[0]], xyz + 3 * (size_t)tv[f[1]],
                       xyz + 3 * (size_t)tv[f[2]], p, seps) < 0) {
        uint32_t nb = adj[4 * (size_t)t + i];
        t = nb >> 2;
        from = (int)(nb & 3);
        break;
      }
    }
    if (k == 4) break;
    if (owner && !dt_own_t(T, W, vert + 4 * (size_t)t)) {
      t = DT_NONE;
      break;
    }
    steps++;
  }
  W->n_walk_steps += steps;
  return t;
}

/* ---- dt_cavity.c: the Bowyer-Watson cavity of the later phases' edits in
 * T->w's scratch (cav, bf, outl). Cavity tets carry DT_F_CAVITY, tested
 * non-conflicting ones DT_F_OUTSIDE, until dt_cavity_clear / the fill clears
 * them. */
/* Grows the cavity of point pid from start (which contains it). */
cdt3_status dt_cavity_grow(dt_tess *T, uint32_t start, uint32_t pid, const dt_insert_opt *opt);
/* Makes a grown cavity star-shaped from p and closed under blocking
 * (shrink_cavity in dt_cavity.c); returns 1 when start itself would have to
 * leave (the insertion must fail), *st an allocation failure. */
int dt_cavity_shrink(dt_tess *T, uint32_t start, uint32_t pid, const dt_insert_opt *opt,
                     int *shrunk, cdt3_status *st);
/* Clears DT_F_OUTSIDE (all) and DT_F_CAVITY (when cavity too). */
void dt_cavity_clear(dt_tess *T, int cavity);
/* The conflict test of the tet with vertices tv (ghost or finite) against
 * point pid at p, decided by the filter, the exact stage or the perturbation. */
int dt_conflict(const dt_tess *T, pred_stats *pst, const uint32_t *tv, const double *p, uint32_t pid);

/* ---- dt_insert.c */
/* Inserts the existing point pid (already in xyz) by Bowyer-Watson from the
 * tet `start` that contains it (or the ghost whose hull face sees it), with
 * T->w (the later phases' path: blocking, visibility, flags, vertex map). */
cdt3_status dt_insert_at(dt_tess *T, uint32_t pid, uint32_t start, const dt_insert_opt *opt,
                         dt_insert_res *res);
/* Phase 1: inserts build slot r by W (walk from W->last, no blocking, no
 * flags); owner != 0 stops at tets W does not own. Returns DT_INS_DONE,
 * DT_INS_DUP (*dupv: the vertex r coincides with), DT_INS_DEFER (W may not
 * insert it now: nothing changed) or DT_INS_ERROR (out of memory, nothing
 * changed). */
int dt_build_insert(dt_tess *T, dt_worker *W, uint32_t r, uint32_t *dupv);
/* Slots per refill of a private pool: a round's lock is taken once per
 * chunk, and at most a chunk per worker is left unused. */
static inline size_t dt_chunk(const dt_tess *T) {
  size_t c = T->cap_tets / 1024;
  return c < 256 ? 256 : c > 4096 ? 4096 : c;
}
/* Makes W's pool hold at least k slots (pool 1): from T's spare capacity,
 * which grows when no other thread runs. 0 ok, 1 no room (a round), -1 out
 * of memory. */
int dt_pool_reserve(dt_tess *T, dt_worker *W, size_t k);
/* Returns W's pool (free list, fresh range) to T's free list and its ghost
 * count to T->nghost. */
void dt_pool_return(dt_tess *T, dt_worker *W);
/* Visibility walk to p from start with T->w; returns the tet reached (finite
 * containing p, or a ghost whose hull face sees p). seps: static orient3d
 * bound valid for p and the mesh (T->seps3 when p is in the box, else
 * INFINITY). */
uint32_t dt_walk(dt_tess *T, const double *p, uint32_t start, double seps);
/* The same walk for worker W (its counters and random numbers). */
uint32_t dt_walk_w(dt_tess *T, dt_worker *W, const double *p, uint32_t start, double seps);

/* ---- dt_build.c / dt_par.c: phase 1 */
/* Pairs (build slot, build slot) in a growable array. */
typedef struct dt_pairs {
  uint32_t *a; /* 2 n entries */
  size_t n, cap;
} dt_pairs;

/* What the insertion of one BRIO round needs. Duplicates: a point equal to
 * an earlier point of its own round is never inserted (sdup lists them, by
 * slot, with the first slot of the round that has those coordinates); a point
 * equal to a vertex of an earlier round is found by its walk (dup[k] of the
 * worker that met it). Either way the point coinciding with it is the one
 * inserted first in slot order, whatever the threads do. */
typedef struct dt_buildstate {
  dt_tess *T;
  int nw;         /* workers (threads) */
  dt_worker *w;   /* nw workers; w[0] runs on the calling thread */
  dt_pairs *dup;  /* per worker: (slot, vertex it coincides with) */
  const uint32_t *sdup; /* same-round duplicates: pairs (slot, first slot) by slot */
  size_t nsdup;
  uint32_t inserted; /* slots handled so far (inserted or duplicates) */
  uint32_t total;    /* slots to handle (progress) */
  uint64_t n_par_rounds, n_par_points, n_deferred, n_seq_tail; /* events dt.par_* */
} dt_buildstate;

/* Adds the pair (a, b) to P (through W's allocation path). */
cdt3_status dt_pairs_add(dt_tess *T, dt_worker *W, dt_pairs *P, uint32_t a, uint32_t b);
/* Inserts with worker 0: the slots of list[0..nlist) in order, or (list
 * NULL) the slots of [lo, hi) that are not same-round duplicates. */
cdt3_status dt_build_seq(dt_buildstate *B, const uint32_t *list, size_t nlist, uint32_t lo,
                         uint32_t hi);
/* Makes T's capacity hold the tets of `more` further points (the rate so far,
 * plus a margin). */
cdt3_status dt_build_reserve(dt_buildstate *B, size_t more);
/* Inserts build slots [lo, hi) (one BRIO round) with the build's workers in
 * parallel rounds, the rest by worker 0; see dt_par.c. */
cdt3_status dt_par_level(dt_buildstate *B, uint32_t lo, uint32_t hi);

/* ---- dt_canon.c */
/* Puts the live tets of T (vertex ids: build slots) in canonical order and
 * rotation, renaming vertex v to relabel[v]; see dt_canon.c. */
cdt3_status dt_canonical_layout(dt_tess *T, const uint32_t *relabel);
/* Sorts the nt finite tets tet[4k..4k+3] (ids below npoints) into canonical
 * order and rotation in buf (room for nt * 4 ids; NULL: a new array), which
 * *out then is, renaming id v to relabel[v] when relabel is given; tet
 * serves as scratch (its contents are left unspecified), nothing is freed.
 * Up to threads POSIX threads (the result does not depend on them). */
cdt3_status dt_canonical_tets(cdt3_ctx *ctx, uint32_t *tet, uint32_t nt, uint32_t npoints,
                              const uint32_t *relabel, uint32_t *buf, int threads, uint32_t **out);
/* Puts the points back in input order: xyz[order[r]] = old xyz[r]; in place
 * (a bitmap of n bits besides), or with copy into buf (room for npoints
 * points, then T's) or, buf NULL, a new array (faster; in place when that
 * allocation fails). */
cdt3_status dt_unpermute(dt_tess *T, const uint32_t *order, int copy, double *buf);

/* ---- dt_sort.c */
/* Insertion order of the n points: BRIO rounds (seeded shuffle), each round in
 * Hilbert order (fine: 21 bits per axis, the order of earlier releases; else
 * a grid of about 64 cells per point). order has room for n ids; round k (in
 * insertion order) is order[lev[k] .. lev[k+1]), *nlev rounds (lev has
 * DT_MAXLEV + 2 entries), with dt_brio_scratch(n) bytes of scratch. The keys are computed by up to threads POSIX
 * threads (the order does not depend on them). */
#define DT_MAXLEV 15
cdt3_status dt_brio_order(cdt3_ctx *ctx, const double *xyz, uint32_t n, core_rng *rng, int fine,
                          int threads, void *scratch, uint32_t *order, uint32_t *lev, int *nlev);
/* Bytes of scratch dt_brio_order uses for n points (8-byte aligned; NULL:
 * it allocates its own). */
size_t dt_brio_scratch(uint32_t n);

#endif
