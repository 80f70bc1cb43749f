// The built-in pipelines, one per paper: the paper's sequence of stages with
// its printed parameters, then its measurements (methods.md, "Stages that
// turn raw scans into leaves"), read from harness/pipelines/<name>.yaml as
// built into the binary (harness/pipeline_file.hpp describes the format).
// Where a paper's order or a parameter is not printed, a file's `choices`
// says what we chose.
#include <fmt/format.h>

#include "core/error.hpp"
#include "harness/embedded_files.hpp"
#include "harness/pipeline.hpp"
#include "harness/pipeline_file.hpp"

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

}  // namespace tb
