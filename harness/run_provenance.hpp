// run.json: where a run came from, so that `compare` can tell "the method
// changed" from "the data or the truth changed", and a run folder plus its
// commit replays the run:
//   traitbench   version, the commit the binary was built from and whether
//                the tree was dirty
//   command      as typed; dataset (name, folder, hash), pipeline, methods
//                with every option's effective value, seed, bootstrap,
//                shard, jobs
//   truth_hash   over every sample's truth (sample id, trait, value)
//   samples      per sample: id, group, truth_hash (FNV-1a 64 of its
//                "trait=value" pairs, values as shortest round-trip text)
//   libraries    the versions compiled in (Eigen, PCL, CGAL, TBB, OpenCV,
//                Embree, nanoflann, fmt, yaml-cpp, nlohmann-json, Boost)
//   machine      host name, CPU model, logical cores, kernel
// The dataset hash is FNV-1a 64 over manifest.csv's bytes and the relative
// path and size of every file under the dataset folder (sizes, not bytes:
// hashing a 1 GB dataset would cost more than the run), "" for built-in data.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "harness/result_rows.hpp"
#include "methods/options.hpp"

namespace tb {

struct RunProvenance {
  std::filesystem::path dataset_root;          // empty: built-in data
  std::string pipeline;                        // empty: a method run
  std::map<std::string, Settings> settings;    // --set overrides, per method or stage id
  int jobs = 0;
};

// FNV-1a 64 of the sample's truth; "" when it has none.
[[nodiscard]] std::map<std::string, std::string> sample_truth_hashes(const RunResult& run);
// Over every sample's (id, truth hash), in sample id order.
[[nodiscard]] std::string run_truth_hash(const RunResult& run);
// FNV-1a 64 of `bytes`, 16 hex digits (an experiment file's hash).
[[nodiscard]] std::string bytes_hash(std::string_view bytes);
// See above; "" for an empty path.
[[nodiscard]] std::string dataset_hash(const std::filesystem::path& root);

// What makes a run this run, for its journal (harness/journal.hpp): the
// commit, dataset name and hash, pipeline, methods with every option's
// effective value, stage settings, seed and shard (not jobs, bootstrap or
// the machine, which do not change a unit's rows). `run` needs only its
// dataset, methods, seed and shard.
[[nodiscard]] nlohmann::json run_fingerprint(const RunResult& run, const RunProvenance& provenance);

// The text of run.json.
[[nodiscard]] std::string run_json(const RunResult& run, const RunProvenance& provenance, const std::string& command,
                                   int bootstrap_resamples);

}  // namespace tb
