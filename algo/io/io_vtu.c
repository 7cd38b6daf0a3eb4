/* io_vtu.c -- VTK XML UnstructuredGrid writers (docs/formats.md): one file of
 * the tetrahedra (point data "kind" and "marker", cell data "region") and one
 * of the subfaces (triangles over the points they use, point data "point_id"
 * = the point's 0-based id in the tetrahedra's file, cell data "marker" and
 * "facet"). Binary as VTK writes it by default: every array in the appended
 * section, raw (not base64), compressed by zlib in blocks of VTU_BLOCK bytes
 * behind a UInt64 header; or ASCII, every value as text (%.17g for doubles:
 * bit-exact). Point ids are 0-based (VTK's convention). */
#include "mesh.h"
#include "io.h"

#include <stdio.h>
#include <string.h>
#include <zlib.h>

/* Uncompressed bytes per block (VTK's default). */
#define VTU_BLOCK 32768
/* zlib level 1: on 1.5M tets 3% larger than level 6 and half the CPU time
 * (as fast as the ASCII writer), about a quarter of the ASCII file's size. */
#define VTU_LEVEL 1

typedef enum { VT_U8, VT_I32, VT_I64, VT_F64 } vt_type;
static const char *const vt_name[] = {"UInt8", "Int32", "Int64", "Float64"};
static const size_t vt_size[] = {1, 4, 8, 8};

/* The arrays of a piece, in file order. */
typedef enum {
  A_POINT_ID, A_KIND, A_MARKER, A_REGION, A_POINTS, A_CONN, A_OFFSETS, A_TYPES, A_FACE_MARKER,
  A_FACE_FACET, A_COUNT
} vt_array;

typedef struct vt_piece {
  const cdt3_mesh *m;
  int faces;          /* 0: the tetrahedra, 1: the subfaces */
  vt_type id_t;       /* connectivity, offsets, point_id: Int32 when every id fits */
  uint32_t npoints;   /* the piece's points: all, or those the subfaces use */
  const uint32_t *used; /* subfaces: piece point -> mesh point (NULL: identity) */
  const uint32_t *map;  /* subfaces: mesh point -> piece point */
} vt_piece;

/* One compressed array: the zlib blocks back to back and each one's size. */
typedef struct vt_zarr {
  unsigned char *data;
  size_t n, cap;
  uint64_t *csize;
  size_t nblocks, cap_blocks;
  uint64_t raw; /* uncompressed bytes */
} vt_zarr;

/* Where values go: ASCII text on f, or bytes into z (a block at a time). */
typedef struct vt_sink {
  cdt3_ctx *ctx;
  FILE *f;
  vt_zarr *z;
  unsigned char block[VTU_BLOCK];
  size_t fill;
  vt_type t;
  int ncomp, col;
  cdt3_status err;
} vt_sink;

static int host_little(void) {
  const uint16_t one = 1;
  unsigned char b;
  memcpy(&b, &one, 1);
  return b == 1;
}

static void z_block(vt_sink *s) {
  if (s->err || !s->fill) return;
  vt_zarr *z = s->z;
  uLongf bound = compressBound((uLong)s->fill);
  if (core_grow(s->ctx, (void **)&z->data, &z->cap, z->n + bound, 1) ||
      core_grow(s->ctx, (void **)&z->csize, &z->cap_blocks, z->nblocks + 1, sizeof(uint64_t))) {
    s->err = CDT3_ELIMIT;
    return;
  }
  if (compress2(z->data + z->n, &bound, s->block, (uLong)s->fill, VTU_LEVEL) != Z_OK) {
    s->err = core_error(s->ctx, CDT3_ELIMIT, "zlib could not compress a block of the .vtu");
    return;
  }
  z->n += bound;
  z->csize[z->nblocks++] = bound;
  z->raw += s->fill;
  s->fill = 0;
}

static void z_put(vt_sink *s, const void *p, size_t n) {
  const unsigned char *b = p;
  while (n && !s->err) {
    size_t k = VTU_BLOCK - s->fill < n ? VTU_BLOCK - s->fill : n;
    memcpy(s->block + s->fill, b, k);
    s->fill += k, b += k, n -= k;
    if (s->fill == VTU_BLOCK) z_block(s);
  }
}

/* One value of the sink's type: i for the integer types, d for Float64. */
static void put(vt_sink *s, int64_t i, double d) {
  if (s->f) {
    if (s->t == VT_F64)
      fprintf(s->f, "%.17g", d);
    else
      fprintf(s->f, "%lld", (long long)i);
    fputc(++s->col == s->ncomp ? '\n' : ' ', s->f);
    if (s->col == s->ncomp) s->col = 0;
    return;
  }
  unsigned char b[8];
  uint8_t u8 = (uint8_t)i;
  int32_t i32 = (int32_t)i;
  switch (s->t) {
  case VT_U8: memcpy(b, &u8, 1); break;
  case VT_I32: memcpy(b, &i32, 4); break;
  case VT_I64: memcpy(b, &i, 8); break;
  case VT_F64: memcpy(b, &d, 8); break;
  }
  z_put(s, b, vt_size[s->t]);
}

/* Whether the piece has array a, and its type, components and name. */
static int array_info(const vt_piece *p, vt_array a, vt_type *t, int *ncomp, const char **name) {
  const cdt3_mesh *m = p->m;
  *ncomp = 1;
  switch (a) {
  case A_KIND: *t = VT_U8, *name = "kind"; return 1;
  case A_MARKER: *t = VT_I32, *name = "marker"; return 1;
  case A_POINT_ID: *t = p->id_t, *name = "point_id"; return p->faces;
  case A_REGION: *t = VT_F64, *name = "region"; return !p->faces && m->tet_region != NULL;
  case A_POINTS: *t = VT_F64, *ncomp = 3, *name = "Points"; return 1;
  case A_CONN: *t = p->id_t, *name = "connectivity"; return 1;
  case A_OFFSETS: *t = p->id_t, *name = "offsets"; return 1;
  case A_TYPES: *t = VT_U8, *name = "types"; return 1;
  case A_FACE_MARKER: *t = VT_I32, *name = "marker"; return p->faces;
  case A_FACE_FACET: *t = VT_I32, *name = "facet"; return p->faces;
  default: return 0;
  }
}

/* Every value of array a, in order. */
static void emit(const vt_piece *p, vt_array a, vt_sink *s) {
  const cdt3_mesh *m = p->m;
  uint32_t ncells = p->faces ? m->nfaces : m->ntets, nv = p->faces ? 3 : 4;
  const uint32_t *cell = p->faces ? m->face : m->tet;
#define PT(i) (p->used ? p->used[i] : (i))
  switch (a) {
  case A_KIND:
    for (uint32_t i = 0; i < p->npoints; i++) put(s, m->kind[PT(i)], 0);
    break;
  case A_MARKER:
    for (uint32_t i = 0; i < p->npoints; i++) put(s, m->point_marker[PT(i)], 0);
    break;
  case A_POINT_ID:
    for (uint32_t i = 0; i < p->npoints; i++) put(s, PT(i), 0);
    break;
  case A_REGION:
    for (uint32_t i = 0; i < m->ntets; i++) put(s, 0, m->tet_region[i]);
    break;
  case A_POINTS:
    for (uint32_t i = 0; i < p->npoints; i++)
      for (int k = 0; k < 3; k++) put(s, 0, m->xyz[3 * (size_t)PT(i) + (size_t)k]);
    break;
  case A_CONN:
    for (size_t i = 0; i < nv * (size_t)ncells; i++) put(s, p->map ? p->map[cell[i]] : cell[i], 0);
    break;
  case A_OFFSETS:
    for (uint32_t i = 0; i < ncells; i++) put(s, (int64_t)nv * (i + 1), 0);
    break;
  case A_TYPES:
    for (uint32_t i = 0; i < ncells; i++) put(s, p->faces ? 5 : 10, 0); /* VTK_TRIANGLE, VTK_TETRA */
    break;
  case A_FACE_MARKER:
    for (uint32_t i = 0; i < m->nfaces; i++) put(s, m->face_marker[i], 0);
    break;
  case A_FACE_FACET:
    for (uint32_t i = 0; i < m->nfaces; i++) put(s, m->face_facet[i], 0);
    break;
  default:
    break;
  }
#undef PT
}

/* Opening tag of array a; offset >= 0 means appended data at that offset. */
static void array_open(FILE *f, vt_type t, int ncomp, const char *name, vt_array a, long long offset) {
  fprintf(f, "        <DataArray type=\"%s\"", vt_name[t]);
  if (a != A_POINTS) fprintf(f, " Name=\"%s\"", name);
  if (ncomp > 1) fprintf(f, " NumberOfComponents=\"%d\"", ncomp);
  if (offset >= 0)
    fprintf(f, " format=\"appended\" offset=\"%lld\"/>\n", offset);
  else
    fprintf(f, " format=\"ascii\">\n");
}

static const char *section_open(const vt_piece *p, vt_array a) {
  switch (a) {
  case A_POINT_ID: return "      <PointData>\n"; /* the subfaces' first point array */
  case A_KIND: return p->faces ? NULL : "      <PointData Scalars=\"kind\">\n";
  case A_REGION: return "      <CellData Scalars=\"region\">\n";
  case A_POINTS: return "      <Points>\n";
  case A_CONN: return "      <Cells>\n";
  case A_FACE_MARKER: return "      <CellData Scalars=\"marker\">\n";
  default: return NULL;
  }
}

static const char *section_close(vt_array a) {
  switch (a) {
  case A_MARKER: return "      </PointData>\n";
  case A_REGION: return "      </CellData>\n";
  case A_POINTS: return "      </Points>\n";
  case A_TYPES: return "      </Cells>\n";
  case A_FACE_FACET: return "      </CellData>\n";
  default: return NULL;
  }
}

/* The XML around the arrays; z NULL: ASCII with the values inline. */
static void write_xml(FILE *f, const vt_piece *p, vt_sink *s, const vt_zarr *z) {
  const cdt3_mesh *m = p->m;
  fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"%s\"",
          host_little() ? "LittleEndian" : "BigEndian");
  if (z) fprintf(f, " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"");
  fprintf(f, ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"%u\" NumberOfCells=\"%u\">\n",
          p->npoints, p->faces ? m->nfaces : m->ntets);
  long long offset = 0;
  for (int a = 0; a < A_COUNT; a++) {
    vt_type t;
    int ncomp;
    const char *name;
    if (!array_info(p, (vt_array)a, &t, &ncomp, &name)) continue;
    const char *open = section_open(p, (vt_array)a), *close = section_close((vt_array)a);
    if (open) fputs(open, f);
    if (z) {
      array_open(f, t, ncomp, name, (vt_array)a, offset);
      offset += (long long)(8 * (3 + z[a].nblocks) + z[a].n);
    } else {
      array_open(f, t, ncomp, name, (vt_array)a, -1);
      s->t = t, s->ncomp = ncomp, s->col = 0;
      emit(p, (vt_array)a, s);
      fputs("        </DataArray>\n", f);
    }
    if (close) fputs(close, f);
  }
  fputs("    </Piece>\n  </UnstructuredGrid>\n", f);
  if (z) {
    fputs("  <AppendedData encoding=\"raw\">\n   _", f);
    for (int a = 0; a < A_COUNT; a++) {
      vt_type t;
      int ncomp;
      const char *name;
      if (!array_info(p, (vt_array)a, &t, &ncomp, &name)) continue;
      /* header: number of blocks, block size, size of the last block, then
       * each block's compressed size */
      uint64_t last = z[a].nblocks ? z[a].raw - (uint64_t)(z[a].nblocks - 1) * VTU_BLOCK : 0;
      uint64_t hdr[3] = {z[a].nblocks, VTU_BLOCK, last};
      fwrite(hdr, 8, 3, f);
      if (z[a].nblocks) fwrite(z[a].csize, 8, z[a].nblocks, f);
      if (z[a].n) fwrite(z[a].data, 1, z[a].n, f);
    }
    fputs("\n  </AppendedData>\n", f);
  }
  fputs("</VTKFile>\n", f);
}

typedef struct vt_job {
  cdt3_ctx *ctx;
  vt_piece piece;
  int ascii;
} vt_job;

static int body_vtu(FILE *f, void *arg) {
  vt_job *job = arg;
  cdt3_ctx *ctx = job->ctx;
  vt_sink *s = core_calloc(ctx, 1, sizeof *s);
  if (!s) return CDT3_ELIMIT;
  s->ctx = ctx;
  if (job->ascii) {
    s->f = f;
    write_xml(f, &job->piece, s, NULL);
    core_free(ctx, s);
    return 0;
  }
  vt_zarr z[A_COUNT];
  memset(z, 0, sizeof z);
  for (int a = 0; a < A_COUNT && !s->err; a++) {
    int ncomp;
    const char *name;
    if (!array_info(&job->piece, (vt_array)a, &s->t, &ncomp, &name)) continue;
    s->z = &z[a];
    s->fill = 0;
    emit(&job->piece, (vt_array)a, s);
    z_block(s);
  }
  cdt3_status err = s->err;
  if (!err) write_xml(f, &job->piece, s, z);
  for (int a = 0; a < A_COUNT; a++) {
    core_free(ctx, z[a].data);
    core_free(ctx, z[a].csize);
  }
  core_free(ctx, s);
  return (int)err;
}

cdt3_status io_vtu_add(fileio_group *g, const cdt3_mesh *m, const char *tets_path,
                       const char *faces_path, int ascii) {
  cdt3_ctx *ctx = g->ctx;
  vt_job job = {ctx, {m, 0, m->npoints > INT32_MAX ? VT_I64 : VT_I32, m->npoints, NULL, NULL}, ascii};
  cdt3_status st = fileio_group_add(g, tets_path, body_vtu, &job);
  if (st) return st;
  /* the subfaces' points, in mesh order */
  uint32_t *map = core_malloc(ctx, (size_t)m->npoints * sizeof *map + 1);
  uint32_t *used = core_malloc(ctx, (size_t)m->npoints * sizeof *used + 1);
  if (!map || !used) {
    core_free(ctx, map);
    core_free(ctx, used);
    fileio_group_abort(g);
    return CDT3_ELIMIT;
  }
  for (uint32_t i = 0; i < m->npoints; i++) map[i] = UINT32_MAX;
  for (size_t i = 0; i < 3 * (size_t)m->nfaces; i++) map[m->face[i]] = 0;
  uint32_t n = 0;
  for (uint32_t i = 0; i < m->npoints; i++)
    if (map[i] == 0) used[n] = i, map[i] = n++;
  job.piece = (vt_piece){m, 1, job.piece.id_t, n, used, map};
  st = fileio_group_add(g, faces_path, body_vtu, &job);
  core_free(ctx, map);
  core_free(ctx, used);
  return st;
}
