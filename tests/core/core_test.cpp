// Core types: the trait table, units, CSV, atomic files, seeded randomness.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/parse.hpp"
#include "core/random.hpp"
#include "core/traits.hpp"
#include "core/units.hpp"

namespace fs = std::filesystem;
using namespace tb;

TEST(CoreTraits, TableIsIndexedByEnumAndIdsAreUnique) {
  std::set<std::string_view> ids;
  for (std::size_t i = 0; i < all_traits().size(); ++i) {
    const auto& t = all_traits()[i];
    EXPECT_EQ(static_cast<std::size_t>(t.trait), i) << t.id;
    EXPECT_TRUE(ids.insert(t.id).second) << "duplicate " << t.id;
    EXPECT_FALSE(t.definition.empty()) << t.id;
    EXPECT_EQ(parse_trait(t.id), t.trait);
  }
  EXPECT_EQ(all_traits().size(), 16u);
}

TEST(CoreTraits, UnitsFollowQuantities) {
  EXPECT_EQ(si_unit(trait_info(Trait::LeafArea).quantity), "m2");
  EXPECT_EQ(si_unit(trait_info(Trait::VolumeTissue).quantity), "m3");
  EXPECT_EQ(si_unit(trait_info(Trait::LeafInclination).quantity), "deg");
  EXPECT_EQ(si_unit(trait_info(Trait::StemMinorAxis).quantity), "m");
  EXPECT_EQ(length_power(Quantity::Volume), 3);
}

TEST(CoreTraits, UnknownTraitListsKnownOnes) {
  try {
    (void)parse_trait("leaf_lenght");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
    EXPECT_NE(std::string(e.what()).find("leaf_lenght"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("leaf_length"), std::string::npos);
  }
}

TEST(CoreUnits, ParseAndScale) {
  EXPECT_EQ(parse_length_unit("mm"), LengthUnit::Millimetre);
  EXPECT_DOUBLE_EQ(metres_per(LengthUnit::Centimetre), 0.01);
  EXPECT_THROW((void)parse_length_unit("inch"), Error);
  // One spelling per unit, the one the message lists (issue 14: "metres"
  // was accepted while the message said only m, cm or mm are).
  for (const char* longer : {"metres", "meter", "millimetre", "centimeter", "M", "MM", " m"}) {
    try {
      (void)parse_length_unit(longer);
      ADD_FAILURE() << longer << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("known: m, cm, mm"), std::string::npos) << e.what();
    }
  }
}

TEST(CoreGeometry, ValidateCatchesAttributeMismatch) {
  PointCloud c;
  c.points = {Vec3::Zero(), Vec3::Ones()};
  c.labels = {1};
  EXPECT_THROW(c.validate("test cloud"), Error);
  c.labels = {1, 2};
  EXPECT_NO_THROW(c.validate("test cloud"));
  const auto s = c.subset({1});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.labels[0], 2);
}

TEST(CoreGeometry, MeshAreaAndBadIndex) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.faces = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_DOUBLE_EQ(m.area(), 1.0);
  m.faces.push_back({0, 1, 4});
  EXPECT_THROW(m.validate("mesh"), Error);
}

TEST(CoreCsv, QuotesCrLfBlankLinesAndBom) {
  const auto t = parse_csv("\xEF\xBB\xBF" "a,b,c\r\n1,\"x,y\",\"he said \"\"hi\"\"\"\r\n\r\n2,,3\n", "mem");
  ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "x,y");
  EXPECT_EQ(t.rows[0][2], "he said \"hi\"");
  EXPECT_EQ(t.rows[1][1], "");
  EXPECT_EQ(t.line_numbers[1], 4u);
  EXPECT_EQ(t.column("c"), 2);
  EXPECT_EQ(t.column("z"), -1);
}

TEST(CoreCsv, ErrorsNameTheLine) {
  try {
    (void)parse_csv("a,b\n1,2\n3\n", "m.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.csv: line 3 has 1 fields"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_csv("", "empty.csv"), Error);
  EXPECT_THROW((void)parse_csv("a\n\"open\n", "q.csv"), Error);
}

TEST(CoreCsv, FieldQuotingRoundTrips) {
  for (std::string s : {"plain", "a,b", "say \"x\"", "line\nbreak", " padded "}) {
    const auto t = parse_csv("h\n" + csv_field(s) + "\n", "rt");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0][0], s);
  }
}

TEST(CoreAtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "tb_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomic(dir / "out.txt", "first");
  write_file_atomic(dir / "out.txt", "second, longer");
  std::ifstream in(dir / "out.txt");
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "second, longer");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  EXPECT_THROW(write_file_atomic(dir / "missing_dir" / "x.txt", "x"), Error);
  fs::remove_all(dir);
}

TEST(CoreRandom, SameSeedSameStreamAndUnbiasedRanges) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(Rng(42).uniform(), c.uniform());
  // The stream is mt19937_64's (fully specified by the standard) turned into
  // doubles by the top 53 bits: pinned here, because a change would change
  // every synthetic dataset and bootstrap interval.
  std::mt19937_64 reference(1);
  EXPECT_EQ(Rng(1).uniform(), static_cast<double>(reference() >> 11) * 0x1.0p-53);
  std::mt19937_64 standard_check;  // default seed 5489
  standard_check.discard(9999);
  EXPECT_EQ(standard_check(), 9981545732273789042ull);
  std::vector<int> counts(5, 0);
  Rng r(7);
  for (int i = 0; i < 50000; ++i) ++counts[r.below(5)];
  for (int k : counts) EXPECT_NEAR(k, 10000, 400);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 100000; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / 1e5, 0.0, 0.02);
  EXPECT_NEAR(sum2 / 1e5, 1.0, 0.02);
}

TEST(CoreRandom, DerivedSeedsDependOnEveryPart) {
  EXPECT_EQ(derive_seed(1, "a", "b"), derive_seed(1, "a", "b"));
  EXPECT_NE(derive_seed(1, "a", "b"), derive_seed(2, "a", "b"));
  EXPECT_NE(derive_seed(1, "ab", "c"), derive_seed(1, "a", "bc"));
  EXPECT_NE(derive_seed(1, "a", "b"), derive_seed(1, "b", "a"));
}

TEST(CoreAtomicFile, AFailedWriteLeavesTheTargetAsItWas) {
  const fs::path dir = fs::temp_directory_path() / "tb_atomic_fail_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "target_is_a_folder" / "inside");
  // rename() cannot replace a non-empty directory: the write fails after the
  // temporary is complete, which must then be removed.
  EXPECT_THROW(write_file_atomic(dir / "target_is_a_folder", "content"), Error);
  EXPECT_TRUE(fs::is_directory(dir / "target_is_a_folder" / "inside"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";
  fs::remove_all(dir);
}

TEST(CoreParse, WholeTokensOnly) {
  double d = 0;
  EXPECT_TRUE(parse_double("+1.5", d));
  EXPECT_EQ(d, 1.5);
  EXPECT_FALSE(parse_double("1.5x", d));
  EXPECT_FALSE(parse_double("", d));
  EXPECT_FALSE(parse_double("1,5", d));
  int i = 0;
  EXPECT_TRUE(parse_int("-7", i));
  EXPECT_EQ(i, -7);
  EXPECT_FALSE(parse_int("1e10", i));
  EXPECT_FALSE(parse_int("2.5", i));
  std::uint64_t u = 0;
  EXPECT_FALSE(parse_uint64("-1", u));
  EXPECT_FALSE(parse_uint64("18446744073709551616", u));
  EXPECT_TRUE(parse_uint64("18446744073709551615", u));
  EXPECT_EQ(trim("  a b \t"), "a b");
}
