// Point-to-point ICP (Besl-McKay; Rusinkiewicz-Levoy's basic variant as in
// PCL's IterativeClosestPoint, corn-tof 2.1.4's "basic ICP"), shared by
// reg.icp and reg.turntable_axis: a target in a k-d tree (tb::PointIndex,
// leaf size 16) whose points may belong to groups a query excludes, and the
// iteration. Each iteration pairs every source point, moved by the current
// transform, with its nearest target point within max_correspondence (not in
// group `exclude`), and updates the transform by the least-squares rigid
// motion of the pairs (Umeyama, no scale). It stops when an update is below
// both epsilons, after max_iterations updates, or with fewer than
// kIcpMinCorrespondences pairs. The pairing runs in parallel (TBB);
// deterministic.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "methods/options.hpp"

namespace tb {

// Fewer pairs: ICP stops, not converged (three points fix a rigid motion).
inline constexpr std::size_t kIcpMinCorrespondences = 3;

// The options of one ICP, corn-tof 3.1's defaults. Stage options that run
// ICP derive from it (methods/stage/common/view_alignment.hpp).
struct IcpOptions {
  int max_iterations = 100;             // m (corn-tof 3.1)
  double rotation_epsilon_deg = 0.256;  // r: converged when an update turns less (corn-tof 3.1)
  double translation_epsilon = 0.0003;  // t, m: ... and moves less (corn-tof 3.1)
  double max_correspondence = 0.02;     // m, farther pairs are not matched (ours)
  [[nodiscard]] static const OptionTable<IcpOptions>& table();
};

// The rotation angle of `r`, deg, accurate near 0.
[[nodiscard]] double rotation_angle_deg(const Eigen::Matrix3d& r);

// A target of ICP: points in a k-d tree, each optionally in a group (a view)
// that a query can exclude. Immutable after construction; queries are
// thread safe.
class IcpTarget {
 public:
  // `groups` empty, or one group id per point.
  explicit IcpTarget(std::vector<Vec3> points, std::vector<int> groups = {});
  ~IcpTarget();
  IcpTarget(const IcpTarget&) = delete;
  IcpTarget& operator=(const IcpTarget&) = delete;

  [[nodiscard]] std::size_t size() const noexcept;
  [[nodiscard]] const std::vector<Vec3>& points() const noexcept;
  // Index of the nearest point closer than sqrt(max_sq) whose group is not
  // `exclude` (-1: exclude none), or -1 when there is none.
  [[nodiscard]] long nearest(const Vec3& q, double max_sq, int exclude = -1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct IcpResult {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // source -> target, the initial guess included
  int iterations = 0;               // updates made
  bool converged = false;           // the last update was below both epsilons
  std::size_t correspondences = 0;  // pairs in the last iteration
  double rms = 0.0;                 // m, RMS pair distance in the last iteration, before its update (lower is better)
};

// Throws tb::Error naming the value on options out of range.
[[nodiscard]] IcpResult icp_point_to_point(std::span<const Vec3> source, const IcpTarget& target,
                                           const IcpOptions& options = {},
                                           const Eigen::Isometry3d& initial = Eigen::Isometry3d::Identity(),
                                           int exclude = -1);

}  // namespace tb
