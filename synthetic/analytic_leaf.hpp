// Analytic leaves whose traits are known in closed form: an elliptic blade,
// flat or bent developably along its midrib onto a circular arc, tilted and
// turned, sampled uniformly by area, with optional Gaussian noise along the
// surface normal. These are the exact test cases of every leaf method and
// the built-in data of `traitbench run`; the parametric leaf and plant models
// with simulated sensors are the synthetic-data issue's.
//
// Truth (exact, from the model, never from the points):
//   leaf_length      2a (the midrib keeps its length under bending)
//   leaf_width       2b
//   leaf_area        pi a b (bending is an isometry)
//   leaf_perimeter   4 a E(e), E the complete elliptic integral of the
//                    second kind, e² = 1 - b²/a²
//   leaf_inclination the tilt: the area-weighted mean normal of a blade bent
//                    symmetrically about its centre is the normal at its
//                    centre, turned by the tilt
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/sample.hpp"

namespace tb {

struct EllipseLeafSpec {
  double semi_length = 0.06;  // a, m (half the midrib length)
  double semi_width = 0.03;   // b, m, b <= a
  // Radius of the arc the midrib is bent onto, m; infinity = flat. The arc
  // must not close on itself: a / R <= pi / 2.
  double bend_radius = std::numeric_limits<double>::infinity();
  double inclination_deg = 0.0;  // tilt of the blade about its width axis, 0-90
  double azimuth_deg = 0.0;      // turn about the zenith after tilting
  Vec3 centre = Vec3::Zero();    // where the blade's centre ends up, m
  std::size_t points = 4000;     // uniform by area
  double noise_sd = 0.0;         // m, Gaussian, along the surface normal
  std::uint64_t seed = 1;
};

// Throws tb::Error (Usage) on a spec outside the ranges above.
[[nodiscard]] Sample make_ellipse_leaf(const EllipseLeafSpec& spec, const std::string& id);

// The exact perimeter of an ellipse with semi-axes a >= b.
[[nodiscard]] double ellipse_perimeter(double a, double b);

// The built-in leaf set that `traitbench run` uses without a dataset:
// elliptic blades of eggplant leaf size (length 8-20 cm, length/width
// 1.3-2.0: our choice, eggplant-lw prints no sizes), half flat and half bent
// (a/R up to 0.6), inclinations 0-60 degrees, 0.5 mm noise on a third of
// them. Group "flat" or "bent". Key points are picked on the cloud (the
// points nearest the true ones), as an operator would. Deterministic in the
// seed.
[[nodiscard]] std::vector<Sample> builtin_leaf_set(std::uint64_t seed = 1, std::size_t count = 24);

}  // namespace tb
