/* vf_verify.h -- the verifier's run: options, the state every check reads and
 * fills, the per-check results, and one entry point per check. Checks run in
 * the order P V T S F D N R; each states which earlier checks it needs and is
 * reported SKIP when one of them did not pass. P (the PLC is valid) reads only
 * the PLC, and every other check needs it. */
#ifndef VF_VERIFY_H
#define VF_VERIFY_H

#include "vf_mesh.h"
#include "vf_num.h"
#include "vf_plc.h"
#include "vf_topo.h"

#include <stdint.h>

enum { VF_PASS = 0, VF_FAIL = 1, VF_SKIP = 2 };
enum { VF_CP, VF_CV, VF_CT, VF_CS, VF_CF, VF_CD, VF_CN, VF_CR, VF_NCHECKS };
#define VF_CHECK_NAMES "PVTSFDNR"

typedef struct vf_opts {
  double tol_rel;        /* Steiner deviation tolerance, relative to the PLC bbox diagonal */
  double merge_tol;      /* coplanarity tolerance of the facet-merge criterion */
  double merge_angle;    /* > 0: also merge facets within this dihedral angle of flat
                            (degrees, TetGen's rule; vf_angle.h); 0 off */
  int hull;              /* 1: the mesh is the CDT of the convex hull (no carving) */
  int quiet;
  const struct vf_json *stats; /* the mesher's stats (N compares), or NULL */
  const char *dump_d;    /* when set, D writes each non-Delaunay face there */
  int threads;           /* threads for the large loops (>= 1); results do not depend on it */
  int ignore_claims;     /* 1: search as for a foreign mesh even when the mesher's claims
                            (PREFIX.claims) are there */
  int no_filter;         /* 1: no floating-point filter (num.filter_ok = 0): every
                            predicate and criterion decided exactly; every facet
                            tiled in full (no one-triangle shortcut) */
  int plc_only;          /* run P alone (the mesh is not read: an empty one is given) */
  int skip_p;            /* tests only: P counts as held without running, so that the
                            mesh checks can be exercised on a PLC that is itself invalid */
} vf_opts;

typedef struct vf_result {
  int status;            /* VF_PASS, VF_FAIL, VF_SKIP */
  uint64_t nfail;        /* violations found */
  char info[512];        /* counts, "k=v k=v" */
  char witness[640];     /* the first violation: ids and coordinates */
  char skip[64];         /* why not run */
  double seconds;
} vf_result;

/* Vertex classes found by the verifier (per mesh point). */
enum { VF_K_INPUT = 0, VF_K_SEGMENT = 1, VF_K_FACET = 2, VF_K_INTERIOR = 3,
       VF_K_UNUSED = 4 };

typedef struct vf_state {
  const vf_opts *opt;
  const vf_plc *plc;
  const vf_mesh *mesh;
  vf_num num;
  int claims;            /* the mesher's claims are checked instead of searched for */
  double diag;           /* PLC bbox diagonal (mesh's when the PLC has < 2 points) */
  double tol_abs;        /* tol_rel * diag: reported only (tolerances are per carrier) */

  /* V */
  uint32_t *plc2mesh;    /* per PLC point (canonical ones meaningful) */
  uint32_t *mesh2plc;    /* per mesh point: canonical PLC id, or VF_NONE for Steiner */
  uint8_t *used;         /* per mesh point: referenced by a tetrahedron */
  int ids_ok;            /* every tet/face/edge id valid, tets with 4 distinct ids */

  /* T */
  vf_topo topo;
  int topo_ok;

  /* S: per segment its chain of mesh vertices a .. b */
  uint32_t *chain_off;   /* nsegs+1 */
  uint32_t *chain;       /* mesh ids */
  uint8_t *seg_state;    /* 0 present, 1 merged away, 2 missing (failure), 3 present
                            between facets that may be merged: not a constraint,
                            4 absent and outside the closed domain (carved mode; its
                            chain is the bare pair a, b, no mesh edge) */
  uint32_t *vseg;        /* per mesh point: segment it is a Steiner point of, or VF_NONE */
  uint32_t nmerged, nmerged_present;
  uint32_t nmerged_angle; /* of nmerged: by --merge-angle only */
  uint32_t nunmerged_unsafe; /* mergeable segments of members whose group is no planar
                                region, taken as constraints outside the mesh (S) */
  int merge_audit;        /* S and F keep the unsafe members of merged groups apart
                             (vf_maudit.h; a retry without claims when F fails) */
  int audit_unsafe;       /* S found unsafe members in the groups joined across the
                             mergeable segments (so that retry can change something) */
  int walk_finest;        /* the walk tries b last (vf_check_s.c) */
  uint32_t nwalk_choices; /* segments whose walk could take b or a Steiner point */
  double merge_angle_dev; /* their largest deviation from flat, degrees */
  double seg_dev_abs, merge_dev_rel;
  /* subsegments: sorted keys (min << 32 | max) and their segment ids */
  size_t nsub;
  uint64_t *sub_key;
  uint32_t *sub_seg;

  /* F */
  uint32_t *fgroup;      /* per facet: its group (smallest facet id of the group) */
  uint8_t *vfacet;       /* per mesh point: 1 when a vertex of an attributed subface */
  double facet_dev_abs;
  uint32_t nmerged_groups;
  int joined_mode;       /* F passed joining mergeable chains: 0 no, 1 ignored ones, 2 all */

  /* D */
  uint64_t nondelaunay;

  /* N */
  uint8_t *kind;         /* per mesh point, VF_K_* */
  uint64_t nkind[5];

  /* R */
  uint64_t region_bad;   /* tets whose attribute contradicts their cell's region */

  /* per facet its exact Newell normal (vf_facet_newell), computed once */
  mpq_t *fnorm;           /* 3 per facet */
  uint8_t *fnorm_ok;

  vf_result res[VF_NCHECKS];
} vf_state;

/* Runs every check on plc/mesh with opt; fills st (free it with vf_free).
 * Returns 0, or -1 when the run itself failed (out of memory): err says why. */
int vf_run(vf_state *st, const vf_opts *opt, const vf_plc *plc, const vf_mesh *mesh,
           char *err, size_t errlen);
void vf_free(vf_state *st);
/* 1 when every check passed. */
int vf_all_pass(const vf_state *st);

/* The checks; each fills st->res[its id]; -1 only on out of memory. */
int vf_check_p(vf_state *st); /* vf_check_p.c */
int vf_check_v(vf_state *st);
int vf_check_t(vf_state *st);
int vf_check_s(vf_state *st);
int vf_check_f(vf_state *st);
int vf_check_d(vf_state *st);
int vf_check_n(vf_state *st);
int vf_check_r(vf_state *st);

/* Result helpers: record one violation (the first one's witness is kept). */
void vf_fail(vf_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Adds src's violations to dst; src's first witness becomes dst's when dst had
 * none (merging per-chunk results in chunk order keeps the sequential witness). */
void vf_result_merge(vf_result *dst, const vf_result *src);
/* A scratch vf_num for one thread: same filter decision as src, counters 0;
 * vf_num_merge adds its counters to dst (then clear it with vf_num_clear). */
void vf_num_fork(vf_num *dst, const vf_num *src);
void vf_num_merge(vf_num *dst, const vf_num *src);
/* Appends " text" to r->info. */
void vf_info(vf_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Tolerances are local to the carrier, never the whole model's: a Steiner
 * point may be off its segment (S) or beyond its facet's slab (F) by at most
 * tol_rel times the carrier's size (the segment's length, the bounding-box
 * diagonal of the facet group's vertices) plus 2^VF_ULPS_LOG2 times the
 * largest coordinate magnitude of the carrier's vertices (rounding a point
 * to doubles costs ulps of its coordinates, whatever the carrier's size).
 * An isolated point far away enlarges no tolerance. */
#define VF_ULPS_LOG2 (-44)
double vf_carrier_tol(const vf_state *st, const double lo[3], const double hi[3]);
double vf_seg_tol(const vf_state *st, const double *a, const double *b);

/* The first index of S's sorted subsegment keys (min << 32 | max) at or
 * above key (st->nsub when none): the subsegment uv is there when
 * sub_key[i] == key. */
size_t vf_sub_lower(const vf_state *st, uint64_t key);

/* Facet f's exact Newell normal into out (initialized), computed on the
 * first call and kept (single-threaded callers). 0 ok, -1 out of memory. */
int vf_facet_normal(vf_state *st, uint32_t f, mpq_t out[3]);

/* Formats point p of the mesh as "id (x, y, z)" with 1-based-as-in-file ids. */
const char *vf_pt(const vf_state *st, uint32_t v, char *buf, size_t n);

#endif
