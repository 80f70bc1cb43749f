#!/usr/bin/env bash
# The mvs-ornamentals pipeline's ablation (issue 16, point 1): which part of
# the leaves lost is the method and which is our simulated multi-view-stereo
# cloud. For each paper preset (maranta-mvs, dieffenbachia-mvs; 2 samples,
# seed 1, the experiments' plants) the pipeline `mvs-ornamentals` runs at the
# paper's DoN threshold (III-B: 0.03 Maranta, 0.09 Dieffenbachia) on
#   ideal      the preset's plants through `--sensor ideal` (exact surface
#              samples, no noise, no holes)
#   mvs_clean  the mvs sensor with its noise, leaf thickening and texture
#              holes switched off (crop keys mvs.noise_sd_m = 0,
#              mvs.leaf_thickening_m = 0, mvs.contrast_reference = 1e-6)
#   +holes     the preset's texture holes (contrast_reference back)
#   +thickening the preset's leaf thickening (0.3 mm)
#   +noise     the preset's noise (0.5 mm): the preset itself
# each with two readings of the DoN radii: `measured` (the stage's default:
# r1 = 2 x the sampling step measured on the cloud) and `paper` (III-B's
# printed radii: r1 = 0.004 m for Maranta sample 1, 0.001 m for
# Dieffenbachia sample 1, i.e. seg.stem_don spacing 0.002 / 0.0005).
# Writes OUT/ablation.csv (one row per plant, step and reading: points into
# the stem removal, its DoN leaf candidates and fill-back, then the
# segmentation's counts and point precision / recall from segmentation.csv)
# and OUT/crops/*.yaml (the crop files of each step).
#   scripts/mvs_ornamentals_ablation.sh [TRAITBENCH] OUT
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -ge 2 ]; then tb=$(realpath "$1"); shift; else tb=$here/build/harness/traitbench; fi
out=${1:?usage: mvs_ornamentals_ablation.sh [TRAITBENCH] OUT}
[ -x "$tb" ] || { echo "mvs_ornamentals_ablation: no traitbench binary at $tb" >&2; exit 2; }
commit=$(git -C "$here" rev-parse --short=12 HEAD)
dirty=false
[ -z "$(git -C "$here" status --porcelain --untracked-files=no)" ] || dirty=true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out/crops"
csv=$tmp/ablation.csv
echo "commit,dirty,preset,step,radii,plant_id,status,points_in,don_leaf_points,filled_back,r1_m,leaves_true,leaves_found,leaves_predicted,leaves_merged,leaves_spurious,leaf_precision,leaf_recall,stem_precision,stem_recall" >"$csv"

# set KEY VALUE FILE: one mvs key of a crop file (fails when the key is absent)
set_key() {
  grep -q "^  $1: " "$3" || { echo "mvs_ornamentals_ablation: no key $1 in $3" >&2; exit 1; }
  sed -i "s/^\(  $1: \)[^ ]*/\1$2/" "$3"
}

for spec in maranta-mvs:0.03:0.002 dieffenbachia-mvs:0.09:0.0005; do
  IFS=: read -r preset threshold paper_spacing <<<"$spec"
  base=$tmp/$preset.yaml
  "$tb" crop show "$preset" >"$base"
  for step in ideal mvs_clean +holes +thickening +noise; do
    crop=$out/crops/$preset-${step#+}.yaml
    cp "$base" "$crop"
    sensor=()
    case $step in
      ideal) sensor=(--sensor ideal) ;;
      mvs_clean) set_key noise_sd_m 0 "$crop"; set_key leaf_thickening_m 0 "$crop"; set_key contrast_reference 0.000001 "$crop" ;;
      +holes) set_key noise_sd_m 0 "$crop"; set_key leaf_thickening_m 0 "$crop" ;;
      +thickening) set_key noise_sd_m 0 "$crop" ;;
      +noise) ;;
    esac
    data=$tmp/data-$preset-${step#+}
    "$tb" synth --crop "$crop" --count 2 --seed 1 --out "$data" --quiet "${sensor[@]}" >/dev/null
    for radii in measured paper; do
      set=(--set "seg.stem_don:threshold=$threshold")
      [ "$radii" = measured ] || set+=(--set "seg.stem_don:spacing=$paper_spacing")
      run=$tmp/run-$preset-${step#+}-$radii
      "$tb" run --dataset "$data" --pipeline mvs-ornamentals "${set[@]}" --out "$run" --quiet --bootstrap 0 \
        --jobs 1 >"$run.log" 2>&1 || true
      [ -f "$run/segmentation.csv" ] || { echo "mvs_ornamentals_ablation: $preset $step $radii wrote no segmentation.csv" >&2; cat "$run.log" >&2; exit 1; }
      # stages.csv: the stem removal's values per plant (key=value;...)
      /usr/bin/env python3 - "$run" "$commit" "$dirty" "$preset" "$step" "$radii" >>"$csv" <<'EOF'
import csv, sys
run, commit, dirty, preset, step, radii = sys.argv[1:]
don = {}
for r in csv.DictReader(open(f"{run}/stages.csv")):
    if r["stage"] == "seg.stem_don":
        v = dict(kv.split("=", 1) for kv in r["values"].split(";") if "=" in kv)
        don[r["plant_id"]] = (r["points_in"], v.get("don_leaf_points", ""), v.get("filled_back", ""), v.get("r1", ""))
for r in csv.DictReader(open(f"{run}/segmentation.csv")):
    d = don.get(r["plant_id"], ("", "", "", ""))
    print(",".join([commit, dirty, preset, step, radii, r["plant_id"], r["status"], *d, r["leaves_true"],
                    r["leaves_found"], r["leaves_predicted"], r["leaves_merged"], r["leaves_spurious"],
                    r["leaf_precision"], r["leaf_recall"], r["stem_precision"], r["stem_recall"]]))
EOF
    done
  done
done
mv "$csv" "$out/ablation.csv"
echo "wrote $out/ablation.csv ($(($(wc -l <"$out/ablation.csv") - 1)) rows) from commit $commit$([ $dirty = false ] || echo ' (dirty tree)')"
