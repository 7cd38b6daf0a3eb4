/* bn_dt.c -- `cdt3-bench dt`: Delaunay tetrahedralization of generated points
 * by cdt3 (public API, a points-only PLC), CGAL and TetGen in one process run.
 * Every measurement runs in its own forked child (own clock around the call,
 * own peak RSS); systems alternate repetition by repetition, in a rotating order
 * so that none always runs first. */
#define _POSIX_C_SOURCE 200809L
#include "bn_child.h"
#include "bn_bar.h"
#include "bn_cli.h"
#include "bn_jsonw.h"
#include "bn_points.h"
#include "bn_stats.h"
#include "bn_tetset.h"
#include "peers/bn_peers.h"

#include "cdt3.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3-bench dt --points N [options]\n"
    "Delaunay tetrahedralization of N generated points by cdt3 and its peers, each\n"
    "measurement in a forked child (its own wall clock around the call, its own peak\n"
    "RSS), systems alternating repetition by repetition.\n"
    "\n"
    "  --points N          number of points (required, >= 1)\n"
    "  --dist D            uniform (unit cube, default), sphere (on the unit sphere),\n"
    "                      grid (integer grid, degenerate), clustered (20 clusters)\n"
    "  --vs LIST           peers, comma-separated: cgal, tetgen (default cgal,tetgen;\n"
    "                      'none' for cdt3 alone)\n"
    "  --repeat R          repetitions per system (default 3); median, min, max reported\n"
    "  --seed S            seed of the point generator (default 1)\n"
    "  --threads N         threads cdt3 may use (default 1; its result does not depend\n"
    "                      on N); CGAL and TetGen always run on one thread\n"
    "  --check             also compare the tetrahedra of cdt3 and CGAL (and TetGen and\n"
    "                      CGAL) as sets of sorted vertex quadruples\n"
    "  --json FILE         write the results as JSON\n"
    "  --timeout S         kill a measurement after S seconds (default 900); its system\n"
    "                      is then reported as 'timeout' and not run again\n"
    "  --progress-fd N     draw the progress bar (runs done, time left) on file\n"
    "                      descriptor N (default 2, stderr); only when it is a terminal\n"
    "\n"
    "exit codes: 0 the bench ran (failed systems are reported, not fatal), 1 --check\n"
    "            found different tetrahedra or could not compare, 2 usage, 3 the JSON\n"
    "            file could not be written\n";

enum { SYS_CDT3, SYS_CGAL, SYS_TETGEN, NSYS };
static const char *const sys_name[NSYS] = {"cdt3", "cgal", "tetgen"};

typedef struct job_arg {
  const double *xyz;
  size_t n;
  int sys, other; /* the check job compares sys with other */
  int threads;    /* cdt3's */
} job_arg;

/* What one system did over all repetitions. */
typedef struct sys_row {
  int used;
  const char *state; /* "ok", "failed", "crash", "timeout", "unavailable" */
  char msg[256];
  double *times, *phase;
  size_t nt;
  uint64_t tets, maxrss, acc_peak, acc_base;
} sys_row;

/* ------------------------------------------------------------------ jobs */

static void job_null(void *arg, bn_result *r) {
  (void)arg;
  r->ok = 1;
}

/* Runs cdt3 on the points; on success leaves the mesh in *mesh_out (when
 * given) and the context in *ctx_out so the caller can read the tets. */
static void run_cdt3(const job_arg *a, bn_result *r, cdt3_ctx **ctx_out, cdt3_mesh **mesh_out) {
  *ctx_out = NULL;
  *mesh_out = NULL;
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  if (!ctx) {
    snprintf(r->msg, sizeof r->msg, "cdt3: cannot create a context");
    return;
  }
  cdt3_plc *plc = NULL;
  cdt3_status st = cdt3_plc_new(ctx, &plc);
  for (size_t i = 0; !st && i < a->n; i++) st = cdt3_plc_add_point(plc, a->xyz + 3 * i, 0, NULL);
  if (st) {
    snprintf(r->msg, sizeof r->msg, "cdt3: building the PLC: %s", cdt3_ctx_error(ctx));
    cdt3_plc_free(plc);
    cdt3_ctx_free(ctx);
    return;
  }
  cdt3_options opt;
  cdt3_options_default(&opt);
  opt.threads = a->threads;
  cdt3_stats stats;
  cdt3_mesh *mesh = NULL;
  cdt3_ctx_reset_peak(ctx);
  r->accounted_base = cdt3_ctx_bytes(ctx);
  double t0 = cdt3_seconds();
  st = cdt3_tetrahedralize(ctx, plc, &opt, &mesh, &stats);
  r->secs = cdt3_seconds() - t0;
  r->accounted_peak = cdt3_ctx_peak_bytes(ctx);
  r->phase_secs = stats.time_delaunay;
  cdt3_plc_free(plc);
  if (st) {
    snprintf(r->msg, sizeof r->msg, "cdt3: status %d: %s", (int)st, cdt3_ctx_error(ctx));
    cdt3_mesh_free(mesh);
    cdt3_ctx_free(ctx);
    return;
  }
  r->tets = cdt3_mesh_ntets(mesh);
  r->ok = 1;
  *ctx_out = ctx;
  *mesh_out = mesh;
}

static void job_cdt3(void *arg, bn_result *r) {
  cdt3_ctx *ctx;
  cdt3_mesh *mesh;
  run_cdt3(arg, r, &ctx, &mesh);
  cdt3_mesh_free(mesh);
  if (ctx) cdt3_ctx_free(ctx);
}

static void job_peer(const job_arg *a, bn_result *r) {
  bn_peer_run pr;
  int rc = a->sys == SYS_CGAL ? bn_cgal_dt(a->xyz, a->n, 0, &pr) : bn_tetgen_dt(a->xyz, a->n, 0, &pr);
  free(pr.verts);
  r->secs = pr.secs;
  r->tets = pr.tets;
  if (rc)
    snprintf(r->msg, sizeof r->msg, "%s", pr.msg);
  else
    r->ok = 1;
}

static void job_cgal(void *arg, bn_result *r) { job_peer(arg, r); }
static void job_tetgen(void *arg, bn_result *r) { job_peer(arg, r); }

/* The tets of system sys as a malloc'd canonical list, or NULL with r->msg. */
static uint32_t *tets_of(const job_arg *a, int sys, bn_result *r, uint64_t *n) {
  uint32_t *v = NULL;
  *n = 0;
  if (sys == SYS_CDT3) {
    cdt3_ctx *ctx;
    cdt3_mesh *mesh;
    bn_result tmp;
    memset(&tmp, 0, sizeof tmp);
    run_cdt3(a, &tmp, &ctx, &mesh);
    if (!tmp.ok) {
      snprintf(r->msg, sizeof r->msg, "%s", tmp.msg);
      return NULL;
    }
    *n = cdt3_mesh_ntets(mesh);
    v = malloc((*n ? *n : 1) * 4 * sizeof *v);
    if (v) memcpy(v, cdt3_mesh_tets(mesh), *n * 4 * sizeof *v);
    cdt3_mesh_free(mesh);
    cdt3_ctx_free(ctx);
  } else {
    bn_peer_run pr;
    int rc = sys == SYS_CGAL ? bn_cgal_dt(a->xyz, a->n, 1, &pr) : bn_tetgen_dt(a->xyz, a->n, 1, &pr);
    if (rc) {
      snprintf(r->msg, sizeof r->msg, "%s", pr.msg);
      return NULL;
    }
    *n = pr.tets;
    v = pr.verts;
  }
  if (!v) {
    snprintf(r->msg, sizeof r->msg, "%s: out of memory for the tet list", sys_name[sys]);
    return NULL;
  }
  bn_tets_canon(v, *n);
  return v;
}

/* aux: [0] tets of sys, [1] tets of other, [2] only in sys, [3] only in other,
 * [4] duplicates in sys, [5] duplicates in other. */
static void job_check(void *arg, bn_result *r) {
  const job_arg *a = arg;
  uint64_t na, nb;
  uint32_t *va = tets_of(a, a->sys, r, &na);
  if (!va) return;
  uint32_t *vb = tets_of(a, a->other, r, &nb);
  if (!vb) {
    free(va);
    return;
  }
  bn_tetdiff d;
  bn_tets_compare(va, na, vb, nb, &d);
  free(va);
  free(vb);
  r->aux[0] = na, r->aux[1] = nb, r->aux[2] = d.only_a, r->aux[3] = d.only_b;
  r->aux[4] = d.dup_a, r->aux[5] = d.dup_b;
  r->ok = 1;
}

/* ------------------------------------------------------------------ options */

typedef struct dt_opts {
  uint64_t n, seed, repeat, threads;
  bn_dist dist;
  int use[NSYS];
  int check;
  double timeout;
  const char *json;
  int progress_fd; /* the progress bar's terminal (bn_bar) */
} dt_opts;

static int parse_vs(const char *s, int use[NSYS]) {
  use[SYS_CGAL] = use[SYS_TETGEN] = 0;
  if (!s) return 1;
  if (!strcmp(s, "none")) return 0;
  while (*s) {
    const char *e = strchr(s, ',');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    if (n == 4 && !strncmp(s, "cgal", 4))
      use[SYS_CGAL] = 1;
    else if (n == 6 && !strncmp(s, "tetgen", 6))
      use[SYS_TETGEN] = 1;
    else
      return 1;
    s += n + (e ? 1 : 0);
  }
  return 0;
}

static int parse_opts(int argc, char **argv, dt_opts *o) {
  memset(o, 0, sizeof *o);
  o->seed = 1;
  o->repeat = 3;
  o->threads = 1;
  o->timeout = 900;
  o->progress_fd = 2;
  o->dist = BN_DIST_UNIFORM;
  o->use[SYS_CDT3] = o->use[SYS_CGAL] = o->use[SYS_TETGEN] = 1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(usage, stdout);
      return -1;
    } else if (!strcmp(a, "--points")) {
      if (bn_parse_u64(v, &o->n) || o->n < 1 || o->n > 0x7fffffffu)
        return bn_fail(2, "--points takes an integer from 1 to 2147483647");
      i++;
    } else if (!strcmp(a, "--dist")) {
      if (bn_dist_parse(v, &o->dist))
        return bn_fail(2, "--dist takes uniform, sphere, grid or clustered");
      i++;
    } else if (!strcmp(a, "--vs")) {
      if (parse_vs(v, o->use)) return bn_fail(2, "--vs takes a list of cgal, tetgen (or none)");
      i++;
    } else if (!strcmp(a, "--repeat")) {
      if (bn_parse_u64(v, &o->repeat) || o->repeat < 1 || o->repeat > 1000)
        return bn_fail(2, "--repeat takes an integer from 1 to 1000");
      i++;
    } else if (!strcmp(a, "--seed")) {
      if (bn_parse_u64(v, &o->seed)) return bn_fail(2, "--seed takes an integer >= 0");
      i++;
    } else if (!strcmp(a, "--threads")) {
      if (bn_parse_u64(v, &o->threads) || o->threads < 1 || o->threads > 256)
        return bn_fail(2, "--threads takes an integer from 1 to 256");
      i++;
    } else if (!strcmp(a, "--check")) {
      o->check = 1;
    } else if (!strcmp(a, "--json")) {
      if (!v) return bn_fail(2, "--json needs a file name");
      o->json = v, i++;
    } else if (!strcmp(a, "--progress-fd")) {
      uint64_t fd;
      if (bn_parse_u64(v, &fd) || fd > 1024) return bn_fail(2, "--progress-fd takes a file descriptor");
      o->progress_fd = (int)fd, i++;
    } else if (!strcmp(a, "--timeout")) {
      if (bn_parse_double(v, &o->timeout) || o->timeout <= 0)
        return bn_fail(2, "--timeout takes a number of seconds > 0");
      i++;
    } else {
      return bn_fail(2, "unknown option '%s' (see cdt3-bench dt --help)", a);
    }
  }
  if (!o->n) return bn_fail(2, "--points N is required (see cdt3-bench dt --help)");
  return 0;
}

/* ------------------------------------------------------------------ report */

typedef struct check_res {
  int done;       /* compared */
  int identical;
  char msg[256];  /* why not compared */
  uint64_t aux[6];
} check_res;

typedef struct dt_report {
  const dt_opts *o;
  double load_start, load_end; /* 1-minute load averages around the measurements */
  uint64_t base_rss;
  sys_row row[NSYS];
  int nchecks;
  int check_pair[2][2];
  check_res check[2];
} dt_report;

static double row_median(const sys_row *r) {
  double *tmp = malloc((r->nt ? r->nt : 1) * sizeof *tmp);
  if (!tmp) return NAN;
  memcpy(tmp, r->times, r->nt * sizeof *tmp);
  double m = bn_median(tmp, r->nt);
  free(tmp);
  return m;
}

static int row_ok(const sys_row *r) { return r->used && !strcmp(r->state, "ok") && r->nt > 0; }

static double bytes_per_tet(uint64_t bytes, uint64_t base, uint64_t tets) {
  if (!tets) return NAN;
  return bytes > base ? (double)(bytes - base) / (double)tets : 0.0;
}

static void print_report(const dt_report *rp) {
  const dt_opts *o = rp->o;
  printf("cdt3-bench dt: %llu %s points (seed %llu), %llu repetition%s per system, alternating; "
         "cdt3 on %llu thread%s\n",
         (unsigned long long)o->n, bn_dist_name(o->dist), (unsigned long long)o->seed,
         (unsigned long long)o->repeat, o->repeat == 1 ? "" : "s", (unsigned long long)o->threads,
         o->threads == 1 ? "" : "s");
  printf("baseline: a child that does nothing peaks at %.1f MB RSS (subtracted for bytes/tet); "
         "load average %.2f before, %.2f after\n\n",
         (double)rp->base_rss / 1e6, rp->load_start, rp->load_end);
  printf("%-7s %-11s %9s %9s %9s %9s %10s %9s %9s %9s\n", "system", "status", "median_s",
         "min_s", "max_s", "Mpts/s", "tets", "peak_MB", "B/tet", "cdt3/it");
  double cm = row_ok(&rp->row[SYS_CDT3]) ? row_median(&rp->row[SYS_CDT3]) : NAN;
  for (int s = 0; s < NSYS; s++) {
    const sys_row *r = &rp->row[s];
    if (!r->used) continue;
    if (!row_ok(r)) {
      printf("%-7s %-11s %s\n", sys_name[s], r->state, r->msg);
      continue;
    }
    double m = row_median(r);
    printf("%-7s %-11s %9.3f %9.3f %9.3f %9.3f %10llu %9.1f %9.1f ", sys_name[s], r->state, m,
           bn_min(r->times, r->nt), bn_max(r->times, r->nt), (double)o->n / m / 1e6,
           (unsigned long long)r->tets, (double)r->maxrss / 1e6,
           bytes_per_tet(r->maxrss, rp->base_rss, r->tets));
    if (s != SYS_CDT3 && isfinite(cm))
      printf("%9.3f\n", cm / m);
    else
      printf("%9s\n", "-");
  }
  const sys_row *c = &rp->row[SYS_CDT3];
  if (row_ok(c)) {
    double *tmp = malloc(c->nt * sizeof *tmp);
    double pm = NAN;
    if (tmp) {
      memcpy(tmp, c->phase, c->nt * sizeof *tmp);
      pm = bn_median(tmp, c->nt);
      free(tmp);
    }
    printf("\ncdt3 own accounting: peak %llu bytes during the call, %.1f bytes/tet over the "
           "input PLC; its Delaunay phase (time_delaunay) median %.3f s\n",
           (unsigned long long)c->acc_peak, bytes_per_tet(c->acc_peak, c->acc_base, c->tets), pm);
  }
  for (int k = 0; k < rp->nchecks; k++) {
    const check_res *ck = &rp->check[k];
    const char *a = sys_name[rp->check_pair[k][0]], *b = sys_name[rp->check_pair[k][1]];
    if (!ck->done)
      printf("check %s vs %s: not compared: %s\n", a, b, ck->msg);
    else if (ck->identical)
      printf("check %s vs %s: identical (%llu tetrahedra)\n", a, b, (unsigned long long)ck->aux[0]);
    else
      printf("check %s vs %s: DIFFERENT: %llu vs %llu tets, %llu only in %s, %llu only in %s, "
             "%llu/%llu duplicates\n",
             a, b, (unsigned long long)ck->aux[0], (unsigned long long)ck->aux[1],
             (unsigned long long)ck->aux[2], a, (unsigned long long)ck->aux[3], b,
             (unsigned long long)ck->aux[4], (unsigned long long)ck->aux[5]);
  }
}

static void write_json_body(const dt_report *rp, FILE *f) {
  const dt_opts *o = rp->o;
  bn_jw w;
  bn_jw_init(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_u64(&w, "points", o->n);
  bn_jw_str(&w, "dist", bn_dist_name(o->dist));
  bn_jw_u64(&w, "seed", o->seed);
  bn_jw_u64(&w, "repeat", o->repeat);
  bn_jw_u64(&w, "cdt3_threads", o->threads);
  bn_jw_u64(&w, "rss_base_bytes", rp->base_rss);
  bn_jw_num(&w, "loadavg_start", rp->load_start);
  bn_jw_num(&w, "loadavg_end", rp->load_end);
  bn_jw_obj(&w, "versions");
  bn_jw_str(&w, "cdt3", CDT3_VERSION_STRING);
  bn_jw_str(&w, "cgal", bn_peers_built() ? bn_cgal_version() : NULL);
  bn_jw_str(&w, "tetgen_switches", "QzNF");
  bn_jw_end(&w);
  double cm = row_ok(&rp->row[SYS_CDT3]) ? row_median(&rp->row[SYS_CDT3]) : NAN;
  double med[NSYS];
  bn_jw_arr(&w, "systems");
  for (int s = 0; s < NSYS; s++) {
    const sys_row *r = &rp->row[s];
    med[s] = NAN;
    if (!r->used) continue;
    int ok = row_ok(r);
    bn_jw_obj(&w, NULL);
    bn_jw_str(&w, "name", sys_name[s]);
    bn_jw_str(&w, "status", r->state);
    bn_jw_str(&w, "message", r->msg);
    if (ok) med[s] = row_median(r);
    bn_jw_num(&w, "median_s", med[s]);
    bn_jw_num(&w, "min_s", ok ? bn_min(r->times, r->nt) : NAN);
    bn_jw_num(&w, "max_s", ok ? bn_max(r->times, r->nt) : NAN);
    bn_jw_arr(&w, "times_s");
    for (size_t i = 0; i < r->nt; i++) bn_jw_num(&w, NULL, r->times[i]);
    bn_jw_end(&w);
    bn_jw_num(&w, "points_per_s", ok ? (double)o->n / med[s] : NAN);
    if (ok)
      bn_jw_u64(&w, "tets", r->tets);
    else
      bn_jw_null(&w, "tets");
    if (r->maxrss)
      bn_jw_u64(&w, "peak_bytes", r->maxrss);
    else
      bn_jw_null(&w, "peak_bytes");
    bn_jw_num(&w, "bytes_per_tet", ok ? bytes_per_tet(r->maxrss, rp->base_rss, r->tets) : NAN);
    if (s == SYS_CDT3) {
      double pm = NAN;
      if (ok) {
        double *tmp = malloc(r->nt * sizeof *tmp);
        if (tmp) {
          memcpy(tmp, r->phase, r->nt * sizeof *tmp);
          pm = bn_median(tmp, r->nt);
          free(tmp);
        }
      }
      bn_jw_num(&w, "delaunay_median_s", pm);
      bn_jw_num(&w, "accounted_peak_bytes", ok ? (double)r->acc_peak : NAN);
      bn_jw_num(&w, "accounted_input_bytes", ok ? (double)r->acc_base : NAN);
      bn_jw_num(&w, "accounted_bytes_per_tet",
                ok ? bytes_per_tet(r->acc_peak, r->acc_base, r->tets) : NAN);
    }
    bn_jw_end(&w);
  }
  bn_jw_end(&w);
  bn_jw_obj(&w, "ratio");
  for (int s = 1; s < NSYS; s++)
    if (rp->row[s].used) bn_jw_num(&w, sys_name[s], cm / med[s]);
  bn_jw_end(&w);
  bn_jw_arr(&w, "checks");
  for (int k = 0; k < rp->nchecks; k++) {
    const check_res *ck = &rp->check[k];
    bn_jw_obj(&w, NULL);
    bn_jw_str(&w, "a", sys_name[rp->check_pair[k][0]]);
    bn_jw_str(&w, "b", sys_name[rp->check_pair[k][1]]);
    bn_jw_str(&w, "result", !ck->done ? "not_compared" : ck->identical ? "identical" : "different");
    bn_jw_str(&w, "message", ck->msg);
    if (ck->done) {
      bn_jw_u64(&w, "tets_a", ck->aux[0]);
      bn_jw_u64(&w, "tets_b", ck->aux[1]);
      bn_jw_u64(&w, "only_a", ck->aux[2]);
      bn_jw_u64(&w, "only_b", ck->aux[3]);
      bn_jw_u64(&w, "duplicates_a", ck->aux[4]);
      bn_jw_u64(&w, "duplicates_b", ck->aux[5]);
    }
    bn_jw_end(&w);
  }
  bn_jw_end(&w);
  bn_jw_end(&w);
}

/* Written to PATH.tmp and renamed, so a reader never sees half a file. */
static int write_json(const dt_report *rp, const char *path) {
  size_t n = strlen(path) + 5;
  char *tmp = malloc(n);
  if (!tmp) return -1;
  snprintf(tmp, n, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) {
    free(tmp);
    return -1;
  }
  write_json_body(rp, f);
  int bad = ferror(f) != 0;
  bad |= fclose(f) != 0;
  if (!bad) bad = rename(tmp, path) != 0;
  if (bad) remove(tmp);
  free(tmp);
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------------ main */

static void measure(dt_report *rp, int s, const job_arg *base, uint64_t rep, bn_bar *bar) {
  static const bn_job_fn jobs[NSYS] = {job_cdt3, job_cgal, job_tetgen};
  sys_row *r = &rp->row[s];
  job_arg a = *base;
  a.sys = s;
  bn_result res;
  uint64_t rss;
  int how = bn_child_run(jobs[s], &a, rp->o->timeout, &res, &rss);
  bn_bar_clear(bar);
  if (rss > r->maxrss) r->maxrss = rss;
  if (!res.ok) {
    r->state = how == -2 ? "timeout" : how == -1 ? "crash" : "failed";
    snprintf(r->msg, sizeof r->msg, "%s", res.msg);
    fprintf(stderr, "  rep %llu %-6s %s: %s\n", (unsigned long long)rep + 1, sys_name[s],
            r->state, res.msg);
    return;
  }
  if (r->nt && res.tets != r->tets) {
    r->state = "failed";
    snprintf(r->msg, sizeof r->msg, "not deterministic: %llu tets, earlier %llu",
             (unsigned long long)res.tets, (unsigned long long)r->tets);
    return;
  }
  r->times[r->nt] = res.secs;
  r->phase[r->nt] = res.phase_secs;
  r->nt++;
  r->tets = res.tets;
  r->acc_peak = res.accounted_peak > r->acc_peak ? res.accounted_peak : r->acc_peak;
  r->acc_base = res.accounted_base;
  fprintf(stderr, "  rep %llu %-6s %.3f s, %llu tets, peak RSS %.1f MB\n",
          (unsigned long long)rep + 1, sys_name[s], res.secs, (unsigned long long)res.tets,
          (double)rss / 1e6);
}

static void run_check(dt_report *rp, const job_arg *base, int a, int b) {
  int k = rp->nchecks++;
  rp->check_pair[k][0] = a;
  rp->check_pair[k][1] = b;
  check_res *ck = &rp->check[k];
  if (!bn_peers_built()) {
    snprintf(ck->msg, sizeof ck->msg, "built without the peers (CDT3_PEERS=OFF)");
    return;
  }
  job_arg arg = *base;
  arg.sys = a;
  arg.other = b;
  bn_result res;
  uint64_t rss;
  bn_child_run(job_check, &arg, rp->o->timeout, &res, &rss);
  if (!res.ok) {
    snprintf(ck->msg, sizeof ck->msg, "%s", res.msg);
    return;
  }
  ck->done = 1;
  memcpy(ck->aux, res.aux, sizeof ck->aux);
  ck->identical = res.aux[0] == res.aux[1] && !res.aux[2] && !res.aux[3] && !res.aux[4] &&
                  !res.aux[5];
}

int bn_dt_main(int argc, char **argv) {
  dt_opts o;
  int rc = parse_opts(argc, argv, &o);
  if (rc) return rc < 0 ? 0 : rc;
  double *xyz = malloc((size_t)o.n * 3 * sizeof *xyz);
  dt_report rp;
  memset(&rp, 0, sizeof rp);
  rp.o = &o;
  int oom = !xyz;
  for (int s = 0; s < NSYS; s++) {
    sys_row *r = &rp.row[s];
    r->used = o.use[s];
    r->state = "ok";
    r->times = malloc(o.repeat * sizeof *r->times);
    r->phase = malloc(o.repeat * sizeof *r->phase);
    oom |= !r->times || !r->phase;
    if (r->used && s != SYS_CDT3 && !bn_peers_built()) {
      r->state = "unavailable";
      snprintf(r->msg, sizeof r->msg, "cdt3-bench was built without the peers (CDT3_PEERS=OFF)");
    }
  }
  if (oom) {
    rc = bn_fail(4, "out of memory for %llu points", (unsigned long long)o.n);
    goto done;
  }
  bn_points_make(o.dist, o.seed, o.n, xyz);
  rp.load_start = bn_loadavg();
  job_arg base = {xyz, (size_t)o.n, 0, 0, (int)o.threads};
  bn_result res;
  bn_child_run(job_null, &base, o.timeout, &res, &rp.base_rss);
  int nused = 0;
  for (int s = 0; s < NSYS; s++) nused += rp.row[s].used && !strcmp(rp.row[s].state, "ok");
  bn_bar bar;
  bn_bar_init(&bar, o.progress_fd, (size_t)o.repeat * (size_t)nused);
  size_t done_runs = 0;
  for (uint64_t rep = 0; rep < o.repeat; rep++)
    for (int k = 0; k < NSYS; k++) {
      int s = (int)((k + rep) % NSYS);
      if (!rp.row[s].used || strcmp(rp.row[s].state, "ok")) continue;
      char what[64];
      snprintf(what, sizeof what, "rep %llu %s", (unsigned long long)rep + 1, sys_name[s]);
      bn_bar_show(&bar, done_runs++, what);
      measure(&rp, s, &base, rep, &bar);
    }
  bn_bar_end(&bar);
  rp.load_end = bn_loadavg();
  if (o.check) {
    run_check(&rp, &base, SYS_CDT3, SYS_CGAL);
    if (o.use[SYS_TETGEN]) run_check(&rp, &base, SYS_TETGEN, SYS_CGAL);
  }
  print_report(&rp);
  rc = 0;
  for (int k = 0; k < rp.nchecks; k++)
    if (!rp.check[k].done || !rp.check[k].identical) rc = 1;
  if (o.json && write_json(&rp, o.json)) rc = bn_fail(3, "%s: cannot write the JSON file", o.json);
done:
  for (int s = 0; s < NSYS; s++) {
    free(rp.row[s].times);
    free(rp.row[s].phase);
  }
  free(xyz);
  return rc;
}
