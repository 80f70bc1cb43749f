// Registration of the maize stages, each in its own header/source pair:
// corn-tof's slice / ellipse stem and leaf cutting, seg.corn_leaf_cut
// (2.3.3, Alg. 2-3); corn-kinect's stalk ellipse stem segmentation,
// seg.stem_ellipse.
#include "methods/stage.hpp"
#include "methods/stage/seg/corn_leaf_cut.hpp"
#include "methods/stage/seg/stem_ellipse.hpp"

namespace tb {

void register_corn_stages(StageCatalogue& registry) {
  register_seg_corn_leaf_cut(registry);
  register_seg_stem_ellipse(registry);
}

}  // namespace tb
