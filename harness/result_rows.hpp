// What a run produces: one row per sample x method x trait, failed or not,
// and the run they belong to. Method runs (harness/run.hpp), pipelines
// (harness/pipeline.hpp) and merged shards (harness/merge.hpp) all make
// these; every output file (harness/outputs.hpp) is written from them.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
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

struct ResultRow {
  std::string sample_id;
  std::string method;
  Trait trait = Trait::LeafLength;
  std::optional<double> truth;      // SI; unknown when absent
  std::optional<double> estimate;   // SI; absent when failed
  bool ok = false;
  bool load_failed = false;         // !ok because the sample could not be read (no method ran)
  std::string error;                // the message when !ok
  double seconds = 0.0;             // wall time of the method call (not the load)
  std::string group, species;       // copied from the sample for breakdowns
  std::string notes;                // the method's notes for this sample ("key points: ..."), "; "-joined
  std::map<std::string, double> details;  // the method's typed diagnostics (Measurement::details), SI
};

struct RunResult {
  std::string dataset;
  std::vector<std::string> methods;  // ids, in run order
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  Shard shard;
  double wall_seconds = 0.0;
  std::vector<ResultRow> rows;       // sample order, then method order, then trait order
};

}  // namespace tb
