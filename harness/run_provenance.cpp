#include "harness/run_provenance.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/format.hpp"
#include "harness/build_info.hpp"
#include "harness/provenance.hpp"
#include "methods/method.hpp"
#include "methods/stage.hpp"

// The library versions CMake found, passed to this file only
// (harness/CMakeLists.txt).
#ifndef TB_LIBRARY_VERSIONS
#define TB_LIBRARY_VERSIONS ""
#endif

namespace tb {
namespace {

namespace fs = std::filesystem;

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::string_view s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // separator
  }
  [[nodiscard]] std::string hex() const { return fmt::format("{:016x}", h); }
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "";
}

nlohmann::json machine() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  utsname u{};
  ::uname(&u);
  return {{"host", host},
          {"cpu", cpu_model()},
          {"logical_cores", std::thread::hardware_concurrency()},
          {"kernel", fmt::format("{} {} {}", u.sysname, u.release, u.machine)}};
}

nlohmann::json libraries() {
  // "name=version;name=version" from CMake.
  nlohmann::json j = nlohmann::json::object();
  std::stringstream ss(TB_LIBRARY_VERSIONS);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) j[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return j;
}

// Every option of an id (method or stage) with its effective value.
nlohmann::json effective_options(const std::vector<OptionSpec>& specs, const Settings& overrides) {
  nlohmann::json o = nlohmann::json::object();
  for (const auto& spec : specs) {
    if (auto it = overrides.find(spec.key); it != overrides.end()) o[spec.key] = it->second;
    else if (spec.type == OptionType::Boolean) o[spec.key] = spec.default_value != 0.0;
    else o[spec.key] = spec.default_value;
  }
  return o;
}

}  // namespace

std::map<std::string, std::string> sample_truth_hashes(const RunResult& run) {
  std::map<std::string, std::map<Trait, double>> truth;
  for (const auto& r : run.rows) {
    auto& t = truth[r.sample_id];
    if (r.truth) t[r.trait] = *r.truth;
  }
  std::map<std::string, std::string> out;
  for (const auto& [id, traits] : truth) {
    if (traits.empty()) {
      out[id] = "";
      continue;
    }
    Fnv f;
    for (const auto& [t, v] : traits) f.add(fmt::format("{}={}", trait_id(t), format_shortest(v)));
    out[id] = f.hex();
  }
  return out;
}

std::string run_truth_hash(const RunResult& run) {
  Fnv f;
  for (const auto& [id, h] : sample_truth_hashes(run)) {
    f.add(id);
    f.add(h);
  }
  return f.hex();
}

std::string bytes_hash(std::string_view bytes) {
  Fnv f;
  f.add(bytes);
  return f.hex();
}

std::string dataset_hash(const fs::path& root) {
  if (root.empty()) return "";
  Fnv f;
  std::ifstream in(root / "manifest.csv", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  f.add(bytes.str());
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file(ec)) files.emplace_back(fs::relative(it->path(), root, ec).generic_string(), it->file_size(ec));
  }
  std::sort(files.begin(), files.end());
  for (const auto& [path, size] : files) {
    f.add(path);
    f.add(std::to_string(size));
  }
  return f.hex();
}

namespace {

nlohmann::json methods_json(const RunResult& run, const RunProvenance& p) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& id : run.methods) {
    const Settings none;
    const auto it = p.settings.find(id);
    const Settings& over = it == p.settings.end() ? none : it->second;
    const Method* m = builtin_methods().find(id);
    methods.push_back({{"id", id}, {"options", m ? effective_options(m->options, over) : nlohmann::json(over)}});
  }
  return methods;
}

nlohmann::json stage_settings_json(const RunProvenance& p) {
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [id, over] : p.settings)
    if (const Stage* s = builtin_stages().find(id)) stages[id] = effective_options(s->options, over);
  return stages;
}

}  // namespace

nlohmann::json run_fingerprint(const RunResult& run, const RunProvenance& p) {
  nlohmann::json j;
  j["commit"] = commit_of(build_source_dir()).commit;
  j["dataset"] = run.dataset;
  j["dataset_hash"] = dataset_hash(p.dataset_root);
  j["pipeline"] = p.pipeline;
  j["methods"] = methods_json(run, p);
  j["stage_settings"] = stage_settings_json(p);
  j["seed"] = run.seed;
  j["shard"] = fmt::format("{}/{}", run.shard.index, run.shard.count);
  return j;
}

std::string run_json(const RunResult& run, const RunProvenance& p, const std::string& command, int bootstrap_resamples) {
  nlohmann::json j;
  const SourceCommit src = commit_of(build_source_dir());
  j["traitbench"] = {{"version", "0.1.0"}, {"commit", src.commit}, {"dirty", src.dirty}};
  j["command"] = command;
  j["dataset"] = {{"name", run.dataset},
                  {"folder", p.dataset_root.empty() ? "" : fs::absolute(p.dataset_root).lexically_normal().string()}};
  j["dataset_hash"] = dataset_hash(p.dataset_root);
  j["pipeline"] = p.pipeline;
  j["methods"] = methods_json(run, p);
  if (const auto stages = stage_settings_json(p); !stages.empty()) j["stage_settings"] = stages;
  j["seed"] = run.seed;
  j["bootstrap_resamples"] = bootstrap_resamples;
  j["shard"] = fmt::format("{}/{}", run.shard.index, run.shard.count);
  j["jobs"] = p.jobs;
  j["truth_hash"] = run_truth_hash(run);
  std::map<std::string, std::string> group;
  for (const auto& r : run.rows) group.emplace(r.sample_id, r.group);
  nlohmann::json samples = nlohmann::json::array();
  std::set<std::string> seen;
  const auto hashes = sample_truth_hashes(run);
  for (const auto& r : run.rows)
    if (seen.insert(r.sample_id).second)
      samples.push_back({{"id", r.sample_id}, {"group", group[r.sample_id]}, {"truth_hash", hashes.at(r.sample_id)}});
  j["samples"] = samples;
  j["libraries"] = libraries();
  j["machine"] = machine();
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace tb
