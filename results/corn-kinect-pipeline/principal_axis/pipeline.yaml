# corn-kinect (Materials and Methods 1-3): 10 Kinect views registered,
# filtered and thinned, the stalk's ellipse taken as the stem, the rest grown
# into leaves; then plant, stalk and leaf traits.
#
# A built-in pipeline (traitbench list pipelines): the format is described
# in harness/pipeline_file.hpp; `choices` says where the sequence is ours.
name: corn-kinect-principal-axis
level: plant
citation: {paper: corn-kinect, section: "Materials and Methods (1)-(3)"}
summary: >-
  10 Kinect v2 views on a turntable: registration (rig poses, then ICP), direct (box) and statistical filters,
  bounding-box simplification at 0.0078, the stem as the points inside the stalk's fitted ellipse, region
  growing of the rest into leaves; then plant height, stalk axes, leaf area and perimeter
steps:
  - stage: reg.turntable
    optional_without_views: true
  - stage: reg.icp
    # ICP run until it has minimised the error ("The Euclidean distance is used as the objective function to
    # iterate continuously ... to minimize the error function of the registration point cloud"): see choices.
    settings: {sequential: false, rounds: 10, rotation_epsilon_deg: 0.01, translation_epsilon: 0.00001}
    optional_without_views: true
  - stage: filter.box
    # keeps |x|, |y| <= 0.7 m and z in [0.252, 3] m
    settings: {x_min: -0.7, x_max: 0.7, y_min: -0.7, y_max: 0.7, z_min: 0.252, z_max: 3}
  - stage: filter.statistical_outlier
    settings: {alpha: 1, k: 30}
  - stage: filter.voxel
    settings: {spacing: 0.0078}
  - stage: reg.principal_axis
  - stage: seg.stem_ellipse
  - stage: seg.region_growing
measures:
  - height.extent
  - stem.ransac_ellipse
  - area.gpt_mesh
  - perimeter.boundary_edges
choices:
  - >-
    registration by the rig's poses replaces the paper's manual four-point coarse registration
  - >-
    the direct filter is a box above the pot's rim (0.25 m in our corn-kinect scenes), |x|, |y| <= 0.7 m: its
    corners stay inside the lab wall 1 m from the axis, which the turntable frame turns into a ring; the
    statistical filter's k and alpha are not printed: k = 30, alpha = 1 (ours; with the stage's per-view
    defaults, k = 10, alpha = 10, the flying pixels between the leaves and the wall stayed and the extent read
    40 cm high; with alpha = 1 it is within 3 % on three plants)
  - >-
    the filters run on the merged cloud: per view they would need each view's own frame
  - >-
    ICP aligns each view to all the others (sequential = false, ours): the paper does not say how its views
    were chained, and corn-tof's one-by-one scheme lets the early views' rotation drift into every later one
  - >-
    ICP's stopping rule is not printed (ours): an iteration that rotates a view by less than 0.01 deg and moves
    it by less than 0.01 mm ends its ICP, and the all-others rounds stop after 10 or when no view moved by more
    than that in a round. The paper iterates "to minimize the error function"; corn-tof's epsilons (0.256 deg,
    0.3 mm, 3 rounds: reg.icp's defaults) stop it far from the minimum on these views: with the rig's poses off
    by 0.5 deg and 2 mm the pair RMS stays at 3.0-3.5 mm against 2.8-2.9 mm converged, and 14 of 51 leaves are
    found on the first five plants against 46 of 51 (results/corn-kinect-pipeline/ABLATION.md)
  - >-
    the paper's turn of the cloud "so that the corn stalk is along the z-axis direction" (its principal component,
    the centroid to the origin: stage reg.principal_axis) is not in the sequence, which takes the stalk along the
    turntable's z: our corn-kinect plants are nearly as wide as they are tall, their first principal component is
    not the stalk, and the step turns them far off z (results/corn-kinect-pipeline/principal_axis/, made with this
    file plus the step)
  - >-
    the stem is every point inside the stalk ellipse grown by 2 mm, fitted on the section 2 cm above the
    plant's lowest point within 5 cm of the axis (seg.stem_ellipse's defaults, ours)
