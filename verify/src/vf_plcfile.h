/* vf_plcfile.h -- the verifier's own readers of every PLC format cdt3 reads
 * (.node .poly .smesh .off .stl .ply .obj .mesh), written from the formats'
 * descriptions (docs/formats.md, TetGen's manual), independent of libcdt3's
 * readers: a parsing bug is not shared by mesher and verifier. The result is
 * the PLC exactly as the file states it (no merging, no validation beyond the
 * syntax, indices and finiteness), with the source location of every point,
 * facet and explicit segment, so later messages can name them.
 *
 * Accepted syntax (the same set libcdt3 accepts; the differential test
 * test_vf_plcread compares the two on every corpus file and on malformed
 * inputs): '#' comments in TetGen files, OFF, OBJ and Medit (not in STL and
 * PLY); blanks are space, tab, CR, VT, FF; numbers are whole tokens (decimal
 * integers; doubles as strtod reads them, at most 400 characters, finite where
 * they are coordinates); TetGen records are one line each, except that a
 * polygon's corner list may go on over lines, trailing optional fields default
 * to 0 and extra fields are ignored; the first point index (0 or 1) sets the
 * base, later indices are not checked (points are positional); STL merges
 * corners with equal coordinates (-0 = +0) into one point, first occurrence
 * kept; binary STL is recognised by its size (84 + 50 n bytes).
 * Errors: "FILE:LINE: what is wrong" (binary data: "FILE:offset N: ..."). */
#ifndef VF_PLCFILE_H
#define VF_PLCFILE_H

#include <stddef.h>
#include <stdint.h>

typedef struct vf_plcfile {
  int firstnumber;      /* the file's index base (TetGen: first point index; OFF, PLY: 0) */
  int binary;           /* 1: locations are byte offsets (binary STL, PLY), else lines */
  uint32_t npoints;
  double *xyz;          /* 3 per point */
  int32_t *pmarker;
  uint64_t *ploc;       /* per point: source line (or offset) */
  int points_from_node; /* the points (and ploc) come from node_path */
  char node_path[1024]; /* a .poly/.smesh of 0 points takes them from this .node */

  uint32_t nfacets;     /* the offset arrays below are NULL when there is no facet */
  uint32_t *fpoly;      /* nfacets+1: polygons fpoly[f] .. fpoly[f+1]-1 */
  uint32_t *pvert;      /* npolys+1: vertices pvert[q] .. pvert[q+1]-1 of vert */
  uint32_t *vert;       /* 0-based point ids */
  int32_t *fmarker;
  uint64_t *floc;
  uint32_t *fhole;      /* nfacets+1: facet hole points fhole[f] .. fhole[f+1]-1 */
  double *fhole_xyz;

  uint32_t nsegs;       /* explicit segments (Medit Edges) */
  uint32_t *seg;        /* 2 per segment */
  int32_t *smarker;
  uint64_t *sloc;

  uint32_t nvholes;     /* volume hole points */
  double *vhole_xyz;
  uint32_t nregions;
  double *region_xyz, *region_attr, *region_maxvol;

  /* capacities (internal) */
  size_t cap_pt, cap_f, cap_fp, cap_pv, cap_v, cap_fh, cap_s, cap_vh, cap_r;
  uint32_t npolys, nverts, nfholes;
} vf_plcfile;

enum { VF_RD_OK = 0, VF_RD_BAD = 3, VF_RD_LIMIT = 4 };

/* Reads the PLC file path (format by extension, case-insensitive) into pf
 * (zeroed first). VF_RD_OK; VF_RD_BAD with "FILE:LINE: what" in err (also an
 * unknown extension or an unreadable file); VF_RD_LIMIT when a count is beyond
 * 2^32 - 2 or memory runs out. pf is empty after a failure. */
int vf_plcfile_read(vf_plcfile *pf, const char *path, char *err, size_t errlen);
/* The same on data[0..size) in memory, format a name as above ("poly", "stl",
 * ...; "medit" or "mesh"), messages naming the file `name`. A .poly/.smesh of
 * 0 points is an error here (its .node is not available). */
int vf_plcfile_read_mem(vf_plcfile *pf, const char *name, const char *format, const void *data,
                        size_t size, char *err, size_t errlen);
void vf_plcfile_free(vf_plcfile *pf);
/* "FILE:LINE" (or "FILE:offset N") of point i / facet f / explicit segment s,
 * into buf; plc_path names the file read. */
const char *vf_plcfile_where(const vf_plcfile *pf, const char *plc_path, char kind, uint32_t i,
                             char *buf, size_t n);

#endif
