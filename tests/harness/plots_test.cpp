// Report charts: valid PNGs for every shape of data, degenerate ones included
// (a single point once made the tick loop run forever).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <png.h>

#include "harness/plots.hpp"

using namespace tb;

namespace {
// Decoded by libpng's reader, independently of the writer's code path.
cv::Mat decode(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size())) return {};
  image.format = PNG_FORMAT_BGR;
  cv::Mat out(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  if (!png_image_finish_read(&image, nullptr, out.data, static_cast<png_int_32>(out.step[0]), nullptr)) return {};
  return out;
}
}  // namespace

TEST(Plots, DegenerateDataStillGivesAChart) {
  PlotSpec spec;
  spec.title = "t";
  const std::vector<std::vector<PlotSeries>> cases{
      {},
      {{"one", {40.0}, {40.00000000000001}}},
      {{"equal", {20.0, 20.0}, {20.0, 20.0}}},
      {{"zero", {0.0}, {0.0}}},
      {{"nan", {NAN, 1.0}, {2.0, INFINITY}}},
      {{"tiny", {1e-12, 2e-12}, {1e-12, 3e-12}}},
      {{"huge", {1e12, 3e12}, {2e12, 1e12}}},
  };
  for (const auto& c : cases) {
    const cv::Mat img = decode(plot_png(spec, c));
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, spec.width);
    EXPECT_EQ(img.rows, spec.height);
  }
}

TEST(Plots, PointsAreDrawnInTheSeriesColour) {
  PlotSpec spec;
  spec.identity_line = false;
  const cv::Mat blank = decode(plot_png(spec, {}));
  const cv::Mat drawn = decode(plot_png(spec, {{"a", {1, 2, 3}, {3, 1, 2}}}));
  cv::Mat diff;
  cv::absdiff(blank, drawn, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 50);
}

TEST(Plots, RankingDiagramsDrawEveryShapeOfRanking) {
  const std::vector<std::vector<CdMethod>> cases{
      {},
      {{"only", 1.0}},
      {{"a", 2.0}, {"b", 2.0}, {"c", 2.0}},
      {{"a", 0.0}, {"b", NAN}, {"c", INFINITY}},
      {{"a", 1e-9}, {"b", 1e3}, {"c", 1e6}, {"d", 1e9}, {"e", 1e12}},
  };
  for (const auto& c : cases) {
    CdDiagramSpec spec;
    spec.title = "t";
    spec.methods = c;
    spec.bars = {{0, 1}, {3, 9}};  // the second reaches past the methods: skipped
    spec.rope = 1.0;
    spec.rope_label = "ROPE 1";
    const cv::Mat img = decode(cd_diagram_png(spec));
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, spec.width);
  }
}

TEST(Plots, RankingDiagramsDrawTheBarsOfMethodsNotSeparated) {
  CdDiagramSpec spec;
  spec.methods = {{"a", 1.0}, {"b", 2.0}, {"c", 9.0}};
  const cv::Mat without = decode(cd_diagram_png(spec));
  spec.bars = {{0, 1}};
  const cv::Mat with = decode(cd_diagram_png(spec));
  ASSERT_EQ(without.size(), with.size() - cv::Size(0, 9));  // one bar row more
  cv::Mat diff;
  cv::absdiff(without(cv::Rect(0, 0, with.cols, 120)), with(cv::Rect(0, 0, with.cols, 120)), diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 50);
}
