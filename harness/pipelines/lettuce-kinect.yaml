# lettuce-kinect 2.2-2.6: the raw views merged, the plant cut from the scene by
# colour, denoised, the pot fitted; then heights, leaf areas and volume.
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: lettuce-kinect
level: plant
citation: {paper: lettuce-kinect, section: "2.2-2.6"}
summary: >-
  18 Kinect v2 views on a turntable: merge, HSI plant segmentation, MIE and MLS denoising, pot cone, heights,
  total and projected leaf area, volume
steps:
  - stage: reg.turntable
    optional_without_views: true
  - stage: filter.box
    # keeps |x|, |y| <= 0.4 m and z in [-0.01, 2] m
    settings: {x_min: -0.4, x_max: 0.4, y_min: -0.4, y_max: 0.4, z_min: -0.01, z_max: 2}
  - stage: filter.hsi_plant
  - stage: filter.mie
  - stage: smooth.mls
    settings: {radius: 0.01}
  - stage: seg.pot_cone
measures:
  - height.relative
  - height.absolute_soil
  - height.absolute_plant_bottom
  - area.mesh_total
  - area.projected_grid
  - volume.tetra_grid
choices:
  - >-
    views merged with the rig's reported poses (the paper registers with markers, 2.2; no ICP is printed)
  - >-
    a box keeps the turntable's surroundings (0.4 m from the axis, z from -0.01 m): the paper does not say how
    the room was removed, and the pot fit needs it gone (the synthetic merged scans are cropped the same way)
  - >-
    filter.mie is our stand-in for the unpublished multi-view interference elimination (IterationTimes 6)
  - >-
    MLS and MIE act on the plant points only; the non-plant points keep their positions for the pot fit
