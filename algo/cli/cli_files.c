/* cli_files.c -- what the commands do to protect files: output names, the
 * refusal to write over an input, and the clean-up when interrupted. */
#define _XOPEN_SOURCE 700
#include "cli.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

char *cli_out_prefix(const char *in, const char *o) {
  size_t n = strlen(in);
  const char *dot = strrchr(in, '.'), *slash = strrchr(in, '/');
  if (dot && (!slash || dot > slash)) n = (size_t)(dot - in);
  const char *base = in;
  size_t dir = 0;
  if (o) {
    dir = strlen(o);
    if (!dir || o[dir - 1] != '/') { /* a prefix as given */
      char *p = malloc(dir + 1);
      if (p) memcpy(p, o, dir + 1);
      return p;
    }
    if (slash) base = slash + 1, n -= (size_t)(base - in); /* DIR/ + the default's base name */
  }
  char *p = malloc(dir + n + 3);
  if (p) {
    memcpy(p, o ? o : "", dir);
    memcpy(p + dir, base, n);
    memcpy(p + dir + n, ".1", 3);
  }
  return p;
}

int cli_outputs_mesh(cli_outputs *o, const char *prefix, unsigned formats, const char *stats) {
  static const char *const ext[] = {".node", ".ele", ".face", ".edge", ".claims", ".neigh",
                                    ".vtu", ".face.vtu", ".mesh"};
  const unsigned vtu = CDT3_FMT_VTU | CDT3_FMT_VTU_ASCII;
  const unsigned fmt[] = {CDT3_FMT_TETGEN, CDT3_FMT_TETGEN, CDT3_FMT_TETGEN, CDT3_FMT_TETGEN,
                          CDT3_FMT_TETGEN, CDT3_FMT_NEIGH,  vtu,             vtu,
                          CDT3_FMT_MEDIT};
  memset(o, 0, sizeof *o);
  size_t n = strlen(prefix);
  for (size_t k = 0; k < sizeof ext / sizeof ext[0]; k++) {
    if (!(formats & fmt[k])) continue;
    size_t e = strlen(ext[k]);
    if (!(o->path[o->n] = malloc(n + e + 1))) return cli_fail(CDT3_ELIMIT, "out of memory");
    memcpy(o->path[o->n], prefix, n);
    memcpy(o->path[o->n++] + n, ext[k], e + 1);
  }
  if (stats) {
    if (!(o->path[o->n] = malloc(strlen(stats) + 1))) return cli_fail(CDT3_ELIMIT, "out of memory");
    strcpy(o->path[o->n++], stats);
  }
  return 0;
}

int cli_outputs_one(cli_outputs *o, const char *path) {
  memset(o, 0, sizeof *o);
  if (!(o->path[0] = malloc(strlen(path) + 1))) return cli_fail(CDT3_ELIMIT, "out of memory");
  strcpy(o->path[0], path);
  o->n = 1;
  return 0;
}

void cli_outputs_free(cli_outputs *o) {
  for (size_t k = 0; k < o->n; k++) free(o->path[k]);
  o->n = 0;
}

int cli_check_clobber(const char *in, const cli_outputs *o) {
  struct stat si;
  if (!in || stat(in, &si) != 0) return 0;
  for (size_t k = 0; k < o->n; k++) {
    struct stat so;
    if (!strcmp(o->path[k], "-") || stat(o->path[k], &so) != 0) continue;
    if (so.st_dev == si.st_dev && so.st_ino == si.st_ino)
      return cli_fail(CDT3_EUSAGE, "output %s is the same file as input %s: refusing to overwrite it",
                      o->path[k], in);
  }
  return 0;
}

/* ------------------------------------------------------------ interruption
 *
 * A handler may only call async-signal-safe functions, so everything it
 * needs is prepared here beforehand in static storage (this is the program,
 * not the library): the temporary files the library reported (the list is
 * changed with the two signals blocked, so the handler never sees half an
 * entry) and, for `mesh --stats`, the stats JSON of an interrupted run up to
 * its elapsed time. */

#define INTR_MAXTMP 32
#define INTR_PATH 4096

static struct {
  char tmp[INTR_MAXTMP][INTR_PATH];
  volatile sig_atomic_t used[INTR_MAXTMP];
  char stats_dest[INTR_PATH]; /* "" when no stats are wanted */
  char stats_tmp[INTR_PATH];  /* "" when the stats are written in place */
  char head[2 * INTR_PATH];   /* the JSON up to the total time */
  size_t nhead;
  struct timespec t0;
} intr;

static void block(sigset_t *old) {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  sigprocmask(SIG_BLOCK, &s, old);
}

/* The signal mask from the announcement of a temporary (2) until it is
 * listed (1) or known not to exist (3): a signal in between would find a
 * file that is not on the list yet. */
static sigset_t creating_mask;
static int creating;

static void tmp_hook(void *ud, const char *path, int created) {
  (void)ud;
  if (created == 2) {
    if (!creating) block(&creating_mask);
    creating = 1;
    return;
  }
  sigset_t old;
  block(&old);
  if (created == 1 || created == 3) {
    if (creating) old = creating_mask;
    creating = 0;
  }
  if (created == 3 || strlen(path) >= INTR_PATH) {
    sigprocmask(SIG_SETMASK, &old, NULL);
    return;
  }
  if (created) {
    for (int i = 0; i < INTR_MAXTMP; i++)
      if (!intr.used[i]) {
        memcpy(intr.tmp[i], path, strlen(path) + 1);
        intr.used[i] = 1;
        break;
      }
  } else {
    for (int i = 0; i < INTR_MAXTMP; i++)
      if (intr.used[i] && !strcmp(intr.tmp[i], path)) intr.used[i] = 0;
  }
  sigprocmask(SIG_SETMASK, &old, NULL);
}

static size_t put(char *buf, size_t n, size_t cap, const char *s) {
  while (*s && n + 1 < cap) buf[n++] = *s++;
  return n;
}

/* Decimal of v (async-signal-safe). */
static size_t put_u(char *buf, size_t n, size_t cap, unsigned long v) {
  char d[24];
  int k = 0;
  do d[k++] = (char)('0' + v % 10), v /= 10;
  while (v);
  while (k && n + 1 < cap) buf[n++] = d[--k];
  return n;
}

static void write_all(int fd, const char *s, size_t n) {
  while (n) {
    ssize_t w = write(fd, s, n);
    if (w <= 0) return;
    s += w, n -= (size_t)w;
  }
}

static void on_signal(int sig) {
  for (int i = 0; i < INTR_MAXTMP; i++)
    if (intr.used[i]) unlink(intr.tmp[i]);
  if (intr.stats_dest[0]) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    long ms = (long)(t.tv_sec - intr.t0.tv_sec) * 1000 + (t.tv_nsec - intr.t0.tv_nsec) / 1000000;
    char buf[sizeof intr.head + 256];
    size_t n = 0;
    memcpy(buf, intr.head, intr.nhead);
    n = intr.nhead;
    n = put_u(buf, n, sizeof buf, (unsigned long)(ms < 0 ? 0 : ms) / 1000);
    n = put(buf, n, sizeof buf, ".");
    char frac[4] = {(char)('0' + ms / 100 % 10), (char)('0' + ms / 10 % 10), (char)('0' + ms % 10), 0};
    n = put(buf, n, sizeof buf, frac);
    n = put(buf, n, sizeof buf, "},\n  \"peak_bytes\": 0,\n  \"events\": {},\n  \"status\": \"interrupted\",\n  \"exit_code\": ");
    n = put_u(buf, n, sizeof buf, (unsigned long)(128 + sig));
    n = put(buf, n, sizeof buf, ",\n  \"message\": \"interrupted by ");
    n = put(buf, n, sizeof buf, sig == SIGINT ? "SIGINT" : "SIGTERM");
    n = put(buf, n, sizeof buf, "\"\n}\n");
    if (!strcmp(intr.stats_dest, "-")) {
      write_all(1, buf, n);
    } else if (!intr.stats_tmp[0]) {
      int fd = open(intr.stats_dest, O_WRONLY | O_TRUNC);
      if (fd >= 0) write_all(fd, buf, n), close(fd);
    } else {
      int fd = open(intr.stats_tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
      if (fd >= 0) {
        write_all(fd, buf, n);
        if (close(fd) != 0 || rename(intr.stats_tmp, intr.stats_dest) != 0) unlink(intr.stats_tmp);
      }
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

void cli_interrupt_init(cdt3_ctx *ctx) {
  clock_gettime(CLOCK_MONOTONIC, &intr.t0);
  cdt3_ctx_set_tmpfile_hook(ctx, tmp_hook, NULL);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* s as a JSON string body (quotes and control characters escaped). */
static size_t put_json(char *buf, size_t n, size_t cap, const char *s) {
  for (const unsigned char *p = (const unsigned char *)s; *p && n + 8 < cap; p++) {
    if (*p == '"' || *p == '\\') {
      buf[n++] = '\\';
      buf[n++] = (char)*p;
    } else if (*p < 0x20) {
      n += (size_t)snprintf(buf + n, cap - n, "\\u%04x", *p);
    } else {
      buf[n++] = (char)*p;
    }
  }
  return n;
}

void cli_interrupt_stats(const char *stats_path, const char *input, const char *algo,
                         uint64_t points_in, uint64_t facets_in) {
  sigset_t old;
  block(&old);
  intr.stats_dest[0] = intr.stats_tmp[0] = 0;
  if (stats_path && strlen(stats_path) < INTR_PATH - 64) {
    const char *dest = stats_path;
    char *real = NULL;
    struct stat sb;
    if (strcmp(stats_path, "-") && lstat(stats_path, &sb) == 0 && S_ISLNK(sb.st_mode) &&
        (real = realpath(stats_path, NULL)) && strlen(real) < INTR_PATH - 64)
      dest = real;
    snprintf(intr.stats_dest, INTR_PATH, "%s", dest);
    /* replaced by a rename unless it exists and is not a regular file */
    if (strcmp(dest, "-") && (stat(dest, &sb) != 0 || S_ISREG(sb.st_mode)))
      snprintf(intr.stats_tmp, INTR_PATH, "%s.tmp-interrupted-%ld", dest, (long)getpid());
    free(real);
    size_t n = put(intr.head, 0, sizeof intr.head, "{\n  \"input\": \"");
    n = put_json(intr.head, n, sizeof intr.head, input);
    n = put(intr.head, n, sizeof intr.head, "\",\n  \"algo\": \"");
    n = put(intr.head, n, sizeof intr.head, algo);
    n = put(intr.head, n, sizeof intr.head, "\",\n  \"points_in\": ");
    n = put_u(intr.head, n, sizeof intr.head, (unsigned long)points_in);
    n = put(intr.head, n, sizeof intr.head, ",\n  \"points_out\": 0,\n  \"tets\": 0,\n  \"facets_in\": ");
    n = put_u(intr.head, n, sizeof intr.head, (unsigned long)facets_in);
    n = put(intr.head, n, sizeof intr.head,
            ",\n  \"facets_merged\": 0,\n  \"steiner\": {\"total\": 0, \"segment\": 0, \"facet\": 0, "
            "\"interior\": 0},\n  \"time_s\": {\"read\": 0, \"prepare\": 0, \"delaunay\": 0, \"segments\": 0, "
            "\"facets\": 0, \"carve\": 0, \"write\": 0, \"total\": ");
    intr.nhead = n;
  }
  sigprocmask(SIG_SETMASK, &old, NULL);
}
