/* cmd_mesh.c -- `cdt3 mesh IN [-o PREFIX] [options]`. */
#include "cli.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char usage[] =
    "usage: cdt3 mesh IN [-o PREFIX] [options]\n"
    "Builds the constrained Delaunay tetrahedralization of the PLC in IN and writes\n"
    "PREFIX.node/.ele/.face/.edge (default PREFIX: IN without its extension, plus .1).\n"
    "\n"
    "  -o PREFIX           output prefix; one ending in / is a folder: DIR/NAME.1 for\n"
    "                      IN = .../NAME.ext. No output may be an input file (exit 2)\n"
    "  --algo new|classic  facet recovery of Si 2008 (new, default) or the TetGen 1.4.2\n"
    "                      baseline (classic: merges triangles by 1.4.2's own test)\n"
    "  --merge-tol T       merge adjacent facets coplanar within relative tolerance T\n"
    "                      (default 1e-8)\n"
    "  --merge-angle A     also merge two adjacent triangles whose dihedral angle is\n"
    "                      within A degrees of flat (default 0.1, TetGen -p's rule;\n"
    "                      0: off). Either rule only joins a group whose vertices stay\n"
    "                      within max(T, sin A) x its size of one plane, so a chain\n"
    "                      of nearly flat pairs never drifts into a curved facet. Why\n"
    "                      0.1: on 167 corpus and fetched models it certifies the same\n"
    "                      140 as --merge-angle 0 and needs 6,555 Steiner points\n"
    "                      instead of 17,563 (CAD triangle fans in float STL are not\n"
    "                      coplanar within 1e-8; their segments are not Delaunay\n"
    "                      edges), none more on any model; 0.5 saves another 11% but\n"
    "                      drops creases TetGen keeps. cdt3-verify needs the same\n"
    "                      --merge-tol and --merge-angle (its defaults are these)\n"
    "  --no-merge          never merge facets\n"
    "  --seed S            seed of every random choice (default 1); same input, options\n"
    "                      and seed give bit-identical output\n"
    "  --max-steiner N     stop with exit 4 beyond N Steiner points in all (default: no\n"
    "                      limit but an internal bound on facet refinement, 5 x (points +\n"
    "                      subfaces), at least 2000); bounds points and changes nothing else\n"
    "  --keep-hull         keep the CDT of the convex hull (facets become internal\n"
    "                      constraints) instead of carving the domain\n"
    "  --threads N         threads for the Delaunay phase (default 1) of inputs of only\n"
    "                      points, or of at least 65536 points; the other phases run\n"
    "                      on one thread. The output does not depend on N\n"
    "  --format LIST       comma-separated (default tetgen):\n"
    "                        tetgen     PREFIX.node/.ele/.face/.edge\n"
    "                        neigh      PREFIX.neigh, each tet's neighbours (TetGen)\n"
    "                        vtu        PREFIX.vtu (tetrahedra) and PREFIX.face.vtu\n"
    "                                   (subfaces with their facet markers), binary\n"
    "                                   (zlib, as VTK writes; ParaView, meshio)\n"
    "                        vtu-ascii  the same two files as ASCII\n"
    "                        mesh       PREFIX.mesh (Medit)\n"
    "  -n, --neigh         also write PREFIX.neigh (as --format ...,neigh)\n"
    "  -z, --zero-based    number the TetGen files' points, tets, faces and edges\n"
    "                      from 0 (TetGen -z); .vtu is always 0-based, .mesh 1-based\n"
    "  --stats FILE.json   write run statistics (also on failure, and with status\n"
    "                      \"interrupted\" on SIGINT or SIGTERM); - is standard output\n"
    "  --time-limit S      cancel meshing after S seconds: exit 6, no mesh written\n"
    "  -q                  quiet: errors only\n"
    "  -v, -vv             verbose: every phase's line at once / also debug detail\n"
    "                      (default: warnings; runs over about a second print a line\n"
    "                      per phase with its time, on a terminal with progress)\n"
    "\n"
    "exit codes: 0 done, 1 meshing failed, 2 usage, 3 bad input, 4 resource limit,\n"
    "            5 output not written, 6 cancelled (--time-limit)\n";

static int parse_formats(const char *s, unsigned *out) {
  unsigned f = 0;
  while (*s) {
    const char *e = strchr(s, ',');
    size_t n = e ? (size_t)(e - s) : strlen(s);
    if (n == 6 && !strncmp(s, "tetgen", 6))
      f |= CDT3_FMT_TETGEN;
    else if (n == 3 && !strncmp(s, "vtu", 3))
      f |= CDT3_FMT_VTU;
    else if (n == 9 && !strncmp(s, "vtu-ascii", 9))
      f |= CDT3_FMT_VTU_ASCII;
    else if (n == 4 && !strncmp(s, "mesh", 4))
      f |= CDT3_FMT_MEDIT;
    else if (n == 5 && !strncmp(s, "neigh", 5))
      f |= CDT3_FMT_NEIGH;
    else
      return 1;
    s += n + (e ? 1 : 0);
  }
  *out = f;
  return f && !((f & CDT3_FMT_VTU) && (f & CDT3_FMT_VTU_ASCII)) ? 0 : 1;
}

int cli_mesh(int argc, char **argv) {
  cdt3_options opt;
  cdt3_options_default(&opt);
  const char *in = NULL, *prefix = NULL, *stats_path = NULL;
  unsigned formats = CDT3_FMT_TETGEN, extra = 0;
  int verbose = 0;
  double time_limit = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    uint64_t u;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(usage, stdout);
      return 0;
    } else if (!strcmp(a, "-o")) {
      if (!v) return cli_fail(CDT3_EUSAGE, "-o needs a prefix");
      prefix = v, i++;
    } else if (!strcmp(a, "--algo")) {
      if (v && !strcmp(v, "new"))
        opt.algo = CDT3_ALGO_NEW;
      else if (v && !strcmp(v, "classic"))
        opt.algo = CDT3_ALGO_CLASSIC;
      else
        return cli_fail(CDT3_EUSAGE, "--algo takes 'new' or 'classic'");
      i++;
    } else if (!strcmp(a, "--merge-tol")) {
      if (cli_parse_double(v, &opt.merge_tol) || opt.merge_tol < 0)
        return cli_fail(CDT3_EUSAGE, "--merge-tol takes a number >= 0");
      opt.merge = 1, i++;
    } else if (!strcmp(a, "--merge-angle")) {
      if (cli_parse_double(v, &opt.merge_angle) || !(opt.merge_angle >= 0 && opt.merge_angle < 90))
        return cli_fail(CDT3_EUSAGE, "--merge-angle takes degrees from 0 (off) to below 90");
      opt.merge = 1, i++;
    } else if (!strcmp(a, "--no-merge")) {
      opt.merge = 0;
    } else if (!strcmp(a, "--seed")) {
      if (cli_parse_u64(v, &opt.seed)) return cli_fail(CDT3_EUSAGE, "--seed takes an integer >= 0");
      i++;
    } else if (!strcmp(a, "--max-steiner")) {
      if (cli_parse_u64(v, &opt.max_steiner))
        return cli_fail(CDT3_EUSAGE, "--max-steiner takes an integer >= 0");
      i++;
    } else if (!strcmp(a, "--keep-hull")) {
      opt.keep_hull = 1;
    } else if (!strcmp(a, "--threads")) {
      if (cli_parse_u64(v, &u) || u < 1 || u > 256)
        return cli_fail(CDT3_EUSAGE, "--threads takes an integer from 1 to 256");
      opt.threads = (int)u, i++;
    } else if (!strcmp(a, "--format")) {
      if (!v || parse_formats(v, &formats))
        return cli_fail(CDT3_EUSAGE, "--format takes a list of tetgen, neigh, vtu or vtu-ascii, mesh");
      i++;
    } else if (!strcmp(a, "-n") || !strcmp(a, "--neigh")) {
      extra |= CDT3_FMT_NEIGH;
    } else if (!strcmp(a, "-z") || !strcmp(a, "--zero-based")) {
      extra |= CDT3_WRITE_ZERO_BASED;
    } else if (!strcmp(a, "--stats")) {
      if (!v) return cli_fail(CDT3_EUSAGE, "--stats needs a file name");
      stats_path = v, i++;
    } else if (!strcmp(a, "--time-limit")) {
      if (cli_parse_double(v, &time_limit) || time_limit <= 0)
        return cli_fail(CDT3_EUSAGE, "--time-limit takes a number of seconds > 0");
      i++;
    } else if (!strcmp(a, "-q")) {
      verbose = -1;
    } else if (!strcmp(a, "-v")) {
      verbose = verbose < 1 ? 1 : 2;
    } else if (!strcmp(a, "-vv")) {
      verbose = 2;
    } else if (a[0] == '-' && a[1]) {
      return cli_fail(CDT3_EUSAGE, "unknown option '%s' (see cdt3 mesh --help)", a);
    } else if (!in) {
      in = a;
    } else {
      return cli_fail(CDT3_EUSAGE, "more than one input file ('%s' and '%s')", in, a);
    }
  }
  if (!in) {
    fputs(usage, stderr);
    return CDT3_EUSAGE;
  }
  char *owned_prefix = cli_out_prefix(in, prefix);
  if (!owned_prefix) return cli_fail(CDT3_ELIMIT, "out of memory");
  prefix = owned_prefix;
  cli_outputs outs;
  int refused = cli_outputs_mesh(&outs, prefix, formats | extra, stats_path);
  if (!refused) refused = cli_check_clobber(in, &outs);
  cli_report rep;
  cli_report_init(&rep, verbose, time_limit);
  cdt3_ctx *ctx = refused ? NULL : cli_report_ctx(&rep, &opt);
  if (!ctx) {
    cli_outputs_free(&outs);
    free(owned_prefix);
    return refused ? refused : cli_fail(CDT3_ELIMIT, "out of memory");
  }
  cli_interrupt_init(ctx);
  const char *algo_name = opt.algo == CDT3_ALGO_CLASSIC ? "classic" : "new";
  cli_interrupt_stats(stats_path, in, algo_name, 0, 0);
  cdt3_stats st;
  memset(&st, 0, sizeof st);
  cdt3_plc *plc = NULL;
  cdt3_mesh *mesh = NULL;
  double t0 = cdt3_seconds();
  cdt3_status status = cdt3_plc_read(ctx, in, &plc);
  double t_read = cdt3_seconds() - t0;
  if (!status) {
    int r = cli_check_clobber(cdt3_plc_points_file(plc), &outs);
    if (r) {
      cdt3_plc_free(plc);
      cdt3_ctx_free(ctx);
      cli_outputs_free(&outs);
      free(owned_prefix);
      return r;
    }
    cli_interrupt_stats(stats_path, in, algo_name, cdt3_plc_npoints(plc), cdt3_plc_nfacets(plc));
    cli_report_line(&rep, "read: %.3f s (%u points, %u facets)", t_read, cdt3_plc_npoints(plc),
                    cdt3_plc_nfacets(plc));
  }
  if (!status) status = cdt3_tetrahedralize(ctx, plc, &opt, &mesh, &st);
  st.time_read = t_read;
  if (!status) {
    double t1 = cdt3_seconds();
    status = cdt3_mesh_write(ctx, mesh, prefix, formats | extra);
    st.time_write = cdt3_seconds() - t1;
    if (!status) cli_report_line(&rep, "write: %.3f s", st.time_write);
  }
  cli_report_done(&rep);
  st.time_total = cdt3_seconds() - t0;
  if (st.peak_bytes < cdt3_ctx_peak_bytes(ctx)) st.peak_bytes = cdt3_ctx_peak_bytes(ctx);
  char cancel_msg[600];
  const char *msg = status ? cdt3_ctx_error(ctx) : "";
  if (status == CDT3_ECANCEL) { /* the CLI's callback cancels only for --time-limit */
    snprintf(cancel_msg, sizeof cancel_msg, "%s (--time-limit %g s reached)", msg, time_limit);
    msg = cancel_msg;
  }
  if (status) fprintf(stderr, "%s\n", msg);
  if (stats_path) {
    /* The stats file reports this run's outcome, so it carries the error text. */
    char saved[640];
    snprintf(saved, sizeof saved, "%s", msg);
    cdt3_status s2 = cdt3_stats_write_json(ctx, &st, stats_path, in, opt.algo, status, saved);
    cli_interrupt_stats(NULL, NULL, NULL, 0, 0); /* written: an interrupt now leaves it */
    if (s2) {
      fprintf(stderr, "%s\n", cdt3_ctx_error(ctx));
      if (!status) status = s2;
    }
  }
  if (!status && verbose >= 0)
    fprintf(stderr, "cdt3: %s: %llu points (%llu Steiner), %llu tetrahedra in %.3f s\n", prefix,
            (unsigned long long)st.points_out, (unsigned long long)st.steiner_total,
            (unsigned long long)st.tets, st.time_total);
  cdt3_mesh_free(mesh);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  cli_outputs_free(&outs);
  free(owned_prefix);
  return cdt3_exit_code(status);
}
