/* perturb.h -- perturbations of a PLC's coordinates for robustness experiments
 * (`cdt3 perturb`, scripts/fuzz). Connectivity never changes: only coordinates
 * of points (and, where said, of facet hole, volume hole and region points).
 * Every mode is deterministic: same PLC, mode, eps and seed give the same bits.
 *
 * Modes (diag = diagonal of the bounding box of the points):
 *   rotate   p' = c + R (p - c) about the box centre c, R a random rotation
 *            (uniform over SO(3) when eps <= 0, else by the angle eps radians
 *            about a uniformly random axis); hole and region points too, so
 *            they stay where they were relative to the facets.
 *   jitter   every point coordinate moved by u * eps * diag, u uniform in
 *            [-1, 1), one draw per coordinate in point order; eps >= 0.
 *   float32  every coordinate (hole and region points too) rounded to the
 *            nearest float32; eps unused.
 *   snap     every point coordinate replaced by the double nearest k * h,
 *            h = eps * diag, k = the integer nearest coordinate / h; eps > 0.
 *            Hole and region points are kept (snapping could put them on a facet).
 */
#ifndef CDT3_PERTURB_H
#define CDT3_PERTURB_H

#include "plc.h"

typedef enum ptb_mode { PTB_ROTATE = 0, PTB_JITTER = 1, PTB_FLOAT32 = 2, PTB_SNAP = 3 } ptb_mode;

/* What a perturbation did, for messages and tests. */
typedef struct ptb_report {
  uint32_t npoints;  /* points in the PLC */
  uint32_t nmoved;   /* points whose coordinates changed (bitwise) */
  double diag;       /* bounding-box diagonal before the perturbation */
  double max_disp;   /* largest Euclidean displacement of a point */
} ptb_report;

/* Mode from its name ("rotate", "jitter", "float32", "snap"); 0 on success. */
int ptb_mode_parse(const char *name, ptb_mode *out);
const char *ptb_mode_name(ptb_mode mode);

/* Diagonal of the axis-aligned bounding box of the points (0 when fewer than
 * two distinct points); lo/hi (3 doubles each) receive the box when not NULL. */
double ptb_diagonal(const cdt3_plc *plc, double lo[3], double hi[3]);

/* The 3x3 row-major rotation matrix of the rotate mode, from the generator:
 * uniform over SO(3) when angle <= 0, else by angle radians about a uniform axis. */
void ptb_rotation_matrix(core_rng *rng, double angle, double R[9]);

/* Applies mode to plc in place (see the table above); rep, when given, is
 * filled. Errors (plc unchanged): CDT3_EUSAGE for an eps out of range,
 * CDT3_EINPUT when the coordinates do not allow the mode (snap of a PLC with no
 * extent, a grid too fine to represent, float32 overflow). */
cdt3_status ptb_apply(cdt3_plc *plc, ptb_mode mode, double eps, uint64_t seed, ptb_report *rep);

/* The modes one by one; same contract as ptb_apply. */
cdt3_status ptb_rotate(cdt3_plc *plc, double angle, uint64_t seed);
cdt3_status ptb_jitter(cdt3_plc *plc, double eps, uint64_t seed);
cdt3_status ptb_float32(cdt3_plc *plc);
cdt3_status ptb_snap(cdt3_plc *plc, double eps);

#endif
