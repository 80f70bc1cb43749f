#include "harness/journal.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

#include "core/error.hpp"

namespace tb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kMagic = "traitbench run";

std::string text(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

std::string header_line(const json& fingerprint) {
  return text(json{{"journal", kMagic}, {"version", 1}, {"fingerprint", fingerprint}}) + "\n";
}

std::FILE* open_or_fail(const fs::path& file, const char* mode) {
  std::FILE* f = std::fopen(file.c_str(), mode);
  if (!f) fail_input(fmt::format("cannot open {}: {}", file.string(), std::strerror(errno)));
  return f;
}

void write_line(std::FILE* f, const fs::path& file, const std::string& line) {
  // One write() per line: a killed run leaves whole lines (and at most one
  // torn last line).
  const int fd = ::fileno(f);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail_input(fmt::format("cannot write {}: {}", file.string(), std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string fingerprint_differences(const json& a, const json& b) {
  std::vector<std::string> out;
  for (const auto& [key, value] : a.items()) {
    if (b.contains(key) && b.at(key) == value) continue;
    if (value.is_primitive() && b.contains(key) && b.at(key).is_primitive())
      out.push_back(fmt::format("{} (journal {}, this run {})", key, value.dump(), b.at(key).dump()));
    else
      out.push_back(key);
  }
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) out.push_back(key);
  std::string s;
  for (const auto& d : out) s += (s.empty() ? "" : "; ") + d;
  return s;
}

Journal::Journal(Journal&& other) noexcept
    : file_(std::move(other.file_)), f_(other.f_), entries_(std::move(other.entries_)) {
  other.f_ = nullptr;
}

Journal::~Journal() {
  if (f_) std::fclose(f_);
}

Journal Journal::start(const fs::path& file, const json& fingerprint) {
  std::FILE* f = open_or_fail(file, "wb");
  Journal j(file, f);
  write_line(f, file, header_line(fingerprint));
  return j;
}

Journal Journal::resume(const fs::path& file, const json& fingerprint) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    fail_usage(fmt::format("--resume: {} does not exist: this folder holds no interrupted run to resume",
                           file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string content = ss.str();
  std::size_t pos = 0, whole = 0, line_no = 0;
  std::map<std::string, json> entries;
  while (pos < content.size()) {
    const auto end = content.find('\n', pos);
    if (end == std::string::npos) break;  // a torn last line: the unit runs again
    const std::string line = content.substr(pos, end - pos);
    ++line_no;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      fail_usage(fmt::format("--resume: {}: line {} is not JSON ({}); remove the folder or run with --force",
                             file.string(), line_no, e.what()));
    }
    if (line_no == 1) {
      if (!j.is_object() || j.value("journal", "") != kMagic || !j.contains("fingerprint"))
        fail_usage(fmt::format("--resume: {} is not a traitbench journal", file.string()));
      if (j.at("fingerprint") != fingerprint)
        fail_usage(fmt::format("--resume: {} is the journal of a different run ({} differ); run without --resume "
                               "into another folder, or with --force to start this one again",
                               file.string(), fingerprint_differences(j.at("fingerprint"), fingerprint)));
    } else {
      if (!j.is_object() || !j.contains("unit") || !j.contains("output"))
        fail_usage(fmt::format("--resume: {}: line {} is not a unit entry", file.string(), line_no));
      entries[text(j.at("unit"))] = j.at("output");
    }
    pos = end + 1;
    whole = pos;
  }
  if (line_no == 0) fail_usage(fmt::format("--resume: {} has no header line", file.string()));
  // Drop a torn last line so that appended lines start on a line of their own.
  std::error_code ec;
  fs::resize_file(file, whole, ec);
  if (ec) fail_input(fmt::format("cannot truncate {}: {}", file.string(), ec.message()));
  Journal j(file, open_or_fail(file, "ab"));
  j.entries_ = std::move(entries);
  return j;
}

const json* Journal::find(const json& unit) const {
  const auto it = entries_.find(text(unit));
  return it == entries_.end() ? nullptr : &it->second;
}

void Journal::append(const json& unit, const json& output) {
  const std::string line = text(json{{"unit", unit}, {"output", output}}) + "\n";
  const std::lock_guard guard(lock_);
  write_line(f_, file_, line);
  entries_[text(unit)] = output;
}

std::optional<json> journal_fingerprint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  if (!in || !std::getline(in, first)) return std::nullopt;
  try {
    const json j = json::parse(first);
    if (j.is_object() && j.value("journal", "") == kMagic && j.contains("fingerprint")) return j.at("fingerprint");
  } catch (const json::exception&) {
  }
  return std::nullopt;
}

bool is_traitbench_output(const fs::path& relative) {
  static const std::vector<std::string> files{"results.csv",     "summary.csv",  "summary.json", "report.md",
                                              "report.html",     "run.json",     "journal.jsonl",
                                              "segmentation.csv", "matches.csv", "stages.csv"};
  const std::string s = relative.generic_string();
  if (s == "plots") return true;
  for (const auto& f : files)
    if (s == f) return true;
  return false;
}

void prepare_out_folder(const fs::path& out, const json& fingerprint, bool resume, bool force) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) fail_usage(fmt::format("--out {}: exists and is not a folder", out.string()));
  std::vector<fs::path> ours;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (is_traitbench_output(e.path().filename())) ours.push_back(e.path());
  std::sort(ours.begin(), ours.end());
  if (resume || ours.empty()) return;
  // A journal alone with no unit in it (a run refused at its start, or
  // interrupted before any unit ended) holds nothing to mix with.
  if (ours.size() == 1 && ours[0].filename() == "journal.jsonl") {
    std::ifstream in(ours[0], std::ios::binary);
    std::string line;
    int lines = 0;
    while (lines < 2 && std::getline(in, line)) ++lines;
    if (lines <= 1) return;
  }
  const auto previous = journal_fingerprint(out / "journal.jsonl");
  const bool same = previous && *previous == fingerprint;
  if (!same && !force) {
    std::string names;
    for (const auto& p : ours) names += (names.empty() ? "" : ", ") + p.filename().string();
    fail_usage(fmt::format("--out {} holds the outputs of {} ({}); choose a new folder, --resume it, or --force "
                           "to remove traitbench's files there and run again",
                           out.string(), previous ? "a different run" : "an unknown run", names));
  }
  // The same run again, or --force: none of the old files may outlive it.
  for (const auto& p : ours) {
    fs::remove_all(p, ec);
    if (ec) fail_input(fmt::format("--out {}: cannot remove {}: {}", out.string(), p.string(), ec.message()));
  }
}

}  // namespace tb
