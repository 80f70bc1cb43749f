// reg.turntable: multi-view registration of turntable scans by the rig's
// poses (methods.md, "Stages": multi-view registration, turntable angle
// about a calibrated axis). corn-tof 2.1.3 ("we rotated each individual
// point cloud into rough alignment with each other using the turning angle
// ... TRANSFORM(P, ROTATION_y(theta_i), p0)", p0 calibrated once);
// lettuce-kinect 2.2 (18 views at 20 deg, the turntable frame from markers);
// corn-kinect (10 views at 36 deg). Reads Sample::views (each view's cloud
// in its camera frame and the pose the rig reported, camera -> turntable
// frame; datasets/views.hpp); each view is moved by its reported pose (which
// is the table's angle about the calibrated axis: the reader builds it so)
// and all are concatenated in view order into Sample::cloud, every point
// attribute kept, optionally cropped (CropOptions). With true poses the
// report carries the residual (methods/stage/common/view_merge.hpp).
//
// Throws tb::Error naming the value when the sample has no views or the crop
// is empty. Deterministic; O(n).
#pragma once

#include "methods/options.hpp"
#include "methods/stage.hpp"
#include "methods/stage/common/view_merge.hpp"

namespace tb {

// The merge crop only (the poses are the rig's).
struct TurntableMergeOptions : CropOptions {
  [[nodiscard]] static const OptionTable<TurntableMergeOptions>& table();
};

// The catalogue entry (methods/stage/catalogue.cpp).
[[nodiscard]] Stage reg_turntable_stage();

}  // namespace tb
