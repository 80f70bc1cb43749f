// Registration of lettuce-kinect's segmentation stages: filter.hsi_plant
// (2.3, HSI plant / non-plant models) and seg.pot_cone (2.5, pot cone fit
// with soil and in-pot segmentation). Each lives in its own header/source
// pair.
#include "methods/stage.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/seg/pot_cone.hpp"

namespace tb {

void register_lettuce_stages(StageCatalogue& registry) {
  register_filter_hsi_plant(registry);
  register_seg_pot_cone(registry);
}

}  // namespace tb
