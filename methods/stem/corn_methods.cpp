// Registration of corn-tof's and corn-kinect's stem, leaf-angle and height
// methods: stem.slice_ellipse, stem.ransac_ellipse, angle.ransac_plane,
// angle.skeleton, height.stem, height.extent. Each lives in its own
// header/source pair.
#include "methods/angle/ransac_plane.hpp"
#include "methods/angle/skeleton.hpp"
#include "methods/height/extent.hpp"
#include "methods/method.hpp"
#include "methods/stem/ransac_ellipse.hpp"
#include "methods/stem/slice_ellipse.hpp"

namespace tb {

void register_corn_methods(MethodCatalogue& registry) {
  register_stem_slice_ellipse(registry);
  register_stem_ransac_ellipse(registry);
  register_angle_ransac_plane(registry);
  register_angle_skeleton(registry);
  register_height_corn(registry);
}

}  // namespace tb
