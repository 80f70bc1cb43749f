#!/usr/bin/env bash
# The accuracy gate: runs the main job (every method on the built-in
# analytic leaves, `traitbench run` without arguments) and compares its
# summary with the committed baseline (`traitbench compare`: exit 1 when any
# metric got worse beyond its tolerance, listing what regressed).
#   scripts/check_baseline.sh TRAITBENCH_BINARY [BASELINE_DIR]
#   scripts/check_baseline.sh TRAITBENCH_BINARY [BASELINE_DIR] --update   # after an intended change
# BASELINE_DIR defaults to results/baselines/builtin. A method added since
# the baseline is not judged until the baseline is updated; one removed or
# failing more is a regression.
set -euo pipefail
bin=${1:?usage: check_baseline.sh TRAITBENCH_BINARY [BASELINE_DIR] [--update]}
here=$(cd "$(dirname "$0")/.." && pwd)
base=${2:-$here/results/baselines/builtin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run --out "$tmp/run" > "$tmp/run.log" 2>&1 || { cat "$tmp/run.log" >&2; exit 2; }
if [ "${3:-}" = "--update" ]; then
  mkdir -p "$base"
  cp "$tmp/run/summary.csv" "$base/summary.csv.new" && mv "$base/summary.csv.new" "$base/summary.csv"
  echo "baseline updated: $base/summary.csv"
  exit 0
fi
"$bin" compare "$base" "$tmp/run"
