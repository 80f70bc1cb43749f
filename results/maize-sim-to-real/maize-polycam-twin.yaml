# Crop file maize-polycam-twin: a synthetic twin of the real maize leaf-area set (real/maize-polycam-leafarea), for
# `traitbench twin` (results/maize-sim-to-real/README.md says where each changed number comes from).
# Ranges [min, max] are drawn uniformly per leaf or plant; SI units. Each comment: meaning; valid values;
# source. Edit a copy and run `traitbench synth --crop FILE --out DIR`; the same seed gives the same files.
name: "maize-polycam-twin"             # the preset's name: sample ids are NAME_0001, ...; it also seeds every draw, so a renamed copy draws other samples; a name of letters, digits, '-' and '_'; source: ours
description: "young potted maize of 5-7 leaves, phone photogrammetry (Polycam), as real/maize-polycam-leafarea (4 plants, 24 leaves)"  # one line: the crop, the sensor, the paper and section it imitates; text; source: ours
species: "zea_mays"                   # the manifest's species column; text; source: the paper's crop
level: plant                          # single leaves (leaf rows only) or whole plants (a plant row and a row per seen leaf); one of leaf | plant; source: the paper's experiment
count: 4                              # samples written when synth has no --count; integer in [1, 100000] samples; source: the paper's sample count (description)
sensor: mvs                           # the simulated sensor (synth --sensor overrides it); one of kinect_v2 | sr4000 | mvs | ideal; source: the paper's sensor
group: "plant"                         # the manifest's group of every sample; with several plant.leaf_counts GROUP_k (k the entry), with plant.days GROUP_DAY; text; source: the paper's grouping
plant:  # the plant's architecture (level plant)
  architecture: maize                 # stem, pot and phyllotaxis as synthetic/plant.hpp draws them: V3 maize seedling, tall maize, lettuce rosette, potted ornamentals; one of maize | maize_tall | lettuce | maranta | dieffenbachia; only for level plant; source: corn-tof 3.1, corn-kinect Table 1, lettuce-kinect 2.7, mvs-ornamentals III-A
  leaf_counts: [5, 6, 6, 7]                # leaves of sample i: entry i mod the list's length; [] draws the architecture's own range; list of integers in [1, 200] leaves; only for level plant; source: mvs-ornamentals III-C (23 / 21 and 10 / 8 leaves); [] ours
  separate_leaves: on                 # a leaf whose blade or petiole crosses an earlier leaf is turned about the stem (5 deg steps, up to 90 deg) to the first azimuth where it only touches: real leaves lie on one another but never pass through; one of on | off; only for level plant; source: mvs-ornamentals II-F, Fig. 5 (its overlaps are all contacts); steps ours; off keeps the drawn azimuths
leaf:  # every leaf's shape, deformation and pose
  outline: strap                      # the outline family (synthetic/leaf_outline.hpp): Gielis superformula or maize strap; one of gielis | strap; source: per crop: leaf.source
  length_m: [0.12, 0.55]              # flattened blade length L (base junction to tip), drawn uniformly; [min, max] with min <= max, both in (0, 2] m; only for level leaf or a plant.architecture other than lettuce (lettuce: plant.outer_leaf_length_m); source: per crop: leaf.source
  aspect: [6, 10]                     # L / W, the blade's length over its width; [min, max] with min <= max, both in [0.1, 100]; source: per crop: leaf.source
  base_width: [0.45, 0.7]             # strap width at the base as a fraction of W; [min, max] with min <= max, both in (0, 1]; only for leaf.outline strap; source: per crop: leaf.source
  widest_at: [0.45, 0.65]             # position of the widest section as a fraction of L; [min, max] with min <= max, both in (0, 1); only for leaf.outline strap; source: per crop: leaf.source
  bend_turn_rad: [-0.3, 0.3]          # midrib bending, curvature x L (> 0 toward the upper side); [min, max] with min <= max, both in [-12.57, 12.57] rad; source: per crop: leaf.source
  droop_turn_rad: [-1.2, -0.1]        # turn the tip droop adds at the tip (< 0 droops); [min, max] with min <= max, both in [-12.57, 12.57] rad; source: per crop: leaf.source
  cup_turn_rad: [0.1, 0.6]            # the margin's turn at the base from cupping (> 0 margins up); [min, max] with min <= max, both in [-3.142, 3.142] rad; source: per crop: leaf.source
  roll_turn_rad: [0, 0.8]             # cupping added toward the tip (rolled tips); [min, max] with min <= max, both in [-3.142, 3.142] rad; source: per crop: leaf.source
  twist_rad: [-0.5, 0.5]              # rotation of the cross-section about the midrib at the tip; [min, max] with min <= max, both in [-6.283, 6.283] rad; source: per crop: leaf.source
  wave_relative: [0, 0.05]            # out-of-plane margin waves, amplitude / W; [min, max] with min <= max, both in [0, 1]; source: per crop: leaf.source
  wave_count: [4, 12]                 # waves along L; [min, max] with min <= max, both in [0, 100] count; source: per crop: leaf.source
  elevation_deg: [30, 80]             # midrib at the base above horizontal; [min, max] with min <= max, both in [-90, 90] deg; only for level leaf or a plant.architecture other than lettuce (the rosette sets it by leaf age); source: per crop: leaf.source
  roll_deg: [-10, 10]                 # roll about the midrib at the base (> 0 lifts the left margin); [min, max] with min <= max, both in [-180, 180] deg; source: per crop: leaf.source
  thickness_m: [0.00015, 0.00025]     # blade thickness, for the volume_tissue truth; [min, max] with min <= max, both in [0, 0.01] m; source: per crop: leaf.source
  petiole_probability: 0              # chance that a leaf has a petiole; number in [0, 1]; source: per crop: leaf.source
  stem_offset_m: 0.004                # a vertical stem axis this far behind the blade base gives single leaves corn-tof's leaf_angle truth; 0 none; number in [0, 0.1] m; source: corn-tof Table 1 (a V3 stem's semi-major axis)
  source: "corn-tof Table 2 (leaf angles 10.5-60.6 deg -> elevation 30-80 deg), 3.6 Fig. 17 (rolled tips); sizes and the rest ours, typical of V3 maize"  # where this crop's leaf ranges come from; text; source: ours
rig:  # the turntable set-up of the depth cameras (kinect_v2, sr4000)
  camera: sr4000                      # the depth camera the rig's distances were chosen for; another depth sensor stands at least 0.2 m beyond its minimum range; one of kinect_v2 | sr4000; source: per crop: rig.source
  views: 72                           # views per sample, the table turning between them; integer in [1, 3600] views; source: per crop: rig.source
  step_deg: 5                         # table rotation between views; number in [-360, 360] deg; source: per crop: rig.source
  aim_height_m: 0.3                   # height above the table the optical axis aims at (single leaves: the blade's centre); number in [0, 3] m; source: per crop: rig.source
  distance_m: 1                       # camera centre to the aim point; number in (0, 10] m; source: per crop: rig.source
  tilt_down_deg: 0                    # optical axis below horizontal; number in [-89, 89] deg; source: per crop: rig.source
  frames_averaged: 1                  # depth frames averaged per view; integer in [1, 1000] frames; source: per crop: rig.source
  noise_scale: 1                      # multiplies the camera's axial depth noise (1: its published model, 0: noise-free depths); number in [0, 100]; source: ours: 1 keeps the sensor model (synthetic/sensor_noise.hpp); other values for ablations
  flying_pixels: on                   # mixed pixels at depth edges (a point between the surfaces a pixel straddles); one of on | off; source: ours: on keeps the sensor model (synthetic/sensor_depth_camera.hpp); off for ablations
  scatter_fraction: 0.3               # fraction of a translucent leaf's returns measured a few mm too deep (light scattered inside it); number in [0, 1]; source: ours: 0.3 keeps the sensor model (synthetic/sensor_depth_camera.hpp, lettuce-kinect 2.4.1); 0 for ablations
  crop_radius_m: 0.4                  # depth-camera and ideal scans keep the points within this distance of the table's axis (inside the wall 1 m behind it); number in (0, 1) m; source: ours: the papers' pass-through filters
  source: "corn-tof 3.1: SR4000, 72 views at 5 deg; level camera (2.1.3 turns every view about the camera's own y axis, exact only with tilt 0); distance 1.0 m (beyond the SR4000's 0.8 m calibrated minimum, a V3 plant inside the 34.6 deg vertical field) and aim height 0.3 m ours"  # where this crop's rig numbers come from; text; source: ours
mvs:  # the multi-view stereo camera rings (sensor mvs)
  target_height_fraction: 0.5         # cameras aim at this fraction of the plant's top; number in [0, 1]; source: ours (framing the plant)
  distance_per_height: 1.5            # camera distance as a multiple of the plant's top; number in (0, 10]; source: ours (framing the plant)
  min_distance_m: 0.6                 # least camera distance; number in (0, 10] m; source: ours (framing the plant)
  crop_radius_m: 0.4                  # multi-view stereo scans keep the points within this distance of the axis; number in (0, 1) m; source: ours: mvs-ornamentals II-D's 0.5 m cube
  density_per_m2: 56000               # candidate surface samples per m^2, on each side of a surface, before holes; number in (0, 100000000] 1/m2; source: ours: ~1 mm spacing, within mvs-ornamentals III-B's average point distances of 0.5 and 2 mm
  noise_sd_m: 0.0019                  # Gaussian noise of every point, per axis; number in [0, 0.05] m; source: ours ("small noise")
  leaf_thickening_m: 0.0003           # half-width of the uniform offset of leaf points along the normal; number in [0, 0.05] m; source: ours, after mvs-ornamentals III-A: "CMVS may produce redundant points, causing leaves to be thicker than real"
  contrast_reference: 0.02            # texture contrast at which 63 % of samples survive matching; higher: more holes in weakly textured surfaces; number in (0, 10]; source: ours
  cameras_per_ring: 24                # cameras on each of the two rings (20 and 50 deg elevation), evenly spaced in azimuth; integer in [1, 1000] cameras; source: ours: 2 x 24 = 48 views, within mvs-ornamentals III-A's 47-102 images
