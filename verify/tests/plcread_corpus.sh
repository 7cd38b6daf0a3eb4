#!/usr/bin/env bash
# plcread_corpus.sh -- every corpus file read by the verifier's own PLC readers
# and by libcdt3's (test_vf_plcread FILE...): identical PLCs, or both reject
# with the same class of error. Files: the team corpora (CDT3_CORPORA), the
# generated corpus (corpora/generate), the fetched models (corpora/fetched,
# when scripts/fetch-corpora has run). Skips (77) when none is there.
set -u
T="$CDT3_BUILD/tests/test_vf_plcread"
[ -x "$T" ] || { echo "SKIP: $T not built"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
list="$work/files"
: >"$list"
if [ -n "${CDT3_CORPORA:-}" ] && [ -d "$CDT3_CORPORA" ]; then
  find "$CDT3_CORPORA" -type f \( -iname '*.node' -o -iname '*.poly' -o -iname '*.smesh' -o -iname '*.off' \
    -o -iname '*.stl' -o -iname '*.ply' -o -iname '*.obj' -o -iname '*.mesh' \) | sort >>"$list"
fi
if [ -x /usr/bin/python3 ] && /usr/bin/python3 corpora/generate "$work/gen" >"$work/gen.log" 2>&1; then
  find "$work/gen" -type f \( -name '*.poly' -o -name '*.node' -o -name '*.smesh' -o -name '*.off' \) | sort >>"$list"
else
  echo "generated corpus not available: $(tail -1 "$work/gen.log" 2>/dev/null)"
fi
if [ -d corpora/fetched ]; then
  find -L corpora/fetched -type f \( -iname '*.node' -o -iname '*.poly' -o -iname '*.smesh' -o -iname '*.off' \
    -o -iname '*.stl' -o -iname '*.ply' -o -iname '*.obj' -o -iname '*.mesh' \) | sort >>"$list"
fi
n=$(wc -l <"$list")
[ "$n" -gt 0 ] || { echo "SKIP: no corpus files (no shared corpora, generator or fetched models)"; exit 77; }
tr '\n' '\0' <"$list" | xargs -0 "$T" >"$work/out" 2>&1
rc=$?
grep -v ': same PLC\|: both reject' "$work/out"
grep -c ': both reject' "$work/out" | sed 's/^/rejected by both: /'
exit $rc
