// Registration of the cleanup and smoothing stages: filter.box,
// filter.colour, filter.statistical_outlier, filter.radius_outlier,
// filter.voxel (methods/stage/filter/voxel.hpp), smooth.mls (mls.hpp) and the
// filter.mie stand-in (mie.hpp).
#include "methods/stage.hpp"
#include "methods/stage/filter/voxel.hpp"
#include "methods/stage/filter/mie.hpp"
#include "methods/stage/smooth/mls.hpp"

namespace tb {

void register_filter_stages(StageCatalogue& registry) {
  register_filter_box(registry);
  register_filter_colour(registry);
  register_filter_statistical_outlier(registry);
  register_filter_radius_outlier(registry);
  register_filter_voxel(registry);
  register_smooth_mls(registry);
  register_filter_mie(registry);
}

}  // namespace tb
