#!/usr/bin/env bash
# Writes a traitbench dataset folder (manifest.csv only) for the real maize
# leaves of ../shared/data/real/maize-polycam-leafarea: one leaf row per
# labelled leaf (label k >= 2 is leaf k-1 from the bottom), truth leaf_area =
# the mean of the 3-4 hand measurements of leaf_area.csv (cm², one-sided),
# converted to m². The scans are referenced where they are (absolute paths;
# their licence does not allow copying them).
#   scripts/maize_polycam_dataset.sh DATA_ROOT OUT_DIR
# DATA_ROOT: the folder holding real/ (default $TRAITBENCH_DATA or ../shared/data).
set -euo pipefail
root=${1:-${TRAITBENCH_DATA:-$(dirname "$0")/../../shared/data}}
out=${2:?usage: maize_polycam_dataset.sh DATA_ROOT OUT_DIR}
src=$(cd "$root/real/maize-polycam-leafarea" && pwd) || {
  echo "maize_polycam_dataset: no real/maize-polycam-leafarea under $root" >&2; exit 1; }
mkdir -p "$out"
tmp=$(mktemp "$out/.manifest.XXXXXX")
trap 'rm -f "$tmp"' EXIT
{
  echo "sample_id,path,level,unit,label,species,sensor,group,leaf_area"
  for f in "$src"/*_labeled.txt; do
    base=$(basename "$f")
    # 28.2.23_6_edited_no_rgb_labeled.txt: day.month.year_plant_...
    plant=$(echo "$base" | cut -d_ -f2)
    date=$(echo "$base" | cut -d_ -f1 | awk -F. '{printf "%d/%d/20%s", $2, $1, $3}')
    # Labels present in the scan.
    awk '{sub(/\r$/, ""); print $4}' "$f" | sort -n | uniq | while read -r label; do
      [ "$label" -ge 2 ] || continue
      leaf=$((label - 1))
      area=$(awk -F, -v d="$date" -v p="$plant" -v l="$leaf" \
        '{sub(/\r$/, "")} NR > 1 && $1 == d && $2 == p && $3 == l {s += $4; n++} END {if (n) printf "%.10g", s / n * 1e-4}' \
        "$src/leaf_area.csv")
      echo "maize_p${plant}_leaf_$(printf %02d "$leaf"),$f,leaf,m,$label,zea_mays,polycam,plant_$plant,$area"
    done
  done
} > "$tmp"
mv "$tmp" "$out/manifest.csv"
trap - EXIT
echo "wrote $out/manifest.csv ($(($(wc -l < "$out/manifest.csv") - 1)) leaves)"
