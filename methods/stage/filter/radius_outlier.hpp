// filter.radius_outlier (mvs-ornamentals II-D, ref. 45; eggplant-lw 2.1,
// ref. 43: PCL's RadiusOutlierRemoval). Keeps a point when at least
// min_neighbours other points lie within radius (closed: distance <=
// radius, as PCL's dense path compares the (min_neighbours + 1)-th nearest
// distance, the point itself first). Ours (neither paper prints them):
// radius 0.005 m, min_neighbours 5. On a surface sampled at spacing s a disk
// of radius r holds about pi r^2 / s^2 points: 20 at mvs-ornamentals'
// Maranta (s = 2 mm), 300 at its Dieffenbachia (0.5 mm), 8-20 at Kinect
// spacings of 2-3 mm; a leaf edge keeps half of that; 5 removes isolated
// points and clumps of up to 5 while keeping edges at the coarsest of those
// spacings. Removed -> parts["outliers"].
//
// Ours: a k-d tree over a Morton-ordered copy (MortonPointIndex), queries in
// parallel (TBB). Throws tb::Error naming the value on options out of range,
// an empty cloud or non-finite points. Deterministic whatever the thread
// count. O(n log n + n m) for m = min_neighbours.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/filter_split.hpp"

namespace tb {

struct RadiusOutlierOptions {
  double radius = 0.005;   // m
  int min_neighbours = 5;  // other points within radius needed to stay
  [[nodiscard]] static const OptionTable<RadiusOutlierOptions>& table();
};

// Kept: at least min_neighbours other points within `radius` (closed).
[[nodiscard]] FilterSplit radius_outlier(std::span<const Vec3> points, double radius, int min_neighbours);
[[nodiscard]] std::vector<std::size_t> radius_outlier_keep(std::span<const Vec3> points, double radius,
                                                           int min_neighbours);

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage filter_radius_outlier_stage();

}  // namespace tb
