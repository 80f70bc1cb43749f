#include "methods/stage/seg/pot_cone.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/stage/filter/hsi_plant.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.pot_cone";
constexpr int kTrimRounds = 5;
constexpr double kTrimFloor = 0.001;  // m: residuals this small are never outliers (Kinect depth noise)

// The constraints between the options (each one's range is in the table).
void check_intervals(const PotConeOptions& o) {
  if (!(o.z1 < o.z2)) fail(fmt::format("z1 must be below z2, got z1 = {} m, z2 = {} m", o.z1, o.z2));
  if (!(o.soil_z_min <= o.soil_z_max))
    fail(fmt::format("soil z interval [{}, {}] m is empty", o.soil_z_min, o.soil_z_max));
  if (!(o.plant_z_min <= o.plant_z_max))
    fail(fmt::format("in-pot plant z interval [{}, {}] m is empty", o.plant_z_min, o.plant_z_max));
}

// Algebraic circle fit (Kasa): least squares of x^2 + y^2 + D x + E y + F,
// about the centroid for conditioning. Returns false for collinear points.
bool algebraic_circle(std::span<const Vec3> pts, const std::vector<std::size_t>& idx, Eigen::Vector2d& centre,
                      double& radius) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (auto i : idx) mean += pts[i].head<2>();
  mean /= static_cast<double>(idx.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (auto i : idx) {
    const Eigen::Vector2d d = pts[i].head<2>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::Vector2d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues();  // ascending
  if (!(spread[1] > 0.0) || spread[0] <= 1e-12 * spread[1]) return false;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (auto i : idx) {
    const Eigen::Vector2d p = pts[i].head<2>() - mean;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    const double rhs = -p.squaredNorm();
    a += row * row.transpose();
    b += row * rhs;
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  const double r2 = 0.25 * (s[0] * s[0] + s[1] * s[1]) - s[2];
  if (!s.allFinite() || !(r2 > 0.0)) return false;
  centre = mean + Eigen::Vector2d(-0.5 * s[0], -0.5 * s[1]);
  radius = std::sqrt(r2);
  return true;
}

// Geometric least squares (Gauss-Newton) from an initial circle.
void geometric_circle(std::span<const Vec3> pts, const std::vector<std::size_t>& idx, Eigen::Vector2d& centre,
                      double& radius) {
  for (int iter = 0; iter < 100; ++iter) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (auto i : idx) {
      const Eigen::Vector2d d = pts[i].head<2>() - centre;
      const double dist = d.norm();
      if (dist == 0.0) continue;  // a point on the centre: no direction
      const Eigen::Vector3d j(-d.x() / dist, -d.y() / dist, -1.0);
      const double res = dist - radius;
      jtj += j * j.transpose();
      jtr += j * res;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) return;
    centre += step.head<2>();
    radius += step[2];
    if (step.norm() <= 1e-15 * std::max(1.0, radius)) return;
  }
}

double rms_of(std::span<const Vec3> pts, const std::vector<std::size_t>& idx, const Eigen::Vector2d& c, double r) {
  double s = 0.0;
  for (auto i : idx) {
    const double e = (pts[i].head<2>() - c).norm() - r;
    s += e * e;
  }
  return std::sqrt(s / static_cast<double>(idx.size()));
}

}  // namespace

const OptionTable<PotConeOptions>& PotConeOptions::table() {
  using O = PotConeOptions;
  static const auto t = [] {
    const std::string paper = "lettuce-kinect 2.5";
    return OptionTable<O>()
        .option("z1", &O::z1, Range::closed(-10, 10), "m", "height of the lower pot sample C1", paper)
        .option("z2", &O::z2, Range::closed(-10, 10), "m", "height of the upper pot sample C2 (> z1)", paper)
        .option("dz", &O::dz, Range::open_closed(0, 1), "m", "half-height of each pot sample", paper)
        .option("shrink", &O::shrink, Range::open_closed(0, 1), "", "eta: shrinking coefficient of the adjusted cone",
                paper + ", eq. 4")
        .option("soil_z_min", &O::soil_z_min, Range::closed(-10, 10), "m", "zs1: lowest soil z", paper + ", eq. 6")
        .option("soil_z_max", &O::soil_z_max, Range::closed(-10, 10), "m", "zs2: highest soil z", paper + ", eq. 6")
        .option("plant_z_min", &O::plant_z_min, Range::closed(-10, 10), "m", "zp1: lowest in-pot plant z",
                paper + ", eq. 7")
        .option("plant_z_max", &O::plant_z_max, Range::closed(-10, 10), "m", "zp2: highest in-pot plant z",
                paper + ", eq. 7")
        .option("outlier_trim", &O::outlier_trim, Range::closed(0, 100), "",
                "circle samples beyond this many robust sds are dropped and the circle refitted; 0 = plain fit",
                "ours: flying pixels behind the pot's silhouette pull a plain fit out by 5-26 mm on raw synthetic "
                "scans")
        .option("min_circle_points", &O::min_circle_points, Range::closed(3, 1e9), "count",
                "fewest points in C1 or C2", "ours: a circle needs 3; 10 so that stray points do not pass for the pot");
  }();
  return t;
}

HorizontalCircle fit_horizontal_circle(std::span<const Vec3> points, const std::vector<std::size_t>& indices,
                                       double outlier_trim, const char* what) {
  if (indices.size() < 3) fail(fmt::format("{} holds {} points, a circle needs 3", what, indices.size()));
  HorizontalCircle c;
  c.points = indices.size();
  std::vector<std::size_t> kept = indices;
  for (int round = 0;; ++round) {
    if (!algebraic_circle(points, kept, c.centre, c.radius))
      fail(fmt::format("the {} points of {} are collinear in (x, y): no circle", kept.size(), what));
    geometric_circle(points, kept, c.centre, c.radius);
    if (!(c.radius > 0.0) || !std::isfinite(c.radius))
      fail(fmt::format("the circle fit of {} diverged (radius {} m)", what, c.radius));
    if (outlier_trim <= 0.0 || round == kTrimRounds) break;
    std::vector<double> res;
    res.reserve(kept.size());
    for (auto i : kept) res.push_back(std::abs((points[i].head<2>() - c.centre).norm() - c.radius));
    std::vector<double> sorted = res;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double sd = 1.4826 * sorted[sorted.size() / 2];
    const double limit = std::max(outlier_trim * sd, kTrimFloor);
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (res[k] <= limit) next.push_back(kept[k]);
    if (next.size() == kept.size()) break;
    if (next.size() < 3)
      fail(fmt::format("trimming {} left {} of its {} points", what, next.size(), indices.size()));
    kept = std::move(next);
  }
  c.kept = kept.size();
  c.rms = rms_of(points, kept, c.centre, c.radius);
  return c;
}

bool PotCone::inside_adjusted(const Vec3& q) const noexcept {
  const double h = q.z() - apex.z();
  if (!(h > 0.0)) return false;
  const double px = apex.x() + (q.x() - apex.x()) / h, py = apex.y() + (q.y() - apex.y()) / h;  // eq. 5
  const double dx = px - datum_centre.x(), dy = py - datum_centre.y();
  return dx * dx + dy * dy < datum_radius * datum_radius;
}

double PotCone::radius_at(double z) const noexcept { return circle1.radius * (z - apex.z()) / (o1.z() - apex.z()); }

PotCone fit_pot_cone(std::span<const Vec3> non_plant, const PotConeOptions& options, std::vector<std::size_t>* c1_out,
                     std::vector<std::size_t>* c2_out) {
  PotConeOptions::table().check(options);
  check_intervals(options);
  std::vector<std::size_t> c1, c2;
  for (std::size_t i = 0; i < non_plant.size(); ++i) {
    const double z = non_plant[i].z();
    if (std::abs(z - options.z1) <= options.dz) c1.push_back(i);
    if (std::abs(z - options.z2) <= options.dz) c2.push_back(i);
  }
  const auto min_points = static_cast<std::size_t>(options.min_circle_points);
  for (const auto& [sample, z, name] : {std::tuple{&c1, options.z1, "C1"}, std::tuple{&c2, options.z2, "C2"}})
    if (sample->size() < min_points)
      fail(fmt::format("{} (non-plant points with z in [{:.4g}, {:.4g}] m) holds {} points, fewer than "
                       "min_circle_points = {}: no pot wall there?",
                       name, z - options.dz, z + options.dz, sample->size(), min_points));
  PotCone cone;
  cone.shrink = options.shrink;
  cone.circle1 = fit_horizontal_circle(non_plant, c1, options.outlier_trim, "C1");
  cone.circle2 = fit_horizontal_circle(non_plant, c2, options.outlier_trim, "C2");
  const auto mean_z = [&](const std::vector<std::size_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += non_plant[i].z();
    return s / static_cast<double>(idx.size());
  };
  cone.o1 = Vec3(cone.circle1.centre.x(), cone.circle1.centre.y(), mean_z(c1));
  cone.o2 = Vec3(cone.circle2.centre.x(), cone.circle2.centre.y(), mean_z(c2));
  const double r1 = cone.circle1.radius, r2 = cone.circle2.radius;
  if (!(cone.o2.z() > cone.o1.z()))
    fail(fmt::format("C2's mean z {:.4g} m is not above C1's {:.4g} m (overlapping samples?)", cone.o2.z(),
                     cone.o1.z()));
  // Equal radii (to rounding) put the apex at infinity: a cylinder.
  if (!(r2 - r1 > 1e-9 * r2))
    fail(fmt::format("the pot does not widen upward: r1 = {:.4g} m at z = {:.4g} m, r2 = {:.4g} m at z = {:.4g} m", r1,
                     cone.o1.z(), r2, cone.o2.z()));
  cone.apex = (cone.o1 - cone.o2) * (r2 / (r2 - r1)) + cone.o2;  // eq. 3
  const double h1 = cone.o1.z() - cone.apex.z();
  cone.datum_radius = options.shrink * r1 / h1;  // eq. 4
  cone.datum_centre = cone.apex.head<2>() + (cone.o1.head<2>() - cone.apex.head<2>()) / h1;  // O_m = p(O1), eq. 5
  if (c1_out) *c1_out = std::move(c1);
  if (c2_out) *c2_out = std::move(c2);
  return cone;
}

PotSegmentation segment_pot_cone(std::span<const Vec3> non_plant, std::span<const Vec3> plant,
                                 const PotConeOptions& options) {
  PotSegmentation seg;
  std::vector<std::size_t> c1, c2;
  seg.cone = fit_pot_cone(non_plant, options, &c1, &c2);
  std::merge(c1.begin(), c1.end(), c2.begin(), c2.end(), std::back_inserter(seg.pot_samples));
  seg.pot_samples.erase(std::unique(seg.pot_samples.begin(), seg.pot_samples.end()), seg.pot_samples.end());
  for (std::size_t i = 0; i < non_plant.size(); ++i) {  // eq. 6
    const Vec3& q = non_plant[i];
    if (q.z() >= options.soil_z_min && q.z() <= options.soil_z_max && seg.cone.inside_adjusted(q))
      seg.soil.push_back(i);
  }
  for (std::size_t i = 0; i < plant.size(); ++i) {  // eq. 7
    const Vec3& q = plant[i];
    if (q.z() >= options.plant_z_min && q.z() <= options.plant_z_max && seg.cone.inside_adjusted(q))
      seg.in_pot_plant.push_back(i);
  }
  return seg;
}

Stage seg_pot_cone_stage() {
  return make_stage<PotConeOptions>(
      {.id = kId,
       .citation = {"lettuce-kinect", "2.5, eq. 3-7"},
       .summary = "pot cone from two circle fits of the non-plant points; soil and in-pot plant inside the shrunk "
                  "cone (parts soil, in_pot_plant, pot)"},
      [](Sample& sample, const PotConeOptions& o, StageReport& report) {
        const auto it = sample.parts.find(kPartNonPlant);
        if (it == sample.parts.end())
          fail(fmt::format("the sample has no '{}' part: run filter.hsi_plant first", kPartNonPlant));
        if ((sample.frame.up - Vec3::UnitZ()).norm() > 1e-9)
          fail(fmt::format("needs the turntable frame, z up with the pot bottom at z = 0; the sample's up is ({}, {}, "
                           "{})",
                           sample.frame.up.x(), sample.frame.up.y(), sample.frame.up.z()));
        const PointCloud& non_plant = it->second;
        const PotSegmentation seg = segment_pot_cone(non_plant.points, sample.cloud.points, o);
        const PotCone& c = seg.cone;
        sample.parts[kPartSoil] = non_plant.subset(seg.soil);
        sample.parts[kPartPot] = non_plant.subset(seg.pot_samples);
        sample.parts[kPartInPotPlant] = sample.cloud.subset(seg.in_pot_plant);
        auto& v = report.values;
        v["r1"] = c.circle1.radius, v["r2"] = c.circle2.radius;
        v["o1_z"] = c.o1.z(), v["o2_z"] = c.o2.z();
        v["c1_points"] = static_cast<double>(c.circle1.points), v["c1_kept"] = static_cast<double>(c.circle1.kept);
        v["c2_points"] = static_cast<double>(c.circle2.points), v["c2_kept"] = static_cast<double>(c.circle2.kept);
        v["c1_rms"] = c.circle1.rms, v["c2_rms"] = c.circle2.rms;
        v["apex_x"] = c.apex.x(), v["apex_y"] = c.apex.y(), v["apex_z"] = c.apex.z();
        v["datum_radius"] = c.datum_radius;
        v["soil_points"] = static_cast<double>(seg.soil.size());
        v["in_pot_plant_points"] = static_cast<double>(seg.in_pot_plant.size());
        report.notes.push_back(fmt::format(
            "{}: r1 = {:.4f} m at z = {:.4f} m ({} of {} points kept), r2 = {:.4f} m at z = {:.4f} m ({} of {}), "
            "apex z = {:.4f} m; {} soil and {} in-pot plant points",
            kId, c.circle1.radius, c.o1.z(), c.circle1.kept, c.circle1.points, c.circle2.radius, c.o2.z(),
            c.circle2.kept, c.circle2.points, c.apex.z(), seg.soil.size(), seg.in_pot_plant.size()));
      });
}

}  // namespace tb
