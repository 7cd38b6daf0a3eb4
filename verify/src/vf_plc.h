/* vf_plc.h -- the input PLC as the checks see it, built from the verifier's
 * own reading of the file (vf_plcfile.h, kept inside for source locations),
 * plus what the checks derive from it. All ids 0-based, facet ids are the
 * file's facet order.
 *
 * Repeated points (the verifier's own rule, whatever a mesher does): points
 * with equal coordinates (-0 = +0) are one point, the smallest id (its first
 * occurrence): every facet, segment and check uses that canonical id. A
 * polygon corner equal to the previous one (cyclically) after that is
 * dropped; a polygon left with fewer than 3 distinct corners of the 3 or more
 * it had, or a 2-corner polygon left with 1, has collapsed and is dropped; a
 * facet all of whose polygons collapsed keeps its id with no polygons (it
 * constrains nothing). Counted in ncollapsed / nempty, the first of each
 * kept for messages. A facet whose corners (3 or more points) all lie on one
 * line has no area and is dropped the same way (nzero; exact test); when
 * none of its polygons lost a corner that way, the input itself has a facet
 * with no area (nflat), which check P refuses, as cdt3 does. A point
 * that lies exactly on a polygon edge or explicit segment, strictly between
 * its ends, is a vertex of it (a corner of each polygon of 3 or more corners
 * with that edge, unless the polygon has it as a corner already; the pieces
 * of a 2-corner polygon or explicit segment); nsplit counts the edges split.
 * A polygon whose own corner lies inside one of its edges keeps that edge
 * whole and passes through the point twice (ntwice, the first in twice[]):
 * check P refuses it, as cdt3 does.
 * Segments are derived as TetGen derives them: every edge of every polygon with >= 2 vertices, plus the explicit
 * segments, each with the facets it bounds. */
#ifndef VF_PLC_H
#define VF_PLC_H

#include "vf_plcfile.h"

#include <stddef.h>
#include <stdint.h>

typedef struct vf_plc {
  uint32_t npoints;
  double *xyz;          /* 3 per point */
  uint32_t *canon;      /* per point: smallest id with the same coordinates */
  uint32_t ndup;        /* points whose canon is not themselves */
  uint32_t ncollapsed;  /* polygons dropped because they collapsed */
  uint32_t nempty;      /* facets left with no polygon */
  uint32_t nzero;       /* facets dropped because all their corners lie on one line */
  uint32_t nflat;       /* of those, facets that lost no corner to a repeated point */
  uint32_t first_collapsed, first_empty, first_zero, first_flat; /* facet ids, VF_NONE when none */

  uint32_t nfacets;
  uint32_t *fpoly;      /* nfacets+1: polygons fpoly[f] .. fpoly[f+1]-1 */
  uint32_t *pvert;      /* npolys+1: vertices pvert[p] .. pvert[p+1]-1 of vert */
  uint32_t *vert;       /* canonical point ids */
  int32_t *fmarker;
  uint32_t *fhole;      /* nfacets+1: hole points fhole[f] .. fhole[f+1]-1 */
  double *fhole_xyz;
  uint32_t *fvoff;      /* nfacets+1: distinct vertices of facet f in fv */
  uint32_t *fv;         /* sorted ascending per facet */

  uint32_t nexpl;       /* explicit segments, canonical ids, 2 per segment */
  uint32_t *expl;

  uint32_t nsegs;       /* derived segments, deduplicated, a < b (canonical ids) */
  uint32_t *seg;        /* 2 per segment */
  uint8_t *seg_explicit;/* 1 when also an explicit segment */
  uint32_t *sfoff;      /* nsegs+1: facets having segment s as a polygon edge, in sf */
  uint32_t *sf;
  uint32_t ndegenerate; /* polygon edges / explicit segments with equal endpoints */
  uint32_t nsplit;      /* polygon edges / explicit segments split at points inside them */
  uint32_t ntwice;      /* polygon edges left whole: a corner of their polygon lies inside them */
  uint32_t twice[4];    /* the first: facet, point, edge ends */

  uint32_t nvholes;     /* volume holes */
  double *vhole_xyz;

  uint32_t nregions;    /* region points, their attributes */
  double *region_xyz;
  double *region_attr;

  double bbox[6];       /* min xyz, max xyz of the points */
  double diag;          /* bounding-box diagonal (double) */

  const char *path;     /* the PLC file's name (not owned) */
  vf_plcfile file;      /* as read: markers, source locations */
} vf_plc;

/* 1 when facet f is a line facet: none of its polygons has 3 or more
 * vertices, so it encloses no area (TetGen's way to give free segments and
 * points). Its edges are segments like explicit ones (never merged away)
 * and it has no region to tile. */
static inline int vf_plc_line_facet(const vf_plc *p, uint32_t f) {
  for (uint32_t q = p->fpoly[f]; q < p->fpoly[f + 1]; q++)
    if (p->pvert[q + 1] - p->pvert[q] >= 3) return 0;
  return 1;
}

/* Builds p from the file read into *pf (its arrays move into p->file; *pf is
 * left empty): canonical ids, collapsed polygons dropped, facet vertex sets,
 * segments. path names the file in messages. 0 ok; -1 out of memory (message
 * in err). */
int vf_plc_from_file(vf_plc *p, vf_plcfile *pf, const char *path, char *err, size_t errlen);
void vf_plc_free(vf_plc *p);
/* Segment id of the segment {a, b} (canonical ids, any order), or UINT32_MAX. */
uint32_t vf_plc_find_seg(const vf_plc *p, uint32_t a, uint32_t b);
/* "FILE:LINE" of point i / facet f / explicit segment s of the file. */
const char *vf_plc_where(const vf_plc *p, char kind, uint32_t i, char *buf, size_t n);

#endif
