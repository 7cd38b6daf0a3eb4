/* test_vf_tri2d.c -- the exact triangulation of facet cells (vf_tri2d.h) on
 * regions whose boundary is pinched at a vertex: a hole touching the outer
 * cycle, a notch and a hole meeting at one point, and what must still fail
 * (two regions touching at a vertex, an open chain). Integer coordinates, so
 * the doubled areas below are exact. */
#include "test.h"
#include "vf_num.h"
#include "vf_tri2d.h"

#include <math.h>
#include <string.h>

/* Triangulates the ne edges over points xy (2D, z = 0) in the projection
 * (0, 1); returns vf_tri2d's status and the doubled area of the triangles in
 * *area2, each triangle required counterclockwise or flat. */
static int run(const double (*xy)[2], uint32_t npts, const uint32_t *e, uint32_t ne, double *area2,
               int *bad_orient) {
  double xyz[64 * 3];
  for (uint32_t i = 0; i < npts; i++) {
    xyz[3 * i] = xy[i][0];
    xyz[3 * i + 1] = xy[i][1];
    xyz[3 * i + 2] = 0;
  }
  vf_num nm;
  vf_num_init(&nm);
  vf_num_range(&nm, xyz, 3 * (size_t)npts);
  vf_u32v out = {0};
  int rc = vf_tri2d(&nm, xyz, 0, 1, ne, e, &out);
  *area2 = 0;
  *bad_orient = 0;
  for (size_t t = 0; rc == 0 && t + 2 < out.n; t += 3) {
    const double *a = xyz + 3 * out.v[t], *b = xyz + 3 * out.v[t + 1], *c = xyz + 3 * out.v[t + 2];
    double d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    *area2 += d;
    *bad_orient += d < 0;
  }
  vf_u32v_free(&out);
  vf_num_clear(&nm);
  return rc;
}

int main(void) {
  double a2;
  int bo;
  /* the square 0..4 with a triangular hole touching its bottom side at
   * vertex 4 = (2,0): the hole 4 (1,2) (3,2) (doubled area 4) */
  {
    const double p[7][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}, {1, 2}, {3, 2}};
    /* outer: 0 -> 4 -> 1 -> 2 -> 3 -> 0; hole (clockwise): 4 -> 5 -> 6 -> 4 */
    const uint32_t e[] = {0, 4, 4, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 4};
    int rc = run(p, 7, e, 8, &a2, &bo);
    CHECKF(rc == 0, "hole touching the outer cycle: status %d", rc);
    CHECKF(a2 == 32 - 4 && bo == 0, "hole touching the outer cycle: doubled area %g (want 28), %d clockwise", a2, bo);
    /* the same edges in another order */
    const uint32_t e2[] = {6, 4, 2, 3, 4, 5, 0, 4, 5, 6, 3, 0, 4, 1, 1, 2};
    rc = run(p, 7, e2, 8, &a2, &bo);
    CHECKF(rc == 0 && a2 == 28 && bo == 0, "reordered: status %d, doubled area %g", rc, a2);
  }
  /* a hole pinched at the outer cycle's top vertex (the orientation is then
   * decided by the exact area): outer 0 (0,0) 1 (4,0) 2 (2,4); hole 2 -> 3 -> 4 -> 2 */
  {
    const double p[5][2] = {{0, 0}, {4, 0}, {2, 4}, {3, 1}, {1, 1}};
    const uint32_t e[] = {0, 1, 1, 2, 2, 0, 2, 3, 3, 4, 4, 2};
    int rc = run(p, 5, e, 6, &a2, &bo);
    CHECKF(rc == 0 && a2 == 16 - 6 && bo == 0, "hole at the top vertex: status %d, doubled area %g (want 10)", rc, a2);
  }
  /* a sliver hole with one corner on the outline (as a gap between two facets
   * that meet at a vertex off the edge): outer 0 1 2 3, hole 1 -> 5 -> 4 -> 1
   * with 4 a hair off segment 1-5 */
  {
    const double p[6][2] = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {6, 2.0000000000000004}, {4, 4}};
    const uint32_t e[] = {0, 1, 1, 2, 2, 3, 3, 0, 1, 5, 5, 4, 4, 1};
    int rc = run(p, 6, e, 7, &a2, &bo);
    double hole = (p[5][0] - p[1][0]) * (p[4][1] - p[1][1]) - (p[5][1] - p[1][1]) * (p[4][0] - p[1][0]);
    CHECKF(rc == 0 && bo == 0 && fabs(a2 - (128 + hole)) < 1e-12, "sliver hole: status %d, doubled area %g",
           rc, a2);
  }
  /* two triangles touching at a vertex: two regions, not one cell */
  {
    const double p[5][2] = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}};
    const uint32_t e[] = {0, 1, 1, 2, 2, 0, 2, 3, 3, 4, 4, 2};
    CHECK(run(p, 5, e, 6, &a2, &bo) == 1);
  }
  /* an open chain, and two edges leaving a vertex in one direction */
  {
    const double p[4][2] = {{0, 0}, {2, 0}, {1, 1}, {4, 0}};
    const uint32_t open[] = {0, 1, 1, 2};
    CHECK(run(p, 4, open, 2, &a2, &bo) == 1);
    const uint32_t twice[] = {0, 1, 1, 2, 2, 0, 2, 0, 0, 3, 3, 2};
    CHECK(run(p, 4, twice, 6, &a2, &bo) == 1);
  }
  return test_done("test_vf_tri2d");
}
