// The stage interface and catalogue: duplicates and incomplete stages
// refused, unknown ids answered with the known ones, settings validated
// before a stage runs, a stage's parts and report reach the caller; every
// built-in stage cited, with its options declared, and living where its id
// says (methods/stage/fam/name.{hpp,cpp}, tested in
// tests/methods/stage/fam/name_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"
#include "support/paths.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

struct KeepAboveOptions {
  double z = 0.0;  // m
  [[nodiscard]] static const OptionTable<KeepAboveOptions>& table() {
    static const auto t = OptionTable<KeepAboveOptions>().option(
        "z", &KeepAboveOptions::z, Range::closed(-10, 10), "m", "height below which points go", "test");
    return t;
  }
};

// Keeps the points above z, reports how many it removed.
Stage keep_above(const std::string& id) {
  return make_stage<KeepAboveOptions>(
      {.id = id, .citation = {"test", "none"}, .summary = "keeps points above z"},
      [](Sample& sample, const KeepAboveOptions& o, StageReport& report) {
        PointCloud kept;
        for (const auto& p : sample.cloud.points)
          if (p.z() > o.z) kept.points.push_back(p);
        report.values["removed"] = static_cast<double>(sample.cloud.size() - kept.size());
        sample.cloud = std::move(kept);
      });
}

}  // namespace

TEST(Stages, RegistryRefusesDuplicatesAndIncompleteStages) {
  StageCatalogue r;
  r.add(keep_above("filter.keep_above"));
  EXPECT_NE(message_of([&] { r.add(keep_above("filter.keep_above")); }).find("duplicate stage id filter.keep_above"),
            std::string::npos);
  Stage no_apply = keep_above("filter.other");
  no_apply.apply = nullptr;
  EXPECT_NE(message_of([&] { r.add(no_apply); }).find("has no apply function"), std::string::npos);
  Stage no_cite = keep_above("filter.third");
  no_cite.citation = {};
  EXPECT_NE(message_of([&] { r.add(no_cite); }).find("has no citation"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)r.get("filter.nothing"); }).find("known: filter.keep_above"), std::string::npos);
  EXPECT_EQ(r.all().size(), 1u);
}

TEST(Stages, SettingsAreValidatedBeforeTheStageRuns) {
  const Stage s = keep_above("filter.keep_above");
  Sample sample;
  sample.cloud.points = {Vec3(0, 0, -1), Vec3(0, 0, 0.5), Vec3(0, 0, 2)};
  StageCall call;
  call.settings["z"] = "1";
  const auto report = apply_stage(s, sample, call);
  EXPECT_EQ(sample.cloud.size(), 1u);
  EXPECT_EQ(report.values.at("removed"), 2.0);
  call.settings = {{"z", "100"}};
  EXPECT_THROW((void)apply_stage(s, sample, call), Error);
  EXPECT_EQ(sample.cloud.size(), 1u);  // untouched by a refused call
  call.settings = {{"height", "1"}};
  EXPECT_NE(message_of([&] { (void)apply_stage(s, sample, call); }).find("height"), std::string::npos);
}

TEST(Stages, BuiltinStagesAreCited) {
  for (const auto* s : builtin_stages().all()) {
    EXPECT_FALSE(s->citation.section.empty()) << s->id;
    EXPECT_FALSE(s->summary.empty()) << s->id;
    const auto dot = s->id.find('.');
    ASSERT_NE(dot, std::string::npos) << s->id;
    const auto family = s->id.substr(0, dot);
    EXPECT_TRUE(family == "filter" || family == "seg" || family == "reg" || family == "smooth") << s->id;
  }
}

// Ids are paths: stage fam.name in methods/stage/fam/name.{hpp,cpp}, its
// tests in tests/methods/stage/fam/name_test.cpp.
TEST(Stages, EveryStageHasItsFilesAndItsTest) {
  const std::filesystem::path root = tb::test::source_dir();
  for (const auto* s : builtin_stages().all()) {
    const auto dot = s->id.find('.');
    ASSERT_NE(dot, std::string::npos) << s->id;
    const std::string rel = s->id.substr(0, dot) + "/" + s->id.substr(dot + 1);
    for (const auto& file : {root / "methods" / "stage" / (rel + ".hpp"), root / "methods" / "stage" / (rel + ".cpp"),
                             root / "tests" / "methods" / "stage" / (rel + "_test.cpp")})
      EXPECT_TRUE(std::filesystem::is_regular_file(file)) << s->id << ": no " << file.string();
  }
}

TEST(StageFilters, EveryStageIsRegisteredWithCitationAndOptions) {
  for (const char* id : {"filter.box", "filter.colour", "filter.statistical_outlier", "filter.radius_outlier",
                         "filter.voxel", "smooth.mls", "filter.mie"}) {
    const Stage* s = builtin_stages().find(id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_FALSE(s->citation.section.empty()) << id;
    EXPECT_FALSE(s->options.empty()) << id;
    for (const auto& o : s->options) {
      EXPECT_TRUE(o.range.contains(o.default_value)) << id << "." << o.key;
      EXPECT_FALSE(o.source.empty()) << id << "." << o.key;
    }
  }
  const auto& sor = builtin_stages().get("filter.statistical_outlier").options;
  EXPECT_EQ(sor.at(0).key, "k");
  EXPECT_EQ(sor.at(0).default_value, 10.0);  // corn-tof 3.1, per view
  EXPECT_EQ(sor.at(1).default_value, 10.0);
  EXPECT_DOUBLE_EQ(builtin_stages().get("filter.voxel").options.at(0).default_value, 0.0078);
}
