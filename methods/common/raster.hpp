// Binary rasters of projected points and what corn-tof does with them
// (2.2.2-2.2.4, 2.3.1-2.3.3; OpenCV, as the paper's Table A.4): rasterising
// at its pixel size, morphology with disks, outer contours of components,
// and OpenCV's fitted ellipses converted back to metres. Included by .cpp
// files only (stem.slice_ellipse, seg.corn_leaf_cut), so that OpenCV stays
// out of widely included headers.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "methods/common/ellipse.hpp"

namespace tb {

struct RasterOptions {
  double pixel = 0.0001;          // m
  int margin = 22;                // px of empty border around the points' box
  double max_pixels = 2e8;        // refuse larger images
};

// A binary image (CV_8U, 0 or 255) of 2-D points: pixel (col, row) covers
// [x0 + col t, x0 + (col + 1) t) x [y0 + row t, ...): rows run along +y, so
// angles in the image are angles in the plane.
struct Raster {
  cv::Mat image;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // x0, y0, m
  double pixel = 0.0001;                               // t, m
  [[nodiscard]] cv::Point pixel_of(const Eigen::Vector2d& p) const;
  [[nodiscard]] Eigen::Vector2d centre_of(double col, double row) const {
    return origin + pixel * Eigen::Vector2d(col + 0.5, row + 0.5);
  }
};

// Throws tb::Error naming `method` when the image would exceed max_pixels.
[[nodiscard]] Raster rasterise(std::span<const Eigen::Vector2d> points, const RasterOptions& options,
                               const char* method);
// Splits points into groups no two of which come closer than `gap` (m):
// morphology with a disk of radius r px cannot join sets more than 2 r + 1
// px apart, so each group can be rasterised on its own small image with the
// same result as one image of all (grid cells of size `gap`, neighbouring
// cells joined; groups may be larger than necessary, never split wrongly).
[[nodiscard]] std::vector<std::vector<Eigen::Vector2d>> separated_groups(std::span<const Eigen::Vector2d> points,
                                                                         double gap);
// Morphological closing / opening with a disk of `radius` px (nothing at 0).
void close_disk(cv::Mat& image, int radius);
void open_disk(cv::Mat& image, int radius);
// Outer contours of the 8-connected components of at least `min_pixels`
// pixels (components inside another's hole included).
[[nodiscard]] std::vector<std::vector<cv::Point>> component_contours(const cv::Mat& image, int min_pixels);
// OpenCV's least-squares ellipse of a contour, in metres.
[[nodiscard]] Ellipse2 fit_ellipse_px(const std::vector<cv::Point>& contour, const Raster& raster);
// OpenCV's least-squares ellipse of points given in metres (scaled by
// 1 / `scale` about their mean for conditioning).
[[nodiscard]] Ellipse2 fit_ellipse_points(std::span<const Eigen::Vector2d> points, double scale);

}  // namespace tb
