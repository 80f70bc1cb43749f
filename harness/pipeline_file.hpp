// Pipeline files: a named pipeline (harness/pipeline.hpp) as YAML data. The
// built-in ones are harness/pipelines/<name>.yaml, embedded into the binary.
//
//   name: corn-tof                         # required; a built-in's file is <name>.yaml
//   level: plant                           # plant (default) | leaf
//   citation: {paper: corn-tof, section: "2.1-2.4, 3.1-3.4"}   # both required
//   summary: one line                      # required
//   steps:                                 # in order; each:
//     - stage: filter.statistical_outlier  #   the stage id (required)
//       settings: {k: 10, alpha: 10}       #   where the paper's values differ from the stage's defaults
//       per_view: true                     #   apply to each raw view's cloud (default false)
//       per_leaf: false                    #   apply to each predicted leaf part (default false)
//       optional_without_views: false      #   registration: skipped when a sample has no views
//   measures:                              # method ids, or {method: ID, settings: {...}}
//     - stem.slice_ellipse
//   choices:                               # where the sequence is ours, one line each
//     - the plant is cut from the pot by a box above the pot's rim ...
//
// Settings are kept as their text (`2` stays "2"), as --set would pass them.
// Unknown keys and values of the wrong type are refused with the file, the
// line and the key; whether the stages and methods exist is
// validate_pipeline's to say.
#pragma once

#include <string>
#include <string_view>

#include "harness/pipeline.hpp"

namespace tb {

// Throws tb::Error (Input) "pipeline: NAME:LINE: KEY: problem".
[[nodiscard]] Pipeline parse_pipeline(std::string_view text, const std::string& name);

// A pipeline file outside the binary (`run --pipeline path/to/file.yaml`:
// e.g. an edited copy of a built-in's harness/pipelines/NAME.yaml), read
// once per path and kept for the process (the reference stays valid). Its name must differ from every built-in's, so that a report
// never names a built-in for an edited copy. Throws tb::Error (Input)
// naming the file: unreadable, malformed, or a built-in's name.
[[nodiscard]] const Pipeline& load_pipeline_file(const std::string& path);

}  // namespace tb
