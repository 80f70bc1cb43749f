#!/usr/bin/env bash
# The merge after a sharded traitbench run: joins OUT/shards/* into
# OUT/final (results, summaries and report as one unsharded run writes them;
# traitbench merge refuses an incomplete or mixed set of shards).
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID merge.sbatch TRAITBENCH DATASET OUT [MERGE_ARGS...]
#SBATCH --job-name=traitbench-merge
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: sbatch $0 TRAITBENCH DATASET OUT [MERGE_ARGS...]" >&2; exit 2; }
bin=$1 dataset=$2 out=$3
shift 3
shopt -s nullglob
shards=("$out"/shards/*)
[ ${#shards[@]} -gt 0 ] || { echo "merge: no shards in $out/shards" >&2; exit 1; }
echo "traitbench merge of ${#shards[@]} shards on $(hostname): $dataset"
exec "$bin" merge --dataset "$dataset" --out "$out/final" "$@" "${shards[@]}"
