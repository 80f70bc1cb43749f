// Strict reading of YAML configuration files (experiments, pipelines, the
// audit's paper knowledge, crop files): every key known, every value of the
// expected type, and every error naming the file, the line and the key,
//   "experiment: results/experiments/x.yaml:12: sweeps.noise.values: required"
// (the line from yaml-cpp's Mark), so that a typo stops the run instead of
// falling back to a default without a word.
//
// A reader walks the document with Value: `expect_keys` refuses unknown keys,
// `get` / `required` convert with the key's line in the message, `fail` is
// for the reader's own checks (a value out of range, an unknown id).
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"

namespace tb::yaml {

// A parsed document and how its messages name it.
struct Document {
  std::string what;  // the component, e.g. "experiment" ("" for none)
  std::string name;  // the file's path, or the name of a file built into the binary
  YAML::Node root;
};

// Parses a file or a text; a syntax error throws tb::Error (Input)
// "WHAT: NAME:LINE: message", an unreadable file "WHAT: NAME: cannot read the file".
[[nodiscard]] Document parse_file(const std::filesystem::path& path, std::string what);
[[nodiscard]] Document parse_text(std::string_view text, std::string name, std::string what);

// What a value's type is called in messages ("an integer", "a list of numbers").
template <class T>
constexpr std::string_view type_name() {
  using Texts = std::vector<std::string>;
  if constexpr (std::is_same_v<T, std::string>) return "text";
  else if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_same_v<T, int>) return "an integer";
  else if constexpr (std::is_same_v<T, std::uint64_t>) return "a non-negative integer";
  else if constexpr (std::is_same_v<T, double>) return "a number";
  else if constexpr (std::is_same_v<T, std::vector<double>>) return "a list of numbers";
  else if constexpr (std::is_same_v<T, Texts>) return "a list of texts";
  else if constexpr (std::is_same_v<T, std::map<std::string, std::string>>) return "a mapping of texts";
  else if constexpr (std::is_same_v<T, std::map<std::string, Texts>>) return "a mapping of lists of texts";
  else if constexpr (std::is_same_v<T, std::map<std::string, std::map<std::string, std::string>>>)
    return "a mapping of mappings";
  else static_assert(sizeof(T) == 0, "name the type for messages here");
}

// One node of a document while a reader walks it: the node, where it is,
// and the dotted key that leads to it ("sweeps.noise.values").
class Value {
 public:
  Value(std::shared_ptr<const Document> document, YAML::Node node, std::string key);
  // The document's root.
  explicit Value(const Document& document);

  [[nodiscard]] const YAML::Node& node() const noexcept { return node_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const Document& document() const noexcept { return *document_; }
  // 1-based; 0 when yaml-cpp knows none.
  [[nodiscard]] int line() const noexcept;
  [[nodiscard]] bool is_map() const { return node_.IsMap(); }
  [[nodiscard]] bool is_list() const { return node_.IsSequence(); }
  [[nodiscard]] bool is_scalar() const { return node_.IsScalar(); }
  // The same node under another key in messages (a list item named by its name).
  [[nodiscard]] Value renamed(std::string key) const { return {document_, node_, std::move(key)}; }

  // Throws tb::Error (Input) "WHAT: NAME:LINE: KEY: why" (KEY left out at the top).
  [[noreturn]] void fail(std::string_view why) const;
  // Throws the same at the line of `key` inside this map (of the map itself
  // when the key is absent), naming KEY.key.
  [[noreturn]] void fail_at(std::string_view key, std::string_view why) const;
  // Rethrows `cause` (from the code a reader checks a value with: an
  // unknown preset, a bad option value) with this value's place in front,
  // keeping its kind.
  [[noreturn]] void fail(const Error& cause) const;
  // Calls f; an error it throws is rethrown with this value's place.
  template <class F>
  decltype(auto) checked(F&& f) const {
    try {
      return f();
    } catch (const Error& e) {
      fail(e);
    }
  }

  // ---- mappings
  // Throws unless this is a mapping: `expected` says what it should hold
  // ("a mapping of keys").
  void expect_map(std::string_view expected = "expected a mapping of keys") const;
  // Throws unless this is a mapping whose every key is one of `known`.
  void expect_keys(std::initializer_list<std::string_view> known) const;
  [[nodiscard]] bool has(std::string_view key) const;
  // The value of `key`, nullopt when absent.
  [[nodiscard]] std::optional<Value> find(std::string_view key) const;
  // The value of `key`; throws "required" when absent.
  [[nodiscard]] Value at(std::string_view key) const;
  // The entries in the order of the file (keys as text).
  [[nodiscard]] std::vector<std::pair<std::string, Value>> entries() const;

  // ---- lists
  // The items of a list (each under this key); throws unless this is one.
  [[nodiscard]] std::vector<Value> items() const;
  // A list's items, or this one value as a list of one.
  [[nodiscard]] std::vector<Value> one_or_list() const;

  // ---- scalars and converted values
  // This value as T; throws "cannot read 'TEXT' as TYPE".
  template <class T>
  [[nodiscard]] T as() const {
    try {
      return node_.as<T>();
    } catch (const YAML::Exception&) {
      fail(cannot_read(type_name<T>()));
    }
  }
  // The value of `key` as T, `fallback` when absent.
  template <class T>
  [[nodiscard]] T get(std::string_view key, T fallback) const {
    const auto v = find(key);
    return v ? v->template as<T>() : std::move(fallback);
  }
  template <class T>
  [[nodiscard]] T required(std::string_view key) const {
    return at(key).template as<T>();
  }

 private:
  // "WHAT: NAME:LINE: KEY", the front of every message.
  [[nodiscard]] std::string place() const;
  [[nodiscard]] std::string cannot_read(std::string_view type) const;
  [[nodiscard]] std::string child_key(std::string_view key) const;

  std::shared_ptr<const Document> document_;
  YAML::Node node_;
  std::string key_;
};

}  // namespace tb::yaml
