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
    # pairs closer than the pot's radius times the table's step (ours: 0.08 m x 5 deg = 7 mm; choices)
    settings: {max_correspondence: 0.007}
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
  - >-
    ICP pairs only points closer than 7 mm (corn-tof is silent; PCL's basic ICP pairs at any distance): the
    mixed pixels at the silhouettes of the pot and the table stand still in the camera's frame, so in the
    turntable frame those of two consecutive views lie r x 5 deg apart, 7 mm at the pot's radius (0.08 m) and
    more beyond it; views added one by one (2.1.4) that pair them turn back towards the view before (2 cm: 5-8
    deg RMS after 72 views even from exact poses; results/corn-tof-pipeline/ABLATION.md)
