/* vf_input.c -- the inputs of a run (see vf_input.h). */
#include "vf_input.h"

#include "vf_hash.h"
#include "vf_order.h"
#include "vf_par.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct task {
  vf_input *in;
  const char *plc_path, *pfx;
  int hashes; /* compute the file hashes (they are only reported in the JSON) */
  /* PLC side */
  int plc_rc;
  char plc_err[1200];
  vf_mesh_hashes mh;
  int mh_rc;
  /* mesh side */
  int mesh_rc;
  char mesh_err[1200];
} task;

static void read_plc(task *tk) {
  vf_input *in = tk->in;
  vf_plcfile pf;
  int rc = vf_plcfile_read(&pf, tk->plc_path, tk->plc_err, sizeof tk->plc_err);
  if (rc) {
    tk->plc_rc = rc == VF_RD_BAD ? VF_IN_BAD : VF_IN_NOMEM;
  } else if (tk->hashes && vf_fnv1a_file(tk->plc_path, &in->plc_hash)) {
    tk->plc_rc = VF_IN_BAD;
    snprintf(tk->plc_err, sizeof tk->plc_err, "%s: cannot read", tk->plc_path);
  } else {
    if (pf.points_from_node) {
      snprintf(in->node_path, sizeof in->node_path, "%s", pf.node_path);
      in->has_node = 1;
    }
    if (tk->hashes && in->has_node && vf_fnv1a_file(in->node_path, &in->node_hash)) {
      tk->plc_rc = VF_IN_BAD;
      snprintf(tk->plc_err, sizeof tk->plc_err, "%s: cannot read", in->node_path);
    } else if (vf_plc_from_file(&in->plc, &pf, tk->plc_path, tk->plc_err, sizeof tk->plc_err)) {
      tk->plc_rc = VF_IN_NOMEM;
    } else {
      in->have_plc = 1;
    }
  }
  vf_plcfile_free(&pf);
  if (tk->hashes) tk->mh_rc = vf_mesh_hash(tk->pfx, &tk->mh);
}

static void read_mesh(task *tk) {
  vf_input *in = tk->in;
  if (vf_mesh_read(&in->mesh, tk->pfx, tk->mesh_err, sizeof tk->mesh_err)) {
    tk->mesh_rc = VF_IN_BAD;
    return;
  }
  in->have_mesh = 1;
  if (vf_mesh_morton(&in->mesh)) {
    tk->mesh_rc = VF_IN_NOMEM;
    snprintf(tk->mesh_err, sizeof tk->mesh_err, "cdt3-verify: out of memory");
  }
}

static void run_tasks(void *arg, size_t lo, size_t hi, int k) {
  (void)k;
  for (size_t i = lo; i < hi; i++) {
    if (i == 0)
      read_plc(arg);
    else
      read_mesh(arg);
  }
}

int vf_input_read(vf_input *in, const char *plc_path, const char *pfx, int threads, int hashes,
                  char *err, size_t errlen) {
  memset(in, 0, sizeof *in);
  task tk;
  memset(&tk, 0, sizeof tk);
  tk.in = in;
  tk.plc_path = plc_path;
  tk.pfx = pfx;
  tk.hashes = hashes;
  vf_par_for(threads >= 2 ? 2 : 1, 2, run_tasks, &tk);
  if (tk.plc_rc) {
    snprintf(err, errlen, "%s", tk.plc_err);
    return tk.plc_rc;
  }
  if (tk.mesh_rc) {
    snprintf(err, errlen, "%s", tk.mesh_err);
    return tk.mesh_rc;
  }
  if (tk.mh_rc) {
    snprintf(err, errlen, "%s: a mesh file cannot be read", pfx);
    return VF_IN_BAD;
  }
  if (hashes) vf_mesh_set_hashes(&in->mesh, &tk.mh);
  return VF_IN_OK;
}

void vf_input_free(vf_input *in) {
  if (in->have_plc) vf_plc_free(&in->plc);
  if (in->have_mesh) vf_mesh_free(&in->mesh);
  in->have_plc = in->have_mesh = 0;
}
