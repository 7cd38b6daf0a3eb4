/* vf_locate.c -- grid of query boxes, one pass over the tets (see vf_locate.h). */
#include "vf_locate.h"

#include "vf_par.h"
#include "vf_topo.h"
#include "vf_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct grid {
  double lo[3], hi[3], scale[3];
  int g[3];           /* cells per axis */
  uint32_t *coff;     /* g0 g1 g2 + 1 */
  uint32_t *cq;       /* queries per cell */
  double *cbox;       /* their boxes, in the same order (read in sequence) */
} grid;

/* Cell of coordinate x on axis k: monotone in x, clamped to [0, g). */
static int cell_of(const grid *gr, int k, double x) {
  double c = floor((x - gr->lo[k]) * gr->scale[k]);
  if (!(c >= 0)) return 0; /* also NaN */
  if (c >= gr->g[k]) return gr->g[k] - 1;
  return (int)c;
}

static size_t cell_id(const grid *gr, int i, int j, int l) {
  return ((size_t)i * (size_t)gr->g[1] + (size_t)j) * (size_t)gr->g[2] + (size_t)l;
}

/* Cells of about equal side L, about two per query, over the axes the
 * queries spread along (a set of queries on a line gets cells along it). */
static void grid_size(grid *gr, uint32_t nq) {
  double ext[3], prod = 1;
  int k = 0;
  for (int a = 0; a < 3; a++) {
    ext[a] = gr->hi[a] - gr->lo[a];
    if (ext[a] > 0 && isfinite(ext[a])) {
      prod *= ext[a];
      k++;
    }
  }
  double target = 2.0 * nq + 1, L = k ? pow(prod / target, 1.0 / k) : 0;
  size_t cells = 1;
  for (int a = 0; a < 3; a++) {
    double ga = ext[a] > 0 && isfinite(ext[a]) && L > 0 ? floor(ext[a] / L) + 1 : 1;
    gr->g[a] = ga > 1024 ? 1024 : (int)ga;
    cells *= (size_t)gr->g[a];
  }
  while (cells > ((size_t)1 << 22)) { /* bound the grid's memory */
    cells = 1;
    for (int a = 0; a < 3; a++) {
      gr->g[a] = gr->g[a] > 1 ? (gr->g[a] + 1) / 2 : 1;
      cells *= (size_t)gr->g[a];
    }
  }
  for (int a = 0; a < 3; a++)
    gr->scale[a] = ext[a] > 0 && isfinite(ext[a]) ? gr->g[a] / ext[a] : 0;
}

typedef struct pass {
  const vf_mesh *m;
  const grid *gr;
  const double *qbox;
  vf_u32v pairs[VF_MAXTHREADS]; /* (query, tet) pairs in tet order */
  int oom[VF_MAXTHREADS];
} pass;

static void tet_range(void *arg, size_t lo, size_t hi, int k) {
  pass *ps = arg;
  const vf_mesh *m = ps->m;
  const grid *gr = ps->gr;
  for (size_t t = lo; t < hi; t++) {
    const uint32_t *v = m->tet + 4 * t;
    if (v[0] == VF_BADID || v[1] == VF_BADID || v[2] == VF_BADID || v[3] == VF_BADID) continue;
    /* the box axis by axis, left at the first axis missing the grid's box */
    double b[6];
    int ax = 0;
    for (; ax < 3; ax++) {
      double x = m->xyz[3 * (size_t)v[0] + ax];
      b[ax] = b[3 + ax] = x;
      for (int i = 1; i < 4; i++) {
        x = m->xyz[3 * (size_t)v[i] + ax];
        if (x < b[ax]) b[ax] = x;
        if (x > b[3 + ax]) b[3 + ax] = x;
      }
      if (b[3 + ax] < gr->lo[ax] || b[ax] > gr->hi[ax]) break;
    }
    if (ax < 3) continue;
    int c0[3], c1[3];
    for (int a = 0; a < 3; a++) {
      c0[a] = cell_of(gr, a, b[a]);
      c1[a] = cell_of(gr, a, b[3 + a]);
    }
    for (int i = c0[0]; i <= c1[0]; i++)
      for (int j = c0[1]; j <= c1[1]; j++)
        for (int l = c0[2]; l <= c1[2]; l++) {
          size_t cell = cell_id(gr, i, j, l);
          for (uint32_t s = gr->coff[cell]; s < gr->coff[cell + 1]; s++) {
            uint32_t q = gr->cq[s];
            const double *qb = gr->cbox + 6 * (size_t)s;
            if (qb[3] < b[0] || qb[0] > b[3] || qb[4] < b[1] || qb[1] > b[4] || qb[5] < b[2] ||
                qb[2] > b[5])
              continue;
            /* a query box spanning several cells is met in each: report the
             * pair only in the first cell common to both boxes */
            int first = 1;
            int cc[3] = {i, j, l};
            for (int a = 0; a < 3 && first; a++) {
              int q0 = cell_of(gr, a, qb[a]);
              int m0 = q0 > c0[a] ? q0 : c0[a];
              if (cc[a] != m0) first = 0;
            }
            if (!first) continue;
            if (vf_u32v_push(&ps->pairs[k], q) || vf_u32v_push(&ps->pairs[k], (uint32_t)t)) {
              ps->oom[k] = 1;
              return;
            }
          }
        }
  }
}

int vf_locate_candidates(const vf_mesh *m, uint32_t nq, const double *qbox, int threads,
                         vf_cand *out) {
  memset(out, 0, sizeof *out);
  out->nq = nq;
  out->off = vf_zalloc((size_t)nq + 2, sizeof(uint32_t));
  if (!out->off) return -1;
  if (nq == 0 || m->ntets == 0) {
    out->tet = vf_alloc(1, sizeof(uint32_t));
    return out->tet ? 0 : -1;
  }
  grid gr;
  memset(&gr, 0, sizeof gr);
  for (int a = 0; a < 3; a++) {
    gr.lo[a] = qbox[a];
    gr.hi[a] = qbox[3 + a];
  }
  for (uint32_t q = 0; q < nq; q++)
    for (int a = 0; a < 3; a++) {
      if (qbox[6 * (size_t)q + a] < gr.lo[a]) gr.lo[a] = qbox[6 * (size_t)q + a];
      if (qbox[6 * (size_t)q + 3 + a] > gr.hi[a]) gr.hi[a] = qbox[6 * (size_t)q + 3 + a];
    }
  grid_size(&gr, nq);
  size_t ncell = (size_t)gr.g[0] * (size_t)gr.g[1] * (size_t)gr.g[2];
  int rc = -1;
  pass ps;
  memset(&ps, 0, sizeof ps);
  gr.coff = vf_zalloc(ncell + 2, sizeof(uint32_t));
  vf_u32v cq = {0}; /* (cell, query) pairs */
  if (!gr.coff) goto out;
  for (uint32_t q = 0; q < nq; q++) {
    const double *qb = qbox + 6 * (size_t)q;
    int c0[3], c1[3];
    for (int a = 0; a < 3; a++) {
      c0[a] = cell_of(&gr, a, qb[a]);
      c1[a] = cell_of(&gr, a, qb[3 + a]);
    }
    for (int i = c0[0]; i <= c1[0]; i++)
      for (int j = c0[1]; j <= c1[1]; j++)
        for (int l = c0[2]; l <= c1[2]; l++) {
          uint32_t cell = (uint32_t)cell_id(&gr, i, j, l);
          if (vf_u32v_push(&cq, cell) || vf_u32v_push(&cq, q)) goto out;
          gr.coff[cell + 2]++;
        }
  }
  for (size_t c = 0; c < ncell; c++) gr.coff[c + 2] += gr.coff[c + 1];
  gr.cq = vf_alloc(cq.n / 2 + 1, sizeof(uint32_t));
  gr.cbox = vf_alloc(3 * cq.n + 1, sizeof(double));
  if (!gr.cq || !gr.cbox) goto out;
  for (size_t i = 0; i < cq.n; i += 2) {
    uint32_t s = gr.coff[cq.v[i] + 1]++;
    gr.cq[s] = cq.v[i + 1];
    memcpy(gr.cbox + 6 * (size_t)s, qbox + 6 * (size_t)cq.v[i + 1], 6 * sizeof(double));
  }
  ps.m = m;
  ps.gr = &gr;
  ps.qbox = qbox;
  int nch = vf_par_chunks(threads, m->ntets, 16384);
  vf_par_for(nch, m->ntets, tet_range, &ps);
  size_t np = 0;
  for (int k = 0; k < nch; k++) {
    if (ps.oom[k]) goto out;
    np += ps.pairs[k].n / 2;
  }
  if (np >= UINT32_MAX) goto out;
  out->tet = vf_alloc(np + 1, sizeof(uint32_t));
  if (!out->tet) goto out;
  /* stable counting sort by query: chunks in order, pairs in tet order */
  for (int k = 0; k < nch; k++)
    for (size_t i = 0; i < ps.pairs[k].n; i += 2) out->off[ps.pairs[k].v[i] + 2]++;
  for (uint32_t q = 0; q < nq; q++) out->off[q + 2] += out->off[q + 1];
  for (int k = 0; k < nch; k++)
    for (size_t i = 0; i < ps.pairs[k].n; i += 2)
      out->tet[out->off[ps.pairs[k].v[i] + 1]++] = ps.pairs[k].v[i + 1];
  rc = 0;
out:
  for (int k = 0; k < VF_MAXTHREADS; k++) vf_u32v_free(&ps.pairs[k]);
  vf_u32v_free(&cq);
  free(gr.coff);
  free(gr.cq);
  free(gr.cbox);
  if (rc) vf_cand_free(out);
  return rc;
}

void vf_cand_free(vf_cand *c) {
  free(c->off);
  free(c->tet);
  memset(c, 0, sizeof *c);
}

int vf_tet_contains(vf_num *nm, const vf_mesh *m, uint32_t t, const double *x) {
  const uint32_t *tv = m->tet + 4 * (size_t)t;
  for (int i = 0; i < 4; i++) {
    const int *o = VF_FACE_OUT[i];
    if (vf_orient3d(nm, m->xyz + 3 * (size_t)tv[o[0]], m->xyz + 3 * (size_t)tv[o[1]],
                    m->xyz + 3 * (size_t)tv[o[2]], x) > 0)
      return 0;
  }
  return 1;
}
