#!/usr/bin/env bash
# The corn-kinect pipeline's ablation (issue 16, point 1): which part of the
# leaves and stem lost is the method and which is our simulated Kinect v2.
# The first COUNT plants of the experiment (preset corn-kinect, seed 1, as
# results/experiments/corn-kinect-pipeline.yaml) go from exact surface
# samples to the experiment's data one sensor effect at a time, each through
# the committed pipeline `corn-kinect`:
#   ideal        --sensor ideal: exact surface samples, no views (no registration)
#   kinect_clean Kinect views at exact poses with the sensor's effects off
#                (crop keys rig.noise_scale = 0, rig.flying_pixels = off,
#                rig.scatter_fraction = 0; the 10-view sampling, the grazing
#                dropout and the depth grid stay)
#   +scatter     the leaves' scattered layer back (rig.scatter_fraction 0.3)
#   +flying      flying pixels back
#   +noise       the axial depth noise back: the preset itself, exact poses
#   +pose        the rig's poses off by 0.5 deg / 2 mm (the experiment's data)
# then on the +pose data, one pipeline change at a time:
#   no_icp       reg.icp:max_correspondence=1e-6 (no pairs: the rig's poses stay)
#   tof_icp      reg.icp at corn-tof's epsilons (0.256 deg, 0.3 mm, 3 rounds: the stage's defaults)
#   half_voxel   filter.voxel:spacing=0.0039 (half the paper's 7.8 mm)
# Writes OUT/ablation.csv: one row per plant and step (the segmentation's
# counts, leaf and stem point precision / recall from segmentation.csv, the
# ICP's pair and plant-point RMS from stages.csv), and OUT/crops/*.yaml.
#   scripts/corn_kinect_ablation.sh [TRAITBENCH] OUT [COUNT]     (COUNT default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -ge 2 ] && [ -x "$1" ]; then tb=$(realpath "$1"); shift; else tb=$here/build/harness/traitbench; fi
out=${1:?usage: corn_kinect_ablation.sh [TRAITBENCH] OUT [COUNT]}
count=${2:-5}
[ -x "$tb" ] || { echo "corn_kinect_ablation: no traitbench binary at $tb" >&2; exit 2; }
commit=$(git -C "$here" rev-parse --short=12 HEAD)
dirty=false
[ -z "$(git -C "$here" status --porcelain --untracked-files=no)" ] || dirty=true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out/crops"
csv=$tmp/ablation.csv
echo "commit,dirty,step,change,plant_id,status,leaves_true,leaves_found,leaves_predicted,leaves_merged,leaves_spurious,leaf_precision,leaf_recall,stem_precision,stem_recall,pair_rms_m,plant_point_rms_m" >"$csv"

# set_key SECTION KEY VALUE FILE: one key of a crop file's section (fails when absent)
set_key() {
  python3 - "$@" <<'PY'
import re, sys
section, key, value, path = sys.argv[1:]
text = open(path).read().split("\n")
inside, done = False, False
for i, line in enumerate(text):
    if re.match(r"^[a-z_]+:", line):
        inside = line.startswith(section + ":")
    elif inside and re.match(rf"^  {key}: ", line):
        text[i] = re.sub(rf"^(  {key}: )\S+", lambda m: m.group(1) + value, line)
        done = True
if not done:
    sys.exit(f"corn_kinect_ablation: no key {section}.{key} in {path}")
open(path, "w").write("\n".join(text))
PY
}

# score STEP CHANGE RUN: rows of RUN's segmentation.csv and stages.csv
score() {
  [ -f "$3/segmentation.csv" ] || { echo "corn_kinect_ablation: $1 $2 wrote no segmentation.csv" >&2; cat "$3.log" >&2; exit 1; }
  python3 - "$commit" "$dirty" "$@" >>"$csv" <<'PY'
import csv, sys
commit, dirty, step, change, run = sys.argv[1:]
icp = {}
for r in csv.DictReader(open(f"{run}/stages.csv")):
    if r["stage"] == "reg.icp":
        v = dict(kv.split("=", 1) for kv in r["values"].split(";") if "=" in kv)
        icp[r["plant_id"]] = (v.get("pair_rms", ""), v.get("plant_point_rms", ""))
for r in csv.DictReader(open(f"{run}/segmentation.csv")):
    rms = icp.get(r["plant_id"], ("", ""))
    print(",".join([commit, dirty, step, change, r["plant_id"], r["status"], r["leaves_true"], r["leaves_found"],
                    r["leaves_predicted"], r["leaves_merged"], r["leaves_spurious"], r["leaf_precision"],
                    r["leaf_recall"], r["stem_precision"], r["stem_recall"], *rms]))
PY
}

# run_step STEP CHANGE DATA [--set ...]
run_step() {
  local step=$1 change=$2 data=$3 run
  shift 3
  run=$tmp/run-${step#+}-$change
  "$tb" run --dataset "$data" --pipeline corn-kinect "$@" --out "$run" --quiet --bootstrap 0 --jobs 1 \
    >"$run.log" 2>&1 || true
  score "$step" "$change" "$run"
}

base=$tmp/corn-kinect.yaml
"$tb" crop show corn-kinect >"$base"
for step in ideal kinect_clean +scatter +flying +noise +pose; do
  crop=$out/crops/corn-kinect-${step#+}.yaml
  cp "$base" "$crop"
  extra=(--write-views)
  case $step in
    ideal) extra=(--sensor ideal) ;;
    kinect_clean) set_key rig noise_scale 0 "$crop"; set_key rig flying_pixels off "$crop"; set_key rig scatter_fraction 0 "$crop" ;;
    +scatter) set_key rig noise_scale 0 "$crop"; set_key rig flying_pixels off "$crop" ;;
    +flying) set_key rig noise_scale 0 "$crop" ;;
    +noise) ;;
    +pose) extra+=(--pose-error-deg 0.5 --pose-error-m 0.002) ;;
  esac
  data=$tmp/data-${step#+}
  "$tb" synth --crop "$crop" --count "$count" --seed 1 --out "$data" --quiet "${extra[@]}" >/dev/null
  run_step "$step" none "$data"
done
pose=$tmp/data-pose
run_step +pose no_icp "$pose" --set reg.icp:max_correspondence=0.000001
run_step +pose tof_icp "$pose" --set reg.icp:rounds=3 --set reg.icp:rotation_epsilon_deg=0.256 \
  --set reg.icp:translation_epsilon=0.0003
run_step +pose half_voxel "$pose" --set filter.voxel:spacing=0.0039
mv "$csv" "$out/ablation.csv"
echo "wrote $out/ablation.csv ($(($(wc -l <"$out/ablation.csv") - 1)) rows) from commit $commit$([ $dirty = false ] || echo ' (dirty tree)')"
