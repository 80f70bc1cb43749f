// What a run produces: one row per sample x method x trait, failed or not,
// and the run they belong to. Method runs (harness/run.hpp), pipelines
// (harness/pipeline.hpp) and merged shards (harness/merge.hpp) all make
// these; every output file (harness/outputs.hpp) is written from them.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/traits.hpp"

namespace tb {

// A deterministic partition of the samples for running on a scheduler
// (Slurm job arrays, GNU parallel): shard i of N takes the samples whose
// position in the manifest is i modulo N.
struct Shard {
  int index = 0;  // 0-based
  int count = 1;
  [[nodiscard]] bool takes(std::size_t position) const {
    return static_cast<int>(position % static_cast<std::size_t>(count)) == index;
  }
};
// Parses "i/N" (0 <= i < N); throws tb::Error (Usage).
[[nodiscard]] Shard parse_shard(const std::string& text);

// Why a row failed, as results.csv's `status` column names it (besides
// "ok"): the method declined or threw (error); its worker process died
// (crashed: a signal, the kernel's OOM killer); it ran past --timeout
// (timeout); it ran out of memory under --memory-limit, or any allocation
// failed (memory). harness/executor.hpp says who sets which.
// NotFound: a true organ the pipeline's segmentation did not deliver (no
// predicted leaf matches it, or the pipeline stopped before segmenting); it
// is coverage, counted as n_unmatched in the summaries, not as a failure of
// the method.
enum class Failure { Error, Crashed, Timeout, Memory, NotFound };
// "error", "crashed", "timeout", "memory", "not_found".
[[nodiscard]] const char* failure_name(Failure failure);
// The inverse of failure_name; nullopt for another text.
[[nodiscard]] std::optional<Failure> find_failure(std::string_view name);

struct ResultRow {
  std::string sample_id;
  std::string method;
  Trait trait = Trait::LeafLength;
  std::optional<double> truth;      // SI; unknown when absent
  std::optional<double> estimate;   // SI; absent when failed
  bool ok = false;
  bool load_failed = false;         // !ok because the sample could not be read (no method ran)
  std::string error;                // the message when !ok
  Failure failure = Failure::Error; // why, when !ok
  double seconds = 0.0;             // wall time of the method call (not the load)
  std::string group, species;       // copied from the sample for breakdowns
  std::string notes;                // the method's notes for this sample ("key points: ..."), "; "-joined
  std::map<std::string, double> details;  // the method's typed diagnostics (Measurement::details), SI
};

// results.csv's status of a row: "ok" or failure_name(row.failure).
[[nodiscard]] const char* row_status(const ResultRow& row);

struct RunResult {
  std::string dataset;
  std::vector<std::string> methods;  // ids, in run order
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  Shard shard;
  double wall_seconds = 0.0;
  std::vector<ResultRow> rows;       // sample order, then method order, then trait order
  // Units that did not finish (the run was interrupted: Ctrl-C, SIGTERM);
  // their rows are absent, so the rows are not the whole run's.
  std::size_t units_missing = 0;
  // Pipelines: predicted leaves that match no true leaf (organ_match.hpp's
  // spurious), by the plant's group; empty for runs of methods on given
  // samples. The summaries' n_spurious of leaf traits.
  std::map<std::string, std::size_t> spurious_leaves;
};

}  // namespace tb
