#include "methods/common/key_points.hpp"

#include <limits>

namespace tb {

const OptionTable<KeyPointOptions>& KeyPointOptions::table() {
  static const auto t = OptionTable<KeyPointOptions>().flag(
      "use_sample_key_points", &KeyPointOptions::use_sample_key_points,
      "take the key points from the sample where it has them, else the automatic PCA-box rule",
      "eggplant-lw 2.2 (p_lstart picked by hand)");
  return t;
}

std::string LeafKeyPoints::note() const {
  if (length_from_sample && width_from_sample) return "key points: from the sample";
  if (!length_from_sample && !width_from_sample) return "key points: automatic (PCA box extremes, eggplant-lw 2.2)";
  return std::string("key points: length ") + (length_from_sample ? "from the sample" : "automatic") + ", width " +
         (width_from_sample ? "from the sample" : "automatic");
}

LeafKeyPoints leaf_key_points(const Sample& sample, const PcaFrame& frame, bool use_sample_key_points) {
  const auto& pts = sample.cloud.points;
  // Extremes along u and v in the PCA frame.
  std::size_t umin = 0, umax = 0, vmin = 0, vmax = 0;
  double lo_u = std::numeric_limits<double>::infinity(), hi_u = -lo_u, lo_v = lo_u, hi_v = -lo_u;
  const Vec3 u = frame.axis(0), v = frame.axis(1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 d = pts[i] - frame.centroid;
    const double a = d.dot(u), b = d.dot(v);
    if (a < lo_u) lo_u = a, umin = i;
    if (a > hi_u) hi_u = a, umax = i;
    if (b < lo_v) lo_v = b, vmin = i;
    if (b > hi_v) hi_v = b, vmax = i;
  }
  LeafKeyPoints k;
  const auto& kp = sample.key_points;
  if (use_sample_key_points && kp.base && kp.tip) {
    k.length_start = *kp.base;
    k.length_end = *kp.tip;
    k.length_from_sample = true;
  } else {
    k.length_start = pts[umin];
    k.length_end = pts[umax];
  }
  if (use_sample_key_points && kp.width_left && kp.width_right) {
    k.width_start = *kp.width_left;
    k.width_end = *kp.width_right;
    k.width_from_sample = true;
  } else {
    k.width_start = pts[vmin];
    k.width_end = pts[vmax];
  }
  return k;
}

std::size_t nearest_point(std::span<const Vec3> points, const Vec3& p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

}  // namespace tb
