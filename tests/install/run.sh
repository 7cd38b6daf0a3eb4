#!/usr/bin/env bash
# run.sh [BUILD_DIR] -- installs BUILD_DIR (default $CDT3_BUILD) into a
# temporary prefix and checks what a user gets: the programs (run from the
# prefix: mesh, verify, bench), their man pages, and a consumer program built
# with the CMake package and with plain `pkg-config --cflags --libs cdt3`, run.
# When the build has BUILD_SHARED_LIBS=ON: libcdt3.so exports exactly the
# cdt3_ functions of cdt3.h, the pkg-config consumer links it dynamically, and
# `pkg-config --static` links the static library too.
set -euo pipefail
build=${1:-$CDT3_BUILD}
src=$CDT3_SRC
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
p=$tmp/prefix
cmake --install "$build" --prefix "$p" >/dev/null
shared=0
grep -q '^BUILD_SHARED_LIBS:BOOL=ON' "$build/CMakeCache.txt" && shared=1
echo "prefix: $(cd "$p" && find . -type f -o -type l | sort | tr '\n' ' ')"
for f in include/cdt3.h lib/libcdt3.a lib/pkgconfig/cdt3.pc bin/cdt3 bin/cdt3-verify bin/cdt3-bench \
         share/man/man1/cdt3.1 share/man/man1/cdt3-verify.1 share/man/man1/cdt3-bench.1; do
  [ -e "$p/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
# man pages: rendered, with the subcommands' options
for page in cdt3 cdt3-verify cdt3-bench; do
  nroff -man -Tascii -rLL=150n "$p/share/man/man1/$page.1" 2>/dev/null | sed 's/.\x08//g' > "$tmp/$page.txt"
  [ -s "$tmp/$page.txt" ] || { echo "FAIL: $page.1 does not render"; exit 1; }
done
grep -q -- '--merge-tol' "$tmp/cdt3.txt" || { echo "FAIL: cdt3.1 lacks cdt3 mesh's options"; exit 1; }
grep -q -- '--mode' "$tmp/cdt3.txt" || { echo "FAIL: cdt3.1 lacks cdt3 perturb's options"; exit 1; }
grep -q -- '--plc' "$tmp/cdt3-verify.txt" || { echo "FAIL: cdt3-verify.1 lacks --plc"; exit 1; }
grep -q -- '--manifest' "$tmp/cdt3-bench.txt" || { echo "FAIL: cdt3-bench.1 lacks cdt3-bench mesh's options"; exit 1; }
# the installed programs find each other
"$p/bin/cdt3" mesh "$src/examples/cube.poly" -o "$tmp/cube" -q
"$p/bin/cdt3-verify" --plc "$src/examples/cube.poly" "$tmp/cube" -q
"$p/bin/cdt3-bench" mesh --inputs "$src/examples/cube.poly" --algos new --vs none \
  --json "$tmp/bench.json" > "$tmp/bench.txt" 2>&1 || { cat "$tmp/bench.txt"; exit 1; }
grep -q '"verified": "yes"' "$tmp/bench.json" \
  || { echo "FAIL: the installed cdt3-bench did not verify its output"; cat "$tmp/bench.json"; exit 1; }
want="cdt3 $("$p/bin/cdt3" --version | cut -d' ' -f2): cube 8 points, 6 tetrahedra, 12 faces, 0 Steiner; missing file: status 3"
check() { # NAME OUTPUT
  echo "$1: $2"
  [ "$2" = "$want" ] || { echo "FAIL: $1 printed '$2', expected '$want'"; exit 1; }
}
cmake -S "$src/tests/install" -B "$tmp/b" -DCMAKE_PREFIX_PATH="$p" >/dev/null
cmake --build "$tmp/b" >/dev/null
check "cmake consumer" "$("$tmp/b/consumer")"
export PKG_CONFIG_PATH=$p/lib/pkgconfig
# exactly the command line a user types
cc "$src/tests/install/consumer.c" -o "$tmp/consumer2" $(pkg-config --cflags --libs cdt3)
if [ $shared = 0 ]; then
  check "pkg-config consumer (static)" "$("$tmp/consumer2")"
  exit 0
fi
# (grep on saved output: grep -q ending a pipe early is a SIGPIPE under pipefail)
readelf -d "$tmp/consumer2" > "$tmp/dyn2"
grep -q 'NEEDED.*\[libcdt3\.so\.0\]' "$tmp/dyn2" \
  || { echo "FAIL: the pkg-config consumer did not link libcdt3.so"; readelf -d "$tmp/consumer2"; exit 1; }
check "pkg-config consumer (shared)" "$(LD_LIBRARY_PATH=$p/lib "$tmp/consumer2")"
LD_LIBRARY_PATH=$p/lib ldd "$tmp/consumer2" > "$tmp/ldd2"
grep -q "libcdt3.so.0 => $p/lib/libcdt3.so.0" "$tmp/ldd2" \
  || { echo "FAIL: libcdt3.so.0 not taken from the prefix"; exit 1; }
# the exported symbols: the functions cdt3.h declares, nothing else
nm -D --defined-only "$p/lib/libcdt3.so" | awk '{print $3}' | sort -u > "$tmp/exported"
grep -o 'cdt3_[a-z0-9_]*(' "$src/algo/include/cdt3.h" | tr -d '(' | sort -u > "$tmp/declared"
if ! diff "$tmp/declared" "$tmp/exported" > "$tmp/symdiff"; then
  echo "FAIL: libcdt3.so exports other symbols than cdt3.h declares ('>' exported only, '<' missing):"
  cat "$tmp/symdiff"; exit 1
fi
echo "libcdt3.so exports the $(wc -l < "$tmp/declared") functions of cdt3.h only"
# static linking from the same prefix: -Bstatic picks libcdt3.a, --static adds its dependencies
cc "$src/tests/install/consumer.c" -o "$tmp/consumer3" $(pkg-config --cflags cdt3) \
  -L"$p/lib" -Wl,-Bstatic -lcdt3 -Wl,-Bdynamic $(pkg-config --libs-only-other --libs-only-l --static cdt3 | sed 's/-lcdt3//')
readelf -d "$tmp/consumer3" > "$tmp/dyn3"
grep -q 'NEEDED.*libcdt3' "$tmp/dyn3" && { echo "FAIL: consumer3 is not static in libcdt3"; exit 1; }
check "pkg-config --static consumer" "$("$tmp/consumer3")"
