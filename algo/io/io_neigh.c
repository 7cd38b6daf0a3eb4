/* io_neigh.c -- tetrahedron neighbours of an output mesh (for TetGen's
 * .neigh): faces matched by their sorted vertex triples, bucketed by the
 * smallest vertex (a counting sort), each bucket sorted by the other two. */
#include "mesh.h"
#include "io.h"

#include <string.h>

/* The face of tet t opposite its vertex i, sorted: a < b < c. */
static void face_key(const cdt3_mesh *m, uint64_t id, uint32_t *a, uint64_t *bc) {
  const uint32_t *t = m->tet + 4 * (id >> 2);
  uint32_t v[3], k = 0;
  for (uint32_t j = 0; j < 4; j++)
    if (j != (id & 3)) v[k++] = t[j];
  if (v[0] > v[1]) { uint32_t x = v[0]; v[0] = v[1]; v[1] = x; }
  if (v[1] > v[2]) { uint32_t x = v[1]; v[1] = v[2]; v[2] = x; }
  if (v[0] > v[1]) { uint32_t x = v[0]; v[0] = v[1]; v[1] = x; }
  *a = v[0];
  *bc = (uint64_t)v[1] << 32 | v[2];
}

/* Shell sort of one bucket's face ids by their (b, c) key: in place, no
 * recursion, no comparator context needed. */
static void sort_bucket(const cdt3_mesh *m, uint64_t *ids, size_t n) {
  static const size_t gaps[] = {701, 301, 132, 57, 23, 10, 4, 1};
  for (size_t g = 0; g < sizeof gaps / sizeof gaps[0]; g++) {
    size_t gap = gaps[g];
    for (size_t i = gap; i < n; i++) {
      uint64_t x = ids[i], kx;
      uint32_t a;
      face_key(m, x, &a, &kx);
      size_t j = i;
      for (; j >= gap; j -= gap) {
        uint64_t ky;
        face_key(m, ids[j - gap], &a, &ky);
        if (ky <= kx) break;
        ids[j] = ids[j - gap];
      }
      ids[j] = x;
    }
  }
}

cdt3_status io_tet_neighbours(cdt3_ctx *ctx, const cdt3_mesh *m, uint32_t **out) {
  *out = NULL;
  size_t nf = 4 * (size_t)m->ntets;
  uint32_t *nb = core_malloc(ctx, nf * sizeof *nb + 1);
  size_t *start = core_calloc(ctx, (size_t)m->npoints + 2, sizeof *start);
  uint64_t *ids = core_malloc(ctx, nf * sizeof *ids + 1);
  cdt3_status st = (nb && start && ids) ? CDT3_OK : CDT3_ELIMIT;
  if (!st) {
    uint32_t a;
    uint64_t bc;
    for (uint64_t id = 0; id < nf; id++) {
      face_key(m, id, &a, &bc);
      start[a + 2]++;
    }
    for (size_t v = 2; v < (size_t)m->npoints + 2; v++) start[v] += start[v - 1];
    for (uint64_t id = 0; id < nf; id++) {
      face_key(m, id, &a, &bc);
      ids[start[a + 1]++] = id;
    }
    /* now bucket v is ids[start[v] .. start[v+1]) */
    for (size_t i = 0; i < nf; i++) nb[i] = UINT32_MAX;
    for (uint32_t v = 0; v < m->npoints && !st; v++) {
      uint64_t *b = ids + start[v];
      size_t n = start[v + 1] - start[v];
      sort_bucket(m, b, n);
      for (size_t i = 0; i + 1 < n; i++) {
        uint64_t k0, k1;
        face_key(m, b[i], &a, &k0);
        face_key(m, b[i + 1], &a, &k1);
        if (k0 != k1) continue;
        if (i + 2 < n) {
          uint64_t k2;
          face_key(m, b[i + 2], &a, &k2);
          if (k2 == k0)
            st = core_error(ctx, CDT3_EFAIL, "mesh: a triangle (%u %u %u) is a face of three tetrahedra", v,
                            (uint32_t)(k0 >> 32), (uint32_t)k0);
        }
        nb[b[i]] = (uint32_t)(b[i + 1] >> 2);
        nb[b[i + 1]] = (uint32_t)(b[i] >> 2);
        i++;
      }
    }
  }
  core_free(ctx, start);
  core_free(ctx, ids);
  if (st) {
    core_free(ctx, nb);
    return st;
  }
  *out = nb;
  return CDT3_OK;
}
