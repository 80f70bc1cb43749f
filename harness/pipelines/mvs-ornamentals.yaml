# mvs-ornamentals II-D to II-G: a multi-view-stereo cloud filtered, its stem
# and overlaps removed, the rest grown into leaves; then leaf traits.
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: mvs-ornamentals
level: plant
citation: {paper: mvs-ornamentals, section: "II-D to II-G, III-B, III-C"}
summary: >-
  multi-view-stereo cloud of a potted plant: box, colour and radius filters, stem removal by difference of
  normals, overlap removal by curvature, region growing into leaves; then length, width, inclination and area
  per leaf
steps:
  - stage: filter.box
    # keeps |x|, |y| <= 0.25 m and z in [0.172, 0.672] m
    settings: {x_min: -0.25, x_max: 0.25, y_min: -0.25, y_max: 0.25, z_min: 0.172, z_max: 0.672}
  - stage: filter.colour
  - stage: filter.radius_outlier
  - stage: seg.stem_don
  - stage: seg.overlap_curvature
  - stage: seg.region_growing
measures:
  - lw.pca_box
  - angle.pca_normal
  - area.facet_delaunay
  - area.projection_2d
  - area.gpt_mesh
choices:
  - >-
    the paper's 0.5 m cube sits on the pot's rim (z from 0.172 m, 2 mm above our pots' rim) and is centred on
    the stem (ours: the paper does not say where its cube is)
  - >-
    the DoN threshold default is the stage's; experiments set 0.03 (Maranta) or 0.09 (Dieffenbachia)
