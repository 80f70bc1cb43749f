#include "methods/common/ellipse.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "core/organ.hpp"
#include "methods/common/pca.hpp"
#include "methods/stage.hpp"

namespace tb {

double Ellipse2::area() const noexcept { return std::numbers::pi * 0.25 * major * minor; }

bool Ellipse2::contains(const Eigen::Vector2d& p) const noexcept {
  const Eigen::Vector2d d = p - centre;
  const double c = std::cos(angle), s = std::sin(angle);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  const double a = 0.5 * major, b = 0.5 * minor;
  if (!(a > 0.0) || !(b > 0.0)) return false;
  return (u * u) / (a * a) + (v * v) / (b * b) <= 1.0;
}

std::vector<Eigen::Vector2d> Ellipse2::boundary(int count) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  const double c = std::cos(angle), s = std::sin(angle);
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * std::numbers::pi * k / count;
    const double u = 0.5 * major * std::cos(t), v = 0.5 * minor * std::sin(t);
    out.emplace_back(centre.x() + c * u - s * v, centre.y() + s * u + c * v);
  }
  return out;
}

namespace {
// Axis-aligned bounding box of an ellipse.
void ellipse_box(const Ellipse2& e, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const double a = 0.5 * e.major, b = 0.5 * e.minor, c = std::cos(e.angle), s = std::sin(e.angle);
  const Eigen::Vector2d half(std::sqrt(a * a * c * c + b * b * s * s), std::sqrt(a * a * s * s + b * b * c * c));
  lo = e.centre - half;
  hi = e.centre + half;
}
}  // namespace

double ellipse_intersection_area(const Ellipse2& a, const Ellipse2& b, int grid) {
  Eigen::Vector2d alo, ahi, blo, bhi;
  ellipse_box(a, alo, ahi);
  ellipse_box(b, blo, bhi);
  const Eigen::Vector2d lo = alo.cwiseMax(blo), hi = ahi.cwiseMin(bhi);
  if (!(lo.x() < hi.x()) || !(lo.y() < hi.y())) return 0.0;
  if (!(a.major > 0.0 && a.minor > 0.0 && b.major > 0.0 && b.minor > 0.0)) return 0.0;
  // Each ellipse as the quadratic form q(p) = (p - c)^T M (p - c) <= 1.
  const auto form = [](const Ellipse2& e) {
    const double c = std::cos(e.angle), s = std::sin(e.angle);
    const double ia = 4.0 / (e.major * e.major), ib = 4.0 / (e.minor * e.minor);
    return Eigen::Vector3d(ia * c * c + ib * s * s, (ia - ib) * c * s, ia * s * s + ib * c * c);
  };
  const Eigen::Vector3d ma = form(a), mb = form(b);
  const double dx = (hi.x() - lo.x()) / grid, dy = (hi.y() - lo.y()) / grid;
  std::size_t inside = 0;
  for (int i = 0; i < grid; ++i) {
    const double x = lo.x() + (i + 0.5) * dx, ua = x - a.centre.x(), ub = x - b.centre.x();
    for (int j = 0; j < grid; ++j) {
      const double y = lo.y() + (j + 0.5) * dy, va = y - a.centre.y(), vb = y - b.centre.y();
      inside += (ma[0] * ua * ua + 2 * ma[1] * ua * va + ma[2] * va * va <= 1.0) &&
                (mb[0] * ub * ub + 2 * mb[1] * ub * vb + mb[2] * vb * vb <= 1.0);
    }
  }
  return static_cast<double>(inside) * dx * dy;
}

double Line3::distance(const Vec3& p) const noexcept {
  const Vec3 d = p - point;
  return (d - d.dot(direction) * direction).norm();
}

Line3 pca_line(std::span<const Vec3> points, const Vec3& up, const std::string& method) {
  const PcaFrame f = pca_frame(points, method, false);
  Line3 l;
  l.point = f.centroid;
  l.direction = f.axis(0).normalized();
  if (l.direction.dot(up) < 0.0) l.direction = -l.direction;
  return l;
}

Line3 stem_axis_near_leaf(std::span<const Vec3> stem, std::span<const Vec3> leaf, double window, const Vec3& up,
                          const std::string& method) {
  if (stem.size() < 3) fail(fmt::format("{}: {} stem points, the stem axis needs 3", method, stem.size()));
  const Line3 all = pca_line(stem, up, method);
  if (!(window > 0.0) || leaf.empty()) return all;
  const Vec3* junction = &leaf.front();
  double best = all.distance(leaf.front());
  for (const auto& p : leaf)
    if (const double d = all.distance(p); d < best) best = d, junction = &p;
  const double t0 = all.along(*junction);
  std::vector<Vec3> near;
  for (const auto& p : stem)
    if (std::abs(all.along(p) - t0) <= window) near.push_back(p);
  if (near.size() < 10) return all;
  return pca_line(near, up, method);
}

Line3 leaf_stem_axis(const Sample& leaf, bool centre_line, double window, const std::string& method,
                     std::string* source) {
  if (const auto it = leaf.parts.find(kPartStemAxis); centre_line && it != leaf.parts.end() && it->second.size() >= 2) {
    const auto& c = it->second.points;
    bool distinct = false;
    for (const auto& p : c) distinct = distinct || (p - c.front()).norm() > 0.0;
    if (distinct) {
      if (source) *source = fmt::format("the stem centre line L through {} slice-ellipse centres", c.size());
      if (c.size() >= 3) return pca_line(c, leaf.frame.up, method);
      Line3 l{c.front(), (c.back() - c.front()).normalized()};
      if (l.direction.dot(leaf.frame.up) < 0) l.direction = -l.direction;
      return l;
    }
  }
  const auto it = leaf.parts.find(kPartStem);
  if (it == leaf.parts.end() || it->second.empty())
    fail(fmt::format("{}: the leaf sample has no '{}' or '{}' part (its plant's stem centre line or stem points, which "
                     "the pipeline supplies): no stem axis",
                     method, kPartStemAxis, kPartStem));
  if (source) *source = fmt::format("the PCA line of {} stem points near the junction", it->second.size());
  return stem_axis_near_leaf(it->second.points, leaf.cloud.points, window, leaf.frame.up, method);
}

double line_angle_deg(const Vec3& a, const Vec3& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / std::numbers::pi;
}

PlantOrgans plant_organs(const Sample& sample, bool use_labels, const std::string& method) {
  PlantOrgans o;
  for (const auto& [name, cloud] : sample.parts)
    if (is_leaf_part(name)) o.leaves.push_back(cloud);  // std::map: name order
  if (const auto it = sample.parts.find(kPartStem); it != sample.parts.end()) o.stem = it->second;
  if (!o.leaves.empty()) return o;
  if (!use_labels)
    fail(fmt::format("{}: the sample has no leaf parts (leaf_001, ...): run a leaf segmentation stage first "
                     "(seg.corn_leaf_cut), or set use_labels=true to take the true organ labels",
                     method));
  if (!sample.cloud.has_labels())
    fail(fmt::format("{}: use_labels=true but the sample has neither leaf parts nor point labels", method));
  std::map<int, std::vector<std::size_t>> by_leaf;
  std::vector<std::size_t> stem;
  for (std::size_t i = 0; i < sample.cloud.size(); ++i) {
    const int l = sample.cloud.labels[i];
    if (organ::is_leaf(l)) by_leaf[l].push_back(i);
    if (l == organ::stem) stem.push_back(i);
  }
  if (by_leaf.empty()) fail(fmt::format("{}: use_labels=true but no point carries a leaf label", method));
  for (const auto& [label, idx] : by_leaf) o.leaves.push_back(sample.cloud.subset(idx));
  if (o.stem.empty()) o.stem = sample.cloud.subset(stem);
  o.from_labels = true;
  return o;
}

}  // namespace tb
