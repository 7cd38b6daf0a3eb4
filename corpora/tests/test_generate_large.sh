#!/usr/bin/env bash
# test_generate_large.sh -- corpora/generate-large: deterministic (two runs,
# identical bytes), the counts of the series (10*4^k+2 points, 20*4^k
# triangles), every surface a closed, consistently outward oriented 2-manifold
# (each directed edge once, its reverse once; positive volume), read by
# `cdt3 convert` and by tetgen. Only k = 4 and 5 here: the larger ones take the same code.
set -euo pipefail
PY=/usr/bin/python3
src=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:?CDT3_BIN must point at the build bin folder}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$PY" "$src/corpora/generate-large" "$tmp/a" --only bumpy_sphere_4 >/dev/null
"$PY" "$src/corpora/generate-large" "$tmp/b" --only bumpy_sphere_4 >/dev/null
diff -r "$tmp/a" "$tmp/b" >/dev/null || fail "two runs differ"
"$PY" "$src/corpora/generate-large" "$tmp/a" --only bumpy_sphere_5 >/dev/null
[ "$("$PY" "$src/corpora/generate-large" --list | wc -l)" -eq 4 ] || fail "--list: not 4 instances"
"$PY" - "$tmp/a" <<'PYEOF' || fail "a surface is not what the series promises"
import csv, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "MANIFEST.tsv")), delimiter="\t"))
assert [r["file"] for r in rows] == ["bumpy_sphere_5.off"], rows  # the last run's list
for k in (4, 5):
    lines = [l for l in open(os.path.join(d, "bumpy_sphere_%d.off" % k)) if not l.startswith("#")]
    assert lines[0].strip() == "OFF"
    nv, nt, _ = map(int, lines[1].split())
    assert nv == 10 * 4 ** k + 2 and nt == 20 * 4 ** k, (k, nv, nt)
    pts = [tuple(map(float, l.split())) for l in lines[2:2 + nv]]
    tris = [tuple(map(int, l.split()[1:])) for l in lines[2 + nv:2 + nv + nt]]
    assert len(set(pts)) == nv, "repeated point"
    edges = {}
    vol = 0.0
    for a, b, c in tris:
        for e in ((a, b), (b, c), (c, a)):
            edges[e] = edges.get(e, 0) + 1
        A, B, C = pts[a], pts[b], pts[c]
        vol += (A[0] * (B[1] * C[2] - B[2] * C[1]) - A[1] * (B[0] * C[2] - B[2] * C[0])
                + A[2] * (B[0] * C[1] - B[1] * C[0])) / 6
    assert all(n == 1 and edges.get((y, x)) == 1 for (x, y), n in edges.items()), "not a closed manifold"
    assert vol > 3.0, vol
    r = [sum(c * c for c in p) ** 0.5 for p in pts]
    assert 0.64 < min(r) and max(r) < 1.36, (min(r), max(r))
PYEOF
for k in 4 5; do
  "$bin/cdt3" convert "$tmp/a/bumpy_sphere_$k.off" "$tmp/b$k.poly" 2>"$tmp/err" ||
    fail "cdt3 convert bumpy_sphere_$k.off: $(head -1 "$tmp/err")"
done
# TetGen's OFF reader (no comment lines) must take it too: it is the bench's peer.
if command -v tetgen >/dev/null; then
  ln -s "$tmp/a/bumpy_sphere_4.off" "$tmp/t4.off"
  (cd "$tmp" && tetgen -pO0Q t4.off >/dev/null 2>&1) || fail "tetgen -pO0 bumpy_sphere_4.off"
  [ -s "$tmp/t4.1.ele" ] || fail "tetgen wrote no mesh of bumpy_sphere_4.off"
else
  echo "note: tetgen not installed; its reading of the files not checked"
fi
echo "test_generate_large: deterministic, counts, closed and outward, read by cdt3"
