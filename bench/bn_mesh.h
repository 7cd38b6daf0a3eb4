/* bn_mesh.h -- the records of `cdt3-bench mesh` (bn_mesh.c), shared with
 * `cdt3-bench merge` (bn_merge.c), which rebuilds them from the shards' JSONL
 * files and writes the same report and JSON as one process would have.
 *
 * Shards: `--shard K/N` keeps input i of the full list (the manifests and
 * --inputs in the order given, 0-based) when i mod N == K - 1: a deterministic
 * partition, the same on every machine for the same command line. `--jsonl
 * FILE` writes the results as JSON lines: a header object {"format":
 * BN_SHARD_FORMAT, "shard_k", "shard_n", "inputs_total", "inputs_digest" (FNV-1a
 * 64 of the full list's paths and categories), "systems", "timeout_s", "cdt3",
 * "verifier", "tetgen", "tetgen_switches", "loadavg_start"}, one object per
 * input (the input object of the JSON report plus "index", its position in the
 * full list), then {"end": true, "inputs": count, "loadavg_end"}; written to
 * FILE.tmp and renamed to FILE once complete. */
#ifndef BN_MESH_H
#define BN_MESH_H

#include "bn_inputs.h"
#include "bn_jsonr.h"
#include "bn_jsonw.h"

#include <stdint.h>
#include <stdio.h>

#define BN_SHARD_FORMAT "cdt3-bench-mesh-jsonl-1"

enum { BN_MESH_MAXSYS = 5, BN_MESH_MAXREP = 100 };

typedef struct sysdef {
  const char *name;  /* "cdt3-new", "cdt3-classic", "cdt3-new-nomerge", ..., "tetgen" */
  const char *algo;  /* cdt3's --algo, NULL for tetgen */
  const char *extra; /* one more option of cdt3 mesh ("--no-merge"), or NULL */
} sysdef;

/* One input through one system. Strings status and verified point to literals. */
typedef struct run_rec {
  const char *status; /* ok failed timeout crash verify-failed */
  int exit_code;      /* -1 when it did not exit */
  char msg[256];
  double wall_s, internal_s; /* internal: the program's own total, -1 unknown */
  int have_counts;
  uint64_t steiner_total, steiner_segment, steiner_facet, steiner_interior, tets, points_out;
  uint64_t peak_rss, accounted_peak;
  const char *verified; /* yes no unverified error, "-" when there was no output */
  char verify_msg[512];
  double verify_s;
  int kept_hull; /* cdt3 kept the hull's CDT (no enclosed volume): verify with --hull */
} run_rec;

typedef struct mesh_run {
  bn_inputs inputs;
  sysdef sys[BN_MESH_MAXSYS];
  int nsys;
  double timeout;
  const char *json;
  char *work; /* scratch root */
  int keep;   /* --work given: leave the outputs */
  char *cdt3, *verify, *tetgen, *stdbuf;
  double load_start, load_end; /* 1-minute load averages around the runs */
  run_rec *rec; /* inputs.n * nsys */
  int progress_fd; /* the progress bar's terminal (bn_bar) */
  int threads;     /* cdt3 mesh --threads */
  int repeat;      /* timed runs per input and system, the systems in turn */
  int verify_jobs; /* verifications run at once (after an input's timed runs) */
  int verify_threads; /* cdt3-verify --threads of each (0: processors / verify_jobs) */
  /* shards */
  unsigned shard_k, shard_n; /* 0 0: not sharded */
  size_t total;              /* inputs in the full list */
  size_t *index;             /* inputs.n: position of each input in the full list */
  uint64_t digest;           /* of the full list */
  const char *jsonl;         /* --jsonl FILE */
} mesh_run;

/* The system names and the status / verified words a record may hold, for
 * readers mapping strings back to the literals. */
extern const char *const bn_mesh_statuses[];  /* NULL-terminated */
extern const char *const bn_mesh_verdicts[];  /* NULL-terminated */

/* The Steiner counts of r from the object sp ({"total", "segment", "facet",
 * "interior"}, as cdt3's stats and the JSON report hold them). */
void bn_mesh_read_steiner(const bn_jv *sp, run_rec *r);
/* FNV-1a 64 of every input's path and category, in order. */
uint64_t bn_mesh_digest(const bn_inputs *in);
/* Input i (with its runs) as one JSON object, key as bn_jw takes it. */
void bn_mesh_json_input(bn_jw *w, const char *key, const mesh_run *m, size_t i);
/* The results table and summaries on stdout. */
void bn_mesh_print(const mesh_run *m);
/* The JSON report at path (through path.tmp); 0 or -1. */
int bn_mesh_write_json(const mesh_run *m, const char *path);

/* `cdt3-bench merge` (argv[0] "merge"); returns the exit code. */
int bn_merge_main(int argc, char **argv);

#endif
