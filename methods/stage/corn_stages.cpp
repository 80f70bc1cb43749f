// Registration of the corn-tof slice / ellipse stem and leaf cutting stages:
// seg.corn_leaf_cut (2.3.3, Alg. 2), in its own header/source pair.
#include "methods/stage.hpp"
#include "methods/stage/corn_leaf_cut.hpp"

namespace tb {

void register_corn_stages(StageRegistry& registry) { register_seg_corn_leaf_cut(registry); }

}  // namespace tb
