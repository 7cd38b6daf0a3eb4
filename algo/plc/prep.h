/* prep.h -- PLC preparation (internal): duplicate points merged, segments
 * derived from facet boundaries, nearly-coplanar facets merged, and the exact
 * validity checks. The prepared PLC is what phases 1-3 work on.
 *
 * Prepared PLC (plc_prep), all ids 0-based:
 *   points    the input's points, unchanged (plc->xyz). rep[i] is the
 *             representative of point i: the lowest id whose coordinates are
 *             exactly equal (-0 == +0). Every other array uses representatives:
 *             a point merged into another is never referenced again, by any
 *             phase (the Delaunay phase leaves it out: dt_set_skip).
 *   the PLC   pp->plc is the input, or when points coincide its collapsed copy
 *             (plc_collapse: the same points and facet ids, polygons and
 *             segments over representatives, what collapsed dropped).
 *   segments  the unordered pairs {a < b} that are an edge of a polygon of >= 2
 *             vertices of some input facet, or an explicit segment, minus those
 *             removed by facet merging; sorted by (a, b). Each knows the merged
 *             facets it lies on (CSR seg_fct), its marker (the explicit
 *             segment's marker if there is one, else the marker of the
 *             lowest-id input facet containing it), its source line and flags.
 *   facets    the merged facets, numbered by their lowest input facet id. A
 *             facet is a list of polygons over representatives (CSR fct_poly ->
 *             poly_vert -> vert) with hole points and the input facets it was
 *             made of (CSR fct_in). Its region is the union of its members'
 *             regions: polygons of a merged group are its remaining edges
 *             chained into simple closed loops (leftover edges as 2-vertex
 *             polygons) plus a 1-vertex polygon for each member vertex on no
 *             remaining edge. Singleton facets keep their input polygons.
 *   line facets  input facets whose polygons all have < 3 vertices enclose no
 *             area: they add segments (flag PLC_SEG_LINE, never removed) and
 *             vertices but no facet (in_fct[f] = PLC_NONE).
 *
 * Facet merging (the project's definition; cdt3-verify accepts every segment
 * it removes, by the same pair rules). A segment s is a merge candidate when
 * it is not explicit, lies on exactly two input facets F != G, both have
 * area, no hole points, equal markers, and F and G lie on opposite sides of s
 * (else they overlap: left to the facet checks). A candidate passes a pair
 * rule when
 *   (coplanarity, --merge-tol T) neither facet is thin (all its vertices
 *     within 2 T * L of one line, the line through a diameter found in two
 *     farthest-vertex steps: a sliver is within T of every plane through that
 *     line) and F u G is coplanar within T: with V the distinct vertices of F
 *     then of G (polygon order), c their centroid (sum / |V|), L the diagonal
 *     of their bounding box, nF (nG) the sum of F's (G's) polygon Newell
 *     normals, each polygon's sign chosen to agree (dot >= 0) with the
 *     facet's first polygon of largest norm, and n = nF + nG (nG negated when
 *     nF.nG < 0):   max over v in V of |(v - c) . n| / |n|  <=  T * L;
 *   or (dihedral angle, --merge-angle A > 0, TetGen's rule) F and G are
 *     triangles, neither is thin, and the angle between the directions
 *     into F and into G at s (uF = nF x (b - a) for the edge a -> b as F's
 *     polygon runs, likewise uG) is within A of 180 degrees (triangles only:
 *     the exact audit checks every triangle member of a group for folds).
 *   or (TetGen 1.4.2's coplanarity test, only when opt->merge is
 *     PLC_MERGE_TG142: `--algo classic`) F and G are triangles abc and abd,
 *     neither is thin, |det(b - a, c - a, d - a)| / l^3 <= T with l the mean
 *     length of the six edges of abcd, and (the bound cdt3-verify accepts)
 *     their dihedral angle is within A > 0 of flat as in the angle rule; a
 *     thin pair of triangles passes this test at a much larger deviation from
 *     a plane than the coplanarity rule allows (the volume scales with both
 *     heights), as it does in 1.4.2.
 * Newell normal of polygon v0..vk-1, on coordinates relative to v0:
 *     n = sum_i (v_i - v0) x (v_{i+1} - v0), indices mod k (double arithmetic
 *     in this order). Both tests run in floating point and refuse pairs within
 * a relative margin of 1e-3 of their bound, where cdt3-verify's exact
 * evaluation could disagree. Groups: the pairs that pass are taken flattest
 * first (smaller of the relative deviation and the angle, then by facet ids)
 * and join their facets' groups only when the union stays within the group
 * bound: every vertex of the group within D * L of the plane through the
 * mean of its members' vertices with normal the sum of its members' normals
 * (L the group's bounding-box diagonal, D = max(T, sin A)); a chain of
 * pairs each within the pair rules can so never drift into a curved facet.
 * A candidate between two facets already in one group is removed when its
 * pair passes. Merged facets are the groups; group ids are the lowest input
 * facet of each group. Facets with hole points are never merged (a hole of
 * one member could be filled by another). Facets the exact audit finds
 * unsafe (plc_merge_audit: folds and foreign segments in a group's
 * projection) are then kept out of merging, and the decision is made again
 * without them. */
#ifndef CDT3_PREP_H
#define CDT3_PREP_H

#include "plc.h"

#define PLC_NONE UINT32_MAX

/* opt->merge value that adds TetGen 1.4.2's pair rule (header comment) to the
 * coplanarity rule and drops the angle rule, which then only bounds it; set
 * by algo/classic, not an option of the library's API. */
#define PLC_MERGE_TG142 2
/* Internal status (never returned by the library's API): a merged facet proved
 * unsafe; pp->unsafe names its input facets, and the preparation is to be
 * made again with them kept out of merging (plc_prep_build_keep). */
#define PLC_MERGE_UNSAFE ((cdt3_status)64)

enum {
  PLC_SEG_EXPLICIT = 1, /* an explicit segment of the input */
  PLC_SEG_LINE = 2      /* an edge of a line facet (a polygon of 2 vertices in no area) */
};

typedef struct plc_prep {
  cdt3_ctx *ctx;
  const cdt3_plc *plc; /* the input (not owned; must outlive the prepared PLC),
                          or own_plc when something collapsed */
  cdt3_plc *own_plc;   /* plc_collapse's copy of the input, or NULL */

  uint32_t npoints; /* == plc->npoints */
  uint32_t *rep;    /* npoints */
  uint32_t nunique; /* points that are their own representative */
  uint32_t *rank;   /* tie-break rank of each point (npoints), owned, or NULL
                       (rank = id): set by the caller (plc_tiebreak_rank)
                       before the facet CDTs and phase 1, which both break
                       cocircular ties by it */
  uint32_t ndup;    /* npoints - nunique */

  uint32_t nsegs;
  uint32_t *seg;          /* 2 per segment, seg[2s] < seg[2s+1] */
  int32_t *seg_marker;    /* nsegs */
  uint32_t *seg_line;     /* nsegs: source line (0 = unknown) */
  uint8_t *seg_flags;     /* nsegs: PLC_SEG_* */
  uint32_t *seg_fct_start; /* nsegs + 1 */
  uint32_t *seg_fct;       /* merged facets of each segment, ascending */

  uint32_t nfacets;        /* merged facets */
  uint32_t *fct_poly;      /* nfacets + 1 */
  uint32_t npolys;
  uint32_t *poly_vert;     /* npolys + 1 */
  uint32_t nverts;
  uint32_t *vert;          /* representatives */
  uint32_t *fct_hole;      /* nfacets + 1 */
  double *hole_xyz;        /* 3 per hole point */
  int32_t *fct_marker;     /* nfacets */
  uint32_t *fct_line;      /* nfacets: source line of the lowest member */
  uint32_t *fct_in_start;  /* nfacets + 1 */
  uint32_t *fct_in;        /* input facets of each merged facet, ascending */
  uint32_t *in_fct;        /* plc->nfacets: merged facet of each input facet, or PLC_NONE */
  uint32_t *fct_seg_start; /* nfacets + 1 */
  uint32_t *fct_seg;       /* segments on each merged facet, ascending */

  uint32_t nfacets_in;     /* input facets (line facets included) */
  uint32_t nline_facets;   /* input facets that are line facets */
  uint32_t nfacets_dropped; /* input facets that collapsed (plc_collapse) */
  uint32_t nsegs_derived;  /* segments before merging */
  uint32_t segs_removed;   /* by merging */
  uint32_t facets_grouped; /* input facets that ended up in a group of >= 2 */
  double merge_max_dev;    /* largest dev / L among pairs merged by the coplanarity test (0 when none) */
  uint32_t segs_removed_angle; /* of segs_removed: by the angle rule only */
  double merge_max_angle;  /* largest deviation from flat (degrees) among pairs merged by the angle rule only */
  uint32_t merge_refused;  /* pairs that passed a pair rule but whose union would leave the group bound */
  uint32_t merge_unsafe;   /* input facets kept out of merging by plc_merge_audit */
  uint8_t *unsafe;         /* plc->nfacets: input facets whose merging plc_check_facets
                              (or a merged facet's triangulation) found unsafe; written
                              through a const pp by those checks, read by the caller */
  uint32_t merge_thin;     /* merge candidates never merged because they are thin */
  uint32_t nnear;          /* pairs of segments that nearly cross (plc_near_crossing) */
  uint32_t *near;          /* 2 per pair (lower segment id first, in search order):
                              plc_check_segments' output */
} plc_prep;

/* Builds the prepared PLC of plc with opt's merge settings (opt NULL = the
 * defaults). Rejects with CDT3_EINPUT and "NAME:LINE: ..." a facet with no
 * polygon and a polygon of >= 3 distinct vertices that are all collinear
 * (zero area). Duplicate points and what collapses with them are not an
 * error (plc_point_reps, plc_collapse: one warning each). Events plc.segments,
 * plc.segments_removed, plc.facets_merged_groups, plc.merge_max_dev_e15
 * (merge_max_dev * 1e15, rounded). On failure *out is NULL. */
cdt3_status plc_prep_build(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                           plc_prep **out);
/* plc_prep_build with the input facets keep[f] != 0 (plc->nfacets entries, or
 * NULL) kept out of merging from the start. */
cdt3_status plc_prep_build_keep(cdt3_ctx *ctx, const cdt3_plc *plc, const cdt3_options *opt,
                                const uint8_t *keep, plc_prep **out);
void plc_prep_free(plc_prep *pp);

static inline uint32_t plc_prep_facet_npolys(const plc_prep *pp, uint32_t f) {
  return pp->fct_poly[f + 1] - pp->fct_poly[f];
}
static inline uint32_t plc_prep_poly_nverts(const plc_prep *pp, uint32_t p) {
  return pp->poly_vert[p + 1] - pp->poly_vert[p];
}
static inline const uint32_t *plc_prep_poly_verts(const plc_prep *pp, uint32_t p) {
  return pp->vert + pp->poly_vert[p];
}
/* Index of segment {a, b} (any order), or PLC_NONE. O(log nsegs). */
uint32_t plc_prep_find_segment(const plc_prep *pp, uint32_t a, uint32_t b);

/* Exact checks of the segments (run after plc_prep_build, before the facet
 * triangulations): a vertex in the open interior of a segment, two segments
 * crossing or overlapping. CDT3_EINPUT naming both elements with source lines.
 * Uses a uniform grid: near-linear on real inputs. On success also lists
 * the pairs of segments that nearly cross (pp->near, pp->nnear). */
cdt3_status plc_check_segments(plc_prep *pp);

/* Segments AB and CD (no common endpoint) nearly cross: their closest points
 * A + s (B - A) and C + t (D - C) are interior to both and closer to each
 * other than PLC_NEAR_RATIO times the distance of either to the nearer end
 * of its segment, yet farther apart than PLC_NEAR_ULPS ulps of the largest
 * coordinate (nearer, points there could not be told apart from the other
 * segment; nearly parallel segments never qualify). Floating point: it
 * chooses Steiner points (phase 2 splits such pairs there), it decides
 * nothing about the PLC. */
#define PLC_NEAR_RATIO (1.0 / 1048576)
#define PLC_NEAR_ULPS 8.0
int plc_near_crossing(const double *A, const double *B, const double *C, const double *D, double *s, double *t);

/* Exact checks against the facets, given a triangulation of each merged facet
 * (ntri triangles tri[3t..3t+2] over representatives, tri_fct[t] its facet,
 * in facet order): a vertex on a facet it does not belong to, a segment
 * meeting a facet's triangle outside their common vertices/edges (unless the
 * segment lies on that facet), two triangles of different facets meeting
 * outside their common vertices/edges. Validity is decided on the input
 * facets (a group of triangle members by its members; the merge rule makes a
 * group one facet: its own points, segments and members are exempt), so
 * merging never changes the verdict: CDT3_EINPUT naming the input facets. A
 * group with a member that is no triangle is checked by its own
 * triangulation, which stands for no input facet: a hit on it marks the
 * group's input facets in pp->unsafe (PLC_MERGE_UNSAFE), and the next round
 * checks them apart. Then the merged facets' triangulations are audited the
 * same way: a hit on one marks its group's input facets in pp->unsafe and
 * the result is PLC_MERGE_UNSAFE. */
cdt3_status plc_check_facets(const plc_prep *pp, uint32_t ntri, const uint32_t *tri,
                             const uint32_t *tri_fct);

/* A tie-break order of the points for the symbolic perturbation (rank.c):
 * *rank (npoints entries, a permutation of 0..npoints-1, caller frees with
 * core_free) is chosen so that, where a segment ab is the diagonal of a
 * coplanar cocircular quad formed by two triangular facets abc, abd, c or d
 * tends to outrank a and b, which makes ab an edge of the Delaunay
 * tetrahedralization (see delaunay.h). *rank is NULL (keep the ids) when there
 * is no such quad. Events plc.cocircular_quads, plc.cocircular_quads_won.
 * *nquads (may be NULL) gets the number of quads. Deterministic. */
cdt3_status plc_tiebreak_rank(const plc_prep *pp, uint32_t **rank, uint32_t *nquads);

/* ---- shared with the preparation's own files */

/* The one rule for duplicates (clean.c). *rep (npoints entries, caller frees
 * with core_free): the representative of each point, the lowest id of the
 * points with exactly its coordinates (-0 == +0); *ndup points are not their
 * own. One warning naming the first duplicate (FILE:LINE) and the count,
 * event plc.points_duplicate. */
cdt3_status plc_point_reps(const cdt3_plc *plc, uint32_t **rep, uint32_t *ndup);
/* The PLC with every reference to a point replaced by its representative and
 * what collapses then dropped: a polygon edge whose ends coincide (a polygon
 * of n corners loses it); a polygon that passes twice through a point is
 * split there into simple closed loops (a loop of two points is kept as a
 * segment in the facet: that edge has length); a polygon left with fewer
 * than 3 points, or with all its points collinear after an edge collapsed,
 * is dropped; a facet left with no polygon of area (it had one) is dropped
 * (it keeps its id, with no polygon and no hole points); an explicit segment
 * whose ends coincide is dropped. One warning counts them and names the
 * first (FILE:LINE); events plc.facets_collapsed, plc.polygons_collapsed,
 * plc.edges_collapsed, plc.segments_collapsed. *out has the same points
 * (ids and coordinates), facet ids, markers, lines, holes and regions. */
cdt3_status plc_collapse(const cdt3_plc *plc, const uint32_t *rep, cdt3_plc **out);
/* Segments through points (split.c): every point (a representative) that
 * lies exactly on a polygon edge or explicit segment of plc, strictly between
 * its ends (exact collinearity and betweenness on the coordinates), becomes a
 * vertex of it: inserted into each polygon having that edge (a straight
 * angle), in order along the edge; a 2-vertex polygon or an explicit segment
 * becomes one piece per part. An edge is left whole in a polygon that has
 * the point as a corner (plc_check_segments refuses it). *out is NULL when
 * no point lies on a segment, else a copy with the same points, facet ids,
 * markers, lines, holes and regions; one warning names the first point and
 * segment (FILE:LINE) and counts the segments split; event
 * plc.segments_split. Uses the uniform grid: near-linear. */
cdt3_status plc_split_segments(const cdt3_plc *plc, const uint32_t *rep, cdt3_plc **out);
/* Exact: the three points are collinear. */
int plc_collinear3(const double *a, const double *b, const double *c);
#if CDT3_CHECKS
/* Self-check (debug and sanitizer builds): no polygon, segment or merged
 * facet of pp refers to a point that is not its own representative;
 * CDT3_EFAIL "internal error ..." otherwise. */
cdt3_status plc_check_merged_unused(const plc_prep *pp);
#endif

/* "NAME:LINE" (or "NAME" when line is 0, "<plc>" when NAME is empty) in buf. */
const char *plc_where(const cdt3_plc *plc, uint32_t line, char *buf, size_t n);
/* Facet merging on a half-built pp (rep filled) and the derived segments
 * (nseg pairs ab, flags, input area facets sin_start/sin ascending): sets
 * removed[s] = 1 for removed segments, group[f] = lowest input facet of f's
 * group, and pp->segs_removed, pp->merge_max_dev. See the header comment. */
cdt3_status plc_merge_decide(plc_prep *pp, const cdt3_options *opt, uint32_t nseg,
                             const uint32_t *ab, const uint8_t *flags, const uint32_t *sin_start,
                             const uint32_t *sin, const uint8_t *keep, uint8_t *removed,
                             uint32_t *group);
/* The exact audit of a merge decision (check.c), in each merged group's
 * projection (the plane of the largest component of its Newell normal): a
 * triangle member with zero projected area, two triangle members whose
 * projected interiors overlap (a fold), and a segment that is not on the
 * group, ends on two of its vertices and meets a triangle member's closed
 * projection (a sliver or edge of another facet lying on the group) make
 * members unsafe: the triangles involved and, for such a segment, every
 * member holding one of its ends. Sets keep[f] = 1 for them and *nnew to
 * how many were new; the caller decides the merging again without them
 * until nothing new is found. Members of more than 3 vertices are not
 * audited. */
cdt3_status plc_merge_audit(const plc_prep *pp, uint32_t nseg, const uint32_t *ab,
                            const uint8_t *removed, const uint32_t *sin_start, const uint32_t *sin,
                            const uint32_t *group, uint8_t *keep, uint32_t *nnew);

/* Uniform grid of axis-aligned boxes (for near-linear pair searches). */
typedef struct plc_grid {
  cdt3_ctx *ctx;
  double lo[3], scale[3];
  uint32_t n[3];
  uint32_t *cell_start; /* ncells + 1 */
  uint32_t *item;       /* items per cell */
  uint32_t nbox;
  float *fbox;          /* plc_grid_pairs: float boxes of the items (6 each) */
  uint32_t *flo;        /* plc_grid_pairs: lowest cell of each item (3 each) */
} plc_grid;
/* Builds a grid over nbox boxes (box[6i..6i+5] = min xyz, max xyz) with about
 * cells_per_item cells per item. */
cdt3_status plc_grid_build(cdt3_ctx *ctx, const double *box, uint32_t nbox, double cells_per_item,
                           plc_grid *g);
void plc_grid_free(plc_grid *g);
/* Cell range of a box (inclusive), as 3 lo and 3 hi indices. Monotone in the
 * coordinates, so boxes that overlap have overlapping ranges. */
static inline void plc_grid_range(const plc_grid *g, const double *box, uint32_t lo[3], uint32_t hi[3]) {
  for (int d = 0; d < 3; d++) {
    double a = (box[d] - g->lo[d]) * g->scale[d], b = (box[3 + d] - g->lo[d]) * g->scale[d];
    double top = (double)(g->n[d] - 1);
    /* non-negative after the clamp: the conversion truncates, i.e. floors */
    a = a < 0 ? 0 : (a > top ? top : a);
    b = b < 0 ? 0 : (b > top ? top : b);
    lo[d] = (uint32_t)a;
    hi[d] = (uint32_t)b;
  }
}
static inline uint32_t plc_grid_cell(const plc_grid *g, uint32_t i, uint32_t j, uint32_t k) {
  return (k * g->n[1] + j) * g->n[0] + i;
}
/* Called for a pair of boxes that overlap (a: an item of the grid, b: one of
 * the other set) in cell c, the lowest cell of the overlap of their ranges; a
 * nonzero return stops the search. */
typedef int (*plc_pair_fn)(void *arg, uint32_t a, uint32_t b, uint32_t c);
/* Every pair of an item a of the grid g (built over the boxes abox) and one b
 * of the nb boxes bbox (6 doubles each, or 3 when bpoints: points) whose
 * boxes overlap (closed boxes; a float test rounded outwards first, then the
 * doubles), each once: cells in increasing index, in a cell b
 * ascending, then a ascending. self: bbox is abox, and only pairs a > b are
 * wanted. abox must be the boxes g was built over: their float copies are
 * kept in g from the first call. */
cdt3_status plc_grid_pairs(plc_grid *g, const double *abox, const double *bbox, uint32_t nb,
                           int bpoints, int self, plc_pair_fn visit, void *arg);

#endif
