#!/usr/bin/env bash
# adversarial.sh -- random local edits of valid meshes (adversarial.py, seeded,
# a bounded budget): each mutant rejected by the check meant for it.
[ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
exec /usr/bin/python3 "${CDT3_SRC:-.}/verify/tests/adversarial.py" --bin "${CDT3_BIN:?}" --budget 240
