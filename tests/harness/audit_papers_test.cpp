// The audit's paper knowledge as data (harness/audit_papers.hpp): the
// built-in file read, its patterns, an audit.yaml beside the tables taking
// its place, and a bad file refused with its name, line and key.
#include "harness/audit_papers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/audit.hpp"
#include "harness/embedded_files.hpp"
#include "support/errors.hpp"
#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace tb;
using tb::test::message_of;

namespace {

const AuditRow* find(const std::vector<AuditRow>& rows, std::string_view table, std::string_view quantity) {
  for (const auto& r : rows)
    if (r.table == table && r.quantity == quantity) return &r;
  return nullptr;
}

std::string builtin_text() { return std::string(embedded_file("harness/audit/papers.yaml").text); }

void replace_once(std::string& text, std::string_view from, std::string_view to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

}  // namespace

TEST(AuditPatterns, ExpandMatchAndShow) {
  const auto lookup = [](const std::string& name) { return name == "trait" ? std::string("stem_height") : "?" + name; };
  EXPECT_EQ(expand_pattern("{trait} plant {plant}", lookup), "stem_height plant ?plant");
  EXPECT_EQ(expand_pattern("no names", lookup), "no names");
  const auto m = match_pattern("leaf_angle_{method}", "leaf_angle_plane_fit");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->at("method"), "plane_fit");
  EXPECT_FALSE(match_pattern("leaf_angle_{method}", "stem_height").has_value());
  EXPECT_FALSE(match_pattern("leaf_angle_{method}", "leaf_angle_").has_value());  // a name is never empty
  // As many characters as it can: the species of "maranta_arundinacea_2".
  const auto split = match_pattern("{species}_{sample}", "maranta_arundinacea_2");
  ASSERT_TRUE(split.has_value());
  EXPECT_EQ(split->at("species"), "maranta_arundinacea");
  EXPECT_EQ(split->at("sample"), "2");
  // Names are letters, digits and underscores: a comma is no method.
  EXPECT_TRUE(match_pattern("{method} over both samples", "facet_delaunay over both samples").has_value());
  EXPECT_FALSE(match_pattern("{method} over both samples", "m, over both samples").has_value());
  EXPECT_TRUE(match_pattern("a.b (c)", "a.b (c)").has_value());  // literal parts are literal
  EXPECT_FALSE(match_pattern("a.b", "axb").has_value());
  EXPECT_EQ(pattern_for_reader("{method} over both samples"), "<method> over both samples");
}

TEST(AuditPapers, TheBuiltInKnowledge) {
  const AuditPlan& plan = builtin_audit_plan();
  EXPECT_EQ(plan.source, "harness/audit/papers.yaml");
  ASSERT_EQ(plan.papers.size(), 3u);
  EXPECT_EQ(plan.papers[0].paper, "corn-tof");
  EXPECT_EQ(plan.papers[1].paper, "corn-kinect");
  EXPECT_EQ(plan.papers[2].paper, "mvs-ornamentals");
  const auto& tof = std::get<AuditSummaryCheck>(plan.papers[0].checks[0]);
  EXPECT_EQ(tof.table, "table3_summary");
  EXPECT_EQ(tof.printed, (std::vector<std::string>{"published_mape_pct", "published_r2", "published_p", "n"}));
  ASSERT_EQ(tof.rows.size(), 2u);
  EXPECT_EQ(tof.rows[0].when.at(0).second, "leaf_angle_{method}");
  const AuditKind* r2 = tof.find_kind("r2");
  ASSERT_NE(r2, nullptr);
  EXPECT_EQ(r2->definitions.at(0).definition, "r2: squared Pearson r");
  // corn-kinect's "R^2" is Pearson r: tried first there.
  const auto& ck = std::get<AuditSummaryCheck>(plan.papers[1].checks[0]);
  EXPECT_EQ(ck.find_kind("r2")->definitions.at(0).definition, "pearson_r: Pearson r, not squared");
  EXPECT_EQ(ck.find_kind("accuracy_pct")->summary_cells, (std::vector<std::string>{"published_mape_pct"}));
  const auto& stalk = std::get<AuditRowCheck>(plan.papers[1].checks[1]);
  EXPECT_EQ(stalk.figures.at(1).definitions.at(2).explains_printed, "published_abs_error");
  const auto& mvs = std::get<AuditSummaryCheck>(plan.papers[2].checks[2]);
  EXPECT_EQ(mvs.find_kind("mean_laa")->note, "{method} over both samples");
  EXPECT_EQ(mvs.note_wordings.size(), 3u);
}

// An audit.yaml beside the tables replaces the built-in knowledge: here the
// real tables with one definition renamed, and a toy paper of its own.
TEST(AuditPapers, AnAuditYamlBesideTheTablesReplacesTheBuiltIn) {
  const fs::path tables = tb::test::paper_tables_root();
  if (!fs::is_directory(tables)) GTEST_SKIP() << "no paper tables at " << tables;
  tb::test::TempDir d;
  for (const auto& f : fs::directory_iterator(tables))
    if (f.path().extension() == ".csv") fs::copy_file(f.path(), d.path() / f.path().filename());
  std::string text = builtin_text();
  replace_once(text, "{definition: \"r2: squared Pearson r\", metric: r2}", "{definition: \"squared r, renamed\", metric: r2}");
  text += "  - paper: toy\n"
          "    checks:\n"
          "      - summary: summary\n"
          "        label: \"{trait}\"\n"
          "        printed: [published_mean]\n"
          "        quantity: \"{trait} mean\"\n"
          "        rows: {sheet: rows, where: {trait: \"{trait}\"}, columns: [value]}\n"
          "        kinds:\n"
          "          mean: {try: [{definition: mean of the rows, term: column1}]}\n";
  d.write("audit.yaml", text);
  d.write("toy_summary.csv", "trait,published_mean\nheight,2.5\n");
  d.write("toy_rows.csv", "trait,value\nheight,2\nheight,3\nwidth,9\n");
  const auto rows = audit_paper_tables(d.path());
  const AuditRow* height = find(rows, "table3_summary", "stem_height r2");
  ASSERT_NE(height, nullptr);
  EXPECT_EQ(height->definition, "squared r, renamed");
  EXPECT_TRUE(height->match);
  const AuditRow* toy = find(rows, "summary", "height mean");
  ASSERT_NE(toy, nullptr);
  EXPECT_EQ(toy->paper, "toy");
  EXPECT_TRUE(toy->match);
  EXPECT_DOUBLE_EQ(toy->recomputed, 2.5);
  // Without the file, the built-in knowledge: the same rows as the real tables give.
  fs::remove(d.path() / "audit.yaml");
  EXPECT_EQ(find(audit_paper_tables(d.path()), "table3_summary", "stem_height r2")->definition, "r2: squared Pearson r");
}

TEST(AuditPapers, BadKnowledgeIsRefusedWithFileLineAndKey) {
  const auto error = [](const std::string& text) { return message_of([&] { (void)parse_audit_plan(text, "a.yaml"); }); };
  const std::string head = "papers:\n  - paper: p\n    checks:\n";
  const std::string summary = "      - summary: s\n        label: x\n        printed: [v]\n"
                              "        rows: {sheet: r, columns: [truth, estimate]}\n        kinds:\n";
  EXPECT_EQ(error("paper: p\n"), "audit: a.yaml:1: paper: unknown key");
  EXPECT_EQ(error(head + "      - {label: x}\n"), "audit: a.yaml:4: papers.checks: expected a summary or an each_row check");
  EXPECT_EQ(error(head + summary + "          v: {try: [{definition: d, term: colum1}]}\n"),
            "audit: a.yaml:9: papers.checks.kinds.v.try.term: unknown term 'colum1' (known: column1, column2, column3, "
            "column4, abs_error, signed_error, error_pct_of_truth, error_pct_of_estimate, column3_pct_of_truth, "
            "100_minus_column1)");
  EXPECT_EQ(error(head + summary + "          v: {try: [{definition: d, term: column3}]}\n"),
            "audit: a.yaml:9: papers.checks.kinds.v.try: 'd' reads 3 columns, its rows have 2");
  EXPECT_EQ(error(head + summary + "          v: {try: [{definition: d, metric: r2, count: rows}]}\n"),
            "audit: a.yaml:9: papers.checks.kinds.v.try: needs one of term, metric or count");
  EXPECT_EQ(error(head + summary + "          v: {try: [{definition: d, term: column1, aggregate: median}]}\n"),
            "audit: a.yaml:9: papers.checks.kinds.v.try.aggregate: unknown aggregate 'median' (known: mean, max, "
            "abs_of_mean, mean_of_group_means, max_of_group_means)");
  EXPECT_EQ(error(head + summary + "          v: {colour: red, try: [{definition: d, count: rows}]}\n"),
            "audit: a.yaml:9: papers.checks.kinds.v.colour: unknown key");
  EXPECT_EQ(error(head + "      - summary: s\n        label: \"{open\"\n        printed: [v]\n        kinds: {}\n"),
            "audit: a.yaml:5: papers.checks.label: '{open': a pattern's braces hold a name of letters, digits and "
            "underscores");
  tb::test::TempDir d;
  EXPECT_EQ(message_of([&] { (void)read_audit_plan(d.write("audit.yaml", "papers: 3\n")); }),
            "audit: " + (d.path() / "audit.yaml").string() + ":1: papers: expected a list");
  // A bad audit.yaml beside the tables stops the audit, naming it.
  EXPECT_NE(message_of([&] { (void)audit_paper_tables(d.path()); }).find("audit.yaml:1: papers"), std::string::npos);
}
