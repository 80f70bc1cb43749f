// harness/provenance.hpp: the commit is read with an argument vector, so a
// folder whose name holds a quote, a space or a semicolon is just a folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/build_info.hpp"
#include "harness/provenance.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace tb;

namespace {

bool git_available() { return run_program({"git", "--version"}).has_value(); }

// Runs git in `dir` with a fixed identity; fails the test when git does.
void git(const fs::path& dir, std::vector<std::string> args) {
  std::vector<std::string> argv{"git", "-C", dir.string(), "-c", "user.name=t", "-c", "user.email=t@example.org"};
  argv.insert(argv.end(), args.begin(), args.end());
  ASSERT_TRUE(run_program(argv).has_value()) << args.front();
}

}  // namespace

TEST(Provenance, RunProgramReturnsStdoutOnSuccessOnly) {
  EXPECT_EQ(run_program({"printf", "%s|%s", "it's", "a b"}), "it's|a b");
  EXPECT_FALSE(run_program({"false"}).has_value());
  EXPECT_FALSE(run_program({"traitbench-no-such-program"}).has_value());
  EXPECT_FALSE(run_program({}).has_value());
}

TEST(Provenance, CommitOfAFolderWithAQuoteAndASpace) {
  if (!git_available()) GTEST_SKIP() << "no git on PATH";
  tb::test::TempDir d;
  // Built into a shell string, this name would end the quoted folder and run `touch`.
  const fs::path repo = d.folder("it's a repo'; touch pwned; '");
  git(repo, {"init", "-q"});
  std::ofstream(repo / "file.txt") << "one\n";
  git(repo, {"add", "file.txt"});
  git(repo, {"commit", "-q", "-m", "first"});
  const auto head = run_program({"git", "-C", repo.string(), "rev-parse", "--short=12", "HEAD"});
  ASSERT_TRUE(head.has_value());

  const SourceCommit clean = commit_of(repo);
  EXPECT_EQ(clean.commit + "\n", *head);
  EXPECT_EQ(clean.commit.size(), 12u);
  EXPECT_FALSE(clean.dirty);
  EXPECT_EQ(clean.text(), clean.commit);

  std::ofstream(repo / "file.txt") << "two\n";
  const SourceCommit dirty = commit_of(repo);
  EXPECT_EQ(dirty.commit, clean.commit);
  EXPECT_TRUE(dirty.dirty);
  EXPECT_EQ(dirty.text(), clean.commit + "+uncommitted");
  // An untracked file does not make a checkout dirty.
  git(repo, {"checkout", "-q", "--", "file.txt"});
  std::ofstream(repo / "new.txt") << "new\n";
  EXPECT_FALSE(commit_of(repo).dirty);

  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_FALSE(fs::exists(d.path() / "pwned"));
}

TEST(Provenance, AFolderWithoutGitIsUnknown) {
  tb::test::TempDir d;
  const SourceCommit c = commit_of(d.folder("plain folder"));
  EXPECT_EQ(c.commit, "unknown");
  EXPECT_FALSE(c.dirty);
  EXPECT_EQ(c.text(), "unknown");
  EXPECT_EQ(commit_of(d.path() / "absent").text(), "unknown");
}

TEST(Provenance, SourceCommitIsTheBuildFoldersCommit) {
  EXPECT_EQ(source_commit(), commit_of(build_source_dir()).text());
}
