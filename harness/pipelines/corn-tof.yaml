# corn-tof 2.1-2.4: 72 time-of-flight views filtered one by one, registered,
# filtered again, cut into stem and leaves, each leaf smoothed; then stem and
# leaf traits.
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: corn-tof
level: plant
citation: {paper: corn-tof, section: "2.1-2.4, 3.1-3.4"}
summary: >-
  72 SR4000 views on a turntable: per-view statistical filter, rotation by the acquisition angle, ICP, merged
  statistical filter, slice / ellipse stem, leaf cutting, MLS per leaf; then stem axes and height, leaf
  length, area and angle
steps:
  - stage: filter.statistical_outlier
    settings: {alpha: 10, k: 10}
    per_view: true
  - stage: reg.turntable
    optional_without_views: true
  - stage: reg.icp
    optional_without_views: true
  - stage: filter.box
    # keeps |x|, |y| <= 0.4 m and z in [0.172, 2] m
    settings: {x_min: -0.4, x_max: 0.4, y_min: -0.4, y_max: 0.4, z_min: 0.172, z_max: 2}
  - stage: filter.statistical_outlier
    settings: {alpha: 0.05, k: 30}
  - stage: seg.corn_leaf_cut
  - stage: smooth.mls
    settings: {radius: 0.05}
    per_leaf: true
measures:
  - stem.slice_ellipse
  - height.stem
  - lw.boundary_polygon
  - area.boundary_polygon
  - angle.ransac_plane
  - angle.skeleton
choices:
  - >-
    the plant is cut from the pot by a box above the pot's rim (corn-tof's frame has its origin at the pot's
    top, p0; the paper does not say how the pot was removed): in our corn-tof-v3 scenes the rim stands 3 cm
    above the soil, so the stem's hidden lowest 3 cm are lost with it
  - >-
    the box also drops the backdrop 0.4 m from the axis, as the synthetic merged scans are cropped
