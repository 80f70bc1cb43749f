// The method registry and the options machinery: duplicates refused, unknown
// ids and keys answered with the known ones, defaults taken from the Options
// struct, ranges enforced, and the catalogue complete.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/errors.hpp"
#include "methods/method.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

struct FakeOptions {
  double radius = 0.01;   // m
  int neighbours = 8;
  bool smooth = false;
};

Method fake(const std::string& id) {
  static OptionBinder<FakeOptions> binder = [] {
    OptionBinder<FakeOptions> b;
    b.option("radius", &FakeOptions::radius, 0.0, 1.0, "m", "search radius", "ours")
        .option("neighbours", &FakeOptions::neighbours, 1, 100, "count", "graph degree", "ours")
        .option("smooth", &FakeOptions::smooth, 0, 1, "", "smooth first", "ours");
    return b;
  }();
  Method m;
  m.id = id;
  m.traits = {Trait::LeafLength};
  m.citation = {"test", "none"};
  m.options = binder.specs();
  m.measure = [](const Sample&, const MethodCall& call) {
    const auto o = binder.apply("fake", call.settings);
    Measurement out;
    out.values[Trait::LeafLength] = o.radius * o.neighbours + (o.smooth ? 1.0 : 0.0);
    return out;
  };
  return m;
}


}  // namespace

TEST(Registry, RefusesDuplicatesAndIncompleteMethods) {
  Registry r;
  r.add(fake("lw.a"));
  EXPECT_EQ(message_of([&] { r.add(fake("lw.a")); }), "registry: duplicate method id lw.a");
  Method no_fn = fake("lw.b");
  no_fn.measure = nullptr;
  EXPECT_THROW(r.add(no_fn), Error);
  Method no_cite = fake("lw.c");
  no_cite.citation = {};
  EXPECT_THROW(r.add(no_cite), Error);
}

TEST(Registry, UnknownIdListsKnownOnes) {
  Registry r;
  r.add(fake("lw.a"));
  r.add(fake("area.b"));
  const auto msg = message_of([&] { (void)r.get("lw.zzz"); });
  EXPECT_EQ(msg, "unknown method 'lw.zzz' (known: area.b, lw.a)");
  EXPECT_EQ(r.find("lw.zzz"), nullptr);
}

TEST(Registry, GlobsSelectInIdOrderAndRefuseEmptyMatches) {
  Registry r;
  for (auto id : {"lw.b", "lw.a", "area.x", "angle.y"}) r.add(fake(id));
  const auto ms = r.match("lw.*,angle.?");
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_EQ(ms[0]->id, "angle.y");
  EXPECT_EQ(ms[1]->id, "lw.a");
  EXPECT_EQ(ms[2]->id, "lw.b");
  EXPECT_EQ(r.match("*").size(), 4u);
  EXPECT_NE(message_of([&] { (void)r.match("volume.*"); }).find("matches no method"), std::string::npos);
  EXPECT_TRUE(glob_match("a*b*c", "axxbyyc"));
  EXPECT_FALSE(glob_match("a*b", "axxbc"));
}

TEST(Options, DefaultsComeFromTheStructAndOverridesAreChecked) {
  const Method m = fake("lw.a");
  ASSERT_EQ(m.options.size(), 3u);
  EXPECT_DOUBLE_EQ(m.options[0].default_value, 0.01);
  EXPECT_EQ(m.options[1].type, OptionType::Integer);
  EXPECT_EQ(m.options[2].type, OptionType::Boolean);
  Sample s;
  EXPECT_DOUBLE_EQ(m.measure(s, {}).values.at(Trait::LeafLength), 0.08);
  MethodCall call;
  call.settings = {{"radius", "0.5"}, {"neighbours", "4"}, {"smooth", "true"}};
  EXPECT_DOUBLE_EQ(m.measure(s, call).values.at(Trait::LeafLength), 3.0);

  const auto err = [&](Settings st) {
    MethodCall c;
    c.settings = std::move(st);
    return message_of([&] { (void)m.measure(s, c); });
  };
  EXPECT_EQ(err({{"radius", "2"}}), "fake: option radius = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(err({{"neighbours", "2.5"}}), "fake: option neighbours expects an integer, got '2.5'");
  EXPECT_EQ(err({{"radius", "abc"}}), "fake: option radius expects a number, got 'abc'");
  EXPECT_EQ(err({{"radius", "nan"}}), "fake: option radius expects a number, got 'nan'");
  EXPECT_EQ(err({{"smooth", "maybe"}}), "fake: option smooth expects true or false, got 'maybe'");
  EXPECT_EQ(err({{"radus", "0.1"}}), "fake: unknown option 'radus' (known: radius, neighbours, smooth)");
}

TEST(Options, SettingsParseKeyEqualsValue) {
  Settings s;
  add_setting(s, "radius=0.02");
  add_setting(s, "expr=a=b");
  EXPECT_EQ(s.at("radius"), "0.02");
  EXPECT_EQ(s.at("expr"), "a=b");
  EXPECT_THROW(add_setting(s, "novalue"), Error);
  EXPECT_THROW(add_setting(s, "=x"), Error);
}

// The catalogue of ../shared/spec/methods.md that is implemented so far.
// Every later family adds its ids here; a method that is written but not
// registered fails this test.
TEST(Registry, BuiltinCatalogueIsRegisteredAndCited) {
  const auto& reg = builtin_registry();
  for (const char* id : {"lw.pca_box", "angle.pca_normal", "lw.geodesic_dijkstra", "lw.geodesic_astar", "lw.geodesic_dijkstra_smoothed",
                         "lw.cross_section", "lw.cutting_plane", "lw.boundary_polygon", "lw.chord",
                         "area.gpt_mesh", "area.projection_2d", "area.facet_delaunay", "area.boundary_polygon",
                         "perimeter.boundary_edges", "area.mesh_total", "area.projected_grid", "volume.tetra_grid",
                         "volume.convex_hull", "volume.alpha_shape", "height.relative", "height.absolute_soil",
                         "height.absolute_plant_bottom", "stem.slice_ellipse", "stem.ransac_ellipse",
                         "angle.ransac_plane", "angle.skeleton", "height.stem", "height.extent"}) {
    const Method* m = reg.find(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_FALSE(m->citation.section.empty()) << id;
    EXPECT_FALSE(m->summary.empty()) << id;
    EXPECT_TRUE(m->deterministic) << id;
  }
  for (const auto* m : reg.all()) {
    const auto dot = m->id.find('.');
    ASSERT_NE(dot, std::string::npos) << m->id << " has no family prefix";
    const auto family = m->id.substr(0, dot);
    EXPECT_TRUE(family == "lw" || family == "angle" || family == "area" || family == "perimeter" ||
                family == "volume" || family == "height" || family == "stem")
        << m->id;
    for (const auto& o : m->options) {
      EXPECT_FALSE(o.source.empty()) << m->id << "." << o.key;
      EXPECT_GE(o.default_value, o.min) << m->id << "." << o.key;
      EXPECT_LE(o.default_value, o.max) << m->id << "." << o.key;
    }
  }
}
