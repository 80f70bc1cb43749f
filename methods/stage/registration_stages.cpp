// Registration of the multi-view registration stages: reg.turntable
// (corn-tof 2.1.3, lettuce-kinect 2.2, corn-kinect) and reg.icp (corn-tof
// 2.1.4); they live in methods/stage/registration.{hpp,cpp}.
#include "methods/stage.hpp"
#include "methods/stage/reg/icp.hpp"

namespace tb {

void register_registration_stages(StageCatalogue& registry) { register_registration_stages_impl(registry); }

}  // namespace tb
