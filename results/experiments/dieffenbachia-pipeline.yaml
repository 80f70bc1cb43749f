# mvs-ornamentals II-D to II-G and III-B to III-D on the dieffenbachia-mvs preset
# (2 samples): the paper's whole pipeline from the raw multi-view-stereo
# cloud (run --pipeline mvs-ornamentals: box, colour and radius filters;
# stem removal by difference of normals, threshold 0.09 for this species;
# overlap removal by curvature; region growing into leaves), then length,
# width, inclination and area on the leaves the segmentation found, matched
# to the true leaves (leaves found of leaves true as III-C counts them).
# Table II's mean errors per sample beside ours.
name: dieffenbachia-pipeline
description: mvs-ornamentals' segmentation and leaf traits from raw MVS clouds of two dieffenbachia samples (Tables II-III, III-C counts).
selection: "III-C counts every leaf of the plant; Tables II-III average the paper's measurable leaves: the first tables score every matched leaf, the second (select_largest) the paper's n largest per sample"
preset: dieffenbachia-mvs
count: 2
seed: 1
pipeline: mvs-ornamentals
settings:
  seg.stem_don: {threshold: 0.09}           # mvs-ornamentals III-B
  area.facet_delaunay: {facet_radius: 0.060} # mvs-ornamentals III-D-3
published:
  - file: mvs-ornamentals_table2_averages.csv
    metric: mape
    column: published_mean_error_pct
    n_from: mvs-ornamentals_table2_lw_error.csv   # the paper's n per sample: its rows of Table II
    select_largest: leaf_area   # also on the paper's selection: III-D "We select segmented leaves that are large enough"
    group: "sample_{sample}"
    methods: {leaf_length: lw.pca_box, leaf_width: lw.pca_box}
# mvs-ornamentals III-C: "9 leaves are finally segmented ... from the original
# 10 leaves" (sample 1), "all eight leaves ... are successfully segmented"
# (sample 2); the target is the paper's count within one leaf. The DoN radii
# are the stage's reading (r1 = 2 x the measured spacing, 2.1-2.3 mm here):
# the paper's printed r1 = 0.001 m holds fewer than 3 points on these scans
# (the stage stops; results/mvs-ornamentals-ablation/).
targets:
  - {what: leaves_found, sample: 1, min: 8, source: "III-C: 9 of 10 segmented (target: within one)"}
  - {what: leaves_found, sample: 2, min: 7, source: "III-C: 8 of 8 segmented (target: within one)"}
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: mape}   # the same estimates against the reference at multiples of its error
  - {name: don_threshold, parameter: option, method: seg.stem_don, option: threshold, values: [0.03, 0.06, 0.09, 0.12, 0.18], metric: mape}
  # The region growing's thresholds are ours (the paper prints none, II-F): how the
  # leaves found move with them, since noise fragments large bent leaves.
  - {name: rg_smoothness, parameter: option, method: seg.region_growing, option: smoothness_deg, values: [5, 10, 15, 20, 30], metric: mape}
  - {name: rg_curvature, parameter: option, method: seg.region_growing, option: curvature_threshold, values: [0.02, 0.05, 0.1, 0.2], metric: mape}
# Tables II and III leaf by leaf: the paper's leaves (this species' rows),
# ours beside them (matched leaves).
rows:
  - file: mvs-ornamentals_table2_lw_error.csv
    title: "mvs-ornamentals Table II: length and width error per leaf"
    item: [sample, leaf]
    unit: cm
    truth: ""
    estimate: ""
    error: published_error_pct
    methods: {leaf_length: lw.pca_box, leaf_width: lw.pca_box}
  - file: mvs-ornamentals_table3_inclination.csv
    title: "mvs-ornamentals Table III: inclination per leaf"
    item: [sample, leaf]
    trait: leaf_inclination
    unit_column: unit
    error: published_difference
    error_kind: absolute
    methods: {leaf_inclination: angle.pca_normal}
# The paper's ground truths (mvs-ornamentals III-D, Fig. 14; III-E), modelled
# per trait (issue 17, point 3): the published tables are scored against this
# reference truth, the exact truth beside (harness/reference_truth.hpp).
reference_truth:
  leaf_area: {instrument: "leaf clamped flat under glass beside a 16 cm2 square, photographed, Otsu threshold", relative_sd: 0.01,
              source: "III-D-1, Fig. 14: leaf / square pixel ratio; 1 % relative sd ours (boundary pixels of leaf and square, flattening); the paper gives no figure"}
  leaf_length: {instrument: "2-D minimum bounding box of the flattened leaf's image", unit: mm, sd: 0.5,
                source: "III-D-1, Fig. 14 ([60]); 0.5 mm sd ours (boundary pixels, flattening); the paper gives no figure"}
  leaf_width: {instrument: "2-D minimum bounding box of the flattened leaf's image", unit: mm, sd: 0.5,
               source: "III-D-1, Fig. 14 ([60]); 0.5 mm sd ours (boundary pixels, flattening); the paper gives no figure"}
  leaf_inclination: {instrument: "digital inclinometer DXL360S (Jingyan)", resolution: 0.1, sd: 3.76,
                     source: "III-E: 'The average measurement error of ground truth by the inclinometer is about 3.0 deg': a mean |error| of 3.0 deg is a normal sd of 3.0 sqrt(pi/2) = 3.76 deg (the conversion ours); 0.1 deg: Table III prints its ground truth to 0.1 deg"}
