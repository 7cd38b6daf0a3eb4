/* io.h -- readers and writers of PLC and mesh files (internal to libcdt3).
 *
 * Every reader parses a whole in-memory buffer (the public cdt3_plc_read loads
 * the file first), builds a new cdt3_plc owned by the caller, and on any
 * malformed input returns CDT3_EINPUT (CDT3_ELIMIT for counts beyond the
 * library's uint32 limits) with *out = NULL and the one-line message
 * "NAME:LINE: what is wrong" (binary formats: "NAME:offset N: ..."), NAME
 * being the name passed in. Readers never read outside [data, data+size) and
 * never size an allocation from a declared count alone: arrays grow with what
 * the file really contains. Points are stored 0-based; plc->firstnumber keeps
 * the file's index base (TetGen files: the first point index; OFF, PLY: 0;
 * OBJ, Medit, STL: 1) for the writers.
 */
#ifndef CDT3_IO_H
#define CDT3_IO_H

#include "core.h"
#include "fileio.h"
#include "plc.h"

#include <stddef.h>
#include <stdint.h>

typedef enum io_format {
  IO_FMT_UNKNOWN = 0,
  IO_FMT_NODE,
  IO_FMT_POLY,
  IO_FMT_SMESH,
  IO_FMT_OFF,
  IO_FMT_STL,
  IO_FMT_PLY,
  IO_FMT_OBJ,
  IO_FMT_MEDIT
} io_format;

/* The format named by path's extension (case-insensitive), or IO_FMT_UNKNOWN. */
io_format io_format_from_path(const char *path);
/* Short name of a format ("poly", "stl", ...); "unknown" for IO_FMT_UNKNOWN. */
const char *io_format_name(io_format fmt);
/* The format named by a short name as io_format_name gives it (and "medit"
 * for IO_FMT_MEDIT), or UNKNOWN. */
io_format io_format_from_name(const char *name);

/* In-memory entry point (used by cdt3_plc_read and the fuzzers): parses
 * data[0..size) as fmt. A .poly or .smesh whose point count is 0 ("read the
 * .node file") is an error here: it needs the .node file. */
cdt3_status io_read_mem(cdt3_ctx *ctx, const char *name, io_format fmt, const void *data,
                        size_t size, cdt3_plc **out);

/* Loads a whole file into a new buffer (core_malloc; one extra NUL byte after
 * size). CDT3_EINPUT "PATH: cannot open/read: why" on failure. */
cdt3_status io_load_file(cdt3_ctx *ctx, const char *path, char **data, size_t *size);

/* ---- readers, one per format (same contract as io_read_mem). */
cdt3_status io_read_node(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                         cdt3_plc **out);
/* node_path: the .node file to load when the point count is 0; NULL makes
 * that case an error ("needs the .node file"). */
cdt3_status io_read_poly(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                         const char *node_path, cdt3_plc **out);
cdt3_status io_read_smesh(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                          const char *node_path, cdt3_plc **out);
cdt3_status io_read_off(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                        cdt3_plc **out);
/* STL has no shared vertices: points with equal coordinates are merged into
 * one (first occurrence kept; -0 equals +0). */
cdt3_status io_read_stl(cdt3_ctx *ctx, const char *name, const unsigned char *data, size_t size,
                        cdt3_plc **out);
cdt3_status io_read_ply(cdt3_ctx *ctx, const char *name, const unsigned char *data, size_t size,
                        cdt3_plc **out);
cdt3_status io_read_obj(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                        cdt3_plc **out);
cdt3_status io_read_medit(cdt3_ctx *ctx, const char *name, const char *data, size_t size,
                          cdt3_plc **out);

/* ---- PLC writers (atomic through fileio_write_atomic). Explicit segments are
 * written as facets of one 2-vertex polygon in .poly and .smesh. .smesh needs
 * one polygon and no hole point per facet, .off also at least 3 vertices and
 * no segments; otherwise CDT3_EUSAGE with a message naming the first facet
 * that does not fit. Coordinates are written with %.17g (bit-exact). */
cdt3_status io_write_poly(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path);
cdt3_status io_write_smesh(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path);
cdt3_status io_write_off(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path);
cdt3_status io_write_node(cdt3_ctx *ctx, const cdt3_plc *plc, const char *path);

/* ---- mesh writers' parts (cdt3_mesh_write in io_write_mesh.c). */

/* Adds the two VTK XML files of m to the group: tets_path (the tetrahedra)
 * and faces_path (the subfaces over the same points), binary (zlib blocks,
 * raw appended, as VTK writes) or ascii. On failure the group is aborted. */
cdt3_status io_vtu_add(fileio_group *g, const cdt3_mesh *m, const char *tets_path,
                       const char *faces_path, int ascii);
/* Neighbours of every tet of m: (*out)[4t+i] is the tet across the face
 * opposite vertex i of tet t, UINT32_MAX on the boundary. *out is the
 * caller's (core_free). CDT3_ELIMIT out of memory; CDT3_EFAIL when a
 * triangle bounds three tets. */
cdt3_status io_tet_neighbours(cdt3_ctx *ctx, const cdt3_mesh *m, uint32_t **out);

/* ---- small shared helpers. */

/* Binary formats: sets "NAME:offset N: <fmt>" and returns CDT3_EINPUT. */
cdt3_status io_error_offset(cdt3_ctx *ctx, const char *name, size_t offset, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Little/big endian loads from a byte buffer (any alignment). */
uint32_t io_load_u32(const unsigned char *p, int big);
uint64_t io_load_u64(const unsigned char *p, int big);

/* A growable array of uint32 from the context allocator. */
typedef struct io_u32v {
  uint32_t *a;
  size_t n, cap;
} io_u32v;
cdt3_status io_u32v_push(cdt3_ctx *ctx, io_u32v *v, uint32_t x);
void io_u32v_free(cdt3_ctx *ctx, io_u32v *v);

/* Whether v[0..n) holds a vertex twice: 1 and *dup = that vertex, 0 when all
 * are distinct, -1 out of memory. scratch is reused (it may grow). */
int io_has_repeat(cdt3_ctx *ctx, const uint32_t *v, size_t n, io_u32v *scratch, uint32_t *dup);

#endif
