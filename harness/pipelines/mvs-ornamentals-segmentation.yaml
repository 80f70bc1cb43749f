# mvs-ornamentals II-E, II-F: the leaf segmentation alone, for clouds that
# are the plant already.
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: mvs-ornamentals-segmentation
level: plant
citation: {paper: mvs-ornamentals, section: "II-E, II-F, III-B, III-C"}
summary: >-
  mvs-ornamentals' leaf segmentation alone, for clouds that are already the plant (labelled real scans without
  colours): stem removal by difference of normals, overlap removal, region growing; then leaf area, length and
  width per leaf
steps:
  - stage: seg.stem_don
  - stage: seg.overlap_curvature
  - stage: seg.region_growing
measures:
  - area.gpt_mesh
  - area.projection_2d
  - area.facet_delaunay
  - lw.pca_box
choices:
  - >-
    the II-D filters are left out: the input is the plant already (no colours to filter by)
