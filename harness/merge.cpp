#include "harness/merge.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.hpp"

namespace tb {
namespace {

// What a shard's summary.json says about the run it belongs to.
struct ShardInfo {
  Shard shard;
  std::uint64_t seed = 0;
  std::string dataset;
  std::vector<std::string> methods;
};

ShardInfo read_shard_info(const std::filesystem::path& dir) {
  const auto path = dir / "summary.json";
  std::ifstream in(path);
  if (!in) fail_input(fmt::format("merge: {}: cannot open (is {} the output folder of a run?)", path.string(), dir.string()));
  try {
    const auto j = nlohmann::json::parse(in);
    const auto& run = j.at("run");
    ShardInfo info;
    info.shard = parse_shard(run.at("shard").get<std::string>());
    info.seed = run.at("seed").get<std::uint64_t>();
    info.dataset = run.at("dataset").get<std::string>();
    info.methods = run.at("methods").get<std::vector<std::string>>();
    return info;
  } catch (const nlohmann::json::exception& e) {
    fail_input(fmt::format("merge: {}: not a traitbench summary: {}", path.string(), e.what()));
  }
}

}  // namespace

RunResult merge_runs(const std::vector<std::filesystem::path>& shards, const Dataset* dataset) {
  if (shards.empty()) fail_usage("merge: no shard folders given");
  RunResult out;
  // The shards must be the N parts of one run: same N, seed, dataset and
  // methods, each index once. A missing shard would silently summarise part
  // of the data.
  std::vector<ShardInfo> infos;
  for (const auto& dir : shards) infos.push_back(read_shard_info(dir));
  const ShardInfo& first = infos.front();
  std::vector<int> seen(static_cast<std::size_t>(first.shard.count), -1);
  for (std::size_t s = 0; s < infos.size(); ++s) {
    const auto& info = infos[s];
    const auto where = shards[s].string();
    if (info.shard.count != first.shard.count)
      fail_input(fmt::format("merge: {} is shard {}/{} but {} is of {} shards", where, info.shard.index,
                             info.shard.count, shards[0].string(), first.shard.count));
    if (info.seed != first.seed || info.dataset != first.dataset || info.methods != first.methods)
      fail_input(fmt::format("merge: {} and {} are not shards of the same run (seed, dataset or methods differ)",
                             shards[0].string(), where));
    auto& slot = seen[static_cast<std::size_t>(info.shard.index)];
    if (slot >= 0)
      fail_input(fmt::format("merge: {} and {} are both shard {}/{}", shards[static_cast<std::size_t>(slot)].string(),
                             where, info.shard.index, info.shard.count));
    slot = static_cast<int>(s);
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (seen[i] < 0) fail_input(fmt::format("merge: shard {}/{} is missing", i, first.shard.count));
  out.seed = first.seed;
  out.methods = first.methods;
  out.dataset = first.dataset;

  std::map<std::string, std::size_t> owner;  // sample id -> shard index
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (auto& row : read_results_csv(shards[s] / "results.csv")) {
      auto [it, fresh] = owner.try_emplace(row.sample_id, s);
      if (!fresh && it->second != s)
        fail_input(fmt::format("merge: sample {} is in both {} and {}: the shards overlap", row.sample_id,
                               shards[it->second].string(), shards[s].string()));
      out.rows.push_back(std::move(row));
    }
  }
  out.samples = owner.size();
  if (dataset) {
    std::map<std::string, std::size_t> position;
    for (std::size_t i = 0; i < dataset->samples.size(); ++i) position[dataset->samples[i].meta.id] = i;
    for (auto& row : out.rows) {
      auto p = position.find(row.sample_id);
      if (p == position.end())
        fail_input(fmt::format("merge: sample {} is not in the dataset {}", row.sample_id, dataset->name));
      row.group = dataset->samples[p->second].meta.group;
      row.species = dataset->samples[p->second].meta.species;
    }
    // Samples that no method applies to have no rows; the others must all be there.
    std::set<Level> levels;
    for (const auto& row : out.rows) levels.insert(dataset->samples[position[row.sample_id]].meta.level);
    for (const auto& src : dataset->samples)
      if (levels.count(src.meta.level) && !owner.count(src.meta.id))
        fail_input(fmt::format("merge: sample {} of the dataset is in no shard", src.meta.id));
    std::stable_sort(out.rows.begin(), out.rows.end(), [&](const ResultRow& a, const ResultRow& b) {
      return position[a.sample_id] < position[b.sample_id];
    });
  }
  return out;
}

}  // namespace tb
