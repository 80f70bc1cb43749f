#include "methods/stage/seg/corn_leaf_cut.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "methods/common/raster.hpp"

namespace tb {
namespace {

constexpr const char* kId = "seg.corn_leaf_cut";

// The horizontal direction of widest extent, in 1-degree steps (2.3).
Vec3 widest_direction(std::span<const Vec3> plant) {
  double best = -1.0;
  Vec3 dir = Vec3::UnitX();
  for (int deg = 0; deg < 180; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    const Vec3 u(std::cos(a), std::sin(a), 0.0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : plant) {
      const double t = p.dot(u);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    if (hi - lo > best) best = hi - lo, dir = u;
  }
  return dir;
}

struct Concavity {
  cv::Point at;
  double angle;  // about the stem top, for the clockwise order
};

// Upward-facing points of concavity of the outer contour of `mask` (2.3.3).
std::vector<Concavity> upward_concavities(const cv::Mat& mask, cv::Point top, int min_depth) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Concavity> out;
  if (contours.empty()) return out;
  const auto& c = *std::max_element(contours.begin(), contours.end(),
                                    [](const auto& a, const auto& b) { return a.size() < b.size(); });
  if (c.size() < 4) return out;
  std::vector<int> hull;
  std::vector<cv::Vec4i> defects;
  try {
    cv::convexHull(c, hull, false, false);
    if (hull.size() < 3) return out;
    cv::convexityDefects(c, hull, defects);
  } catch (const cv::Exception&) {
    return out;  // a hull OpenCV calls non-monotonous: no concavities
  }
  for (const auto& d : defects) {
    if (d[3] / 256.0 < min_depth) continue;
    const cv::Point2d s = c[static_cast<std::size_t>(d[0])], e = c[static_cast<std::size_t>(d[1])];
    const cv::Point2d f = c[static_cast<std::size_t>(d[2])];
    const cv::Point2d se = e - s;
    const double len2 = se.dot(se);
    if (!(len2 > 0.0)) continue;
    const cv::Point2d foot = s + se * ((f - s).dot(se) / len2);
    if (!(foot.y - f.y > 0.0)) continue;  // the hull chord lies below: faces down (rows grow with z)
    out.push_back({c[static_cast<std::size_t>(d[2])], std::atan2(f.y - top.y, f.x - top.x)});
  }
  std::sort(out.begin(), out.end(), [](const Concavity& a, const Concavity& b) { return a.angle > b.angle; });
  return out;
}

// Splits `current` along the cut from concavity q toward the stem top (a
// line to `top` when q is above it, else a horizontal line to x = top.x):
// the labels of the two largest pieces (farther from `top` first), or
// nothing when the cut does not split it. `labels` receives the pieces.
std::optional<std::pair<int, int>> cut_at(const cv::Mat& current, cv::Point q, cv::Point top, const CornLeafCutOptions& o,
                                          cv::Mat& labels) {
  cv::Mat cut = current.clone();
  const cv::Point to = q.y >= top.y ? top : cv::Point(top.x, q.y);
  cv::line(cut, q, to, cv::Scalar(0), o.cut_thickness, cv::LINE_8);
  cv::Mat ps, pc;
  const int np = cv::connectedComponentsWithStats(cut, labels, ps, pc, 8, CV_32S);
  std::vector<int> pieces;
  for (int l = 1; l < np; ++l)
    if (ps.at<int>(l, cv::CC_STAT_AREA) >= o.min_component) pieces.push_back(l);
  if (pieces.size() < 2) return std::nullopt;
  std::sort(pieces.begin(), pieces.end(),
            [&](int a, int b) { return ps.at<int>(a, cv::CC_STAT_AREA) > ps.at<int>(b, cv::CC_STAT_AREA); });
  const auto dist = [&](int l) { return std::hypot(pc.at<double>(l, 0) - top.x, pc.at<double>(l, 1) - top.y); };
  return dist(pieces[0]) > dist(pieces[1]) ? std::pair{pieces[0], pieces[1]} : std::pair{pieces[1], pieces[0]};
}

}  // namespace

std::size_t corn_leaf_second_pass(std::span<const Vec3> plant, std::vector<std::size_t>& a, std::vector<std::size_t>& b,
                                  const Vec3& across, const Vec3& stem_top, const CornLeafCutOptions& o) {
  if (a.size() < 5) return 0;
  // PROJECTION TO YZ PLANE (the paper's y is vertical: the plane across the
  // widest direction), CLOSING with d.
  std::vector<Eigen::Vector2d> yz(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) yz[k] = Eigen::Vector2d(plant[a[k]].dot(across), plant[a[k]].z());
  RasterOptions ro{o.pixel, o.closing_radius + 2, o.max_image_pixels};
  Raster r = rasterise(yz, ro, kId);
  close_disk(r.image, o.closing_radius);
  const cv::Point top = r.pixel_of(Eigen::Vector2d(stem_top.dot(across), stem_top.z()));
  cv::Mat current = r.image.clone();
  std::vector<char> moved(a.size(), 0);
  std::size_t n_moved = 0;
  for (const auto& q : upward_concavities(current, top, o.min_defect_depth)) {
    cv::Mat labels;
    const auto split = cut_at(current, q.at, top, o, labels);
    if (!split) continue;
    // P_c: the piece nearer the stem top, deleted from P_a, added to P_b.
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (moved[k]) continue;
      const cv::Point px = r.pixel_of(yz[k]);
      if (labels.at<int>(px.y, px.x) == split->second) moved[k] = 1, ++n_moved;
    }
    current = (labels == split->first);
  }
  if (n_moved == 0) return 0;
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < a.size(); ++k) (moved[k] ? b : keep).push_back(a[k]);
  a.swap(keep);
  std::sort(b.begin(), b.end());
  return n_moved;
}

CornLeafCut corn_leaf_cut(std::span<const Vec3> plant, const CornLeafCutOptions& o, const SliceEllipseOptions& so) {
  CornLeafCutOptions::table().check(o);
  CornLeafCut out;
  out.stem_model = stem_slice_ellipse(plant, so);  // 2.2
  const SliceEllipseStem& sm = out.stem_model;
  const Line3& axis = sm.axis;
  const double t_bottom = axis.along(sm.bottom) - so.half_thickness, t_top = axis.along(sm.top) + so.half_thickness;

  // The stem points (ours: inside the scaled e3 about L).
  Ellipse2 section = sm.e3;
  section.centre = Eigen::Vector2d::Zero();
  section.major *= o.stem_margin;
  section.minor *= o.stem_margin;
  std::vector<char> is_stem(plant.size(), 0);
  for (std::size_t i = 0; i < plant.size(); ++i) {
    const double t = axis.along(plant[i]);
    if (t < t_bottom || t > t_top) continue;
    const Vec3 off = plant[i] - (axis.point + t * axis.direction);
    if (section.contains(off.head<2>())) {
      is_stem[i] = 1;
      out.stem.push_back(i);
    }
  }

  // 2.3.1: the side view (a = p . u, z) and the stem cylinder's box.
  const Vec3 u = widest_direction(plant);
  out.view_axis = u;
  std::vector<Eigen::Vector2d> side(plant.size());
  for (std::size_t i = 0; i < plant.size(); ++i) side[i] = Eigen::Vector2d(plant[i].dot(u), plant[i].z());
  RasterOptions ro{o.pixel, std::max(o.closing_radius, o.opening_radius) + 2, o.max_image_pixels};
  Raster r = rasterise(side, ro, kId);
  const double phi = sm.e3.angle - std::atan2(u.y(), u.x());
  const double half_u = std::hypot(0.5 * sm.e3.major * std::cos(phi), 0.5 * sm.e3.minor * std::sin(phi));
  const Vec3 b3 = axis.point + t_bottom * axis.direction, t3 = axis.point + t_top * axis.direction;
  const Eigen::Vector2d box_lo(std::min(b3.dot(u), t3.dot(u)) - half_u, std::min(b3.z(), t3.z()));
  const Eigen::Vector2d box_hi(std::max(b3.dot(u), t3.dot(u)) + half_u, std::max(b3.z(), t3.z()));
  const cv::Point plo = r.pixel_of(box_lo), phi_px = r.pixel_of(box_hi);
  const cv::Rect box = cv::Rect(cv::Point(plo.x, plo.y), cv::Point(phi_px.x + 1, phi_px.y + 1)) &
                       cv::Rect(0, 0, r.image.cols, r.image.rows);
  if (box.area() > 0) r.image(box).setTo(0);

  // 2.3.2: closing then opening, components.
  close_disk(r.image, o.closing_radius);
  open_disk(r.image, o.opening_radius);
  cv::Mat labels, stats, centroids;
  const int n_labels = cv::connectedComponentsWithStats(r.image, labels, stats, centroids, 8, CV_32S);
  std::vector<int> comps;
  for (int l = 1; l < n_labels; ++l)
    if (stats.at<int>(l, cv::CC_STAT_AREA) >= o.min_component) comps.push_back(l);
  out.components = comps.size();

  // Leaf ids per pixel (0 = none).
  cv::Mat leaf_of = cv::Mat::zeros(labels.size(), CV_32S);
  int next_id = 0;
  if (!comps.empty()) {
    // MINIMUM-Y ASCENDING SORT: the top-most component has the highest lowest pixel (rows grow with z).
    std::stable_sort(comps.begin(), comps.end(), [&](int a, int b) {
      return stats.at<int>(a, cv::CC_STAT_TOP) < stats.at<int>(b, cv::CC_STAT_TOP);
    });
    for (std::size_t k = 0; k + 1 < comps.size(); ++k) leaf_of.setTo(++next_id, labels == comps[k]);
    // Alg. 2 on the top-most component, in its bounding box.
    const int top_label = comps.back();
    const cv::Rect roi(stats.at<int>(top_label, cv::CC_STAT_LEFT), stats.at<int>(top_label, cv::CC_STAT_TOP),
                       stats.at<int>(top_label, cv::CC_STAT_WIDTH), stats.at<int>(top_label, cv::CC_STAT_HEIGHT));
    cv::Mat current = (labels(roi) == top_label);
    const cv::Point stem_top = r.pixel_of(Eigen::Vector2d(sm.top.dot(u), sm.top.z())) - roi.tl();
    const auto concavities = upward_concavities(current, stem_top, o.min_defect_depth);
    out.concavities = concavities.size();
    for (const auto& q : concavities) {
      cv::Mat pl;
      const auto split = cut_at(current, q.at, stem_top, o, pl);
      if (!split) continue;  // no split
      leaf_of(roi).setTo(++next_id, pl == split->first);  // the farther piece is a leaf
      current = (pl == split->second);                    // the nearer one is cut on
      ++out.cuts;
    }
    leaf_of(roi).setTo(++next_id, current);  // ours: the remainder is a leaf
  }

  // Reprojection to 3-D.
  std::vector<std::vector<std::size_t>> by_id(static_cast<std::size_t>(next_id) + 1);
  std::vector<std::size_t> loose;
  for (std::size_t i = 0; i < plant.size(); ++i) {
    if (is_stem[i]) continue;
    const cv::Point px = r.pixel_of(side[i]);
    const int id = leaf_of.at<int>(px.y, px.x);
    if (id > 0) by_id[static_cast<std::size_t>(id)].push_back(i);
    else loose.push_back(i);
  }
  const double reach = o.assign_distance / o.pixel;
  if (!loose.empty() && next_id > 0 && reach > 0.0) {
    // Nearest leaf pixel by a distance transform over the loose points' box.
    cv::Rect area = cv::boundingRect(std::vector<cv::Point>{r.pixel_of(side[loose.front()])});
    for (auto i : loose) area |= cv::Rect(r.pixel_of(side[i]), cv::Size(1, 1));
    const int grow = static_cast<int>(std::ceil(reach)) + 1;
    area = cv::Rect(area.x - grow, area.y - grow, area.width + 2 * grow, area.height + 2 * grow) &
           cv::Rect(0, 0, leaf_of.cols, leaf_of.rows);
    const cv::Mat ids = leaf_of(area);
    const cv::Mat free_px = (ids == 0);
    if (cv::countNonZero(free_px) < area.area()) {
      cv::Mat dist, nearest;
      cv::distanceTransform(free_px, dist, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
      std::vector<int> id_of_label(static_cast<std::size_t>(area.area()) + 1, 0);
      for (int y = 0; y < ids.rows; ++y)
        for (int x = 0; x < ids.cols; ++x)
          if (const int id = ids.at<int>(y, x); id > 0) id_of_label[static_cast<std::size_t>(nearest.at<int>(y, x))] = id;
      std::vector<std::size_t> still;
      for (auto i : loose) {
        const cv::Point px = r.pixel_of(side[i]) - area.tl();
        const int id = dist.at<float>(px.y, px.x) <= reach ? id_of_label[static_cast<std::size_t>(nearest.at<int>(px.y, px.x))] : 0;
        if (id > 0) by_id[static_cast<std::size_t>(id)].push_back(i);
        else still.push_back(i);
      }
      loose.swap(still);
    }
  }
  out.unassigned = loose.size();
  // Alg. 3: the two top-most leaves (the last two Alg. 2 gave: P_Nl and
  // P_Nl-1), each in turn as P_a, the other as P_b.
  if (o.second_pass && next_id >= 2) {
    auto& top_leaf = by_id[static_cast<std::size_t>(next_id)];
    auto& next_leaf = by_id[static_cast<std::size_t>(next_id) - 1];
    const Vec3 across = Vec3::UnitZ().cross(u).normalized();
    out.moved_points += corn_leaf_second_pass(plant, top_leaf, next_leaf, across, sm.top, o);
    out.moved_points += corn_leaf_second_pass(plant, next_leaf, top_leaf, across, sm.top, o);
  }
  for (auto& l : by_id)
    if (!l.empty()) {
      std::sort(l.begin(), l.end());
      out.leaves.push_back(std::move(l));
    }
  const auto lowest = [&](const std::vector<std::size_t>& l) {
    double z = std::numeric_limits<double>::infinity();
    for (auto i : l) z = std::min(z, plant[i].z());
    return z;
  };
  std::stable_sort(out.leaves.begin(), out.leaves.end(),
                   [&](const auto& a, const auto& b) { return lowest(a) < lowest(b); });
  return out;
}

const OptionTable<CornLeafCutOptions>& CornLeafCutOptions::table() {
  using O = CornLeafCutOptions;
  static const auto t = [] {
    const std::string paper = "corn-tof 3.3";
    return OptionTable<O>()
        .option("pixel", &O::pixel, Range::closed(1e-6, 0.1), "m", "t_q: pixel size of the side view", paper)
        .option("closing_radius", &O::closing_radius, Range::closed(0, 1000), "px", "d2: radius of the closing disk",
                paper)
        .option("opening_radius", &O::opening_radius, Range::closed(0, 1000), "px", "d3: radius of the opening disk",
                paper)
        .option("min_component", &O::min_component, Range::closed(1, 1e9), "px",
                "smaller components and cut pieces are noise", "ours: the t_c of corn-tof 2.2.3")
        .option("min_defect_depth", &O::min_defect_depth, Range::closed(0, 1e6), "px",
                "shallower convexity defects are not concavities", "ours: the closing radius")
        .option("cut_thickness", &O::cut_thickness, Range::closed(1, 100), "px", "width of the black cut lines",
                "ours: one pixel leaks across 8-connected diagonals")
        .option("stem_margin", &O::stem_margin, Range::closed(0, 100), "",
                "stem points: inside e3 scaled by this about the centre line", "ours")
        .option("assign_distance", &O::assign_distance, Range::closed(0, 10), "m",
                "points off every leaf pixel join the nearest within this", "ours")
        .flag("second_pass", &O::second_pass,
              "Alg. 3: move points between the two top-most leaves at concavities of their y-z projections",
              "corn-tof 2.3.3, Alg. 3")
        .option("max_image_pixels", &O::max_image_pixels, Range::closed(1e4, 1e10), "px", "largest side-view raster",
                "ours: a guard against a wrong unit");
  }();
  return t;
}

Stage seg_corn_leaf_cut_stage() {
  return make_stage<CornLeafCutOptions>(
      {.id = kId,
       .citation = {"corn-tof", "2.3-2.3.3, Alg. 2-3, 3.3"},
       .summary = "stem by slice ellipses; side view without the stem box, closed and opened; the top clump cut at "
                  "upward concavities toward the stem top; the two top leaves mended in the y-z view (parts "
                  "leaf_001.., stem)"},
      [](Sample& sample, const CornLeafCutOptions& o, StageReport& report) {
        if ((sample.frame.up - Vec3::UnitZ()).norm() > 1e-9)
          fail(fmt::format("needs z up; the sample's up is ({}, {}, {})", sample.frame.up.x(), sample.frame.up.y(),
                           sample.frame.up.z()));
        if (sample.cloud.size() < 5) fail(fmt::format("need at least 5 plant points, got {}", sample.cloud.size()));
        const CornLeafCut cut = corn_leaf_cut(sample.cloud.points, o);
        clear_leaf_parts(sample);
        sample.parts[kPartStem] = sample.cloud.subset(cut.stem);
        PointCloud centre_line;
        centre_line.points = cut.stem_model.centres;
        sample.parts[kPartStemAxis] = std::move(centre_line);
        for (std::size_t k = 0; k < cut.leaves.size(); ++k)
          sample.parts[leaf_part_name(static_cast<int>(k) + 1)] = sample.cloud.subset(cut.leaves[k]);
        auto& v = report.values;
        v["leaves"] = static_cast<double>(cut.leaves.size());
        v["stem_points"] = static_cast<double>(cut.stem.size());
        v["unassigned_points"] = static_cast<double>(cut.unassigned);
        v["components"] = static_cast<double>(cut.components);
        v["concavities"] = static_cast<double>(cut.concavities);
        v["cuts"] = static_cast<double>(cut.cuts);
        v["second_pass_moved_points"] = static_cast<double>(cut.moved_points);
        v["stem_top_z"] = cut.stem_model.top.z();
        report.notes.push_back(fmt::format(
            "{}: {} leaves ({} components, {} cuts at {} upward concavities, {} points moved by the second pass), {} "
            "stem points, {} unassigned; stem top z = {:.4f} m",
            kId, cut.leaves.size(), cut.components, cut.cuts, cut.concavities, cut.moved_points, cut.stem.size(),
            cut.unassigned, cut.stem_model.top.z()));
      });
}

}  // namespace tb
