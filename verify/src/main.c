/* main.c -- the cdt3-verify command line: reads the PLC and the mesh (the
 * verifier's own readers), runs the checks, prints one line per check,
 * optionally writes the JSON certificate. */
#include "vf_json.h"
#include "vf_mesh.h"
#include "vf_hash.h"
#include "vf_input.h"
#include "vf_par.h"
#include "vf_plc.h"
#include "vf_report.h"
#include "vf_verify.h"
#include "vf_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXIT_PASS = 0, EXIT_CHECK = 1, EXIT_USAGE = 2, EXIT_INPUT = 3, EXIT_INTERNAL = 4 };

static const char *HELP =
    "usage: cdt3-verify --plc IN MESHPREFIX [options]\n"
    "       cdt3-verify --plc IN --plc-only\n"
    "\n"
    "Certifies with exact arithmetic (GMP) that the TetGen-format mesh\n"
    "MESHPREFIX.node/.ele[/.face/.edge] (0- or 1-based, any attributes and markers)\n"
    "is a constrained Delaunay tetrahedralization of the PLC IN (.node .poly .smesh\n"
    ".off .stl .ply .obj .mesh; the verifier's own readers, no code of cdt3's).\n"
    "Points of IN with equal coordinates are one point; polygons that collapse\n"
    "then are dropped. MESHPREFIX may also be given as PREFIX.node or PREFIX.ele.\n"
    "\n"
    "Checks, in order; each needs the earlier ones it builds on, else it is SKIP:\n"
    "  P  the PLC is valid, decided exactly from the PLC alone: facets (polygon\n"
    "     facets by their triangulation in their projection) meet only in shared\n"
    "     vertices and segments and do not overlap; no point lies in a facet or a\n"
    "     segment it is not a vertex of; no segment crosses a facet or another\n"
    "     segment; every facet has area. Facets the merge rule would join are\n"
    "     tested as they are. Else INVALID PLC naming the elements and their lines,\n"
    "     exit 3, and no other check runs\n"
    "  V  every input point is a mesh point with bit-identical coordinates; no two\n"
    "     mesh points share coordinates (unused copies of a point the PLC repeats\n"
    "     are allowed); all ids valid\n"
    "  T  every tet has orient3d > 0; faces in at most two tets, oppositely oriented;\n"
    "     tets wind once around every edge (fans: each below a turn, disjoint),\n"
    "     interior vertex stars connected; nothing covered twice (one exact probe\n"
    "     per boundary patch); boundary closed; carved: every boundary triangle is\n"
    "     listed in .face, and every region the mesh leaves out is the outside or\n"
    "     holds a hole point; --hull: boundary a connected convex 2-manifold, mesh\n"
    "     connected (N: every boundary vertex an input point or on a segment/facet)\n"
    "  S  every segment (facet polygon edges and explicit segments) is a chain of\n"
    "     mesh edges through Steiner points within the tolerance, in order; or it\n"
    "     was merged away between two facets coplanar within --merge-tol\n"
    "     (or within --merge-angle of flat); carved: or it meets no closed tet\n"
    "     (outside the closed domain; F: the facet cells beside it absent)\n"
    "  F  every facet (or group of merged facets) is tiled exactly by .face\n"
    "     triangles in its projection: no gap, no overlap, boundary on its segments,\n"
    "     segments and points inside the facet respected\n"
    "  D  every interior face that is not a subface is locally Delaunay (needs V,T)\n"
    "  N  Steiner points classified (segment, facet, interior); compared with\n"
    "     --stats and with cdt3's point-kind column of .node when present\n"
    "  R  region attributes of .ele against the PLC's region points (when both\n"
    "     exist): every cell (tets joined across non-subfaces) has its region's\n"
    "     attribute\n"
    "\n"
    ;
static const char *HELP2 =
    "options:\n"
    "  --plc IN         the input PLC (required)\n"
    "  --json FILE      write the certificate (results, counts, deviations, file\n"
    "                   hashes FNV-1a 64, times) to FILE\n"
    "  --tol T          tolerance for Steiner points off their segment or facet,\n"
    "                   relative to that carrier's own size (segment length, facet\n"
    "                   group's box diagonal), plus 2^-44 of its coordinates'\n"
    "                   magnitude (default 1e-12); the largest deviation is reported\n"
    "  --merge-tol T    coplanarity tolerance of the facet-merge criterion\n"
    "                   (default 1e-8)\n"
    "  --merge-angle D  also merge two facets whose dihedral angle at their\n"
    "                   segment is within D degrees of flat (TetGen 1.5's rule;\n"
    "                   its default -p needs 0.1); default 0.1, cdt3's default;\n"
    "                   0: off\n"
    "  --plc-only       run check P alone on IN (no mesh): exit 0 valid PLC,\n"
    "                   3 invalid (or unreadable)\n"
    "  --hull           the mesh is the CDT of the convex hull (not carved); facets\n"
    "                   are internal constraints\n"
    "  --stats FILE     cdt3's stats JSON: its Steiner counts must match (N)\n"
    "  --ignore-claims  do not use the mesher's claims (PREFIX.claims): search for\n"
    "                   every Steiner point's carrier and every subface's facet as\n"
    "                   for a foreign mesh (the verdict must be the same)\n"
    "  --no-filter      decide every geometric test in exact arithmetic (GMP),\n"
    "                   without the floating-point filters that settle most of\n"
    "                   them first (and tile every facet in full): much slower, the\n"
    "                   same verdict (a check of those shortcuts); deviations\n"
    "                   reported may differ in the last digits\n"
    "  --dump-nondelaunay FILE  write every interior non-subface face found by D\n"
    "                   not strictly Delaunay, one per line: N (violation) or C\n"
    "                   (cospherical tie, allowed), its 3 vertices, the 2 apexes\n"
    "  --threads N      threads for the large loops (default: 2, at most the\n"
    "                   number of processors); the results never depend on it\n"
    "  -q               print only the summary line\n"
    "  -h, --help       this text;  --version  the version\n"
    "\n"
    "exit status: 0 every check passed; 1 a check failed; 2 usage error;\n"
    "3 an input could not be read (message FILE:LINE: what) or the PLC is invalid\n"
    "(P failed: INVALID PLC); 4 out of memory or the certificate could not be\n"
    "written.\n";

static int usage(const char *msg) {
  fprintf(stderr, "cdt3-verify: %s\n(see cdt3-verify --help)\n", msg);
  return EXIT_USAGE;
}

static int parse_double(const char *s, double *out) {
  char *end;
  double v = strtod(s, &end);
  if (end == s || *end || !(v >= 0) || v - v != 0) return -1;
  *out = v;
  return 0;
}

/* --plc-only: check P on the PLC alone. */
static int plc_only(const char *path, vf_opts *opt, const char *json) {
  vf_plcfile pf;
  vf_plc plc;
  vf_mesh mesh;
  vf_state st;
  char err[1200];
  int rc = vf_plcfile_read(&pf, path, err, sizeof err);
  if (rc) {
    fprintf(stderr, "%s\n", err);
    return rc == VF_RD_BAD ? EXIT_INPUT : EXIT_INTERNAL;
  }
  if (vf_plc_from_file(&plc, &pf, path, err, sizeof err)) {
    fprintf(stderr, "cdt3-verify: %s\n", err);
    return EXIT_INTERNAL;
  }
  memset(&mesh, 0, sizeof mesh);
  rc = EXIT_INTERNAL;
  vf_inputs in = {path, "", 0, NULL, 0, 0, 0};
  double t0 = vf_seconds();
  if (vf_fnv1a_file(path, &in.plc_hash)) {
    fprintf(stderr, "%s: cannot read\n", path);
    rc = EXIT_INPUT;
  } else if (vf_run(&st, opt, &plc, &mesh, err, sizeof err)) {
    fprintf(stderr, "cdt3-verify: %s\n", err);
  } else {
    in.time_total = vf_seconds() - t0;
    vf_report_text(stdout, &st, opt->quiet);
    rc = st.res[VF_CP].status == VF_PASS ? EXIT_PASS : EXIT_INPUT;
    if (rc) fprintf(stderr, "cdt3-verify: %s\n", st.res[VF_CP].witness);
    if (json && vf_report_json(json, &st, &in, err, sizeof err)) {
      fprintf(stderr, "cdt3-verify: %s\n", err);
      rc = EXIT_INTERNAL;
    }
  }
  vf_free(&st);
  vf_plc_free(&plc);
  return rc;
}

int main(int argc, char **argv) {
  const char *plc_path = NULL, *prefix = NULL, *json = NULL, *stats = NULL, *dump = NULL;
  vf_opts opt = {.tol_rel = 1e-12, .merge_tol = 1e-8, .merge_angle = 0.1, .threads = 2};
  int ncpu = vf_par_ncpu();
  if (opt.threads > ncpu) opt.threads = ncpu;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    int more = i + 1 < argc;
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      fputs(HELP, stdout);
      fputs(HELP2, stdout);
      return EXIT_PASS;
    } else if (!strcmp(a, "--version")) {
      printf("cdt3-verify %s\n", VF_VERSION);
      return EXIT_PASS;
    } else if (!strcmp(a, "--plc")) {
      if (!more) return usage("--plc needs a file");
      plc_path = argv[++i];
    } else if (!strcmp(a, "--json")) {
      if (!more) return usage("--json needs a file");
      json = argv[++i];
    } else if (!strcmp(a, "--stats")) {
      if (!more) return usage("--stats needs a file");
      stats = argv[++i];
    } else if (!strcmp(a, "--dump-nondelaunay")) {
      if (!more) return usage("--dump-nondelaunay needs a file");
      dump = argv[++i];
    } else if (!strcmp(a, "--tol")) {
      if (!more || parse_double(argv[++i], &opt.tol_rel))
        return usage("--tol needs a number >= 0");
    } else if (!strcmp(a, "--merge-tol")) {
      if (!more || parse_double(argv[++i], &opt.merge_tol))
        return usage("--merge-tol needs a number >= 0");
    } else if (!strcmp(a, "--merge-angle")) {
      if (!more || parse_double(argv[++i], &opt.merge_angle) || opt.merge_angle >= 90)
        return usage("--merge-angle needs a number of degrees from 0 to 90 (0: off)");
    } else if (!strcmp(a, "--threads")) {
      double t;
      if (!more || parse_double(argv[++i], &t) || t < 1 || t > VF_MAXTHREADS || t != (int)t)
        return usage("--threads needs an integer from 1 to 8");
      opt.threads = (int)t;
    } else if (!strcmp(a, "--ignore-claims")) {
      opt.ignore_claims = 1;
    } else if (!strcmp(a, "--no-filter")) {
      opt.no_filter = 1;
    } else if (!strcmp(a, "--plc-only")) {
      opt.plc_only = 1;
    } else if (!strcmp(a, "--hull")) {
      opt.hull = 1;
    } else if (!strcmp(a, "-q")) {
      opt.quiet = 1;
    } else if (a[0] == '-' && a[1]) {
      char msg[256];
      snprintf(msg, sizeof msg, "unknown option %s", a);
      return usage(msg);
    } else {
      if (prefix) return usage("more than one mesh prefix");
      prefix = a;
    }
  }
  if (!plc_path) return usage("--plc IN is required");
  if (opt.plc_only && prefix) return usage("--plc-only takes no mesh prefix");
  if (!prefix && !opt.plc_only) return usage("the mesh prefix is required");
  if (opt.plc_only) return plc_only(plc_path, &opt, json);
  opt.dump_d = dump;

  /* PREFIX.node / PREFIX.ele given: strip the extension */
  char *pfx = malloc(strlen(prefix) + 1);
  if (!pfx) return EXIT_INTERNAL;
  strcpy(pfx, prefix);
  size_t pl = strlen(pfx);
  if (pl > 5 && !strcmp(pfx + pl - 5, ".node")) pfx[pl - 5] = '\0';
  else if (pl > 4 && !strcmp(pfx + pl - 4, ".ele")) pfx[pl - 4] = '\0';

  double t0 = vf_seconds();
  char err[1024];
  int rc = EXIT_INTERNAL;
  vf_input inp;
  vf_json js;
  int have_js = 0;
  vf_state st;
  int have_st = 0;
  vf_inputs in = {plc_path, pfx, 0, NULL, 0, 0, 0};
  int irc = vf_input_read(&inp, plc_path, pfx, opt.threads, json != NULL, err, sizeof err);
  if (irc) {
    fprintf(stderr, "%s\n", err);
    rc = irc == VF_IN_BAD ? EXIT_INPUT : EXIT_INTERNAL;
    goto out;
  }
  in.plc_hash = inp.plc_hash;
  if (inp.has_node) {
    in.node_path = inp.node_path;
    in.node_hash = inp.node_hash;
  }
  if (stats) {
    if (vf_json_read(&js, stats, err, sizeof err)) {
      fprintf(stderr, "%s\n", err);
      rc = EXIT_INPUT;
      goto out;
    }
    have_js = 1;
    opt.stats = &js;
  }
  in.time_read = vf_seconds() - t0;
  have_st = 1;
  if (vf_run(&st, &opt, &inp.plc, &inp.mesh, err, sizeof err)) {
    fprintf(stderr, "cdt3-verify: %s\n", err);
    rc = EXIT_INTERNAL;
    goto out;
  }
  in.time_total = vf_seconds() - t0;
  vf_report_text(stdout, &st, opt.quiet);
  rc = vf_all_pass(&st) ? EXIT_PASS : EXIT_CHECK;
  if (st.res[VF_CP].status == VF_FAIL) { /* not a PLC any mesh can be certified for */
    fprintf(stderr, "cdt3-verify: %s\n", st.res[VF_CP].witness);
    rc = EXIT_INPUT;
  }
  if (rc == EXIT_CHECK && have_js && !opt.hull) { /* a hint only: nothing is decided by it */
    int found;
    if (vf_json_get(&js, "events.carve.no_volume", &found) == 1 && found)
      fprintf(stderr, "cdt3-verify: note: the mesher's stats say it kept the convex hull "
                      "(events.carve.no_volume = 1): such a mesh is verified with --hull\n");
  }
  if (json && vf_report_json(json, &st, &in, err, sizeof err)) {
    fprintf(stderr, "cdt3-verify: %s\n", err);
    rc = EXIT_INTERNAL;
  }
out:
  if (have_st) vf_free(&st);
  if (have_js) vf_json_free(&js);
  vf_input_free(&inp);
  free(pfx);
  return rc;
}
