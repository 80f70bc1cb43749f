#!/usr/bin/env bash
# Rebuilds every committed output under results/ from one clean commit (issue
# 17, point 5): the standard suite's baselines, every experiment file of
# results/experiments/, the real-data runs (maize-polycam, its segmentation
# at three DoN thresholds, the sorghum Kinect v2 frames through corn-kinect's
# pipeline and through `traitbench register` in each pose configuration its
# README reports) and the maize sim-to-real check. Each report records the commit
# it was made from and whether the tree was clean; tests/results/
# committed_reports_test.cpp fails on a committed report that names an
# uncommitted tree. So this script refuses to start on a dirty tree, and
# every output is written to a staging folder first and copied into results/
# only when all have run (an output written into results/ would make the
# tree dirty for the runs after it). Then commit results/.
#   scripts/reproduce_all.sh [--only NAME[,NAME...]] [TRAITBENCH] [DATA_ROOT]
# NAME: baselines, an experiment file's name, maize-polycam,
# maize-polycam-segmentation, sorghum-kinect2, maize-sim-to-real, mvs-ornamentals-ablation.
# TRAITBENCH: the binary (default build/harness/traitbench); DATA_ROOT: the
# folder holding real/ (default $TRAITBENCH_DATA, else ../shared/data).
# Prints each step's time and the total; the README gives the measured total.
# A step that fails does not stop the others; then nothing is copied into
# results/ and the script exits 1 naming the failed steps (the staged outputs
# are kept for a look).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
only=""
if [ "${1:-}" = --only ]; then only=",${2:?--only needs names},"; shift 2; fi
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
stage=$tmp/results  # mirrors results/
mkdir -p "$stage"
start=$(date +%s)
wanted() { [ -z "$only" ] || [[ $only == *",$1,"* ]]; }
failed=()
step() {  # step NAME COMMAND...: runs it when wanted, prints its time; a failing step does not stop the others
  local name=$1 t0
  shift
  wanted "$name" || return 0
  t0=$(date +%s)
  echo "== $name"
  local rc
  set +e
  ( set -e; "$@" )  # not in an `if`: there bash would ignore set -e inside the step
  rc=$?
  set -e
  if [ $rc -eq 0 ]; then
    echo "== $name: $(($(date +%s) - t0)) s"
  else
    echo "== $name: FAILED (exit $rc) after $(($(date +%s) - t0)) s" >&2
    failed+=("$name")
  fi
}

step baselines env BASELINE_DIR="$stage/baselines" scripts/check_baseline.sh "$tb" --update
# The runs the findings quote beside an experiment, on its data (each command
# is the one the findings text gives):
extra_runs() {  # extra_runs NAME: after experiment NAME, into its folder
  local dir=$stage/$1
  case $1 in
    maranta-area)  # AREA_FINDINGS: GPT with the paper's pre-processing off
      for r in 3 10; do
        "$tb" run --dataset "$dir/data" --methods area.gpt_mesh --set area.gpt_mesh:voxel_spacings=0 \
          --set area.gpt_mesh:mls_spacings=0 --set "area.gpt_mesh:radius_spacings=$r" \
          --out "$dir/gpt_without_preprocessing_radius$r" --quiet
      done ;;
    corn-kinect-pipeline)  # its pipeline with the paper's stalk-to-z step (reg.principal_axis) on plants 1, 5, 9, 13, 17
      mkdir -p "$dir/principal_axis"
      sed -e 's/^name: corn-kinect$/name: corn-kinect-principal-axis/' \
        -e 's/^  - stage: seg.stem_ellipse$/  - stage: reg.principal_axis\n  - stage: seg.stem_ellipse/' \
        harness/pipelines/corn-kinect.yaml >"$dir/principal_axis/pipeline.yaml"
      grep -q "stage: reg.principal_axis" "$dir/principal_axis/pipeline.yaml"
      "$tb" run --dataset "$dir/data" --pipeline "$dir/principal_axis/pipeline.yaml" --shard 0/4 --bootstrap 0 \
        --out "$dir/principal_axis" --quiet ;;
    corn-tof-pipeline)  # PIPELINE_FINDINGS: the boundary polygon on the labelled leaves
      "$tb" run --dataset "$dir/data" --methods lw.boundary_polygon,area.boundary_polygon \
        --out "$dir/boundary_polygon_perfect_segmentation" --quiet ;;
  esac
}
experiment() {  # experiment FILE NAME
  "$tb" experiment "$1" --out "$stage/$2"
  extra_runs "$2"
}
for f in results/experiments/*.yaml; do
  name=$(basename "$f" .yaml)
  step "$name" experiment "$f" "$name"
done

scripts/maize_polycam_dataset.sh "$root" "$tmp/maize" >/dev/null
step maize-polycam "$tb" run --dataset "$tmp/maize" --methods 'area.*,lw.boundary_polygon,perimeter.*' \
  --out "$stage/maize-polycam" --jobs 1
segmentation() {
  "$tb" run --pipeline mvs-ornamentals-segmentation --dataset "$tmp/maize" --out "$stage/maize-polycam-segmentation" \
    --bootstrap 200 --set seg.stem_don:threshold=0.09
  for t in 0.03 0.2; do
    "$tb" run --pipeline mvs-ornamentals-segmentation --dataset "$tmp/maize" \
      --out "$stage/maize-polycam-segmentation/threshold_$t" --bootstrap 0 --set "seg.stem_don:threshold=$t"
  done
}
step maize-polycam-segmentation segmentation

scripts/sorghum_kinect2_dataset.sh "$root" "$tmp/sorghum" >/dev/null
# The sorghum frames: corn-kinect's pipeline, then `traitbench register` on
# each pose configuration results/sorghum-kinect2/README.md reports, its
# printed output in register/NAME.txt (first line: the views and the
# command). The views folders and clouds stay in $tmp; the commands run from
# $tmp with relative paths, so that the printed text names no temporary
# folder (the pictures: results/sorghum-kinect2/*.png, i.e. the staging copy).
sorghum_guess_point="-0.0655 0.5819 1.1883" sorghum_guess_dir="-0.0041 -0.9384 -0.3454"  # the first-guess axis
sorghum_icp=(--icp --set reg.icp.sequential=false --set reg.icp.crop_radius=0.35 --set reg.icp.crop_z_min=0.005
  --set reg.icp.crop_z_max=0.85)
sorghum_views() {  # sorghum_views NAME [VAR=VALUE...]: a views folder by scripts/sorghum_kinect2_dataset.sh
  local name=$1
  shift
  env "$@" scripts/sorghum_kinect2_dataset.sh "$root" "$tmp/sorghum-register/$name" >/dev/null
  local a text=""
  for a; do
    [[ $a == *" "* ]] && a="${a%%=*}=\"${a#*=}\""
    text+="$a "
  done
  sorghum_env[$name]=$text
}
sorghum_register() {  # sorghum_register NAME VIEWS ARGS...: register/NAME.txt
  local name=$1 views=$2 env
  shift 2
  env=${sorghum_env[$views]}
  {
    echo "# views: ${env}scripts/sorghum_kinect2_dataset.sh DATA_ROOT sorghum-register/$views;" \
      "traitbench register --views sorghum-register/$views --out sorghum-register/$name.ply $*"
    (cd "$tmp" && "$tb" register --views "sorghum-register/$views" --out "sorghum-register/$name.ply" "$@")
  } > "$stage/sorghum-kinect2/register/$name.txt"
}
sorghum() {
  "$tb" run --pipeline corn-kinect --dataset "$tmp/sorghum" --out "$stage/sorghum-kinect2/pipeline" --bootstrap 0 \
    --set filter.box:z_min=0.2 --set filter.box:z_max=0.85 --set filter.box:x_min=-0.35 --set filter.box:x_max=0.35 \
    --set filter.box:y_min=-0.35 --set filter.box:y_max=0.35 \
    --set reg.icp:crop_radius=0.35 --set reg.icp:crop_z_min=0.005 --set reg.icp:crop_z_max=0.85
  declare -gA sorghum_env=()
  mkdir -p "$stage/sorghum-kinect2/register"
  local guess=(AXIS_POINT="$sorghum_guess_point" AXIS_DIR="$sorghum_guess_dir")
  sorghum_views sorghum-kinect2                      # the script's defaults: 32.17 deg steps, estimated axis
  sorghum_views nominal STEP=-30 "${guess[@]}"       # the data README's 30 deg, the first-guess axis
  sorghum_views step_guess_axis "${guess[@]}"        # 32.17 deg, the first-guess axis
  sorghum_views nominal_estimated_axis STEP=-30      # 30 deg, the estimated axis
  sorghum_views nominal_fx355 FX=355 FY=355 STEP=-30 "${guess[@]}"
  sorghum_views nominal_fx375 FX=375 FY=375 STEP=-30 "${guess[@]}"
  sorghum_register registered sorghum-kinect2 "${sorghum_icp[@]}" --picture results/sorghum-kinect2/registered.png
  sorghum_register nominal_turntable_only nominal --set reg.turntable.crop_radius=0.35 \
    --set reg.turntable.crop_z_min=0.005 --set reg.turntable.crop_z_max=0.85 \
    --picture results/sorghum-kinect2/nominal_turntable_only.png
  sorghum_register nominal_icp nominal "${sorghum_icp[@]}"
  sorghum_register nominal_estimated_axis nominal_estimated_axis
  sorghum_register axis_from_nominal nominal --axis                   # the axis estimate from the first guess
  sorghum_register axis_from_guess step_guess_axis --axis             # the axis scripts/sorghum_kinect2_dataset.sh holds
  sorghum_register axis_fixed_point sorghum-kinect2 --axis            # again from its own estimate
  sorghum_register axis_from_nominal_fx355 nominal_fx355 --axis
  sorghum_register axis_from_nominal_fx375 nominal_fx375 --axis
}
step sorghum-kinect2 sorghum

step maize-sim-to-real scripts/maize_sim_to_real.sh "$tb" "$root" "$stage/maize-sim-to-real"

step mvs-ornamentals-ablation scripts/mvs_ornamentals_ablation.sh "$tb" "$stage/mvs-ornamentals-ablation"

# A failed step: nothing goes into results/ (it would mix this commit's
# outputs with older ones); the staged outputs are kept for a look.
if [ ${#failed[@]} -gt 0 ]; then
  trap - EXIT
  echo "reproduce_all: ${#failed[@]} step(s) failed: ${failed[*]}; results/ is unchanged; the other steps'" \
    "outputs are in $stage" >&2
  exit 1
fi
# Everything ran from the clean commit: now into results/ (the committed
# texts beside the outputs, README.md and FINDINGS.md, are not touched).
cp -r "$stage/." results/
echo "reproduce_all: done in $(($(date +%s) - start)) s from commit $commit; check the findings texts against the" \
  "new files (tests/results/claims_test.cpp), then commit results/"
