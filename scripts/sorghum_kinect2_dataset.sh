#!/usr/bin/env bash
# Writes a traitbench dataset folder for the 12 raw Kinect v2 depth frames of
# ../shared/data/real/sorghum-kinect2-depth (one potted sorghum on a
# turntable, 30 deg between frames; no truth): manifest.csv with one plant
# row whose `views` column names the folder itself, and views.csv
# (datasets/views.hpp) listing each frame by its absolute path (the frames
# have no licence: they are referenced, never copied), the depth
# intrinsics, the table angle and the turntable axis.
#   scripts/sorghum_kinect2_dataset.sh DATA_ROOT OUT_DIR
# DATA_ROOT: the folder holding real/ (default $TRAITBENCH_DATA or ../shared/data).
# Then, e.g.:
#   traitbench register --views OUT_DIR --out sorghum.ply --icp --picture sorghum.png
#
# Values (results/sorghum-kinect2/README.md tells how they were found):
#   intrinsics: not stored with the frames; the Kinect v2's usual factory
#       values fx = fy = 365 px, cx = 256, cy = 212 (../shared/data/real/README.md),
#       principal point in integral pixel coordinates (pixel_offset 0).
#       FX=... FY=... override the focal lengths.
#   table angle: frame k (the number after the last '_') at k * STEP deg.
#       The data's README gives 30 deg steps; the frames themselves show
#       the table turning clockwise seen from above (views.csv counts
#       counter-clockwise as positive: negative steps) by 32.17 deg on
#       average (reg.turntable_axis, each consecutive pair aligned by ICP;
#       consecutive views then agree better than with 30 deg). STEP=-32.17
#       by default; STEP=-30 gives the nominal angles.
#   axis: camera frame, metres; the point on the turntable's top, the
#       direction up. See AXIS_* below.
#   depths beyond 2.0 m (the room behind) are dropped.
set -euo pipefail
root=${1:-${TRAITBENCH_DATA:-$(dirname "$0")/../../shared/data}}
out=${2:?usage: sorghum_kinect2_dataset.sh DATA_ROOT OUT_DIR}
src=$(cd "$root/real/sorghum-kinect2-depth" && pwd) || {
  echo "sorghum_kinect2_dataset: no real/sorghum-kinect2-depth under $root" >&2; exit 1; }
STEP=${STEP:--32.17}
FX=${FX:-365} FY=${FY:-365} CX=256 CY=212  # FX and FY override (the README's 355 and 375 px comparison)
# The turntable axis as reg.turntable_axis estimated it (traitbench register
# --axis) from a first guess: the floor plane's normal (RANSAC plane of
# frame 0, -0.0041 -0.9384 -0.3454) through the centre of a circle fitted to
# the turntable disc's top 6 cm above the floor (-0.0655 0.5819 1.1883);
# results/sorghum-kinect2/README.md. AXIS_POINT and AXIS_DIR override.
AXIS_POINT=${AXIS_POINT:-"-0.0737 0.5857 1.1793"}
AXIS_DIR=${AXIS_DIR:-"-0.0132 -0.9247 -0.3806"}
read -r ax ay az <<< "$AXIS_POINT"
read -r dx dy dz <<< "$AXIS_DIR"
mkdir -p "$out"
tmp=$(mktemp "$out/.views.XXXXXX")
trap 'rm -f "$tmp"' EXIT
{
  echo "# Kinect v2 depth frames of one potted sorghum (MulletLab; alexjfoote/plant-phenotyping-system 70d70f0),"
  echo "# described by scripts/sorghum_kinect2_dataset.sh; format: traitbench datasets/views.hpp"
  echo "view,depth,fx,fy,cx,cy,pixel_offset,table_angle_deg,axis_x,axis_y,axis_z,axis_dx,axis_dy,axis_dz,max_depth_m"
  for f in "$src"/DepthImage_*_*.png; do
    base=$(basename "$f" .png)
    k=${base##*_}
    angle=$(awk -v k="$k" -v s="$STEP" 'BEGIN {printf "%.10g", k * s}')
    echo "$k,$f,$FX,$FY,$CX,$CY,0,$angle,$ax,$ay,$az,$dx,$dy,$dz,2.0"
  done | sort -t, -k1,1n
} > "$tmp"
mv "$tmp" "$out/views.csv"
cat > "$tmp" <<EOF
sample_id,path,level,unit,species,sensor,group,views
sorghum_kinect2,,plant,m,sorghum_bicolor,kinect_v2,plant,.
EOF
mv "$tmp" "$out/manifest.csv"
trap - EXIT
echo "wrote $out/manifest.csv and $out/views.csv ($(($(grep -vc '^#' "$out/views.csv") - 1)) frames)"
