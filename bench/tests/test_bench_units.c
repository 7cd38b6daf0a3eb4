/* test_bench_units.c -- the bench's own machinery: random numbers and point
 * generators, JSON out and back in, tet-set comparison, medians, TetGen output
 * parsing, manifests, forked measurements and subprocesses (exit codes,
 * signals, timeouts). Runs under the sanitizers too (no peers needed). */
#define _POSIX_C_SOURCE 200809L
#include "bn_child.h"
#include "bn_fs.h"
#include "bn_inputs.h"
#include "bn_jsonr.h"
#include "bn_jsonw.h"
#include "bn_points.h"
#include "bn_proc.h"
#include "bn_rng.h"
#include "bn_stats.h"
#include "bn_tetset.h"
#include "bn_tgout.h"
#include "test.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static char *scratch;

static char *spath(const char *name) { return bn_join(scratch, name); }

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  REQUIRE(f);
  fputs(text, f);
  fclose(f);
}

static void test_rng(void) {
  bn_rng a, b;
  bn_rng_seed(&a, 42);
  bn_rng_seed(&b, 42);
  int same = 1;
  for (int i = 0; i < 1000; i++) same &= bn_rng_next(&a) == bn_rng_next(&b);
  CHECK(same);
  bn_rng_seed(&b, 43);
  CHECK(bn_rng_next(&a) != bn_rng_next(&b));
  int in_range = 1, hist[10] = {0};
  for (int i = 0; i < 100000; i++) {
    double u = bn_rng_unit(&a);
    in_range &= u >= 0 && u < 1;
    uint64_t k = bn_rng_below(&a, 10);
    in_range &= k < 10;
    if (k < 10) hist[k]++;
  }
  CHECK(in_range);
  for (int k = 0; k < 10; k++) CHECKF(hist[k] > 9000 && hist[k] < 11000, "bucket %d: %d", k, hist[k]);
}

static void test_points(void) {
  enum { N = 5000 };
  double *p = malloc(3 * N * sizeof *p), *q = malloc(3 * N * sizeof *q);
  REQUIRE(p && q);
  bn_dist d;
  CHECK(bn_dist_parse("clustered", &d) == 0 && d == BN_DIST_CLUSTERED);
  CHECK(bn_dist_parse("cube", &d) == -1);
  CHECK(!strcmp(bn_dist_name(BN_DIST_SPHERE), "sphere"));

  bn_points_make(BN_DIST_UNIFORM, 7, N, p);
  bn_points_make(BN_DIST_UNIFORM, 7, N, q);
  CHECK(!memcmp(p, q, 3 * N * sizeof *p)); /* deterministic */
  bn_points_make(BN_DIST_UNIFORM, 8, N, q);
  CHECK(memcmp(p, q, 3 * N * sizeof *p) != 0); /* the seed matters */
  int ok = 1;
  double mean = 0;
  for (int i = 0; i < 3 * N; i++) ok &= p[i] >= 0 && p[i] < 1, mean += p[i];
  CHECK(ok);
  CHECKF(fabs(mean / (3 * N) - 0.5) < 0.02, "mean %g", mean / (3 * N));

  bn_points_make(BN_DIST_SPHERE, 7, N, p);
  ok = 1;
  for (int i = 0; i < N; i++) {
    double r = sqrt(p[3 * i] * p[3 * i] + p[3 * i + 1] * p[3 * i + 1] + p[3 * i + 2] * p[3 * i + 2]);
    ok &= fabs(r - 1) < 1e-14;
  }
  CHECK(ok);

  bn_points_make(BN_DIST_GRID, 7, 30, p); /* k = 4: 4 x 4 x 2 nodes, the last not full */
  CHECK(p[0] == 0 && p[1] == 0 && p[2] == 0);
  CHECK(p[3 * 5] == 1 && p[3 * 5 + 1] == 1 && p[3 * 5 + 2] == 0);
  CHECK(p[3 * 29] == 1 && p[3 * 29 + 1] == 3 && p[3 * 29 + 2] == 1);

  bn_points_make(BN_DIST_CLUSTERED, 7, N, p);
  bn_points_make(BN_DIST_CLUSTERED, 7, N, q);
  CHECK(!memcmp(p, q, 3 * N * sizeof *p));
  free(p);
  free(q);
}

static void test_json(void) {
  char *path = spath("t.json");
  FILE *f = fopen(path, "w");
  REQUIRE(f);
  bn_jw w;
  bn_jw_init(&w, f);
  bn_jw_obj(&w, NULL);
  bn_jw_u64(&w, "n", 18446744073709551615ULL);
  bn_jw_num(&w, "x", 0.125);
  bn_jw_num(&w, "nan", NAN);
  bn_jw_str(&w, "s", "a\"b\\c\n\x01");
  bn_jw_bool(&w, "t", 1);
  bn_jw_arr(&w, "list");
  bn_jw_i64(&w, NULL, -3);
  bn_jw_obj(&w, NULL);
  bn_jw_str(&w, "k", "v");
  bn_jw_end(&w);
  bn_jw_arr(&w, NULL);
  bn_jw_end(&w);
  bn_jw_end(&w);
  bn_jw_obj(&w, "empty");
  bn_jw_end(&w);
  bn_jw_end(&w);
  fclose(f);

  char err[256];
  bn_jv *v = bn_json_read_file(path, err, sizeof err);
  REQUIRE(v);
  CHECK(v->type == BN_JOBJ && v->n == 7);
  CHECK(bn_json_num(bn_json_get(v, "n"), 0) == 18446744073709551615.0);
  CHECK(bn_json_num(bn_json_get(v, "x"), 0) == 0.125);
  CHECK(bn_json_get(v, "nan") && bn_json_get(v, "nan")->type == BN_JNULL);
  CHECK(!strcmp(bn_json_str(bn_json_get(v, "s"), ""), "a\"b\\c\n\x01"));
  CHECK(bn_json_num(bn_json_get(v, "t"), 0) == 1);
  const bn_jv *l = bn_json_get(v, "list");
  CHECK(l && l->type == BN_JARR && l->n == 3);
  CHECK(bn_json_num(bn_json_at(l, 0), 0) == -3);
  CHECK(!strcmp(bn_json_str(bn_json_get(bn_json_at(l, 1), "k"), ""), "v"));
  CHECK(bn_json_at(l, 2) && bn_json_at(l, 2)->type == BN_JARR && bn_json_at(l, 2)->n == 0);
  CHECK(bn_json_at(l, 3) == NULL);
  CHECK(bn_json_get(v, "missing") == NULL);
  CHECK(bn_json_num(bn_json_get(v, "missing"), -1) == -1);
  bn_json_free(v);
  free(path);

  v = bn_json_parse("{\"u\": \"\\u00e9\\ud83d\\ude00\", \"e\": -1.5e3}", err, sizeof err);
  REQUIRE(v);
  CHECK(!strcmp(bn_json_str(bn_json_get(v, "u"), ""), "\xc3\xa9\xf0\x9f\x98\x80"));
  CHECK(bn_json_num(bn_json_get(v, "e"), 0) == -1500);
  bn_json_free(v);

  const char *bad[] = {"", "{", "[1,]", "{\"a\" 1}", "{\"a\":1,}", "01", "1.", "nan", "0x10",
                       "\"abc", "[1] 2", "{\"a\":tru}", "\"\\q\""};
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    err[0] = 0;
    v = bn_json_parse(bad[i], err, sizeof err);
    CHECKF(v == NULL && !strncmp(err, "line 1:", 7), "accepted bad JSON '%s'", bad[i]);
    bn_json_free(v);
  }
  char deep[300];
  memset(deep, '[', sizeof deep - 1);
  deep[sizeof deep - 1] = 0;
  v = bn_json_parse(deep, err, sizeof err);
  CHECK(v == NULL && strstr(err, "deeply"));
  bn_json_free(v);
}

static void test_tetset(void) {
  uint32_t a[] = {0, 1, 2, 3, 1, 2, 3, 4, 2, 3, 4, 5};
  uint32_t b[] = {5, 4, 3, 2, 3, 1, 0, 2, 4, 3, 2, 1}; /* same tets, permuted */
  uint32_t c[] = {0, 1, 2, 3, 1, 2, 3, 5, 2, 3, 4, 5};
  uint32_t dup[] = {0, 1, 2, 3, 3, 2, 1, 0};
  bn_tetdiff d;
  bn_tets_canon(a, 3);
  bn_tets_canon(b, 3);
  bn_tets_canon(c, 3);
  bn_tets_canon(dup, 2);
  CHECK(a[0] == 0 && a[3] == 3 && a[4] == 1 && a[11] == 5);
  bn_tets_compare(a, 3, b, 3, &d);
  CHECK(d.only_a == 0 && d.only_b == 0 && d.dup_a == 0 && d.dup_b == 0);
  bn_tets_compare(a, 3, c, 3, &d);
  CHECK(d.only_a == 1 && d.only_b == 1);
  bn_tets_compare(a, 3, a, 2, &d);
  CHECK(d.only_a == 1 && d.only_b == 0);
  bn_tets_compare(dup, 2, a, 1, &d);
  CHECK(d.dup_a == 1 && d.only_a == 1 && d.only_b == 0);
}

static void test_stats(void) {
  double x[] = {3, 1, 2}, y[] = {4, 1, 3, 2};
  CHECK(bn_min(x, 3) == 1 && bn_max(x, 3) == 3);
  CHECK(bn_median(x, 3) == 2);
  CHECK(bn_median(y, 4) == 2.5);
  CHECK(isnan(bn_median(x, 0)));
  double g[] = {0.5, 2, 4};
  CHECK(fabs(bn_geomean(g, 3) - cbrt(4.0)) < 1e-12 && fabs(bn_geomean(g, 2) - 1) < 1e-15);
  CHECK(isnan(bn_geomean(g, 0)));
}

static void test_tgout(void) {
  char *out = spath("tg.out"), *err = spath("tg.err");
  write_text(out,
             "Opening x.poly.\nStatistics:\n\n  Input points: 28\n  Mesh points: 33\n"
             "  Mesh tetrahedra: 70\n  Steiner points on facets:  2\n"
             "  Steiner points on segments:  3\nTotal running seconds:  0.25\n");
  write_text(err, "");
  bn_tgout t;
  bn_tgout_parse(out, err, &t);
  CHECK(t.have_stats && t.input_points == 28 && t.mesh_points == 33 && t.tets == 70);
  CHECK(t.steiner_segment == 3 && t.steiner_facet == 2 && t.steiner_interior == 0);
  CHECK(t.total_s == 0.25 && !t.threw && !t.error[0]);
  write_text(out, "Opening x.poly.\nError:  Point 4 has no z coordinate.\n");
  write_text(err, "terminate called after throwing an instance of 'int'\n");
  bn_tgout_parse(out, err, &t);
  CHECK(!t.have_stats && t.threw);
  CHECK(!strcmp(t.error, "Error:  Point 4 has no z coordinate."));
  CHECK(!strcmp(t.last_line, "Error:  Point 4 has no z coordinate."));
  free(out);
  free(err);
}

static void test_manifest(void) {
  char *m = spath("MANIFEST.tsv"), *m2 = spath("plain.tsv");
  write_text(m, "category\tfile\tsrc\n# a comment\nA\tsub/a.poly\tx\n\nB\t/abs/b.off\ty\n");
  write_text(m2, "one.poly\textra\n");
  bn_inputs in = {0};
  char err[256];
  CHECK(bn_inputs_read_manifest(&in, m, err, sizeof err) == 0);
  CHECK(bn_inputs_read_manifest(&in, m2, err, sizeof err) == 0);
  REQUIRE(in.n == 3);
  char *want = bn_join(scratch, "sub/a.poly");
  CHECK(!strcmp(in.v[0].path, want) && !strcmp(in.v[0].category, "A"));
  CHECK(!strcmp(in.v[1].path, "/abs/b.off") && !strcmp(in.v[1].category, "B"));
  CHECK(!strcmp(bn_basename(in.v[2].path), "one.poly"));
  CHECK(!strcmp(in.v[2].category, bn_basename(scratch)));
  free(want);
  write_text(m2, "category\tfile\nA\t\n");
  CHECK(bn_inputs_read_manifest(&in, m2, err, sizeof err) == -1 && strstr(err, ":2:"));
  CHECK(bn_inputs_read_manifest(&in, "/nonexistent/M.tsv", err, sizeof err) == -1);
  bn_inputs_free(&in);
  free(m);
  free(m2);
}

static void job_sum(void *arg, bn_result *r) {
  const int *k = arg;
  r->ok = 1;
  r->tets = (uint64_t)*k * 2;
  r->secs = 1.5;
  snprintf(r->msg, sizeof r->msg, "hello");
}

static void job_die(void *arg, bn_result *r) {
  (void)arg, (void)r;
  raise(SIGKILL);
}

static void job_sleep(void *arg, bn_result *r) {
  (void)arg;
  struct timespec ts = {30, 0};
  nanosleep(&ts, NULL);
  r->ok = 1;
}

static void job_touch(void *arg, bn_result *r) {
  size_t n = *(const size_t *)arg;
  volatile char *p = malloc(n);
  if (!p) return;
  for (size_t i = 0; i < n; i += 4096) p[i] = 1;
  r->ok = 1;
  free((void *)(uintptr_t)p);
}

static void test_child(void) {
  int k = 21;
  bn_result r;
  uint64_t rss = 0, rss_big = 0;
  CHECK(bn_child_run(job_sum, &k, 0, &r, &rss) == 0);
  CHECK(r.ok && r.tets == 42 && r.secs == 1.5 && !strcmp(r.msg, "hello"));
  CHECK(rss > 0);
  CHECK(bn_child_run(job_die, NULL, 10, &r, &rss) == -1);
  CHECK(!r.ok && strstr(r.msg, "signal 9"));
  CHECK(bn_child_run(job_sleep, NULL, 0.3, &r, &rss) == -2);
  CHECK(!r.ok && strstr(r.msg, "timeout"));
  size_t small = 1 << 20, big = 64u << 20;
  CHECK(bn_child_run(job_touch, &small, 0, &r, &rss) == 0 && r.ok);
  CHECK(bn_child_run(job_touch, &big, 0, &r, &rss_big) == 0 && r.ok);
  /* the child's own peak: 64 MB touched shows up in its RSS */
  CHECKF(rss_big > rss + (48u << 20), "rss %llu vs %llu", (unsigned long long)rss_big,
         (unsigned long long)rss);
}

static void test_proc(void) {
  char *out = spath("p.out"), *err = spath("p.err");
  bn_proc_result r;
  char *a1[] = {"sh", "-c", "echo out; echo err >&2; exit 3", NULL};
  CHECK(bn_proc_run(a1, NULL, out, err, 10, &r) == 0);
  CHECK(r.state == BN_PROC_EXITED && r.code == 3);
  char buf[64] = "";
  FILE *f = fopen(out, "r");
  CHECK(f && fgets(buf, sizeof buf, f) && !strcmp(buf, "out\n"));
  if (f) fclose(f);
  f = fopen(err, "r");
  CHECK(f && fgets(buf, sizeof buf, f) && !strcmp(buf, "err\n"));
  if (f) fclose(f);

  char *a2[] = {"sh", "-c", "kill -SEGV $$", NULL};
  CHECK(bn_proc_run(a2, NULL, NULL, NULL, 10, &r) == 0);
  CHECK(r.state == BN_PROC_SIGNALED && r.sig == SIGSEGV);

  /* the timeout kills the whole process group, grandchildren included */
  char *a3[] = {"sh", "-c", "sleep 30 & sleep 30; wait", NULL};
  CHECK(bn_proc_run(a3, NULL, NULL, NULL, 0.3, &r) == 0);
  CHECK(r.state == BN_PROC_TIMEOUT);
  CHECK(r.wall_s >= 0.3 && r.wall_s < 25);

  char *a4[] = {"/nonexistent/program", NULL};
  CHECK(bn_proc_run(a4, NULL, NULL, NULL, 10, &r) == -1);
  CHECK(r.state == BN_PROC_NOSTART && strstr(r.msg, "cannot run"));

  char *a5[] = {"sh", "-c", "pwd", NULL};
  CHECK(bn_proc_run(a5, scratch, out, NULL, 10, &r) == 0 && r.state == BN_PROC_EXITED && !r.code);
  f = fopen(out, "r");
  char *rs = bn_realpath(scratch);
  buf[0] = 0;
  CHECK(f && fgets(buf, sizeof buf, f) && rs && !strncmp(buf, rs, strlen(rs)));
  if (f) fclose(f);
  free(rs);
  free(out);
  free(err);
}

static void test_fs(void) {
  CHECK(!strcmp(bn_basename("a/b/c.poly"), "c.poly"));
  CHECK(!strcmp(bn_basename("c"), "c"));
  char *d = bn_dirname("a/b/c.poly");
  CHECK(d && !strcmp(d, "a/b"));
  free(d);
  d = bn_dirname("c.poly");
  CHECK(d && !strcmp(d, "."));
  free(d);
  char ext[16];
  bn_extension("x/y.Z/m.SMESH", ext, sizeof ext);
  CHECK(!strcmp(ext, ".smesh"));
  bn_extension("x.d/noext", ext, sizeof ext);
  CHECK(!strcmp(ext, ""));
  char *j = bn_join("a", "/b");
  CHECK(j && !strcmp(j, "/b"));
  free(j);
  char *sub = spath("tree");
  char *sub2 = bn_join(sub, "x");
  char *file = bn_join(sub2, "f.txt");
  CHECK(bn_mkdir(sub) == 0 && bn_mkdir(sub2) == 0 && bn_mkdir(sub2) == 0);
  write_text(file, "x");
  CHECK(bn_is_file(file) && !bn_is_executable(file));
  CHECK(bn_rmtree(sub) == 0 && !bn_is_file(file));
  free(file);
  free(sub2);
  free(sub);
}

int main(void) {
  scratch = bn_mkdtemp("bn-test-");
  REQUIRE(scratch);
  test_rng();
  test_points();
  test_json();
  test_tetset();
  test_stats();
  test_tgout();
  test_manifest();
  test_child();
  test_proc();
  test_fs();
  CHECK(bn_rmtree(scratch) == 0);
  free(scratch);
  return test_done("test_bench_units");
}
