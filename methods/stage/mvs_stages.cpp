// Registration of mvs-ornamentals' leaf segmentation stages: seg.stem_don
// (II-E, III-B: stem removal by difference of normals, Euclidean clusters,
// fill-back), seg.overlap_curvature (II-F, III-C: overlap points by
// curvature) and seg.region_growing (II-F, III-C, with corn-kinect's rule:
// the canopy grown into leaves). Each lives in its own header/source pair.
#include "methods/stage.hpp"
#include "methods/stage/seg/region_growing.hpp"
#include "methods/stage/seg/stem_don.hpp"

namespace tb {

void register_mvs_stages(StageCatalogue& registry) {
  register_seg_stem_don(registry);
  register_seg_overlap_curvature(registry);
  register_seg_region_growing(registry);
}

}  // namespace tb
