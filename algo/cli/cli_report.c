/* cli_report.c -- what `cdt3 mesh` tells the user on stderr while it runs
 * (cli.h): warnings at once; the library's info lines (one per phase, with
 * its time) and the program's own (read, write) only once a run has taken
 * about a second, the first second's lines then printed late; on a terminal
 * a line showing the phase and its progress; debug lines with -vv only. */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* A run shorter than this prints no phase lines (unless -v). */
#define REPORT_AFTER_S 1.0

static void clear_bar(cli_report *r) {
  if (r->bar_shown) {
    fputs("\r\033[K", stderr);
    r->bar_shown = 0;
  }
}

static void emit(cli_report *r, const char *line) {
  clear_bar(r);
  fprintf(stderr, "cdt3: %s\n", line);
}

/* Goes live once the run has taken REPORT_AFTER_S: the held lines first. */
static void maybe_live(cli_report *r) {
  if (r->live || r->verbose < 0 || cdt3_seconds() - r->t0 < REPORT_AFTER_S) return;
  r->live = 1;
  for (int i = 0; i < r->nheld; i++) emit(r, r->held[i]);
  r->nheld = 0;
}

static void info(cli_report *r, const char *line) {
  if (r->verbose < 0) return;
  maybe_live(r);
  if (r->live) {
    emit(r, line);
  } else if (r->nheld < (int)(sizeof r->held / sizeof r->held[0])) {
    size_t n = strlen(line);
    if (n >= sizeof r->held[0]) n = sizeof r->held[0] - 1; /* a long note: its start */
    memcpy(r->held[r->nheld], line, n);
    r->held[r->nheld++][n] = '\0';
  }
}

static void log_sink(void *ud, int level, const char *line) {
  cli_report *r = ud;
  if (level == 0) {
    if (r->verbose < 0) return;
    clear_bar(r);
    fprintf(stderr, "cdt3: warning: %s\n", line);
  } else if (level == 1) {
    info(r, line);
  } else if (level <= r->verbose) {
    emit(r, line);
  }
}

static int progress(void *ud, const char *phase, double fraction) {
  cli_report *r = ud;
  if (r->time_limit > 0 && cdt3_seconds() - r->t0 > r->time_limit) return 1;
  maybe_live(r);
  if (r->tty && r->live && r->verbose >= 0 && fraction < 1) {
    fprintf(stderr, "\r\033[Kcdt3: %s %3.0f%%", phase, 100 * fraction);
    fflush(stderr);
    r->bar_shown = 1;
  }
  return 0;
}

void cli_report_init(cli_report *r, int verbose, double time_limit) {
  memset(r, 0, sizeof *r);
  r->verbose = verbose;
  r->time_limit = time_limit;
  r->t0 = cdt3_seconds();
  r->live = verbose >= 1;
  r->tty = isatty(fileno(stderr));
}

cdt3_ctx *cli_report_ctx(cli_report *r, cdt3_options *opt) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  if (ctx) cdt3_ctx_set_log(ctx, log_sink, r);
  opt->progress = progress;
  opt->progress_ud = r;
  return ctx;
}

void cli_report_line(cli_report *r, const char *fmt, ...) {
  char line[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  info(r, line);
}

void cli_report_done(cli_report *r) { clear_bar(r); }
