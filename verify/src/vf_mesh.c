/* vf_mesh.c -- reader of TetGen mesh files (see vf_mesh.h). */
#define _POSIX_C_SOURCE 200809L
#include "vf_mesh.h"

#include "vf_hash.h"
#include "vf_text.h"
#include "vf_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int file_exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

/* Reads the header line's integers into h[0..n-1]; missing trailing ones get
 * the defaults already in h. need = how many must be present. */
static int read_header(vf_text *t, long long *h, int n, int need, const char *what) {
  int nx = vf_text_next(t);
  if (nx < 0) return -1;
  if (!nx) {
    t->line++;
    return vf_text_fail(t, "empty file: missing the %s header", what);
  }
  for (int i = 0; i < n; i++) {
    long long v;
    int r = vf_text_int(t, &v, what);
    if (r < 0) return -1;
    if (r > 0) {
      if (i < need) return vf_text_fail(t, "%s header: expected %d numbers", what, need);
      break;
    }
    h[i] = v;
  }
  return 0;
}

/* The next data line, or an "unexpected end of file" failure. */
static int next_row(vf_text *t, uint32_t i, uint32_t n, const char *what) {
  int r = vf_text_next(t);
  if (r < 0) return -1;
  if (r == 0) {
    t->line++;
    return vf_text_fail(t, "unexpected end of file: %u of %u %s read", i, n, what);
  }
  return 0;
}

static uint32_t map_id(long long raw, int base, uint32_t npoints) {
  long long v = raw - base;
  if (v < 0 || v >= (long long)npoints) return VF_BADID;
  return (uint32_t)v;
}

static int read_node(vf_mesh *m, const char *path, char *err, size_t errlen) {
  vf_text t;
  if (vf_text_open(&t, path, err, errlen)) return -1;
  m->kinds_declared = strncmp(t.head, "# cdt3 mesh points", 18) == 0;
  m->claims_declared = strncmp(t.head, "# cdt3 mesh points with claims", 30) == 0;
  long long h[4] = {0, 3, 0, 0};
  int rc = -1;
  if (read_header(&t, h, 4, 1, ".node")) goto out;
  if (h[0] < 0 || h[0] > (long long)UINT32_MAX - 1) {
    vf_text_fail(&t, "bad number of points %lld", h[0]);
    goto out;
  }
  if (h[1] != 3) {
    vf_text_fail(&t, "dimension %lld, expected 3", h[1]);
    goto out;
  }
  if (h[2] < 0 || h[2] > 1000 || (h[3] != 0 && h[3] != 1)) {
    vf_text_fail(&t, "bad attribute count %lld or marker flag %lld", h[2], h[3]);
    goto out;
  }
  m->npoints = (uint32_t)h[0];
  m->nattr = (uint32_t)h[2];
  m->has_pmarker = (int)h[3];
  m->xyz = vf_alloc(m->npoints, 3 * sizeof(double));
  m->attr = m->nattr ? vf_alloc(m->npoints, m->nattr * sizeof(double)) : NULL;
  if (!m->xyz || (m->nattr && !m->attr)) {
    vf_text_fail(&t, "out of memory for %u points", m->npoints);
    goto out;
  }
  for (uint32_t i = 0; i < m->npoints; i++) {
    if (next_row(&t, i, m->npoints, "points")) goto out;
    long long id;
    if (vf_text_int(&t, &id, "point index")) {
      if (t.err[0] == '\0') vf_text_fail(&t, "point index missing");
      goto out;
    }
    if (i == 0) {
      if (id != 0 && id != 1) {
        vf_text_fail(&t, "first point index %lld: must be 0 or 1", id);
        goto out;
      }
      m->base = (int)id;
    } else if (id != (long long)i + m->base) {
      vf_text_fail(&t, "point index %lld, expected %lld", id, (long long)i + m->base);
      goto out;
    }
    for (int k = 0; k < 3; k++) {
      double *x = &m->xyz[3 * (size_t)i + k];
      if (vf_text_double(&t, x, "coordinate")) {
        if (!t.err[0]) vf_text_fail(&t, "point %lld: expected 3 coordinates", id);
        goto out;
      }
      if (*x == 0) *x = 0; /* -0 is the point +0: one location, one bit pattern */
    }
    for (uint32_t k = 0; k < m->nattr; k++)
      if (vf_text_double(&t, &m->attr[(size_t)i * m->nattr + k], "attribute")) {
        if (!t.err[0]) vf_text_fail(&t, "point %lld: expected %u attributes", id, m->nattr);
        goto out;
      }
    if (m->has_pmarker) { /* a marker, when declared, is read and ignored */
      long long mk;
      int r = vf_text_int(&t, &mk, "point marker");
      if (r) {
        if (r > 0) vf_text_fail(&t, "point %lld: boundary marker missing", id);
        goto out;
      }
    }
    if (vf_text_row_end(&t, "point")) goto out;
  }
  if (vf_text_no_more(&t, m->npoints)) goto out;
  rc = 0;
out:
  vf_text_close(&t);
  return rc;
}

static int read_ele(vf_mesh *m, const char *path, char *err, size_t errlen) {
  vf_text t;
  if (vf_text_open(&t, path, err, errlen)) return -1;
  long long h[3] = {0, 4, 0};
  int rc = -1;
  if (read_header(&t, h, 3, 1, ".ele")) goto out;
  if (h[0] < 0 || h[0] > (long long)UINT32_MAX - 1) {
    vf_text_fail(&t, "bad number of tetrahedra %lld", h[0]);
    goto out;
  }
  if (h[1] != 4 && h[1] != 10) {
    vf_text_fail(&t, "%lld nodes per tetrahedron: expected 4 or 10", h[1]);
    goto out;
  }
  if (h[2] < 0 || h[2] > 1000) {
    vf_text_fail(&t, "bad number of attributes %lld", h[2]);
    goto out;
  }
  m->ntets = (uint32_t)h[0];
  m->ntetattr = (uint32_t)h[2];
  m->tet = vf_alloc(m->ntets, 4 * sizeof(uint32_t));
  m->tetattr = m->ntetattr ? vf_alloc(m->ntets, sizeof(double)) : NULL;
  if (!m->tet || (m->ntetattr && !m->tetattr)) {
    vf_text_fail(&t, "out of memory for %u tetrahedra", m->ntets);
    goto out;
  }
  const int plain = h[1] == 4 && !m->ntetattr;
  for (uint32_t i = 0; i < m->ntets; i++) {
    long long id, v, row[5];
    /* the plain row, read with its line or after the line search */
    int fast = plain && vf_text_uints_row(&t, row, 5);
    if (!fast && next_row(&t, i, m->ntets, "tetrahedra")) goto out;
    if (fast || (plain && vf_text_uints(&t, row, 5))) {
      for (int k = 0; k < 4; k++) {
        uint32_t id0 = map_id(row[k + 1], m->base, m->npoints);
        m->tet[4 * (size_t)i + k] = id0;
        if (id0 == VF_BADID && !m->nbad_raw++) {
          m->bad_raw = row[k + 1];
          m->bad_tet = i;
        }
      }
      continue;
    }
    if (vf_text_int(&t, &id, "tetrahedron index")) goto out;
    for (int k = 0; k < 4; k++) {
      int r = vf_text_int(&t, &v, "node index");
      if (r) {
        if (r > 0) vf_text_fail(&t, "tetrahedron %lld: expected 4 node indices", id);
        goto out;
      }
      uint32_t id0 = map_id(v, m->base, m->npoints);
      m->tet[4 * (size_t)i + k] = id0;
      if (id0 == VF_BADID && !m->nbad_raw++) {
        m->bad_raw = v;
        m->bad_tet = i;
      }
    }
    for (int k = 4; k < h[1]; k++) { /* second-order nodes: read, unused */
      int r = vf_text_int(&t, &v, "node index");
      if (r) {
        if (r > 0) vf_text_fail(&t, "tetrahedron %lld: expected %lld node indices", id, h[1]);
        goto out;
      }
    }
    for (uint32_t k = 0; k < m->ntetattr; k++) { /* the first is the region */
      double a;
      int r = vf_text_double(&t, k ? &a : &m->tetattr[i], "region attribute");
      if (r) {
        if (r > 0) vf_text_fail(&t, "tetrahedron %lld: expected %u attributes", id, m->ntetattr);
        goto out;
      }
    }
    if (vf_text_row_end(&t, "tetrahedron")) goto out;
  }
  if (vf_text_no_more(&t, m->ntets)) goto out;
  rc = 0;
out:
  vf_text_close(&t);
  return rc;
}

/* .face (nv = 3) and .edge (nv = 2): "<count> <marker flag>", then rows
 * "<index> <v1> .. <v_nv> [marker] [anything else, e.g. adjacent tets]". */
static int read_cells(vf_mesh *m, const char *path, int nv, uint32_t *count, uint32_t **cells,
                      int32_t **markers, char *err, size_t errlen) {
  vf_text t;
  if (vf_text_open(&t, path, err, errlen)) return -1;
  long long h[2] = {0, 0};
  int rc = -1;
  const char *what = nv == 3 ? ".face" : ".edge";
  if (read_header(&t, h, 2, 1, what)) goto out;
  if (h[0] < 0 || h[0] > (long long)UINT32_MAX - 1 || (h[1] != 0 && h[1] != 1)) {
    vf_text_fail(&t, "bad %s header", what);
    goto out;
  }
  *count = (uint32_t)h[0];
  *cells = vf_alloc(*count, (size_t)nv * sizeof(uint32_t));
  if (h[1]) *markers = vf_alloc(*count, sizeof(int32_t));
  if (!*cells || (h[1] && !*markers)) {
    vf_text_fail(&t, "out of memory");
    goto out;
  }
  for (uint32_t i = 0; i < *count; i++) {
    if (next_row(&t, i, *count, "rows")) goto out;
    long long id, v;
    if (vf_text_int(&t, &id, "index")) goto out;
    for (int k = 0; k < nv; k++) {
      int r = vf_text_int(&t, &v, "node index");
      if (r) {
        if (r > 0) vf_text_fail(&t, "row %lld: expected %d node indices", id, nv);
        goto out;
      }
      (*cells)[(size_t)nv * i + k] = map_id(v, m->base, m->npoints);
    }
    if (h[1]) {
      int r = vf_text_int(&t, &v, "marker");
      if (r) {
        if (r > 0) vf_text_fail(&t, "row %lld: marker missing", id);
        goto out;
      }
      if (v < INT32_MIN || v > INT32_MAX) {
        vf_text_fail(&t, "row %lld: marker %lld out of range", id, v);
        goto out;
      }
      (*markers)[i] = (int32_t)v;
    }
    /* further columns (TetGen -nn: adjacent tets) are allowed */
  }
  if (vf_text_no_more(&t, *count)) goto out;
  rc = 0;
out:
  vf_text_close(&t);
  return rc;
}

/* PREFIX.claims: "<steiner points> <face rows>", then one row per Steiner
 * point "<point> <kind> <c1> <c2>" (ascending, 1-based ids, 0 = none) and one
 * per .face row "<row> <facet>". Ids that name nothing are FILE:LINE errors;
 * whether the claims are true is the checks' business. */
static int read_claims(vf_mesh *m, const char *path, char *err, size_t errlen) {
  vf_text t;
  if (vf_text_open(&t, path, err, errlen)) return -1;
  long long h[2] = {-1, -1};
  int rc = -1;
  if (read_header(&t, h, 2, 2, ".claims")) goto out;
  if (h[0] < 0 || h[0] > (long long)m->npoints || h[1] != (long long)m->nfaces) {
    vf_text_fail(&t, "claims for %lld points and %lld faces; the mesh has %u points and %u .face rows",
                 h[0], h[1], m->npoints, m->nfaces);
    goto out;
  }
  m->claim_kind = vf_zalloc((size_t)m->npoints + 1, 1);
  m->claim_car = vf_alloc(2 * (size_t)m->npoints + 1, sizeof(uint32_t));
  m->claim_face = vf_alloc((size_t)m->nfaces + 1, sizeof(uint32_t));
  if (!m->claim_kind || !m->claim_car || !m->claim_face) {
    vf_text_fail(&t, "out of memory");
    goto out;
  }
  for (size_t i = 0; i < 2 * (size_t)m->npoints; i++) m->claim_car[i] = VF_BADID;
  long long prev = 0;
  for (long long i = 0; i < h[0]; i++) {
    long long x[4];
    if (next_row(&t, (uint32_t)i, (uint32_t)h[0], "point claims")) goto out;
    for (int k = 0; k < 4; k++) {
      int r = vf_text_int(&t, &x[k], "claim");
      if (r) {
        if (r > 0) vf_text_fail(&t, "a point claim has 4 columns");
        goto out;
      }
    }
    if (vf_text_row_end(&t, "point claim")) goto out;
    if (x[0] <= prev || x[0] > (long long)m->npoints) {
      vf_text_fail(&t, "point %lld: not a point, or not after the previous claim's", x[0]);
      goto out;
    }
    prev = x[0];
    if (x[1] < 1 || x[1] > 3 || x[2] < 0 || x[3] < 0 || x[2] > UINT32_MAX || x[3] > UINT32_MAX ||
        (x[1] == 1 && (!x[2] || !x[3])) || (x[1] == 2 && (!x[2] || x[3])) ||
        (x[1] == 3 && (x[2] || x[3]))) {
      vf_text_fail(&t, "point %lld: claim kind %lld with carrier %lld %lld is malformed", x[0], x[1],
                   x[2], x[3]);
      goto out;
    }
    uint32_t v = (uint32_t)(x[0] - 1);
    m->claim_kind[v] = (uint8_t)x[1];
    m->claim_car[2 * (size_t)v] = x[2] ? (uint32_t)(x[2] - 1) : VF_BADID;
    m->claim_car[2 * (size_t)v + 1] = x[3] ? (uint32_t)(x[3] - 1) : VF_BADID;
  }
  for (uint32_t i = 0; i < m->nfaces; i++) {
    long long x[2];
    if (next_row(&t, i, m->nfaces, "face claims")) goto out;
    for (int k = 0; k < 2; k++) {
      int r = vf_text_int(&t, &x[k], "claim");
      if (r) {
        if (r > 0) vf_text_fail(&t, "a face claim has 2 columns");
        goto out;
      }
    }
    if (vf_text_row_end(&t, "face claim")) goto out;
    if (x[0] != (long long)i + 1 || x[1] < 0 || x[1] > UINT32_MAX) {
      vf_text_fail(&t, "face claim %lld %lld: expected row %u and a facet", x[0], x[1], i + 1);
      goto out;
    }
    m->claim_face[i] = x[1] ? (uint32_t)(x[1] - 1) : VF_BADID;
  }
  /* the merged facets: "<count>", then "<facet> <lowest facet of its merged facet>" */
  int r = vf_text_next(&t);
  if (r < 0) goto out;
  if (r > 0) {
    long long nm;
    if (vf_text_int(&t, &nm, "merged facets") || vf_text_row_end(&t, "merged facets")) goto out;
    if (nm < 0 || nm > UINT32_MAX - 1) {
      vf_text_fail(&t, "bad number of merged facets %lld", nm);
      goto out;
    }
    m->claim_merge = vf_alloc(2 * (size_t)nm + 1, sizeof(uint32_t));
    if (!m->claim_merge) {
      vf_text_fail(&t, "out of memory");
      goto out;
    }
    for (long long i = 0; i < nm; i++) {
      long long x[2];
      if (next_row(&t, (uint32_t)i, (uint32_t)nm, "merged facets")) goto out;
      for (int k = 0; k < 2; k++) {
        int q = vf_text_int(&t, &x[k], "facet");
        if (q) {
          if (q > 0) vf_text_fail(&t, "a merged facet row has 2 columns");
          goto out;
        }
      }
      if (vf_text_row_end(&t, "merged facet")) goto out;
      if (x[0] < 1 || x[1] < 1 || x[1] >= x[0] || x[0] > UINT32_MAX) {
        vf_text_fail(&t, "merged facet %lld %lld: the lower facet must come second", x[0], x[1]);
        goto out;
      }
      m->claim_merge[2 * i] = (uint32_t)(x[0] - 1);
      m->claim_merge[2 * i + 1] = (uint32_t)(x[1] - 1);
    }
    m->nclaim_merge = (uint32_t)nm;
    if (vf_text_no_more(&t, (uint64_t)h[0] + m->nfaces + (uint64_t)nm + 1)) goto out;
  }
  m->has_claims = 1;
  rc = 0;
out:
  vf_text_close(&t);
  return rc;
}

int vf_mesh_read(vf_mesh *m, const char *prefix, char *err, size_t errlen) {
  memset(m, 0, sizeof *m);
  size_t n = strlen(prefix) + 9;
  char *path = malloc(n);
  if (!path) {
    snprintf(err, errlen, "%s: out of memory", prefix);
    return -1;
  }
  int rc = -1;
  snprintf(path, n, "%s.node", prefix);
  if (read_node(m, path, err, errlen)) goto out;
  snprintf(path, n, "%s.ele", prefix);
  if (read_ele(m, path, err, errlen)) goto out;
  snprintf(path, n, "%s.face", prefix);
  if (file_exists(path)) {
    m->has_face_file = 1;
    if (read_cells(m, path, 3, &m->nfaces, &m->face, &m->face_marker, err, errlen))
      goto out;
  }
  snprintf(path, n, "%s.edge", prefix);
  if (file_exists(path)) {
    m->has_edge_file = 1;
    if (read_cells(m, path, 2, &m->nedges, &m->edge, &m->edge_marker, err, errlen))
      goto out;
  }
  snprintf(path, n, "%s.claims", prefix);
  if (m->claims_declared && file_exists(path) && read_claims(m, path, err, errlen)) goto out;
  rc = 0;
out:
  free(path);
  if (rc) vf_mesh_free(m);
  return rc;
}

long long vf_mesh_id(const vf_mesh *m, uint32_t v) {
  return (long long)(m->orig && v < m->npoints ? m->orig[v] : v) + m->base;
}

int vf_mesh_hash(const char *prefix, vf_mesh_hashes *h) {
  static const char *ext[4] = {".node", ".ele", ".face", ".edge"};
  size_t n = strlen(prefix) + 8;
  char *path = malloc(n);
  if (!path) return -1;
  int rc = 0;
  for (int k = 0; k < 4; k++) {
    snprintf(path, n, "%s%s", prefix, ext[k]);
    h->present[k] = file_exists(path);
    h->hash[k] = 0;
    if (h->present[k] && vf_fnv1a_file(path, &h->hash[k])) rc = -1;
  }
  free(path);
  return rc;
}

void vf_mesh_set_hashes(vf_mesh *m, const vf_mesh_hashes *h) {
  m->hash_node = h->hash[0];
  m->hash_ele = h->hash[1];
  m->hash_face = h->hash[2];
  m->hash_edge = h->hash[3];
}

void vf_mesh_free(vf_mesh *m) {
  free(m->claim_kind);
  free(m->claim_car);
  free(m->claim_face);
  free(m->claim_merge);
  free(m->tetattr);
  free(m->orig);
  free(m->label);
  free(m->xyz);
  free(m->attr);
  free(m->tet);
  free(m->face);
  free(m->face_marker);
  free(m->edge);
  free(m->edge_marker);
  memset(m, 0, sizeof *m);
}
