#!/usr/bin/env bash
# row_order.sh -- 100 meshes (cdt3's and TetGen's of the generated PLCs, then
# the team corpora): the verdict must not change when the .ele/.face rows are
# shuffled, nor when cdt3's claims are ignored (row_order.py).
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
exec /usr/bin/python3 "${CDT3_SRC:-.}/verify/tests/row_order.py" --bin "${CDT3_BIN:?}" --count 100
