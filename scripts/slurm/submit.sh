#!/usr/bin/env bash
# Submit a sharded traitbench run to Slurm: an array of N shard tasks
# (shard.sbatch) and a merge job that starts once every task succeeded
# (merge.sbatch, --dependency=afterok). Prints "ARRAY_JOB_ID MERGE_JOB_ID"
# on stdout.
#
#   scripts/slurm/submit.sh --dataset DS --shards N --out OUT [--methods GLOB]
#       [--bin TRAITBENCH] [--sbatch ARG]... [-- RUN_ARGS...]
#
# OUT must be new (or empty) and visible from every node: the tasks write
# OUT/shards/<i>, the merge OUT/final, Slurm's logs go to OUT/logs.
# --bin defaults to traitbench on PATH; --methods to '*'. --sbatch ARG
# (repeatable) goes to both sbatch calls (--partition=..., --time=...,
# --cpus-per-task=...; sbatch's SBATCH_* variables work too). RUN_ARGS go to
# every `traitbench run` (--seed, --set, ...); a --bootstrap among them goes
# to the merge as well, which writes the summaries.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { sed -n '7,8p' "${BASH_SOURCE[0]}" | sed 's/^# //' >&2; exit 2; }

bin=traitbench dataset="" methods='*' shards="" out=""
sbatch_args=() run_args=() merge_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --dataset) dataset=${2:?}; shift 2 ;;
    --methods) methods=${2:?}; shift 2 ;;
    --shards) shards=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --bin) bin=${2:?}; shift 2 ;;
    --sbatch) sbatch_args+=("${2:?}"); shift 2 ;;
    --) shift; run_args=("$@"); break ;;
    -h|--help) usage ;;
    *) echo "submit: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -n "$dataset" ] && [ -n "$out" ] || usage
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit: --shards needs a positive count" >&2; exit 2; }
for ((i = 0; i < ${#run_args[@]}; i++)); do
  case "${run_args[i]}" in
    --bootstrap) merge_args=(--bootstrap "${run_args[i + 1]:-}") ;;
    --bootstrap=*) merge_args=("${run_args[i]}") ;;
  esac
done

# The jobs run a copy of the scripts, maybe elsewhere: absolute paths only.
found=$(command -v "$bin") || { echo "submit: no traitbench binary '$bin' (--bin)" >&2; exit 2; }
bin=$(realpath "$found")
[ -f "$dataset/manifest.csv" ] || { echo "submit: no $dataset/manifest.csv" >&2; exit 2; }
dataset=$(realpath "$dataset")
if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then
  echo "submit: $out is not empty (old shards would be merged): choose a new --out" >&2
  exit 2
fi
mkdir -p "$out/logs"
out=$(realpath "$out")

array=$(sbatch --parsable --array="0-$((shards - 1))" --output="$out/logs/shard-%a.out" \
  "${sbatch_args[@]}" "$here/shard.sbatch" "$bin" "$dataset" "$methods" "$shards" "$out" \
  "${run_args[@]}")
array=${array%%;*}   # "id;cluster" on multi-cluster set-ups
# --kill-on-invalid-dep: a failed shard cancels the merge instead of leaving
# it pending forever.
if ! merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.out" "${sbatch_args[@]}" "$here/merge.sbatch" "$bin" "$dataset" \
  "$out" "${merge_args[@]}"); then
  scancel "$array" || true
  echo "submit: the merge job was refused; cancelled array job $array" >&2
  exit 1
fi
merge=${merge%%;*}
echo "submit: array job $array ($shards shards), merge job $merge -> $out/final" >&2
echo "$array $merge"
