/* ct.h -- the constrained tetrahedralization: the one object that phases 1-3,
 * carving and classic work on (internal).
 *
 * A ct holds
 *   T        the tetrahedralization (algo/delaunay: flat arrays, ghost tets,
 *            per-face constraint bits, the vertex -> tet map), owned;
 *   segs     the subsegments: each an edge {a, b} on prepared segment seg[i];
 *            a split subsegment is dead and replaced by its two halves;
 *   surf     the subfaces: triangles of the merged facets over point ids of T,
 *            counterclockwise in their facet's projection (ku, kv); a
 *            recovered subface (CT_S_DONE) is a face of T with its
 *            constraint bit set, and every constraint face of T is one;
 *   prov     each Steiner point's provenance: its kind (cdt3_point_kind) and
 *            carrier (the prepared segment of a segment point, the merged
 *            facet of a facet point, CT_NONE for an interior point);
 *   fs       the facet triangulations (2D CDTs) that phase 2 keeps in step with
 *            its Steiner points and phase 3 takes its first subfaces from;
 *            freed once the subfaces exist (NULL afterwards).
 * Invariant between the steps of every phase (ct_check, CT_CHECK_DELAUNAY):
 * every face of T between two finite tets that is not a constraint face is
 * locally Delaunay (the apex of either tet is not strictly inside the
 * circumsphere of the other). Phases 1 and 2 keep T Delaunay; phase 3 keeps
 * it constrained Delaunay.
 *
 * Phases are functions on a ct (seg_recover in segrec.h, fr_recover in
 * recover.h, cv_carve in carve.h); the module owns the stores and their
 * consistency, the phases own their working state.
 */
#ifndef CDT3_CT_H
#define CDT3_CT_H

#include "cdt2d.h"
#include "delaunay.h"
#include "prep.h"

#define CT_NONE UINT32_MAX

/* ---------------------------------------------------------------- tools */

/* Open-addressing hash from a key of three 32-bit words to a value (< CT_NONE,
 * which marks an empty slot): linear probing, deletion by backward shift (no
 * tombstones), any capacity; rebuilt when its keys would fill 7/10 of the
 * slots, to twice the keys. */
typedef struct ct_hash {
  uint32_t *slot; /* 4 per slot: the key's 3 words, the value (CT_NONE empty) */
  size_t cap, n;
} ct_hash;

cdt3_status ct_hash_put(cdt3_ctx *ctx, ct_hash *h, uint32_t a, uint32_t b, uint32_t c, uint32_t val);
/* Room for n more keys without a rebuild. */
cdt3_status ct_hash_reserve(cdt3_ctx *ctx, ct_hash *h, size_t n);
/* The value of key (a, b, c), or CT_NONE. */
uint32_t ct_hash_get(const ct_hash *h, uint32_t a, uint32_t b, uint32_t c);
void ct_hash_del(ct_hash *h, uint32_t a, uint32_t b, uint32_t c);
/* Empties h (a large table is freed, so that clearing stays cheap). */
void ct_hash_clear(cdt3_ctx *ctx, ct_hash *h);
void ct_hash_free(cdt3_ctx *ctx, ct_hash *h);
cdt3_status ct_hash_copy(cdt3_ctx *ctx, const ct_hash *src, ct_hash *dst);

/* Growable array of ids. */
typedef struct ct_vec {
  uint32_t *a;
  size_t n, cap;
} ct_vec;

/* Appends x to v (growing it); CDT3_ENOMEM when out of memory. */
cdt3_status ct_push(cdt3_ctx *ctx, ct_vec *v, uint32_t x);
static inline cdt3_status ct_push2(cdt3_ctx *ctx, ct_vec *v, uint32_t x, uint32_t y) {
  cdt3_status s = ct_push(ctx, v, x);
  return s ? s : ct_push(ctx, v, y);
}
void ct_vec_free(cdt3_ctx *ctx, ct_vec *v);

/* ---------------------------------------------------------------- subsegments */

enum {
  CT_SEG_DEAD = 1,  /* split: replaced by its halves */
  CT_SEG_QUEUED = 2, /* in the working queue of the phase at work (its own use) */
  CT_SEG_WORK = 4   /* bits from here up belong to the phase at work */
};

/* An entry of a vertex's list of live subsegments: the next entry and the
 * subsegment's other end, side by side so that a walk reads both at once. */
typedef struct ct_seg_link {
  uint32_t next, other;
} ct_seg_link;

typedef struct ct_segs {
  uint32_t n;
  size_t cap;
  uint32_t *ab;   /* 2 per subsegment */
  uint32_t *seg;  /* prepared segment it lies on */
  uint8_t *flags; /* CT_SEG_* */
  ct_seg_link *link; /* 2 per subsegment: list entries 2j+side of ab[0], of ab[1] */
  uint32_t *tet;  /* per subsegment: a tet of T that held it when last found, or
                     CT_NONE (a hint: ct_seg_edge checks it before use) */
  uint32_t *head; /* per vertex: first list entry 2i+side, CT_NONE */
  size_t cap_head;
  ct_hash h;      /* (min, max, 0) -> live subsegment */
} ct_segs;

/* Adds the live subsegment {a, b} of prepared segment seg; *id may be NULL. */
cdt3_status ct_seg_add(cdt3_ctx *ctx, ct_segs *G, uint32_t a, uint32_t b, uint32_t seg, uint32_t *id);
/* Marks live subsegment i dead (out of the hash and the vertex lists). */
void ct_seg_kill(ct_segs *G, uint32_t i);
/* The live subsegment {a, b} (any order), or CT_NONE. */
static inline uint32_t ct_seg_find(const ct_segs *G, uint32_t a, uint32_t b) {
  return a < b ? ct_hash_get(&G->h, a, b, 0) : ct_hash_get(&G->h, b, a, 0);
}
/* First list entry e = 2i + side of vertex v's live subsegments (i the
 * subsegment, e / 2), CT_NONE: none. The next one is ct_seg_next, the other
 * end of i ct_seg_other (= G->ab[2 * (e / 2) + 1 - e % 2]). */
static inline uint32_t ct_seg_first(const ct_segs *G, uint32_t v) {
  return v < G->cap_head ? G->head[v] : CT_NONE;
}
static inline uint32_t ct_seg_next(const ct_segs *G, uint32_t e) { return G->link[e].next; }
static inline uint32_t ct_seg_other(const ct_segs *G, uint32_t e) { return G->link[e].other; }

/* ---------------------------------------------------------------- subfaces */

enum {
  CT_S_DEAD = 1, /* replaced (split, flipped or remeshed); ids are never reused */
  CT_S_DONE = 2, /* recovered: a face of T with its constraint bit set */
  CT_S_WORK = 4  /* bits from here up belong to the phase at work */
};

typedef struct ct_surf {
  uint32_t n;
  size_t cap;
  uint32_t *v;   /* 3 per subface, counterclockwise in its facet's projection */
  uint32_t *fct; /* merged facet */
  uint8_t *fl;   /* CT_S_* */
  uint32_t *tet; /* a tet of T on it when last found, or CT_NONE (a hint: ct_surf_face checks it) */
  ct_hash edge;  /* directed edge (facet, a, b) -> the live subface holding it */
  ct_hash face;  /* sorted vertex triple -> live subface */
  ct_hash cof;   /* (facet, vertex, 0): the vertex belongs to that facet */
  uint32_t nfct;
  int8_t *ku, *kv; /* per facet: the projection's kept coordinates */
  ct_vec *list;    /* per facet: its subface ids (dead ones included) */
} ct_surf;

/* ---------------------------------------------------------------- the object */

typedef struct ct {
  cdt3_ctx *ctx;
  const plc_prep *pp; /* not owned; must outlive the ct */
  dt_tess T;
  ct_segs segs;
  ct_surf surf;
  uint8_t *kind;      /* per Steiner point (id - T.ninput): cdt3_point_kind */
  uint32_t *carrier;  /* per Steiner point: see the file comment */
  size_t cap_prov;
  fct_set *fs;        /* owned; NULL once phase 3 has its subfaces */
  uint64_t seed;
} ct;

/* Starts a ct on prepared PLC pp: T holds pp's points (no tets yet), no
 * subsegments or subfaces; fs (may be NULL) is owned by c from now on, also
 * when this fails. c is always safe to ct_free afterwards. */
cdt3_status ct_init(ct *c, const plc_prep *pp, fct_set *fs, uint64_t seed);
void ct_free(ct *c);
/* A deep copy of src into dst (fresh; ct_free it). */
cdt3_status ct_copy(const ct *src, ct *dst);

/* Phase 1: the Delaunay tetrahedralization of the points (rank: tie-break
 * ranks, see dt_set_rank, or NULL; points merged into another are left out,
 * dt_set_skip), vertex map built; then one subsegment per prepared segment. */
cdt3_status ct_delaunay(ct *c, const uint32_t *rank, int threads);

/* Steiner point v (>= T.ninput) gets its provenance. */
cdt3_status ct_set_prov(ct *c, uint32_t v, uint8_t kind, uint32_t carrier);
/* Kind of point v (CDT3_POINT_INPUT for input points). */
uint8_t ct_kind(const ct *c, uint32_t v);
/* Carrier of point v (CT_NONE for input and interior points). */
uint32_t ct_carrier(const ct *c, uint32_t v);

/* ---- subfaces */
/* Facet f gets its projection (ku, kv: the kept coordinates, counterclockwise
 * agreeing with its orientation). */
void ct_surf_set_proj(ct *c, uint32_t f, int ku, int kv);
/* Appends the live subface (a, b, c) of facet f, counterclockwise in f's
 * projection, not recovered; *id may be NULL. CDT3_EFAIL when one of its
 * directed edges already has a live subface of f, or when a live subface
 * (of any facet) has the same three vertices: live subfaces and faces of T
 * stay one to one, so no triangle is ever a subface of two facets. That
 * happens on a valid but nearly folded input: two facets sharing a segment
 * lie on the same side of it in their common projection (a dihedral angle
 * near 0: a sliver folded onto its neighbour), and the segment's Steiner
 * points, rounded off its line, make a flat triangle of three consecutive
 * ones that both facets' triangulations contain; the mesh would hold it
 * twice (once per orientation) and be no valid surface, so it is refused
 * (the message says so) the moment the second copy would be made. */
cdt3_status ct_surf_add(ct *c, uint32_t f, uint32_t a, uint32_t b, uint32_t cc, uint32_t *id);
/* Room in the subface tables for n more subfaces of triangles (their
 * edges, faces and facet vertices) without a rebuild. */
cdt3_status ct_surf_reserve(ct *c, size_t n);
/* Subface s dies; a recovered one's constraint bit in T is cleared. */
void ct_surf_kill(ct *c, uint32_t s);
/* The live subface with vertices {a, b, c}, or CT_NONE. */
uint32_t ct_surf_find(const ct_surf *S, uint32_t a, uint32_t b, uint32_t cc);
/* The live subface of facet f holding the directed edge a -> b, or CT_NONE. */
static inline uint32_t ct_surf_dedge(const ct_surf *S, uint32_t f, uint32_t a, uint32_t b) {
  return ct_hash_get(&S->edge, f, a, b);
}
/* The live subface of the same facet across the edge opposite corner i of s. */
uint32_t ct_surf_across(const ct_surf *S, uint32_t s, int i);
/* Vertex v belongs to facet f (combinatorially: co-facet). */
static inline int ct_cofacet(const ct_surf *S, uint32_t f, uint32_t v) {
  return v != DT_INF && ct_hash_get(&S->cof, f, v, 0) != CT_NONE;
}
cdt3_status ct_surf_add_vertex(ct *c, uint32_t f, uint32_t v);
/* Once the subfaces are final (after phase 3): frees the tables only their
 * editing needs -- the directed-edge table, facet membership, the per-facet
 * lists. Afterwards S->v, S->fct, S->fl and ct_surf_find stay valid;
 * ct_surf_add, ct_surf_add_vertex, ct_surf_dedge, ct_surf_across and
 * ct_cofacet must not be used. */
void ct_surf_seal(ct *c);
/* Marks s recovered when it is a face of T (constraint bit set): 1, else 0. */
int ct_surf_mark(ct *c, uint32_t s);
/* Clears the recovered state of s and its constraint bit. */
void ct_surf_unmark(ct *c, uint32_t s);
/* Subface s as a face of T: 1 with a tet *t and its face index *i, else 0.
 * Tries the tet it was last found on first (its vertices decide), then
 * dt_find_face; remembers the tet. */
int ct_surf_face(ct *c, uint32_t s, uint32_t *t, int *i);
/* orient2d of points a, b, c of T in facet f's projection. */
int ct_orient2d(const ct *c, uint32_t f, uint32_t a, uint32_t b, uint32_t cc);

/* ---- queries */
/* 1 when {a, b} is an edge of T. */
int ct_has_edge(ct *c, uint32_t a, uint32_t b);
/* Live subsegment g as an edge of T: 1 with a tet *t holding it and the
 * corners *ia, *ib of its ends ab[2g], ab[2g+1], else 0. With a hint as
 * ct_surf_face. */
int ct_seg_edge(ct *c, uint32_t g, uint32_t *t, int *ia, int *ib);
/* The ring of tets around edge ab of T into *out (grown as needed), *n of
 * them: 1; 0 when ab is no edge of T; -1 when out of memory. */
int ct_ring(ct *c, uint32_t a, uint32_t b, ct_vec *out, uint32_t *n);
/* ct_ring of live subsegment g, found with ct_seg_edge. */
int ct_seg_ring(ct *c, uint32_t g, ct_vec *out, uint32_t *n);
/* Message prefix "NAME:LINE: facet F" of merged facet f. */
const char *ct_facet_name(const ct *c, uint32_t f, char *buf, size_t n);

/* ---------------------------------------------------------------- checks */

/* Layers of ct_check; each includes the ones before. */
typedef enum ct_level {
  CT_CHECK_COMB = 1,        /* adjacency symmetric and consistent, ghosts close the hull,
                               vertex map, constraint bits equal on both sides */
  CT_CHECK_ORIENT = 2,      /* every finite tet positively oriented (exact) */
  CT_CHECK_CONSTRAINTS = 3, /* every live subsegment an edge; every recovered subface a
                               constraint face and every constraint face a recovered
                               subface */
  CT_CHECK_DELAUNAY = 4     /* every non-constraint face between finite tets locally
                               Delaunay (exact, ties allowed) */
} ct_level;

typedef struct ct_witness {
  ct_level level;   /* the layer that failed */
  uint32_t tet;     /* the tet (or CT_NONE) */
  int face;         /* its face, or -1 */
  uint32_t v[4];    /* vertices involved (CT_NONE where unused) */
  char what[160];   /* one line */
} ct_witness;

/* Checks c up to level: the number of violations of the first layer that has
 * any (0: all hold); w (may be NULL) gets the first one. Read-only; the
 * Delaunay layer costs one exact insphere per interior face. */
uint64_t ct_check(ct *c, ct_level level, ct_witness *w);
/* The Delaunay layer restricted to faces between two tets t, u with
 * keep[t] && keep[u] (keep NULL: all finite tets). */
uint64_t ct_count_nondelaunay(const ct *c, const uint8_t *keep, ct_witness *w);

#endif
