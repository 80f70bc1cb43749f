#!/usr/bin/env bash
# Rebuilds every committed output under results/ from one clean commit (issue
# 17, point 5): the standard suite's baselines, every experiment file of
# results/experiments/, the real-data runs (maize-polycam, its segmentation
# at three DoN thresholds, the sorghum Kinect v2 frames through corn-kinect's
# pipeline) and the maize sim-to-real check. Each report records the commit
# it was made from; tests/results/committed_reports_test.sh fails when one
# names a tree with uncommitted changes, so this script refuses to start on
# one (commit first, then reproduce, then commit the outputs).
#   scripts/reproduce_all.sh [TRAITBENCH] [DATA_ROOT]
# TRAITBENCH: the binary (default build/harness/traitbench); DATA_ROOT: the
# folder holding real/ (default $TRAITBENCH_DATA, else ../shared/data).
# Prints each step's time and the total; the README gives the measured total.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
tb=$(realpath "${1:-$here/build/harness/traitbench}")
root=${2:-${TRAITBENCH_DATA:-$here/../shared/data}}
cd "$here"
[ -x "$tb" ] || { echo "reproduce_all: no traitbench binary at $tb (build first)" >&2; exit 2; }
[ -d "$root/real" ] || { echo "reproduce_all: no real/ under the data root $root (set TRAITBENCH_DATA)" >&2; exit 2; }
if [ -n "$(git status --porcelain --untracked-files=no)" ]; then
  echo "reproduce_all: the tree has uncommitted changes; the reports would name them. Commit first:" >&2
  git status --short --untracked-files=no >&2
  exit 2
fi
commit=$(git rev-parse --short=12 HEAD)
echo "reproduce_all: every output from commit $commit"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$(date +%s)
step() {  # step NAME COMMAND...: runs it, prints its time
  local name=$1 t0
  shift
  t0=$(date +%s)
  echo "== $name"
  "$@"
  echo "== $name: $(($(date +%s) - t0)) s"
}

step baselines scripts/check_baseline.sh "$tb" --update
for f in results/experiments/*.yaml; do
  name=$(basename "$f" .yaml)
  step "$name" "$tb" experiment "$f" --out "results/$name"
done

scripts/maize_polycam_dataset.sh "$root" "$tmp/maize" >/dev/null
step maize-polycam "$tb" run --dataset "$tmp/maize" --methods 'area.*,lw.boundary_polygon,perimeter.*' \
  --out results/maize-polycam --jobs 1 --force
step maize-polycam-segmentation "$tb" run --pipeline mvs-ornamentals-segmentation --dataset "$tmp/maize" \
  --out results/maize-polycam-segmentation --bootstrap 200 --set seg.stem_don:threshold=0.09 --force
for t in 0.03 0.2; do
  step "maize-polycam-segmentation threshold $t" "$tb" run --pipeline mvs-ornamentals-segmentation \
    --dataset "$tmp/maize" --out "results/maize-polycam-segmentation/threshold_$t" --bootstrap 0 \
    --set "seg.stem_don:threshold=$t" --force
done

scripts/sorghum_kinect2_dataset.sh "$root" "$tmp/sorghum" >/dev/null
step sorghum-kinect2 "$tb" run --pipeline corn-kinect --dataset "$tmp/sorghum" --out results/sorghum-kinect2/pipeline \
  --bootstrap 0 --force \
  --set filter.box:z_min=0.2 --set filter.box:z_max=0.85 --set filter.box:x_min=-0.35 --set filter.box:x_max=0.35 \
  --set filter.box:y_min=-0.35 --set filter.box:y_max=0.35 \
  --set reg.icp:crop_radius=0.35 --set reg.icp:crop_z_min=0.005 --set reg.icp:crop_z_max=0.85

step maize-sim-to-real scripts/maize_sim_to_real.sh "$tb" "$root"

echo "reproduce_all: done in $(($(date +%s) - start)) s from commit $commit; check the findings texts against the" \
  "new files, then commit results/"
