# corn-tof Tables 1-3 from raw simulated SR4000 views: the paper's whole
# pipeline (run --pipeline corn-tof: per-view statistical filter k = 10,
# alpha = 10; turntable rotation by the acquisition angle; ICP m = 100,
# r = 0.256 deg, t = 0.0003 m, views added one by one to the model grown
# from view 0 (2.1.4), pairs within 7 mm (ours, the pipeline's choices);
# merged statistical filter k = 30, alpha =
# 0.05; slice / ellipse stem; leaf cutting; MLS per leaf; then the stem,
# height, leaf and angle methods) on the corn-tof-v3 preset's 5 V3 plants,
# 72 views at 5 deg. Table 3's figures beside ours (its "R²" is the squared
# Pearson r: our r2).
name: corn-tof-pipeline
description: corn-tof's whole pipeline from 72 raw SR4000 views of 5 V3 corn plants (Tables 1-3).
selection: "Tables 1-2 measure every leaf of the five plants; ours: every plant, each leaf scored where the pipeline found it (the coverage columns count the rest)"
preset: corn-tof-v3
count: 5
seed: 1
pipeline: corn-tof
write_views: true
# The rig's reported poses err by exactly 0.5 deg and 2 mm per view, in random
# directions (ours: a
# turntable's angle and a calibration's residual), so that ICP has work to do
# (with exact poses it can only add error).
pose_rotation_error_deg: 0.5
pose_translation_error: 0.002
published:
  - file: corn-tof_table3_summary.csv
    metric: r2
    traits: {leaf_angle_plane_fit: leaf_angle, leaf_angle_skeleton: leaf_angle}
    methods: {stem_major_axis: stem.slice_ellipse, stem_minor_axis: stem.slice_ellipse, stem_height: height.stem,
              leaf_area: area.boundary_polygon, leaf_length: lw.boundary_polygon,
              leaf_angle_plane_fit: angle.ransac_plane, leaf_angle_skeleton: angle.skeleton}
  - file: corn-tof_table3_summary.csv
    metric: mape
    column: published_mape_pct
    traits: {leaf_angle_plane_fit: leaf_angle, leaf_angle_skeleton: leaf_angle}
    methods: {stem_major_axis: stem.slice_ellipse, stem_minor_axis: stem.slice_ellipse, stem_height: height.stem,
              leaf_area: area.boundary_polygon, leaf_length: lw.boundary_polygon,
              leaf_angle_plane_fit: angle.ransac_plane, leaf_angle_skeleton: angle.skeleton}
# The ICP scheme: corn-tof's one by one (sequential, the main run) against
# each view aligned to all the others (ours).
# And r, t read literally as caps on each view's correction (limit_correction).
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: mape}   # the same estimates against the reference at multiples of its error
  - {name: icp_scheme, parameter: option, method: reg.icp, option: sequential, values: [0, 1], metric: mape}
  - {name: icp_limit, parameter: option, method: reg.icp, option: limit_correction, values: [1], metric: mape}
# And ICP's correspondence distance (ours): 7 mm in the main run; 5 mm, and
# the 2 cm that let the one-by-one scheme pair the camera-fixed mixed pixels
# of consecutive views (results/corn-tof-pipeline/ABLATION.md).
  - {name: icp_correspondence, parameter: option, method: reg.icp, option: max_correspondence, values: [0.005, 0.02],
     metric: mape}
# Alg. 3's second pass (the two top leaves mended in the y-z view) off, and
# the leaf angle against the PCA line of the stem points near each leaf
# instead of the paper's centre line L (centre_line = false): each beside
# the main run's default (PIPELINE_FINDINGS.md cites both).
  - {name: leaf_cut_second_pass, parameter: option, method: seg.corn_leaf_cut, option: second_pass, values: [0],
     metric: mape}
  - {name: plane_angle_centre_line, parameter: option, method: angle.ransac_plane, option: centre_line, values: [0],
     metric: mape}
  - {name: skeleton_angle_centre_line, parameter: option, method: angle.skeleton, option: centre_line, values: [0],
     metric: mape}
# corn-tof 3.1-3.4 measured every leaf of its five plants (Tables 1-2), from
# views whose merge let it measure stem axes within about 1 mm (Table 1): the
# pipeline should find every leaf, and ICP should end below the rough
# alignment's residual (13.4-14.6 mm point RMS on these plants: ours, a
# floor; the paper prints no residual).
targets:
  - {what: leaves_found_fraction, min: 1.0, source: "Tables 1-2: every leaf of the five plants measured"}
  - {what: point_rms_m, max: 0.0134, source: "ours: ICP ends below the rough alignment's 13.4-14.6 mm (the paper prints no residual)"}
  # The plant's own points: Table 1's stem axes are within 0.1-2.0 mm of the caliper (mean 0.84 mm over the
  # ten); views misregistered by e smear the merged cross-section by about e, so the paper's registration held
  # the plant to about 1 mm (our derivation; the paper prints no residual).
  - {what: plant_point_rms_m, max: 0.001, source: "ours, from Table 1: stem axes within 0.84 mm (mean) of the caliper"}
# Tables 1 and 2 row by row: the paper's plants and leaves, ours beside.
rows:
  - file: corn-tof_table1_stem.csv
    title: "corn-tof Table 1: stem per plant"
    item: [plant]
    unit_column: unit
    error: published_error_pct
    methods: {stem_major_axis: stem.slice_ellipse, stem_minor_axis: stem.slice_ellipse, stem_height: height.stem}
  - file: corn-tof_table2_leaf_angle.csv
    title: "corn-tof Table 2: leaf angle per leaf"
    item: [plant, leaf]
    trait: leaf_angle
    unit_column: unit
    columns: {angle.ransac_plane: [plane_fit, plane_fit_error_pct], angle.skeleton: [skeleton, skeleton_error_pct]}
# The paper's ground truth (corn-tof 3, Tables 1-3), modelled per trait
# (issue 17, point 3): the published tables are scored against this
# reference truth, the exact truth beside (harness/reference_truth.hpp).
# The paper names no instrument for its ground truth.
reference_truth:
  stem_major_axis: {instrument: "calliper (ours)", unit: mm, resolution: 0.1, sd: 0.2,
                    source: "Table 1 prints the ground truth to 0.01 cm (a vernier calliper's 0.1 mm); 0.2 mm sd ours (jaws on a soft, elliptical stem); the paper gives no figure"}
  stem_minor_axis: {instrument: "calliper (ours)", unit: mm, resolution: 0.1, sd: 0.2,
                    source: "Table 1 prints the ground truth to 0.01 cm (a vernier calliper's 0.1 mm); 0.2 mm sd ours; the paper gives no figure"}
  stem_height: {instrument: "ruler (ours)", unit: mm, resolution: 1, sd: 2,
                source: "ours: 1 mm graduation; 2 mm sd (the top of the stem, the bottom of the second leaf from the top, found by eye); Table 1 prints 0.01 cm, finer than a ruler reads, so not taken as the instrument's"}
  leaf_length: {instrument: "tape along the leaf (ours)", unit: mm, resolution: 1, sd: 2,
                source: "ours: 1 mm graduation, 2 mm sd (a tape along a curved blade); the paper gives no figure"}
  leaf_area: {instrument: "leaf area measurement (ours)", relative_sd: 0.02,
              source: "ours: 2 % relative sd, the order of an area meter's or a scanned leaf's error; the paper names no instrument"}
  leaf_angle: {instrument: "protractor (ours)", resolution: 1, sd: 2,
               source: "ours: 1 deg graduation, 2 deg sd (the leaf's plane near the stem by eye); Table 2 prints 0.01 deg, not taken as the instrument's"}
