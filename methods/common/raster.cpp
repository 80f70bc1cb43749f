#include "methods/common/raster.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <unordered_map>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace tb {

cv::Point Raster::pixel_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin.x()) / pixel)),
          static_cast<int>(std::floor((p.y() - origin.y()) / pixel))};
}

Raster rasterise(std::span<const Eigen::Vector2d> points, const RasterOptions& o, const char* method) {
  Raster r;
  r.pixel = o.pixel;
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double w = std::floor((hi.x() - lo.x()) / o.pixel) + 1 + 2.0 * o.margin;
  const double h = std::floor((hi.y() - lo.y()) / o.pixel) + 1 + 2.0 * o.margin;
  if (!(w * h <= o.max_pixels) || w > 2e9 || h > 2e9)
    fail(fmt::format("{}: a {:.0f} x {:.0f} px raster ({:.3g} x {:.3g} m at {} m per pixel) exceeds max_image_pixels "
                     "= {:.3g}",
                     method, w, h, hi.x() - lo.x(), hi.y() - lo.y(), o.pixel, o.max_pixels));
  r.origin = lo - o.margin * o.pixel * Eigen::Vector2d::Ones();
  r.image = cv::Mat::zeros(static_cast<int>(h), static_cast<int>(w), CV_8U);
  for (const auto& p : points) {
    const cv::Point q = r.pixel_of(p);
    r.image.at<std::uint8_t>(std::clamp(q.y, 0, r.image.rows - 1), std::clamp(q.x, 0, r.image.cols - 1)) = 255;
  }
  return r;
}

std::vector<std::vector<Eigen::Vector2d>> separated_groups(std::span<const Eigen::Vector2d> points, double gap) {
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const auto key = [](std::int64_t i, std::int64_t j) {
    return (static_cast<std::uint64_t>(i + (1ll << 31)) << 32) | static_cast<std::uint64_t>(j + (1ll << 31));
  };
  std::vector<std::pair<std::int64_t, std::int64_t>> cell_of(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto i = static_cast<std::int64_t>(std::floor(points[p].x() / gap));
    const auto j = static_cast<std::int64_t>(std::floor(points[p].y() / gap));
    cell_of[p] = {i, j};
    cells[key(i, j)].push_back(static_cast<std::uint32_t>(p));
  }
  // Union-find over cells.
  std::unordered_map<std::uint64_t, std::uint64_t> parent;
  for (const auto& [k, v] : cells) parent[k] = k;
  const auto find = [&](std::uint64_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (const auto& [k, v] : cells) {
    const auto [i, j] = cell_of[v.front()];
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const auto nk = key(i + di, j + dj);
        if (nk == k || !cells.count(nk)) continue;
        const auto a = find(k), b = find(nk);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
  }
  // Groups in order of their first point, so the result does not depend on hashing.
  std::unordered_map<std::uint64_t, std::size_t> group;
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto root = find(key(cell_of[p].first, cell_of[p].second));
    auto [it, fresh] = group.try_emplace(root, out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(points[p]);
  }
  return out;
}

namespace {
cv::Mat disk(int radius) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)); }
}  // namespace

void close_disk(cv::Mat& image, int radius) {
  if (radius > 0) cv::morphologyEx(image, image, cv::MORPH_CLOSE, disk(radius));
}

void open_disk(cv::Mat& image, int radius) {
  if (radius > 0) cv::morphologyEx(image, image, cv::MORPH_OPEN, disk(radius));
}

std::vector<std::vector<cv::Point>> component_contours(const cv::Mat& image, int min_pixels) {
  cv::Mat labels, stats, centroids;
  cv::connectedComponentsWithStats(image, labels, stats, centroids, 8, CV_32S);
  std::vector<std::vector<cv::Point>> contours, out;
  std::vector<cv::Vec4i> hierarchy;
  cv::Mat work = image.clone();
  cv::findContours(work, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] != -1 || contours[i].empty()) continue;  // a hole
    const cv::Point p = contours[i].front();
    const int label = labels.at<int>(p.y, p.x);
    if (label > 0 && stats.at<int>(label, cv::CC_STAT_AREA) >= min_pixels) out.push_back(std::move(contours[i]));
  }
  return out;
}

namespace {
Ellipse2 from_rotated_rect(const cv::RotatedRect& rr, const Eigen::Vector2d& centre, double scale) {
  Ellipse2 e;
  e.centre = centre;
  double w = rr.size.width, h = rr.size.height, a = rr.angle * std::numbers::pi / 180.0;
  if (h > w) {
    std::swap(w, h);
    a += 0.5 * std::numbers::pi;
  }
  e.major = w * scale;
  e.minor = h * scale;
  e.angle = std::remainder(a, std::numbers::pi);
  return e;
}
}  // namespace

Ellipse2 fit_ellipse_px(const std::vector<cv::Point>& contour, const Raster& raster) {
  const cv::RotatedRect rr = cv::fitEllipse(contour);
  return from_rotated_rect(rr, raster.centre_of(rr.center.x, rr.center.y), raster.pixel);
}

Ellipse2 fit_ellipse_points(std::span<const Eigen::Vector2d> points, double scale) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  std::vector<cv::Point2f> q;
  q.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2d d = (p - mean) / scale;
    q.emplace_back(static_cast<float>(d.x()), static_cast<float>(d.y()));
  }
  const cv::RotatedRect rr = cv::fitEllipse(q);
  return from_rotated_rect(rr, mean + scale * Eigen::Vector2d(rr.center.x, rr.center.y), scale);
}

}  // namespace tb
