/* vf_report.c -- text lines and the JSON certificate (see vf_report.h). */
#include "vf_report.h"

#include "vf_util.h"


#include <errno.h>
#include <stdlib.h>
#include <string.h>

static const char NAMES[] = VF_CHECK_NAMES;

void vf_report_text(FILE *out, const vf_state *st, int summary_only) {
  for (int c = 0; c < VF_NCHECKS && !summary_only; c++) {
    const vf_result *r = &st->res[c];
    if (r->status == VF_SKIP)
      fprintf(out, "%c SKIP (%s)\n", NAMES[c], r->skip);
    else if (r->status == VF_PASS)
      fprintf(out, "%c PASS %s\n", NAMES[c], r->info);
    else
      fprintf(out, "%c FAIL %llu violation%s; first: %s; %s\n", NAMES[c],
              (unsigned long long)r->nfail, r->nfail == 1 ? "" : "s", r->witness, r->info);
  }
  char held[16] = "", failed[16] = "", skipped[16] = "";
  for (int c = 0; c < VF_NCHECKS; c++) {
    char *b = st->res[c].status == VF_PASS ? held : st->res[c].status == VF_FAIL ? failed : skipped;
    size_t n = strlen(b);
    b[n] = NAMES[c];
    b[n + 1] = '\0';
  }
  if (st->opt->plc_only)
    fprintf(out, "%s\n", st->res[VF_CP].status == VF_PASS ? "VALID PLC (check P held)" : "INVALID PLC");
  else if (vf_all_pass(st))
    fprintf(out, "CERTIFIED: a %s CDT of the PLC (checks %s held)\n",
            st->opt->hull ? "convex-hull" : "carved", held);
  else
    fprintf(out, "NOT CERTIFIED: held %s; failed %s; not run %s\n", held[0] ? held : "-",
            failed[0] ? failed : "-", skipped[0] ? skipped : "-");
}

static void jstr(FILE *f, const char *s) {
  fputc('"', f);
  for (; s && *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(f, "\\%c", c);
    else if (c < 0x20)
      fprintf(f, "\\u%04x", c);
    else
      fputc(c, f);
  }
  fputc('"', f);
}

static void jnum(FILE *f, double x) {
  if (x != x || x - x != 0)
    fputs("null", f);
  else
    fprintf(f, "%.17g", x);
}

/* "k=v k=v" as JSON members; numeric values as numbers */
static void jinfo(FILE *f, const char *info) {
  fputc('{', f);
  const char *s = info;
  int first = 1;
  while (*s) {
    while (*s == ' ') s++;
    if (!*s) break;
    const char *eq = strchr(s, '='), *sp = strchr(s, ' ');
    if (!sp) sp = s + strlen(s);
    if (!eq || eq > sp) {
      s = sp;
      continue;
    }
    char key[64], val[128];
    size_t kl = (size_t)(eq - s), vl = (size_t)(sp - eq - 1);
    if (kl >= sizeof key) kl = sizeof key - 1;
    if (vl >= sizeof val) vl = sizeof val - 1;
    memcpy(key, s, kl);
    key[kl] = '\0';
    memcpy(val, eq + 1, vl);
    val[vl] = '\0';
    fprintf(f, "%s", first ? "" : ", ");
    first = 0;
    jstr(f, key);
    fputs(": ", f);
    char *end;
    double d = strtod(val, &end);
    if (*val && !*end && d - d == 0)
      jnum(f, d);
    else
      jstr(f, val);
    s = sp;
  }
  fputc('}', f);
}

static void jhash(FILE *f, int present, uint64_t h) {
  if (present)
    fprintf(f, "\"%016llx\"", (unsigned long long)h);
  else
    fputs("null", f);
}

int vf_report_json(const char *path, const vf_state *st, const vf_inputs *in, char *err,
                   size_t errlen) {
  size_t n = strlen(path) + 8;
  char *tmp = malloc(n);
  if (!tmp) {
    snprintf(err, errlen, "%s: out of memory", path);
    return -1;
  }
  snprintf(tmp, n, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) {
    snprintf(err, errlen, "%s: cannot write: %s", tmp, strerror(errno));
    free(tmp);
    return -1;
  }
  const vf_mesh *m = st->mesh;
  fprintf(f, "{\"verifier\": \"cdt3-verify\", \"version\": \"%s\", \"hash\": \"fnv1a64\",\n",
          VF_VERSION);
  fputs(" \"plc\": {\"path\": ", f);
  jstr(f, in->plc_path);
  fputs(", \"fnv1a64\": ", f);
  jhash(f, 1, in->plc_hash);
  fputs(", \"node\": ", f);
  if (in->node_path) {
    fputs("{\"path\": ", f);
    jstr(f, in->node_path);
    fputs(", \"fnv1a64\": ", f);
    jhash(f, 1, in->node_hash);
    fputc('}', f);
  } else {
    fputs("null", f);
  }
  const vf_plc *p = st->plc;
  fprintf(f, ", \"points\": %u, \"facets\": %u, \"merged_points\": %u, "
             "\"collapsed_polygons\": %u, \"empty_facets\": %u",
          p->npoints, p->nfacets, p->ndup, p->ncollapsed, p->nempty);
  fputs("},\n \"mesh\": {\"prefix\": ", f);
  jstr(f, in->mesh_prefix);
  fputs(", \"node\": ", f);
  jhash(f, 1, m->hash_node);
  fputs(", \"ele\": ", f);
  jhash(f, 1, m->hash_ele);
  fputs(", \"face\": ", f);
  jhash(f, m->has_face_file, m->hash_face);
  fputs(", \"edge\": ", f);
  jhash(f, m->has_edge_file, m->hash_edge);
  fprintf(f, ", \"points\": %u, \"tets\": %u, \"subfaces\": %u},\n", m->npoints, m->ntets,
          m->nfaces);
  fprintf(f, " \"mode\": \"%s\", \"tol_rel\": ", st->opt->hull ? "hull" : "carved");
  jnum(f, st->opt->tol_rel);
  fputs(", \"tol_abs\": ", f);
  jnum(f, st->tol_abs);
  fputs(", \"merge_tol\": ", f);
  jnum(f, st->opt->merge_tol);
  fputs(", \"merge_angle_deg\": ", f);
  jnum(f, st->opt->merge_angle);
  fputs(", \"bbox_diag\": ", f);
  jnum(f, st->diag);
  fputs(",\n \"checks\": {", f);
  for (int c = 0; c < VF_NCHECKS; c++) {
    const vf_result *r = &st->res[c];
    fprintf(f, "%s\n  \"%c\": {\"result\": \"%s\", \"violations\": %llu, \"time_s\": ",
            c ? "," : "", NAMES[c], r->status == VF_PASS ? "pass" : r->status == VF_FAIL ? "fail" : "skip",
            (unsigned long long)r->nfail);
    jnum(f, r->seconds);
    fputs(", \"witness\": ", f);
    jstr(f, r->witness);
    fputs(", \"not_run_because\": ", f);
    jstr(f, r->skip);
    fputs(", \"counts\": ", f);
    jinfo(f, r->info);
    fputc('}', f);
  }
  fputs("},\n \"held\": [", f);
  int first = 1;
  for (int c = 0; c < VF_NCHECKS; c++)
    if (st->res[c].status == VF_PASS) {
      fprintf(f, "%s\"%c\"", first ? "" : ", ", NAMES[c]);
      first = 0;
    }
  fprintf(f, "], \"certified\": %s,\n", vf_all_pass(st) ? "true" : "false");
  double d = st->diag > 0 ? st->diag : 1;
  fputs(" \"steiner_segment_deviation\": {\"abs\": ", f);
  jnum(f, st->seg_dev_abs);
  fputs(", \"rel\": ", f);
  jnum(f, st->seg_dev_abs / d);
  fputs("},\n \"steiner_facet_deviation\": {\"abs\": ", f);
  jnum(f, st->facet_dev_abs);
  fputs(", \"rel\": ", f);
  jnum(f, st->facet_dev_abs / d);
  fprintf(f, ", \"measure\": \"excess distance beyond the facet's own slab\"},\n"
             " \"merged_away_segments\": %u, \"merge_deviation_rel\": ",
          st->nmerged);
  jnum(f, st->merge_dev_rel);
  fprintf(f, ", \"merged_by_angle\": %u, \"merge_angle_max_dev_deg\": ", st->nmerged_angle);
  jnum(f, st->merge_angle_dev);
  fprintf(f, ", \"merged_facet_groups\": %u,\n \"non_delaunay_faces\": %llu,\n", st->nmerged_groups,
          (unsigned long long)st->nondelaunay);
  fprintf(f, " \"steiner\": {\"total\": %llu, \"segment\": %llu, \"facet\": %llu, \"interior\": %llu, "
             "\"unused\": %llu},\n",
          (unsigned long long)(st->nkind[1] + st->nkind[2] + st->nkind[3] + st->nkind[4]),
          (unsigned long long)st->nkind[1], (unsigned long long)st->nkind[2],
          (unsigned long long)st->nkind[3], (unsigned long long)st->nkind[4]);
  static const char *pn[VF_NPRED] = {"orient3d", "insphere", "orient2d", "incircle",
                                     "centroid2d"};
  fputs(" \"predicates\": {", f);
  for (int i = 0; i < VF_NPRED; i++)
    fprintf(f, "%s\"%s\": {\"filter\": %llu, \"exact\": %llu}", i ? ", " : "", pn[i],
            (unsigned long long)st->num.n_filter[i], (unsigned long long)st->num.n_exact[i]);
  fprintf(f, "}, \"filter_enabled\": %s,\n", st->num.filter_ok ? "true" : "false");
  fputs(" \"time_s\": {\"read\": ", f);
  jnum(f, in->time_read);
  fputs(", \"total\": ", f);
  jnum(f, in->time_total);
  fputs("}}\n", f);
  int bad = ferror(f);
  if (fclose(f) || bad || rename(tmp, path)) {
    snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
    remove(tmp);
    free(tmp);
    return -1;
  }
  free(tmp);
  return 0;
}
