/* bn_merge.c -- `cdt3-bench merge`: the JSON lines files of the shards of one
 * `cdt3-bench mesh` command (see bn_mesh.h) into one result set: the same
 * results table, summaries and JSON report as a single process running the
 * whole list, inputs in the list's order. Refuses shards of different commands
 * (list digest, systems, timeout, programs), an input missing or given twice,
 * and a file without its end line (a shard that did not finish). */
#define _POSIX_C_SOURCE 200809L
#include "bn_cli.h"
#include "bn_jsonr.h"
#include "bn_mesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3-bench merge SHARD.jsonl... [--json FILE]\n"
    "Merges the JSON lines files that `cdt3-bench mesh --shard K/N --jsonl FILE`\n"
    "wrote for every shard of one command into one result set: prints the results\n"
    "and summaries and writes (--json) the report a single `cdt3-bench mesh` run\n"
    "of the whole list writes, inputs in the list's order.\n"
    "\n"
    "exit codes: 0 merged, 1 the shards do not make one complete result set (from\n"
    "different commands, an input missing or twice, a shard unfinished), 2 usage,\n"
    "3 a file could not be read or written\n";

/* The header fields every shard of one command shares. */
typedef struct shard_head {
  size_t total, shard_n;
  char digest[24];
  char *systems; /* names joined by ',' */
  double timeout;
  char *cdt3, *verify, *tetgen;
  int threads, verify_jobs; /* cdt3's --threads; verifications at once */
  int repeat;               /* timed runs per system and input */
} shard_head;

static const char *literal(const char *const *set, const char *s) {
  for (size_t i = 0; set[i]; i++)
    if (!strcmp(set[i], s)) return set[i];
  return NULL;
}

static char *dup_or_null(const bn_jv *v) {
  return v && v->type == BN_JSTR ? strdup(v->str) : NULL;
}

static int same_str(const char *a, const char *b) {
  return (!a && !b) || (a && b && !strcmp(a, b));
}

static void head_free(shard_head *h) {
  free(h->systems);
  free(h->cdt3);
  free(h->verify);
  free(h->tetgen);
  memset(h, 0, sizeof *h);
}

static int read_head(const bn_jv *o, shard_head *h, char *err, size_t n) {
  memset(h, 0, sizeof *h);
  if (strcmp(bn_json_str(bn_json_get(o, "format"), ""), BN_SHARD_FORMAT)) {
    snprintf(err, n, "not a cdt3-bench mesh JSON lines file (format %s expected)", BN_SHARD_FORMAT);
    return -1;
  }
  h->total = (size_t)bn_json_num(bn_json_get(o, "inputs_total"), -1);
  h->shard_n = (size_t)bn_json_num(bn_json_get(o, "shard_n"), 0);
  snprintf(h->digest, sizeof h->digest, "%s", bn_json_str(bn_json_get(o, "inputs_digest"), ""));
  h->timeout = bn_json_num(bn_json_get(o, "timeout_s"), NAN);
  const bn_jv *sys = bn_json_get(o, "systems");
  size_t len = 1;
  for (size_t i = 0; sys && sys->type == BN_JARR && i < sys->n; i++)
    len += strlen(bn_json_str(&sys->items[i], "")) + 1;
  h->systems = calloc(len, 1);
  if (!h->systems) return snprintf(err, n, "out of memory"), -1;
  for (size_t i = 0; sys && sys->type == BN_JARR && i < sys->n; i++) {
    if (i) strcat(h->systems, ",");
    strcat(h->systems, bn_json_str(&sys->items[i], ""));
  }
  h->cdt3 = dup_or_null(bn_json_get(o, "cdt3"));
  h->verify = dup_or_null(bn_json_get(o, "verifier"));
  h->tetgen = dup_or_null(bn_json_get(o, "tetgen"));
  h->threads = (int)bn_json_num(bn_json_get(o, "cdt3_threads"), 1);
  h->verify_jobs = (int)bn_json_num(bn_json_get(o, "verify_jobs"), 1);
  h->repeat = (int)bn_json_num(bn_json_get(o, "repeat"), 1);
  return 0;
}

/* What differs between two shards' headers, or NULL. */
static const char *head_differs(const shard_head *a, const shard_head *b) {
  if (a->total != b->total || strcmp(a->digest, b->digest)) return "the input list";
  if (a->shard_n != b->shard_n) return "the number of shards";
  if (strcmp(a->systems, b->systems)) return "the systems";
  if (!(a->timeout == b->timeout)) return "the timeout";
  if (a->threads != b->threads) return "cdt3's threads";
  if (a->repeat != b->repeat) return "the repetitions (--repeat)";
  if (!same_str(a->cdt3, b->cdt3) || !same_str(a->verify, b->verify) || !same_str(a->tetgen, b->tetgen))
    return "the programs run";
  return NULL;
}

static void copy_str(char *dst, size_t n, const bn_jv *v) {
  snprintf(dst, n, "%s", bn_json_str(v, ""));
}

/* One run object back into a record; -1 when a word is not one the bench writes. */
static int read_run(const bn_jv *o, run_rec *r) {
  memset(r, 0, sizeof *r);
  r->status = literal(bn_mesh_statuses, bn_json_str(bn_json_get(o, "status"), ""));
  r->verified = literal(bn_mesh_verdicts, bn_json_str(bn_json_get(o, "verified"), ""));
  if (!r->status || !r->verified) return -1;
  const bn_jv *ec = bn_json_get(o, "exit_code");
  r->exit_code = ec && ec->type == BN_JNUM ? (int)ec->num : -1;
  copy_str(r->msg, sizeof r->msg, bn_json_get(o, "message"));
  r->wall_s = bn_json_num(bn_json_get(o, "wall_s"), 0);
  r->internal_s = bn_json_num(bn_json_get(o, "internal_s"), -1);
  const bn_jv *st = bn_json_get(o, "steiner");
  r->have_counts = st && st->type == BN_JOBJ;
  if (r->have_counts) {
    bn_mesh_read_steiner(st, r);
    r->tets = (uint64_t)bn_json_num(bn_json_get(o, "tets"), 0);
    r->points_out = (uint64_t)bn_json_num(bn_json_get(o, "points_out"), 0);
  }
  r->peak_rss = (uint64_t)bn_json_num(bn_json_get(o, "peak_rss_bytes"), 0);
  r->accounted_peak = (uint64_t)bn_json_num(bn_json_get(o, "accounted_peak_bytes"), 0);
  copy_str(r->verify_msg, sizeof r->verify_msg, bn_json_get(o, "verify_message"));
  r->verify_s = bn_json_num(bn_json_get(o, "verify_s"), 0);
  r->kept_hull = bn_json_num(bn_json_get(o, "verified_hull_mode"), 0) != 0;
  return 0;
}

typedef struct merge_in {
  char *path, *category;
  run_rec *rec; /* nsys, NULL while not seen */
} merge_in;

/* Reads one shard file into slots (h->total of them), checking it against first
 * (NULL for the first file, whose header becomes first). */
static int read_shard(const char *path, shard_head *first, int *have_first, merge_in **slots,
                      double *load_start, double *load_end) {
  FILE *f = fopen(path, "r");
  if (!f) return bn_fail(3, "%s: cannot read", path);
  char *line = NULL, err[256];
  size_t cap = 0, lineno = 0, seen = 0;
  ssize_t len;
  int rc = 0, ended = 0;
  shard_head h;
  memset(&h, 0, sizeof h);
  while (!rc && (len = getline(&line, &cap, f)) > 0) {
    lineno++;
    if (len == 1 && line[0] == '\n') continue;
    bn_jv *o = bn_json_parse(line, err, sizeof err);
    if (!o) {
      if (lineno == 1)
        rc = bn_fail(1, "%s:1: not a cdt3-bench mesh JSON lines file (%s)", path, err);
      else
        rc = bn_fail(1, "%s:%zu: %s", path, lineno, err);
      break;
    }
    if (lineno == 1) {
      if (read_head(o, &h, err, sizeof err)) {
        rc = bn_fail(1, "%s:1: %s", path, err);
      } else if (!*have_first) {
        *first = h;
        memset(&h, 0, sizeof h);
        *have_first = 1;
        *slots = calloc(first->total ? first->total : 1, sizeof **slots);
        if (!*slots) rc = bn_fail(4, "out of memory");
      } else {
        const char *d = head_differs(first, &h);
        if (d) rc = bn_fail(1, "%s: a shard of another command (%s differs)", path, d);
      }
      double ls = bn_json_num(bn_json_get(o, "loadavg_start"), NAN);
      if (isfinite(ls) && !(ls <= *load_start)) *load_start = ls;
    } else if (ended) {
      rc = bn_fail(1, "%s:%zu: a line after the end line", path, lineno);
    } else if (bn_json_get(o, "end")) {
      ended = 1;
      if ((size_t)bn_json_num(bn_json_get(o, "inputs"), -1) != seen)
        rc = bn_fail(1, "%s:%zu: the end line counts %.0f inputs, the file has %zu", path, lineno,
                     bn_json_num(bn_json_get(o, "inputs"), -1), seen);
      double le = bn_json_num(bn_json_get(o, "loadavg_end"), NAN);
      if (isfinite(le) && !(le <= *load_end)) *load_end = le;
    } else {
      double x = bn_json_num(bn_json_get(o, "index"), -1);
      const bn_jv *in = bn_json_get(o, "input"), *runs = bn_json_get(in, "runs");
      size_t nsys = 1;
      for (const char *c = first->systems; *c; c++) nsys += *c == ',';
      if (!(x >= 0) || (size_t)x >= first->total || !runs || runs->type != BN_JARR || runs->n != nsys) {
        rc = bn_fail(1, "%s:%zu: not an input line of this command", path, lineno);
      } else if ((*slots)[(size_t)x].rec) {
        rc = bn_fail(1, "%s:%zu: input %zu (%s) is in two shards", path, lineno, (size_t)x,
                     bn_json_str(bn_json_get(in, "file"), "?"));
      } else {
        merge_in *s = &(*slots)[(size_t)x];
        s->rec = calloc(nsys, sizeof *s->rec);
        s->path = dup_or_null(bn_json_get(in, "file"));
        s->category = dup_or_null(bn_json_get(in, "category"));
        if (!s->rec || !s->path || !s->category) rc = bn_fail(4, "out of memory");
        for (size_t k = 0; !rc && k < nsys; k++)
          if (read_run(&runs->items[k], &s->rec[k]))
            rc = bn_fail(1, "%s:%zu: a run with an unknown status or verdict", path, lineno);
        seen++;
      }
    }
    bn_json_free(o);
  }
  if (!rc && lineno == 0) rc = bn_fail(1, "%s: empty", path);
  if (!rc && !ended) rc = bn_fail(1, "%s: no end line: the shard did not finish", path);
  head_free(&h);
  free(line);
  fclose(f);
  return rc;
}

int bn_merge_main(int argc, char **argv) {
  const char *json = NULL;
  const char **files = calloc((size_t)argc, sizeof *files);
  size_t nf = 0;
  if (!files) return bn_fail(4, "out of memory");
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(usage, stdout);
      free(files);
      return 0;
    } else if (!strcmp(argv[i], "--json")) {
      if (i + 1 >= argc) {
        free(files);
        return bn_fail(2, "--json needs a file name");
      }
      json = argv[++i];
    } else if (!strncmp(argv[i], "--", 2)) {
      free(files);
      return bn_fail(2, "unknown option '%s' (see cdt3-bench merge --help)", argv[i]);
    } else {
      files[nf++] = argv[i];
    }
  }
  if (!nf) {
    free(files);
    return bn_fail(2, "no shard files (see cdt3-bench merge --help)");
  }
  shard_head first;
  int have_first = 0, rc = 0;
  merge_in *slots = NULL;
  double load_start = NAN, load_end = NAN;
  memset(&first, 0, sizeof first);
  for (size_t i = 0; !rc && i < nf; i++)
    rc = read_shard(files[i], &first, &have_first, &slots, &load_start, &load_end);
  size_t missing = 0, first_missing = 0;
  for (size_t i = 0; !rc && i < first.total; i++)
    if (!slots[i].rec && !missing++) first_missing = i;
  if (!rc && missing)
    rc = bn_fail(1, "%zu of %zu inputs are in no shard file (the first: input %zu): give every "
                    "shard's file", missing, first.total, first_missing);
  mesh_run m;
  memset(&m, 0, sizeof m);
  if (!rc) {
    /* the systems, in the header's order; their algorithms only tell cdt3 from tetgen */
    char *names = first.systems;
    for (char *t = names; t && *t && m.nsys < BN_MESH_MAXSYS;) {
      char *c = strchr(t, ',');
      if (c) *c = 0;
      m.sys[m.nsys++] = (sysdef){t, strcmp(t, "tetgen") ? t : NULL, NULL};
      t = c ? c + 1 : NULL;
    }
    m.timeout = first.timeout;
    m.threads = first.threads, m.verify_jobs = first.verify_jobs, m.repeat = first.repeat;
    m.cdt3 = first.cdt3, m.verify = first.verify, m.tetgen = first.tetgen;
    m.load_start = load_start, m.load_end = load_end;
    m.total = first.total;
    m.rec = calloc(first.total ? first.total * (size_t)m.nsys : 1, sizeof *m.rec);
    if (!m.rec) rc = bn_fail(4, "out of memory");
    for (size_t i = 0; !rc && i < first.total; i++) {
      if (bn_inputs_add(&m.inputs, slots[i].path, slots[i].category)) rc = bn_fail(4, "out of memory");
      memcpy(&m.rec[i * (size_t)m.nsys], slots[i].rec, (size_t)m.nsys * sizeof *m.rec);
    }
  }
  if (!rc) {
    bn_mesh_print(&m);
    if (json && bn_mesh_write_json(&m, json)) rc = bn_fail(3, "%s: cannot write the JSON file", json);
  }
  bn_inputs_free(&m.inputs);
  free(m.rec);
  for (size_t i = 0; slots && i < first.total; i++) {
    free(slots[i].path);
    free(slots[i].category);
    free(slots[i].rec);
  }
  free(slots);
  head_free(&first);
  free(files);
  return rc;
}
