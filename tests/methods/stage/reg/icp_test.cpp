// reg.turntable (corn-tof 2.1.3, lettuce-kinect 2.2) and reg.icp (corn-tof
// 2.1.4): turntable scans of a constructed asymmetric set of boxes and of a
// synthetic lettuce, with reported poses off by exactly known amounts. The
// turntable merge keeps the perturbation and reports it exactly (zero with
// exact poses); ICP removes most of it; our ICP against PCL's on a simple
// pair; synth --write-views read back and merged reproduces samples/<id>.ply;
// errors.
#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "datasets/views.hpp"
#include "harness/synth.hpp"
#include "methods/stage.hpp"
#include "methods/stage/reg/icp.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/plant.hpp"
#include "synthetic/scene.hpp"
#include "synthetic/sensor_targets.hpp"
#include "synthetic/sensor_turntable.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Material plain() {
  Material m;
  m.name = "box";
  m.colour = {180, 160, 120};
  return m;
}

// Three boxes of different sizes and heights on the table: no symmetry, so
// every view's pose is fixed by the others.
Scene boxes_scene() {
  Scene s;
  append_box(s, Vec3(-0.10, -0.05, 0.0), Vec3(0.03, 0.07, 0.14), plain(), organ::pot);
  append_box(s, Vec3(0.04, -0.13, 0.0), Vec3(0.11, -0.03, 0.26), plain(), organ::stem);
  append_box(s, Vec3(-0.07, 0.09, 0.0), Vec3(0.02, 0.13, 0.06), plain(), organ::leaf(1));
  return s;
}

// A clean rig at half the Kinect's resolution: exact depths, no flying
// pixels, no scattering (the registration is tested, not the sensor).
TurntableRig clean_rig(int views, double step) {
  TurntableRig r;
  r.name = "test";
  r.camera = kinect_v2();
  r.camera.intrinsics = PinholeIntrinsics::from_fov(256, 212, 70.6, 60.0);
  r.camera.resolution = 0.0;
  r.capture.noise_scale = 0.0;
  r.capture.flying_pixels = false;
  r.capture.scatter_fraction = 0.0;
  r.views = views;
  r.step_deg = step;
  r.aim_height = 0.1;
  r.distance = 0.9;
  r.tilt_down_deg = 30.0;
  return r;
}

Sample sample_from(const TurntableScan& scan, const std::string& id) {
  Sample s;
  s.id = id;
  s.level = Level::Plant;
  for (const auto& v : scan.views) {
    ScanView view;
    view.cloud = v.frame.cloud;
    view.reported_pose = v.reported_pose;
    view.true_pose = v.true_pose;
    view.table_angle_deg = v.table_angle_deg;
    s.views.push_back(std::move(view));
  }
  return s;
}

Sample boxes_sample(double rot_deg, double shift_m, std::uint64_t seed = 5, int views = 8) {
  TurntableOptions o;
  o.seed = seed;
  o.pose_rotation_error_deg = rot_deg;
  o.pose_translation_error = shift_m;
  o.merge = false;
  return sample_from(scan_turntable(boxes_scene(), clean_rig(views, 360.0 / views), o), "boxes");
}

StageReport run(const char* id, Sample& s, Settings settings = {}) {
  StageCall call;
  call.settings = std::move(settings);
  return apply_stage(builtin_stages().get(id), s, call);
}

double angle_deg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() / kDeg; }

}  // namespace

TEST(StageRegistration, StagesAreRegisteredWithTheirPapers) {
  const auto& t = builtin_stages().get("reg.turntable");
  EXPECT_EQ(t.citation.paper, "corn-tof");
  const auto& icp = builtin_stages().get("reg.icp");
  EXPECT_EQ(icp.citation.paper, "corn-tof");
  std::map<std::string, double> defaults;
  for (const auto& o : icp.options) defaults[o.key] = o.default_value;
  EXPECT_EQ(defaults.at("max_iterations"), 100);          // m
  EXPECT_EQ(defaults.at("rotation_epsilon_deg"), 0.256);  // r
  EXPECT_EQ(defaults.at("translation_epsilon"), 0.0003);  // t
}

TEST(StageRegistration, ExactPosesMergeExactlyWithZeroResidual) {
  Sample s = boxes_sample(0.0, 0.0);
  const auto r = run("reg.turntable", s);
  std::size_t total = 0;
  for (const auto& v : s.views) total += v.cloud.size();
  EXPECT_EQ(s.cloud.size(), total);
  EXPECT_EQ(r.values.at("views"), 8.0);
  EXPECT_EQ(r.values.at("points"), static_cast<double>(total));
  for (const char* k : {"rotation_rms_deg", "rotation_max_deg", "translation_rms", "translation_max", "point_rms"})
    EXPECT_EQ(r.values.at(k), 0.0) << k;
  // Labels travel with the points: view 0's first point is the merge's first.
  ASSERT_TRUE(s.cloud.has_labels());
  EXPECT_EQ(s.cloud.labels.front(), s.views.front().cloud.labels.front());
  EXPECT_TRUE(s.cloud.points.front().isApprox(*s.views.front().true_pose * s.views.front().cloud.points.front()));
}

TEST(StageRegistration, TurntableKeepsThePerturbationAndReportsItExactly) {
  Sample s = boxes_sample(1.0, 0.005);
  const auto r = run("reg.turntable", s);
  // Every reported pose is off by exactly 1 deg and 5 mm (synthetic/sensor_turntable.hpp).
  EXPECT_NEAR(r.values.at("rotation_rms_deg"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("rotation_max_deg"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("translation_rms"), 0.005, 1e-12);
  EXPECT_NEAR(r.values.at("translation_max"), 0.005, 1e-12);
  // The point RMS against an oracle: each point's displacement.
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& v : s.views)
    for (const auto& p : v.cloud.points) sum += (v.reported_pose * p - *v.true_pose * p).squaredNorm(), ++n;
  EXPECT_NEAR(r.values.at("point_rms"), std::sqrt(sum / static_cast<double>(n)), 1e-12);
  // About 1 deg at ~0.9 m plus 5 mm: 10-25 mm.
  EXPECT_GT(r.values.at("point_rms"), 0.010);
  EXPECT_LT(r.values.at("point_rms"), 0.025);
}

TEST(StageRegistration, IcpReducesThePerturbationOfBoxes) {
  // Each view against all the others (sequential = false, ours).
  // Point-to-point ICP on depth-grid samples of planar faces converges
  // slowly: with the paper's epsilons (an update below 0.256 deg and 0.3 mm
  // ends a view's ICP) three rounds remove about a quarter of the points'
  // displacement (measured: 12.9 -> 9.7 mm); finer epsilons and six rounds
  // about half (12.9 -> 6.9 mm). PCL's ICP gives the same pair results
  // (OurIcpAgreesWithPclOnAViewPair).
  Sample s = boxes_sample(1.0, 0.005);
  Sample fine = s;
  const auto r = run("reg.icp", s, {{"sequential", "false"}});
  EXPECT_NEAR(r.values.at("rotation_rms_deg_before"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("translation_rms_before"), 0.005, 1e-12);
  EXPECT_NEAR(r.values.at("point_rms_before"), 0.0129, 0.0005);
  EXPECT_LT(r.values.at("point_rms"), 0.85 * r.values.at("point_rms_before"));
  EXPECT_LT(r.values.at("pair_rms"), 0.004);
  EXPECT_EQ(r.values.at("unregistered_views"), 0.0);
  const auto f = run("reg.icp", fine,
                     {{"sequential", "false"}, {"rotation_epsilon_deg", "0.01"}, {"translation_epsilon", "0.00001"},
                      {"rounds", "6"}});
  EXPECT_LT(f.values.at("point_rms"), 0.6 * f.values.at("point_rms_before"));
  // The refined poses are kept in the views, and the merge used them.
  for (std::size_t v = 0; v < s.views.size(); ++v)
    EXPECT_TRUE(s.cloud.points.empty() || !s.views[v].reported_pose.isApprox(*s.views[v].true_pose, 1e-12));
  EXPECT_TRUE(s.cloud.points.front().isApprox(s.views[0].reported_pose * s.views[0].cloud.points.front(), 1e-12));
}

// corn-tof 2.1.4's scheme (the default): view 0 is the first target and
// keeps its reported pose exactly; each later view is aligned to the views
// before it. Measured on the boxes (1 deg, 5 mm per view): point RMS 12.9
// -> 12.4 mm, pair RMS 4.6 mm, but the rotation RMS grows from 1.0 to 3.1
// deg: early views, aligned to little overlap, turn about the table's axis
// and every later view follows them (the all-others scheme: 12.9 -> 9.7 mm,
// IcpReducesThePerturbationOfBoxes).
TEST(StageRegistration, SequentialIcpKeepsViewZeroAndAlignsTheRest) {
  Sample s = boxes_sample(1.0, 0.005);
  const Eigen::Isometry3d first = s.views[0].reported_pose;
  const auto r = run("reg.icp", s);
  std::printf("[registration] sequential ICP on boxes: point RMS %.2f -> %.2f mm, rotation RMS %.3f -> %.3f deg, "
              "pair RMS %.2f mm\n",
              1e3 * r.values.at("point_rms_before"), 1e3 * r.values.at("point_rms"),
              r.values.at("rotation_rms_deg_before"), r.values.at("rotation_rms_deg"), 1e3 * r.values.at("pair_rms"));
  EXPECT_EQ(r.values.at("sequential"), 1.0);
  EXPECT_EQ(r.values.at("rounds"), 1.0);
  EXPECT_TRUE(s.views[0].reported_pose.isApprox(first, 0.0));
  for (std::size_t v = 1; v < s.views.size(); ++v) EXPECT_FALSE(s.views[v].reported_pose.isApprox(first, 1e-9)) << v;
  EXPECT_LT(r.values.at("point_rms"), r.values.at("point_rms_before"));
  EXPECT_LT(r.values.at("pair_rms"), 0.5 * r.values.at("point_rms_before"));  // the views agree with each other
  EXPECT_GT(r.values.at("rotation_rms_deg"), r.values.at("rotation_rms_deg_before"));  // the drift (finding)
  EXPECT_EQ(r.values.at("unregistered_views"), 0.0);
}

// limit_correction (corn-tof's "ICP will not rotate the source point cloud
// by an angle more than r", read literally): every view's correction stays
// within r = 0.256 deg and t = 0.3 mm, so the sequential scheme cannot
// drift beyond the reported error plus r.
TEST(StageRegistration, LimitedCorrectionStaysWithinRAndT) {
  for (const char* sequential : {"true", "false"}) {
    Sample s = boxes_sample(1.0, 0.005);
    std::vector<Eigen::Isometry3d> before;
    for (const auto& v : s.views) before.push_back(v.reported_pose);
    const auto r = run("reg.icp", s, {{"sequential", sequential}, {"limit_correction", "true"}, {"rounds", "1"}});
    for (std::size_t v = 0; v < s.views.size(); ++v) {
      const Eigen::Isometry3d c = s.views[v].reported_pose * before[v].inverse();
      EXPECT_LE(angle_deg(c.linear()), 0.256 + 1e-9) << sequential << " " << v;
      EXPECT_LE(c.translation().norm(), 0.0003 + 1e-12) << sequential << " " << v;
    }
    EXPECT_LE(r.values.at("rotation_max_deg"), 1.0 + 0.256 + 1e-9) << sequential;
    std::printf("[registration] limited correction, sequential %s: rotation RMS %.3f -> %.3f deg, point RMS %.2f -> "
                "%.2f mm\n",
                sequential, r.values.at("rotation_rms_deg_before"), r.values.at("rotation_rms_deg"),
                1e3 * r.values.at("point_rms_before"), 1e3 * r.values.at("point_rms"));
  }
}

TEST(StageRegistration, IcpIsDeterministic) {
  Sample a = boxes_sample(1.0, 0.005), b = boxes_sample(1.0, 0.005);
  (void)run("reg.icp", a);
  (void)run("reg.icp", b);
  for (std::size_t v = 0; v < a.views.size(); ++v)
    EXPECT_TRUE(a.views[v].reported_pose.isApprox(b.views[v].reported_pose, 0.0)) << v;
  EXPECT_EQ(a.cloud.points, b.cloud.points);
}

TEST(StageRegistration, IcpOnASyntheticLettuce) {
  Rng rng(3);
  PlantDraw draw;
  draw.kind = PlantKind::Lettuce;
  draw.day = 42;
  PlantSpec spec = random_plant_spec(draw, rng);
  const PlantModel plant = build_plant(spec);
  TurntableRig rig = lettuce_kinect_rig();
  rig.camera.intrinsics = PinholeIntrinsics::from_fov(256, 212, 70.6, 60.0);
  TurntableOptions o;
  o.seed = 8;
  o.pose_rotation_error_deg = 1.0;
  o.pose_translation_error = 0.005;
  o.merge = false;
  Sample s = sample_from(scan_turntable(plant.scene, rig, o), "lettuce");
  Sample t = s;
  const auto before = run("reg.turntable", t, {{"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  const auto r = run("reg.icp", s,
                     {{"sequential", "false"}, {"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  // Each view against all the others (ours).
  // Measured: point RMS 12.9 -> 11.5 mm, rotation RMS 1.0 -> 0.85 deg with
  // the paper's epsilons (translucent leaves' deep returns and the
  // symmetric pot and table weigh against it; see the boxes above).
  EXPECT_NEAR(r.values.at("rotation_rms_deg_before"), 1.0, 1e-9);
  EXPECT_NEAR(r.values.at("point_rms_before"), before.values.at("point_rms"), 1e-12);
  EXPECT_LT(r.values.at("rotation_rms_deg"), 0.95);
  EXPECT_LT(r.values.at("point_rms"), 0.95 * r.values.at("point_rms_before"));
}

namespace {

// Our ICP and PCL's (same settings: tight epsilons, 2 cm pairs) on one pair.
void expect_same_as_pcl(const std::vector<Vec3>& source, const std::vector<Vec3>& target, const IcpResult& ours) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>), dst(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : source) src->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  for (const auto& p : target) dst->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
  icp.setInputSource(src);
  icp.setInputTarget(dst);
  icp.setMaximumIterations(200);
  icp.setMaxCorrespondenceDistance(0.02);
  icp.setTransformationEpsilon(1e-16);
  icp.setTransformationRotationEpsilon(std::cos(1e-6 * kDeg));
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned);
  ASSERT_TRUE(icp.hasConverged());
  Eigen::Isometry3d pcl_t = Eigen::Isometry3d::Identity();
  pcl_t.matrix() = icp.getFinalTransformation();
  const Eigen::Isometry3d diff = ours.transform * pcl_t.inverse();
  // PCL's points are single precision: agreement to its rounding.
  EXPECT_LT(angle_deg(diff.linear()), 1e-3);
  EXPECT_LT(diff.translation().norm(), 2e-5);
}

IcpOptions tight() {
  IcpOptions io;
  io.max_iterations = 200;
  io.rotation_epsilon_deg = 1e-6;
  io.translation_epsilon = 1e-8;
  return io;
}

}  // namespace

TEST(StageRegistration, OurIcpRecoversAKnownMotionAndAgreesWithPcl) {
  // Random (not grid) samples of the boxes' surfaces; the source every third
  // of them moved by 1.5 deg about a tilted axis and 5 mm: the exact answer
  // is the inverse motion.
  Rng rng(21);
  std::vector<Vec3> target;
  for (int i = 0; i < 30000; ++i) {
    const Vec3 lo[3] = {{-0.10, -0.05, 0.0}, {0.04, -0.13, 0.0}, {-0.07, 0.09, 0.0}};
    const Vec3 hi[3] = {{0.03, 0.07, 0.14}, {0.11, -0.03, 0.26}, {0.02, 0.13, 0.06}};
    const auto b = rng.below(3);
    Vec3 p(rng.uniform(lo[b].x(), hi[b].x()), rng.uniform(lo[b].y(), hi[b].y()), rng.uniform(lo[b].z(), hi[b].z()));
    const auto axis = static_cast<int>(rng.below(3));
    p[axis] = rng.uniform() < 0.5 ? lo[b][axis] : hi[b][axis];
    target.push_back(p);
  }
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(1.5 * kDeg, Vec3(0.3, -0.2, 1.0).normalized()).toRotationMatrix();
  motion.translation() = Vec3(0.003, -0.004, 0.0);
  std::vector<Vec3> source;
  for (std::size_t i = 0; i < target.size(); i += 3) source.push_back(motion * target[i]);
  const IcpTarget tree(target);
  IcpOptions io = tight();
  io.max_correspondence = 0.02;
  const IcpResult ours = icp_point_to_point(source, tree, io);
  EXPECT_TRUE(ours.converged);
  const Eigen::Isometry3d err = ours.transform * motion;
  EXPECT_LT(angle_deg(err.linear()), 1e-4);
  EXPECT_LT(err.translation().norm(), 1e-6);
  EXPECT_LT(ours.rms, 1e-6);
  expect_same_as_pcl(source, target, ours);
}

TEST(StageRegistration, OurIcpAgreesWithPclOnAViewPair) {
  // View 1 of the boxes (reported pose: 1 deg and 5 mm off) onto view 0 at
  // its true pose: a real pair, where point-to-point ICP stops short of the
  // truth (measured: 1.24 deg, 18 mm off; PCL the same).
  const Sample s = boxes_sample(1.0, 0.005);
  std::vector<Vec3> target, source;
  for (const auto& p : s.views[0].cloud.points) target.push_back(*s.views[0].true_pose * p);
  for (const auto& p : s.views[1].cloud.points) source.push_back(s.views[1].reported_pose * p);
  const IcpTarget tree(target);
  const IcpResult ours = icp_point_to_point(source, tree, tight());
  EXPECT_TRUE(ours.converged);
  EXPECT_GT(ours.iterations, 5);
  expect_same_as_pcl(source, target, ours);
}

TEST(StageRegistration, IcpTargetExcludesAGroup) {
  const IcpTarget t({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.1, 0, 0)}, {0, 1, 1});
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0), 0);
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0, 0), 2);
  EXPECT_EQ(t.nearest(Vec3(0.01, 0, 0), 4.0, 1), 0);
  EXPECT_EQ(t.nearest(Vec3(0.5, 0, 0), 0.01, 0), -1);  // nothing within 0.1
}

TEST(StageRegistration, NoViewsIsAnErrorNamingTheStage) {
  Sample s;
  s.id = "p1";
  s.cloud.points = {Vec3(0, 0, 0)};
  EXPECT_EQ(message_of([&] { (void)run("reg.turntable", s); }),
            "reg.turntable: sample p1 has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)");
  EXPECT_EQ(message_of([&] { (void)run("reg.icp", s); }),
            "reg.icp: sample p1 has no views (a multi-view scan: manifest column `views`, datasets/views.hpp)");
  Sample b = boxes_sample(0.0, 0.0);
  EXPECT_NE(message_of([&] { (void)run("reg.icp", b, {{"rounds", "0"}}); }).find("rounds"), std::string::npos);
  EXPECT_EQ(message_of([&] { (void)run("reg.turntable", b, {{"crop_z_min", "1"}, {"crop_z_max", "0"}}); }),
            "reg.turntable: crop z range [1, 0] m is empty");
}

TEST(StageRegistration, SynthViewsReadBackMergeToTheSampleCloud) {
  const auto& tmp = tb::test::process_scratch();
  SynthOptions o;
  o.preset = "lettuce-kinect";
  o.count = 1;
  o.seed = 2;
  o.out = tmp.folder("reg_roundtrip");
  o.write_views = true;
  (void)synthesize(o);
  const Dataset ds = read_dataset(o.out);
  const SampleSource* plant = nullptr;
  for (const auto& src : ds.samples)
    if (src.meta.level == Level::Plant) plant = &src;
  ASSERT_NE(plant, nullptr);
  EXPECT_EQ(plant->views, o.out / "views" / "lettuce-kinect_0001");
  Sample s = plant->load();
  ASSERT_EQ(s.views.size(), 18u);
  const PointCloud reference = s.cloud;  // samples/<id>.ply
  // The synthetic presets keep the set-up region (synthetic/presets.cpp).
  const auto r = run("reg.turntable", s, {{"crop_radius", "0.4"}, {"crop_z_min", "-0.01"}, {"crop_z_max", "2"}});
  EXPECT_EQ(r.values.at("rotation_max_deg"), 0.0);
  EXPECT_EQ(r.values.at("translation_max"), 0.0);
  // Points written as float in the camera frame and in the turntable frame:
  // a few float roundings apart; a point right on the crop's border may
  // fall either side.
  ASSERT_NEAR(static_cast<double>(s.cloud.size()), static_cast<double>(reference.size()), 5.0);
  const IcpTarget ref(reference.points);
  std::size_t far = 0;
  for (const auto& p : s.cloud.points) far += ref.nearest(p, 1e-10) < 0;
  EXPECT_LE(far, 5u);
  EXPECT_EQ(s.cloud.has_labels(), reference.has_labels());
  EXPECT_EQ(s.cloud.has_colors(), reference.has_colors());
  if (s.cloud.size() == reference.size()) {
    double worst = 0.0;
    for (std::size_t i = 0; i < s.cloud.size(); ++i) worst = std::max(worst, (s.cloud.points[i] - reference.points[i]).norm());
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(s.cloud.labels, reference.labels);
  }
}


TEST(StageRegistration, TurntableAxisIsRecoveredFromAGuess) {
  // Views of the boxes at their true poses, re-posed about a wrong axis
  // (tilted 2 deg, moved 12 mm) as a views.csv with a guessed axis would
  // give them; reg.turntable_axis finds the axis again from the data.
  Sample s = boxes_sample(0.0, 0.0, 5, 18);
  const Eigen::Isometry3d to_camera = s.views[0].true_pose->inverse();
  const Vec3 point = to_camera * Vec3::Zero(), dir = to_camera.linear() * Vec3::UnitZ();
  const Vec3 wrong_point = point + Vec3(0.008, 0.0, -0.009);
  const Vec3 wrong_dir = Eigen::AngleAxisd(2.0 * kDeg, Vec3::UnitX()) * dir;
  for (auto& v : s.views) v.reported_pose = turntable_pose_from_axis(wrong_point, wrong_dir, v.table_angle_deg);
  const auto r = run("reg.turntable_axis", s);
  const Vec3 found(r.values.at("axis_point_x"), r.values.at("axis_point_y"), r.values.at("axis_point_z"));
  const Vec3 found_dir(r.values.at("axis_direction_x"), r.values.at("axis_direction_y"), r.values.at("axis_direction_z"));
  const double tilt = std::acos(std::clamp(found_dir.dot(dir), -1.0, 1.0)) / kDeg;
  // Distance of the true axis point from the found line.
  const double off = ((point - found) - (point - found).dot(found_dir) * found_dir).norm();
  EXPECT_NEAR(r.values.at("rotation_rms_deg_before"), 2.0, 0.05);
  // Measured: the merged points' RMS displacement 15.2 -> 6.0 mm, the axis
  // point 12.0 -> 8.5 mm off, step 19.5 deg; the tilt is not recovered
  // (2.0 -> 2.4 deg): between views 20 deg apart a 2 deg tilt moves the
  // boxes' points by ~2 mm, below the 4 mm sample spacing that point-to-
  // point ICP resolves (a limit of the method on this scene, stated in
  // registration.hpp).
  EXPECT_LT(tilt, 3.0);
  EXPECT_LT(off, (wrong_point - point).norm());
  EXPECT_NEAR(r.values.at("step_mean_deg"), 20.0, 1.0);
  EXPECT_LT(r.values.at("point_rms"), 0.5 * r.values.at("point_rms_before"));
}
