/* test_vf_plcread.c -- the verifier's own PLC readers (vf_plcfile.h) against
 * libcdt3's (cdt3_plc_read), which they must match without sharing code:
 *   test_vf_plcread [FILE...]
 * Every FILE (corpus files: shared, generated, fetched) is read by both; both
 * must accept it and give identical PLCs (points bit for bit, markers, source
 * lines of text formats, facets, polygons, holes, segments, regions), or both
 * reject it with the same class of error (bad input / beyond a limit). Then a
 * built-in set of valid and malformed inputs (those of algo/io/tests and more,
 * written to a temporary folder) is compared the same way, and every message
 * of the verifier's readers must start with "FILE:LINE: " (binary data:
 * "FILE:offset N: "). When libcdt3 merges repeated points after reading, the
 * PLCs are compared after the verifier's own merge rule (vf_plc.h). */
#define _POSIX_C_SOURCE 200809L
#include "plc/plc.h"
#include "test.h"
#include "vf_plc.h"
#include "vf_plcfile.h"
#include "vf_rd.h"
#include "vf_plccmp.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int nfiles, naccepted, nrejected, nmerged_cmp;

/* 0 accepted, 1 bad input, 2 beyond a limit */
static int cls_cdt3(cdt3_status st) { return st == CDT3_OK ? 0 : st == CDT3_ELIMIT ? 2 : 1; }
static int cls_vf(int rc) { return rc == VF_RD_OK ? 0 : rc == VF_RD_LIMIT ? 2 : 1; }

/* The PLCs after the verifier's merge rule, facet by facet as coordinates:
 * for a libcdt3 that merges repeated points itself (and drops what collapses). */
static const char *diff_merged(const vf_plcfile *f, const cdt3_plc *c) {
  vf_plcfile cp, theirs; /* copies: vf_plc_from_file takes their arrays */
  memset(&cp, 0, sizeof cp);
  memset(&theirs, 0, sizeof theirs);
  char err[256];
  vf_plc a, b;
  cp.firstnumber = f->firstnumber;
  vf_rd r;
  vf_rd_init(&r, "a", "", 0, 0, &cp, err, sizeof err);
  int rc = 0;
  for (uint32_t i = 0; !rc && i < f->npoints; i++) rc = vf_rd_point(&r, f->xyz + 3 * (size_t)i, 0, f->ploc[i], NULL);
  for (uint32_t q = 0; !rc && q < f->nfacets; q++) {
    uint32_t np = f->fpoly[q + 1] - f->fpoly[q], *sz = malloc((np + 1) * sizeof *sz);
    for (uint32_t k = 0; k < np; k++) sz[k] = f->pvert[f->fpoly[q] + k + 1] - f->pvert[f->fpoly[q] + k];
    rc = vf_rd_facet(&r, np, sz, f->vert + f->pvert[f->fpoly[q]], 0, NULL, f->fmarker[q], f->floc[q]);
    free(sz);
  }
  vf_rd_init(&r, "b", "", 0, 0, &theirs, err, sizeof err);
  for (uint32_t i = 0; !rc && i < c->npoints; i++) rc = vf_rd_point(&r, c->xyz + 3 * (size_t)i, 0, plc_point_line(c, i), NULL);
  for (uint32_t q = 0; !rc && q < c->nfacets; q++) {
    uint32_t np = c->facet_poly[q + 1] - c->facet_poly[q], *sz = malloc((np + 1) * sizeof *sz);
    for (uint32_t k = 0; k < np; k++) sz[k] = plc_poly_nverts(c, c->facet_poly[q] + k);
    rc = vf_rd_facet(&r, np, sz, c->vert + c->poly_vert[c->facet_poly[q]], 0, NULL, c->facet_marker[q],
                     c->facet_line[q]);
    free(sz);
  }
  if (rc) return "copy failed";
  if (vf_plc_from_file(&a, &cp, "a", err, sizeof err)) return "out of memory";
  if (vf_plc_from_file(&b, &theirs, "b", err, sizeof err)) {
    vf_plc_free(&a);
    return "out of memory";
  }
  const char *why = NULL;
  uint32_t fa = 0, fb = 0;
  for (;;) {
    while (fa < a.nfacets && a.fpoly[fa] == a.fpoly[fa + 1]) fa++; /* empty after merging */
    while (fb < b.nfacets && b.fpoly[fb] == b.fpoly[fb + 1]) fb++;
    if (fa == a.nfacets || fb == b.nfacets) {
      if (fa != a.nfacets || fb != b.nfacets) why = "facets left after merging";
      break;
    }
    uint32_t na = a.fpoly[fa + 1] - a.fpoly[fa], nb = b.fpoly[fb + 1] - b.fpoly[fb];
    if (na != nb || a.file.floc[fa] != b.file.floc[fb] || a.fmarker[fa] != b.fmarker[fb]) {
      why = "merged facets";
      break;
    }
    for (uint32_t k = 0; k < na && !why; k++) {
      uint32_t qa = a.fpoly[fa] + k, qb = b.fpoly[fb] + k;
      uint32_t ka = a.pvert[qa + 1] - a.pvert[qa], kb = b.pvert[qb + 1] - b.pvert[qb];
      if (ka != kb) why = "merged polygon sizes";
      for (uint32_t j = 0; j < ka && !why; j++)
        if (!same_d(a.xyz + 3 * (size_t)a.vert[a.pvert[qa] + j], b.xyz + 3 * (size_t)b.vert[b.pvert[qb] + j], 3))
          why = "merged polygon corners";
    }
    fa++;
    fb++;
  }
  vf_plc_free(&a);
  vf_plc_free(&b);
  return why;
}

/* Reads path with both; checks agreement. verbose: one line per file. */
static void compare(const char *path, int verbose) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  REQUIRE(ctx);
  cdt3_plc *c = NULL;
  cdt3_status st = cdt3_plc_read(ctx, path, &c);
  vf_plcfile f;
  char err[1200];
  int rc = vf_plcfile_read(&f, path, err, sizeof err);
  nfiles++;
  int kc = cls_cdt3(st), kv = cls_vf(rc);
  CHECKF(kc == kv, "%s: libcdt3 %s (%s), verifier %s (%s)", path,
         kc ? "rejects" : "accepts", kc ? cdt3_ctx_error(ctx) : "", kv ? "rejects" : "accepts",
         kv ? err : "");
  if (!kc && !kv) {
    naccepted++;
    const char *why = diff_raw(&f, c);
    if (why && c->npoints < f.npoints) { /* libcdt3 merged repeated points */
      why = diff_merged(&f, c);
      nmerged_cmp++;
    }
    CHECKF(why == NULL, "%s: the PLCs differ in their %s", path, why);
    if (verbose) printf("%s: same PLC (%u points, %u facets)\n", path, f.npoints, f.nfacets);
  } else if (kc && kv) {
    nrejected++;
    /* the verifier's message names the file and a line (or an offset) */
    /* (an error in the .node a .poly takes its points from names that file) */
    const char *dot = strrchr(path, '.');
    size_t n = strlen(path), stem = dot ? (size_t)(dot - path) : n;
    if (strncmp(err, path, n) != 0 && !strncmp(err, path, stem) && !strncmp(err + stem, ".node:", 6))
      n = stem + 5;
    int located = !strncmp(err, path, stem) && err[n] == ':' &&
                  ((err[n + 1] >= '0' && err[n + 1] <= '9') || !strncmp(err + n + 1, "offset ", 7));
    CHECKF(located || kv == 2 || strstr(err, "cannot open"), "%s: message '%s' is not FILE:LINE: ...",
           path, err);
    if (verbose) printf("%s: both reject: %s | %s\n", path, cdt3_ctx_error(ctx), err);
  }
  if (!rc) vf_plcfile_free(&f);
  cdt3_plc_free(c);
  cdt3_ctx_free(ctx);
}

/* ------------------------------------------------------------ built-in cases */

static char dir[512];

static void put(const char *name, const void *data, size_t n) {
  char path[700];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *fp = fopen(path, "wb");
  REQUIRE(fp);
  REQUIRE(fwrite(data, 1, n, fp) == n);
  fclose(fp);
}

static void one(const char *name, const void *data, size_t n) {
  put(name, data, n);
  char path[700];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  compare(path, 0);
}
#define ONE(name, text) one(name, text, strlen(text))

static const char *const PTS = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";

static void tetgen_cases(void) {
  static const char *const node[] = {
      "# comment\r\n3 3 1 1\r\n0 1.5 -2 3e-3 7.25 4 # first\r\n\r\n1 0.1 0.2 0.3 0 -1\r\n2 -0 1e300 5\r\n",
      "", "# only a comment\n\n", "4 3 0 0\n1 0 0 0\n2 1 0 0\n", "2 3 0 0\n1 0 0 0\n2 x 0 0\n",
      "2 3 0 0\n1 0 0 0\n2 1.0.0 0 0\n", "1 3 0 0\n1 nan 0 0\n", "1 3 0 0\n1 0 -inf 0\n",
      "1 3 0 0\n1 0 1e999 0\n", "1 3 0 0\n1 0 0\n", "1 2 0 0\n1 0 0\n", "1 3 0 0\n5 0 0 0\n",
      "-1 3 0 0\n", "x 3 0 0\n", "1.5 3 0 0\n1 0 0 0\n", "1 3 0 2\n1 0 0 0\n",
      "1 3 0 1\n1 0 0 0 1.5\n", "1 3 0 1\n1 0 0 0 99999999999\n", "1 3 0 0\n1 0 0 0\n2 1 1 1\n",
      "99999999999 3 0 0\n1 0 0 0\n", "99999999999999999999999 3 0 0\n",
      "4000000000 3 0 0\n1 0 0 0\n", "0 3 0 0 extra\n", "1 3 2 0\n1 0 0 0 1 nan\n",
      "1 3 0 0\n0 0x1p-3 1e-320 +4\n", "2\n1 0 0 0\n2 1 1 1 # dim defaults to 3\n",
      "1 3 0 0\n1 1e-999 0 0\n", "1 3 0 0\n1 0#c 0 0\n", "1 3 0 0\n1 00000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001 0 0\n",
      "1 3 0 0\n2147483648 0 0 0\n", "1 3 0 1\n1 0 0 0 2147483648\n"};
  char name[64];
  for (size_t i = 0; i < sizeof node / sizeof node[0]; i++) {
    snprintf(name, sizeof name, "n%zu.node", i);
    ONE(name, node[i]);
  }
  static const char *const poly[] = {
      "3 1\n1 1 -3\n4 1 2 3 4\n1 0.5 0.5 0\n3 0 9\n4 1 2\n 3 4\n2 1 3\n1 2\n1\n4 1 2 4 3\n"
      "1\n1 0.5 0.5 0.5\n2\n1 0.1 0.2 0.3 10 0.5\n2 0.4 0.5 0.6\n",
      "1\n1\n3 1 2 3\n", "", "2 0\n1\n3 1 2 3\n", "1 0\n1\n3 1 2 5\n", "1 0\n1\n3 1 2 0\n",
      "1 0\n1\n3 1 2 -2\n", "1 0\n0\n", "1 0\n1\n0\n", "1 0\n1\n4 1 2 2 3\n", "1 0\n1\n3 1 2 1\n",
      "1 0\n1\n2 3 3\n", "1 0\n1\n4 1 2\n3\n", "1 0\n1\n3 1 2 x\n", "1 2\n",
      "1 1\n1 1 7\n3 1 2 3\n1 0 nan 0\n", "1 1\n1 2 7\n3 1 2 3\n1 0 0 0\n",
      "1 0\n1\n3 1 2 3\n2\n1 0 0 0\n", "1 0\n1\n3 1 2 3\n0\n1\n1 0 0 0 abc\n",
      "1 0\n1\n3 1 2 3\n0\n1\n1 0 0\n", "1 0\n1\n3 1 2 3\n0\n0\n7\n", "-1 0\n",
      "1 0\n4000000000\n3 1 2 3\n", "1 0\n1\n4000000000 1 2 3\n",
      "1 0\n1 4000000000\n3 1 2 3\n1 0 0 0\n", "1 0\n1\n3 1 # a comment\n\n 2 3 extra\n",
      "1 1\n1 0\n3 1 2 3\n0\n1\n1 0 0 0 1 inf\n", "1 0\n1\n1 4\n", "1 1\n2 0 -7\n3 1 2 3\n2 2 4\n",
      "1\n1 0 4\n3 1 2 3\n", "1 0\n1\n3 1 2 3\n0\n1\n1 0 0 0 1 -1\n", "1 0\n1\n3 1 2 4 5\n"};
  char buf[2048];
  for (size_t i = 0; i < sizeof poly / sizeof poly[0]; i++) {
    snprintf(name, sizeof name, "p%zu.poly", i);
    snprintf(buf, sizeof buf, "%s%s", PTS, poly[i]);
    ONE(name, buf);
    snprintf(name, sizeof name, "s%zu.smesh", i); /* the same text as .smesh: other errors */
    ONE(name, buf);
  }
  static const char *const smesh[] = {
      "4 1\n3 1 2 3 -1\n3 1 2 4\n3 2 3\n 4\n3 1 3 4 4\n0\n1\n1 .1 .1 .1 3 -1\n", "1 0\n3 1 2 9\n",
      "1 0\n0\n", "2 1\n3 1 2 3 1\n", "1 1\n3 1 2 3 x\n", "1 0\n3 1 3 3\n", "1 0\n3 1 2 3\n0\n0\n0\n",
      "1 1\n3 1 2\n3 7\n"};
  for (size_t i = 0; i < sizeof smesh / sizeof smesh[0]; i++) {
    snprintf(name, sizeof name, "m%zu.smesh", i);
    snprintf(buf, sizeof buf, "%s%s", PTS, smesh[i]);
    ONE(name, buf);
  }
  /* points from the .node of the same stem; a missing one; a broken one */
  put("withnode.node", PTS, strlen(PTS));
  ONE("withnode.poly", "0 3 0 0\n1 0\n1\n3 1 2 3\n");
  ONE("withnode.smesh", "0 3 0 0\n1 0\n3 1 2 4\n");
  ONE("nonode.poly", "0 3 0 0\n1 0\n1\n3 1 2 3\n");
  put("badnode.node", "2 3 0 0\n1 0 0 0\n", 16);
  ONE("badnode.poly", "0\n0\n");
  put("zeronode.node", "0 3 0 0\n", 8);
  ONE("zeronode.poly", "0\n1\n1\n3 1 2 3\n");
}

static void surface_cases(void) {
  static const char *const off[] = {
      "OFF # cube corner\n# counts\n4 2 0\n0 0 0\n1 0 0\n0 1 0 1 0 0 1\n0 0 1\n3 0 1 2 255 0 0\n4 0 1\n3 2 0.5 0.5 0.5\n",
      "COFF 3 1 3\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 2 1 0\n", "", "\n\nPFF\n3 1 0\n",
      "4OFF\n3 1 0\n", "OFF BINARY\n", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n",
      "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 0 2\n", "OFF\n3 1 0\n0 0 0\n1 0 0\n",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n", "OFF\nthree 1 0\n",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "OFF\n", "STCNOFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3\n0 1\n2\n", "OFFX\n", "8 6 12\n",
      "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 # face\n\n\n", "OFF 3\n"};
  char name[64];
  for (size_t i = 0; i < sizeof off / sizeof off[0]; i++) {
    snprintf(name, sizeof name, "o%zu.off", i);
    ONE(name, off[i]);
  }
  static const char *const obj[] = {
      "# obj\nmtllib x.mtl\nv 0 0 0\nv 1 0 0 1.0\nv 0 1 0 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\ng part\n"
      "usemtl m\ns off\nf 1/1/1 2/1/1 3/1/1\nv 0 0 1\nf -4//1 -3//1 -1//1\nl 1 2\nf 1/2 3/1 4\n",
      "v 0 0 0\nv 1 0 0\nf 1 2\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\nv 1 1 1\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 x 3\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -3\n", "v 0 0\n",
      "v 0 0 0\nv 0 inf 0\n", "", "vv 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf +1 2 3 # t\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 99999999999999999999\n"};
  for (size_t i = 0; i < sizeof obj / sizeof obj[0]; i++) {
    snprintf(name, sizeof name, "j%zu.obj", i);
    ONE(name, obj[i]);
  }
  static const char *const medit[] = {
      "MeshVersionFormatted 2\n# c\ndimension\n3\nVertices 4\n0 0 0 1\n1 0 0 2\n0 1 0 0\n0 0 1 0\n"
      "TRIANGLES\n1\n1 2 3 7\nQuadrilaterals 1\n1 2 4 3 -8\nEdges 1\n1 4 5\nCorners 1 1\nTetrahedra\n"
      "1\n1 2 3 4 0\nNormals 1 0 0 1.0\nEnd\n",
      "", "Dimension 3\n", "MeshVersionFormatted 9\n", "MeshVersionFormatted 1\nDimension 2\n",
      "MeshVersionFormatted 1\nVertices 0\n", "MeshVersionFormatted 1\nDimension 3\nVertices 1\n0 0 0 0\nFoo 1\n",
      "MeshVersionFormatted 1\nDimension 3\nTriangles 1\n1 2 3 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 2\n0 0 0 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 1\n0 0 0 0\nVertices 1\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles 1\n1 2 4 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles 1\n1 2 1 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 2\n0 0 0 0\n1 0 0 0\nEdges 1\n2 2 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 1\n0 0 nan 0\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 1\n0 0 0 0.5\n", "MeshVersionFormatted 1\nDimension 3\nEnd\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 1\n0 0 0 0\nEnd\nVertices\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 5000000000\n", "MeshVersionFormatted 1\n",
      "MeshVersionFormatted 1\nDimension 3\nVertices 1 0 0 0 0\nEnd\n", "MeshVersionFormatted 1\nEnd\n",
      "meshversionformatted 3 dimension 3 vertices 3 0 0 0 1 1 0 0 1 0 1 0 1 triangles 1 1 2 3 4 prisms 0\n"};
  for (size_t i = 0; i < sizeof medit / sizeof medit[0]; i++) {
    snprintf(name, sizeof name, "d%zu.mesh", i);
    ONE(name, medit[i]);
  }
}

static void put_f32(unsigned char *p, float x) {
  uint32_t u;
  memcpy(&u, &x, 4);
  for (int i = 0; i < 4; i++) p[i] = (unsigned char)(u >> (8 * i));
}

static void stl_cases(void) {
  static const char *const stl[] = {
      "solid cube part\n  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
      "      vertex 0 1 0\n    endloop\n  endfacet\n  FACET NORMAL 0 0 1\n OUTER LOOP\n VERTEX 1 0 0\n"
      " VERTEX -0 1 0\nVERTEX 0 0 1\n ENDLOOP\n ENDFACET\nendsolid cube part\nsolid second\nfacet normal"
      " nan nan nan\nouter loop\nvertex 0 0 1\nvertex 0.5 0.5 0.5\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 0\nendloop\nendfacet\nendsolid\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
      "solid x\nfacet normal 0 0 1\nouter lop\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n",
      "solid x\nfacet normal 0 0\n outer loop\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nbogus\n", "", "solid", "hello world\n",
      "  SOLID\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 vertex 0 0 1"
      " endloop endfacet endsolid\n",
      "solid # no comments in STL\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0 # x\nvertex 1 0 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid\n",
      "solidworks\n", "solid\nendsolid\nsolid\nendsolid x\n",
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n"};
  char name[64];
  for (size_t i = 0; i < sizeof stl / sizeof stl[0]; i++) {
    snprintf(name, sizeof name, "t%zu.stl", i);
    ONE(name, stl[i]);
  }
  /* binary: two triangles sharing an edge; the header says "solid" */
  static const float tri[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1.5f};
  size_t n = 84 + 50 * 2;
  unsigned char *b = calloc(1, n + 1);
  REQUIRE(b);
  memcpy(b, "solid this header looks like ASCII", 34);
  b[80] = 2;
  for (int t = 0; t < 2; t++)
    for (int k = 0; k < 9; k++) put_f32(b + 84 + 50 * t + 12 + 4 * k, tri[9 * t + k]);
  one("b0.stl", b, n);
  one("b1.stl", b, n - 1); /* not 84 + 50 n: taken as ASCII */
  memcpy(b, "bin!!", 5);
  one("b2.stl", b, n - 1);
  one("b3.stl", b, 50);
  put_f32(b + 84 + 50 + 12 + 16, (float)NAN);
  one("b4.stl", b, n);
  put_f32(b + 84 + 50 + 12 + 16, -0.0f); /* -0 = +0: merged */
  one("b5.stl", b, n);
  for (int k = 0; k < 3; k++) put_f32(b + 84 + 50 + 12 + 12 + 4 * k, tri[9 + k]); /* corner 1 = corner 0 */
  one("b6.stl", b, n);
  b[80] = 0;
  one("b7.stl", b, 84);
  free(b);
}

static size_t put_be_le(unsigned char *d, uint64_t u, int size, int big) {
  for (int i = 0; i < size; i++) d[i] = (unsigned char)(u >> (8 * (big ? size - 1 - i : i)));
  return (size_t)size;
}

static void ply_cases(void) {
  static const char *const ply[] = {
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 4\r\nproperty float y\r\n"
      "property uchar red\r\nproperty double x\r\nproperty list uchar int extra\r\nproperty int z\r\n"
      "element edge 1\r\nproperty int a\r\nproperty int b\r\nelement face 2\r\nproperty uchar flags\r\n"
      "property list uchar uint vertex_indices\r\nelement empty 1000000000000\r\nend_header\r\n"
      "0 255 0 0 0\r\n0 0 1 2 7 8 0\r\n1 0 0 0 0\r\n0 0 0 1 9 3\r\n0 1\r\n5 3 0 1 2\r\n0 4 0 1 2 3\r\n",
      "", "plyx\n", "ply\nformat ebcdic 1.0\n", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "ply\nformat ascii 1.0\nproperty float x\n",
      "ply\nformat ascii 1.0\nelement vertex -1\n", "ply\nformat ascii 1.0\nbogus\n",
      "ply\nelement vertex 0\nend_header\n", "ply\nformat ascii 1.0\nelement face 0\nend_header\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nelement x 2\nend_header\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int verts\nend_header\n1 2 3\n3 0 0 0\n",
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 1\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\n",
      "ply\nformat ascii 1.0\nelement vertex 5000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 0\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n1 2 # 3\n"};
  char name[64];
  for (size_t i = 0; i < sizeof ply / sizeof ply[0]; i++) {
    snprintf(name, sizeof name, "y%zu.ply", i);
    ONE(name, ply[i]);
  }
  const char *h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  static const char *const body[] = {"0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n",
                                     "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
                                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
                                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7\n", "0 0 0\n1 0 x\n",
                                     "0 0 0 1 0 0 0 1 0 3 0 1 2", "0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n\n"};
  char buf[2048];
  for (size_t i = 0; i < sizeof body / sizeof body[0]; i++) {
    snprintf(name, sizeof name, "z%zu.ply", i);
    snprintf(buf, sizeof buf, "%s%s", h, body[i]);
    ONE(name, buf);
  }
  /* binary, both byte orders, mixed types, a skipped element of lists, truncations:
   * the body as (size, bits) fields in file order */
  static const char *const bhead =
      "ply\nformat %s 1.0\nelement vertex 3\nproperty double x\nproperty float y\n"
      "property short z\nproperty list uchar int skip\nelement face 1\n"
      "property list ushort short vertex_index\nelement junk 2\n"
      "property list uchar uchar stuff\nend_header\n";
  double dx[3] = {0.1, 1, 0};
  float fy[3] = {0, 0, 1.25f};
  uint64_t fields[64][2];
  size_t nfld = 0;
  for (int v = 0; v < 3; v++) {
    uint64_t bx;
    uint32_t by;
    memcpy(&bx, &dx[v], 8);
    memcpy(&by, &fy[v], 4);
    const uint64_t row[5][2] = {{8, bx}, {4, by}, {2, (uint16_t)(int16_t)(3 * v - 7)}, {1, 1}, {4, 77}};
    memcpy(fields[nfld], row, sizeof row);
    nfld += 5;
  }
  const uint64_t tail[9][2] = {{2, 3}, {2, 2}, {2, 1}, {2, 0}, {1, 2}, {1, 9}, {1, 9}, {1, 0}, {0, 0}};
  memcpy(fields[nfld], tail, sizeof tail);
  nfld += 8;
  for (int big = 0; big < 2; big++) {
    unsigned char d[600];
    size_t k = (size_t)snprintf((char *)d, sizeof d, bhead,
                                big ? "binary_big_endian" : "binary_little_endian");
    size_t last_index = 0;
    for (size_t i = 0; i < nfld; i++) {
      if (i == 18) last_index = k; /* the face's last vertex index */
      k += put_be_le(d + k, fields[i][1], (int)fields[i][0], big);
    }
    snprintf(name, sizeof name, "bin%d.ply", big);
    one(name, d, k);
    for (size_t cut = 1; cut < 30; cut += 4) {
      snprintf(name, sizeof name, "bin%d_cut%zu.ply", big, cut);
      one(name, d, k - cut);
    }
    d[k] = 0;
    snprintf(name, sizeof name, "bin%d_extra.ply", big);
    one(name, d, k + 1);
    d[last_index + (big ? 1 : 0)] = 5;
    snprintf(name, sizeof name, "bin%d_badidx.ply", big);
    one(name, d, k);
  }
  const char *bigh = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
                     "property float y\nproperty float z\nelement blob 4000000000000\n"
                     "property double v\nend_header\n";
  unsigned char d[400];
  size_t hl = strlen(bigh);
  memcpy(d, bigh, hl);
  memset(d + hl, 0, 3);
  one("blob.ply", d, hl + 3);
}

int main(int argc, char **argv) {
  if (argc > 1) {
    for (int i = 1; i < argc; i++) compare(argv[i], 1);
    printf("corpus files: %d compared, %d accepted by both (identical PLCs%s), %d rejected by both\n",
           nfiles, naccepted, nmerged_cmp ? ", some after merging" : "", nrejected);
    return test_done("test_vf_plcread (files)");
  }
  const char *tmp = getenv("TMPDIR");
  snprintf(dir, sizeof dir, "%s/vfplcXXXXXX", tmp && *tmp ? tmp : "/tmp");
  REQUIRE(mkdtemp(dir));
  tetgen_cases();
  surface_cases();
  stl_cases();
  ply_cases();
  printf("built-in cases: %d compared, %d accepted by both, %d rejected by both\n", nfiles,
         naccepted, nrejected);
  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return test_done("test_vf_plcread");
}
