# lib.sh -- shared by the end-to-end tests (sourced): mesh one PLC with cdt3,
# certify the output with cdt3-verify, print one line per input, count.
# Needs CDT3_BIN (the build's bin/).

E2E_PASS=0 E2E_FAIL=0 E2E_LIST=""

# e2e_mesh IN PREFIX [cdt3 mesh options...]: meshes with stats; returns cdt3's
# exit code. Output in PREFIX.*, messages in PREFIX.log.
e2e_mesh() {
  local in=$1 pre=$2
  shift 2
  timeout 300 "$CDT3_BIN/cdt3" mesh "$in" -o "$pre" --stats "$pre.json" "$@" >"$pre.log" 2>&1
}

# e2e_verify IN PREFIX: cdt3-verify with the mesher's stats (hull mode when
# cdt3 kept the hull: --keep-hull or facets enclosing no volume); text
# report in PREFIX.vlog; returns the verifier's exit code.
e2e_verify() {
  local in=$1 pre=$2 hull=
  grep -q '"carve.no_volume": 1' "$pre.json" 2>/dev/null && hull=--hull
  [ -n "${E2E_HULL:-}" ] && hull=--hull
  timeout 300 "$CDT3_BIN/cdt3-verify" --plc "$in" "$pre" --stats "$pre.json" $hull >"$pre.vlog" 2>&1
}

# e2e_steiner PREFIX: "total segment facet" from the stats.
e2e_steiner() {
  sed -n 's/.*"steiner": {"total": \([0-9]*\), "segment": \([0-9]*\), "facet": \([0-9]*\).*/\1 \2 \3/p' "$1.json" 2>/dev/null
}

# e2e_pair IN PREFIX [cdt3 mesh options...]: mesh, then verify what meshed;
# sets E2E_MRC (cdt3's exit code) and E2E_VRC (the verifier's, "-" when not run).
e2e_pair() {
  local in=$1 pre=$2
  shift 2
  E2E_MRC=0 E2E_VRC=-
  e2e_mesh "$in" "$pre" "$@" || E2E_MRC=$?
  if [ "$E2E_MRC" = 0 ]; then
    E2E_VRC=0
    e2e_verify "$in" "$pre" || E2E_VRC=$?
  fi
}

# e2e_one IN WORKDIR [cdt3 mesh options...]: mesh and certify; prints
# "name ok steiner=N (segment S facet F) tets=T" or the reason of failure.
e2e_one() {
  local in=$1 work=$2
  shift 2
  local b
  b=$(basename "$in")
  b=${b%.*}
  local pre="$work/$b"
  e2e_pair "$in" "$pre" "$@"
  local mrc=$E2E_MRC vrc=$E2E_VRC
  local tets
  tets=$(sed -n 's/.*"tets": \([0-9]*\).*/\1/p' "$pre.json" 2>/dev/null | head -1)
  set -- $(e2e_steiner "$pre")
  if [ "$mrc" = 0 ] && [ "$vrc" = 0 ]; then
    E2E_PASS=$((E2E_PASS + 1))
    printf '%-34s ok      steiner=%s (segment %s facet %s) tets=%s\n' "$b" "${1:-?}" "${2:-?}" "${3:-?}" "${tets:-?}"
  else
    E2E_FAIL=$((E2E_FAIL + 1))
    E2E_LIST="$E2E_LIST $b"
    local why
    if [ "$mrc" != 0 ]; then why=$(head -c 300 "$pre.log" | tr '\n' ' '); else why=$(grep -E "FAIL" "$pre.vlog" | head -2 | cut -c1-240 | tr '\n' ' '); fi
    printf '%-34s FAILED  mesh=%s verify=%s: %s\n' "$b" "$mrc" "$vrc" "$why"
  fi
}

# e2e_summary SETNAME: prints the counts; returns 1 when anything failed.
e2e_summary() {
  echo "$1: $E2E_PASS of $((E2E_PASS + E2E_FAIL)) meshed and certified${E2E_LIST:+; failed:$E2E_LIST}"
  [ "$E2E_FAIL" = 0 ]
}

# e2e_need_tools: skip (77) unless the programs exist.
e2e_need_tools() {
  [ -x "$CDT3_BIN/cdt3" ] && [ -x "$CDT3_BIN/cdt3-verify" ] || {
    echo "SKIP: cdt3 or cdt3-verify not built in $CDT3_BIN"
    exit 77
  }
}

# e2e_begin: the tools and /usr/bin/python3 or skip (77); a scratch folder
# $work removed on exit; fail=0.
e2e_begin() {
  e2e_need_tools
  [ -x /usr/bin/python3 ] || { echo "SKIP: /usr/bin/python3 missing"; exit 77; }
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  fail=0
}

# e2e_classify IN PREFIX MESH_RC VERIFY_RC: the outcome of one run, one word:
#   ok                  meshed and certified
#   invalid-input       the (perturbed) input is no valid PLC: cdt3 said so
#                       (exit 3 "FILE:LINE: ...", e.g. a warped facet that folds
#                       in projection on input points alone)
#   FAIL                anything else: a crash, an error on a valid input, or an
#                       output the verifier rejects (it has no tolerated classes)
e2e_classify() {
  local pre=$2 mrc=$3 vrc=$4
  if [ "$mrc" = 3 ] && grep -q -E ':[0-9]+: ' "$pre.log"; then echo invalid-input; return; fi
  if [ "$mrc" = 0 ] && [ "$vrc" = 0 ]; then echo ok; return; fi
  echo FAIL
}

# e2e_run IN WORKDIR [cdt3 mesh options...]: mesh, verify, classify
# (e2e_classify), print one line, count per class in E2E_CLASS_*.
E2E_CLASSES="ok invalid-input FAIL"
e2e_run() {
  local in=$1 work=$2
  shift 2
  local b
  b=$(basename "$in")
  b=${b%.*}
  local pre="$work/$b"
  e2e_pair "$in" "$pre" "$@"
  local mrc=$E2E_MRC vrc=$E2E_VRC
  local c
  c=$(e2e_classify "$in" "$pre" "$mrc" "$vrc")
  local var="E2E_CLASS_${c//-/_}"
  eval "$var=\$((\${$var:-0} + 1))"
  set -- $(e2e_steiner "$pre")
  local what="steiner=${1:-?} (segment ${2:-?} facet ${3:-?})"
  if [ "$c" != ok ]; then
    if [ "$mrc" != 0 ]; then what=$(head -c 240 "$pre.log" | tr '\n' ' '); else what=$(grep FAIL "$pre.vlog" | head -1 | cut -c1-200); fi
  fi
  [ "$c" = FAIL ] && E2E_LIST="$E2E_LIST $b"
  printf '%-36s %-18s %s\n' "$b" "$c" "$what"
}

# e2e_classes SETNAME: the counts per class; returns 1 when one is FAIL.
e2e_classes() {
  local line="$1:" c n total=0
  for c in $E2E_CLASSES; do
    eval "n=\${E2E_CLASS_${c//-/_}:-0}"
    total=$((total + n))
    [ "$n" = 0 ] || line="$line $c=$n"
  done
  echo "$line (of $total)${E2E_LIST:+; FAIL:$E2E_LIST}"
  for c in $E2E_CLASSES; do eval "E2E_CLASS_${c//-/_}=0"; done
  [ -z "$E2E_LIST" ]
  local r=$?
  E2E_LIST=""
  return $r
}
