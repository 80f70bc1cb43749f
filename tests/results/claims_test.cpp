// Findings that cannot drift from their files (issue 17, point 1): a number
// in a findings or README text under results/ carries, right after it (a
// unit word between is allowed: up to 16 characters, no digit, no '<'), a
// reference to the file and cell it comes from, as an HTML comment that
// Markdown does not show:
//
//   3.24 %<!-- ref: maranta-area/run/summary.csv | method=area.gpt_mesh,trait=leaf_area | mape -->
//   0.6<!-- ref: maize-sim-to-real/same-design/twin.json | /0/kendall_tau_b -->
//   7.45<!-- ref: maize-sim-to-real/calibrate.txt | re:real: .* median ([0-9.]+) \( -->
//   140 cm²<!-- ref: maize-polycam/summary.csv | method=area.gpt_mesh,trait=leaf_area | mae | x10000 -->
//   0.946<!-- ref: paper:lettuce-kinect_table3_fits.csv | y=reference_total_leaf_area | published_r2 -->
//
// CSV: the one row whose cells match every key=value, its column; JSON: a
// JSON pointer; `re:REGEX` (any file, a CSV's details cell too): the first
// capture group of the first match of the regular expression in the file
// (`\x7c` for a `|` inside it, `\x3e` for a `>`: a comment holds neither).
// An optional last field `xF` multiplies the
// file's value (unit conversion). Paths are relative to results/ (`../`
// reaches the repository, e.g. the benchmark times its README records); a path
// `paper:FILE` is one of the papers' tables, found through
// $TRAITBENCH_PAPER_TABLES or ../shared/paper-tables (tests/support/
// shared_data.hpp); where that folder is absent the paper references are
// skipped, with a message. The test reads every reference and fails when a
// file, row or cell is missing, or when the number as printed differs from
// the file's value rounded to the printed digits.
//
// Claims.EveryNumberInTheProseIsReferenced fails on a number that carries
// neither a reference nor an explicit exemption, and prints file:line and
// the token of each. The rule:
//
// - The texts: every .md under results/ except the generated ones
//   (report.md, and the select.md / twin.md that `traitbench select` and
//   `traitbench twin` write).
// - The prose is the text outside fenced and indented code blocks (an
//   indented block follows a blank line and no list item), inline code spans
//   (which may run over lines, not over a blank line),
//   HTML comments, link targets `](...)`, URLs, and a table's header row
//   (the row above its `| --- |` line: column labels).
// - A number is a run of digits (thousands separated by commas allowed)
//   with an optional decimal part that is not part of a word: not
//   preceded by a letter, digit, '_', or by a '-' that follows a letter
//   ("II-G-1", "corn-tof-v3"), and not followed by a letter, except a
//   single 'x' that ends the word ("2.1x", a factor). So identifiers,
//   file names, commit hashes that start with a digit ("1f1b57d"),
//   "3D", "r1", "k2" are not numbers; "−3.93", "20/44", "0.5°" are.
// - Not measurements, and so exempt: ordered-list markers ("3. " at a
//   line's start), dates (2026-12-25), dotted section
//   numbers of three or more parts (2.1.4), and a number right after
//   "Table(s)", "Fig./Figs./Figure(s)", "eq./eqs./Eq.", "Alg.", "§",
//   "issue(s)", "ref./refs.", "section(s)" (a section number may have
//   decimals: "§2.4"; ranges and lists of integers: "43-44", "3 and 4"),
//   a bracketed citation ("[43]"),
//   and the labels of data items and random streams: "sample(s)",
//   "plant(s)", "leaf", "day(s)", "seed" ("sample 2", "plants 1-2",
//   "day 28": names, not measurements).
// - Any other number is followed by `<!-- ref: ... -->` or by
//   `<!-- noref: REASON -->` (a deliberate unreferenced number: a paper's
//   parameter, an experiment's design, a test's analytic case; the reason
//   visible in the text, and not empty).
// - A text whose numbers come from runs that were not committed says so at
//   its top and carries `<!-- noref-file: REASON -->` (the two ABLATION.md
//   files: their numbers come from /tmp runs, as their first paragraph
//   says); its references, if any, are still checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "core/csv.hpp"
#include "support/paths.hpp"
#include "support/shared_data.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// The referenced value, or a message saying why there is none.
struct Lookup {
  double value = 0.0;
  std::string error;
};

constexpr const char* kPaper = "paper:";

bool is_paper_ref(const std::string& ref) { return trim(ref).rfind(kPaper, 0) == 0; }

// `results` resolves the paths; `papers` the `paper:` ones.
Lookup lookup(const fs::path& results, const fs::path& papers, const std::string& ref) {
  auto fields = split(ref, '|');
  double scale = 1.0;
  if (fields.size() >= 2 && fields.back().size() > 1 && fields.back()[0] == 'x') {
    try {
      scale = std::stod(fields.back().substr(1));
      fields.pop_back();
    } catch (const std::exception&) {
    }
  }
  if (fields.size() < 2) return {0.0, "expected 'FILE | selector'"};
  const bool paper = fields[0].rfind(kPaper, 0) == 0;
  const fs::path file = paper ? papers / trim(fields[0].substr(std::char_traits<char>::length(kPaper)))
                              : results / fields[0];
  if (!fs::exists(file)) return {0.0, "no file " + fields[0]};
  const auto ext = file.extension().string();
  const bool regex = fields[1].rfind("re:", 0) == 0;  // any file, CSV and JSON included
  try {
    if (ext == ".csv" && !regex) {
      if (fields.size() != 3) return {0.0, "a CSV reference is 'FILE | key=value,... | column'"};
      const tb::CsvTable t = tb::read_csv(file);
      const int col = t.column(fields[2]);
      if (col < 0) return {0.0, "no column '" + fields[2] + "' in " + fields[0]};
      std::vector<std::pair<int, std::string>> keys;
      for (const auto& kv : split(fields[1], ',')) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) return {0.0, "expected key=value, got '" + kv + "'"};
        const int k = t.column(kv.substr(0, eq));
        if (k < 0) return {0.0, "no column '" + kv.substr(0, eq) + "' in " + fields[0]};
        keys.emplace_back(k, kv.substr(eq + 1));
      }
      const std::vector<std::string>* hit = nullptr;
      for (const auto& row : t.rows) {
        bool all = true;
        for (const auto& [k, v] : keys) all = all && row[static_cast<std::size_t>(k)] == v;
        if (!all) continue;
        if (hit) return {0.0, "more than one row of " + fields[0] + " matches '" + fields[1] + "'"};
        hit = &row;
      }
      if (!hit) return {0.0, "no row of " + fields[0] + " matches '" + fields[1] + "'"};
      return {std::stod((*hit)[static_cast<std::size_t>(col)]) * scale, ""};
    }
    if (ext == ".json" && !regex) {
      const auto j = nlohmann::json::parse(read_all(file));
      const auto ptr = nlohmann::json::json_pointer(fields[1]);
      if (!j.contains(ptr)) return {0.0, "no " + fields[1] + " in " + fields[0]};
      if (!j.at(ptr).is_number()) return {0.0, fields[1] + " in " + fields[0] + " is not a number"};
      return {j.at(ptr).get<double>() * scale, ""};
    }
    if (!regex) return {0.0, "a text reference is 'FILE | re:REGEX' with one group"};
    const std::string text = read_all(file);
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(fields[1].substr(3))) || m.size() < 2)
      return {0.0, "the expression matches nothing in " + fields[0]};
    return {std::stod(m[1].str()) * scale, ""};
  } catch (const std::exception& e) {
    return {0.0, std::string("cannot read: ") + e.what()};
  }
}

std::vector<fs::path> findings_texts(const fs::path& results) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    if (!e.is_regular_file() || e.path().extension() != ".md") continue;
    const auto name = e.path().filename().string();
    // Texts people write; reports are generated from the run and need no references.
    if (name != "report.md" && name != "select.md" && name != "twin.md") out.push_back(e.path());
  }
  return out;
}

// A number (− or - sign, thousands separated by commas or not, decimals), up
// to 16 characters of unit, the reference.
const std::regex& claim_pattern() {
  static const std::regex claim(
      R"(((?:−|-)?)((?:[0-9]{1,3}(?:,[0-9]{3})+|[0-9]+)(?:\.[0-9]+)?)([^<0-9\n]{0,16})<!-- ref: ([^>]*?) -->)");
  return claim;
}

// Checks every reference of the texts, the paper ones or the others.
void check_references(bool paper_refs) {
  const fs::path results = fs::path(tb::test::source_dir()) / "results";
  const fs::path papers = tb::test::paper_tables_root();
  if (paper_refs && !fs::is_directory(papers))
    GTEST_SKIP() << "no paper tables at " << papers << " (set TRAITBENCH_PAPER_TABLES): the paper: references are not checked";
  std::vector<std::string> problems;
  std::size_t checked = 0;
  for (const auto& path : findings_texts(results)) {
    const std::string text = read_all(path);
    const std::string rel = fs::relative(path, results).string();
    for (auto it = std::sregex_iterator(text.begin(), text.end(), claim_pattern()); it != std::sregex_iterator();
         ++it) {
      const auto& m = *it;
      if (is_paper_ref(m[4].str()) != paper_refs) continue;
      ++checked;
      std::string shown = m[2].str();
      std::erase(shown, ',');
      const double printed = (m[1].length() ? -1.0 : 1.0) * std::stod(shown);
      const auto dot = shown.find('.');
      const int decimals = dot == std::string::npos ? 0 : static_cast<int>(shown.size() - dot - 1);
      const Lookup l = lookup(results, papers, m[4].str());
      const auto line = 1 + std::count(text.begin(), text.begin() + m.position(0), '\n');
      const std::string where = rel + ":" + std::to_string(line) + ": \"" +
                                m[0].str().substr(0, m[1].length() + m[2].length() + m[3].length()) + "\"";
      if (!l.error.empty()) {
        problems.push_back(where + ": " + l.error);
        continue;
      }
      const double half = 0.5 * std::pow(10.0, -decimals);
      if (!(std::abs(l.value - printed) <= half * (1 + 1e-9)))
        problems.push_back(where + ": the file says " + std::to_string(l.value));
    }
  }
  EXPECT_GT(checked, 0u) << "no referenced number under results/";
  std::string all;
  for (const auto& p : problems) all += "\n  " + p;
  EXPECT_TRUE(problems.empty()) << problems.size() << " of " << checked
                                << " referenced numbers disagree with their files:" << all;
}

TEST(Claims, EveryReferencedNumberMatchesItsFile) { check_references(false); }

TEST(Claims, EveryPaperNumberMatchesThePaperTables) { check_references(true); }

// --- The unreferenced-number rule (the header) -----------------------------

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_word(char c) { return is_digit(c) || is_letter(c) || c == '_'; }

// Blanks [b, e) of s, keeping the line breaks (so positions and lines stay).
void blank(std::string& s, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i < e && i < s.size(); ++i)
    if (s[i] != '\n') s[i] = ' ';
}

void blank_all(std::string& s, const std::regex& re) {
  const std::string copy = s;
  for (auto it = std::sregex_iterator(copy.begin(), copy.end(), re); it != std::sregex_iterator(); ++it)
    blank(s, static_cast<std::size_t>(it->position(0)), static_cast<std::size_t>(it->position(0) + it->length(0)));
}

// The text with everything that is not prose, and the exempt numbers, blanked.
std::string prose_of(const std::string& text) {
  std::string s = text;
  // Fenced code blocks, line by line.
  {
    std::size_t pos = 0;
    bool in_fence = false;
    std::string fence;
    while (pos < s.size()) {
      const auto end = std::min(s.find('\n', pos), s.size());
      const std::string line = trim(s.substr(pos, end - pos));
      const bool marker = line.rfind("```", 0) == 0 || line.rfind("~~~", 0) == 0;
      if (!in_fence && marker) {
        in_fence = true;
        fence = line.substr(0, 3);
      } else if (in_fence && marker && line.substr(0, 3) == fence) {
        in_fence = false;
        blank(s, pos, end);
      }
      if (in_fence) blank(s, pos, end);
      pos = end + 1;
    }
  }
  // Indented code blocks: lines indented by four spaces or a tab after a
  // blank line, where the paragraph before is neither a list item nor
  // indented (there the indent continues the item), to the first line that
  // is neither indented nor blank.
  {
    std::vector<std::pair<std::size_t, std::size_t>> lines;  // [begin, end)
    for (std::size_t pos = 0; pos <= s.size();) {
      const auto end = std::min(s.find('\n', pos), s.size());
      lines.emplace_back(pos, end);
      pos = end + 1;
    }
    const auto line = [&](std::size_t i) { return s.substr(lines[i].first, lines[i].second - lines[i].first); };
    const auto indented = [](const std::string& l) { return l.rfind("    ", 0) == 0 || l.rfind("\t", 0) == 0; };
    const auto is_blank = [](const std::string& l) { return l.find_first_not_of(" \t") == std::string::npos; };
    static const std::regex list_item(R"(^[ \t]*([-*+]|[0-9]+[.)])[ \t])");
    bool in_code = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string l = line(i);
      if (in_code) {
        if (indented(l) || is_blank(l)) {
          blank(s, lines[i].first, lines[i].second);
          continue;
        }
        in_code = false;
      }
      if (!indented(l) || i == 0 || !is_blank(line(i - 1))) continue;
      std::size_t k = i - 1;
      while (k > 0 && is_blank(line(k))) --k;
      const std::string prev = line(k);
      const bool continues_item =
          !is_blank(prev) && (prev[0] == ' ' || prev[0] == '\t' || std::regex_search(prev, list_item));
      if (!continues_item) {
        in_code = true;
        blank(s, lines[i].first, lines[i].second);
      }
    }
  }
  static const std::regex comment(R"(<!--[\s\S]*?-->)");
  static const std::regex code_span(R"((`+)(?:(?!\n[ \t]*\n)[^`])+?\1)");
  static const std::regex link_or_url(R"(\]\([^)\n]*\)|<https?://[^>\n]*>|https?://[^\s)>]+)");
  static const std::regex header_row(R"((^|\n)([ \t]*\|[^\n]*)(?=\n[ \t]*\|(?:[ \t]*:?-+:?[ \t]*\|)+[ \t]*(\n|$)))");
  static const std::regex date(R"(\b[0-9]{4}-[0-9]{2}-[0-9]{2}\b)");
  static const std::regex dotted(R"([0-9]+(?:\.[0-9]+){2,})");
  static const std::regex label(
      R"((?:\b(?:Tables?|Figs?\.|Figures?|[Ee]qs?\.|Alg\.|[Ii]ssues?|refs?\.|[Ss]ections?|[Ss]amples?|[Pp]lants?|[Ll]eaf|[Dd]ays?|[Ss]eed)|§)[ \t]*[0-9]+(?:\.[0-9]+)*(?!\.?[0-9])(?:[ \t]*(?:-|–|,|and)[ \t]*[0-9]+(?!\.?[0-9]))*)");
  static const std::regex citation(R"(\[[0-9]+(?:[,–-][0-9]+)*\](?!\())");
  blank_all(s, comment);
  blank_all(s, code_span);
  blank_all(s, link_or_url);
  {
    const std::string copy = s;
    for (auto it = std::sregex_iterator(copy.begin(), copy.end(), header_row); it != std::sregex_iterator(); ++it)
      blank(s, static_cast<std::size_t>(it->position(2)), static_cast<std::size_t>(it->position(2) + it->length(2)));
  }
  static const std::regex list_marker(R"((^|\n)[ \t]*[0-9]+[.)](?=[ \t]))");
  blank_all(s, list_marker);
  blank_all(s, date);
  blank_all(s, dotted);
  blank_all(s, label);
  blank_all(s, citation);
  return s;
}

struct Token {
  std::size_t begin = 0, end = 0;
};

// The numbers of the prose, as the header defines them.
std::vector<Token> numbers_of(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (!is_digit(s[i]) || (i > 0 && (is_word(s[i - 1]) || s[i - 1] == '.'))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && is_digit(s[j])) ++j;
    // Thousands: 1-3 digits, then groups of ",ddd" not followed by a digit.
    if (j - i <= 3)
      while (j + 3 < s.size() && s[j] == ',' && is_digit(s[j + 1]) && is_digit(s[j + 2]) && is_digit(s[j + 3]) &&
             (j + 4 >= s.size() || !is_digit(s[j + 4])))
        j += 4;
    if (j + 1 < s.size() && s[j] == '.' && is_digit(s[j + 1])) {
      ++j;
      while (j < s.size() && is_digit(s[j])) ++j;
    }
    const Token t{i, j};
    i = j;
    if (t.begin >= 2 && s[t.begin - 1] == '-' && is_letter(s[t.begin - 2])) continue;  // II-G-1, corn-tof-v3
    if (t.end < s.size() && is_letter(s[t.end])) {
      const bool factor = s[t.end] == 'x' && (t.end + 1 >= s.size() || !is_word(s[t.end + 1]));
      if (!factor) continue;  // 3D, 1f1b57d
    }
    out.push_back(t);
  }
  return out;
}

// A reference or an exemption right after a number (a unit between).
const std::regex& marker_pattern() {
  static const std::regex marker(R"([^<0-9\n]{0,16}<!-- (ref: [^>]*?|noref: [^>]*?[^ >][^>]*?) -->)");
  return marker;
}

TEST(Claims, EveryNumberInTheProseIsReferenced) {
  const fs::path results = fs::path(tb::test::source_dir()) / "results";
  std::vector<std::string> problems;
  std::size_t numbers = 0, referenced = 0, exempted = 0;
  for (const auto& path : findings_texts(results)) {
    const std::string text = read_all(path);
    const std::string rel = fs::relative(path, results).generic_string();
    const bool file_exempt = std::regex_search(text, std::regex(R"(<!-- noref-file: [^>]*[^ >][^>]* -->)"));
    const std::string prose = prose_of(text);
    std::vector<std::string> offending;
    for (const auto& t : numbers_of(prose)) {
      ++numbers;
      std::smatch m;
      const auto from = text.begin() + static_cast<std::ptrdiff_t>(t.end);
      if (std::regex_search(from, text.end(), m, marker_pattern(), std::regex_constants::match_continuous)) {
        (m[1].str().rfind("ref:", 0) == 0 ? referenced : exempted)++;
        continue;
      }
      if (file_exempt) {
        ++exempted;
        continue;
      }
      const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(t.begin), '\n');
      offending.push_back(rel + ":" + std::to_string(line) + ": " + text.substr(t.begin, t.end - t.begin));
    }
    problems.insert(problems.end(), offending.begin(), offending.end());
  }
  EXPECT_GT(referenced, 0u);
  std::string all;
  for (const auto& p : problems) all += "\n  " + p;
  EXPECT_TRUE(problems.empty()) << numbers << " numbers in the prose (" << referenced << " referenced, " << exempted
                                << " exempted); unreferenced (file:line: number):" << all;
}

// The rule itself, on made-up prose: what counts as a number and what not.
TEST(Claims, TheNumberRuleFindsWhatItShould) {
  const std::string text =
      "| method | Maranta 1 / 2 |\n| --- | --- |\n"
      "MAPE 3.24 %<!-- ref: a.csv | k=v | mape --> and 7.01 % and −3.93, 2.1x, 20/44, 140,696 points.\n"
      "Table 3, eq. 6, §3, Fig. 6, issue 17, refs. 43-44, 2.1.4, 2026-12-25, II-G-1, corn-tof-v3, r1, 3D,\n"
      "commit 1f1b57d, `--count 3`, [a](b/c2.md), <!-- 9 --> and λ = 3<!-- noref: the paper's value -->.\n"
      "```\n42\n```\n";
  const std::string prose = prose_of(text);
  std::vector<std::string> bare;
  for (const auto& t : numbers_of(prose)) {
    std::smatch m;
    if (!std::regex_search(text.begin() + static_cast<std::ptrdiff_t>(t.end), text.end(), m, marker_pattern(),
                            std::regex_constants::match_continuous))
      bare.push_back(text.substr(t.begin, t.end - t.begin));
  }
  EXPECT_EQ(bare, (std::vector<std::string>{"7.01", "3.93", "2.1", "20", "44", "140,696"}));
  // An empty reason is no exemption.
  std::smatch m;
  const std::string empty = " %<!-- noref:  -->";
  EXPECT_FALSE(std::regex_search(empty.cbegin(), empty.cend(), m, marker_pattern(), std::regex_constants::match_continuous));
}

}  // namespace
