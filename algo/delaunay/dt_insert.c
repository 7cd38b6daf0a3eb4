/* dt_insert.c -- Bowyer-Watson insertion: the phase-1 kernel (dt_build_insert)
 * and dt_insert for the later phases.
 *
 * Insertion of p: walk to the tet containing p; grow the cavity by a search
 * over neighbours in (perturbed) conflict with p, recording its boundary
 * faces; replace the cavity by the cone from p over the boundary, reusing the
 * cavity's slots; glue the new tets to each other through a small hash of
 * directed boundary edges (each boundary edge is met twice, in opposite
 * directions, by the two boundary triangles sharing it).
 *
 * Threads (dt_par.c). During a parallel round each worker owns the tets whose
 * vertices all lie in its slab (see dt_worker). Its walk and its cavity never
 * enter a tet it does not own: the point is then deferred, nothing changed.
 * A worker therefore only reads and writes tets it owns and their neighbours
 * across its own faces (faces whose three vertices are its own); such a
 * neighbour has at most one vertex outside the slab, so it has no face of
 * another worker, and no other worker reads or writes it in the round. The
 * points being inserted are already in xyz (build slots), read only. */
#include "dt_internal.h"

#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------- hash */

static cdt3_status hash_prepare(dt_tess *T, dt_worker *W, size_t nedges) {
  dt_scratch *s = &W->s;
  size_t want = 64;
  while (want < 2 * nedges) want *= 2;
  if (want > s->hcap) {
    size_t cap = s->hcap;
    if (dt_wgrow(T, W, (void **)&s->hash, &cap, want, sizeof *s->hash)) return CDT3_ELIMIT;
    memset(s->hash, 0, cap * sizeof *s->hash);
    for (want = 64; want * 2 <= cap; want *= 2) {
    }
    s->hcap = (uint32_t)want;
    s->hshift = 32;
    for (size_t c = want; c > 1; c >>= 1) s->hshift--;
    s->stamp = 0;
  }
  if (++s->stamp == 0) { /* wrapped: clear */
    memset(s->hash, 0, s->hcap * sizeof *s->hash);
    s->stamp = 1;
  }
  return CDT3_OK;
}

/* Symmetric in u, w: an edge and its reverse probe the same chain. */
static inline uint32_t hash_slot(uint32_t u, uint32_t w, uint32_t shift) {
  return (uint32_t)((u ^ w) * 2654435761u) >> shift;
}

/* Glues face code (4t+i) carrying directed edge (u, w): if the reverse edge
 * is waiting, link the two faces; otherwise leave this one waiting. Slots
 * are never freed within one insertion (a consumed one keeps its stamp and
 * gets an impossible key), so probe chains stay intact. */
static inline void hash_glue(dt_scratch *s, uint32_t *adj, uint32_t u, uint32_t w, uint32_t code) {
  uint32_t mask = s->hcap - 1, stamp = s->stamp;
  dt_hslot *tab = s->hash;
  uint64_t rev = ((uint64_t)w << 32) | u;
  uint32_t h = hash_slot(u, w, s->hshift);
  while (tab[h].stamp == stamp) {
    if (tab[h].key == rev) {
      uint32_t other = tab[h].val;
      adj[code] = other;
      adj[other] = code;
      tab[h].key = UINT64_MAX; /* consumed: (INF, INF) is no edge */
      return;
    }
    h = (h + 1) & mask;
  }
  tab[h].stamp = stamp;
  tab[h].key = ((uint64_t)u << 32) | w;
  tab[h].val = code;
}

/* The three faces of new tet t through the cavity's point, glued by the
 * edge hash (boundary face f's edges). */
static inline void hash_glue_face(dt_scratch *s, uint32_t *adj, const dt_bface *f, uint32_t t) {
  hash_glue(s, adj, f->v[1], f->v[2], 4 * t + 0);
  hash_glue(s, adj, f->v[2], f->v[0], 4 * t + 1);
  hash_glue(s, adj, f->v[0], f->v[1], 4 * t + 2);
}

/* Phase 1's gluing (dt_glue): the local id of boundary vertex v, the next
 * free one when v is new; -1 when all DT_GLUE_MAX are taken (the caller
 * glues by the hash instead). The table is at most a quarter full, so
 * probing ends. */
static inline int glue_lid(dt_glue *G, uint32_t v, uint32_t *n) {
  uint32_t key = v + 2, h = (key * 2654435761u) >> 24; /* 256 slots */
  for (;;) {
    uint32_t k = G->vkey[h];
    if (k == key) return G->vlid[h];
    if (k == 0) {
      if (*n == DT_GLUE_MAX) return -1;
      G->vkey[h] = key;
      G->vlid[h] = (uint8_t)*n;
      G->gpos[*n] = (uint8_t)h;
      return (int)(*n)++;
    }
    h = (h + 1) & (DT_GLUE_VSLOTS - 1);
  }
}

/* ---------------------------------------------------------------- slots */

/* A slot of W's private pool (dt_pool_reserve made room). */
static inline uint32_t pool_slot(dt_worker *W, uint32_t *adj) {
  uint32_t t = W->free_head;
  if (t != DT_NONE) {
    W->free_head = adj[4 * (size_t)t];
    W->nfree--;
    return t;
  }
  return W->fresh++;
}

static inline void pool_kill(dt_worker *W, uint32_t *vert, uint32_t *adj, uint32_t t) {
  vert[4 * (size_t)t] = vert[4 * (size_t)t + 1] = vert[4 * (size_t)t + 2] = vert[4 * (size_t)t + 3] =
      DT_NONE;
  adj[4 * (size_t)t] = W->free_head;
  W->free_head = t;
  W->nfree++;
}

int dt_pool_reserve(dt_tess *T, dt_worker *W, size_t k) {
  if ((size_t)W->nfree + (W->fresh_end - W->fresh) >= k) return 0;
  size_t chunk = dt_chunk(T);
  if (!W->round && W->fresh_end == T->ntets) {
    /* alone, at the end of the slots: extend the range (the slots come in
     * the order one thread's insertion has always taken them) */
    size_t want = k - W->nfree - (W->fresh_end - W->fresh);
    if (want < chunk) want = chunk;
    if (T->cap_tets - T->ntets < want) {
      size_t total = T->cap_tets + T->cap_tets / 8;
      if (total < (size_t)T->ntets + want) total = (size_t)T->ntets + want;
      if (dt_reserve_total(T, total)) return -1;
    }
    T->ntets += (uint32_t)want;
    W->fresh_end = T->ntets;
    return 0;
  }
  /* the rest of the fresh range joins the free list (marked dead) */
  while (W->fresh < W->fresh_end) pool_kill(W, T->vert, T->adj, W->fresh++);
  size_t want = k - W->nfree;
  if (want < chunk) want = chunk;
  if (W->round) {
    dt_round_lock(W->round);
    size_t room = T->cap_tets - T->ntets;
    if (room < k - W->nfree) {
      dt_round_unlock(W->round);
      return 1;
    }
    if (want > room) want = room;
    W->fresh = T->ntets;
    T->ntets += (uint32_t)want;
    W->fresh_end = T->ntets;
    dt_round_unlock(W->round);
    return 0;
  }
  if (T->cap_tets - T->ntets < want) { /* geometric growth: a chunk is no reason to copy */
    size_t total = T->cap_tets + T->cap_tets / 8;
    if (total < (size_t)T->ntets + want) total = (size_t)T->ntets + want;
    if (dt_reserve_total(T, total)) return -1;
  }
  W->fresh = T->ntets;
  T->ntets += (uint32_t)want;
  W->fresh_end = T->ntets;
  return 0;
}

void dt_pool_return(dt_tess *T, dt_worker *W) {
  if (W->fresh_end == T->ntets) /* the end of the slots: given back */
    T->ntets = W->fresh_end = W->fresh;
  while (W->fresh < W->fresh_end) pool_kill(W, T->vert, T->adj, W->fresh++);
  if (T->free_head == DT_NONE) { /* W's list as it is (the order its kills left) */
    T->free_head = W->free_head;
    T->nfree = W->nfree;
    W->free_head = DT_NONE;
  }
  while (W->free_head != DT_NONE) {
    uint32_t t = W->free_head;
    W->free_head = T->adj[4 * (size_t)t];
    T->adj[4 * (size_t)t] = T->free_head;
    T->free_head = t;
    T->nfree++;
  }
  W->nfree = 0;
  T->nghost = (uint32_t)((int64_t)T->nghost + W->dghost);
  W->dghost = 0;
}

/* ---------------------------------------------------------------- ghosts */

/* New tets are made as (a, b, c, p); a new tet that contains INF at position
 * q < 3 is rotated by an even permutation so that INF is last. perm[k] = old
 * position of the new vertex k; face k of the result is old face perm[k]. */
static const uint8_t ghost_perm[3][4] = {{1, 3, 2, 0}, {0, 2, 3, 1}, {0, 3, 1, 2}};

static void normalize_ghost(dt_tess *T, uint32_t t, int q) {
  uint32_t *tv = T->vert + 4 * t, *ta = T->adj + 4 * t;
  uint32_t ov[4], oa[4];
  memcpy(ov, tv, sizeof ov);
  memcpy(oa, ta, sizeof oa);
  uint8_t of = T->flags ? T->flags[t] : 0, nf = (uint8_t)(of & ~DT_F_CONSTRAINTS);
  const uint8_t *perm = ghost_perm[q];
  for (int k = 0; k < 4; k++) {
    tv[k] = ov[perm[k]];
    ta[k] = oa[perm[k]];
    if (of & (1u << perm[k])) nf |= (uint8_t)(1u << k);
  }
  if (T->flags) T->flags[t] = nf;
  for (int k = 0; k < 4; k++) T->adj[ta[k]] = 4 * t + (uint32_t)k;
}

/* ---------------------------------------------------------------- retriangulate */

/* Replaces the cavity in W's scratch by the cone from pid over its boundary.
 * build: phase 1 (W's private pool, no flags, no vertex map). Room for the
 * new slots is made first, so a failure changes nothing. */
static inline cdt3_status fill_cavity(dt_tess *T, dt_worker *W, uint32_t pid, int build) {
  dt_scratch *s = &W->s;
  size_t nb = s->nbf, nc = s->ncav;
  if (!build && nb > nc && dt_reserve_tets(T, nb - nc)) return CDT3_ELIMIT;
  if (s->cap_newt < nb && dt_wgrow(T, W, (void **)&s->newt, &s->cap_newt, nb, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  if (hash_prepare(T, W, 3 * nb)) return CDT3_ELIMIT;
  /* Phase 1 glues the new tets by local vertex ids (no probing for edges):
   * its cavity is a ball, so the boundary is a triangulated sphere with
   * nb / 2 + 2 vertices, and every directed boundary edge belongs to exactly
   * one boundary face, its reverse to the neighbouring one. Larger cavities,
   * and the later phases, use the edge hash (prepared above, so switching to
   * it midway needs no allocation). */
  dt_glue *G = NULL;
  if (build && nb / 2 + 2 <= DT_GLUE_MAX) {
    if (!s->glue) {
      if (!(s->glue = dt_walloc(T, W, sizeof *s->glue))) return CDT3_ELIMIT;
      memset(s->glue->vkey, 0, sizeof s->glue->vkey);
    }
    G = s->glue;
  }
  uint32_t nl = 0;
  uint32_t *vert = T->vert, *adj = T->adj;
  uint8_t *flags = build ? NULL : T->flags;
  int64_t dghost = build ? -(int64_t)s->ncavghost : 0; /* grow_build counted them */
  if (!build)
    for (size_t k = 0; k < nc; k++) dghost -= vert[4 * (size_t)s->cav[k] + 3] == DT_INF;
  /* Slots: the cavity's first, then fresh ones. The boundary records hold
   * everything we need from the old tets, so a slot can be overwritten as
   * soon as it is taken. New ghosts are listed in outl (free by now) and
   * rotated after all gluing (rotation rewires neighbours). */
  size_t nghost = 0;
  uint32_t finite = DT_NONE;
  int ghosts = !build || s->ncavghost; /* a face through INF is a ghost's face */
  for (size_t k = 0; k < nb; k++) {
    dt_bface *f = &s->bf[k];
    uint32_t t = k < nc ? s->cav[k] : build ? pool_slot(W, adj) : dt_new_slot(T);
    s->newt[k] = t;
    uint32_t *tv = vert + 4 * (size_t)t;
    tv[0] = f->v[0];
    tv[1] = f->v[1];
    tv[2] = f->v[2];
    tv[3] = pid;
    adj[4 * (size_t)t + 3] = f->outer;
    adj[f->outer] = 4 * t + 3;
    if (flags) flags[t] = (uint8_t)(f->flag << 3);
    if (G) {
      int l0 = glue_lid(G, f->v[0], &nl), l1 = glue_lid(G, f->v[1], &nl), l2 = glue_lid(G, f->v[2], &nl);
      if ((l0 | l1 | l2) >= 0) {
        uint32_t *e = G->gedge;
        e[l1 * DT_GLUE_MAX + l2] = 4 * t + 0;
        e[l2 * DT_GLUE_MAX + l0] = 4 * t + 1;
        e[l0 * DT_GLUE_MAX + l1] = 4 * t + 2;
        f->inner = (uint32_t)l0 | (uint32_t)l1 << 8 | (uint32_t)l2 << 16; /* for the second pass */
      } else { /* more boundary vertices than a sphere has: the hash, from the start */
        G = NULL;
        for (size_t j = 0; j <= k; j++) hash_glue_face(s, adj, &s->bf[j], s->newt[j]);
      }
    } else {
      hash_glue_face(s, adj, f, t);
    }
    if (ghosts && (f->v[0] == DT_INF || f->v[1] == DT_INF || f->v[2] == DT_INF)) {
      /* outl held at least as many entries (every ghost of the cone sits on
       * a ghost outside or inside the cavity) but grows if not */
      if (nghost == s->cap_outl &&
          dt_wgrow(T, W, (void **)&s->outl, &s->cap_outl, nghost + 1, sizeof(uint32_t)))
        return CDT3_ELIMIT;
      s->outl[nghost++] = (uint32_t)k;
    } else if (finite == DT_NONE) {
      finite = t;
    }
  }
  if (G) { /* second pass: each face through p meets the reverse of its edge */
    const uint32_t *e = G->gedge;
    for (size_t k = 0; k < nb; k++) {
      uint32_t t = s->newt[k], l = s->bf[k].inner;
      uint32_t l0 = l & 0xFF, l1 = (l >> 8) & 0xFF, l2 = l >> 16;
      adj[4 * (size_t)t + 0] = e[l2 * DT_GLUE_MAX + l1];
      adj[4 * (size_t)t + 1] = e[l0 * DT_GLUE_MAX + l2];
      adj[4 * (size_t)t + 2] = e[l1 * DT_GLUE_MAX + l0];
    }
  }
  if (s->glue)
    for (uint32_t i = 0; i < nl; i++) s->glue->vkey[s->glue->gpos[i]] = 0;
  for (size_t k = nb; k < nc; k++) {
    if (build)
      pool_kill(W, vert, adj, s->cav[k]);
    else
      dt_kill_slot(T, s->cav[k]);
  }
  for (size_t g = 0; g < nghost; g++) {
    const dt_bface *f = &s->bf[s->outl[g]];
    int q = f->v[0] == DT_INF ? 0 : f->v[1] == DT_INF ? 1 : 2;
    normalize_ghost(T, s->newt[s->outl[g]], q);
  }
  dghost += (int64_t)nghost;
  if (build) {
    W->dghost += dghost;
  } else {
    T->nghost = (uint32_t)((int64_t)T->nghost + dghost);
    if (T->vtet) {
      for (size_t k = 0; k < nb; k++) {
        uint32_t t = s->newt[k];
        int ghost = vert[4 * t + 3] == DT_INF;
        for (int i = 0; i < 4; i++) {
          uint32_t v = vert[4 * t + i];
          if (v != DT_INF && (!ghost || T->vtet[v] == DT_NONE)) T->vtet[v] = t;
        }
      }
    }
    T->last = finite;
  }
  W->last = finite;
  W->n_cavity_tets += nc;
  W->n_new_tets += nb;
  W->n_inserted++;
  return CDT3_OK;
}

/* ---------------------------------------------------------------- phase 1 */

/* Removes the search marks (DT_M_*) from the tets listed as outside, and
 * from the cavity's when cavity is set. */
static void clear_marks(dt_tess *T, dt_worker *W, int cavity) {
  dt_scratch *s = &W->s;
  for (size_t k = 0; k < s->nout; k++) T->vert[4 * (size_t)s->outl[k]] &= DT_M_ID;
  s->nout = 0;
  if (cavity)
    for (size_t k = 0; k < s->ncav; k++) T->vert[4 * (size_t)s->cav[k]] &= DT_M_ID;
}

/* Makes room for need cavity tets in phase 1's search: the faces to look
 * across (cfrom), and the cavity list at least as many (cap_cav >=
 * cap_cfrom, the search checks the latter). */
static cdt3_status grow_cav(dt_tess *T, dt_worker *W, size_t need) {
  dt_scratch *s = &W->s;
  if (dt_wgrow(T, W, (void **)&s->cfrom, &s->cap_cfrom, need, 1) ||
      dt_wgrow(T, W, (void **)&s->cav, &s->cap_cav, s->cap_cfrom, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  return CDT3_OK;
}

/* The phase-1 cavity search: no blocking, breadth first over the cavity list
 * itself (no separate stack), the four neighbours' vertices prefetched
 * together. The marks live in the two top bits of vert[4t] (DT_M_CAVITY,
 * DT_M_OUTSIDE; vertex ids are below 2^30 and position 0 is never INF), which
 * the search reads anyway, instead of flags[]: one cache line less per
 * neighbour. The cavity's marks disappear when fill_cavity overwrites its
 * slots; clear_marks removes the others. Returns 0, 1 when the cavity reaches
 * a tet W does not own (owner; marks cleared), -1 out of memory (marks
 * cleared). */
static inline int grow_build(dt_tess *T, dt_worker *W, uint32_t start, const double *p,
                             uint32_t pid, int owner) {
  dt_scratch *s = &W->s;
  uint32_t *vert = T->vert, *adj = T->adj;
  const double *xyz = T->xyz;
  const double seps5 = T->seps5;
  uint64_t decided = 0;
  size_t ncav = 0, nout = 0, nbf = 0;
  int rc = 0;
  size_t ncg = vert[4 * (size_t)start + 3] == DT_INF; /* ghosts in the cavity */
  s->cav[ncav++] = start;
  s->cfrom[0] = 0xF; /* every face to look across */
  vert[4 * (size_t)start] |= DT_M_CAVITY;
  {
    const uint32_t *ta = adj + 4 * (size_t)start;
    for (int i = 0; i < 4; i++) DT_PREFETCH(vert + 4 * (size_t)(ta[i] >> 2));
  }
  for (size_t k = 0; k < ncav && !rc; k++) {
    uint32_t t = s->cav[k];
    const uint32_t *ta = adj + 4 * (size_t)t;
    uint32_t a[4] = {ta[0], ta[1], ta[2], ta[3]};
    /* the neighbours of the next cavity tet, one step ahead (this tet's were
     * requested a step ago) */
    if (k + 1 < ncav) {
      const uint32_t *tb = adj + 4 * (size_t)s->cav[k + 1];
      DT_PREFETCH(vert + 4 * (size_t)(tb[0] >> 2));
      DT_PREFETCH(vert + 4 * (size_t)(tb[1] >> 2));
      DT_PREFETCH(vert + 4 * (size_t)(tb[2] >> 2));
      DT_PREFETCH(vert + 4 * (size_t)(tb[3] >> 2));
    }
    /* the faces to look across: all but the one t was entered through (the
     * cavity tet on the other side needs no look), in increasing order */
    for (unsigned m = s->cfrom[k]; m; m &= m - 1) {
      int i = __builtin_ctz(m);
      uint32_t n = a[i] >> 2;
      uint32_t *nv = vert + 4 * (size_t)n;
      uint32_t v0 = nv[0];
      if (v0 & DT_M_CAVITY) continue;
      if (!(v0 & DT_M_OUTSIDE)) {
        int in;
        if (nv[3] == DT_INF) {
          in = dt_conflict(T, &W->pst, nv, p, pid);
        } else {
          int sg = pred_insphere_filter_s(xyz + 3 * (size_t)v0, xyz + 3 * (size_t)nv[1],
                                          xyz + 3 * (size_t)nv[2], xyz + 3 * (size_t)nv[3], p,
                                          seps5);
          if (sg == 1 || sg == -1) {
            decided++;
            in = sg > 0;
          } else {
            in = dt_conflict(T, &W->pst, nv, p, pid);
          }
        }
        if (in) {
          if (owner && !dt_own_t(T, W, nv)) {
            rc = 1;
            break;
          }
          if (ncav == s->cap_cfrom && grow_cav(T, W, ncav + 1)) {
            rc = -1;
            break;
          }
          nv[0] = v0 | DT_M_CAVITY;
          ncg += nv[3] == DT_INF;
          DT_PREFETCH(adj + 4 * (size_t)n); /* read when n's turn comes */
          s->cfrom[ncav] = (uint8_t)(0xF & ~(1u << (a[i] & 3)));
          s->cav[ncav++] = n;
          continue;
        }
        if (nout == s->cap_outl &&
            dt_wgrow(T, W, (void **)&s->outl, &s->cap_outl, nout + 1, sizeof(uint32_t))) {
          rc = -1;
          break;
        }
        nv[0] = v0 | DT_M_OUTSIDE;
        DT_PREFETCH(adj + 4 * (size_t)n); /* fill_cavity will write there */
        s->outl[nout++] = n;
      }
      if (nbf == s->cap_bf && dt_wgrow(T, W, (void **)&s->bf, &s->cap_bf, nbf + 1, sizeof(dt_bface))) {
        rc = -1;
        break;
      }
      dt_bface *f = &s->bf[nbf++];
      const uint32_t *tv = vert + 4 * (size_t)t;
      uint32_t w[4] = {tv[0] & DT_M_ID, tv[1], tv[2], tv[3]};
      const uint8_t *fv = dt_face_vert[i];
      f->v[0] = w[fv[0]];
      f->v[1] = w[fv[1]];
      f->v[2] = w[fv[2]];
      f->outer = a[i]; /* inner and flag: phase 1 needs neither */
    }
  }
  s->ncavghost = ncg;
  s->ncav = ncav;
  s->nout = nout;
  s->nbf = nbf;
  W->pst.n[PRED_K_INSPHERE][PRED_S_FILTER] += decided;
  if (rc) clear_marks(T, W, 1);
  return rc;
}

static inline int same_point(const double *p, const double *q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

static inline int build_insert(dt_tess *T, dt_worker *W, uint32_t r, uint32_t *dupv, int owner) {
  dt_scratch *s = &W->s;
  const double *p = T->xyz + 3 * (size_t)r;
  uint32_t t = dt_walk_in(T, W, p, W->last, T->seps3, owner); /* p is in the box */
  if (t == DT_NONE) return DT_INS_DEFER;
  const uint32_t *tv = T->vert + 4 * (size_t)t;
  if (tv[3] != DT_INF) {
    for (int k = 0; k < 4; k++)
      if (same_point(T->xyz + 3 * (size_t)tv[k], p)) {
        *dupv = tv[k];
        return DT_INS_DUP;
      }
  }
  if (s->cap_cfrom < 64 && grow_cav(T, W, 64)) return DT_INS_ERROR;
  int rc = grow_build(T, W, t, p, r, owner);
  if (rc) return rc > 0 ? DT_INS_DEFER : DT_INS_ERROR;
  if (s->nbf > s->ncav) {
    rc = dt_pool_reserve(T, W, s->nbf - s->ncav);
    if (rc) {
      clear_marks(T, W, 1);
      return rc > 0 ? DT_INS_DEFER : DT_INS_ERROR;
    }
  }
  clear_marks(T, W, 0);
  if (fill_cavity(T, W, r, 1)) { /* out of memory before anything changed */
    for (size_t k = 0; k < s->ncav; k++) T->vert[4 * (size_t)s->cav[k]] &= DT_M_ID;
    return DT_INS_ERROR;
  }
  return DT_INS_DONE;
}

int dt_build_insert(dt_tess *T, dt_worker *W, uint32_t r, uint32_t *dupv) {
  return W->owner ? build_insert(T, W, r, dupv, 1) : build_insert(T, W, r, dupv, 0);
}

/* ---------------------------------------------------------------- later phases */

cdt3_status dt_insert_at(dt_tess *T, uint32_t pid, uint32_t start, const dt_insert_opt *opt,
                         dt_insert_res *res) {
  dt_scratch *s = &T->w->s;
  if (s->cap_stack < 64 && dt_grow(T, (void **)&s->stack, &s->cap_stack, 64, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  if (s->cap_cav < 64 && dt_grow(T, (void **)&s->cav, &s->cap_cav, 64, sizeof(uint32_t)))
    return CDT3_ELIMIT;
  cdt3_status st = dt_cavity_grow(T, start, pid, opt);
  if (st) {
    dt_cavity_clear(T, 1);
    return st;
  }
  int shrunk = 0;
  /* the stack must hold the whole cavity for the flood fill */
  if (dt_grow(T, (void **)&s->stack, &s->cap_stack, s->ncav + 1, sizeof(uint32_t))) {
    dt_cavity_clear(T, 1);
    return CDT3_ELIMIT;
  }
  if (dt_cavity_shrink(T, start, pid, opt, &shrunk, &st) || st) {
    dt_cavity_clear(T, 1);
    if (st) return st;
    const double *p = dt_point(T, pid);
    return core_error(T->ctx, CDT3_EFAIL,
                      "point %u (%.17g %.17g %.17g) lies on a blocked face of its tetrahedron", pid,
                      p[0], p[1], p[2]);
  }
  dt_cavity_clear(T, 0);
  if (res) {
    res->removed = (uint32_t)s->ncav;
    res->created = (uint32_t)s->nbf;
    res->shrunk = shrunk;
  }
  st = fill_cavity(T, T->w, pid, 0);
  if (st) /* out of memory before anything changed (reserve comes first) */
    for (size_t k = 0; k < s->ncav; k++) T->flags[s->cav[k]] &= (uint8_t)~DT_F_CAVITY;
  return st;
}

cdt3_status dt_insert(dt_tess *T, const double p[3], const dt_insert_opt *opt,
                      dt_insert_res *res) {
  dt_insert_opt dflt = {DT_NONE, 0, NULL, NULL};
  dt_insert_res lres;
  if (!opt) opt = &dflt;
  if (!res) res = &lres;
  memset(res, 0, sizeof *res);
  res->vid = res->duplicate_of = DT_NONE;
  if (T->ntets == 0) return core_error(T->ctx, CDT3_EFAIL, "dt_insert: no tetrahedralization yet");
  cdt3_status st = dt_scratch_init(T);
  if (st) return st;
  uint32_t tet;
  int i1, i2;
  dt_loc loc = dt_locate(T, p, opt->hint, &tet, &i1, &i2);
  if (loc == DT_LOC_VERTEX) {
    res->duplicate_of = T->vert[4 * tet + i1];
    return CDT3_OK;
  }
  uint32_t vid;
  if ((st = dt_append_point(T, p, &vid))) return st;
  st = dt_insert_at(T, vid, tet, opt, res);
  if (st) {
    T->npoints--; /* the point was not inserted: drop it again */
    return st;
  }
  res->vid = vid;
  return CDT3_OK;
}
