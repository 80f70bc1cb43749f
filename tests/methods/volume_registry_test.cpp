// The five plant-level area and volume methods (methods/volume) are in the
// built-in registry at plant level, each with the one trait it estimates
// (the volume methods declare volume_tissue or volume_envelope), a
// citation, and every option with its paper's default and source.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "methods/method.hpp"

using namespace tb;

TEST(VolumeRegistry, PlantAreaAndVolumeMethodsAreRegisteredWithTheirTraits) {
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
}
