// The stage registry: duplicates and incomplete stages refused, unknown ids
// answered with the known ones, settings validated before a stage runs, and
// a stage's parts and report reach the caller.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "methods/stage.hpp"
#include "support/errors.hpp"

using namespace tb;
using tb::test::message_of;

namespace {

struct KeepAboveOptions {
  double z = 0.0;  // m
};

// Keeps the points above z, reports how many it removed.
Stage keep_above(const std::string& id) {
  static const OptionBinder<KeepAboveOptions> binder = [] {
    OptionBinder<KeepAboveOptions> b;
    b.option("z", &KeepAboveOptions::z, -10.0, 10.0, "m", "height below which points go", "test");
    return b;
  }();
  Stage s;
  s.id = id;
  s.citation = {"test", "none"};
  s.summary = "keeps points above z";
  s.options = binder.specs();
  s.apply = [](Sample& sample, const StageCall& call, StageReport& report) {
    const auto o = binder.apply("filter.keep_above", call.settings);
    PointCloud kept;
    for (const auto& p : sample.cloud.points)
      if (p.z() > o.z) kept.points.push_back(p);
    report.values["removed"] = static_cast<double>(sample.cloud.size() - kept.size());
    sample.cloud = std::move(kept);
  };
  return s;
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
