/* main.c -- `cdt3`: subcommand dispatch, --help, --version. */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3 <command> [options]\n"
    "\n"
    "Constrained Delaunay tetrahedralization of 3D piecewise linear complexes.\n"
    "\n"
    "commands:\n"
    "  mesh IN [-o PREFIX] [options]  tetrahedralize the PLC in IN (see cdt3 mesh --help)\n"
    "  convert IN OUT                 convert a PLC between formats (by extension)\n"
    "  perturb IN OUT --mode M        perturb a PLC's coordinates: rotate, jitter, float32,\n"
    "                                 snap (see cdt3 perturb --help)\n"
    "  help                           this text\n"
    "\n"
    "input formats:  .node .poly .smesh .off .stl .ply .obj .mesh\n"
    "output formats: PLC .poly .smesh .off .node; meshes TetGen .node/.ele/.face/.edge\n"
    "                (.neigh with -n), VTK .vtu and .face.vtu (binary or ASCII), Medit .mesh\n"
    "\n"
    "exit codes: 0 done, 1 meshing failed, 2 usage error, 3 bad input file or invalid PLC,\n"
    "            4 a resource limit (memory, --max-steiner), 5 an output file could not be written,\n"
    "            6 cancelled (cdt3 mesh --time-limit)\n"
    "\n"
    "  --version  print the version\n";

int cli_fail(int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("cdt3: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  return code;
}

int cli_parse_u64(const char *s, uint64_t *out) {
  if (!s || !*s || *s == '-' || *s == '+') return 1;
  char *end;
  errno = 0;
  unsigned long long v = strtoull(s, &end, 10);
  if (errno || *end) return 1;
  *out = v;
  return 0;
}

int cli_parse_double(const char *s, double *out) {
  if (!s || !*s) return 1;
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (errno || *end || !isfinite(v)) return 1;
  *out = v;
  return 0;
}

static void log_stderr(void *ud, int level, const char *line) {
  int verbose = *(int *)ud;
  if (level <= verbose) fprintf(stderr, "%s%s\n", level == 0 ? "cdt3: warning: " : "cdt3: ", line);
}

cdt3_ctx *cli_ctx(int verbose) {
  static int level; /* the CLI's one setting for its log sink; the library has no globals */
  level = verbose;
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  if (ctx) cdt3_ctx_set_log(ctx, log_stderr, &level);
  return ctx;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fputs(usage, stderr);
    return CDT3_EUSAGE;
  }
  const char *cmd = argv[1];
  if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
    fputs(usage, stdout);
    return 0;
  }
  if (!strcmp(cmd, "--version")) {
    printf("cdt3 %s\n", CDT3_VERSION_STRING);
    return 0;
  }
  if (!strcmp(cmd, "mesh")) return cli_mesh(argc - 1, argv + 1);
  if (!strcmp(cmd, "convert")) return cli_convert(argc - 1, argv + 1);
  if (!strcmp(cmd, "perturb")) return cli_perturb(argc - 1, argv + 1);
  fprintf(stderr, "cdt3: unknown command '%s'\n\n%s", cmd, usage);
  return CDT3_EUSAGE;
}
