// The five plant-level area and volume methods (area.mesh_total,
// area.projected_grid, volume.tetra_grid, volume.convex_hull,
// volume.alpha_shape) are in the built-in catalogue at plant level, each
// with the one trait it estimates (the volume methods declare
// volume_tissue or volume_envelope), a citation, every option with its
// paper's default and source, and the shared options declared once.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "methods/method.hpp"

using namespace tb;

TEST(PlantLevelCatalogue, AreaAndVolumeMethodsAreListedWithTheirTraits) {
  const std::map<std::string, Trait> expected{{"area.mesh_total", Trait::TotalLeafArea},
                                              {"area.projected_grid", Trait::ProjectedLeafArea},
                                              {"volume.tetra_grid", Trait::VolumeTissue},
                                              {"volume.convex_hull", Trait::VolumeEnvelope},
                                              {"volume.alpha_shape", Trait::VolumeEnvelope}};
  const auto& reg = builtin_methods();
  for (const auto& [id, trait] : expected) {
    const Method* m = reg.find(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_EQ(m->level, Level::Plant) << id;
    ASSERT_EQ(m->traits.size(), 1u) << id;
    EXPECT_EQ(m->traits[0], trait) << id;
    EXPECT_FALSE(m->citation.section.empty()) << id;
    EXPECT_FALSE(m->summary.empty()) << id;
    EXPECT_TRUE(m->deterministic) << id;
  }
  // The paper's Table 2 values are the defaults.
  auto default_of = [&](const std::string& id, const std::string& key) {
    for (const auto& o : reg.get(id).options)
      if (o.key == key) return o.default_value;
    ADD_FAILURE() << id << " has no option " << key;
    return -1.0;
  };
  for (const char* id : {"area.mesh_total", "area.projected_grid", "volume.tetra_grid"}) {
    EXPECT_EQ(default_of(id, "point_spacing"), 0.002) << id;
    EXPECT_EQ(default_of(id, "tri_edge_length"), 0.008) << id;
    EXPECT_EQ(default_of(id, "boundary_smooth_radius"), 0.015) << id;
  }
  EXPECT_EQ(default_of("area.projected_grid", "proj_area_precision"), 0.001);
  EXPECT_EQ(default_of("volume.tetra_grid", "tetra_edge_length"), 0.008);
  EXPECT_EQ(default_of("volume.tetra_grid", "volume_precision"), 0.0005);
  // The mesh's options and blades_only come from one table each: the same
  // spec in every method that has them.
  const auto spec_of = [&](const std::string& id, const std::string& key) {
    for (const auto& o : reg.get(id).options)
      if (o.key == key) return o;
    ADD_FAILURE() << id << " has no option " << key;
    return OptionSpec{};
  };
  for (const auto& [id, trait] : expected) {
    const OptionSpec b = spec_of(id, "blades_only");
    EXPECT_EQ(b.type, OptionType::Boolean) << id;
    EXPECT_EQ(b.default_value, 0.0) << id;
    EXPECT_EQ(b.meaning, spec_of("area.mesh_total", "blades_only").meaning) << id;
  }
  for (const char* id : {"area.projected_grid", "volume.tetra_grid"})
    for (const auto& o : reg.get("area.mesh_total").options) {
      const OptionSpec p = spec_of(id, o.key);
      EXPECT_EQ(p.range.text(), o.range.text()) << id << " " << o.key;
      EXPECT_EQ(p.source, o.source) << id << " " << o.key;
    }
}
