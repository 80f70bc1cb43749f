#include "methods/stem/slice_ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "methods/common/raster.hpp"
#include "methods/common/vertical.hpp"

namespace tb {
namespace {

constexpr const char* kId = "stem.slice_ellipse";
constexpr int kSamplePoints = 180;  // SAMPLE(e), ours
constexpr int kOverlapGrid = 64;

bool overlapping(const Ellipse2& a, const Ellipse2& b, double tk) {
  const double aa = a.area(), ab = b.area();
  if (std::min(aa, ab) < tk * std::max(aa, ab)) return false;  // |A n B| <= min(|A|, |B|)
  const double i = ellipse_intersection_area(a, b, kOverlapGrid);
  return i >= tk * aa && i >= tk * ab;
}

}  // namespace

const OptionTable<SliceEllipseOptions>& SliceEllipseOptions::table() {
  using O = SliceEllipseOptions;
  const std::string paper = "corn-tof 3.2";
  static const auto t =
      OptionTable<O>()
          .option("slices", &O::slices, Range::closed(1, 10000), "count", "N_s: horizontal slices of the plant", paper)
          .option("half_thickness", &O::half_thickness, Range::open_closed(0.0, 1.0), "m",
                  "r: half the slice thickness", paper)
          .option("pixel", &O::pixel, Range::closed(1e-6, 0.1), "m", "t_q: raster pixel size", paper)
          .option("closing_radius", &O::closing_radius, Range::closed(0, 1000), "px", "d1: radius of the closing disk",
                  paper)
          .option("min_component", &O::min_component, Range::closed(1, 1e9), "px",
                  "t_c: smallest connected component (pixels after closing) whose contour gets an ellipse", paper)
          .option("link_overlap", &O::link_overlap, Range::open_closed(0.0, 1.0), "",
                  "t_k: both |A n B| / |A| and |A n B| / |B| at least this to link", paper)
          .option("large_area", &O::large_area, Range::open_closed(0.0, 1e6), "",
                  "t_m: an ellipse this many times e3's area marks the leaves above the stem top", paper + ", Alg. 1")
          .option("small_area", &O::small_area, Range::open_closed(0.0, 1e6), "",
                  "t_n: below the large one, the first ellipse at most this many times e3's area is the stem top; at "
                  "most t_m",
                  paper + ", Alg. 1")
          .option("bottom_area_ratio", &O::bottom_area_ratio, Range::closed(0.0, 1e6), "",
                  "e1, e2: the bottom-most linked ellipses of at most this many times the median linked area; 0 = the "
                  "paper's two bottom-most",
                  "ours: leaf bases beside the stem base inflate the bottom ellipses (corn-tof 3.6, plant #4)")
          .option("max_image_pixels", &O::max_image_pixels, Range::closed(1e4, 1e10), "px",
                  "largest slice raster allowed", "ours: a guard against a wrong unit or a huge scene");
  return t;
}

SliceEllipseStem stem_slice_ellipse(std::span<const Vec3> plant, const SliceEllipseOptions& o) {
  SliceEllipseOptions::table().check(o);
  if (!(o.small_area <= o.large_area))
    fail(fmt::format("need 0 < small_area (t_n) <= large_area (t_m), got t_n = {}, t_m = {}", o.small_area,
                     o.large_area));
  if (plant.size() < 5) fail(fmt::format("need at least 5 plant points, got {}", plant.size()));
  SliceEllipseStem out;
  out.z_min = std::numeric_limits<double>::infinity();
  out.z_max = -out.z_min;
  for (const auto& p : plant) {
    if (!p.allFinite()) fail("a plant point is not finite");
    out.z_min = std::min(out.z_min, p.z());
    out.z_max = std::max(out.z_max, p.z());
  }
  const double step = (out.z_max - out.z_min) / o.slices;
  RasterOptions ro{o.pixel, o.closing_radius + 2, o.max_image_pixels};
  std::vector<Eigen::Vector2d> xy;
  for (int s = 0; s < o.slices; ++s) {
    const double zc = out.z_min + step * s;  // corn-tof 2.2.1
    xy.clear();
    for (const auto& p : plant)
      if (std::abs(p.z() - zc) <= o.half_thickness) xy.emplace_back(p.x(), p.y());
    if (xy.empty()) continue;
    // Well-separated groups (leaf crossings far from the stem) on their own
    // small rasters: the same components as one raster of the slice.
    for (const auto& group : separated_groups(xy, (2.0 * o.closing_radius + 3.0) * o.pixel)) {
      Raster r = rasterise(group, ro, kId);
      close_disk(r.image, o.closing_radius);  // 2.2.2
      for (const auto& c : component_contours(r.image, o.min_component)) {  // 2.2.3
        if (c.size() < 5) continue;
        out.all.push_back({s, zc, fit_ellipse_px(c, r)});  // 2.2.4
      }
    }
  }
  if (out.all.empty())
    fail(fmt::format("no slice has a component of at least {} px (t_c) after closing: too few points for a {} m "
                     "pixel?",
                     o.min_component, o.pixel));

  // 2.2.5: the largest set of ellipses overlapping one ellipse.
  const std::size_t n = out.all.size();
  std::vector<std::vector<std::size_t>> sets(n);
  for (std::size_t i = 0; i < n; ++i) sets[i].push_back(i);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (out.all[i].slice != out.all[j].slice && overlapping(out.all[i].ellipse, out.all[j].ellipse, o.link_overlap)) {
        sets[i].push_back(j);
        sets[j].push_back(i);
      }
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (sets[i].size() > sets[best].size()) best = i;
  std::vector<std::size_t> link = sets[best];
  std::sort(link.begin(), link.end());  // `all` is in slice order, so this sorts by slice
  for (auto i : link) out.linkage.push_back(out.all[i]);

  // 2.2.6: e3 from samples of the two bottom-most ellipses.
  std::vector<std::size_t> bottom;
  if (o.bottom_area_ratio > 0.0) {
    std::vector<double> areas;
    for (const auto& e : out.linkage) areas.push_back(e.ellipse.area());
    std::nth_element(areas.begin(), areas.begin() + static_cast<std::ptrdiff_t>(areas.size() / 2), areas.end());
    const double limit = o.bottom_area_ratio * areas[areas.size() / 2];
    for (std::size_t i = 0; i < out.linkage.size() && bottom.size() < 2; ++i)
      if (out.linkage[i].ellipse.area() <= limit) bottom.push_back(i);
  } else {
    for (std::size_t i = 0; i < std::min<std::size_t>(2, out.linkage.size()); ++i) bottom.push_back(i);
  }
  out.e1 = bottom.front();
  if (bottom.size() == 1) {
    out.e3 = out.linkage[bottom[0]].ellipse;
  } else {
    std::vector<Eigen::Vector2d> samples = out.linkage[bottom[0]].ellipse.boundary(kSamplePoints);
    const auto more = out.linkage[bottom[1]].ellipse.boundary(kSamplePoints);
    samples.insert(samples.end(), more.begin(), more.end());
    out.e3 = fit_ellipse_points(samples, o.pixel);
  }

  // Alg. 1: VERTICAL-STEM-CENTER.
  const double a3 = out.e3.area();
  const std::size_t m = out.linkage.size();
  out.stop = m - 1;  // ours: no merged leaves above, the stem runs through E2
  for (std::size_t i = m; i-- > 0;) {
    if (out.linkage[i].ellipse.area() >= a3 * o.large_area) {
      out.stop = std::min<std::size_t>(1, m - 1);  // ours: no small ellipse below (cannot happen when e1 ~ e3)
      for (std::size_t j = i + 1; j-- > 0;)
        if (out.linkage[j].ellipse.area() <= a3 * o.small_area) {
          out.stop = j;
          break;
        }
      break;
    }
  }
  std::vector<Vec3> centres;
  for (std::size_t i = 0; i <= out.stop; ++i) {  // ours: from e1 (index 0 unless bottom_area_ratio skipped some)
    if (i < out.e1 && out.stop >= out.e1) continue;
    const auto& e = out.linkage[i];
    centres.emplace_back(e.ellipse.centre.x(), e.ellipse.centre.y(), e.z);
  }
  out.centres = centres;
  out.bottom = centres.front();
  out.top = centres.back();
  out.axis.point = centres.front();
  out.axis.direction = Vec3::UnitZ();
  bool distinct = false;
  for (const auto& c : centres) distinct = distinct || (c - centres.front()).norm() > 0.0;
  if (centres.size() >= 3 && distinct) {
    out.axis = pca_line(centres, Vec3::UnitZ(), kId);
  } else if (centres.size() == 2 && distinct) {
    out.axis.direction = (centres[1] - centres[0]).normalized();
    if (out.axis.direction.z() < 0) out.axis.direction = -out.axis.direction;
  }
  return out;
}

Method stem_slice_ellipse_method() {
  return make_method<SliceEllipseOptions>(
      {.id = kId,
       .level = Level::Plant,
       .traits = {Trait::StemMajorAxis, Trait::StemMinorAxis},
       .citation = {"corn-tof", "2.2, Alg. 1, 2.4.1"},
       .summary = "horizontal slices rasterised, closed, contoured and ellipse-fitted; overlapping ellipses linked; e3 "
                  "from the two bottom ones gives the stem axes"},
      [](const Sample& sample, const SliceEllipseOptions& o) {
        require_z_up(sample.frame, "z up");
        const SliceEllipseStem r = stem_slice_ellipse(sample.cloud.points, o);
        Measurement out;
        out.values[Trait::StemMajorAxis] = r.e3.major;
        out.values[Trait::StemMinorAxis] = r.e3.minor;
        out.details["ellipses"] = static_cast<double>(r.all.size());
        out.details["linkage_ellipses"] = static_cast<double>(r.linkage.size());
        out.details["stem_top_z_m"] = r.top.z();
        out.details["stop"] = static_cast<double>(r.stop + 1);  // Alg. 1's e_stop, 1-based in E2
        return out;
      });
}

}  // namespace tb
