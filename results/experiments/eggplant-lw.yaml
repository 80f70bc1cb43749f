# eggplant-lw's experiment (its section 3): 20 eggplant leaves, one Kinect
# view each, length and width by every method; its Table of R² beside ours.
# Then the noise and density sweeps the issue asks for, on ideal scans with
# controlled Gaussian noise, so that each method's degradation is its own.
name: eggplant-lw
description: Leaf length and width of 20 eggplant leaves from single Kinect v2 views (eggplant-lw 2.1-3), every length/width method.
selection: "eggplant-lw 2.1 picked by hand complete leaves without occlusion; the preset draws single leaves, each drawn again until its blade faces the camera within 60 deg (leaf.face_camera_within_deg), so every leaf is unoccluded and every one is scored"
preset: eggplant-kinect
count: 20
seed: 1
methods: "lw.*"
published:
  file: eggplant-lw_summary.csv
  metric: r2
  method_prefix: "lw."
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: r2}   # the same estimates against the reference at multiples of its error
  - name: noise
    parameter: noise_mm
    values: [0, 0.25, 0.5, 1, 2, 3]
    sensor: ideal
    density_per_mm2: 1
    metric: mape
  - name: density
    parameter: density_per_mm2
    values: [0.1, 0.25, 0.5, 1, 2, 4]
    sensor: ideal
    noise_mm: 0.5
    metric: mape
# The paper's "actual" length and width (eggplant-lw 2.2, 3), modelled per
# trait (issue 17, point 3): the published R² table is scored against this
# reference truth, the exact truth beside (harness/reference_truth.hpp).
# The paper names no instrument; 2.2: the actual measurement is "the curve
# distance from the starting point to the end point on the leaf".
reference_truth:
  leaf_length: {instrument: "flexible tape along the leaf (ours)", unit: mm, resolution: 1, sd: 1,
                source: "2.2: a curve distance along the leaf; 1 mm graduation and 1 mm reading sd ours; the paper gives no figure"}
  leaf_width: {instrument: "flexible tape along the leaf (ours)", unit: mm, resolution: 1, sd: 1,
               source: "2.2: a curve distance along the leaf; 1 mm graduation and 1 mm reading sd ours; the paper gives no figure"}
