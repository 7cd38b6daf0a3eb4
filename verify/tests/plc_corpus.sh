#!/usr/bin/env bash
# plc_corpus.sh -- check P (cdt3-verify --plc-only) on whole corpora:
#  - every team corpus file (CDT3_CORPORA) is a valid PLC;
#  - the generated corpus (corpora/generate): the files its MANIFEST calls
#    valid pass, the invalid ones are refused (exit 3, INVALID PLC);
#  - the fetched models (corpora/fetched, when scripts/fetch-corpora ran),
#    against `tetgen -d` (MANIFEST column tetgen_d): "no intersections" must
#    pass, "intersecting facets" must be refused, except the models listed in
#    EXPLAINED below with the reason; the others must end cleanly (0 or 3);
#    the same for each model's .poly conversion.
# Skips (77) when none of the three is there.
set -u
V="${CDT3_BIN:?}/cdt3-verify"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
n=0
nvalid=0
ninvalid=0
# file -> why P's verdict differs from tetgen -d's
declare -A EXPLAINED=(
  [geomview/hook.off]="8 of its points lie on edges of other polygons, strictly inside: they are vertices of those edges (verify/README.md, points inside segments; cdt3 splits them too); tetgen -d reports the contacts"
)
# one_ FILE WANT(valid|invalid|any) LABEL
one_() {
  local f=$1 want=$2 label=$3
  "$V" --plc "$f" --plc-only -q >"$work/out" 2>&1
  local rc=$? ok=0
  n=$((n + 1))
  case "$want" in
  valid) [ $rc = 0 ] && ok=1 ;;
  invalid) [ $rc = 3 ] && grep -q "INVALID PLC" "$work/out" && ok=1 ;;
  any) [ $rc = 0 ] || [ $rc = 3 ] && ok=1 ;;
  esac
  [ $rc = 0 ] && nvalid=$((nvalid + 1))
  [ $rc = 3 ] && ninvalid=$((ninvalid + 1))
  if [ $ok = 0 ]; then
    fails=$((fails + 1))
    echo "FAIL: $label: exit $rc, want $want: $(head -c 400 "$work/out")"
  fi
}
found=0
if [ -n "${CDT3_CORPORA:-}" ] && [ -d "$CDT3_CORPORA" ]; then
  found=1
  while IFS= read -r f; do one_ "$f" valid "${f#"$CDT3_CORPORA"/}"; done < <(
    find "$CDT3_CORPORA" -type f \( -name '*.poly' -o -name '*.smesh' -o -name '*.off' -o -name '*.stl' \
      -o -name '*.ply' -o -name '*.obj' -o -name '*.mesh' -o -name '*.node' \) | sort)
  echo "team corpora: $n files"
fi
n0=$n
if [ -x /usr/bin/python3 ] && /usr/bin/python3 corpora/generate "$work/gen" >"$work/gen.log" 2>&1; then
  found=1
  while IFS=$'\t' read -r file gen par seed expected rest; do
    [ "$file" = file ] && continue
    one_ "$work/gen/$file" "$expected" "generated $file"
  done <"$work/gen/MANIFEST.tsv"
  echo "generated: $((n - n0)) files"
fi
n0=$n
man=corpora/fetched/MANIFEST.tsv
if [ -f "$man" ]; then
  found=1
  while IFS=$'\t' read -r file poly pkg ver path lic fetch reads pts facets closed tgd rest; do
    [ "$file" = file ] && continue
    case "$file" in ../*) continue ;; esac # the team corpora, done above
    f=corpora/fetched/$file
    [ -f "$f" ] || continue
    want=any
    [ "$tgd" = "no intersections" ] && want=valid
    [ "$tgd" = "intersecting facets" ] && want=invalid
    if [ -n "${EXPLAINED[$file]:-}" ]; then
      echo "  $file: tetgen -d: $tgd; P: ${EXPLAINED[$file]}"
      want=valid
    fi
    one_ "$f" "$want" "fetched $file (tetgen -d: $tgd)"
    # its .poly conversion (corpora/gen/convert.py) holds the same PLC
    if [ "$poly" != - ] && [ -f "corpora/fetched/$poly" ]; then
      one_ "corpora/fetched/$poly" "$want" "fetched $poly (tetgen -d: $tgd)"
    fi
  done <"$man"
  echo "fetched: $((n - n0)) files"
fi
[ $found = 1 ] || { echo "SKIP: no corpora (no shared corpora, generator or fetched models)"; exit 77; }
echo "$n files: $nvalid valid, $ninvalid refused; $fails wrong"
[ $fails = 0 ]
