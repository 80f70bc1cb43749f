// The catalogues and the options machinery: duplicates refused, unknown ids
// and keys answered with the known ones, defaults taken from the options
// struct, ranges (open and closed) enforced on --set values and on filled-in
// structs, option groups shared through a base struct, and the built-in
// catalogues complete and cited.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

struct FakeOptions {
  double radius = 0.01;
  int neighbours = 8;
  bool smooth = false;
  double angle_deg = 23.0;
  [[nodiscard]] static const OptionTable<FakeOptions>& table() {
    using O = FakeOptions;
    static const auto t = OptionTable<O>()
                              .option("radius", &O::radius, Range::closed(0, 1), "m", "search radius", "ours")
                              .option("neighbours", &O::neighbours, Range::closed(1, 100), "count", "graph degree", "ours")
                              .flag("smooth", &O::smooth, "smooth first", "ours")
                              .option("angle_deg", &O::angle_deg, Range::open_closed(0, 90), "deg", "normal angle", "ours");
    return t;
  }
};

Method fake(const std::string& id) {
  return make_method<FakeOptions>({.id = id, .traits = {Trait::LeafLength}, .citation = {"test", "none"}},
                                  [](const Sample&, const FakeOptions& o) {
                                    Measurement out;
                                    out.values[Trait::LeafLength] = o.radius * o.neighbours + (o.smooth ? 1.0 : 0.0);
                                    return out;
                                  });
}

// A shared group of options, inherited by two structs; one changes a default.
struct GroupOptions {
  double spacing = 0.002;
  [[nodiscard]] static const OptionTable<GroupOptions>& table() {
    static const auto t = OptionTable<GroupOptions>().option("spacing", &GroupOptions::spacing, Range::above(0), "m",
                                                             "point spacing", "ours");
    return t;
  }
};
struct DerivedOptions : GroupOptions {
  DerivedOptions() { spacing = 0.004; }
  int rounds = 3;
  [[nodiscard]] static const OptionTable<DerivedOptions>& table() {
    using O = DerivedOptions;
    static const auto t = OptionTable<O>()
                              .include(GroupOptions::table())
                              .option("rounds", &O::rounds, Range::at_least(0), "count", "rounds", "ours");
    return t;
  }
};

}  // namespace

TEST(Catalogue, RefusesDuplicatesAndIncompleteMethods) {
  MethodCatalogue r;
  r.add(fake("lw.a"));
  EXPECT_EQ(message_of([&] { r.add(fake("lw.a")); }), "method catalogue: duplicate method id lw.a");
  Method no_fn = fake("lw.b");
  no_fn.measure = nullptr;
  EXPECT_THROW(r.add(no_fn), Error);
  Method no_cite = fake("lw.c");
  no_cite.citation = {};
  EXPECT_THROW(r.add(no_cite), Error);
  Method no_traits = fake("lw.d");
  no_traits.traits.clear();
  EXPECT_THROW(r.add(no_traits), Error);
}

TEST(Catalogue, UnknownIdListsKnownOnes) {
  MethodCatalogue r;
  r.add(fake("lw.a"));
  r.add(fake("area.b"));
  EXPECT_EQ(message_of([&] { (void)r.get("lw.zzz"); }), "unknown method 'lw.zzz' (known: area.b, lw.a)");
  EXPECT_EQ(r.find("lw.zzz"), nullptr);
  EXPECT_EQ(message_of([&] { (void)builtin_stages().get("seg.zzz"); }).rfind("unknown stage 'seg.zzz' (known: ", 0), 0u);
}

TEST(Catalogue, GlobsSelectInIdOrderAndRefuseEmptyMatches) {
  MethodCatalogue r;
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
  // Stages take globs too.
  EXPECT_FALSE(builtin_stages().match("filter.*").empty());
}

TEST(Catalogue, MessagesAreNamedOnceByTheHarness) {
  EXPECT_EQ(with_owner("lw.a", "need 3 points"), "lw.a: need 3 points");
  EXPECT_EQ(with_owner("lw.a", "lw.a: need 3 points"), "lw.a: need 3 points");
  EXPECT_EQ(with_owner("lw.a", "lw.a (view 3): empty"), "lw.a (view 3): empty");
  EXPECT_EQ(with_owner("lw.a", "lw.ab: x"), "lw.a: lw.ab: x");
}

TEST(Options, DefaultsComeFromTheStructAndOverridesAreChecked) {
  const Method m = fake("lw.a");
  ASSERT_EQ(m.options.size(), 4u);
  EXPECT_DOUBLE_EQ(m.options[0].default_value, 0.01);
  EXPECT_EQ(m.options[1].type, OptionType::Integer);
  EXPECT_EQ(m.options[2].type, OptionType::Boolean);
  EXPECT_EQ(m.options[3].range.text(), "(0, 90]");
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
  EXPECT_EQ(err({{"radius", "2"}}), "option radius = 2 is outside its valid range [0, 1]");
  EXPECT_EQ(err({{"angle_deg", "0"}}), "option angle_deg = 0 is outside its valid range (0, 90]");
  EXPECT_EQ(err({{"neighbours", "2.5"}}), "option neighbours expects an integer, got '2.5'");
  EXPECT_EQ(err({{"radius", "abc"}}), "option radius expects a number, got 'abc'");
  EXPECT_EQ(err({{"radius", "nan"}}), "option radius expects a number, got 'nan'");
  EXPECT_EQ(err({{"smooth", "maybe"}}), "option smooth expects true or false, got 'maybe'");
  EXPECT_EQ(err({{"radus", "0.1"}}), "unknown option 'radus' (known: radius, neighbours, smooth, angle_deg)");
  // What a run checks before any work names the method.
  EXPECT_EQ(message_of([&] { validate_settings("lw.a", m.options, {{"radius", "2"}}); }),
            "lw.a: option radius = 2 is outside its valid range [0, 1]");
}

TEST(Options, FilledInStructsAreCheckedAgainstTheSameRanges) {
  FakeOptions o;
  EXPECT_NO_THROW(FakeOptions::table().check(o));
  o.angle_deg = 0.0;
  EXPECT_EQ(message_of([&] { FakeOptions::table().check(o); }), "option angle_deg = 0 is outside its valid range (0, 90]");
  o = {};
  o.radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(FakeOptions::table().check(o), Error);
}

TEST(Options, SharedGroupsComeFromABaseStruct) {
  const auto& specs = DerivedOptions::table().specs();
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].key, "spacing");
  EXPECT_DOUBLE_EQ(specs[0].default_value, 0.004);  // the derived struct's default
  const DerivedOptions d = DerivedOptions::table().apply({{"spacing", "0.01"}, {"rounds", "5"}});
  EXPECT_DOUBLE_EQ(d.spacing, 0.01);
  EXPECT_EQ(d.rounds, 5);
  EXPECT_THROW((void)DerivedOptions::table().apply({{"spacing", "0"}}), Error);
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

// Every entry of both catalogues is cited, summarised, and declares each
// option with its source inside its own range.
TEST(Catalogue, BuiltinEntriesAreCitedAndTheirOptionsDeclared) {
  const auto check_options = [](const std::string& id, const std::vector<OptionSpec>& options) {
    for (const auto& o : options) {
      EXPECT_FALSE(o.source.empty()) << id << "." << o.key;
      EXPECT_FALSE(o.meaning.empty()) << id << "." << o.key;
      EXPECT_TRUE(o.range.contains(o.default_value)) << id << "." << o.key;
    }
  };
  for (const auto* m : builtin_methods().all()) {
    EXPECT_FALSE(m->citation.section.empty()) << m->id;
    EXPECT_FALSE(m->summary.empty()) << m->id;
    check_options(m->id, m->options);
  }
  for (const auto* s : builtin_stages().all()) {
    EXPECT_FALSE(s->citation.section.empty()) << s->id;
    EXPECT_FALSE(s->summary.empty()) << s->id;
    check_options(s->id, s->options);
  }
}
