#!/usr/bin/env bash
# wrong_meshes.sh -- the hand-made wrong meshes of wrong_meshes.py (each class
# the verifier once certified), each rejected by the check meant for it; the
# meshes they are made from certified.
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
exec /usr/bin/python3 "${CDT3_SRC:-.}/verify/tests/wrong_meshes.py" --bin "${CDT3_BIN:?}"
