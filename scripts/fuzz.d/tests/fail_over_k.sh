#!/bin/sh
# fail_over_k.sh IN.poly PREFIX -- a mesher that fails cleanly on inputs of more
# than $FUZZ_TEST_K facets (default 4: exit 1, "fail_over_k: N facets left
# unrecovered") and with another message on smaller ones. A correct
# minimizer of clean errors keeps the message pattern: exactly K+1 facets.
k=${FUZZ_TEST_K:-4}
n=$(awk '!/^[[:space:]]*#/ && NF { n++; if (n == 1) np = $1; else if (n == np + 2) { print $1; exit } }' "$1")
if [ "${n:-0}" -gt "$k" ]; then
  echo "$1:1: fail_over_k: $n facets left unrecovered" >&2
  exit 1
fi
echo "$1:1: fail_over_k: too small to fail" >&2
exit 1
