# mvs-ornamentals II-D to II-G and III-B to III-D on the maranta-mvs preset
# (2 samples): the paper's whole pipeline from the raw multi-view-stereo
# cloud (run --pipeline mvs-ornamentals: box, colour and radius filters;
# stem removal by difference of normals, threshold 0.03 for this species;
# overlap removal by curvature; region growing into leaves), then length,
# width, inclination and area on the leaves the segmentation found, matched
# to the true leaves (leaves found of leaves true as III-C counts them).
# Table II's mean errors per sample beside ours.
name: maranta-pipeline
description: mvs-ornamentals' segmentation and leaf traits from raw MVS clouds of two maranta samples (Tables II-III, III-C counts).
preset: maranta-mvs
count: 2
seed: 1
pipeline: mvs-ornamentals
settings:
  seg.stem_don: {threshold: 0.03}           # mvs-ornamentals III-B
  area.facet_delaunay: {facet_radius: 0.067} # mvs-ornamentals III-D-3
published:
  - file: mvs-ornamentals_table2_averages.csv
    metric: mape
    column: published_mean_error_pct
    n_from: mvs-ornamentals_table2_lw_error.csv   # the paper's n per sample: its rows of Table II
    group: "sample_{sample}"
    methods: {leaf_length: lw.pca_box, leaf_width: lw.pca_box}
sweeps:
  - {name: don_threshold, parameter: option, method: seg.stem_don, option: threshold, values: [0.03, 0.06, 0.09, 0.12, 0.18], metric: mape}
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
