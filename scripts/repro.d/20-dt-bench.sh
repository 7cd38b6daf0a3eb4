#!/usr/bin/env bash
# Delaunay bench: cdt3 against CGAL 5.5 and TetGen 1.5 on generated points, one
# process run per point set, systems alternating (cdt3-bench dt). Uniform
# points at N (1M with --full, 200k by default), the other distributions at a
# smaller N, 1M uniform points against CGAL with 1 and 2 threads, and a size
# series for the scaling plot. --check compares the
# tetrahedra of cdt3 and CGAL (and TetGen and CGAL) as sets.
# Writes OUT/dt/NAME.json (read by scripts/report/results.py) and NAME.txt.
set -uo pipefail
out=$1
bin=${CDT3_BIN:-build/bin}
if [ "${CDT3_REPRO_FULL:-0}" = 1 ]; then
  n=1000000; nsmall=200000; rep=5; series=(10000 30000 100000 300000)
else
  n=200000; nsmall=50000; rep=3; series=(10000 30000 100000)
fi
mkdir -p "$out/dt"
start=$SECONDS
run() {
  local name=$1; shift
  local t0=$SECONDS rc=0
  "$bin/cdt3-bench" dt "$@" ${CDT3_PROGRESS_FD:+--progress-fd "$CDT3_PROGRESS_FD"} --json "$out/dt/$name.json" > "$out/dt/$name.txt" 2> "$out/dt/$name.log" || rc=$?
  echo "-- dt $name ($*): exit $rc, $((SECONDS - t0)) s"
  cat "$out/dt/$name.txt"
}
run "uniform-$n" --points "$n" --dist uniform --repeat "$rep" --seed 1 --check
for d in sphere grid clustered; do
  run "$d-$nsmall" --points "$nsmall" --dist "$d" --repeat "$rep" --seed 1 --check
done
# issue targets at 1M uniform points, cdt3 against CGAL with one and with two
# threads (cdt3's result does not depend on them: --check compares with CGAL)
for t in 1 2; do
  run "target-1000000-t$t" --points 1000000 --dist uniform --vs cgal --repeat "$rep" --seed 1 --threads "$t" --check
done
for s in "${series[@]}"; do
  run "series-uniform-$s" --points "$s" --dist uniform --repeat "$rep" --seed 2
done
echo $((SECONDS - start)) > "$out/dt/duration_s"
exit 0
