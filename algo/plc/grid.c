/* grid.c -- a uniform grid of axis-aligned boxes for the pair searches of the
 * validity checks. Cell indices are a monotone function of the coordinates,
 * so the grid only prunes: every exact decision is made by the caller. */
#include "prep.h"

#include <math.h>
#include <string.h>

#define GRID_MAXDIM 1024u

void plc_grid_range(const plc_grid *g, const double *box, uint32_t lo[3], uint32_t hi[3]) {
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

cdt3_status plc_grid_build(cdt3_ctx *ctx, const double *box, uint32_t nbox, double cells_per_item,
                           plc_grid *g) {
  memset(g, 0, sizeof *g);
  g->ctx = ctx;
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
        uint32_t a[3], b[3];
        plc_grid_range(g, box + 6 * (size_t)i, a, b);
        entries += (double)(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1);
      }
    if (cells <= cap && entries <= cap) break;
    h *= 1.25;
  }
  size_t ncells = (size_t)g->n[0] * g->n[1] * g->n[2];
  g->cell_start = core_calloc(ctx, ncells + 1, sizeof(uint32_t));
  if (!g->cell_start) return CDT3_ELIMIT;
  /* Two passes: count the entries of each cell, then fill. */
  uint64_t total = 0;
  for (uint32_t i = 0; i < nbox; i++) {
    uint32_t a[3], b[3];
    plc_grid_range(g, box + 6 * (size_t)i, a, b);
    for (uint32_t z = a[2]; z <= b[2]; z++)
      for (uint32_t y = a[1]; y <= b[1]; y++)
        for (uint32_t x = a[0]; x <= b[0]; x++) g->cell_start[plc_grid_cell(g, x, y, z) + 1]++;
    total += (uint64_t)(b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1);
  }
  if (total >= UINT32_MAX) {
    plc_grid_free(g);
    return core_error(ctx, CDT3_ELIMIT, "spatial grid too large (%llu entries)",
                      (unsigned long long)total);
  }
  for (size_t c = 0; c < ncells; c++) g->cell_start[c + 1] += g->cell_start[c];
  g->item = core_malloc(ctx, (total ? total : 1) * sizeof(uint32_t));
  uint32_t *fill = core_malloc(ctx, (ncells ? ncells : 1) * sizeof(uint32_t));
  if (!g->item || !fill) {
    core_free(ctx, fill);
    plc_grid_free(g);
    return CDT3_ELIMIT;
  }
  memcpy(fill, g->cell_start, ncells * sizeof(uint32_t));
  for (uint32_t i = 0; i < nbox; i++) {
    uint32_t a[3], b[3];
    plc_grid_range(g, box + 6 * (size_t)i, a, b);
    for (uint32_t z = a[2]; z <= b[2]; z++)
      for (uint32_t y = a[1]; y <= b[1]; y++)
        for (uint32_t x = a[0]; x <= b[0]; x++) g->item[fill[plc_grid_cell(g, x, y, z)]++] = i;
  }
  core_free(ctx, fill);
  return CDT3_OK;
}

void plc_grid_free(plc_grid *g) {
  if (!g->ctx) return;
  core_free(g->ctx, g->cell_start);
  core_free(g->ctx, g->item);
  g->cell_start = g->item = NULL;
}
