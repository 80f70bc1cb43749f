# mvs-ornamentals III-D-3, Table I: leaf area accuracy (LAA) of every leaf of
# Maranta samples 1 and 2 (23 and 21 leaves), multi-view stereo, by the
# paper's three area methods; its per-sample averages beside ours. Then the
# parameter sweeps the issue asks for (GPT mu, neighbours and smoothing; the
# facet triangle filter lambda; the outline's alpha) and a noise sweep.
name: maranta-area
description: Leaf area of Maranta arundinacea samples 1 and 2 (23 / 21 leaves) from multi-view stereo (mvs-ornamentals III-A, III-D-3, Table I), every leaf-area method.
selection: "mvs-ornamentals III-D averaged only the segmented leaves large enough to measure (Table I's n per sample); the first table scores every leaf of both plants, the second (select_largest) the paper's n largest per sample"
preset: maranta-mvs
count: 2
seed: 1
methods: "area.gpt_mesh,area.projection_2d,area.facet_delaunay,area.boundary_polygon,perimeter.boundary_edges"
settings:
  area.facet_delaunay: {facet_radius: 0.067}   # mvs-ornamentals III-D-3, Maranta
published:
  file: mvs-ornamentals_table1_averages.csv
  metric: laa
  column: published_mean_laa_pct
  n_from: mvs-ornamentals_table1_laa.csv                 # the paper's n per sample: its measurable leaves (Table I)
  select_largest: leaf_area   # also on the paper's selection: III-D "We select segmented leaves that are large enough"
  trait: leaf_area
  group: "sample_{sample}"
  per_item: true
  method_prefix: "area."
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: mape}   # the same estimates against the reference at multiples of its error
  - {name: gpt_mu, parameter: option, method: area.gpt_mesh, option: mu, values: [2.5, 3.5, 5, 10, 20], metric: mape}
  - {name: gpt_neighbours, parameter: option, method: area.gpt_mesh, option: max_neighbours, values: [25, 50, 100, 200, 400], metric: mape}
  - {name: gpt_mls, parameter: option, method: area.gpt_mesh, option: mls_radius, values: [0, 0.002, 0.004, 0.008, 0.016], metric: mape}
  - {name: facet_lambda, parameter: option, method: area.facet_delaunay, option: lambda, values: [1.5, 2, 3, 5, 10, 100], metric: mape}
  - {name: outline_alpha, parameter: option, method: area.projection_2d, option: alpha_spacings, values: [1, 2, 3, 5, 10, 30], metric: mape}
  - name: noise
    parameter: noise_mm
    values: [0, 0.25, 0.5, 1, 2]
    sensor: ideal
    density_per_mm2: 1
    metric: mape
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
