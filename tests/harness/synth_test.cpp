// `traitbench synth`: byte-identical datasets for a seed, whatever --jobs;
// the truth in the manifest agrees with the true meshes it writes; every
// preset produces loadable leaf and plant samples.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <png.h>

#include "core/csv.hpp"
#include "datasets/manifest.hpp"
#include "datasets/read.hpp"
#include "harness/render.hpp"
#include "harness/run.hpp"
#include "harness/synth.hpp"
#include "support/temp_dir.hpp"
#include "synthetic/leaf_blade.hpp"
#include "synthetic/plant_truth.hpp"

namespace fs = std::filesystem;
using namespace tb;

namespace {

std::map<std::string, std::string> all_bytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = tb::test::read_file(e.path());
  return out;
}

SynthOptions options(const std::string& preset, int count, const fs::path& out) {
  SynthOptions o;
  o.preset = preset;
  o.count = count;
  o.seed = 7;
  o.out = out;
  return o;
}

}  // namespace

TEST(Synth, SameSeedSameBytesWhateverTheJobs) {
  const auto& tmp = tb::test::process_scratch();
  auto a = options("eggplant-kinect", 4, tmp.folder("synth_a"));
  auto b = options("eggplant-kinect", 4, tmp.folder("synth_b"));
  a.jobs = 1;
  b.jobs = 2;
  a.write_meshes = b.write_meshes = true;
  (void)synthesize(a);
  (void)synthesize(b);
  const auto x = all_bytes(a.out), y = all_bytes(b.out);
  ASSERT_EQ(x.size(), y.size());
  for (const auto& [name, bytes] : x) EXPECT_TRUE(y.at(name) == bytes) << name << " differs";
  auto c = options("eggplant-kinect", 4, tmp.folder("synth_c"));
  c.seed = 8;
  (void)synthesize(c);
  EXPECT_NE(all_bytes(c.out).at("manifest.csv"), x.at("manifest.csv"));
}

TEST(Synth, ManifestTruthIsWhatTheTrueMeshesGive) {
  const auto& tmp = tb::test::process_scratch();
  auto o = options("corn-tof-v3", 1, tmp.folder("synth_truth"));
  o.write_meshes = true;
  o.sensor = SensorKind::Ideal;
  const auto summary = synthesize(o);
  EXPECT_EQ(summary.plant_rows, 1u);
  const auto ds = read_dataset(o.out);
  double leaf_area_sum = 0;
  std::vector<TriangleMesh> blades;
  std::map<Trait, double> plant_truth;
  for (const auto& src : ds.samples) {
    ASSERT_FALSE(src.true_mesh.empty()) << src.meta.id;
    const auto mesh = read_geometry(src.true_mesh).mesh;
    ASSERT_TRUE(mesh.has_value());
    if (src.meta.level == Level::Plant) {
      plant_truth = src.meta.truth;
      continue;
    }
    // Area: the mesh within the mesher's bound (1e-4 developable, 5e-4
    // otherwise; leaf_blade.hpp), plus float rounding of the written file.
    const double area = src.meta.truth.at(Trait::LeafArea);
    EXPECT_NEAR(mesh->area(), area, 6e-4 * area) << src.meta.id;
    // Inclination: the angle of the mesh's vector area.
    Vec3 vector_area = Vec3::Zero();
    for (const auto& f : mesh->faces)
      vector_area += 0.5 * (mesh->vertices[f[1]] - mesh->vertices[f[0]]).cross(mesh->vertices[f[2]] - mesh->vertices[f[0]]);
    const double inclination = std::acos(std::abs(vector_area.normalized().z())) * 180 / M_PI;
    EXPECT_NEAR(inclination, src.meta.truth.at(Trait::LeafInclination), 0.05) << src.meta.id;
    // Key points are points of the leaf's scan, as an operator picks them,
    // near the blade's true tip (the scan spacing is about 1 mm).
    const Sample leaf = src.load();
    EXPECT_GE(leaf.cloud.size(), 50u) << src.meta.id;
    const Vec3 tip = *src.meta.key_points.tip;
    EXPECT_TRUE(std::any_of(leaf.cloud.points.begin(), leaf.cloud.points.end(),
                            [&](const Vec3& p) { return (p - tip).norm() < 1e-6; }))
        << src.meta.id << ": the tip key point is not a scan point";
    double nearest = 1e9;
    for (const auto& v : mesh->vertices) nearest = std::min(nearest, (v - tip).norm());
    EXPECT_LT(nearest, 0.004) << src.meta.id;
    leaf_area_sum += area;
    blades.push_back(*mesh);
  }
  ASSERT_FALSE(plant_truth.empty());
  EXPECT_NEAR(plant_truth.at(Trait::TotalLeafArea), leaf_area_sum, 1e-12);
  std::vector<const TriangleMesh*> ptrs;
  for (const auto& b : blades) ptrs.push_back(&b);
  const double projected = plant_truth.at(Trait::ProjectedLeafArea);
  EXPECT_NEAR(projected_union_area(ptrs), projected, 1e-5 * projected);  // float-rounded vertices
}

TEST(Synth, EveryPresetMakesLoadableSamples) {
  const auto& tmp = tb::test::process_scratch();
  for (const auto& preset : all_presets()) {
    auto o = options(std::string(preset.name), 1, tmp.folder(std::string("preset_") + std::string(preset.name)));
    const auto s = synthesize(o);
    EXPECT_EQ(s.plant_rows, preset.plants ? 1u : 0u) << preset.name;
    EXPECT_GE(s.leaf_rows, 1u) << preset.name;
    const auto ds = read_dataset(o.out);
    const auto res = run_methods(ds, builtin_methods().match("lw.pca_box,angle.pca_normal"), {});
    std::size_t ok = 0;
    for (const auto& r : res.rows) ok += r.ok;
    EXPECT_EQ(ok, res.rows.size()) << preset.name;
    for (const auto& src : ds.samples) {
      EXPECT_EQ(src.meta.sensor, std::string(sensor_name(preset.sensor)));
      EXPECT_EQ(src.meta.species, std::string(preset.species));
    }
  }
}

TEST(Synth, ViewsCarryDepthFramesAndPoses) {
  const auto& tmp = tb::test::process_scratch();
  auto o = options("eggplant-kinect", 1, tmp.folder("synth_views"));
  o.write_views = true;
  o.pose_rotation_error_deg = 1.0;
  (void)synthesize(o);
  const auto dir = o.out / "views" / "eggplant-kinect_0001";
  const auto poses = read_csv(dir / "poses.csv");
  ASSERT_EQ(poses.rows.size(), 1u);
  EXPECT_EQ(poses.header.size(), 2u + 24u);
  // The reported pose is off by the configured rotation.
  Eigen::Matrix3d t, r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      t(i, j) = std::stod(poses.rows[0][static_cast<std::size_t>(2 + i * 4 + j)]);
      r(i, j) = std::stod(poses.rows[0][static_cast<std::size_t>(14 + i * 4 + j)]);
    }
  EXPECT_NEAR(Eigen::AngleAxisd(t.transpose() * r).angle() * 180 / M_PI, 1.0, 1e-9);
  // The depth frame: 512 x 424, 16-bit grey, millimetres.
  const auto png = tb::test::read_file(dir / "depth_00.png");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&image, png.data(), png.size()));
  EXPECT_EQ(image.width, 512u);
  EXPECT_EQ(image.height, 424u);
  EXPECT_TRUE(image.format & PNG_FORMAT_FLAG_LINEAR);  // 16-bit
  png_image_free(&image);
  EXPECT_GT(read_geometry(dir / "view_00.ply").cloud.size(), 1000u);
}

TEST(Synth, BadOptionsAreRefused) {
  const auto& tmp = tb::test::process_scratch();
  EXPECT_THROW((void)synthesize(options("tomato-lidar", 1, tmp.folder("bad1"))), Error);
  EXPECT_THROW((void)synthesize(options("eggplant-kinect", 1, "")), Error);
  EXPECT_THROW((void)parse_sensor("lidar"), Error);
}

TEST(Synth, RenderGivesAPictureOfModelAndScan) {
  const auto sample = make_sample(find_preset("eggplant-kinect"), 0, 3);
  RenderOptions o;
  o.width = 400;
  o.height = 200;
  const auto png = render_sample_png(sample, o);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&image, png.data(), png.size()));
  EXPECT_EQ(image.width, 400u);
  EXPECT_EQ(image.height, 200u);
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  ASSERT_TRUE(png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr));
  // Both panels show green: the blade on the left, its points on the right.
  std::size_t green_left = 0, green_right = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3)
    if (rgb[i + 1] > rgb[i] + 30 && rgb[i + 1] > rgb[i + 2] + 30) ((i / 3) % 400 < 200 ? green_left : green_right)++;
  EXPECT_GT(green_left, 200u);
  EXPECT_GT(green_right, 50u);
}

TEST(Synth, OrgansPlantCloudHoldsOnlyThePlantsPoints) {
  const auto& tmp = tb::test::process_scratch();
  auto scene = options("corn-tof-v3", 1, tmp.folder("organs_scene"));
  scene.sensor = SensorKind::Ideal;
  auto organs = scene;
  organs.out = tmp.folder("organs_organs");
  organs.plant_cloud = SynthOptions::PlantCloud::Organs;
  (void)synthesize(scene);
  (void)synthesize(organs);
  const auto plant_of = [](const fs::path& dir) {
    const auto ds = read_dataset(dir);
    for (const auto& src : ds.samples)
      if (src.meta.level == Level::Plant) return src.load();
    ADD_FAILURE() << "no plant row in " << dir;
    return Sample{};
  };
  const Sample whole = plant_of(scene.out), own = plant_of(organs.out);
  const auto is_organ = [](int l) { return l == organ::stem || l == organ::petiole || organ::is_leaf(l); };
  ASSERT_TRUE(own.cloud.has_labels());
  EXPECT_TRUE(std::all_of(own.cloud.labels.begin(), own.cloud.labels.end(), is_organ));
  const auto organ_points = std::count_if(whole.cloud.labels.begin(), whole.cloud.labels.end(), is_organ);
  EXPECT_EQ(static_cast<std::ptrdiff_t>(own.cloud.size()), organ_points);
  EXPECT_LT(own.cloud.size(), whole.cloud.size());  // pot, soil, turntable are gone
  EXPECT_EQ(own.truth, whole.truth);
  EXPECT_THROW((void)parse_plant_cloud("pot"), Error);
}
