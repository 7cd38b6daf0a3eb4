/* grid.c -- a uniform grid of axis-aligned boxes for the pair searches of the
 * validity checks. Cell indices are a monotone function of the coordinates,
 * so the grid only prunes: every exact decision is made by the caller. */
#include "prep.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define GRID_MAXDIM 1024u

cdt3_status plc_grid_build(cdt3_ctx *ctx, const double *box, uint32_t nbox, double cells_per_item,
                           plc_grid *g) {
  memset(g, 0, sizeof *g);
  g->ctx = ctx;
  g->nbox = nbox;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (uint32_t i = 0; i < nbox; i++)
    for (int d = 0; d < 3; d++) {
      if (i == 0 || box[6 * (size_t)i + d] < lo[d]) lo[d] = box[6 * (size_t)i + d];
      if (i == 0 || box[6 * (size_t)i + 3 + d] > hi[d]) hi[d] = box[6 * (size_t)i + 3 + d];
    }
  /* Cells about the size of a typical box: a volume-based size (nbox cells
   * over the bounding box) puts a surface's items into the n^(2/3) cells it
   * crosses, n^(1/3) per cell. The size grows while the cells or the entries
   * (long boxes cross many cells) exceed cells_per_item per item. */
  double cap = (double)nbox * cells_per_item + 64;
  double ext[3], measure = 1, mean = 0;
  int k = 0;
  for (int d = 0; d < 3; d++) {
    ext[d] = hi[d] - lo[d];
    if (ext[d] > 0) measure *= ext[d], k++;
  }
  for (uint32_t i = 0; i < nbox; i++) {
    double e = 0;
    for (int d = 0; d < 3; d++) {
      double x = box[6 * (size_t)i + 3 + d] - box[6 * (size_t)i + d];
      if (x > e) e = x;
    }
    mean += e;
  }
  mean = nbox ? mean / nbox : 0;
  double h = k ? pow(measure / (nbox ? nbox : 1), 1.0 / k) : 1;
  if (k && mean > 0 && mean < h) h = mean;
  /* the items' cell ranges (lo, hi: 6 each) on the size that is kept, found
   * while the size is tried */
  uint32_t *rng = core_malloc(ctx, ((size_t)nbox + 1) * 6 * sizeof(uint32_t));
  if (!rng) return CDT3_ELIMIT;
  for (;;) {
    double cells = 1, entries = 0;
    for (int d = 0; d < 3; d++) {
      double nd = ext[d] > 0 ? ceil(ext[d] / h) : 1;
      if (nd < 1) nd = 1;
      if (nd > GRID_MAXDIM) nd = GRID_MAXDIM;
      g->n[d] = (uint32_t)nd;
      g->lo[d] = lo[d];
      g->scale[d] = ext[d] > 0 ? g->n[d] / ext[d] : 0;
      cells *= nd;
    }
    if (cells <= cap)
      for (uint32_t i = 0; i < nbox && entries <= cap; i++) {
        uint32_t *a = rng + 6 * (size_t)i, *b = a + 3;
        plc_grid_range(g, box + 6 * (size_t)i, a, b);
        entries += (double)(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1);
      }
    if (cells <= cap && entries <= cap) break;
    h *= 1.25;
  }
  size_t ncells = (size_t)g->n[0] * g->n[1] * g->n[2];
  g->cell_start = core_calloc(ctx, ncells + 1, sizeof(uint32_t));
  if (!g->cell_start) {
    core_free(ctx, rng);
    return CDT3_ELIMIT;
  }
  /* Two passes: count the entries of each cell, then fill. */
  uint64_t total = 0;
  for (uint32_t i = 0; i < nbox; i++) {
    const uint32_t *a = rng + 6 * (size_t)i, *b = a + 3;
    for (uint32_t z = a[2]; z <= b[2]; z++)
      for (uint32_t y = a[1]; y <= b[1]; y++)
        for (uint32_t x = a[0]; x <= b[0]; x++) g->cell_start[plc_grid_cell(g, x, y, z) + 1]++;
    total += (uint64_t)(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1);
  }
  if (total >= UINT32_MAX) {
    core_free(ctx, rng);
    plc_grid_free(g);
    return core_error(ctx, CDT3_ELIMIT, "spatial grid too large (%llu entries)",
                      (unsigned long long)total);
  }
  for (size_t c = 0; c < ncells; c++) g->cell_start[c + 1] += g->cell_start[c];
  g->item = core_malloc(ctx, (total ? total : 1) * sizeof(uint32_t));
  uint32_t *fill = core_malloc(ctx, (ncells ? ncells : 1) * sizeof(uint32_t));
  if (!g->item || !fill) {
    core_free(ctx, fill);
    core_free(ctx, rng);
    plc_grid_free(g);
    return CDT3_ELIMIT;
  }
  memcpy(fill, g->cell_start, ncells * sizeof(uint32_t));
  for (uint32_t i = 0; i < nbox; i++) {
    const uint32_t *a = rng + 6 * (size_t)i, *b = a + 3;
    for (uint32_t z = a[2]; z <= b[2]; z++)
      for (uint32_t y = a[1]; y <= b[1]; y++)
        for (uint32_t x = a[0]; x <= b[0]; x++) g->item[fill[plc_grid_cell(g, x, y, z)]++] = i;
  }
  core_free(ctx, fill);
  core_free(ctx, rng);
  return CDT3_OK;
}

void plc_grid_free(plc_grid *g) {
  if (!g->ctx) return;
  core_free(g->ctx, g->cell_start);
  core_free(g->ctx, g->item);
  core_free(g->ctx, g->fbox);
  core_free(g->ctx, g->flo);
  g->cell_start = g->item = g->flo = NULL;
  g->fbox = NULL;
}

/* Float bounds of a double box, rounded outwards: boxes that overlap keep
 * overlapping float boxes, so the float test only prunes. */
static float float_step(float f, int up) {
  if (f == 0) return up ? FLT_TRUE_MIN : -FLT_TRUE_MIN;
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  u += (f > 0) == (up != 0) ? 1 : (uint32_t)-1; /* away from or towards zero */
  memcpy(&f, &u, sizeof f);
  return f;
}

static void box_float(const double *b, float *f) {
  for (int d = 0; d < 3; d++) {
    float lo = (float)b[d], hi = (float)b[3 + d];
    if ((double)lo > b[d]) lo = float_step(lo, 0);
    if ((double)hi < b[3 + d]) hi = float_step(hi, 1);
    f[d] = lo, f[3 + d] = hi;
  }
}

cdt3_status plc_grid_pairs(plc_grid *g, const double *abox, const double *bbox, uint32_t nb,
                           int bpoints, int self, plc_pair_fn visit, void *arg) {
  cdt3_ctx *ctx = g->ctx;
  size_t ncells = (size_t)g->n[0] * g->n[1] * g->n[2];
  const uint32_t *as = g->cell_start;
  uint32_t *bs = core_calloc(ctx, ncells + 1, sizeof(uint32_t)), *bitem = NULL, *fill = NULL;
  uint32_t *alo = NULL, *aid = NULL, *hit = NULL, *blo = NULL;
  int32_t *msk = NULL;
  float *af = NULL, *bf = NULL;
  cdt3_status st = bs ? CDT3_OK : CDT3_ELIMIT;
  double pb[6];
  if (!st && !g->fbox) { /* the items' float boxes and lowest cells, once per grid */
    g->fbox = core_malloc(ctx, ((size_t)g->nbox + 1) * 6 * sizeof(float));
    g->flo = core_malloc(ctx, ((size_t)g->nbox + 1) * 3 * sizeof(uint32_t));
    if (!g->fbox || !g->flo) st = CDT3_ELIMIT;
    for (uint32_t i = 0; !st && i < g->nbox; i++) {
      uint32_t hi[3];
      box_float(abox + 6 * (size_t)i, g->fbox + 6 * (size_t)i);
      plc_grid_range(g, abox + 6 * (size_t)i, g->flo + 3 * (size_t)i, hi);
    }
  }
#define BBOX(b)                                                                          \
  (bpoints ? (pb[0] = pb[3] = bbox[3 * (size_t)(b)], pb[1] = pb[4] = bbox[3 * (size_t)(b) + 1], \
              pb[2] = pb[5] = bbox[3 * (size_t)(b) + 2], pb)                             \
           : bbox + 6 * (size_t)(b))
  /* B's entries, only in cells that hold A items: count, then fill. B's
   * float boxes and lowest cells on the way. */
  if (!st) {
    bf = core_malloc(ctx, ((size_t)nb + 1) * 6 * sizeof(float));
    blo = core_malloc(ctx, ((size_t)nb + 1) * 6 * sizeof(uint32_t));
    if (!bf || !blo) st = CDT3_ELIMIT;
  }
  uint64_t total = 0;
  for (uint32_t b = 0; !st && b < nb; b++) {
    uint32_t *lo = blo + 6 * (size_t)b, *hi = lo + 3;
    const double *q = BBOX(b);
    box_float(q, bf + 6 * (size_t)b);
    plc_grid_range(g, q, lo, hi);
    for (uint32_t z = lo[2]; z <= hi[2]; z++)
      for (uint32_t y = lo[1]; y <= hi[1]; y++)
        for (uint32_t x = lo[0]; x <= hi[0]; x++) {
          uint32_t c = plc_grid_cell(g, x, y, z);
          if (as[c + 1] > as[c]) bs[c + 1]++, total++;
        }
  }
  if (!st && total >= UINT32_MAX)
    st = core_error(ctx, CDT3_ELIMIT, "spatial grid too large (%llu entries)", (unsigned long long)total);
  uint32_t amax = 0;
  for (size_t c = 0; !st && c < ncells; c++) {
    bs[c + 1] += bs[c];
    if (as[c + 1] - as[c] > amax) amax = as[c + 1] - as[c];
  }
  if (!st) {
    bitem = core_malloc(ctx, (total ? total : 1) * sizeof(uint32_t));
    fill = core_malloc(ctx, (ncells ? ncells : 1) * sizeof(uint32_t));
    af = core_malloc(ctx, ((size_t)amax + 1) * 6 * sizeof(float));
    alo = core_malloc(ctx, ((size_t)amax + 1) * 3 * sizeof(uint32_t));
    aid = core_malloc(ctx, ((size_t)amax + 1) * sizeof(uint32_t));
    hit = core_malloc(ctx, ((size_t)amax + 1) * sizeof(uint32_t));
    msk = core_malloc(ctx, ((size_t)amax + 1) * sizeof(int32_t));
    if (!bitem || !fill || !af || !alo || !aid || !hit || !msk) st = CDT3_ELIMIT;
  }
  if (!st) {
    memcpy(fill, bs, ncells * sizeof(uint32_t));
    for (uint32_t b = 0; b < nb; b++) {
      const uint32_t *lo = blo + 6 * (size_t)b, *hi = lo + 3;
      for (uint32_t z = lo[2]; z <= hi[2]; z++)
        for (uint32_t y = lo[1]; y <= hi[1]; y++)
          for (uint32_t x = lo[0]; x <= hi[0]; x++) {
            uint32_t c = plc_grid_cell(g, x, y, z);
            if (as[c + 1] > as[c]) bitem[fill[c]++] = b;
          }
    }
  }
  core_free(ctx, fill);
  /* Cell by cell, in increasing index; in a cell B items ascending, and for
   * each the A items ascending. A pair is handed over in the lowest cell of
   * the overlap of its two ranges, so once. The cell's A boxes are copied as
   * floats, one array per bound, so that the candidate test is one pass
   * without branches over consecutive memory. */
  float *ax0 = af, *ay0 = af + amax, *az0 = af + 2 * (size_t)amax, *ax1 = af + 3 * (size_t)amax,
        *ay1 = af + 4 * (size_t)amax, *az1 = af + 5 * (size_t)amax;
  int stop = 0;
  for (uint32_t z = 0; !st && !stop && z < g->n[2]; z++)
    for (uint32_t y = 0; !stop && y < g->n[1]; y++)
      for (uint32_t x = 0; !stop && x < g->n[0]; x++) {
        uint32_t c = plc_grid_cell(g, x, y, z), na = as[c + 1] - as[c];
        if (!na || bs[c + 1] == bs[c]) continue;
        for (uint32_t i = 0; i < na; i++) {
          uint32_t id = g->item[as[c] + i];
          const float *f = g->fbox + 6 * (size_t)id;
          aid[i] = id;
          ax0[i] = f[0], ay0[i] = f[1], az0[i] = f[2], ax1[i] = f[3], ay1[i] = f[4], az1[i] = f[5];
          memcpy(alo + 3 * (size_t)i, g->flo + 3 * (size_t)id, 3 * sizeof(uint32_t));
        }
        uint32_t i0 = 0;
        for (uint32_t k = bs[c]; !stop && k < bs[c + 1]; k++) {
          uint32_t b = bitem[k], nh = 0;
          const uint32_t *lo = blo + 6 * (size_t)b;
          const float *q = bf + 6 * (size_t)b;
          float qx0 = q[0], qy0 = q[1], qz0 = q[2], qx1 = q[3], qy1 = q[4], qz1 = q[5];
          if (self)
            while (i0 < na && aid[i0] <= b) i0++;
          for (uint32_t i = i0; i < na; i++) /* vectorizes */
            msk[i] = (ax0[i] <= qx1) & (qx0 <= ax1[i]) & (ay0[i] <= qy1) & (qy0 <= ay1[i]) &
                     (az0[i] <= qz1) & (qz0 <= az1[i]);
          for (uint32_t i = i0; i < na; i++) {
            hit[nh] = i;
            nh += msk[i];
          }
          for (uint32_t h = 0; h < nh; h++) {
            const uint32_t *l = alo + 3 * (size_t)hit[h];
            if ((l[0] > lo[0] ? l[0] : lo[0]) != x || (l[1] > lo[1] ? l[1] : lo[1]) != y ||
                (l[2] > lo[2] ? l[2] : lo[2]) != z)
              continue;
            /* the exact test on the doubles: the pairs are those whose boxes overlap */
            const double *da = abox + 6 * (size_t)aid[hit[h]], *db = BBOX(b);
            if (da[3] < db[0] || db[3] < da[0] || da[4] < db[1] || db[4] < da[1] || da[5] < db[2] ||
                db[5] < da[2])
              continue;
            if ((stop = visit(arg, aid[hit[h]], b, c)) != 0) break;
          }
        }
      }
#undef BBOX
  core_free(ctx, bs);
  core_free(ctx, bitem);
  core_free(ctx, bf);
  core_free(ctx, blo);
  core_free(ctx, af);
  core_free(ctx, alo);
  core_free(ctx, aid);
  core_free(ctx, hit);
  core_free(ctx, msk);
  return st;
}
