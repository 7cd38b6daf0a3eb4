#!/usr/bin/env bash
# A real single-node Slurm on this machine: munged, slurmctld and slurmd
# (Debian's munge and slurm-wlm) started here with a private key, configuration,
# ports and spool under a temporary folder, and stopped at the end. Runs the
# bench of the small corpora (the team corpora, or the generated corpus when
# they are absent, plus examples/*.poly) once in one process, then as a 4-task
# array job (scripts/slurm/run-array), and requires the merged result set to
# equal the single-process one, times and memory aside: the same JSON and the
# same report section. Also the GNU parallel recipe (scripts/slurm/run-parallel)
# on the same list when parallel is installed. Skips (77) with the reason when
# the services cannot start here (no packages, not root, a daemon that does
# not come up).
set -uo pipefail
src=${CDT3_SRC:-$(cd "$(dirname "$0")/../../.." && pwd)}
bin=${CDT3_BIN:-$src/build/bin}
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
for p in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$p" > /dev/null || PATH=$PATH:/usr/sbin:/sbin
  command -v "$p" > /dev/null || skip "$p not installed (Debian packages munge and slurm-wlm; scripts/deps installs them)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd needs root to run jobs (this runs as $(id -un))"
for p in cdt3 cdt3-bench cdt3-verify; do [ -x "$bin/$p" ] || fail "$bin/$p not built"; done

d=$(mktemp -d /tmp/cdt3-slurm.XXXXXX)
chmod 755 "$d"
pids=()
cleanup() {
  [ -f "$d/slurm.conf" ] && SLURM_CONF=$d/slurm.conf scancel --quiet --full --user="$(id -un)" 2>/dev/null
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$d"
}
trap cleanup EXIT
t0=$SECONDS
mkdir -p "$d/state" "$d/spool" "$d/log" "$d/out"

# munge: a fresh key, its own socket
dd if=/dev/urandom of="$d/munge.key" bs=1024 count=1 2> /dev/null
chmod 600 "$d/munge.key"
munged -F --force --key-file="$d/munge.key" --socket="$d/munge.sock" --pid-file="$d/munged.pid" \
  --log-file="$d/log/munged.log" --seed-file="$d/munged.seed" > "$d/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$d/munge.sock" ] && break; sleep 0.1; done
munge -S "$d/munge.sock" -n 2> /dev/null | unmunge -S "$d/munge.sock" > /dev/null 2>&1 ||
  skip "munged did not come up: $(tail -2 "$d/log/munged.log" "$d/log/munged.out" 2>/dev/null | tr '\n' ' ')"

# two free TCP ports for slurmctld and slurmd
read -r p1 p2 < <("$PY" -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cat > "$d/slurm.conf" <<EOF
ClusterName=cdt3test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge.sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=cdt3 Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$d/slurm.conf
slurmctld -D -f "$SLURM_CONF" > "$d/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" > "$d/log/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 1 60); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -q '^idle'; then up=1; break; fi
  sleep 0.5
done
[ $up -eq 1 ] || skip "slurmctld/slurmd did not come up: $(tail -3 "$d/log/slurmctld.out" "$d/log/slurmd.out" \
  "$d/log/slurmctld.log" "$d/log/slurmd.log" 2>/dev/null | tr '\n' ' ' | cut -c1-600)"
echo "slurm up in $((SECONDS - t0)) s: $(sinfo -h -o '%P %a %D %T %N')"

# the small corpora
corpora=${CDT3_CORPORA:-$src/../shared/corpora}
cd "$src"
args=()
if [ -f "$corpora/MANIFEST.tsv" ]; then
  args+=(--manifest "$corpora/MANIFEST.tsv")
else
  corpora/generate "$d/gen" > /dev/null || fail "corpora/generate"
  args+=(--manifest "$d/gen/MANIFEST.tsv")
fi
args+=(--inputs examples/*.poly --algos new,classic --timeout 600)
if command -v tetgen > /dev/null; then args+=(--vs tetgen); else args+=(--vs none); fi

t1=$SECONDS
"$bin/cdt3-bench" mesh "${args[@]}" --json "$d/out/single.json" > "$d/out/single.txt" 2> "$d/out/single.log" ||
  fail "single-process cdt3-bench mesh (see its log): $(tail -3 "$d/out/single.log")"
echo "single process: $((SECONDS - t1)) s"
t1=$SECONDS
CDT3_BIN=$bin bash scripts/slurm/run-array 4 "$d/out/array" "${args[@]}" > "$d/out/array.log" 2>&1 || {
  cat "$d/out/array.log"; tail -5 "$d/out/array"/slurm-*.out 2>/dev/null; fail "the array job or its merge"; }
echo "array job of 4 shards and merge: $((SECONDS - t1)) s"
ntasks=$(ls "$d/out/array"/slurm-*_*.out 2>/dev/null | wc -l)
[ "$ntasks" -eq 4 ] || fail "expected 4 array tasks' outputs, found $ntasks"
if command -v parallel > /dev/null; then
  t1=$SECONDS
  CDT3_BIN=$bin PARALLEL_JOBS=2 bash scripts/slurm/run-parallel 4 "$d/out/parallel" "${args[@]}" \
    > "$d/out/parallel.log" 2>&1 || { cat "$d/out/parallel.log"; fail "the GNU parallel recipe"; }
  echo "GNU parallel, 4 shards and merge: $((SECONDS - t1)) s"
fi

"$PY" - "$src" "$d/out" <<'PYEOF'
import json, os, subprocess, sys
src, out = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "bench", "tests"))
from bench_json import strip_times as strip, zero_times
single = json.load(open(os.path.join(out, "single.json")))
fails = []
n = len(single["inputs"])
if n < 10:
    fails.append("only %d inputs in the single-process run" % n)
sys.path.insert(0, os.path.join(src, "scripts", "report"))
import results
for name in ("array", "parallel"):
    p = os.path.join(out, name, "merged.json")
    if not os.path.exists(p):
        if name == "array":
            fails.append("no merged.json of the array job")
        continue
    merged = json.load(open(p))
    a, b = strip(single), strip(merged)
    if a != b:
        keys = [k for k in a if a[k] != b.get(k)]
        bad = [i["name"] for i, j in zip(a["inputs"], b.get("inputs", [])) if i != j][:5]
        fails.append("%s: merged results differ from the single process in %s %s" % (name, keys, bad))
    # the report section of both, times set to 0: the same Markdown
    md = []
    for d in (single, merged):
        w = os.path.join(out, name + "-report-%d" % len(md))
        os.makedirs(w, exist_ok=True)
        with open(os.path.join(w, "mesh.json"), "w") as f:
            json.dump(zero_times(d), f)
        md.append(results.mesh_section(w, os.path.join(out, name + "-plots")))
    if md[0] != md[1]:
        fails.append("%s: the merged report section differs from the single process's" % name)
    print("%s: %d inputs, %d runs, merged == single process (times aside)" % (
        name, len(merged["inputs"]), sum(len(i["runs"]) for i in merged["inputs"])))
for f in fails:
    print("FAIL:", f)
sys.exit(1 if fails else 0)
PYEOF
[ $? -eq 0 ] || fail "merged results"
echo "PASS ($((SECONDS - t0)) s in all)"
