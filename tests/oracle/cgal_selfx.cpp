// cgal_selfx.cpp -- an independent oracle for the validity of triangle
// surfaces: CGAL 5.5's Polygon_mesh_processing self-intersection test with an
// exact kernel (Debian's libcgal-dev headers; none of cdt3's code).
//
//   cgal-selfx IN.off
//
// Reads an OFF triangle surface, merges points with identical coordinates
// (-0 == +0) into the first, drops the triangles that then repeat a point
// (collapsed), splits every triangle that has a point inside one of its
// edges, exactly or as the rounding of one of its points (a T-junction: the
// edge then passes through that vertex, as cdt3 and cdt3-verify define it) into a fan
// over its corners and those points (split_tjunctions), and asks CGAL whether what is left
// self-intersects: two
// triangles meeting other than in a shared vertex or a shared edge, or a
// triangle whose corners are collinear. Prints one line; exit 0: no
// intersection, 1: intersection (the line names two input face numbers,
// 0-based as in the file), 2: unreadable input.
//
// CGAL's test works on a halfedge mesh. A soup that is not one (an edge in
// three triangles, a pinched vertex, inconsistent orientation) is made one by
// PMP::orient_polygon_soup, which duplicates points; faces that shared such
// a point no longer share it for CGAL, so every pair CGAL then reports is
// decided again here with the same rules on the merged points (CGAL's
// kernel predicates): shared edge -> intersect when the four points are
// coplanar and the two triangles lie on one side of it; shared vertex ->
// when either triangle meets the other's opposite edge; three shared points
// -> the triangles coincide. Pairs CGAL does not report cannot intersect:
// duplicating points only removes sharing, which CGAL then tests in full.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

struct Soup {
  std::vector<std::array<double, 3>> xyz;  // merged points
  std::vector<std::array<size_t, 3>> tri;  // kept triangles over merged points
  std::vector<size_t> orig;                // input face number of each kept triangle
  size_t collapsed = 0;
  std::vector<Point> extra;                // exact centroids of split triangles (ids from xyz.size())
  size_t split = 0;                        // triangles split at points inside their edges
};

// Whitespace-separated tokens with '#' comments.
bool tokens(const char *path, std::vector<std::string> &out) {
  std::ifstream f(path);
  if (!f) return false;
  std::string line;
  while (std::getline(f, line)) {
    size_t h = line.find('#');
    if (h != std::string::npos) line.resize(h);
    std::istringstream s(line);
    std::string t;
    while (s >> t) out.push_back(t);
  }
  return true;
}

bool num(const std::string &s, double &x) {
  char *e;
  errno = 0;
  x = std::strtod(s.c_str(), &e);
  return !errno && *e == 0 && s.size();
}

bool count(const std::string &s, size_t &n) {
  char *e;
  errno = 0;
  unsigned long long v = std::strtoull(s.c_str(), &e, 10);
  n = (size_t)v;
  return !errno && *e == 0 && s.size() && s[0] != '-';
}

// Reads IN into soup; message in err on failure.
bool read_off(const char *path, Soup &soup, std::string &err) {
  std::vector<std::string> t;
  if (!tokens(path, t)) return err = "cannot open", false;
  size_t k = 0, nv, nf, ne;
  if (k < t.size() && t[k] == "OFF") k++;
  if (k + 3 > t.size() || !count(t[k], nv) || !count(t[k + 1], nf) || !count(t[k + 2], ne))
    return err = "bad OFF header", false;
  k += 3;
  std::map<std::array<double, 3>, size_t> at;
  std::vector<size_t> merged(nv);
  for (size_t i = 0; i < nv; i++) {
    std::array<double, 3> p;
    for (int d = 0; d < 3; d++)
      if (k >= t.size() || !num(t[k++], p[d])) return err = "bad vertex " + std::to_string(i), false;
    for (int d = 0; d < 3; d++) p[d] += 0.0;  // -0 -> +0
    auto it = at.find(p);
    if (it == at.end()) {
      it = at.emplace(p, soup.xyz.size()).first;
      soup.xyz.push_back(p);
    }
    merged[i] = it->second;
  }
  for (size_t f = 0; f < nf; f++) {
    size_t n;
    if (k >= t.size() || !count(t[k++], n)) return err = "bad face " + std::to_string(f), false;
    if (n != 3) return err = "face " + std::to_string(f) + " is not a triangle", false;
    std::array<size_t, 3> v;
    for (int c = 0; c < 3; c++) {
      size_t i;
      if (k >= t.size() || !count(t[k++], i) || i >= nv)
        return err = "bad index in face " + std::to_string(f), false;
      v[c] = merged[i];
    }
    // colours or other per-face values up to the end of the face are not
    // separated from the next face by the token stream: OFF files the
    // fuzzer writes carry none
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      soup.collapsed++;
      continue;
    }
    soup.tri.push_back(v);
    soup.orig.push_back(f);
  }
  return true;
}

Point pt(const Soup &s, size_t i) {
  if (i >= s.xyz.size()) return s.extra[i - s.xyz.size()];
  return Point(s.xyz[i][0], s.xyz[i][1], s.xyz[i][2]);
}

// Some point of the open segment AB rounds to Q, coordinate by coordinate
// (round to nearest): the segment meets the box of the reals that round to
// Q, closed at the midpoints between Q and its neighbouring doubles (a zero
// coordinate stands for exactly 0), decided in CGAL's exact numbers; never
// when a coordinate is nonzero and outside [2^-400, 2^400] in magnitude.
bool rounds_to(const std::array<double, 3> &A, const std::array<double, 3> &B, const std::array<double, 3> &Q) {
  typedef K::FT FT;
  for (int d = 0; d < 3; d++)
    for (double x : {A[d], B[d], Q[d]}) {
      double m = std::fabs(x);
      if (m != 0 && (m < 0x1p-400 || m > 0x1p400)) return false;
    }
  FT L(0), U(1);  // the open t-interval (0, 1) first
  bool lopen = true, uopen = true, any = false;
  for (int d = 0; d < 3; d++) {
    if (A[d] == B[d]) {
      if (Q[d] != A[d]) return false;
      continue;
    }
    any = true;
    double hl = 0, hh = 0;
    if (Q[d] != 0) {
      hl = (Q[d] - std::nextafter(Q[d], -INFINITY)) * 0.5;
      hh = (std::nextafter(Q[d], INFINITY) - Q[d]) * 0.5;
    }
    FT len = FT(B[d]) - FT(A[d]);
    FT lo = (FT(Q[d]) - FT(hl) - FT(A[d])) / len, hi = (FT(Q[d]) + FT(hh) - FT(A[d])) / len;
    if (len < 0) std::swap(lo, hi);
    if (lo > L) L = lo, lopen = false;
    if (hi < U) U = hi, uopen = false;
  }
  return any && (L < U || (L == U && !lopen && !uopen));
}

// T-junctions: each triangle with points strictly inside its edges becomes a
// fan over its boundary (corners and those points in order): with points on
// one edge only, the fan from the opposite corner, which is the polygon's one
// triangulation whose triangles all have nonzero area when the points are on
// the edge (the one a facet CDT of the split polygon, cdt3's and the
// verifier's, makes); with points on two or three edges, the fan from its
// exact centroid. Inside: strictly between the ends on every coordinate where they
// differ (equal on the others), and on the edge exactly (collinear, CGAL's
// predicate) or as the rounding of one of its points (rounds_to) -- the rule
// cdt3 and cdt3-verify follow. Candidates: the points sorted by x, each edge
// scans its x-range; the points of an edge are ordered on a coordinate where
// its ends differ.
void split_tjunctions(Soup &s) {
  size_t n = s.xyz.size();
  std::vector<size_t> byx(n);
  for (size_t i = 0; i < n; i++) byx[i] = i;
  std::sort(byx.begin(), byx.end(), [&](size_t a, size_t b) { return s.xyz[a][0] < s.xyz[b][0]; });
  auto inside = [&](size_t a, size_t b, std::vector<size_t> &out) {
    out.clear();
    const auto &A = s.xyz[a], &B = s.xyz[b];
    double lo = std::min(A[0], B[0]), hi = std::max(A[0], B[0]);
    auto it = std::lower_bound(byx.begin(), byx.end(), lo, [&](size_t i, double x) { return s.xyz[i][0] < x; });
    Point pa = pt(s, a), pb = pt(s, b);
    for (; it != byx.end() && s.xyz[*it][0] <= hi; ++it) {
      size_t q = *it;
      if (q == a || q == b) continue;
      const auto &Q = s.xyz[q];
      bool box = true;
      for (int d = 0; d < 3; d++)
        box = box && (A[d] == B[d] ? Q[d] == A[d] : Q[d] > std::min(A[d], B[d]) && Q[d] < std::max(A[d], B[d]));
      if (!box) continue;
      if (CGAL::collinear(pa, pb, pt(s, q)) || rounds_to(A, B, Q)) out.push_back(q);
    }
    int ax = A[0] != B[0] ? 0 : A[1] != B[1] ? 1 : 2;
    double dir = A[ax] < B[ax] ? 1 : -1;
    std::sort(out.begin(), out.end(), [&](size_t x, size_t y) {  // along a -> b
      double u = dir * s.xyz[x][ax], v = dir * s.xyz[y][ax];
      return u != v ? u < v : x < y;
    });
  };
  std::vector<std::array<size_t, 3>> tri;
  std::vector<size_t> orig, on, ring;
  for (size_t t = 0; t < s.tri.size(); t++) {
    const auto &v = s.tri[t];
    ring.clear();
    for (int c = 0; c < 3; c++) {
      ring.push_back(v[c]);
      inside(v[c], v[(c + 1) % 3], on);
      ring.insert(ring.end(), on.begin(), on.end());
    }
    if (ring.size() == 3) {
      tri.push_back(v);
      orig.push_back(s.orig[t]);
      continue;
    }
    s.split++;
    int edges = 0, ce = 0;
    for (int c = 0; c < 3; c++) {
      inside(v[c], v[(c + 1) % 3], on);
      if (!on.empty()) edges++, ce = c;
    }
    if (edges == 1) { /* the fan from the opposite corner: the polygon's one triangulation */
      inside(v[ce], v[(ce + 1) % 3], on);
      size_t o = v[(ce + 2) % 3], prev = v[ce];
      on.push_back(v[(ce + 1) % 3]);
      for (size_t q : on) {
        tri.push_back({prev, q, o});
        orig.push_back(s.orig[t]);
        prev = q;
      }
      continue;
    }
    size_t g = s.xyz.size() + s.extra.size();
    s.extra.push_back(CGAL::centroid(pt(s, v[0]), pt(s, v[1]), pt(s, v[2])));
    for (size_t i = 0; i < ring.size(); i++) {
      tri.push_back({g, ring[i], ring[(i + 1) % ring.size()]});
      orig.push_back(s.orig[t]);
    }
  }
  s.tri.swap(tri);
  s.orig.swap(orig);
}

// The rules of CGAL's pairwise test, on the merged points.
bool pair_intersects(const Soup &s, size_t a, size_t b) {
  const auto &t1 = s.tri[a], &t2 = s.tri[b];
  int shared = 0, i1 = -1, j1 = -1;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      if (t1[i] == t2[j]) shared++, i1 = i, j1 = j;
  K::Triangle_3 T1(pt(s, t1[0]), pt(s, t1[1]), pt(s, t1[2]));
  K::Triangle_3 T2(pt(s, t2[0]), pt(s, t2[1]), pt(s, t2[2]));
  if (shared == 3) return true;
  if (shared == 2) {
    size_t c = 0, d = 0;  // the corners off the shared edge
    for (int i = 0; i < 3; i++) {
      if (t1[i] != t2[0] && t1[i] != t2[1] && t1[i] != t2[2]) c = t1[i];
      if (t2[i] != t1[0] && t2[i] != t1[1] && t2[i] != t1[2]) d = t2[i];
    }
    size_t e[2], n = 0;
    for (int i = 0; i < 3; i++)
      if (t1[i] != c) e[n++] = t1[i];
    Point p = pt(s, e[0]), q = pt(s, e[1]), r = pt(s, c), u = pt(s, d);
    return CGAL::coplanar(p, q, r, u) && CGAL::coplanar_orientation(p, q, r, u) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    K::Segment_3 s1(pt(s, t1[(i1 + 1) % 3]), pt(s, t1[(i1 + 2) % 3]));
    K::Segment_3 s2(pt(s, t2[(j1 + 1) % 3]), pt(s, t2[(j1 + 2) % 3]));
    return CGAL::do_intersect(T1, s2) || CGAL::do_intersect(T2, s1);
  }
  return CGAL::do_intersect(T1, T2);
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help")) {
    std::fprintf(argc == 2 ? stdout : stderr, "usage: cgal-selfx IN.off\n");
    return argc == 2 ? 0 : 2;
  }
  Soup soup;
  std::string err;
  if (!read_off(argv[1], soup, err)) {
    std::fprintf(stderr, "cgal-selfx: %s: %s\n", argv[1], err.c_str());
    return 2;
  }
  for (size_t f = 0; f < soup.tri.size(); f++) {
    const auto &v = soup.tri[f];
    if (CGAL::collinear(pt(soup, v[0]), pt(soup, v[1]), pt(soup, v[2]))) {
      std::printf("intersect %zu %zu degenerate (collinear corners), %zu collapsed dropped\n",
                  soup.orig[f], soup.orig[f], soup.collapsed);
      return 1;
    }
  }
  // a corner that is the rounding of a point of the opposite edge: by the
  // T-junction rule that edge passes through it, so the triangle passes
  // through its corner twice (degenerate, as cdt3 refuses it)
  for (size_t f = 0; f < soup.tri.size(); f++) {
    const auto &v = soup.tri[f];
    for (int c = 0; c < 3; c++) {
      const auto &A = soup.xyz[v[(c + 1) % 3]], &B = soup.xyz[v[(c + 2) % 3]], &Q = soup.xyz[v[c]];
      bool between = true;
      for (int d = 0; d < 3; d++)
        between = between && (A[d] == B[d] ? Q[d] == A[d] : Q[d] > std::min(A[d], B[d]) && Q[d] < std::max(A[d], B[d]));
      if (between && rounds_to(A, B, Q)) {
        std::printf("intersect %zu %zu degenerate (a corner on the opposite edge within rounding), %zu collapsed dropped\n",
                    soup.orig[f], soup.orig[f], soup.collapsed);
        return 1;
      }
    }
  }
  split_tjunctions(soup);  // (the fans' centroids are strictly inside: no triangle collinear)
  std::vector<Point> points;
  for (size_t i = 0; i < soup.xyz.size() + soup.extra.size(); i++) points.push_back(pt(soup, i));
  std::vector<std::vector<size_t>> polys;
  for (const auto &v : soup.tri) polys.push_back({v[0], v[1], v[2]});
  bool exact_combinatorics = true;
  if (!PMP::is_polygon_soup_a_polygon_mesh(polys)) exact_combinatorics = PMP::orient_polygon_soup(points, polys);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polys, mesh);
  if (mesh.number_of_faces() != polys.size()) {
    std::fprintf(stderr, "cgal-selfx: %s: %zu of %zu triangles became mesh faces\n", argv[1],
                 (size_t)mesh.number_of_faces(), polys.size());
    return 2;
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  for (const auto &fp : pairs) {
    size_t a = (size_t)fp.first, b = (size_t)fp.second;
    if (exact_combinatorics || pair_intersects(soup, a, b)) {
      if (soup.orig[a] > soup.orig[b]) std::swap(a, b);
      if (soup.orig[a] == soup.orig[b]) continue;  // two parts of one split triangle: never
      std::printf("intersect %zu %zu (%zu pairs reported by CGAL), %zu collapsed dropped, %zu split\n",
                  soup.orig[a], soup.orig[b], pairs.size(), soup.collapsed, soup.split);
      return 1;
    }
  }
  std::printf("none: %zu triangles, %zu collapsed dropped, %zu split at T-junctions, %zu CGAL pairs shared merged points only\n",
              soup.tri.size(), soup.collapsed, soup.split, pairs.size());
  return 0;
}
