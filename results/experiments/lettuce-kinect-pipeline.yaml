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
