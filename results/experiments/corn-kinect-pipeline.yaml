# corn-kinect Table 1 and its height and leaf-area figures from raw
# simulated Kinect views: the paper's whole pipeline (run --pipeline
# corn-kinect: box ("direct") filter and statistical filter per view;
# registration: the rig's poses, then ICP; bounding-box (voxel)
# simplification at 0.0078; stem and leaf segmentation) on the corn-kinect
# preset's 20 plants, 10 views at 36 deg. The paper's "R²" is Pearson's r
# (paper-tables README): compared with our pearson_r.
name: corn-kinect-pipeline
description: corn-kinect's whole pipeline from 10 raw Kinect views of 20 maize plants (Table 1, height and leaf area).
selection: "Table 1 measures the 20 plants and the leaves cut from them; ours: every plant, each leaf scored where the pipeline found it (the coverage columns count the rest)"
preset: corn-kinect
count: 20
seed: 1
pipeline: corn-kinect
write_views: true
# The rig's reported poses err by exactly 0.5 deg and 2 mm per view, in random
# directions (ours: a
# turntable's angle and a calibration's residual), so that ICP has work to do
# (with exact poses it can only add error).
pose_rotation_error_deg: 0.5
pose_translation_error: 0.002
published:
  - file: corn-kinect_summary.csv
    metric: mape
    column: published_mape_pct
    traits: {stalk_long_axis: stem_major_axis, stalk_short_axis: stem_minor_axis, plant_height: height_extent}
    methods: {stalk_long_axis: stem.ransac_ellipse, stalk_short_axis: stem.ransac_ellipse, plant_height: height.extent,
              leaf_area: area.gpt_mesh}
  - file: corn-kinect_summary.csv
    metric: pearson_r
    column: published_r2
    traits: {plant_height: height_extent}
    methods: {plant_height: height.extent, leaf_area: area.gpt_mesh}
# Table 1 row by row: the paper's 20 stalks, ours beside.
rows:
  - file: corn-kinect_table1_stalk.csv
    title: "corn-kinect Table 1: stalk axes"
    item: [stalk]
    unit_column: unit
    error: published_error_pct
    traits: {stalk_long_axis: stem_major_axis, stalk_short_axis: stem_minor_axis}
    methods: {stem_major_axis: stem.ransac_ellipse, stem_minor_axis: stem.ransac_ellipse}
# corn-kinect measured the leaf areas of its 20 plants (Table 1, the area
# figures) and segmented their stalks by the ellipse (its "(1) Ellipse
# fitting of corn stalk"): at least 90 % of the leaves found and the stem
# separated at precision and recall 0.9 (issue 16's targets; the paper
# counts no leaves found and prints no point precision).
targets:
  - {what: leaves_found_fraction, min: 0.9, source: "Table 1: leaf areas of the 20 plants (target 90 % found)"}
  - {what: stem_precision, min: 0.9, source: "the stalk ellipse segments the stem (target 0.9)"}
  - {what: stem_recall, min: 0.9, source: "the stalk ellipse segments the stem (target 0.9)"}
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: mape}   # the same estimates against the reference at multiples of its error
# The paper's manual measurements (corn-kinect 3, Table 1, Figs. 16-17),
# modelled per trait (issue 17, point 3): the published tables are scored
# against this reference truth, the exact truth beside
# (harness/reference_truth.hpp). The paper names no instrument.
reference_truth:
  stem_major_axis: {instrument: "calliper (ours: 'manual measurement')", unit: mm, resolution: 0.01, sd: 0.2,
                    source: "Table 1: manual values printed to 0.01 mm (a digital calliper's resolution); 0.2 mm sd ours (jaws on a soft, elliptical stalk); the paper gives no figure"}
  stem_minor_axis: {instrument: "calliper (ours: 'manual measurement')", unit: mm, resolution: 0.01, sd: 0.2,
                    source: "Table 1: manual values printed to 0.01 mm (a digital calliper's resolution); 0.2 mm sd ours; the paper gives no figure"}
  height_extent: {instrument: "tape or ruler (ours: 'manual measurement')", unit: mm, resolution: 1, sd: 5,
                  source: "3, Fig. 16: manual plant height; 1 mm graduation and 5 mm sd ours (where a corn plant's top is, by eye); the paper gives no figure"}
  leaf_area: {instrument: "2-D image of the leaf (ours: 'two-dimensional experimental measurement')", relative_sd: 0.02,
              source: "3: 'in good agreement with the two-dimensional experimental measurement results'; 2 % relative sd ours; the paper gives no figure"}
