// Every built-in stage, one line each. A stage `fam.name` lives in
// methods/stage/fam/name.{hpp,cpp} and is tested in
// tests/methods/stage/fam/name_test.cpp (tests/methods/catalogue_test.cpp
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
#include "methods/stage/smooth/mls.hpp"

namespace tb {

// Transitional (issue 12): families not yet converted register from their own files.
void register_seg_pot_cone(StageCatalogue& catalogue);
void register_registration_stages(StageCatalogue& catalogue);
void register_mvs_stages(StageCatalogue& catalogue);
void register_corn_stages(StageCatalogue& catalogue);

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
    c.add(smooth_mls_stage());
    register_seg_pot_cone(c);
    register_registration_stages(c);
    register_mvs_stages(c);
    register_corn_stages(c);
    return c;
  }();
  return catalogue;
}

}  // namespace tb
