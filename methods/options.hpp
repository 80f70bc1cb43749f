// Method and stage options, declared once. Each method keeps its options in
// one struct whose fields carry the paper's defaults (a default-constructed
// struct is the paper's method); the struct's static `table()` describes
// every field once: key, valid range, unit, one-line meaning and source (the
// paper's section, or "ours: <why>"). Everything else is generated from that
// table: `--set key=value` parsing and range checks, the check of a struct a
// C++ caller filled in, `traitbench list methods --options` and
// docs/catalogue.md (`traitbench list docs`).
//
//   struct FooOptions {
//     int neighbours = 150;
//     double radius = 0.067;
//     [[nodiscard]] static const OptionTable<FooOptions>& table();
//   };
//   const OptionTable<FooOptions>& FooOptions::table() {
//     using O = FooOptions;
//     static const auto t = OptionTable<O>()
//         .option("neighbours", &O::neighbours, Range::closed(3, 1000), "count",
//                 "K: neighbours of each point's PCA", "mvs-ornamentals III-D-3")
//         .option("radius", &O::radius, Range::above(0), "m", "facet radius r", "III-D-3");
//     return t;
//   }
//
// Error messages name the option and the value, never the method: the
// harness (run_one, apply_stage) prefixes the method or stage id.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace tb {

// Raw `key=value` settings as given on a command line or in a manifest.
using Settings = std::map<std::string, std::string>;

// Parses "key=value" into `settings`; throws tb::Error (Usage) on a missing '='.
void add_setting(Settings& settings, const std::string& key_equals_value);

enum class OptionType { Real, Integer, Boolean };

// A valid range of an option. Bounds are inclusive unless marked open.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  [[nodiscard]] static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  [[nodiscard]] static constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  [[nodiscard]] static constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
  [[nodiscard]] static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
  [[nodiscard]] static constexpr Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  [[nodiscard]] static constexpr Range above(double lo) {  // (lo, inf)
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  [[nodiscard]] static constexpr Range any() { return {}; }

  [[nodiscard]] bool contains(double v) const noexcept {
    if (std::isnan(v)) return false;
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  // "[3, 1000]", "(0, 90]", "[0, inf]".
  [[nodiscard]] std::string text() const;
};

struct OptionSpec {
  std::string key;
  OptionType type = OptionType::Real;
  double default_value = 0.0;
  Range range;
  std::string unit;     // "m", "deg", "count", "" for dimensionless or boolean
  std::string meaning;  // one line
  std::string source;   // "eggplant-lw 2.2" or "ours: <why>"
};

// "real", "integer", "boolean".
[[nodiscard]] const char* option_type_name(OptionType type) noexcept;

// Parses and checks one value against its spec; throws tb::Error (Usage)
// "option KEY ..." naming the key and the value.
[[nodiscard]] double parse_option_value(const OptionSpec& spec, const std::string& text);

// Throws tb::Error (Usage) when a key of `settings` is not among `specs`,
// listing the known keys.
void check_known_keys(const std::vector<OptionSpec>& specs, const Settings& settings);

// check_known_keys, then every value parsed and range-checked: what a run
// does before any work, so a bad --set fails at once, not on every sample.
// `owner` (a method or stage id) prefixes the message.
void validate_settings(const std::string& owner, const std::vector<OptionSpec>& specs, const Settings& settings);

// Throws tb::Error (Method) "option KEY = VALUE is outside its valid range
// [a, b]" when `value` (a field of a filled-in struct) is out of range.
void check_option_value(const OptionSpec& spec, double value);

// Throws tb::Error (Usage) when a spec's default is outside its own range
// (a mistake in a table, caught when the catalogue is built).
void check_default(const OptionSpec& spec);

// The description of one options struct: what the harness binds, checks and
// prints. Built once per struct (a function-local static in its table()).
template <class Opts>
class OptionTable {
 public:
  // A numeric or boolean field; `C` is Opts or one of its base classes (an
  // options struct may inherit a shared group of options).
  template <class C, class Field>
  OptionTable& option(std::string key, Field C::*field, Range range, std::string unit, std::string meaning,
                      std::string source) {
    static_assert(std::is_base_of_v<C, Opts>, "the field must belong to the options struct or a base of it");
    static_assert(std::is_arithmetic_v<Field>, "options are numbers or booleans");
    OptionSpec spec;
    spec.key = std::move(key);
    spec.type = std::is_same_v<Field, bool>  ? OptionType::Boolean
                : std::is_integral_v<Field> ? OptionType::Integer
                                            : OptionType::Real;
    spec.default_value = static_cast<double>(Opts{}.*field);
    spec.range = std::is_same_v<Field, bool> ? Range::closed(0, 1) : range;
    spec.unit = std::move(unit);
    spec.meaning = std::move(meaning);
    spec.source = std::move(source);
    check_default(spec);
    specs_.push_back(std::move(spec));
    setters_.push_back([field](Opts& o, double v) { o.*field = static_cast<Field>(v); });
    getters_.push_back([field](const Opts& o) { return static_cast<double>(o.*field); });
    return *this;
  }

  // A boolean field (range [0, 1], no unit).
  template <class C>
  OptionTable& flag(std::string key, bool C::*field, std::string meaning, std::string source) {
    return option(std::move(key), field, Range::closed(0, 1), "", std::move(meaning), std::move(source));
  }

  // Every option of a base class's table (`Base` a base of Opts).
  template <class Base>
  OptionTable& include(const OptionTable<Base>& base) {
    static_assert(std::is_base_of_v<Base, Opts>, "include a table of a base class");
    for (std::size_t i = 0; i < base.specs().size(); ++i) {
      OptionSpec spec = base.specs()[i];
      spec.default_value = base.get(Opts{}, i);  // a derived struct may change a base default
      specs_.push_back(std::move(spec));
      setters_.push_back([&base, i](Opts& o, double v) { base.set(o, i, v); });
      getters_.push_back([&base, i](const Opts& o) { return base.get(o, i); });
    }
    return *this;
  }

  [[nodiscard]] const std::vector<OptionSpec>& specs() const noexcept { return specs_; }

  // The defaults overridden by `settings`; throws tb::Error (Usage) on an
  // unknown key or a bad value, naming the key and the value.
  [[nodiscard]] Opts apply(const Settings& settings) const {
    check_known_keys(specs_, settings);
    Opts opts{};
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (auto it = settings.find(specs_[i].key); it != settings.end())
        setters_[i](opts, parse_option_value(specs_[i], it->second));
    return opts;
  }

  // Throws tb::Error (Method) when a field of `opts` is outside its range
  // (or not finite): what a method does first with a struct a C++ caller
  // filled in.
  void check(const Opts& opts) const {
    for (std::size_t i = 0; i < specs_.size(); ++i) check_option_value(specs_[i], getters_[i](opts));
  }

  [[nodiscard]] double get(const Opts& opts, std::size_t i) const { return getters_[i](opts); }
  void set(Opts& opts, std::size_t i, double v) const { setters_[i](opts, v); }

 private:
  std::vector<OptionSpec> specs_;
  std::vector<std::function<void(Opts&, double)>> setters_;
  std::vector<std::function<double(const Opts&)>> getters_;
};

// A struct without options (the paper's method has no parameters) still
// has a table, an empty one.
struct NoOptions {
  [[nodiscard]] static const OptionTable<NoOptions>& table() {
    static const OptionTable<NoOptions> t;
    return t;
  }
};

}  // namespace tb
