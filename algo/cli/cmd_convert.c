/* cmd_convert.c -- `cdt3 convert IN OUT`. */
#include "cli.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3 convert IN OUT\n"
    "Reads the PLC in IN and writes it to OUT; both formats come from the extensions\n"
    "(read: .node .poly .smesh .off .stl .ply .obj .mesh; write: .poly .smesh .off .node).\n"
    "OUT appears only when written completely; it may not be IN or the .node file IN\n"
    "takes its points from (exit 2).\n";

int cli_convert(int argc, char **argv) {
  if (argc == 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
    fputs(usage, stdout);
    return 0;
  }
  if (argc != 3) {
    fputs(usage, stderr);
    return CDT3_EUSAGE;
  }
  cli_outputs outs;
  int st = cli_outputs_one(&outs, argv[2]);
  if (!st) st = cli_check_clobber(argv[1], &outs);
  cdt3_ctx *ctx = st ? NULL : cli_ctx(0);
  if (!ctx) {
    cli_outputs_free(&outs);
    return st ? st : cli_fail(CDT3_ELIMIT, "out of memory");
  }
  cli_interrupt_init(ctx);
  cdt3_plc *plc = NULL;
  st = cdt3_plc_read(ctx, argv[1], &plc);
  if (!st) st = cli_check_clobber(cdt3_plc_points_file(plc), &outs);
  if (!st) {
    st = cdt3_plc_write(ctx, plc, argv[2]);
    if (st) fprintf(stderr, "%s\n", cdt3_ctx_error(ctx));
  } else if (st != CDT3_EUSAGE) {
    fprintf(stderr, "%s\n", cdt3_ctx_error(ctx));
  }
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  cli_outputs_free(&outs);
  return cdt3_exit_code(st);
}
