#!/usr/bin/env bash
# test_fetch.sh -- scripts/fetch-corpora offline: `apt-get` and `npm` are
# replaced by stubs serving a .deb and an npm tarball built here, so the whole
# path (download, dpkg-deb -x, a member of an inner tarball, the bunny,
# Medit and OpenSCAD conversions (`openscad` a stub too), cdt3 convert, the checks, the manifest, listing the team
# corpora) runs without the network. An unavailable package must be reported
# and the rest still fetched (exit 1); a second run must download nothing.
set -euo pipefail
PY=/usr/bin/python3
export CDT3_SRC=${CDT3_SRC:-$(pwd)}
bin=${CDT3_BIN:?CDT3_BIN must point at the build bin folder}
command -v dpkg-deb >/dev/null || { echo "SKIP: no dpkg-deb"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A package "fakecorpus" with a cube OFF, a tarball holding a tetrahedron OFF,
# and a Medit mesh of two hexahedra of different materials.
pk=$tmp/pkg
mkdir -p "$pk/DEBIAN" "$pk/usr/share/fake" "$tmp/inner/data/meshes"
printf 'Package: fakecorpus\nVersion: 1.2-3\nArchitecture: all\nMaintainer: test <t@example.invalid>\nDescription: test data\n' > "$pk/DEBIAN/control"
cat > "$pk/usr/share/fake/cube.off" <<'CUBE'
OFF
8 6 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 1 2 6 5
4 2 3 7 6
4 3 0 4 7
CUBE
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > "$tmp/inner/data/meshes/tet.off"
tar czf "$pk/usr/share/fake/data.tar.gz" -C "$tmp/inner" data
{
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n12\n'
  for x in 0 1 2; do for y in 0 1; do for z in 0 1; do printf '%s %s %s 0\n' $x $y $z; done; done; done
  # vertex (x,y,z) has number 1 + 4x + 2y + z
  printf 'Hexahedra\n2\n1 5 7 3 2 6 8 4 1\n5 9 11 7 6 10 12 8 2\nEnd\n'
} > "$pk/usr/share/fake/two.mesh"
printf 'cube(1);\n' > "$pk/usr/share/fake/box.scad"
dpkg-deb -b "$pk" "$tmp/fakecorpus_1.2-3_all.deb" >/dev/null

# npm "bunny" stand-in: a tetrahedron as positions and cells.
mkdir -p "$tmp/npm/package"
printf 'exports.positions=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]];\nexports.cells=[[0,2,1],[0,1,3],[1,2,3],[0,3,2]];\n' > "$tmp/npm/package/index.js"
printf '{"name":"bunny","version":"1.0.1"}\n' > "$tmp/npm/package/package.json"
tar czf "$tmp/bunny-1.0.1.tgz" -C "$tmp/npm" package

mkdir "$tmp/stub"
cat > "$tmp/stub/apt-get" <<STUB
#!/bin/sh
echo "apt-get \$*" >> "$tmp/calls"
[ "\$1" = download ] || exit 100
for p; do :; done
if [ "\$p" = fakecorpus ]; then cp "$tmp/fakecorpus_1.2-3_all.deb" .; exit 0; fi
echo "E: Unable to locate package \$p" >&2
exit 100
STUB
cat > "$tmp/stub/npm" <<STUB
#!/bin/sh
echo "npm \$*" >> "$tmp/calls"
for p; do :; done
[ "\$p" = bunny ] && cp "$tmp/bunny-1.0.1.tgz" . && echo bunny-1.0.1.tgz && exit 0
exit 1
STUB
# openscad stand-in: records its arguments, writes a tetrahedron as ASCII STL to -o.
cat > "$tmp/stub/openscad" <<STUB
#!/bin/sh
echo "openscad \$*" >> "$tmp/calls"
out=
while [ \$# -gt 0 ]; do [ "\$1" = -o ] && out=\$2; shift; done
cat > "\$out" <<'STL'
solid t
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 1 0 0
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 0 1
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0 1
vertex 0 1 0
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 1 0 0
vertex 0 1 0
vertex 0 0 1
endloop
endfacet
endsolid t
STL
STUB
chmod +x "$tmp/stub/apt-get" "$tmp/stub/npm" "$tmp/stub/openscad"

T=$'\t'
cat > "$tmp/manifest" <<EOF2
# test manifest
name${T}package${T}path${T}convert${T}licence${T}notes
fake/cube.off${T}deb:fakecorpus${T}usr/share/fake/cube.off${T}copy${T}CC0${T}a cube
fake/tet.off${T}deb:fakecorpus${T}usr/share/fake/data.tar.gz!data/meshes/tet.off${T}copy${T}CC0${T}inner tarball
fake/two.poly${T}deb:fakecorpus${T}usr/share/fake/two.mesh${T}medit-boundary${T}CC0${T}two materials
fake/box.stl${T}deb:fakecorpus${T}usr/share/fake/box.scad${T}openscad-stl:\$fn=16,a=1${T}CC0${T}openscad export
fake/absent.off${T}deb:fakecorpus${T}usr/share/fake/absent.off${T}copy${T}CC0${T}not in the package
npm/bunny.off${T}npm:bunny${T}package/index.js${T}bunny-js${T}PD${T}bunny stand-in
gone/x.off${T}deb:no-such-package-here${T}x.off${T}copy${T}CC0${T}unavailable
EOF2

# Team corpora stand-in: one listed file.
mkdir -p "$tmp/shared/A"
cp "$tmp/pkg/usr/share/fake/cube.off" "$tmp/shared/A/c.off"
printf 'category\tfile\tsrc\tcopied_from\tsource\tlicense\nA\tA/c.off\tx\tx\ttest\tCC0\n' > "$tmp/shared/MANIFEST.tsv"

out=$tmp/out
rc=0
PATH="$tmp/stub:$PATH" "$PY" "$CDT3_SRC/scripts/fetch-corpora" "$out" --manifest "$tmp/manifest" \
  --cdt3 "$bin/cdt3" --shared "$tmp/shared" >"$tmp/log" 2>"$tmp/err" || rc=$?
[ $rc -eq 1 ] || { cat "$tmp/log" "$tmp/err"; fail "exit $rc with an unavailable package, not 1"; }
grep -q "no-such-package-here.*Unable to locate" "$tmp/err" || fail "unavailable package not reported: $(cat "$tmp/err")"
grep -q "absent.off" "$tmp/err" || fail "missing member not reported"
for f in fake/cube.off fake/tet.off fake/two.poly npm/bunny.off fake/box.stl fake/cube.poly fake/tet.poly npm/bunny.poly \
         fake/box.poly; do
  [ -s "$out/$f" ] || fail "$f not fetched"
done
cmp -s "$out/fake/cube.off" "$pk/usr/share/fake/cube.off" || fail "cube.off not copied verbatim"
head -3 "$out/npm/bunny.off" | grep -q "^4 4 0" || fail "bunny OFF counts"
grep -q 'openscad -D \$fn=16 -D a=1 -o .*box.stl.tmp.stl .*box.scad' "$tmp/calls" || fail "openscad call: $(grep openscad "$tmp/calls")"
[ "$(grep -c 'facet normal' "$out/fake/box.stl")" -eq 4 ] || fail "openscad export not placed"

# The Medit conversion: 2 hexahedra -> 10 boundary quads + 1 interface, 2 regions.
"$PY" - "$out/fake/two.poly" <<'PYEOF' || fail "medit-boundary result"
import os, sys
sys.path.insert(0, os.path.join(os.environ["CDT3_SRC"], "corpora", "gen"))
from plc import read_poly
p = read_poly(sys.argv[1])
assert len(p.points) == 12, len(p.points)
assert sorted(f.marker for f in p.facets) == [1] * 10 + [2], [f.marker for f in p.facets]
assert sorted(r[3] for r in p.regions) == [1.0, 2.0]
PYEOF

m=$out/MANIFEST.tsv
row() { grep "^$1$T" "$m" || fail "no manifest row for $1"; }
row fake/cube.off | awk -F'\t' '$4=="1.2-3" && $7=="ok" && $8=="ok" && $9==8 && $10==6 {ok=1} END{exit !ok}' \
  || fail "cube row: $(row fake/cube.off)"
row gone/x.off | grep -q "package unavailable" || fail "unavailable row"
row fake/absent.off | grep -q "failed" || fail "absent row"
grep -q "shared/A/c.off${T}-${T}shared:A" "$m" || fail "team corpus not listed: $(tail -2 "$m")"
if command -v tetgen >/dev/null; then
  row fake/cube.off | grep -q "${T}yes${T}no intersections${T}" || fail "cube check: $(row fake/cube.off)"
fi

# Idempotent: nothing downloaded again for complete packages; same manifest.
cp "$m" "$tmp/m1"
: > "$tmp/calls"
rc=0
PATH="$tmp/stub:$PATH" "$PY" "$CDT3_SRC/scripts/fetch-corpora" "$out" --manifest "$tmp/manifest" \
  --cdt3 "$bin/cdt3" --shared "$tmp/shared" >"$tmp/log2" 2>&1 || rc=$?
grep -q "deb:fakecorpus" "$tmp/log2" || fail "second run silent about fakecorpus"
grep -q "npm pack" "$tmp/calls" && fail "second run downloaded bunny again"
# fakecorpus has a missing member, so it is fetched again (it is incomplete); the
# complete npm package is not. The unavailable package still fails.
[ $rc -eq 1 ] || fail "second run exit $rc"
cmp -s "$m" "$tmp/m1" || fail "manifest changed between runs"
echo "test_fetch: ok"
