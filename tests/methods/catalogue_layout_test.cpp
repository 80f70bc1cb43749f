// The house rules, checked on the tree: ids are paths (method `fam.name` in
// methods/fam/name.{hpp,cpp}, tested in tests/methods/fam/name_test.cpp;
// stages likewise under methods/stage/ and tests/methods/stage/, checked in
// tests/methods/stage/stage_test.cpp), each method's test file names its id
// or its function, shared helpers carry names that say what they do, and the
// layering has no back-edge (core includes only core; datasets, methods and
// synthetic only core and themselves; nothing but harness and the tests
// includes harness).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "methods/method.hpp"
#include "methods/stage.hpp"
#include "support/shared_data.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every project include of the sources under `folder`: (file, included path).
std::vector<std::pair<std::string, std::string>> includes_under(const fs::path& root, const std::string& folder) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::regex include(R"re(#include\s+"([a-z_]+/[^"]+)")re");
  for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
    const auto ext = e.path().extension();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    const std::string text = slurp(e.path());
    for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it)
      out.emplace_back(fs::relative(e.path(), root).string(), (*it)[1].str());
  }
  return out;
}

}  // namespace

TEST(CatalogueLayout, EveryMethodHasItsFilesAndItsTest) {
  const fs::path root = tb::test::repository_root();
  for (const auto* m : tb::builtin_methods().all()) {
    const auto dot = m->id.find('.');
    ASSERT_NE(dot, std::string::npos) << m->id << " has no family prefix";
    const std::string fam = m->id.substr(0, dot), name = m->id.substr(dot + 1);
    const fs::path hpp = root / "methods" / fam / (name + ".hpp"), cpp = root / "methods" / fam / (name + ".cpp");
    const fs::path test = root / "tests" / "methods" / fam / (name + "_test.cpp");
    EXPECT_TRUE(fs::exists(hpp)) << m->id << ": missing " << hpp;
    EXPECT_TRUE(fs::exists(cpp)) << m->id << ": missing " << cpp;
    ASSERT_TRUE(fs::exists(test)) << m->id << ": missing its test " << test;
    // The test is about this method: it names the id or the typed function.
    const std::string text = slurp(test), function = fam + "_" + name;
    EXPECT_TRUE(text.find(m->id) != std::string::npos || text.find(function) != std::string::npos)
        << test << " names neither " << m->id << " nor " << function;
  }
}

TEST(CatalogueLayout, SharedHelpersSayWhatTheyDo) {
  const fs::path root = tb::test::repository_root();
  const std::regex vague(R"re(_(support|common|methods|stages|misc|utils?|helpers?)\.(hpp|cpp)$)re");
  for (const auto& e : fs::recursive_directory_iterator(root / "methods"))
    if (e.is_regular_file()) {
      EXPECT_FALSE(std::regex_search(e.path().filename().string(), vague)) << e.path();
    }
}

TEST(CatalogueLayout, LayeringHasNoBackEdge) {
  const fs::path root = tb::test::repository_root();
  const auto allowed = [](const std::string& folder, const std::string& inc) {
    const std::string top = inc.substr(0, inc.find('/'));
    if (folder == "core") return top == "core";
    if (folder == "datasets" || folder == "methods" || folder == "synthetic") return top == "core" || top == folder;
    return true;
  };
  for (const std::string folder : {"core", "datasets", "methods", "synthetic"})
    for (const auto& [file, inc] : includes_under(root, folder))
      EXPECT_TRUE(allowed(folder, inc)) << file << " includes " << inc;
}
