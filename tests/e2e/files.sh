#!/usr/bin/env bash
# files.sh -- what cdt3 does to files besides writing its outputs:
#   an output that is an input (also a hard link, the .node of a .poly)  exit 2, naming both, input unchanged
#   convert and perturb onto their input                                  exit 2
#   --stats on a device, a FIFO, a symbolic link, -                      written in place / through, never replaced
#   an existing output keeps its permission bits; temporaries have unique names (a stale PREFIX.node.tmp is not touched)
#   two runs writing the same prefix at once                             both finish, the mesh is whole
#   -o DIR/                                                               DIR/NAME.1.*
#   SIGINT while meshing and while writing                                no temporary left, stats "interrupted", exit 130
set -u
source "$(dirname "$0")/lib.sh"
e2e_begin
C=$CDT3_BIN/cdt3
ok() { echo "ok: $1"; }
bad() { echo "FAILED: $1"; fail=1; }
cp examples/cube.poly "$work/c.poly"
cd "$work" || exit 1

# refuse(NAME, WANT_MSG_RE, cmd...): exit 2, the message, and the input bytes kept
refuse() {
  local name=$1 re=$2 keep=$3
  shift 3
  local sum rc=0
  sum=$(md5sum <"$keep")
  "$@" >"$name.log" 2>&1 || rc=$?
  if [ "$rc" = 2 ] && grep -q -E "$re" "$name.log" && [ "$(md5sum <"$keep")" = "$sum" ]; then
    ok "$name: exit 2: $(head -c 160 "$name.log")"
  else
    bad "$name: want exit 2 and /$re/, $keep unchanged; got exit $rc: $(head -c 300 "$name.log")"
  fi
}
"$C" convert c.poly foo.node || exit 1
refuse node_onto_itself "output foo.node is the same file as input foo.node" foo.node "$C" mesh foo.node -o foo
ln foo.node hard.node
refuse hard_link "output hard.node is the same file as input foo.node" foo.node "$C" mesh foo.node -o hard
# a .poly of 0 points reads s.node: that file is an input too
{ echo "0 3 0 0"; sed -n '/^6 1$/,$p' c.poly; } >s.poly
cp foo.node s.node
"$C" mesh s.poly -o s_ok -q || bad "s.poly with s.node does not mesh"
refuse poly_node "output s.node is the same file as input s.node" s.node "$C" mesh s.poly -o s
refuse stats_onto_input "output foo.node is the same file as input foo.node" foo.node "$C" mesh foo.node -o out1 --stats foo.node
refuse convert_onto_itself "same file as input" foo.node "$C" convert foo.node ./foo.node
refuse perturb_onto_node "output s.node is the same file as input s.node" s.node "$C" perturb s.poly s.node --mode rotate

# stats to targets a rename would destroy
"$C" mesh c.poly -o dn --stats /dev/null -q && [ -c /dev/null ] && ok "stats /dev/null: still a device" || bad "stats /dev/null"
mkfifo ff
cat ff >fifo.json &
"$C" mesh c.poly -o fi --stats ff -q
wait
[ -p ff ] && grep -q '"status": "ok"' fifo.json && ok "stats to a FIFO: read through it, still a FIFO" || bad "stats to a FIFO"
echo old >target.json
ln -s target.json link.json
"$C" mesh c.poly -o li --stats link.json -q
[ -L link.json ] && grep -q '"status": "ok"' target.json && ok "stats through a symbolic link: the link stays" || bad "stats through a link"
"$C" mesh c.poly -o so --stats - -q >stdout.json
/usr/bin/python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["status"] == "ok"' stdout.json \
  && ok "stats - : JSON on standard output" || bad "stats -"

# permissions kept; no fixed temporary names
"$C" mesh c.poly -o pm -q
chmod 640 pm.node
echo stale >pm.node.tmp
"$C" mesh c.poly -o pm -q
[ "$(stat -c %a pm.node)" = 640 ] && [ "$(cat pm.node.tmp)" = stale ] && ! ls pm.*tmp-* >/dev/null 2>&1 \
  && ok "existing output keeps mode 640; a stale pm.node.tmp is untouched; no temporary left" \
  || bad "permissions or temporary names: mode $(stat -c %a pm.node)"

# two runs onto one prefix at once
/usr/bin/python3 "$CDT3_SRC/corpora/gen/surfaces.py" bumpy 3 b3.off || exit 1
"$C" mesh b3.off -o twin -q & p1=$!
"$C" mesh b3.off -o twin -q & p2=$!
r1=0 r2=0
wait $p1 || r1=$?
wait $p2 || r2=$?
if [ $r1 = 0 ] && [ $r2 = 0 ] && "$CDT3_BIN/cdt3-verify" --plc b3.off twin >twin.vlog 2>&1; then
  ok "two runs on one prefix: both exit 0, the mesh is certified"
else
  bad "two runs on one prefix: exits $r1 $r2, verifier: $(tail -2 twin.vlog)"
fi

# -o DIR/
mkdir od
"$C" mesh "$work/c.poly" -o od/ -q && [ -s od/c.1.node ] && [ -s od/c.1.ele ] && ! [ -e od/.node ] \
  && ok "-o od/ writes od/c.1.*" || bad "-o od/: $(ls -A od)"

# SIGINT: while meshing (after 0.5 s), and while writing (once a temporary exists)
/usr/bin/python3 "$CDT3_SRC/corpora/gen/surfaces.py" bumpy 5 b5.off || exit 1
# one run of cdt3, interrupted: sets pid, rc and seen (1 when the moment came)
interrupt_once() { # NAME WHEN DELAY: WHEN = sleep (DELAY s) | tmp
  local name=$1 when=$2 delay=$3
  "$C" mesh b5.off -o "$name" --stats "$name.json" --format tetgen,vtu,mesh -q &
  pid=$! rc=0 seen=0
  if [ "$when" = sleep ]; then
    sleep "$delay"
    seen=1
  else
    # until the run ends (a sanitizer build that checks its invariants after
    # every step may take a minute to reach the writing on a loaded machine)
    # (a shell builtin glob every 5 ms: a temporary lives only while its
    # file is written)
    while kill -0 $pid 2>/dev/null; do
      if compgen -G "$name.*tmp-*" >/dev/null; then seen=1; break; fi
      sleep 0.005
    done
  fi
  kill -INT $pid 2>/dev/null
  wait $pid || rc=$?
}
interrupt() { # NAME WHEN
  local name=$1 when=$2 try pid rc seen delay=0.5
  # exit 0: the run had finished before the signal came (a fast machine, or
  # the last file renamed between the sight of its temporary and the signal),
  # it was not interrupted; no temporary seen: a loaded machine did not run
  # the poll while one existed. Either way run it again (sooner); a cdt3 that
  # ignored the signal or wrote no temporary fails every time
  for try in 1 2 3 4 5; do
    interrupt_once "$name" "$when" $delay
    { [ $seen = 1 ] && [ $rc = 0 ]; } || [ $seen = 0 ] || break
    rm -f "$name".*
    delay=$(awk -v d=$delay 'BEGIN { print d / 2 }')
  done
  if [ $seen = 0 ]; then
    bad "$name: never saw a temporary file"
  elif [ $rc = 130 ] && ! ls "$name".*tmp* >/dev/null 2>&1 && ! ls "$name".*.tmp-* >/dev/null 2>&1 \
    && grep -q '"status": "interrupted"' "$name.json" && grep -q '"exit_code": 130' "$name.json" \
    && /usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$name.json"; then
    ok "$name: SIGINT ($when): exit 130, no temporary left, stats say interrupted"
  else
    bad "$name: SIGINT ($when): exit $rc (try $try), left: $(ls "$name".* 2>/dev/null | tr '\n' ' ')"
  fi
}
interrupt int_meshing sleep
interrupt int_writing tmp
exit $fail
