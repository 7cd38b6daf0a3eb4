/* vf_input.h -- reading the inputs of one run: the PLC (the verifier's own
 * readers, vf_plcfile.h, then vf_plc.h), the mesh (own reader, then renumbered in
 * Morton order, vf_order.h) and, when asked (they go only into the JSON
 * certificate), the FNV-1a 64 hashes of every file read. With
 * two threads the PLC and the hashing run beside the mesh parser. Errors are
 * reported in a fixed order (PLC first), whatever finished first. */
#ifndef VF_INPUT_H
#define VF_INPUT_H

#include "vf_mesh.h"
#include "vf_plc.h"

#include <stddef.h>
#include <stdint.h>

typedef struct vf_input {
  vf_plc plc;
  vf_mesh mesh;
  int have_plc, have_mesh;
  uint64_t plc_hash;
  char node_path[1024]; /* a .poly/.smesh with no points reads them from this .node */
  int has_node;
  uint64_t node_hash;
} vf_input;

enum { VF_IN_OK = 0, VF_IN_BAD = 3, VF_IN_NOMEM = 4 };

/* Reads plc_path and mesh prefix pfx into in (zeroed first); hashes != 0: also
 * the files' hashes (else they are 0). Returns VF_IN_OK,
 * VF_IN_BAD (an input could not be read: "FILE:LINE: what" in err) or
 * VF_IN_NOMEM. in holds what was read either way; free it with vf_input_free. */
int vf_input_read(vf_input *in, const char *plc_path, const char *pfx, int threads, int hashes,
                  char *err, size_t errlen);
void vf_input_free(vf_input *in);

#endif
