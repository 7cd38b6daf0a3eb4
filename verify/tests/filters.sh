#!/usr/bin/env bash
# filters.sh -- the verifier's report is the same with and without its
# floating-point filters (--no-filter) on 160 meshes (filters.py).
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
exec /usr/bin/python3 "${CDT3_SRC:-.}/verify/tests/filters.py" --bin "${CDT3_BIN:?}"
