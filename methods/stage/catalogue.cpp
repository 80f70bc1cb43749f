// Every built-in stage, one line each. A stage `fam.name` lives in
// methods/stage/fam/name.{hpp,cpp} and is tested in
// tests/methods/stage/fam/name_test.cpp (tests/methods/catalogue_test.cpp
// checks both). Listed explicitly: no self-registration through global
// constructors, which linkers drop from static libraries.
#include "methods/stage.hpp"

namespace tb {

// Transitional (issue 12): families not yet converted register from their own files.
void register_lettuce_stages(StageCatalogue& catalogue);
void register_filter_stages(StageCatalogue& catalogue);
void register_registration_stages(StageCatalogue& catalogue);
void register_mvs_stages(StageCatalogue& catalogue);
void register_corn_stages(StageCatalogue& catalogue);

const StageCatalogue& builtin_stages() {
  static const StageCatalogue catalogue = [] {
    StageCatalogue c;
    register_lettuce_stages(c);
    register_filter_stages(c);
    register_registration_stages(c);
    register_mvs_stages(c);
    register_corn_stages(c);
    return c;
  }();
  return catalogue;
}

}  // namespace tb
