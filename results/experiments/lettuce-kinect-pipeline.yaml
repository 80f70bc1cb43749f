# lettuce-kinect Tables 3-4 from raw scene scans: the paper's whole pipeline
# (run --pipeline lettuce-kinect: HSI plant segmentation, MIE stand-in, MLS,
# pot cone; then heights, total and projected leaf area, volume) on the
# lettuce-kinect preset's 63 pots (9 per weekly stage), Kinect v2, 18 views
# merged with the rig's poses. Table 4's errors and Table 3's fits beside
# ours. The registration step is skipped: these scans are merged already
# (the registration residual is measured on raw views in
# lettuce-kinect-views.yaml).
name: lettuce-kinect-pipeline
description: lettuce-kinect's whole pipeline from raw merged Kinect v2 scene scans of 63 pots (Tables 3-4).
selection: "lettuce-kinect 2.7 grew 63 pots, 9 per weekly stage, and lost some before measuring (Table 4's n); ours: every pot drawn, none lost"
preset: lettuce-kinect
count: 63
seed: 1
pipeline: lettuce-kinect
settings:
  volume.tetra_grid: {tetrahedra: 1}   # the paper's overlapping tetrahedra (2.6.3; the default, stated)
published:
  - file: lettuce-kinect_table4_errors.csv
    metric: mape
    column: published_mape_pct
    traits: {relative_height: height_relative, absolute_height_soil: height_absolute,
             absolute_height_plant_bottom: height_absolute}
    methods: {relative_height: height.relative, absolute_height_soil: height.absolute_soil,
              absolute_height_plant_bottom: height.absolute_plant_bottom, projected_leaf_area: area.projected_grid}
  - file: lettuce-kinect_table4_errors.csv
    metric: mae
    column: published_mae
    unit_column: mae_unit
    traits: {relative_height: height_relative, absolute_height_soil: height_absolute,
             absolute_height_plant_bottom: height_absolute}
    methods: {relative_height: height.relative, absolute_height_soil: height.absolute_soil,
              absolute_height_plant_bottom: height.absolute_plant_bottom, projected_leaf_area: area.projected_grid}
fits:
  file: lettuce-kinect_table3_fits.csv
  relation: reference_kinect
  map:
    kinect_relative_height: height.relative/height_relative
    kinect_absolute_height_soil: height.absolute_soil/height_absolute
    kinect_absolute_height_plant_bottom: height.absolute_plant_bottom/height_absolute
    kinect_total_leaf_area: area.mesh_total/total_leaf_area
    kinect_projected_leaf_area: area.projected_grid/projected_leaf_area
    kinect_volume: volume.tetra_grid/volume_tissue
sweeps:
  - {name: reference_error, parameter: reference_scale, values: [0, 0.5, 1, 2, 4], metric: mape}   # the same estimates against the reference at multiples of its error
# The paper's reference measurements (lettuce-kinect 3.1-3.3), modelled per
# trait (issue 17, point 3): the published tables and fits are scored against
# this reference truth, the exact truth beside (harness/reference_truth.hpp).
reference_truth:
  height_relative: {instrument: "ruler, by hand (pot bottom to plant top)", unit: mm, resolution: 1, sd: 1,
                    source: "3.1: 'measured by hand with a ruler'; 1 mm graduation and 1 mm reading sd (placing the ruler on a soft canopy top) ours: the paper gives neither"}
  height_absolute: {instrument: "ruler, by hand (soil to plant top)", unit: mm, resolution: 1, sd: 1,
                    source: "3.1: 'measured by hand with a ruler'; 1 mm graduation and 1 mm reading sd ours: the paper gives neither"}
  projected_leaf_area: {instrument: "top photo with markers of known size, leaf pixels selected by hand", relative_sd: 0.03,
                        source: "3.2: markers 'at a roughly-average height of the leafy part', pixel ratio; 3 % relative sd ours (leaves off the markers' plane image at another scale, about 2 dh / D; hand-selected pixels); the paper gives no figure"}
  total_leaf_area: {instrument: "cut leaves on a flatbed scanner with markers of known size", relative_sd: 0.01,
                    source: "3.2: every leaf cut off and scanned with markers, pixel ratio; 1 % relative sd ours (flattened leaves, boundary pixels); the paper gives no figure"}
  volume_tissue: {instrument: "water displacement in a measuring cylinder, level read from photos", unit: cm3, sd: 0.5,
                  source: "3.3: water displacement, measuring cylinder, level by counting pixels against its scale; 0.5 mL sd ours, the order of a 100 mL cylinder's class A tolerance (+-0.50 mL, ASTM E1272 Table 1; class B +-1.00 mL); the cylinder is not named"}
