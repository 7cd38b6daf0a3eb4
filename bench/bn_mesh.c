/* bn_mesh.c -- `cdt3-bench mesh`: every input PLC through `cdt3 mesh` (each
 * algorithm) and the tetgen program, each a subprocess with a timeout in its
 * own scratch folder; every output then through cdt3-verify. Collects status,
 * wall time, Steiner points, tets and peak memory per input and system, and the
 * summaries against TetGen. */
#define _POSIX_C_SOURCE 200809L
#include "bn_bar.h"
#include "bn_cli.h"
#include "bn_fs.h"
#include "bn_inputs.h"
#include "bn_jsonr.h"
#include "bn_jsonw.h"
#include "bn_mesh.h"
#include "bn_proc.h"
#include "bn_stats.h"
#include "bn_tgout.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage[] =
    "usage: cdt3-bench mesh (--manifest FILE | --inputs FILES...)... [options]\n"
    "Meshes every input PLC with `cdt3 mesh` (each algorithm) and with TetGen 1.5\n"
    "(`tetgen -pO0`: a CDT without quality refinement or optimisation flips), each\n"
    "run a subprocess with a timeout, then runs `cdt3-verify --plc IN PREFIX` on\n"
    "every output (TetGen's with --merge-angle 0.1: tetgen -p merges facets that\n"
    "meet within 0.1 degree of flat). Outputs marked 'unverified' when cdt3-verify\n"
    "is not there.\n"
    "\n"
    "  --manifest FILE     tab-separated list with a header naming the columns 'file'\n"
    "                      (relative to the manifest's folder) and 'category'\n"
    "  --inputs FILES...   input files (up to the next option)\n"
    "  --algos LIST        cdt3 algorithms, comma-separated: new, classic (default\n"
    "                      both), new-nomerge, classic-nomerge (with --no-merge)\n"
    "  --vs LIST           peers: tetgen (default) or none\n"
    "  --timeout S         wall-clock limit per run in seconds (default 60)\n"
    "  --threads N         cdt3 mesh --threads N (default 1; TetGen has one thread)\n"
    "  --repeat N          N timed runs of each system per input, the systems in\n"
    "                      turn (A B A B ...); the median wall time (and own\n"
    "                      total) and the largest peak are kept, the last run's\n"
    "                      output is verified; a run that is not ok ends the\n"
    "                      system's repetitions and is the record (default 1)\n"
    "  --verify-jobs N     verifications run at once, after an input's timed runs, each\n"
    "                      cdt3-verify with --threads (processors / N) (default: the\n"
    "                      number of processors)\n"
    "  --verify-threads N  cdt3-verify --threads N for every verification (default:\n"
    "                      processors / the verifications at once); with\n"
    "                      --verify-jobs 1 --verify-threads 1 each verification runs\n"
    "                      alone on one thread, as cdt3 mesh does by default\n"
    "  --json FILE         write the results as JSON\n"
    "  --work DIR          keep every output under DIR (default: a temporary folder,\n"
    "                      removed at the end)\n"
    "  --shard K/N         run only shard K of N (1 <= K <= N): input i of the full\n"
    "                      list (manifests and --inputs in the order given, from 0)\n"
    "                      when i mod N = K - 1; the same partition on every machine\n"
    "  --jsonl FILE        also write the results as JSON lines (a header, one line\n"
    "                      per input, an end line), for `cdt3-bench merge`\n"
    "  --cdt3 PATH, --verify PATH, --tetgen PATH\n"
    "                      programs to run (default: cdt3 and cdt3-verify beside\n"
    "                      cdt3-bench, tetgen from PATH)\n"
    "  --progress-fd N     draw the progress bar on file descriptor N (default 2,\n"
    "                      stderr); only when it is a terminal\n"
    "\n"
    "status per run: ok, failed (exit code != 0, or TetGen stopped on an error),\n"
    "timeout, crash (killed by a signal), verify-failed (cdt3-verify rejected it).\n"
    "exit codes: 0 the bench ran, 2 usage, 3 the JSON file could not be written\n";

const char *const bn_mesh_statuses[] = {"ok", "failed", "timeout", "crash", "verify-failed", NULL};
const char *const bn_mesh_verdicts[] = {"yes", "no", "unverified", "error", "-", NULL};

/* ------------------------------------------------------------- helpers */

static void first_line(const char *path, char *buf, size_t n) {
  buf[0] = 0;
  FILE *f = fopen(path, "r");
  if (!f) return;
  char line[512];
  while (fgets(line, sizeof line, f)) {
    size_t l = strlen(line);
    while (l && (line[l - 1] == '\n' || line[l - 1] == '\r')) line[--l] = 0;
    if (l) {
      snprintf(buf, n, "%s", line);
      break;
    }
  }
  fclose(f);
}

/* Looks name up in PATH; malloc'd full path or NULL. */
static char *which(const char *name) {
  if (strchr(name, '/')) return bn_is_executable(name) ? strdup(name) : NULL;
  const char *path = getenv("PATH");
  if (!path) path = "/usr/bin:/bin";
  while (*path) {
    const char *e = strchr(path, ':');
    size_t n = e ? (size_t)(e - path) : strlen(path);
    char dir[4096];
    if (n && n < sizeof dir) {
      memcpy(dir, path, n);
      dir[n] = 0;
      char *p = bn_join(dir, name);
      if (p && bn_is_executable(p)) return p;
      free(p);
    }
    path += n + (e ? 1 : 0);
  }
  return NULL;
}

static char *fmt_path(const char *dir, const char *name) { return bn_join(dir, name); }

static const char *proc_status(const bn_proc_result *p) {
  switch (p->state) {
    case BN_PROC_EXITED: return p->code == 0 ? "ok" : "failed";
    case BN_PROC_SIGNALED: return "crash";
    case BN_PROC_TIMEOUT: return "timeout";
    default: return "failed";
  }
}

/* ------------------------------------------------------------- the systems */

void bn_mesh_read_steiner(const bn_jv *sp, run_rec *r) {
  r->steiner_total = (uint64_t)bn_json_num(bn_json_get(sp, "total"), 0);
  r->steiner_segment = (uint64_t)bn_json_num(bn_json_get(sp, "segment"), 0);
  r->steiner_facet = (uint64_t)bn_json_num(bn_json_get(sp, "facet"), 0);
  r->steiner_interior = (uint64_t)bn_json_num(bn_json_get(sp, "interior"), 0);
}

static void run_cdt3(const mesh_run *m, const bn_input *in, const sysdef *sys, const char *dir,
                     run_rec *r, char **prefix_out) {
  char *prefix = fmt_path(dir, "out"), *stats = fmt_path(dir, "stats.json");
  char *out = fmt_path(dir, "stdout.txt"), *err = fmt_path(dir, "stderr.txt");
  *prefix_out = NULL;
  if (!prefix || !stats || !out || !err) {
    r->status = "failed";
    snprintf(r->msg, sizeof r->msg, "bench: out of memory");
    goto done;
  }
  char algo_arg[16], extra[16], threads_arg[16];
  snprintf(algo_arg, sizeof algo_arg, "%s", sys->algo);
  snprintf(extra, sizeof extra, "%s", sys->extra ? sys->extra : "");
  snprintf(threads_arg, sizeof threads_arg, "%d", m->threads);
  char *argv[] = {m->cdt3, "mesh", in->path, "-o", prefix, "--algo", algo_arg, "--stats", stats,
                  "-q", "--threads", threads_arg, sys->extra ? extra : NULL, NULL};
  bn_proc_result p;
  bn_proc_run(argv, NULL, out, err, m->timeout, &p);
  r->status = proc_status(&p);
  r->exit_code = p.state == BN_PROC_EXITED ? p.code : -1;
  r->wall_s = p.wall_s;
  r->peak_rss = p.maxrss_bytes;
  snprintf(r->msg, sizeof r->msg, "%s", p.msg);
  char jerr[256];
  bn_jv *st = bn_is_file(stats) ? bn_json_read_file(stats, jerr, sizeof jerr) : NULL;
  if (st) {
    const bn_jv *sp = bn_json_get(st, "steiner"), *ts = bn_json_get(st, "time_s");
    r->tets = (uint64_t)bn_json_num(bn_json_get(st, "tets"), 0);
    r->points_out = (uint64_t)bn_json_num(bn_json_get(st, "points_out"), 0);
    bn_mesh_read_steiner(sp, r);
    r->accounted_peak = (uint64_t)bn_json_num(bn_json_get(st, "peak_bytes"), 0);
    r->internal_s = bn_json_num(bn_json_get(ts, "total"), -1);
    const char *jm = bn_json_str(bn_json_get(st, "message"), "");
    if (!r->msg[0] && jm[0]) snprintf(r->msg, sizeof r->msg, "%s", jm);
    /* cdt3 keeps the convex hull's CDT when the facets enclose no volume or there are
     * none (a .node file): such a mesh is certified in the verifier's --hull mode. */
    const bn_jv *ev = bn_json_get(st, "events");
    r->kept_hull = bn_json_num(bn_json_get(ev, "carve.no_volume"), 0) == 1 ||
                   bn_json_num(bn_json_get(st, "facets_in"), -1) == 0;
    r->have_counts = !strcmp(r->status, "ok");
    bn_json_free(st);
  } else if (!strcmp(r->status, "ok")) {
    r->status = "failed";
    snprintf(r->msg, sizeof r->msg, "exit 0 but no readable stats: %.220s", jerr);
  }
  if (!r->msg[0]) first_line(err, r->msg, sizeof r->msg);
  if (!r->msg[0] && r->exit_code > 0) snprintf(r->msg, sizeof r->msg, "exit code %d", r->exit_code);
  if (!strcmp(r->status, "ok")) {
    *prefix_out = prefix;
    prefix = NULL;
  }
done:
  free(prefix);
  free(stats);
  free(out);
  free(err);
}

/* 1 when the name without its extension ends in '.' and digits, which TetGen
 * reads as an iteration number (schoenhardt_0.001.poly: output
 * schoenhardt_0.2.*, not schoenhardt_0.001.1.*). */
static int numbered(const char *base, size_t n) {
  size_t k = n;
  while (k > 0 && base[k - 1] >= '0' && base[k - 1] <= '9') k--;
  return k < n && k > 0 && base[k - 1] == '.';
}

/* TetGen writes its output beside its input: the input is linked into dir
 * under its own name, or as in.EXT when that name is numbered() (with the
 * .node a .poly or .smesh may take its points from, named alike), and run
 * there. */
static int link_input(const char *in, const char *dir, char **linked) {
  *linked = NULL;
  char *abs = bn_realpath(in);
  if (!abs) return -1;
  char ext[16];
  bn_extension(in, ext, sizeof ext);
  const char *base = bn_basename(in);
  int renamed = numbered(base, strlen(base) - strlen(ext));
  char name[32];
  snprintf(name, sizeof name, "in%s", ext);
  char *dst = bn_join(dir, renamed ? name : base);
  if (dst) unlink(dst); /* a repetition: the link of the last run (scratch folder) */
  int rc = dst && !symlink(abs, dst) ? 0 : -1;
  if (!rc && (!strcmp(ext, ".poly") || !strcmp(ext, ".smesh"))) {
    size_t n = strlen(abs) - strlen(ext);
    char *node = malloc(n + 6), *ndst = NULL;
    if (node) {
      memcpy(node, abs, n);
      memcpy(node + n, ".node", 6);
      ndst = bn_is_file(node) ? bn_join(dir, renamed ? "in.node" : bn_basename(node)) : NULL;
      if (ndst) unlink(ndst);
      if (ndst && symlink(node, ndst)) rc = -1;
    }
    free(node);
    free(ndst);
  }
  free(abs);
  if (rc) {
    free(dst);
    return -1;
  }
  *linked = dst;
  return 0;
}

static void run_tetgen(const mesh_run *m, const bn_input *in, const char *dir, run_rec *r,
                       char **prefix_out) {
  *prefix_out = NULL;
  char *linked = NULL;
  char *out = fmt_path(dir, "stdout.txt"), *err = fmt_path(dir, "stderr.txt");
  if (!out || !err || link_input(in->path, dir, &linked)) {
    r->status = "failed";
    snprintf(r->msg, sizeof r->msg, "bench: cannot link the input into %s", dir);
    goto done;
  }
  char ext[16];
  bn_extension(in->path, ext, sizeof ext);
  /* -p: the input is a PLC, its CDT is wanted; -O0: no mesh optimisation (its
   * flips would leave faces that are not locally Delaunay). A .node is a point
   * set: its Delaunay tetrahedralization. */
  char sw_plc[] = "-pO0", sw_dt[] = "-O0";
  char *sw = strcmp(ext, ".node") ? sw_plc : sw_dt;
  char *name = linked + (bn_basename(linked) - linked);
  char *argv[] = {m->tetgen, sw, name, NULL};
  bn_proc_result p;
  bn_proc_run(argv, dir, out, err, m->timeout, &p);
  r->wall_s = p.wall_s;
  r->peak_rss = p.maxrss_bytes;
  r->exit_code = p.state == BN_PROC_EXITED ? p.code : -1;
  r->status = proc_status(&p);
  snprintf(r->msg, sizeof r->msg, "%s", p.msg);
  bn_tgout t;
  bn_tgout_parse(out, err, &t);
  if (p.state == BN_PROC_SIGNALED && p.sig == SIGABRT && t.threw) {
    /* A deliberate stop; its stdout died in the abort's unflushed buffer, so
     * run again line-buffered (untimed) to learn where and why. */
    r->status = "failed";
    if (m->stdbuf) {
      char *argv2[] = {m->stdbuf, "-oL", m->tetgen, sw, name, NULL};
      bn_proc_result p2;
      bn_proc_run(argv2, dir, out, err, m->timeout, &p2);
      bn_tgout_parse(out, err, &t);
    }
    if (t.error[0])
      snprintf(r->msg, sizeof r->msg, "tetgen stopped: %.230s", t.error);
    else
      snprintf(r->msg, sizeof r->msg, "tetgen stopped with an error code after \"%.200s\"",
               t.last_line[0] ? t.last_line : "(nothing printed)");
  } else if (!strcmp(r->status, "ok") && !t.have_stats) {
    r->status = "failed";
    snprintf(r->msg, sizeof r->msg, "exit 0 without statistics; last line: %.200s", t.last_line);
  } else if (!strcmp(r->status, "failed") && !r->msg[0]) {
    snprintf(r->msg, sizeof r->msg, "exit %d: %.230s", r->exit_code, t.error[0] ? t.error : t.last_line);
  }
  if (!strcmp(r->status, "ok")) {
    r->have_counts = 1;
    r->tets = t.tets;
    r->points_out = t.mesh_points;
    r->steiner_segment = t.steiner_segment;
    r->steiner_facet = t.steiner_facet;
    r->steiner_interior = t.steiner_interior;
    r->steiner_total = t.steiner_segment + t.steiner_facet + t.steiner_interior;
    r->internal_s = t.total_s;
    /* TetGen names its output NAME.1.* after the input without its extension. */
    size_t n = strlen(linked) - strlen(ext);
    char *prefix = malloc(n + 3);
    if (prefix) {
      memcpy(prefix, linked, n);
      memcpy(prefix + n, ".1", 3);
    }
    *prefix_out = prefix;
  }
done:
  free(linked);
  free(out);
  free(err);
}

/* Appends to msg the first failed check of the certificate at path, as
 * "; S: 353 violations: WITNESS" (the certificate's "checks" object, each with
 * "result", "violations" and "witness"). */
static void failed_checks(const char *path, char *msg, size_t n) {
  char err[256];
  bn_jv *c = bn_json_read_file(path, err, sizeof err);
  const bn_jv *checks = bn_json_get(c, "checks");
  for (size_t i = 0; checks && checks->type == BN_JOBJ && i < checks->n; i++) {
    const bn_jv *k = &checks->items[i];
    if (strcmp(bn_json_str(bn_json_get(k, "result"), ""), "fail")) continue;
    size_t len = strlen(msg);
    if (len + 1 < n)
      snprintf(msg + len, n - len, "; %s: %.0f violations: %s", checks->keys[i],
               bn_json_num(bn_json_get(k, "violations"), 0),
               bn_json_str(bn_json_get(k, "witness"), ""));
    break;
  }
  bn_json_free(c);
}

/* One verification: cdt3-verify's arguments and files, filled by
 * verify_prepare, read back by verify_result. */
typedef struct vjob {
  run_rec *r;
  char *js, *out, *err, *stats;
  char threads[16];
  char *argv[16];
} vjob;

static void vjob_free(vjob *v) {
  free(v->js);
  free(v->out);
  free(v->err);
  free(v->stats);
}

/* Arguments of the verification of r's output prefix (in dir); 0, or -1 when
 * out of memory (r says so). */
static int verify_prepare(const mesh_run *m, const bn_input *in, char *prefix, const char *dir,
                          int is_cdt3, int threads, run_rec *r, vjob *v) {
  memset(v, 0, sizeof *v);
  v->r = r;
  v->js = fmt_path(dir, "verify.json");
  v->out = fmt_path(dir, "verify.txt");
  v->err = fmt_path(dir, "verify.err");
  /* cdt3's stats carry its Steiner counts, which the verifier cross-checks (N). */
  v->stats = is_cdt3 ? fmt_path(dir, "stats.json") : NULL;
  if (!v->js || !v->out || !v->err || (is_cdt3 && !v->stats)) {
    r->verified = "error";
    snprintf(r->verify_msg, sizeof r->verify_msg, "bench: out of memory");
    return -1;
  }
  snprintf(v->threads, sizeof v->threads, "%d", threads);
  char **a = v->argv;
  int k = 0;
  a[k++] = m->verify;
  a[k++] = "--plc";
  a[k++] = in->path;
  a[k++] = prefix;
  a[k++] = "--json";
  a[k++] = v->js;
  a[k++] = "-q";
  a[k++] = "--threads";
  a[k++] = v->threads;
  /* a peer's mesh of a .node file (points, no facets) is its convex hull's: only
   * cdt3 says so in its stats, so for the others the input decides */
  size_t pl = strlen(in->path);
  if (!is_cdt3 && pl >= 5 && !strcmp(in->path + pl - 5, ".node")) r->kept_hull = 1;
  if (r->kept_hull) a[k++] = "--hull";
  /* tetgen -p merges two facets at a segment when they meet within 0.1 degree of flat
   * (and removes the segment): its output is checked against that rule. */
  if (!is_cdt3) {
    a[k++] = "--merge-angle";
    a[k++] = "0.1";
  }
  if (v->stats) {
    a[k++] = "--stats";
    a[k++] = v->stats;
  }
  a[k] = NULL;
  return 0;
}

/* cdt3-verify's exit code: 0 a certified CDT of the PLC, 1 rejected, other:
 * it could not decide (usage, unreadable files). */
static void verify_result(vjob *v, const bn_proc_result *p) {
  run_rec *r = v->r;
  r->verify_s = p->wall_s;
  if (p->state == BN_PROC_EXITED && p->code == 0) {
    r->verified = "yes";
  } else if (p->state == BN_PROC_EXITED && p->code == 1) {
    r->verified = "no";
    r->status = "verify-failed";
    first_line(v->out, r->verify_msg, sizeof r->verify_msg);
    if (!r->verify_msg[0]) first_line(v->err, r->verify_msg, sizeof r->verify_msg);
    failed_checks(v->js, r->verify_msg, sizeof r->verify_msg);
  } else {
    r->verified = "error";
    snprintf(r->verify_msg, sizeof r->verify_msg, "%s", p->msg);
    if (!r->verify_msg[0]) first_line(v->err, r->verify_msg, sizeof r->verify_msg);
    if (!r->verify_msg[0])
      snprintf(r->verify_msg, sizeof r->verify_msg, "cdt3-verify exit %d", p->code);
  }
}

/* ------------------------------------------------------------- summaries */

typedef struct sys_summary {
  size_t n, ok, verified, failed, timeout, crash, verify_failed;
} sys_summary;

static void summarize(const mesh_run *m, int s, sys_summary *o) {
  memset(o, 0, sizeof *o);
  for (size_t i = 0; i < m->inputs.n; i++) {
    const run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
    o->n++;
    if (!strcmp(r->status, "ok")) o->ok++;
    if (!strcmp(r->verified, "yes")) o->verified++;
    if (!strcmp(r->status, "failed")) o->failed++;
    if (!strcmp(r->status, "timeout")) o->timeout++;
    if (!strcmp(r->status, "crash")) o->crash++;
    if (!strcmp(r->status, "verify-failed")) o->verify_failed++;
  }
}

/* cdt3 system s against the TetGen system t, on the inputs both finished.
 * Times: ratios only over the inputs on which both take >= BN_TIMED_S
 * (timed; the others are mostly process start-up). Steiner points: totals,
 * and the geometric mean of (s + 1) / (s_tetgen + 1) over the inputs where
 * either count is > 0 (a pair of zeros says nothing). */
#define BN_TIMED_S 0.1
typedef struct vs_summary {
  size_t both_ok, timed, steiner_n, tetgen_fails_cdt3_verifies, tetgen_fails_cdt3_ok, cdt3_fails_tetgen_ok;
  double time_ratio, time_geomean, internal_ratio, steiner_geomean_p1;
  uint64_t steiner_cdt3, steiner_tetgen;
} vs_summary;

static void compare(const mesh_run *m, int s, int t, vs_summary *v) {
  memset(v, 0, sizeof *v);
  size_t n = m->inputs.n;
  double *tr = malloc((n ? n : 1) * sizeof *tr), *ir = malloc((n ? n : 1) * sizeof *ir);
  double *sr = malloc((n ? n : 1) * sizeof *sr);
  size_t ki = 0;
  for (size_t i = 0; tr && ir && sr && i < n; i++) {
    const run_rec *a = &m->rec[i * (size_t)m->nsys + (size_t)s];
    const run_rec *b = &m->rec[i * (size_t)m->nsys + (size_t)t];
    int aok = !strcmp(a->status, "ok"), bok = !strcmp(b->status, "ok");
    if (!bok && aok && !strcmp(a->verified, "yes")) v->tetgen_fails_cdt3_verifies++;
    if (!bok && aok) v->tetgen_fails_cdt3_ok++;
    if (aok && !bok) continue;
    if (!aok) {
      if (bok) v->cdt3_fails_tetgen_ok++;
      continue;
    }
    v->both_ok++;
    if (a->wall_s >= BN_TIMED_S && b->wall_s >= BN_TIMED_S) {
      tr[v->timed++] = a->wall_s / b->wall_s;
      if (a->internal_s >= BN_TIMED_S && b->internal_s >= BN_TIMED_S) ir[ki++] = a->internal_s / b->internal_s;
    }
    v->steiner_cdt3 += a->steiner_total;
    v->steiner_tetgen += b->steiner_total;
    if (a->steiner_total || b->steiner_total)
      sr[v->steiner_n++] = ((double)a->steiner_total + 1) / ((double)b->steiner_total + 1);
  }
  v->time_geomean = tr ? bn_geomean(tr, v->timed) : NAN;
  v->time_ratio = tr ? bn_median(tr, v->timed) : NAN;
  v->internal_ratio = ir ? bn_median(ir, ki) : NAN;
  v->steiner_geomean_p1 = sr ? bn_geomean(sr, v->steiner_n) : NAN;
  free(tr);
  free(ir);
  free(sr);
}

static int tetgen_index(const mesh_run *m) {
  for (int s = 0; s < m->nsys; s++)
    if (!m->sys[s].algo) return s;
  return -1;
}

/* ------------------------------------------------------------- output */

/* "%.3g" of x, or "-" when x is not a number (no data). */
static const char *fmt_num(char *buf, size_t n, double x) {
  if (isfinite(x))
    snprintf(buf, n, "%.3g", x);
  else
    snprintf(buf, n, "-");
  return buf;
}

void bn_mesh_print(const mesh_run *m) {
  printf("%-30s %-20s %-13s %9s %8s %9s %8s %-10s %s\n", "input", "system", "status", "wall_s",
         "steiner", "tets", "peak_MB", "verified", "message");
  for (size_t i = 0; i < m->inputs.n; i++)
    for (int s = 0; s < m->nsys; s++) {
      const run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
      char st[24] = "-", te[24] = "-";
      if (r->have_counts) {
        snprintf(st, sizeof st, "%llu", (unsigned long long)r->steiner_total);
        snprintf(te, sizeof te, "%llu", (unsigned long long)r->tets);
      }
      printf("%-30.30s %-20s %-13s %9.3f %8s %9s %8.1f %-10s %s%s%s\n",
             bn_basename(m->inputs.v[i].path), m->sys[s].name, r->status, r->wall_s, st, te,
             (double)r->peak_rss / 1e6, r->verified, r->msg, r->verify_msg[0] ? " | verify: " : "",
             r->verify_msg);
    }
  printf("\n%-20s %5s %5s %9s %7s %8s %6s %14s\n", "system", "runs", "ok", "verified", "failed",
         "timeout", "crash", "verify-failed");
  for (int s = 0; s < m->nsys; s++) {
    sys_summary o;
    summarize(m, s, &o);
    printf("%-20s %5zu %5zu %9zu %7zu %8zu %6zu %14zu\n", m->sys[s].name, o.n, o.ok, o.verified,
           o.failed, o.timeout, o.crash, o.verify_failed);
  }
  int t = tetgen_index(m);
  for (int s = 0; t >= 0 && s < m->nsys; s++) {
    if (s == t) continue;
    vs_summary v;
    compare(m, s, t, &v);
    char tr[32], tg[32], ir[32], sr[32];
    printf("%s vs tetgen: both finish on %zu; on the %zu both take >= %g s: median time ratio %s, "
           "geometric mean %s (own totals: median %s); Steiner points %llu vs %llu in total, "
           "geometric mean of (s+1)/(s_tetgen+1) %s over the %zu where either is > 0; tetgen fails "
           "and %s verifies: %zu (finishes: %zu); %s fails and tetgen finishes: %zu\n",
           m->sys[s].name, v.both_ok, v.timed, BN_TIMED_S, fmt_num(tr, sizeof tr, v.time_ratio),
           fmt_num(tg, sizeof tg, v.time_geomean), fmt_num(ir, sizeof ir, v.internal_ratio),
           (unsigned long long)v.steiner_cdt3, (unsigned long long)v.steiner_tetgen,
           fmt_num(sr, sizeof sr, v.steiner_geomean_p1), v.steiner_n, m->sys[s].name,
           v.tetgen_fails_cdt3_verifies, v.tetgen_fails_cdt3_ok, m->sys[s].name, v.cdt3_fails_tetgen_ok);
  }
  if (!m->verify) printf("cdt3-verify not found: every output is unverified\n");
}

static void json_counts(bn_jw *w, const run_rec *r) {
  if (!r->have_counts) {
    bn_jw_null(w, "steiner");
    bn_jw_null(w, "tets");
    bn_jw_null(w, "points_out");
    return;
  }
  bn_jw_obj(w, "steiner");
  bn_jw_u64(w, "total", r->steiner_total);
  bn_jw_u64(w, "segment", r->steiner_segment);
  bn_jw_u64(w, "facet", r->steiner_facet);
  bn_jw_u64(w, "interior", r->steiner_interior);
  bn_jw_end(w);
  bn_jw_u64(w, "tets", r->tets);
  bn_jw_u64(w, "points_out", r->points_out);
}

void bn_mesh_json_input(bn_jw *w, const char *key, const mesh_run *m, size_t i) {
  bn_jw_obj(w, key);
  bn_jw_str(w, "file", m->inputs.v[i].path);
  bn_jw_str(w, "name", bn_basename(m->inputs.v[i].path));
  bn_jw_str(w, "category", m->inputs.v[i].category);
  bn_jw_arr(w, "runs");
  for (int s = 0; s < m->nsys; s++) {
    const run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
    bn_jw_obj(w, NULL);
    bn_jw_str(w, "system", m->sys[s].name);
    bn_jw_str(w, "status", r->status);
    if (r->exit_code >= 0)
      bn_jw_i64(w, "exit_code", r->exit_code);
    else
      bn_jw_null(w, "exit_code");
    bn_jw_str(w, "message", r->msg);
    bn_jw_num(w, "wall_s", r->wall_s);
    bn_jw_num(w, "internal_s", r->internal_s >= 0 ? r->internal_s : NAN);
    json_counts(w, r);
    bn_jw_u64(w, "peak_rss_bytes", r->peak_rss);
    if (m->sys[s].algo && r->accounted_peak) bn_jw_u64(w, "accounted_peak_bytes", r->accounted_peak);
    bn_jw_str(w, "verified", r->verified);
    bn_jw_str(w, "verify_message", r->verify_msg);
    bn_jw_num(w, "verify_s", r->verify_s);
    bn_jw_u64(w, "verified_hull_mode", (uint64_t)r->kept_hull);
    bn_jw_end(w);
  }
  bn_jw_end(w);
  bn_jw_end(w);
}

static void write_json_body(const mesh_run *m, FILE *f) {
  bn_jw w;
  bn_jw_init(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_num(&w, "timeout_s", m->timeout);
  bn_jw_num(&w, "loadavg_start", m->load_start);
  bn_jw_num(&w, "loadavg_end", m->load_end);
  bn_jw_str(&w, "cdt3", m->cdt3);
  bn_jw_str(&w, "verifier", m->verify);
  bn_jw_u64(&w, "cdt3_threads", (uint64_t)m->threads);
  bn_jw_u64(&w, "repeat", (uint64_t)m->repeat);
  bn_jw_u64(&w, "verify_jobs", (uint64_t)m->verify_jobs);
  if (m->verify_threads) bn_jw_u64(&w, "verify_threads", (uint64_t)m->verify_threads);
  bn_jw_str(&w, "tetgen", m->tetgen);
  bn_jw_str(&w, "tetgen_switches", "-pO0");
  bn_jw_arr(&w, "systems");
  for (int s = 0; s < m->nsys; s++) bn_jw_str(&w, NULL, m->sys[s].name);
  bn_jw_end(&w);
  bn_jw_arr(&w, "inputs");
  for (size_t i = 0; i < m->inputs.n; i++) bn_mesh_json_input(&w, NULL, m, i);
  bn_jw_end(&w);
  bn_jw_obj(&w, "summary");
  for (int s = 0; s < m->nsys; s++) {
    sys_summary o;
    summarize(m, s, &o);
    bn_jw_obj(&w, m->sys[s].name);
    bn_jw_u64(&w, "runs", o.n);
    bn_jw_u64(&w, "ok", o.ok);
    bn_jw_u64(&w, "verified", o.verified);
    bn_jw_u64(&w, "failed", o.failed);
    bn_jw_u64(&w, "timeout", o.timeout);
    bn_jw_u64(&w, "crash", o.crash);
    bn_jw_u64(&w, "verify_failed", o.verify_failed);
    bn_jw_num(&w, "success_rate", o.n ? (double)o.ok / (double)o.n : NAN);
    bn_jw_num(&w, "verified_rate", o.n ? (double)o.verified / (double)o.n : NAN);
    bn_jw_end(&w);
  }
  bn_jw_end(&w);
  bn_jw_obj(&w, "vs_tetgen");
  int t = tetgen_index(m);
  for (int s = 0; t >= 0 && s < m->nsys; s++) {
    if (s == t) continue;
    vs_summary v;
    compare(m, s, t, &v);
    bn_jw_obj(&w, m->sys[s].name);
    bn_jw_u64(&w, "both_ok", v.both_ok);
    bn_jw_num(&w, "timed_min_s", BN_TIMED_S);
    bn_jw_u64(&w, "timed", v.timed);
    bn_jw_num(&w, "median_time_ratio", v.time_ratio);
    bn_jw_num(&w, "geomean_time_ratio", v.time_geomean);
    bn_jw_num(&w, "median_internal_time_ratio", v.internal_ratio);
    bn_jw_u64(&w, "steiner_total", v.steiner_cdt3);
    bn_jw_u64(&w, "steiner_total_tetgen", v.steiner_tetgen);
    bn_jw_u64(&w, "steiner_inputs", v.steiner_n);
    bn_jw_num(&w, "geomean_steiner_ratio_plus1", v.steiner_geomean_p1);
    bn_jw_u64(&w, "tetgen_fails_cdt3_verifies", v.tetgen_fails_cdt3_verifies);
    bn_jw_u64(&w, "tetgen_fails_cdt3_ok", v.tetgen_fails_cdt3_ok);
    bn_jw_u64(&w, "cdt3_fails_tetgen_ok", v.cdt3_fails_tetgen_ok);
    bn_jw_end(&w);
  }
  bn_jw_end(&w);
  bn_jw_end(&w);
}

int bn_mesh_write_json(const mesh_run *m, const char *path) {
  size_t n = strlen(path) + 5;
  char *tmp = malloc(n);
  if (!tmp) return -1;
  snprintf(tmp, n, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) {
    free(tmp);
    return -1;
  }
  write_json_body(m, f);
  int bad = ferror(f) != 0;
  bad |= fclose(f) != 0;
  if (!bad) bad = rename(tmp, path) != 0;
  if (bad) remove(tmp);
  free(tmp);
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------- options */

uint64_t bn_mesh_digest(const bn_inputs *in) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < in->n; i++) {
    const char *parts[2] = {in->v[i].path, in->v[i].category};
    for (int k = 0; k < 2; k++) {
      for (const unsigned char *p = (const unsigned char *)parts[k]; *p; p++) h = (h ^ *p) * 0x100000001b3ull;
      h = (h ^ 0xffu) * 0x100000001b3ull; /* a separator no path holds */
    }
  }
  return h;
}

/* Records the full list's size, digest and positions, then keeps only shard K of N
 * (every input when not sharded). */
static int take_shard(mesh_run *m) {
  m->total = m->inputs.n;
  m->digest = bn_mesh_digest(&m->inputs);
  m->index = malloc((m->inputs.n ? m->inputs.n : 1) * sizeof *m->index);
  if (!m->index) return bn_fail(4, "out of memory");
  size_t k = 0;
  for (size_t i = 0; i < m->inputs.n; i++) {
    if (m->shard_n && i % m->shard_n != m->shard_k - 1) {
      free(m->inputs.v[i].path);
      free(m->inputs.v[i].category);
      continue;
    }
    m->inputs.v[k] = m->inputs.v[i];
    m->index[k++] = i;
  }
  m->inputs.n = k;
  return 0;
}

/* The cdt3 systems, in the order they run and are reported; --algos names
 * them without "cdt3-". */
static const sysdef cdt3_systems[] = {{"cdt3-new", "new", NULL},
                                      {"cdt3-classic", "classic", NULL},
                                      {"cdt3-new-nomerge", "new", "--no-merge"},
                                      {"cdt3-classic-nomerge", "classic", "--no-merge"}};
enum { NCDT3 = sizeof cdt3_systems / sizeof cdt3_systems[0] };

static int parse_algos(const char *s, mesh_run *m) {
  int use[NCDT3] = {0};
  if (!s) return 1;
  while (*s) {
    const char *e = strchr(s, ',');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    int k = 0;
    while (k < NCDT3 && (strlen(cdt3_systems[k].name) != n + 5 || strncmp(cdt3_systems[k].name + 5, s, n))) k++;
    if (k == NCDT3) return 1;
    use[k] = 1;
    s += n + (e ? 1 : 0);
  }
  m->nsys = 0;
  for (int k = 0; k < NCDT3; k++)
    if (use[k]) m->sys[m->nsys++] = cdt3_systems[k];
  return m->nsys ? 0 : 1;
}

static int parse_opts(int argc, char **argv, mesh_run *m, int *use_tetgen, const char **work,
                      const char **cdt3, const char **verify, const char **tetgen) {
  m->timeout = 60;
  m->progress_fd = 2;
  m->threads = 1;
  m->repeat = 1;
  m->verify_jobs = bn_ncpu();
  m->verify_threads = 0;
  m->sys[0] = cdt3_systems[0];
  m->sys[1] = cdt3_systems[1];
  m->nsys = 2;
  *use_tetgen = 1;
  char err[512];
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(usage, stdout);
      return -1;
    } else if (!strcmp(a, "--manifest")) {
      if (!v) return bn_fail(2, "--manifest needs a file");
      if (bn_inputs_read_manifest(&m->inputs, v, err, sizeof err)) return bn_fail(2, "%s", err);
      i++;
    } else if (!strcmp(a, "--inputs")) {
      int n = 0;
      while (i + 1 < argc && strncmp(argv[i + 1], "--", 2)) {
        if (bn_inputs_add(&m->inputs, argv[++i], NULL)) return bn_fail(4, "out of memory");
        n++;
      }
      if (!n) return bn_fail(2, "--inputs needs at least one file");
    } else if (!strcmp(a, "--algos")) {
      if (parse_algos(v, m))
        return bn_fail(2, "--algos takes a list of new, classic, new-nomerge, classic-nomerge");
      i++;
    } else if (!strcmp(a, "--vs")) {
      if (v && !strcmp(v, "tetgen"))
        *use_tetgen = 1;
      else if (v && !strcmp(v, "none"))
        *use_tetgen = 0;
      else
        return bn_fail(2, "--vs takes tetgen or none");
      i++;
    } else if (!strcmp(a, "--timeout")) {
      if (bn_parse_double(v, &m->timeout) || m->timeout <= 0)
        return bn_fail(2, "--timeout takes a number of seconds > 0");
      i++;
    } else if (!strcmp(a, "--json")) {
      if (!v) return bn_fail(2, "--json needs a file name");
      m->json = v, i++;
    } else if (!strcmp(a, "--work")) {
      if (!v) return bn_fail(2, "--work needs a folder");
      *work = v, i++;
    } else if (!strcmp(a, "--threads") || !strcmp(a, "--verify-jobs") || !strcmp(a, "--verify-threads")) {
      uint64_t t;
      if (bn_parse_u64(v, &t) || t < 1 || t > 64) return bn_fail(2, "%s takes an integer from 1 to 64", a);
      int *dst = a[2] == 't' ? &m->threads : a[9] == 'j' ? &m->verify_jobs : &m->verify_threads;
      *dst = (int)t, i++;
    } else if (!strcmp(a, "--repeat")) {
      uint64_t n;
      if (bn_parse_u64(v, &n) || n < 1 || n > BN_MESH_MAXREP)
        return bn_fail(2, "--repeat takes an integer from 1 to %d", BN_MESH_MAXREP);
      m->repeat = (int)n, i++;
    } else if (!strcmp(a, "--progress-fd")) {
      uint64_t fd;
      if (bn_parse_u64(v, &fd) || fd > 1024) return bn_fail(2, "--progress-fd takes a file descriptor");
      m->progress_fd = (int)fd, i++;
    } else if (!strcmp(a, "--shard")) {
      unsigned k, n;
      char end;
      if (!v || sscanf(v, "%u/%u%c", &k, &n, &end) != 2 || n < 1 || k < 1 || k > n)
        return bn_fail(2, "--shard takes K/N with 1 <= K <= N");
      m->shard_k = k, m->shard_n = n, i++;
    } else if (!strcmp(a, "--jsonl")) {
      if (!v) return bn_fail(2, "--jsonl needs a file name");
      m->jsonl = v, i++;
    } else if (!strcmp(a, "--cdt3") || !strcmp(a, "--verify") || !strcmp(a, "--tetgen")) {
      if (!v) return bn_fail(2, "%s needs a program", a);
      *(a[2] == 'c' ? cdt3 : a[2] == 'v' ? verify : tetgen) = v;
      i++;
    } else {
      return bn_fail(2, "unknown option '%s' (see cdt3-bench mesh --help)", a);
    }
  }
  if (!m->inputs.n) return bn_fail(2, "no inputs: give --manifest FILE or --inputs FILES...");
  if (*use_tetgen) m->sys[m->nsys++] = (sysdef){"tetgen", NULL, NULL};
  return take_shard(m);
}

/* Finds the programs; cdt3 is required, cdt3-verify and tetgen optional. */
static int find_programs(mesh_run *m, int use_tetgen, const char *cdt3, const char *verify,
                         const char *tetgen) {
  char *self = bn_self_dir(NULL);
  m->cdt3 = cdt3 ? which(cdt3) : self ? bn_join(self, "cdt3") : NULL;
  if (m->cdt3 && !bn_is_executable(m->cdt3)) {
    free(m->cdt3);
    m->cdt3 = NULL;
  }
  if (verify) {
    m->verify = which(verify);
    if (!m->verify) fprintf(stderr, "cdt3-bench: %s: not an executable; outputs unverified\n", verify);
  } else if (self) {
    m->verify = bn_join(self, "cdt3-verify");
    if (m->verify && !bn_is_executable(m->verify)) {
      free(m->verify);
      m->verify = NULL;
    }
  }
  free(self);
  if (use_tetgen) m->tetgen = which(tetgen ? tetgen : "tetgen");
  m->stdbuf = which("stdbuf");
  if (!m->cdt3) return bn_fail(2, "cannot find the cdt3 program (give --cdt3 PATH)");
  if (use_tetgen && !m->tetgen)
    fprintf(stderr, "cdt3-bench: tetgen not found: its runs are marked failed\n");
  return 0;
}

/* ------------------------------------------------------------- JSON lines */

static void jsonl_header(const mesh_run *m, FILE *f) {
  bn_jw w;
  bn_jw_init_oneline(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_str(&w, "format", BN_SHARD_FORMAT);
  bn_jw_u64(&w, "shard_k", m->shard_n ? m->shard_k : 1);
  bn_jw_u64(&w, "shard_n", m->shard_n ? m->shard_n : 1);
  bn_jw_u64(&w, "inputs_total", m->total);
  char dg[24];
  snprintf(dg, sizeof dg, "%016llx", (unsigned long long)m->digest);
  bn_jw_str(&w, "inputs_digest", dg);
  bn_jw_arr(&w, "systems");
  for (int s = 0; s < m->nsys; s++) bn_jw_str(&w, NULL, m->sys[s].name);
  bn_jw_end(&w);
  bn_jw_num(&w, "timeout_s", m->timeout);
  bn_jw_str(&w, "cdt3", m->cdt3);
  bn_jw_str(&w, "verifier", m->verify);
  bn_jw_u64(&w, "cdt3_threads", (uint64_t)m->threads);
  bn_jw_u64(&w, "repeat", (uint64_t)m->repeat);
  bn_jw_u64(&w, "verify_jobs", (uint64_t)m->verify_jobs);
  if (m->verify_threads) bn_jw_u64(&w, "verify_threads", (uint64_t)m->verify_threads);
  bn_jw_str(&w, "tetgen", m->tetgen);
  bn_jw_str(&w, "tetgen_switches", "-pO0");
  bn_jw_num(&w, "loadavg_start", m->load_start);
  bn_jw_end(&w);
}

static void jsonl_input(const mesh_run *m, FILE *f, size_t i) {
  bn_jw w;
  bn_jw_init_oneline(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_u64(&w, "index", m->index[i]);
  bn_mesh_json_input(&w, "input", m, i);
  bn_jw_end(&w);
  fflush(f);
}

static int jsonl_finish(const mesh_run *m, FILE *f, const char *tmp) {
  bn_jw w;
  bn_jw_init_oneline(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_bool(&w, "end", 1);
  bn_jw_u64(&w, "inputs", m->inputs.n);
  bn_jw_num(&w, "loadavg_end", m->load_end);
  bn_jw_end(&w);
  int bad = ferror(f) != 0;
  bad |= fclose(f) != 0;
  if (!bad) bad = rename(tmp, m->jsonl) != 0;
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------- main */

/* Every input through every system, each timed run alone; then the outputs
 * of that input verified, up to verify_jobs at once (no verification ever
 * runs beside a timed run). */
static void run_all(mesh_run *m, FILE *jf) {
  bn_bar bar;
  bn_bar_init(&bar, m->progress_fd, m->inputs.n * (size_t)m->nsys);
  for (size_t i = 0; i < m->inputs.n; i++) {
    const bn_input *in = &m->inputs.v[i];
    char sub[64];
    snprintf(sub, sizeof sub, "%04zu", i);
    char *idir = bn_join(m->work, sub);
    if (idir) bn_mkdir(idir);
    char *dirs[BN_MESH_MAXSYS] = {NULL}, *prefixes[BN_MESH_MAXSYS] = {NULL};
    double walls[BN_MESH_MAXSYS][BN_MESH_MAXREP], owns[BN_MESH_MAXSYS][BN_MESH_MAXREP];
    int nrun[BN_MESH_MAXSYS] = {0}, done[BN_MESH_MAXSYS] = {0};
    for (int rep = 0; rep < m->repeat; rep++)
      for (int s = 0; s < m->nsys; s++) {
        run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
        if (done[s]) continue;
        uint64_t peak = rep ? r->peak_rss : 0;
        memset(r, 0, sizeof *r);
        r->status = "failed";
        r->verified = "-";
        r->exit_code = -1;
        r->internal_s = -1;
        if (!dirs[s]) dirs[s] = idir ? bn_join(idir, m->sys[s].name) : NULL;
        char *dir = dirs[s];
        char what[160];
        snprintf(what, sizeof what, "%s %s", bn_basename(in->path), m->sys[s].name);
        bn_bar_show(&bar, i * (size_t)m->nsys + (size_t)s, what);
        free(prefixes[s]);
        prefixes[s] = NULL;
        if (!dir || bn_mkdir(dir)) {
          snprintf(r->msg, sizeof r->msg, "bench: cannot create a scratch folder");
        } else if (!bn_is_file(in->path)) {
          snprintf(r->msg, sizeof r->msg, "%s: no such input file", in->path);
        } else if (m->sys[s].algo) {
          run_cdt3(m, in, &m->sys[s], dir, r, &prefixes[s]);
        } else if (!m->tetgen) {
          snprintf(r->msg, sizeof r->msg, "tetgen not found");
        } else {
          run_tetgen(m, in, dir, r, &prefixes[s]);
        }
        if (strcmp(r->status, "ok")) {
          done[s] = 1; /* this run is the record */
          continue;
        }
        if (r->peak_rss < peak) r->peak_rss = peak;
        walls[s][nrun[s]] = r->wall_s, owns[s][nrun[s]] = r->internal_s, nrun[s]++;
        if (rep == m->repeat - 1) {
          r->wall_s = bn_median(walls[s], (size_t)nrun[s]);
          if (r->internal_s >= 0) r->internal_s = bn_median(owns[s], (size_t)nrun[s]);
        }
      }
    int nout = 0;
    for (int s = 0; s < m->nsys; s++) nout += prefixes[s] != NULL;
    int jobs = nout < m->verify_jobs ? nout : m->verify_jobs;
    int vthreads = m->verify_threads ? m->verify_threads
                                     : bn_ncpu() / (jobs > 0 ? jobs : 1); /* the processors, shared */
    vjob vj[BN_MESH_MAXSYS];
    bn_proc_job pj[BN_MESH_MAXSYS];
    int nv = 0;
    for (int s = 0; s < m->nsys; s++) {
      run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
      if (!prefixes[s]) continue;
      if (!m->verify) {
        r->verified = "unverified";
        continue;
      }
      if (verify_prepare(m, in, prefixes[s], dirs[s], m->sys[s].algo != NULL,
                         vthreads < 1 ? 1 : vthreads, r, &vj[nv])) {
        vjob_free(&vj[nv]);
        continue;
      }
      pj[nv] = (bn_proc_job){vj[nv].argv, NULL, vj[nv].out, vj[nv].err, {0}};
      nv++;
    }
    if (nv) {
      bn_bar_show(&bar, (i + 1) * (size_t)m->nsys - 1, "verifying");
      bn_proc_run_many(pj, (size_t)nv, m->verify_jobs, m->timeout);
    }
    for (int k = 0; k < nv; k++) {
      verify_result(&vj[k], &pj[k].r);
      vjob_free(&vj[k]);
    }
    bn_bar_clear(&bar);
    for (int s = 0; s < m->nsys; s++) {
      const run_rec *r = &m->rec[i * (size_t)m->nsys + (size_t)s];
      fprintf(stderr, "  %s %s: %s %.3f s%s%s\n", bn_basename(in->path), m->sys[s].name,
              r->status, r->wall_s, r->msg[0] ? ": " : "", r->msg);
      free(prefixes[s]);
      free(dirs[s]);
    }
    if (idir && !m->keep) bn_rmtree(idir);
    free(idir);
    if (jf) jsonl_input(m, jf, i);
  }
  bn_bar_end(&bar);
}

int bn_mesh_main(int argc, char **argv) {
  mesh_run m;
  memset(&m, 0, sizeof m);
  int use_tetgen;
  const char *work = NULL, *cdt3 = NULL, *verify = NULL, *tetgen = NULL;
  int rc = parse_opts(argc, argv, &m, &use_tetgen, &work, &cdt3, &verify, &tetgen);
  if (rc) {
    bn_inputs_free(&m.inputs);
    return rc < 0 ? 0 : rc;
  }
  rc = find_programs(&m, use_tetgen, cdt3, verify, tetgen);
  if (!rc) {
    m.keep = work != NULL;
    m.work = work ? (bn_mkdir(work) ? NULL : strdup(work)) : bn_mkdtemp("cdt3-bench-");
    m.rec = calloc(m.inputs.n ? m.inputs.n * (size_t)m.nsys : 1, sizeof *m.rec);
    if (!m.work) rc = bn_fail(5, "cannot create the scratch folder");
    else if (!m.rec) rc = bn_fail(4, "out of memory");
  }
  char *jtmp = NULL;
  FILE *jf = NULL;
  if (!rc && m.jsonl) {
    size_t n = strlen(m.jsonl) + 5;
    jtmp = malloc(n);
    if (jtmp) snprintf(jtmp, n, "%s.tmp", m.jsonl);
    jf = jtmp ? fopen(jtmp, "w") : NULL;
    if (!jf) rc = bn_fail(3, "%s: cannot write the JSON lines file", m.jsonl);
  }
  if (!rc) {
    m.load_start = bn_loadavg();
    if (jf) jsonl_header(&m, jf);
    run_all(&m, jf);
    m.load_end = bn_loadavg();
    bn_mesh_print(&m);
    if (m.json && bn_mesh_write_json(&m, m.json)) rc = bn_fail(3, "%s: cannot write the JSON file", m.json);
    if (jf && jsonl_finish(&m, jf, jtmp)) rc = bn_fail(3, "%s: cannot write the JSON lines file", m.jsonl);
    jf = NULL;
    if (!m.keep) bn_rmtree(m.work);
  }
  if (jf) {
    fclose(jf);
    remove(jtmp);
  }
  free(jtmp);
  free(m.index);
  free(m.rec);
  free(m.work);
  free(m.cdt3);
  free(m.verify);
  free(m.tetgen);
  free(m.stdbuf);
  bn_inputs_free(&m.inputs);
  return rc;
}
