/* cmd_perturb.c -- `cdt3 perturb IN OUT --mode M [--eps E] [--seed S]`:
 * perturbs a PLC's coordinates, keeping its connectivity (algo/perturb). */
#include "cli.h"

#include "perturb.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: cdt3 perturb IN OUT --mode rotate|jitter|float32|snap [--eps E] [--seed S] [-q]\n"
    "Reads the PLC in IN, perturbs its coordinates and writes it to OUT (formats by\n"
    "extension, as cdt3 convert). Facets, holes, regions and markers are kept; only\n"
    "coordinates change. diag is the diagonal of the points' bounding box.\n"
    "\n"
    "  --mode rotate   a random rotation about the box centre; facet hole, volume hole\n"
    "                  and region points turn with the points. Without --eps uniform over\n"
    "                  all rotations; with --eps E a rotation by E radians about a random\n"
    "                  axis. Exactly coplanar axis-aligned facets become, after rounding,\n"
    "                  not exactly coplanar.\n"
    "  --mode jitter   every point coordinate moved by u * E * diag, u uniform in [-1,1)\n"
    "                  (E >= 0 required)\n"
    "  --mode float32  every coordinate rounded to the nearest float32 (E unused)\n"
    "  --mode snap     every point coordinate rounded to the grid of spacing E * diag\n"
    "                  through the origin (E > 0 required); hole and region points kept\n"
    "  --eps E         magnitude (see the modes)\n"
    "  --seed S        seed of the random choices (default 1); same input, mode, E and\n"
    "                  seed give bit-identical output\n"
    "  -q              no summary line on stderr\n"
    "\n"
    "exit codes: 0 done, 2 usage error, 3 bad input file (or coordinates the mode cannot\n"
    "            handle), 4 out of memory, 5 OUT could not be written (no partial file)\n";

int cli_perturb(int argc, char **argv) {
  const char *files[2] = {NULL, NULL};
  int nfiles = 0, have_mode = 0, have_eps = 0, quiet = 0;
  ptb_mode mode = PTB_ROTATE;
  double eps = 0;
  uint64_t seed = 1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(usage, stdout);
      return 0;
    } else if (!strcmp(a, "--mode")) {
      if (ptb_mode_parse(v, &mode))
        return cli_fail(CDT3_EUSAGE, "--mode takes rotate, jitter, float32 or snap");
      have_mode = 1, i++;
    } else if (!strcmp(a, "--eps")) {
      if (cli_parse_double(v, &eps) || eps < 0)
        return cli_fail(CDT3_EUSAGE, "--eps takes a finite number >= 0");
      have_eps = 1, i++;
    } else if (!strcmp(a, "--seed")) {
      if (cli_parse_u64(v, &seed)) return cli_fail(CDT3_EUSAGE, "--seed takes an integer >= 0");
      i++;
    } else if (!strcmp(a, "-q")) {
      quiet = 1;
    } else if (a[0] == '-' && a[1]) {
      return cli_fail(CDT3_EUSAGE, "unknown option '%s' (see cdt3 perturb --help)", a);
    } else if (nfiles < 2) {
      files[nfiles++] = a;
    } else {
      return cli_fail(CDT3_EUSAGE, "more than two file names ('%s')", a);
    }
  }
  if (nfiles != 2 || !have_mode) {
    fputs(usage, stderr);
    return CDT3_EUSAGE;
  }
  if ((mode == PTB_JITTER || mode == PTB_SNAP) && !have_eps)
    return cli_fail(CDT3_EUSAGE, "--mode %s needs --eps", ptb_mode_name(mode));
  if (mode == PTB_SNAP && eps == 0) return cli_fail(CDT3_EUSAGE, "--mode snap needs --eps > 0");

  cli_outputs outs;
  int refused = cli_outputs_one(&outs, files[1]);
  if (!refused) refused = cli_check_clobber(files[0], &outs);
  cdt3_ctx *ctx = refused ? NULL : cli_ctx(quiet ? -1 : 0);
  if (!ctx) {
    cli_outputs_free(&outs);
    return refused ? refused : cli_fail(CDT3_ELIMIT, "out of memory");
  }
  cli_interrupt_init(ctx);
  cdt3_plc *plc = NULL;
  ptb_report rep;
  cdt3_status st = cdt3_plc_read(ctx, files[0], &plc);
  if (!st && (refused = cli_check_clobber(cdt3_plc_points_file(plc), &outs))) {
    cdt3_plc_free(plc);
    cdt3_ctx_free(ctx);
    cli_outputs_free(&outs);
    return refused;
  }
  /* Bad coordinates for the mode are a property of the input: exit 3. */
  if (!st) st = ptb_apply(plc, mode, have_eps ? eps : 0, seed, &rep);
  if (!st) st = cdt3_plc_write(ctx, plc, files[1]);
  cli_outputs_free(&outs);
  if (st)
    fprintf(stderr, "%s\n", cdt3_ctx_error(ctx));
  else if (!quiet)
    fprintf(stderr, "cdt3: %s: %s, %u of %u points moved, at most %.3g (%.3g of the diagonal)\n",
            files[1], ptb_mode_name(mode), rep.nmoved, rep.npoints, rep.max_disp,
            rep.diag > 0 ? rep.max_disp / rep.diag : 0.0);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  return cdt3_exit_code(st);
}
