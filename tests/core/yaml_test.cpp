// core/yaml.hpp: strict reading, and every message naming the file, the line
// and the key.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/yaml.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"

using tb::test::message_of;
using tb::yaml::Value;

namespace {

Value doc(const std::string& text) { return Value(tb::yaml::parse_text(text, "t.yaml", "thing")); }

}  // namespace

TEST(Yaml, TypedGettersWithDefaults) {
  const Value v = doc("name: x\ncount: 3\nratio: 0.5\nflag: true\nvalues: [1, 2.5]\nsettings: {a.b: {k: 0.060}}\n");
  EXPECT_EQ(v.get<std::string>("name", ""), "x");
  EXPECT_EQ(v.get<int>("count", 0), 3);
  EXPECT_EQ(v.get<int>("absent", 7), 7);
  EXPECT_EQ(v.get<double>("ratio", 0.0), 0.5);
  EXPECT_TRUE(v.get<bool>("flag", false));
  EXPECT_EQ(v.get<std::vector<double>>("values", {}), (std::vector<double>{1, 2.5}));
  // Settings keep their text, as --set passes them.
  const auto settings = v.get<std::map<std::string, std::map<std::string, std::string>>>("settings", {});
  EXPECT_EQ(settings.at("a.b").at("k"), "0.060");
  EXPECT_TRUE(v.has("name"));
  EXPECT_FALSE(v.has("nothing"));
}

TEST(Yaml, MessagesNameFileLineAndKey) {
  const Value v = doc("name: x\ncount: many\nsweeps:\n  - {name: s, colour: red}\n");
  EXPECT_EQ(message_of([&] { (void)v.get<int>("count", 0); }),
            "thing: t.yaml:2: count: cannot read 'many' as an integer");
  EXPECT_EQ(message_of([&] { v.expect_keys({"name", "count"}); }), "thing: t.yaml:3: sweeps: unknown key");
  const auto items = v.at("sweeps").items();
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(message_of([&] { items[0].expect_keys({"name"}); }), "thing: t.yaml:4: sweeps.colour: unknown key");
  EXPECT_EQ(message_of([&] { (void)v.at("preset"); }), "thing: t.yaml:1: preset: required");
  EXPECT_EQ(message_of([&] { v.fail_at("name", "too short"); }), "thing: t.yaml:1: name: too short");
  EXPECT_EQ(message_of([&] { (void)v.at("name").items(); }), "thing: t.yaml:1: name: expected a list");
  EXPECT_EQ(message_of([&] { (void)doc("[1, 2]").get<int>("a", 0); }), "no error");  // not a map: absent
  EXPECT_EQ(message_of([&] { doc("[1, 2]").expect_keys({"a"}); }), "thing: t.yaml:1: expected a mapping of keys");
  // A renamed value (a list item named by its name) keeps its line.
  EXPECT_EQ(message_of([&] { items[0].renamed("sweeps.s").fail_at("values", "required"); }),
            "thing: t.yaml:4: sweeps.s.values: required");
}

TEST(Yaml, CheckedErrorsKeepTheirKind) {
  const Value v = doc("preset: tomato\n");
  try {
    v.at("preset").checked([] { tb::fail_usage("unknown preset 'tomato'"); });
    FAIL() << "no error";
  } catch (const tb::Error& e) {
    EXPECT_EQ(e.kind(), tb::Error::Kind::Usage);
    EXPECT_STREQ(e.what(), "thing: t.yaml:1: preset: unknown preset 'tomato'");
  }
}

TEST(Yaml, ListsOfOneOrMore) {
  const Value v = doc("one: {file: a}\nmany:\n  - {file: a}\n  - {file: b}\n");
  EXPECT_EQ(v.at("one").one_or_list().size(), 1u);
  const auto many = v.at("many").one_or_list();
  ASSERT_EQ(many.size(), 2u);
  EXPECT_EQ(many[1].required<std::string>("file"), "b");
  EXPECT_EQ(many[1].line(), 4);
}

TEST(Yaml, SyntaxErrorsAndUnreadableFiles) {
  EXPECT_NE(message_of([] { (void)tb::yaml::parse_text("a: [1, 2\n", "bad.yaml", "thing"); }).find("thing: bad.yaml:"),
            std::string::npos);
  tb::test::TempDir d;
  EXPECT_EQ(message_of([&] { (void)tb::yaml::parse_file(d.path() / "absent.yaml", "thing"); }),
            "thing: " + (d.path() / "absent.yaml").string() + ": cannot read the file");
  const auto file = d.write("ok.yaml", "a: 1\n");
  EXPECT_EQ(Value(tb::yaml::parse_file(file, "")).required<int>("a"), 1);
}
