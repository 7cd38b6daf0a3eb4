#!/usr/bin/env bash
# layering.sh -- the modules of algo/ depend one way (algo/CMakeLists.txt):
# each OBJECT library compiles with the folders of its dependencies only, so a
# header of a later module is not found. This test keeps the other door shut:
# no module source reaches another folder by a relative path, and carve/ and
# classic/ name no header of facets/ (phase 3's internals).
set -u
cd "${CDT3_SRC:-.}"
bad=0
hits=$(grep -rn '#include "\.\./' algo --include='*.c' --include='*.h' | grep -v '/tests/' | grep -v '/fuzz/')
if [ -n "$hits" ]; then
  echo "relative includes in module sources:"; echo "$hits"; bad=1
fi
for h in $(ls algo/facets/*.h | xargs -n1 basename); do
  hits=$(grep -rn "#include \"$h\"" algo/carve algo/classic --include='*.c' --include='*.h')
  if [ -n "$hits" ]; then echo "carve/classic include facets/$h:"; echo "$hits"; bad=1; fi
done
# the check must be able to fail: a file that breaks the rule is caught
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/algo/carve"; printf '#include "../facets/recover.h"\n' > "$tmp/algo/carve/x.c"
grep -rqn '#include "\.\./' "$tmp/algo" || { echo "the relative-include check cannot fail"; bad=1; }
[ $bad -eq 0 ] && echo "layering: ok"
exit $bad
