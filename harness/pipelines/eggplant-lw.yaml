# eggplant-lw 2.1-2.2: each hand-segmented leaf cleaned and smoothed, then
# measured by the length and width methods (a leaf pipeline: its units are
# the dataset's leaf rows).
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: eggplant-lw
level: leaf
citation: {paper: eggplant-lw, section: "2.1-2.2"}
summary: >-
  hand-segmented Kinect leaves: radius outlier removal and MLS smoothing (PCL tutorials, refs. 43-44), then
  the length and width methods
steps:
  - stage: filter.radius_outlier
    settings: {radius: 0.01}
  - stage: smooth.mls
measures:
  - lw.cross_section
  - lw.cutting_plane
  - lw.geodesic_dijkstra
  - lw.geodesic_astar
  - lw.chord
choices:
  - >-
    radius outlier and MLS parameters are not printed (ours): outlier radius 0.01 m with 5 neighbours, 3-4
    Kinect v2 pixel spacings at 1 m (the stage's 5 mm default removed 25 % of these leaves' points, their
    edges, and shortened the geodesic lengths by 6 %); MLS radius 0.01 m (lettuce-kinect's MlsRadius)
  - >-
    key points stay those the operator picked on the raw leaf
