#!/usr/bin/env bash
# manpage.sh HELP2MAN PROGRAM VERSION "WHAT" OUT.1 [SUBCOMMAND...] -- a man page
# from PROGRAM --help by help2man, with a COMMANDS section holding each
# subcommand's own --help verbatim.
set -euo pipefail
help2man=$1 prog=$2 version=$3 what=$4 out=$5
shift 5
inc=$(mktemp)
trap 'rm -f "$inc"' EXIT
include=()
if [ $# -gt 0 ]; then
  include=(--include="$inc")
  echo "[COMMANDS]" > "$inc"
  for sub in "$@"; do
    printf '.SS "%s %s"\n.nf\n' "$(basename "$prog")" "$sub" >> "$inc"
    # roff: backslashes doubled, a leading dot or quote escaped
    "$prog" "$sub" --help | sed -e 's/\\/\\\\/g' -e "s/^\([.']\)/\\\\\&\1/" >> "$inc"
    printf '.fi\n' >> "$inc"
  done
fi
mkdir -p "$(dirname "$out")"
"$help2man" --no-info --no-discard-stderr --version-string="$version" --name="$what" \
  "${include[@]}" --output="$out.tmp" "$prog"
mv "$out.tmp" "$out"
