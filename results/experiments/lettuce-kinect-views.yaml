# lettuce-kinect's whole pipeline from its 18 raw Kinect v2 views per pot
# (run --pipeline lettuce-kinect, with reg.turntable applied: each view
# rotated by its 20-deg turntable angle about the calibrated axis; the paper
# registers with markers on the turntable, 2.2), so that the registration
# residual against the true poses is measured (stages.csv, and the
# "Registration" table of the report). 14 pots, two per weekly stage (day
# 28-70): the 63-pot run from merged scans is lettuce-kinect-pipeline.yaml.
# The rig's reported poses err by exactly 0.5 deg and 2 mm per view, in
# random directions (ours, as in corn-tof-pipeline.yaml: the paper reports no
# registration error; its Fig. 6 shows visibly aligned views).
name: lettuce-kinect-views
description: lettuce-kinect's whole pipeline from 18 raw Kinect v2 views per pot, 14 pots (registration residual, Tables 3-4).
preset: lettuce-kinect
count: 14
seed: 1
pipeline: lettuce-kinect
write_views: true
pose_rotation_error_deg: 0.5
pose_translation_error: 0.002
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
