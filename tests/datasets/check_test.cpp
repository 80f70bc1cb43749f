// datasets/check.hpp: one constructed manifest per silent mistake of issue 14
// (point 3) and per further check, each asserting the finding's code,
// severity, line, column, value and the fix it proposes; and a clean dataset
// that must give none.
#include "datasets/check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "datasets/manifest.hpp"
#include "support/temp_dir.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using Severity = CheckFinding::Severity;

// A flat elliptic leaf, `length` by `width` metres, written in `per_m`
// file units per metre (1000: mm), tilted 20 degrees; with `label`, a fourth
// integer column (the text reader's label rule).
std::string ellipse_leaf(double length, double width, double per_m, std::optional<int> label = {},
                         double x0 = 0.0) {
  std::ostringstream s;
  s.precision(12);
  const double c = std::cos(0.35), z = std::sin(0.35);
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 30; ++j) {
      const double u = (i / 60.0 - 0.5) * length, v = (j / 30.0 - 0.5) * width;
      if (4 * u * u / (length * length) + 4 * v * v / (width * width) > 1.0) continue;
      s << (x0 + u * c) * per_m << ' ' << v * per_m << ' ' << u * z * per_m;
      if (label) s << ' ' << *label;
      s << '\n';
    }
  return s.str();
}

// A labelled plant: a 30 cm stem (label 1) and two leaves (labels 2, 3), metres.
std::string labelled_plant() {
  std::ostringstream s;
  s.precision(12);
  for (int k = 0; k <= 100; ++k) s << "0 0 " << k * 0.003 << " 1\n";
  s << ellipse_leaf(0.12, 0.05, 1.0, 2, 0.07) << ellipse_leaf(0.10, 0.04, 1.0, 3, -0.06);
  return s.str();
}

struct Fixture {
  test::TempDir dir;
  CheckReport check(const std::string& manifest) const {
    dir.write("manifest.csv", manifest);
    return check_dataset(dir.path());
  }
};

std::vector<CheckFinding> with_code(const CheckReport& r, const std::string& code) {
  std::vector<CheckFinding> out;
  for (const auto& f : r.findings)
    if (f.code == code) out.push_back(f);
  return out;
}

std::string all_text(const CheckReport& r) {
  std::string s;
  for (const auto& f : r.findings) s += finding_text(f) + "\n";
  return s;
}

const double kArea = M_PI / 4 * 0.12 * 0.05;  // the ellipse leaf's area, m²

TEST(DatasetCheck, ACleanDatasetHasNoFindings) {
  Fixture f;
  f.dir.write("leaf_mm.xyz", ellipse_leaf(0.12, 0.05, 1000.0));
  f.dir.write("plant.txt", labelled_plant());
  const auto r = f.check(fmt::format(
      "sample_id,path,level,unit,label,leaf_length,leaf_width,leaf_area,height_relative\n"
      "a,leaf_mm.xyz,leaf,mm,,0.12,0.05,{0},\n"
      "p,plant.txt,plant,m,,,,,0.3\n"
      "p_leaf1,plant.txt,leaf,m,2,0.12,0.05,{0},\n"
      "p_leaf2,plant.txt,leaf,m,3,0.1,0.04,,\n",
      kArea));
  EXPECT_TRUE(r.findings.empty()) << all_text(r);
  EXPECT_EQ(r.rows, 4u);
  EXPECT_EQ(r.files, 2u);  // the plant file read once for its three rows
  ASSERT_EQ(r.extents.size(), 4u);
  // The box of the central 96 % along each axis: the ellipse's thin tips
  // lose 10 % of its 11.3 cm projected length.
  EXPECT_NEAR(r.extents[0].box[0], 0.1015, 1e-3);
  EXPECT_EQ(r.extents[2].line, 4u);
}

TEST(DatasetCheck, MillimetresDeclaredOnMetreDataIsAnErrorNamingTheUnitThatFits) {
  // The case: `unit` mm on data in metres gave MAPE 100 with exit 0.
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check("sample_id,path,level,unit,leaf_length\na,leaf.xyz,leaf,mm,0.12\n");
  const auto u = with_code(r, "unit_geometry");
  ASSERT_EQ(u.size(), 1u) << all_text(r);
  EXPECT_EQ(u[0].severity, Severity::Error);
  EXPECT_EQ(u[0].line, 2u);
  EXPECT_EQ(u[0].column, "unit");
  EXPECT_EQ(u[0].value, "mm");
  EXPECT_EQ(u[0].sample_id, "a");
  EXPECT_EQ(u[0].file.filename(), "leaf.xyz");
  EXPECT_NE(u[0].reason.find("span 0.116 mm"), std::string::npos) << u[0].reason;  // the 11.6 cm diagonal read as 0.116 mm
  EXPECT_NE(u[0].advice.find("unit m would make it 11.6 cm"), std::string::npos) << u[0].advice;
  EXPECT_TRUE(with_code(r, "truth_unit").empty()) << "the unit finding comes first";
  EXPECT_EQ(r.errors(), 1u);
}

TEST(DatasetCheck, MetresDeclaredOnMillimetreDataIsAnError) {
  Fixture f;
  f.dir.write("leaf_mm.xyz", ellipse_leaf(0.12, 0.05, 1000.0));
  const auto r = f.check("sample_id,path,level,unit\na,leaf_mm.xyz,leaf,m\n");
  const auto u = with_code(r, "unit_geometry");
  ASSERT_EQ(u.size(), 1u) << all_text(r);
  EXPECT_EQ(u[0].severity, Severity::Error);
  EXPECT_NE(u[0].reason.find("span 116 m"), std::string::npos) << u[0].reason;
  EXPECT_NE(u[0].advice.find("unit mm"), std::string::npos) << u[0].advice;
}

TEST(DatasetCheck, AUnitOffByTenIsFoundThroughTheTruth) {
  // Millimetre data declared cm: a 12 cm leaf becomes 1.2 m, a plausible
  // size; its 0.12 m length truth is then a tenth of its extent.
  Fixture f;
  f.dir.write("leaf_mm.xyz", ellipse_leaf(0.12, 0.05, 1000.0));
  const auto r = f.check("sample_id,path,level,unit,leaf_length\na,leaf_mm.xyz,leaf,cm,0.12\n");
  EXPECT_EQ(with_code(r, "unit_geometry").size(), 0u) << all_text(r);
  const auto t = with_code(r, "truth_unit");
  ASSERT_EQ(t.size(), 1u) << all_text(r);
  EXPECT_EQ(t[0].column, "leaf_length");
  EXPECT_NE(t[0].advice.find("if the file is in mm, set unit to mm"), std::string::npos) << t[0].advice;
}

TEST(DatasetCheck, LeafAreaTypedInSquareCentimetresIsAnError) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const double cm2 = kArea * 1e4;  // 47.1 "m²"
  const auto r = f.check(fmt::format("sample_id,path,level,unit,leaf_area\na,leaf.xyz,leaf,m,{}\nb,leaf.xyz,leaf,m,{}\n",
                                     cm2, kArea));
  const auto t = with_code(r, "truth_unit");
  ASSERT_EQ(t.size(), 1u) << all_text(r);  // only the row typed in cm²
  EXPECT_EQ(t[0].severity, Severity::Error);
  EXPECT_EQ(t[0].line, 2u);
  EXPECT_EQ(t[0].column, "leaf_area");
  EXPECT_NE(t[0].reason.find("half the surface of its points' bounding box"), std::string::npos) << t[0].reason;
  EXPECT_NE(t[0].advice.find("if it was typed in cm², write 0.00471239"), std::string::npos) << t[0].advice;
  // b also selects the same points: counted twice.
  ASSERT_EQ(with_code(r, "duplicate_points").size(), 1u);
  EXPECT_EQ(with_code(r, "duplicate_points")[0].severity, Severity::Warning);
}

TEST(DatasetCheck, LengthsTypedInCentimetresAreErrors) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check("sample_id,path,level,unit,leaf_length,leaf_width\na,leaf.xyz,leaf,m,12,5\n");
  const auto t = with_code(r, "truth_unit");
  ASSERT_EQ(t.size(), 2u) << all_text(r);
  EXPECT_EQ(t[0].column, "leaf_length");
  EXPECT_NE(t[0].advice.find("if it was typed in cm, write 0.12"), std::string::npos) << t[0].advice;
  EXPECT_EQ(t[1].column, "leaf_width");
}

TEST(DatasetCheck, ALeafRowWithoutALabelOnAMultiOrganFileIsAnError) {
  // The whole plant measured as one leaf (MAPE 1476 % in the issue).
  Fixture f;
  f.dir.write("plant.txt", labelled_plant());
  const auto r = f.check(
      "sample_id,path,level,unit,label,leaf_length\nwhole,plant.txt,leaf,m,,0.12\nplant,plant.txt,plant,m,,\n");
  const auto m = with_code(r, "label_missing");
  ASSERT_EQ(m.size(), 1u) << all_text(r);  // the plant row may take the whole file
  EXPECT_EQ(m[0].severity, Severity::Error);
  EXPECT_EQ(m[0].line, 2u);
  EXPECT_EQ(m[0].column, "label");
  EXPECT_NE(m[0].reason.find("3 labels (1 (101 points), 2 ("), std::string::npos) << m[0].reason;
  EXPECT_NE(m[0].reason.find("measured as one leaf"), std::string::npos);
}

TEST(DatasetCheck, ALabelNoPointCarriesIsAnErrorListingTheLabels) {
  Fixture f;
  f.dir.write("plant.txt", labelled_plant());
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check("sample_id,path,level,unit,label\nabsent,plant.txt,leaf,m,7\nnolabels,leaf.xyz,leaf,m,2\n");
  const auto a = with_code(r, "label_absent");
  ASSERT_EQ(a.size(), 1u) << all_text(r);
  EXPECT_EQ(a[0].line, 2u);
  EXPECT_EQ(a[0].value, "7");
  EXPECT_NE(a[0].reason.find("no point carries label 7; the file's labels: 1 (101 points), 2"), std::string::npos)
      << a[0].reason;
  const auto n = with_code(r, "label_no_labels");
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].line, 3u);
  EXPECT_NE(n[0].advice.find("label_column (0-based)"), std::string::npos);
}

TEST(DatasetCheck, UnitWordsOtherThanMCmMmAreRefusedEveryBadRowReported) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check(
      "sample_id,path,level,unit\na,leaf.xyz,leaf,metres\nb,leaf.xyz,leaf,m\nc,leaf.xyz,leaf,millimeter\n");
  const auto m = with_code(r, "manifest");
  ASSERT_EQ(m.size(), 2u) << all_text(r);
  EXPECT_EQ(m[0].line, 2u);
  EXPECT_EQ(m[0].column, "unit");
  EXPECT_EQ(m[0].value, "metres");
  EXPECT_EQ(m[0].reason, "expected m, cm or mm");
  EXPECT_EQ(m[1].line, 4u);
  EXPECT_EQ(m[1].value, "millimeter");
  // The good row between them was still checked (and the reader refuses
  // the same words in a run).
  EXPECT_EQ(r.extents.size(), 1u);
  EXPECT_THROW((void)read_dataset(f.dir.path()), Error);
}

TEST(DatasetCheck, MissingFilesDuplicateIdsAndNonFiniteTruthAreErrors) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check(
      "sample_id,path,level,unit,leaf_length\n"
      "a,leaf.xyz,leaf,m,0.12\n"
      "gone,sub/none.ply,leaf,m,0.1\n"
      "a,leaf.xyz,leaf,m,0.12\n"
      "n,leaf.xyz,leaf,m,nan\n");
  const auto file = with_code(r, "file");
  ASSERT_EQ(file.size(), 1u) << all_text(r);
  EXPECT_EQ(file[0].line, 3u);
  EXPECT_EQ(file[0].column, "path");
  EXPECT_NE(file[0].value.find("sub/none.ply"), std::string::npos);
  EXPECT_NE(file[0].advice.find("relative to the manifest's folder"), std::string::npos);
  const auto m = with_code(r, "manifest");
  ASSERT_EQ(m.size(), 2u) << all_text(r);
  EXPECT_EQ(m[0].line, 4u);
  EXPECT_EQ(m[0].reason, "duplicate sample id");
  EXPECT_EQ(m[1].line, 5u);
  EXPECT_EQ(m[1].column, "leaf_length");
  EXPECT_EQ(m[1].value, "nan");
}

TEST(DatasetCheck, TruthOfTheOtherLevelAndMisspeltColumnsAreWarnings) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check(
      "sample_id,path,level,unit,leaf_lenght,height_relative\na,leaf.xyz,leaf,m,0.12,0.3\nb,leaf.xyz,plant,m,,0.3\n");
  const auto lt = with_code(r, "level_trait");
  ASSERT_EQ(lt.size(), 1u) << all_text(r);
  EXPECT_EQ(lt[0].severity, Severity::Warning);
  EXPECT_EQ(lt[0].column, "height_relative");
  EXPECT_EQ(lt[0].line, 2u);
  EXPECT_NE(lt[0].reason.find("1 leaf rows have a value of height_relative, a plant trait"), std::string::npos);
  const auto u = with_code(r, "unknown_column");
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].column, "leaf_lenght");
  EXPECT_EQ(u[0].advice, "did you mean leaf_length?");
  EXPECT_EQ(r.errors(), 0u) << all_text(r);
}

TEST(DatasetCheck, AnglesOutsideTheirDefinitionAndRadiansAreFound) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  auto r = f.check("sample_id,path,level,unit,leaf_inclination\na,leaf.xyz,leaf,m,95\n");
  ASSERT_EQ(with_code(r, "angle_range").size(), 1u) << all_text(r);
  EXPECT_EQ(with_code(r, "angle_range")[0].severity, Severity::Error);
  r = f.check("sample_id,path,level,unit,leaf_inclination\na,leaf.xyz,leaf,m,0.3\nb,leaf.xyz,leaf,cm,1.2\n"
              "c,leaf.xyz,leaf,mm,0.9\n");
  EXPECT_EQ(with_code(r, "angle_radians").size(), 1u) << all_text(r);
}

TEST(DatasetCheck, OneFileReadInTwoUnitsIsAnError) {
  Fixture f;
  f.dir.write("leaf.xyz", ellipse_leaf(0.12, 0.05, 1.0));
  const auto r = f.check("sample_id,path,level,unit\na,leaf.xyz,leaf,m\nb,./leaf.xyz,leaf,cm\n");
  const auto c = with_code(r, "unit_conflict");
  ASSERT_EQ(c.size(), 1u) << all_text(r);
  EXPECT_EQ(c[0].line, 3u);
  EXPECT_NE(c[0].reason.find("line 2 reads the same file in m"), std::string::npos);
}

TEST(DatasetCheck, KeyPointsTypedInTheFilesUnitAreFound) {
  Fixture f;
  f.dir.write("leaf_mm.xyz", ellipse_leaf(0.12, 0.05, 1000.0));
  const double c = std::cos(0.35) * 56.0, z = std::sin(0.35) * 56.0;
  const auto r = f.check(fmt::format("sample_id,path,level,unit,keypoint_tip\na,leaf_mm.xyz,leaf,mm,{} 0 {}\n", c, z));
  const auto k = with_code(r, "key_point");
  ASSERT_EQ(k.size(), 1u) << all_text(r);
  EXPECT_EQ(k[0].column, "keypoint_tip");
  EXPECT_NE(k[0].advice.find("it looks typed in mm"), std::string::npos) << k[0].advice;
}

TEST(DatasetCheck, NoDatasetToCheckThrows) {
  test::TempDir dir;
  EXPECT_THROW((void)check_dataset(dir.path()), Error);
  EXPECT_THROW((void)check_dataset(dir.path() / "none"), Error);
  dir.write("manifest.csv", "sample_id,path,level\na,b,leaf\n");
  EXPECT_THROW((void)check_dataset(dir.path()), Error);
}

TEST(DatasetCheck, FindingTextNamesTheManifestLineColumnValueAndFile) {
  CheckFinding f{Severity::Error, "truth_unit", "/d/manifest.csv", 3, "leaf_area", "150", "s1", "/d/s1.ply",
                 "too big", "divide"};
  EXPECT_EQ(finding_text(f),
            "error: /d/manifest.csv:3: column leaf_area = '150' (sample s1, file /d/s1.ply): too big\n  fix: divide");
}

}  // namespace
}  // namespace tb
