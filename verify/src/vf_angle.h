/* vf_angle.h -- the dihedral-angle merge criterion (--merge-angle DEG), TetGen
 * 1.5's rule for merging adjacent facets: a segment on exactly two facets F, G
 * (not an explicit segment) may be merged away when the dihedral angle of F
 * and G at it is within DEG of flat (180 degrees). The angle is that of the
 * half-planes of F and G at the segment: in facet F's own region (vf_region,
 * F alone) the side of segment ab that is in F gives the direction
 * u_F = +-N_F x (b - a) into F (N_F the exact Newell normal, vf_facet_newell);
 * the criterion is u_F . u_G < 0 and (u_F . u_G)^2 >= c^2 |u_F|^2 |u_G|^2 with
 * c = cos(DEG) rounded to a double: exact rationals. Markers are ignored. */
#ifndef VF_ANGLE_H
#define VF_ANGLE_H

#include "vf_verify.h"

#include <stdint.h>

typedef struct vf_angle {
  vf_state *st;
  double deg;            /* the angle bound, degrees (> 0) */
  uint32_t *fsoff, *fseg; /* per facet: its segments */
  int8_t *side;          /* per (segment, facet) entry of the PLC's sf list: +1 left,
                            -1 right (F's region side of a -> b), 0 none, 2 not computed */
  double *tn;            /* per facet: its triangle normal in doubles and that
                            normal's relative error bound (4 doubles) */
  uint8_t *tn_state;     /* per facet: 0 not computed, 1 tn valid, 2 no such normal */
} vf_angle;

/* Prepares the criterion for st (V passed: plc2mesh valid). 0 ok, -1 oom. */
int vf_angle_init(vf_angle *A, vf_state *st, double deg);
void vf_angle_free(vf_angle *A);
/* For segment s: 1 when it lies on exactly two facets, is not explicit, and
 * their dihedral angle at s is within A->deg of flat; 0 otherwise; -1 out of
 * memory. *dev = 180 degrees minus that angle (rounded; INFINITY when not
 * defined). */
int vf_angle_mergeable(vf_angle *A, uint32_t s, double *dev);

#endif
