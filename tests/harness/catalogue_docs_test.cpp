// docs/catalogue.md is generated from the catalogues and their options
// tables; this test fails when the committed file is out of date (an option
// added, a range or a source changed without regenerating it).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "harness/catalogue_docs.hpp"
#include "support/shared_data.hpp"

TEST(CatalogueDocs, CommittedFileIsCurrent) {
  const auto path = tb::test::repository_root() / "docs" / "catalogue.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing " << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == tb::catalogue_markdown())
      << path << " is out of date: regenerate it with `build/harness/traitbench list docs > docs/catalogue.md`";
}

TEST(CatalogueDocs, ListingsCarryEveryOption) {
  const std::string methods = tb::methods_listing(true);
  EXPECT_NE(methods.find("area.facet_delaunay\tleaf\tleaf_area\t"), std::string::npos);
  EXPECT_NE(methods.find("  neighbours\tinteger\t150\t[3, 1000]\t"), std::string::npos);
  const std::string plain = tb::methods_listing(false);
  EXPECT_EQ(plain.find("  neighbours"), std::string::npos);  // the contract's listing, one line per method
  EXPECT_NE(tb::stages_listing(true).find("seg.stem_don\t"), std::string::npos);
}
