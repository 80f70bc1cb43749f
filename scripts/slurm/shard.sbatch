#!/usr/bin/env bash
# One shard of a sharded traitbench run, as a Slurm array task: task i of an
# array of N runs the samples at manifest positions i, i+N, i+2N, ...
#
#   sbatch --array=0-(N-1) shard.sbatch TRAITBENCH DATASET METHODS N OUT [RUN_ARGS...]
#
# writes OUT/shards/$SLURM_ARRAY_TASK_ID. submit.sh submits it together with
# merge.sbatch; paths should be absolute (Slurm runs a copy of this script).
#SBATCH --job-name=traitbench-shard
set -euo pipefail
[ $# -ge 5 ] || { echo "usage: sbatch --array=0-(N-1) $0 TRAITBENCH DATASET METHODS N OUT [RUN_ARGS...]" >&2; exit 2; }
bin=$1 dataset=$2 methods=$3 shards=$4 out=$5
shift 5
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-$((shards - 1))}"
# As many parallel samples as the task has CPUs (traitbench's default, all
# the node's cores, would crowd the other tasks there), unless RUN_ARGS say.
cpus=${SLURM_CPUS_PER_TASK:-${SLURM_JOB_CPUS_PER_NODE:-}}
cpus=${cpus%%[!0-9]*}   # "2(x3)" -> 2
jobs=()
[ -z "$cpus" ] || jobs=(--jobs "$cpus")
for a in "$@"; do case "$a" in --jobs|--jobs=*) jobs=() ;; esac; done
echo "traitbench shard $SLURM_ARRAY_TASK_ID/$shards on $(hostname): $dataset, methods $methods"
# --resume: a task Slurm requeues (preempted, node failure) goes on from its
# journal; the first try, with no journal yet, starts the shard.
exec "$bin" run --resume --dataset "$dataset" --methods "$methods" \
  --shard "$SLURM_ARRAY_TASK_ID/$shards" --out "$out/shards/$SLURM_ARRAY_TASK_ID" "${jobs[@]}" "$@"
