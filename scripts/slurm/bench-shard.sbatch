#!/usr/bin/env bash
# One shard of a cdt3-bench mesh run, as a task of a Slurm array job:
#   sbatch --array=1-N scripts/slurm/bench-shard.sbatch OUTDIR [cdt3-bench mesh options...]
# Task K of the array (SLURM_ARRAY_TASK_ID, 1..N; N = SLURM_ARRAY_TASK_COUNT)
# runs `cdt3-bench mesh OPTIONS --shard K/N --jsonl OUTDIR/shard-K-of-N.jsonl`;
# `cdt3-bench merge OUTDIR/shard-*-of-N.jsonl` then makes the one result set
# (scripts/slurm/run-array does both). The input list must be the same for every
# task (the same manifests and paths): the partition is by position in it.
# CDT3_BIN (default: build/bin of the folder sbatch was called from) locates
# cdt3-bench; every task runs in the folder sbatch was called from.
#SBATCH --job-name=cdt3-bench
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
out=${1:?usage: bench-shard.sbatch OUTDIR [cdt3-bench mesh options...]}
shift
k=${SLURM_ARRAY_TASK_ID:?not a task of a Slurm array job (sbatch --array=1-N)}
n=${SLURM_ARRAY_TASK_COUNT:?not a task of a Slurm array job}
[ "${SLURM_ARRAY_TASK_MIN:-1}" = 1 ] || { echo "bench-shard.sbatch: the array must be 1-N" >&2; exit 2; }
cd "${SLURM_SUBMIT_DIR:-.}"
bin=${CDT3_BIN:-build/bin}
mkdir -p "$out"
exec "$bin/cdt3-bench" mesh "$@" --shard "$k/$n" --jsonl "$out/shard-$k-of-$n.jsonl" \
  > "$out/shard-$k-of-$n.txt"
