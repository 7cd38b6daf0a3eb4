/* vf_mesh.h -- the verifier's own mesh: TetGen files PREFIX.node/.ele and the
 * optional PREFIX.face/.edge, read without trusting them.
 *
 * Index base: the first point index of PREFIX.node (0 or 1) applies to every
 * file, as TetGen does. Ids are stored 0-based; an id that does not name a
 * point (negative, or >= npoints after the shift) is kept as read, stored as
 * VF_BADID, so that check V can report it instead of the reader refusing. */
#ifndef VF_MESH_H
#define VF_MESH_H

#include <stddef.h>
#include <stdint.h>

#define VF_BADID UINT32_MAX

typedef struct vf_mesh {
  int base;            /* 0 or 1 */
  uint32_t npoints;
  double *xyz;         /* 3 per point */
  uint32_t nattr;      /* point attributes per point (.node) */
  double *attr;        /* nattr per point, or NULL */
  int has_pmarker;
  int kinds_declared;  /* .node starts with cdt3's "# cdt3 mesh points" comment:
                          attribute 0 is cdt3's point kind */
  int claims_declared; /* ... "# cdt3 mesh points with claims": PREFIX.claims is this mesh's */
  uint32_t ntets;
  uint32_t *tet;       /* 4 per tet (first 4 nodes of each .ele row) */
  uint64_t nbad_raw;   /* tet node ids that name no point, and the first one as written */
  long long bad_raw;
  uint32_t bad_tet;
  uint32_t ntetattr;    /* attributes per tet in .ele */
  double *tetattr;     /* the first attribute of each tet (region), or NULL */
  uint32_t nfaces;     /* 0 when PREFIX.face is absent */
  int has_face_file;
  uint32_t *face;      /* 3 per face */
  int32_t *face_marker;/* NULL without markers */
  uint32_t nedges;
  int has_edge_file;
  uint32_t *edge;      /* 2 per edge */
  int32_t *edge_marker;
  /* the mesher's claims (PREFIX.claims, docs/formats.md), read when the .node
   * says "# cdt3 mesh points with claims"; checked by S, F and N */
  int has_claims;
  uint8_t *claim_kind;  /* per point: 0 none (input points), 1 segment, 2 facet, 3 volume */
  uint32_t *claim_car;  /* 2 per point: a segment's endpoints (PLC point ids) or the
                           facet (PLC facet id) and VF_BADID; VF_BADID = none */
  uint32_t *claim_face; /* per .face row: its PLC facet id, VF_BADID for a hull face */
  uint32_t nclaim_merge;
  uint32_t *claim_merge;/* 2 per merged facet: its PLC facet id, the lowest facet of its merged facet */
  uint64_t hash_node, hash_ele, hash_face, hash_edge; /* FNV-1a 64 of each file (vf_mesh_hash) */
  uint32_t *orig;      /* after vf_mesh_morton: file id (0-based) of each point, else NULL */
  uint32_t *label;     /* after vf_mesh_morton: point id of each file id, else NULL */
} vf_mesh;

/* The id of point v as written in the files (base included). */
long long vf_mesh_id(const vf_mesh *m, uint32_t v);

/* Reads PREFIX.node and PREFIX.ele (required), PREFIX.face and PREFIX.edge
 * (when present). 0 ok; -1 with "FILE:LINE: what" in err (mesh then freed).
 * The file hashes are not computed here (vf_mesh_hash, e.g. on another thread). */
int vf_mesh_read(vf_mesh *m, const char *prefix, char *err, size_t errlen);

/* FNV-1a 64 of PREFIX.node .ele .face .edge (present[k]: the file exists).
 * 0 ok, -1 when an existing file cannot be read. */
typedef struct vf_mesh_hashes {
  int present[4];
  uint64_t hash[4];
} vf_mesh_hashes;
int vf_mesh_hash(const char *prefix, vf_mesh_hashes *h);
void vf_mesh_set_hashes(vf_mesh *m, const vf_mesh_hashes *h);
void vf_mesh_free(vf_mesh *m);

#endif
