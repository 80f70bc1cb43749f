// Every built-in stage, one line each. A stage `fam.name` lives in
// methods/stage/fam/name.{hpp,cpp} and is tested in
// tests/methods/stage/fam/name_test.cpp (tests/methods/stage/stage_test.cpp
// checks both). Listed explicitly: no self-registration through global
// constructors, which linkers drop from static libraries.
#include "methods/stage.hpp"
#include "methods/stage/filter/box.hpp"
#include "methods/stage/filter/colour.hpp"
#include "methods/stage/filter/hsi_plant.hpp"
#include "methods/stage/filter/mie.hpp"
#include "methods/stage/filter/radius_outlier.hpp"
#include "methods/stage/filter/statistical_outlier.hpp"
#include "methods/stage/filter/voxel.hpp"
#include "methods/stage/reg/icp.hpp"
#include "methods/stage/reg/principal_axis.hpp"
#include "methods/stage/reg/turntable.hpp"
#include "methods/stage/reg/turntable_axis.hpp"
#include "methods/stage/seg/corn_leaf_cut.hpp"
#include "methods/stage/seg/overlap_curvature.hpp"
#include "methods/stage/seg/pot_cone.hpp"
#include "methods/stage/seg/region_growing.hpp"
#include "methods/stage/seg/stem_don.hpp"
#include "methods/stage/seg/stem_ellipse.hpp"
#include "methods/stage/smooth/mls.hpp"

namespace tb {

const StageCatalogue& builtin_stages() {
  static const StageCatalogue catalogue = [] {
    StageCatalogue c;
    c.add(filter_box_stage());
    c.add(filter_colour_stage());
    c.add(filter_hsi_plant_stage());
    c.add(filter_mie_stage());
    c.add(filter_radius_outlier_stage());
    c.add(filter_statistical_outlier_stage());
    c.add(filter_voxel_stage());
    c.add(reg_icp_stage());
    c.add(reg_principal_axis_stage());
    c.add(reg_turntable_stage());
    c.add(reg_turntable_axis_stage());
    c.add(seg_corn_leaf_cut_stage());
    c.add(seg_overlap_curvature_stage());
    c.add(seg_pot_cone_stage());
    c.add(seg_region_growing_stage());
    c.add(seg_stem_don_stage());
    c.add(seg_stem_ellipse_stage());
    c.add(smooth_mls_stage());
    return c;
  }();
  return catalogue;
}

}  // namespace tb
