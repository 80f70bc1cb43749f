# lettuce-kinect 2.6-3, Table 3: total leaf area, projected leaf area and
# volume of butter lettuce at its 7 weekly stages (63 pots, 9 per stage),
# Kinect v2, 18 views. The plant methods see the plant's own points (perfect
# segmentation: the segmentation stages are measured with the whole-plant
# pipelines). Each quantity's reference is fitted as a function of the
# measurement by the paper's model; its R² beside ours. 21 plants (3 per
# stage) rather than the paper's 63: the paper's overlapping tetrahedra
# (tetrahedra: 1, ~13 s per plant here) make 63 plants and the sweeps too
# long for one sitting; the fits need no more.
name: lettuce-growth
description: Total and projected leaf area and volume of 21 lettuce plants (3 per stage) at 7 stages, Kinect v2, 18 views (lettuce-kinect 2.6, Table 3), plant-level area and volume methods.
selection: "lettuce-kinect 2.7 grew 63 pots, 9 per weekly stage, and lost some before measuring (Table 4's n); ours: every pot drawn, none lost"
preset: lettuce-kinect
count: 21
seed: 1
plant_cloud: organs
methods: "area.mesh_total,area.projected_grid,volume.*"
settings:
  volume.tetra_grid: {tetrahedra: 1}   # the paper's overlapping tetrahedra (2.6.3, Figure 10a; the default, stated)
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
  - {name: proj_precision, parameter: option, method: area.projected_grid, option: proj_area_precision, values: [0.0005, 0.001, 0.002, 0.004, 0.008], metric: mape}
  - {name: volume_precision, parameter: option, method: volume.tetra_grid, option: volume_precision, values: [0.0005, 0.001, 0.002, 0.004], metric: mape, settings: {volume.tetra_grid: {tetrahedra: 0}}}
  - {name: tetra_edge, parameter: option, method: volume.tetra_grid, option: tetra_edge_length, values: [0.004, 0.006, 0.008, 0.012, 0.016], metric: mape, settings: {volume.tetra_grid: {tetrahedra: 0}}}
  - {name: alpha, parameter: option, method: volume.alpha_shape, option: alpha, values: [0.005, 0.01, 0.02, 0.04, 0.08], metric: mape}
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
