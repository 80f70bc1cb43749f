// Pipeline files (harness/pipeline_file.hpp): the built-in pipelines read
// from harness/pipelines/*.yaml as the C++ structs described them before
// they became data, and a bad file refused with its name, line and key.
#include <gtest/gtest.h>

#include "harness/embedded_files.hpp"
#include "harness/pipeline.hpp"
#include "harness/pipeline_file.hpp"
#include "support/errors.hpp"
#include "support/temp_dir.hpp"

#include <fstream>

using namespace tb;
using tb::test::message_of;

TEST(PipelineFiles, BuiltinsInTheirOrder) {
  std::vector<std::string> names;
  for (const auto& p : builtin_pipelines()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"lettuce-kinect", "eggplant-lw", "mvs-ornamentals", "corn-tof",
                                              "corn-kinect", "mvs-ornamentals-segmentation"}));
}

TEST(PipelineFiles, BuiltinsHoldThePapersValues) {
  const Pipeline& tof = find_pipeline("corn-tof");
  EXPECT_EQ(tof.level, Level::Plant);
  EXPECT_EQ(tof.citation.paper, "corn-tof");
  EXPECT_EQ(tof.citation.section, "2.1-2.4, 3.1-3.4");
  ASSERT_EQ(tof.steps.size(), 7u);
  EXPECT_EQ(tof.steps[0].stage, "filter.statistical_outlier");
  EXPECT_TRUE(tof.steps[0].per_view);
  EXPECT_EQ(tof.steps[0].settings, (Settings{{"k", "10"}, {"alpha", "10"}}));
  EXPECT_TRUE(tof.steps[1].optional_without_views);
  EXPECT_FALSE(tof.steps[1].per_view);
  // The box of the former box_step(0.4, 0.172, 2), setting by setting.
  EXPECT_EQ(tof.steps[3].settings, (Settings{{"x_min", "-0.4"}, {"x_max", "0.4"}, {"y_min", "-0.4"},
                                             {"y_max", "0.4"}, {"z_min", "0.172"}, {"z_max", "2"}}));
  EXPECT_TRUE(tof.steps[6].per_leaf);
  EXPECT_EQ(tof.steps[6].settings, (Settings{{"radius", "0.05"}}));
  ASSERT_EQ(tof.measures.size(), 6u);
  EXPECT_EQ(tof.measures[5].method, "angle.skeleton");
  EXPECT_TRUE(tof.measures[5].settings.empty());
  // ICP's correspondence distance (ours): below the camera-fixed mixed pixels' step between views.
  EXPECT_EQ(tof.steps[2].stage, "reg.icp");
  EXPECT_EQ(tof.steps[2].settings, (Settings{{"max_correspondence", "0.007"}}));
  EXPECT_EQ(tof.choices.size(), 3u);
  EXPECT_EQ(tof.choices[1], "the box also drops the backdrop 0.4 m from the axis, as the synthetic merged scans are cropped");

  const Pipeline& egg = find_pipeline("eggplant-lw");
  EXPECT_EQ(egg.level, Level::Leaf);
  EXPECT_EQ(egg.summary, "hand-segmented Kinect leaves: radius outlier removal and MLS smoothing (PCL tutorials, refs. "
                         "43-44), then the length and width methods");
  const Pipeline& ck = find_pipeline("corn-kinect");
  EXPECT_EQ(ck.steps[1].settings, (Settings{{"sequential", "false"},
                                           {"rounds", "10"},
                                           {"rotation_epsilon_deg", "0.01"},
                                           {"translation_epsilon", "0.00001"}}));
  EXPECT_EQ(ck.steps[2].settings.at("z_min"), "0.252");
  EXPECT_EQ(ck.steps[4].settings.at("spacing"), "0.0078");
  EXPECT_EQ(find_pipeline("mvs-ornamentals").steps[0].settings.at("z_max"), "0.672");
  EXPECT_EQ(find_pipeline("lettuce-kinect").steps[1].settings.at("z_min"), "-0.01");
}

TEST(PipelineFiles, EveryBuiltinIsAFileOfItsName) {
  for (const auto& p : builtin_pipelines())
    EXPECT_NO_THROW((void)embedded_file("harness/pipelines/" + p.name + ".yaml")) << p.name;
  EXPECT_NE(message_of([] { (void)embedded_file("harness/pipelines/nope.yaml"); }).find("nope.yaml"),
            std::string::npos);
}

TEST(PipelineFiles, BadFilesAreRefusedWithFileLineAndKey) {
  const std::string head = "name: p\ncitation: {paper: x, section: '1'}\nsummary: s\n";
  const auto error = [&](const std::string& rest) { return message_of([&] { (void)parse_pipeline(head + rest, "p.yaml"); }); };
  EXPECT_EQ(error("steps:\n  - stage: filter.box\n    colour: red\n"), "pipeline: p.yaml:6: steps.colour: unknown key");
  EXPECT_EQ(error("steps:\n  - stage: filter.box\n    per_view: sometimes\n"),
            "pipeline: p.yaml:6: steps.per_view: cannot read 'sometimes' as true or false");
  EXPECT_EQ(error("steps:\n  - {settings: {k: 1}}\n"), "pipeline: p.yaml:5: steps.stage: required");
  EXPECT_EQ(error("level: tree\nsteps: []\n"), "pipeline: p.yaml:4: level: 'tree' (known: plant, leaf)");
  EXPECT_EQ(error("steps: []\nmeasures:\n  - {method: lw.chord, options: {}}\n"),
            "pipeline: p.yaml:6: measures.options: unknown key");
  EXPECT_EQ(message_of([] { (void)parse_pipeline("name: p\n", "p.yaml"); }), "pipeline: p.yaml:1: citation: required");
  // A measure as an id or with settings.
  const Pipeline p = parse_pipeline(head + "steps: []\nmeasures:\n  - lw.chord\n  - {method: lw.pca_box, settings: {a: 1}}\n",
                                    "p.yaml");
  ASSERT_EQ(p.measures.size(), 2u);
  EXPECT_EQ(p.measures[0].method, "lw.chord");
  EXPECT_EQ(p.measures[1].settings, (Settings{{"a", "1"}}));
}

// `--pipeline path/to/file.yaml`: an edited copy of a built-in's file runs
// under its own name; a copy that keeps the built-in's name, a missing file
// and an unknown name are refused, naming the file or the known names.
TEST(PipelineFiles, AnEditedCopyIsFoundByItsPathUnderItsOwnName) {
  tb::test::TempDir d;
  std::string text(embedded_file("harness/pipelines/corn-kinect.yaml").text);
  const auto write = [&](const std::string& name, const std::string& body) {
    const auto path = d.path() / name;
    std::ofstream(path) << body;
    return path.string();
  };
  const std::string same = write("same.yaml", text);
  EXPECT_EQ(message_of([&] { (void)find_pipeline(same); }),
            "pipeline: " + same + ": name: 'corn-kinect' is a built-in pipeline's; an edited copy needs a name of its "
            "own (reports name the pipeline)");
  const auto renamed = text.replace(text.find("name: corn-kinect"), 17, "name: corn-kinect-edited");
  const std::string path = write("edited.yaml", renamed);
  const Pipeline& p = find_pipeline(path);
  EXPECT_EQ(p.name, "corn-kinect-edited");
  EXPECT_EQ(p.steps.size(), find_pipeline("corn-kinect").steps.size());
  EXPECT_EQ(&find_pipeline(path), &p);  // read once, kept
  EXPECT_EQ(message_of([&] { (void)find_pipeline((d.path() / "none.yaml").string()); }),
            "pipeline: cannot read the pipeline file " + (d.path() / "none.yaml").string());
  EXPECT_NE(message_of([] { (void)find_pipeline("corn-kinekt"); }).find("known: lettuce-kinect"), std::string::npos);
}
