// Registration of corn-tof's and corn-kinect's stem, leaf-angle and height
// methods: stem.slice_ellipse, stem.ransac_ellipse, angle.ransac_plane,
// angle.skeleton, height.stem, height.extent.
#include "methods/method.hpp"

namespace tb {

void register_corn_methods(Registry& /*registry*/) {}

}  // namespace tb
