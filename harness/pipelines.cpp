// The built-in pipelines, one per paper: the paper's sequence of stages with
// its printed parameters, then its measurements (methods.md, "Stages that
// turn raw scans into leaves"), read from harness/pipelines/<name>.yaml as
// built into the binary (harness/pipeline_file.hpp describes the format).
// Where a paper's order or a parameter is not printed, a file's `choices`
// says what we chose.
#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "harness/embedded_files.hpp"
#include "harness/pipeline.hpp"
#include "harness/pipeline_file.hpp"
#include "methods/catalogue.hpp"

namespace tb {

const std::vector<Pipeline>& builtin_pipelines() {
  static const std::vector<Pipeline> pipelines = [] {
    constexpr std::string_view folder = "harness/pipelines/";
    std::vector<Pipeline> v;
    for (const auto& file : embedded_files()) {
      if (!file.path.starts_with(folder)) continue;
      Pipeline p = parse_pipeline(file.text, std::string(file.path));
      // The file is named after the pipeline, so that its name finds it.
      if (std::string(file.path) != fmt::format("{}{}.yaml", folder, p.name))
        fail_input(fmt::format("pipeline: {}: name: '{}' is not the file's name", file.path, p.name));
      v.push_back(std::move(p));
    }
    return v;
  }();
  return pipelines;
}

const Pipeline& load_pipeline_file(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const Pipeline>> loaded;
  const std::lock_guard lock(mutex);
  if (const auto it = loaded.find(path); it != loaded.end()) return *it->second;
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(fmt::format("pipeline: cannot read the pipeline file {}", path));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto p = std::make_unique<const Pipeline>(parse_pipeline(text, path));
  for (const auto& b : builtin_pipelines())
    if (b.name == p->name)
      fail_input(fmt::format("pipeline: {}: name: '{}' is a built-in pipeline's; an edited copy needs a name of its own "
                             "(reports name the pipeline)",
                             path, p->name));
  return *loaded.emplace(path, std::move(p)).first->second;
}

std::vector<std::string> preprocessing_notes(const std::vector<std::string>& method_ids) {
  std::vector<std::string> notes;
  const MethodCatalogue& methods = builtin_methods();
  for (const auto& p : builtin_pipelines()) {
    std::vector<std::string> cleaning;
    for (const auto& s : p.steps)
      if (s.stage.starts_with("filter.") || s.stage.starts_with("smooth.")) cleaning.push_back(s.stage);
    if (cleaning.empty()) continue;
    std::vector<std::string> ran;
    for (const auto& id : method_ids) {
      const Method* m = methods.find(id);
      if (!m || m->citation.paper != p.citation.paper) continue;
      if (std::any_of(p.measures.begin(), p.measures.end(), [&](const PipelineMeasure& pm) { return pm.method == id; }))
        ran.push_back(id);
    }
    if (ran.empty()) continue;
    notes.push_back(fmt::format("`{}` measured the points as the dataset gives them; {} pipeline `{}` ({}) first "
                                "applies {} (`traitbench run --pipeline {}` runs {} so)",
                                fmt::join(ran, "`, `"), ran.size() == 1 ? "its paper's" : "their paper's", p.name,
                                p.citation.text(), fmt::join(cleaning, ", "), p.name,
                                ran.size() == 1 ? "it" : "them"));
  }
  return notes;
}

}  // namespace tb
