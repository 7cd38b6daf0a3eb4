/* A program built against an installed libcdt3 (by pkg-config and by the
 * CMake package): builds a unit cube in memory, tetrahedralizes it, and reads
 * a file that does not exist. Prints one line the test compares. */
#include <cdt3.h>
#include <stdio.h>

int main(void) {
  cdt3_ctx *ctx = cdt3_ctx_new(NULL, NULL);
  cdt3_plc *plc = NULL;
  if (!ctx || cdt3_plc_new(ctx, &plc)) return 1;
  for (int i = 0; i < 8; i++) {
    double p[3] = {i & 1, (i >> 1) & 1, (i >> 2) & 1};
    if (cdt3_plc_add_point(plc, p, 0, NULL)) return 1;
  }
  static const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; f++) {
    uint32_t size = 4;
    if (cdt3_plc_add_facet(plc, 1, &size, quads[f], 0, NULL, f + 1, NULL)) return 1;
  }
  cdt3_options opt;
  cdt3_options_default(&opt);
  cdt3_mesh *mesh = NULL;
  cdt3_stats st;
  cdt3_status s = cdt3_tetrahedralize(ctx, plc, &opt, &mesh, &st);
  if (s) {
    fprintf(stderr, "consumer: %s\n", cdt3_ctx_error(ctx));
    return 1;
  }
  cdt3_plc *missing = NULL;
  cdt3_status s2 = cdt3_plc_read(ctx, "no-such-file.poly", &missing);
  printf("cdt3 %s: cube %u points, %u tetrahedra, %u faces, %llu Steiner; missing file: status %d\n",
         CDT3_VERSION_STRING, cdt3_mesh_npoints(mesh), cdt3_mesh_ntets(mesh),
         cdt3_mesh_nfaces(mesh), (unsigned long long)st.steiner_total, (int)s2);
  cdt3_mesh_free(mesh);
  cdt3_plc_free(plc);
  cdt3_ctx_free(ctx);
  return 0;
}
