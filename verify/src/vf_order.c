/* vf_order.c -- Morton renumbering of mesh points (see vf_order.h). */
#include "vf_order.h"

#include "vf_util.h"

#include <stdlib.h>
#include <string.h>

uint64_t vf_spread3(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

static void relabel(uint32_t *ids, size_t n, const uint32_t *label) {
  for (size_t i = 0; i < n; i++)
    if (ids[i] != VF_BADID) ids[i] = label[ids[i]];
}

int vf_mesh_morton(vf_mesh *m) {
  uint32_t n = m->npoints;
  uint32_t *orig = vf_alloc((size_t)n + 1, sizeof(uint32_t));
  uint32_t *label = vf_alloc((size_t)n + 1, sizeof(uint32_t));
  uint64_t *key = vf_alloc((size_t)n + 1, sizeof(uint64_t));
  uint64_t *tk = vf_alloc((size_t)n + 1, sizeof(uint64_t));
  uint32_t *tv = vf_alloc((size_t)n + 1, sizeof(uint32_t));
  double *xyz = vf_alloc((size_t)n + 1, 3 * sizeof(double));
  double *attr = m->nattr ? vf_alloc((size_t)n + 1, m->nattr * sizeof(double)) : NULL;
  uint8_t *ck = m->claim_kind ? vf_alloc((size_t)n + 1, 1) : NULL;
  uint32_t *cc = m->claim_kind ? vf_alloc(2 * (size_t)n + 1, sizeof(uint32_t)) : NULL;
  if (!orig || !label || !key || !tk || !tv || !xyz || (m->nattr && !attr) ||
      (m->claim_kind && (!ck || !cc))) {
    free(ck);
    free(cc);
    free(orig);
    free(label);
    free(key);
    free(tk);
    free(tv);
    free(xyz);
    free(attr);
    return -1;
  }
  /* coordinates quantized to 21 bits per axis over the bounding box; the
   * quantization only orders, it decides nothing */
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, sc[3];
  for (uint32_t v = 0; v < n; v++)
    for (int a = 0; a < 3; a++) {
      double x = m->xyz[3 * (size_t)v + a];
      if (v == 0 || x < lo[a]) lo[a] = x;
      if (v == 0 || x > hi[a]) hi[a] = x;
    }
  for (int a = 0; a < 3; a++) {
    double w = hi[a] - lo[a];
    sc[a] = w > 0 && w < 1e300 ? 2097151.0 / w : 0;
  }
  for (uint32_t v = 0; v < n; v++) {
    uint64_t q[3];
    for (int a = 0; a < 3; a++) {
      double f = (m->xyz[3 * (size_t)v + a] - lo[a]) * sc[a];
      q[a] = f >= 0 && f <= 2097151.0 ? (uint64_t)f : f > 0 ? 2097151u : 0;
    }
    key[v] = vf_spread3(q[0]) | vf_spread3(q[1]) << 1 | vf_spread3(q[2]) << 2;
    orig[v] = v;
  }
  vf_sort_kv(key, orig, n, (1ULL << 63) - 1, tk, tv); /* stable: ties in file order */
  for (uint32_t i = 0; i < n; i++) label[orig[i]] = i;
  for (uint32_t i = 0; i < n; i++) {
    tv[i] = orig[i]; /* tv: this relabelling's old id of each new id */
    memcpy(xyz + 3 * (size_t)i, m->xyz + 3 * (size_t)orig[i], 3 * sizeof(double));
    if (attr)
      memcpy(attr + (size_t)i * m->nattr, m->attr + (size_t)orig[i] * m->nattr,
             m->nattr * sizeof(double));
  }
  relabel(m->tet, 4 * (size_t)m->ntets, label);
  relabel(m->face, 3 * (size_t)m->nfaces, label);
  relabel(m->edge, 2 * (size_t)m->nedges, label);
  if (m->orig) /* renumbered before: compose, so orig still names file ids */
    for (uint32_t i = 0; i < n; i++) orig[i] = m->orig[tv[i]];
  for (uint32_t i = 0; i < n; i++) label[orig[i]] = i;
  if (m->claim_kind) { /* per point claims follow their points */
    for (uint32_t i = 0; i < n; i++) {
      ck[i] = m->claim_kind[tv[i]];
      cc[2 * (size_t)i] = m->claim_car[2 * (size_t)tv[i]];
      cc[2 * (size_t)i + 1] = m->claim_car[2 * (size_t)tv[i] + 1];
    }
    free(m->claim_kind);
    free(m->claim_car);
    m->claim_kind = ck;
    m->claim_car = cc;
  }
  free(m->xyz);
  m->xyz = xyz;
  if (attr) {
    free(m->attr);
    m->attr = attr;
  }
  free(m->orig);
  free(m->label);
  m->orig = orig;
  m->label = label;
  free(key);
  free(tk);
  free(tv);
  return 0;
}
