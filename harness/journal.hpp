// OUT/journal.jsonl: the finished work units of a run, appended as they end,
// so that an interrupted run (Ctrl-C, SIGKILL, a node that went away) can go
// on with `run --resume` instead of starting again.
//   line 1     {"journal":"traitbench run","version":1,"fingerprint":{...}}:
//              what makes a run this run (run_fingerprint: dataset hash,
//              pipeline, methods with every option's effective value, seed,
//              shard, commit); a resume refuses any other
//   then       one line per finished unit, in the order units ended:
//              {"unit":{...the unit's JSON...},"output":{...its output...}}
//              (harness/unit_json.hpp), exact for every double
// Each line goes out in one write() and is flushed, so a killed run leaves
// whole lines and at most one torn last line, which a resume drops. (Not
// fsync'ed: the lines survive the process, not a power cut.) Units are
// matched by their JSON, so a resume needs no more than the same plan.
//
// The output folder rule (prepare_out_folder): a run writes into a folder
// that is new, empty, holds none of traitbench's own files, or holds a run
// with the same fingerprint; another run's folder is refused (exit 2) unless
// --force, which removes traitbench's own files there first, so old results
// are never left beside new ones.
#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "harness/result_rows.hpp"
#include "harness/run_provenance.hpp"

namespace tb {

class Journal {
 public:
  // Starts OUT/journal.jsonl afresh (replacing any) with the header.
  static Journal start(const std::filesystem::path& file, const nlohmann::json& fingerprint);
  // Reads OUT/journal.jsonl and goes on appending to it; throws tb::Error
  // (Usage) naming the file when it is absent, not a journal, or of another
  // run (saying which fields differ).
  static Journal resume(const std::filesystem::path& file, const nlohmann::json& fingerprint);

  Journal(Journal&&) noexcept;
  Journal& operator=(Journal&&) = delete;
  Journal(const Journal&) = delete;
  ~Journal();

  // The output recorded for a unit (by its JSON), or nullptr.
  [[nodiscard]] const nlohmann::json* find(const nlohmann::json& unit) const;
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  // Appends and flushes one line; thread-safe. Throws tb::Error (Input) on a
  // failed write.
  void append(const nlohmann::json& unit, const nlohmann::json& output);
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  Journal(std::filesystem::path file, std::FILE* f) : file_(std::move(file)), f_(f) {}
  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
  std::map<std::string, nlohmann::json> entries_;  // unit JSON text -> output
  std::mutex lock_;
};

// The fingerprint in a journal's header; nullopt when the file is absent or
// its first line is not a journal header.
[[nodiscard]] std::optional<nlohmann::json> journal_fingerprint(const std::filesystem::path& file);

// "seed (journal 1, this run 2); methods": the fields of two fingerprints
// that differ, for the messages that refuse another run's journal.
[[nodiscard]] std::string fingerprint_differences(const nlohmann::json& journal, const nlohmann::json& current);

// The files a run, pipeline or merge writes into its folder (plots/ too).
[[nodiscard]] bool is_traitbench_output(const std::filesystem::path& relative);

// Applies the output folder rule above before a run. resume: the folder
// must hold this run's journal (checked by Journal::resume, not here).
// Throws tb::Error (Usage) naming the folder and what is in it.
void prepare_out_folder(const std::filesystem::path& out, const nlohmann::json& fingerprint, bool resume, bool force);

}  // namespace tb
