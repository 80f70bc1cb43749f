// The one interface every measurement method sits behind. A method declares
// its id (`fam.name`, living in methods/fam/name.{hpp,cpp}), its level, the
// traits it produces, its citation, its options (declared once in its
// options struct's table(), methods/options.hpp) and whether it is
// deterministic given a seed. It takes a Sample and settings and returns
// trait values, or throws tb::Error naming the value it declined; the
// harness prefixes the method id to the message.
//
// A method file exposes its typed function (`Result fam_name(const
// PointCloud&, const Options& = {})`) and one catalogue entry built by
// make_method from it; methods/catalogue.cpp lists every entry.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "core/sample.hpp"
#include "core/traits.hpp"
#include "methods/catalogue.hpp"
#include "methods/options.hpp"

namespace tb {

struct Citation {
  std::string paper;    // key of ../shared/paper-tables/README.md, e.g. "mvs-ornamentals"
  std::string section;  // e.g. "II-G-2, eq. 5-6"
  [[nodiscard]] std::string text() const { return paper + " " + section; }
};

// What a method returns for one sample.
struct Measurement {
  std::map<Trait, double> values;          // SI units
  // Typed diagnostics of this call, SI, named with their unit where they
  // have one ("facets", "alpha_radius_m"): results.csv's `details` column.
  std::map<std::string, double> details;
  std::vector<std::string> notes;          // qualitative, e.g. "key points: from the sample"
};

struct MethodCall {
  Settings settings;        // --set key=value overrides
  std::uint64_t seed = 0;   // for every random choice the method makes
};

// What a method is, apart from its options and its function.
struct MethodInfo {
  std::string id = {};
  Level level = Level::Leaf;
  std::vector<Trait> traits = {};
  Citation citation = {};
  std::string summary = {};     // one line: what it does
  bool deterministic = true;    // same sample + seed -> same values
  // The sample must carry one of these parts (methods/stage.hpp: e.g. a stem
  // axis, "stem_axis" or "stem"), which a pipeline's stages supply and no
  // file reader does; empty: the points alone suffice.
  std::vector<std::string> needs_parts = {};
};

struct Method : MethodInfo {
  std::vector<OptionSpec> options;   // from the options struct's table()
  std::function<Measurement(const Sample&, const MethodCall&)> measure;
};

// The catalogue entry of a typed method: `fn(const Sample&, const Opts&)`
// or `fn(const Sample&, const Opts&, std::uint64_t seed)` returning a
// Measurement; the options come from Opts::table(), bound from the call's
// settings.
template <class Opts, class Fn>
[[nodiscard]] Method make_method(MethodInfo info, Fn fn) {
  Method m;
  static_cast<MethodInfo&>(m) = std::move(info);
  m.options = Opts::table().specs();
  m.measure = [fn = std::move(fn)](const Sample& sample, const MethodCall& call) -> Measurement {
    const Opts options = Opts::table().apply(call.settings);
    if constexpr (std::is_invocable_v<const Fn&, const Sample&, const Opts&, std::uint64_t>)
      return fn(sample, options, call.seed);
    else
      return fn(sample, options);
  };
  return m;
}

// Throws tb::Error (Usage) when a method has no measure function, no
// traits or no citation (Catalogue::add calls it).
void check_entry(const Method& method);

class MethodCatalogue : public Catalogue<Method> {
 public:
  MethodCatalogue() : Catalogue("method") {}
};

// Every built-in method (methods/catalogue.cpp).
[[nodiscard]] const MethodCatalogue& builtin_methods();

// `message` with "<id>: " in front, unless it already starts with the id.
[[nodiscard]] std::string with_owner(const std::string& id, const std::string& message);

}  // namespace tb
