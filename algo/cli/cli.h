/* cli.h -- shared pieces of the cdt3 command line: one file per subcommand. */
#ifndef CDT3_CLI_H
#define CDT3_CLI_H

#include "cdt3.h"

#include <stdint.h>

/* Each subcommand: argv[0] is the subcommand name; returns the exit code. */
int cli_mesh(int argc, char **argv);
int cli_convert(int argc, char **argv);
int cli_perturb(int argc, char **argv);

/* Prints "cdt3: message" to stderr; returns code. */
int cli_fail(int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Strict number parsing of a whole argument; 0 on success. */
int cli_parse_u64(const char *s, uint64_t *out);
int cli_parse_double(const char *s, double *out);
/* A context whose log sink prints to stderr at verbosity <= verbose (-1 quiet). */
cdt3_ctx *cli_ctx(int verbose);

/* ---- files (cli_files.c) */
/* The output prefix for input in and option -o o (NULL: none): o as given;
 * for o ending in '/', o + NAME.1 (in = .../NAME.ext); without o, in minus
 * its extension plus ".1" (TetGen's naming). malloc'd; NULL out of memory. */
char *cli_out_prefix(const char *in, const char *o);
/* The files a command writes (malloc'd paths). */
typedef struct cli_outputs {
  char *path[16];
  size_t n;
} cli_outputs;
/* PREFIX.ext of every format in formats (CDT3_FMT_*), and stats when not
 * NULL; 0, or CDT3_ELIMIT (message printed). Free with cli_outputs_free even
 * on failure. */
int cli_outputs_mesh(cli_outputs *o, const char *prefix, unsigned formats, const char *stats);
int cli_outputs_one(cli_outputs *o, const char *path);
void cli_outputs_free(cli_outputs *o);
/* CDT3_EUSAGE with "output X is the same file as input Y" when an existing
 * output is the file in (same device and inode, so links and other spellings
 * of the path count); 0 otherwise, also when in is NULL or does not exist. */
int cli_check_clobber(const char *in, const cli_outputs *o);
/* Installs the SIGINT/SIGTERM handler and the library's temporary-file
 * observer on ctx: when interrupted, the temporaries still listed are
 * removed and (after cli_interrupt_stats) the stats JSON is written with
 * "status": "interrupted", then the signal ends the program as usual. */
void cli_interrupt_init(cdt3_ctx *ctx);
/* What the handler writes as stats: to stats_path (NULL: nothing), for
 * input, with algo's name and the counts known so far. */
void cli_interrupt_stats(const char *stats_path, const char *input, const char *algo,
                         uint64_t points_in, uint64_t facets_in);
/* cdt3 mesh's reporting on stderr (cli_report.c): verbose -1 (-q) errors
 * only; 0 warnings, and one line per phase with its time once the run has
 * taken about a second (the first second's lines then come late), with a
 * progress line on a terminal; 1 (-v) every info line at once; 2 (-vv) the
 * debug lines too. time_limit > 0 cancels the meshing beyond it. */
typedef struct cli_report {
  int verbose;
  double t0, time_limit;
  int live;      /* info lines print as they come */
  int tty;       /* stderr is a terminal */
  int bar_shown; /* a progress line is on screen */
  int nheld;
  char held[32][160]; /* info lines of the first second */
} cli_report;
void cli_report_init(cli_report *r, int verbose, double time_limit);
/* A context logging through r; sets opt's progress callback to r's. NULL
 * when out of memory. */
cdt3_ctx *cli_report_ctx(cli_report *r, cdt3_options *opt);
/* An info line of the program's own (printf style). */
void cli_report_line(cli_report *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Clears the progress line (before the program's last lines). */
void cli_report_done(cli_report *r);

#endif
