// Views directories (datasets/views.hpp): the 16-bit depth PNG reader
// against our writer, depth -> camera-frame points exactly, the turntable
// pose from an axis against the synthetic rig's true poses, synth's
// poses.csv layout and a views.csv of depth frames read back (the same
// points and poses the synthetic scan made), the manifest's `views` column,
// and errors naming the file and the row.
#include <gtest/gtest.h>

#include <png.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/csv.hpp"
#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "datasets/views.hpp"
#include "datasets/write.hpp"
#include "harness/synth.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/presets.hpp"
#include "synthetic/sensor_turntable.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

namespace fs = std::filesystem;

// One lettuce-kinect sample with its views, written once for the suite.
const fs::path& synth_views_dataset() {
  static const fs::path out = [] {
    SynthOptions o;
    o.preset = "lettuce-kinect";
    o.count = 1;
    o.seed = 3;
    o.out = tb::test::process_scratch().folder("views_synth");
    o.write_views = true;
    o.pose_rotation_error_deg = 0.5;
    o.pose_translation_error = 0.002;
    (void)synthesize(o);
    return o.out;
  }();
  return out;
}

fs::path views_dir() { return synth_views_dataset() / "views" / "lettuce-kinect_0001"; }

}  // namespace

TEST(Views, DepthPngRoundTripsExactly) {
  const tb::test::TempDir tmp;
  std::vector<float> mm{0, 1, 500, 65535, 1234.4f, 1234.6f};
  write_depth_png(tmp.path() / "d.png", 3, 2, mm);
  const DepthImage img = read_depth_png(tmp.path() / "d.png");
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.depth, (std::vector<std::uint16_t>{0, 1, 500, 65535, 1234, 1235}));
}

TEST(Views, DepthToCloudIsThePinholeBackProjection) {
  DepthImage img;
  img.width = 4;
  img.height = 3;
  img.depth.assign(12, 0);
  img.depth[1 * 4 + 2] = 2000;  // column 2, row 1, 2 m
  img.depth[0] = 1000;
  DepthIntrinsics k;
  k.fx = 100;
  k.fy = 200;
  k.cx = 2;
  k.cy = 1.5;
  const PointCloud c = depth_to_cloud(img, k);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Vec3((0.5 - 2) / 100 * 1.0, (0.5 - 1.5) / 200 * 1.0, 1.0));
  EXPECT_EQ(c.points[1], Vec3((2.5 - 2) / 100 * 2.0, (1.5 - 1.5) / 200 * 2.0, 2.0));
  k.pixel_offset = 0.0;
  k.max_depth = 1.5;
  const PointCloud near = depth_to_cloud(img, k);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near.points[0], Vec3(-0.02, -1.5 / 200, 1.0));
  k.fx = 0;
  EXPECT_EQ(message_of([&] { (void)depth_to_cloud(img, k, "frame 3"); }),
            "frame 3: focal lengths must be > 0, got fx = 0, fy = 200");
}

TEST(Views, PoseFromAxisMatchesTheRigsTruePoses) {
  // The rig's axis in the camera frame (the camera is fixed in the lab):
  // the turntable origin and +z seen from view 0.
  TurntableRig rig = find_preset("lettuce-kinect").rig;
  const Eigen::Isometry3d cam0 = turntable_camera_pose(rig, 0).inverse();  // turntable -> camera
  const Vec3 point = cam0 * Vec3::Zero();
  const Vec3 dir = cam0.linear() * Vec3::UnitZ();
  for (int i = 0; i < rig.views; ++i) {
    const auto pose = turntable_pose_from_axis(point, 3.0 * dir, table_angle_deg(rig, i));
    EXPECT_TRUE(pose.isApprox(turntable_camera_pose(rig, i), 1e-12)) << i;
  }
  EXPECT_NE(message_of([&] { (void)turntable_pose_from_axis(point, Vec3(0, 0, 1), 0); }).find("optical axis"),
            std::string::npos);
}

TEST(Views, SynthViewsReadBack) {
  const auto views = read_views(views_dir());
  ASSERT_EQ(views.size(), 18u);
  const CsvTable poses = read_csv(views_dir() / "poses.csv");
  for (std::size_t v = 0; v < views.size(); ++v) {
    EXPECT_EQ(views[v].table_angle_deg, 20.0 * static_cast<double>(v));
    ASSERT_TRUE(views[v].true_pose.has_value());
    // Off by the configured errors, exactly as written.
    EXPECT_NEAR(Eigen::AngleAxisd(views[v].true_pose->linear().transpose() * views[v].reported_pose.linear()).angle() *
                    180 / std::numbers::pi,
                0.5, 1e-9);
    EXPECT_NEAR((views[v].true_pose->translation() - views[v].reported_pose.translation()).norm(), 0.002, 1e-12);
    EXPECT_EQ(views[v].reported_pose.matrix()(1, 3), std::stod(poses.rows[v][2 + 12 + 7]));
    const auto file = read_geometry(views_dir() / fmt::format("view_{:02d}.ply", v)).cloud;
    EXPECT_EQ(views[v].cloud.points, file.points);
    EXPECT_TRUE(views[v].cloud.has_labels());
    EXPECT_TRUE(views[v].cloud.has_colors());
  }
}

TEST(Views, DepthFramesWithAViewsCsvGiveTheSameViews) {
  // A views.csv describing synth's depth PNGs with the rig's intrinsics and
  // axis: the same points (to the PNG's whole millimetres: the preset
  // averages 50 frames) and the true poses.
  const TurntableRig rig = find_preset("lettuce-kinect").rig;
  const auto& k = rig.camera.intrinsics;
  const Eigen::Isometry3d cam0 = turntable_camera_pose(rig, 0).inverse();
  const Vec3 p = cam0 * Vec3::Zero(), d = cam0.linear() * Vec3::UnitZ();
  const tb::test::TempDir tmp;
  std::string csv = "# depth frames of a synthetic lettuce\nview,depth,fx,fy,cx,cy,table_angle_deg,axis_x,axis_y,axis_z,"
                    "axis_dx,axis_dy,axis_dz\n";
  for (int v = 0; v < rig.views; ++v)
    csv += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", v,
                       (views_dir() / fmt::format("depth_{:02d}.png", v)).string(), k.fx, k.fy, k.cx, k.cy,
                       table_angle_deg(rig, v), p.x(), p.y(), p.z(), d.x(), d.y(), d.z());
  tmp.write("views.csv", csv);
  const auto depth = read_views(tmp.path());
  const auto synth = read_views(views_dir());
  ASSERT_EQ(depth.size(), synth.size());
  for (std::size_t v = 0; v < depth.size(); ++v) {
    EXPECT_FALSE(depth[v].true_pose.has_value());
    EXPECT_TRUE(depth[v].reported_pose.isApprox(*synth[v].true_pose, 1e-12)) << v;
    ASSERT_EQ(depth[v].cloud.size(), synth[v].cloud.size()) << v;
    double worst = 0.0;
    for (std::size_t i = 0; i < depth[v].cloud.size(); ++i)
      worst = std::max(worst, std::abs(depth[v].cloud.points[i].z() - synth[v].cloud.points[i].z()));
    EXPECT_LE(worst, 0.0005 + 1e-6) << v;
  }
}

TEST(Views, ManifestViewsColumnFillsTheSample) {
  const Dataset ds = read_dataset(synth_views_dataset());
  std::size_t with_views = 0;
  for (const auto& src : ds.samples) {
    if (src.views.empty()) continue;
    ++with_views;
    EXPECT_EQ(src.meta.level, Level::Plant);
    const Sample s = src.load();
    EXPECT_EQ(s.views.size(), 18u);
    EXPECT_FALSE(s.cloud.empty());  // `path` still read
  }
  EXPECT_EQ(with_views, 1u);
  // A row with views and no path: the cloud is left to a registration stage.
  const tb::test::TempDir tmp;
  tmp.write("manifest.csv", fmt::format("sample_id,path,level,unit,views\np1,,plant,m,{}\n", views_dir().string()));
  const Dataset only = read_dataset(tmp.path());
  ASSERT_EQ(only.samples.size(), 1u);
  const Sample s = only.samples[0].load();
  EXPECT_TRUE(s.cloud.empty());
  EXPECT_EQ(s.views.size(), 18u);
  // Neither path nor views.
  tmp.write("manifest.csv", "sample_id,path,level,unit,views\np1,,plant,m,\n");
  EXPECT_NE(message_of([&] { (void)read_dataset(tmp.path()); }).find("empty path (and no views)"), std::string::npos);
}

TEST(Views, ErrorsNameTheFileAndTheRow) {
  const tb::test::TempDir tmp;
  EXPECT_EQ(message_of([&] { (void)read_views(tmp.path() / "none"); }),
            fmt::format("views: {}: not a directory", (tmp.path() / "none").string()));
  const fs::path empty = tmp.folder("empty");
  EXPECT_EQ(message_of([&] { (void)read_views(empty); }),
            fmt::format("views: {}: no poses.csv (synthetic views) or views.csv (depth frames)", empty.string()));
  // poses.csv: a missing view file, a matrix that is no rotation, a
  // missing column.
  const fs::path bad = tmp.folder("bad");
  std::string header = "view,table_angle_deg";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) header += fmt::format(",reported_{}{}", r, c);
  const std::string identity = ",1,0,0,0,0,1,0,0,0,0,1,0";
  tmp.write("bad/poses.csv", header + "\n0,0" + identity + "\n");
  EXPECT_EQ(message_of([&] { (void)read_views(bad); }),
            fmt::format("views: {}: line 2: view 0: no file {}", (bad / "poses.csv").string(),
                        (bad / "view_00.ply").string()));
  tmp.write("bad/poses.csv", header + "\n0,0,2,0,0,0,0,1,0,0,0,0,1,0\n");
  EXPECT_NE(message_of([&] { (void)read_views(bad); }).find("line 2: column reported_00.."), std::string::npos);
  tmp.write("bad/poses.csv", "view,table_angle_deg\n0,0\n");
  EXPECT_EQ(message_of([&] { (void)read_views(bad); }),
            fmt::format("views: {}: missing column 'reported_00'", (bad / "poses.csv").string()));
  tmp.write("bad/poses.csv", header + "\n0,x" + identity + "\n");
  EXPECT_EQ(message_of([&] { (void)read_views(bad); }),
            fmt::format("views: {}: line 2: column table_angle_deg = 'x': not a finite number",
                        (bad / "poses.csv").string()));
  // views.csv: a missing depth file, a non-PNG, both layouts at once.
  const fs::path depth = tmp.folder("depth");
  const std::string vh = "view,depth,fx,fy,cx,cy,table_angle_deg,axis_x,axis_y,axis_z,axis_dx,axis_dy,axis_dz\n";
  tmp.write("depth/views.csv", vh + "0,missing.png,365,365,256,212,0,0,0.3,1,0,-1,0\n");
  EXPECT_EQ(message_of([&] { (void)read_views(depth); }),
            fmt::format("views: {}: line 2: column depth = 'missing.png': no file {}", (depth / "views.csv").string(),
                        (depth / "missing.png").string()));
  tmp.write("depth/frame.png", "not a png at all");
  tmp.write("depth/views.csv", vh + "0,frame.png,365,365,256,212,0,0,0.3,1,0,-1,0\n");
  EXPECT_EQ(message_of([&] { (void)read_views(depth); }),
            fmt::format("depth png reader: {}: not a PNG file", (depth / "frame.png").string()));
  tmp.write("depth/views.csv", vh + "0,frame.png,-1,365,256,212,0,0,0.3,1,0,-1,0\n");
  EXPECT_EQ(message_of([&] { (void)read_views(depth); }),
            fmt::format("views: {}: line 2: column fx = '-1': must be > 0", (depth / "views.csv").string()));
  tmp.write("depth/views.csv", vh + "0,frame.png,365,365,256,212,0,0,0.3,1,0,0,0\n");
  EXPECT_EQ(message_of([&] { (void)read_views(depth); }),
            fmt::format("views: {}: line 2: column axis_dx = '0': the axis direction is the zero vector",
                        (depth / "views.csv").string()));
  tmp.write("depth/poses.csv", header + "\n");
  EXPECT_NE(message_of([&] { (void)read_views(depth); }).find("holds both poses.csv and views.csv"), std::string::npos);
  // A colour PNG is not a depth frame.
  const fs::path colour = tmp.path() / "colour.png";
  {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = 2;
    image.height = 2;
    image.format = PNG_FORMAT_RGB;
    const unsigned char px[12] = {0};
    ASSERT_TRUE(png_image_write_to_file(&image, colour.c_str(), 0, px, 0, nullptr));
  }
  EXPECT_NE(message_of([&] { (void)read_depth_png(colour); }).find("expected 16-bit greyscale depth"),
            std::string::npos);
}
