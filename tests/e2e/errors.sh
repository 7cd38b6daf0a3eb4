#!/usr/bin/env bash
# errors.sh -- failures end the run with one clear message, the documented exit
# code, the stats file, and no partial mesh:
#   a malformed .poly                    exit 3, "FILE:LINE: what"
#   --max-steiner below what phase 2 needs   exit 4, naming --max-steiner
#   --max-steiner below what phase 3 needs   exit 4, "facet recovery ... facet N"
#   all vertices coplanar                exit 3, "... coplanar ..." (no volume)
set -u
source "$(dirname "$0")/lib.sh"
e2e_need_tools
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
# expect NAME IN RC REGEX [options]: exit code, message, no mesh files, stats
expect() {
  local name=$1 in=$2 want=$3 re=$4
  shift 4
  local rc=0
  "$CDT3_BIN/cdt3" mesh "$in" -o "$work/$name" --stats "$work/$name.json" "$@" >"$work/$name.log" 2>&1 || rc=$?
  local ok=1
  [ "$rc" = "$want" ] || ok=0
  grep -q -E "$re" "$work/$name.log" || ok=0
  for ext in node ele face edge; do [ -e "$work/$name.$ext" ] && ok=0; done
  grep -q "\"exit_code\": $want" "$work/$name.json" 2>/dev/null || ok=0
  if [ $ok = 1 ]; then
    echo "$name: exit $rc as expected: $(head -c 200 "$work/$name.log")"
  else
    echo "$name: FAILED: want exit $want, /$re/, no mesh files, stats; got exit $rc: $(head -c 300 "$work/$name.log")"
    fail=1
  fi
}
printf '8 3 0 0\n1 0 0 0\n2 1 0 0\nthree 1 1 0\n' >"$work/bad.poly"
expect malformed "$work/bad.poly" 3 "^$work/bad.poly:4: "
/usr/bin/python3 corpora/generate "$work/gen" --only chazelle_4 >/dev/null 2>&1 || exit 1
expect limit_segments "$work/gen/chazelle_4.poly" 4 "max-steiner" --max-steiner 5
/usr/bin/python3 corpora/generate "$work/gen" --only star_12 >/dev/null 2>&1 || exit 1
"$CDT3_BIN/cdt3" perturb "$work/gen/star_12.poly" "$work/star.poly" --mode rotate --seed 1 -q || exit 1
# phase 2 needs no point here, phase 3 two (checked: a mesh with 1 allowed must fail in phase 3)
expect limit_facets "$work/star.poly" 4 "facet recovery needs more than 1 Steiner points.*max-steiner|facet [0-9]+: facet recovery needs more than 1" --max-steiner 1
printf '4 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n1 0\n1 0\n4 1 2 3 4\n0\n0\n' >"$work/flat.poly"
expect coplanar "$work/flat.poly" 3 "coplanar"
exit $fail
