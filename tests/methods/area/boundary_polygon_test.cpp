// area.boundary_polygon (corn-tof 2.4.2, Alg. 4): the catalogue entry, which
// is lw.boundary_polygon's polygon area under the area family's id, with the
// same options declared once (methods/common/boundary_polygon.hpp). The
// polygon itself is tested through lw.boundary_polygon
// (tests/methods/lw/boundary_polygon_test.cpp); its accuracy against the
// other area methods in tests/methods/area_exact_test.cpp and
// area_sweep_test.cpp.
#include <gtest/gtest.h>

#include <vector>

#include "methods/area/boundary_polygon.hpp"
#include "methods/lw/boundary_polygon.hpp"
#include "support/errors.hpp"
#include "synthetic/analytic_leaf.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

Sample ellipse(std::size_t points) {
  EllipseLeafSpec e;
  e.bend_radius = 0.15;
  e.inclination_deg = 30;
  e.points = points;
  return make_ellipse_leaf(e, "leaf");
}

}  // namespace

TEST(AreaBoundaryPolygon, IsTheLwPolygonsAreaWithTheSameOptions) {
  const auto& area = builtin_methods().get("area.boundary_polygon");
  const auto& lw = builtin_methods().get("lw.boundary_polygon");
  EXPECT_EQ(area.traits, std::vector<Trait>{Trait::LeafArea});
  EXPECT_EQ(area.citation.paper, "corn-tof");
  ASSERT_EQ(area.options.size(), lw.options.size());
  for (std::size_t i = 0; i < area.options.size(); ++i) {
    EXPECT_EQ(area.options[i].key, lw.options[i].key);
    EXPECT_EQ(area.options[i].meaning, lw.options[i].meaning);
    EXPECT_EQ(area.options[i].source, lw.options[i].source);
  }
  const Sample s = ellipse(20000);
  MethodCall call;
  call.settings["strip_width"] = "0.003";
  EXPECT_EQ(area.measure(s, call).values.at(Trait::LeafArea), lw.measure(s, call).values.at(Trait::LeafArea));
  BoundaryPolygonOptions o;
  o.strip_width = 0.003;
  EXPECT_EQ(area_boundary_polygon(s.cloud, o).leaf_area, lw_boundary_polygon(s.cloud, o).leaf_area);
}

TEST(AreaBoundaryPolygon, SaysWhenASparseCloudWidenedTheStrips) {
  const auto& m = builtin_methods().get("area.boundary_polygon");
  // 1000 points on 12 x 6 cm: 4 median spacings are wider than t_x = 2 mm.
  const auto sparse = m.measure(ellipse(1000), {});
  ASSERT_EQ(sparse.notes.size(), 1u);
  EXPECT_EQ(sparse.notes[0], "strips widened beyond t_x (sparse cloud)");
  EXPECT_GT(sparse.details.at("strip_width_m"), 0.002);
  EXPECT_GT(sparse.details.at("strips"), 0.0);
  const auto dense = m.measure(ellipse(50000), {});
  EXPECT_TRUE(dense.notes.empty());
  EXPECT_EQ(dense.details.at("strip_width_m"), 0.002);
}

TEST(AreaBoundaryPolygon, ErrorsNameThisMethod) {
  Sample two;
  two.cloud.points = {{0, 0, 0}, {0.01, 0, 0}};
  EXPECT_EQ(message_of([&] { (void)area_boundary_polygon(two.cloud); }),
            "area.boundary_polygon: need at least 3 points, got 2");
  const auto& m = builtin_methods().get("area.boundary_polygon");
  EXPECT_EQ(with_owner(m.id, message_of([&] { (void)m.measure(two, {}); })),
            "area.boundary_polygon: need at least 3 points, got 2");
  MethodCall bad;
  bad.settings["strip_width"] = "0";
  EXPECT_EQ(with_owner(m.id, message_of([&] { (void)m.measure(ellipse(1000), bad); })),
            "area.boundary_polygon: option strip_width = 0 is outside its valid range [1e-05, 1]");
}
