#include "core/yaml.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace tb::yaml {
namespace {

std::string prefix(const Document& d) { return d.what.empty() ? std::string() : d.what + ": "; }

std::string where(const Document& d, int line) {
  return line > 0 ? fmt::format("{}{}:{}", prefix(d), d.name, line) : prefix(d) + d.name;
}

Document parse(std::string_view text, std::string name, std::string what) {
  Document d{std::move(what), std::move(name), {}};
  try {
    d.root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail_input(fmt::format("{}: {}", where(d, e.mark.is_null() ? 0 : e.mark.line + 1), e.msg));
  }
  return d;
}

}  // namespace

Document parse_file(const std::filesystem::path& path, std::string what) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    Document d{std::move(what), path.string(), {}};
    fail_input(fmt::format("{}: cannot read the file", where(d, 0)));
  }
  return parse(text.str(), path.string(), std::move(what));
}

Document parse_text(std::string_view text, std::string name, std::string what) {
  return parse(text, std::move(name), std::move(what));
}

Value::Value(std::shared_ptr<const Document> document, YAML::Node node, std::string key)
    : document_(std::move(document)), node_(std::move(node)), key_(std::move(key)) {}

Value::Value(const Document& document)
    : Value(std::make_shared<const Document>(document), document.root, std::string()) {}

int Value::line() const noexcept {
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

std::string Value::place() const {
  const std::string at = where(*document_, line());
  return key_.empty() ? at : at + ": " + key_;
}

void Value::fail(std::string_view why) const { fail_input(place() + ": " + std::string(why)); }

void Value::fail(const Error& cause) const { throw Error(cause.kind(), place() + ": " + cause.what()); }

void Value::fail_at(std::string_view key, std::string_view why) const {
  if (const auto v = find(key)) v->fail(why);
  renamed(child_key(key)).fail(why);
}

std::string Value::child_key(std::string_view key) const {
  return key_.empty() ? std::string(key) : key_ + "." + std::string(key);
}

std::string Value::cannot_read(std::string_view type) const {
  return fmt::format("cannot read '{}' as {}", YAML::Dump(node_), type);
}

void Value::expect_map(std::string_view expected) const {
  if (!node_.IsMap()) fail(expected);
}

void Value::expect_keys(std::initializer_list<std::string_view> known) const {
  expect_map();
  for (const auto& kv : node_) {
    const Value key(document_, kv.first, child_key(kv.first.Scalar()));
    if (!kv.first.IsScalar()) key.fail("a key must be text");
    if (std::find(known.begin(), known.end(), kv.first.Scalar()) == known.end()) key.fail("unknown key");
  }
}

bool Value::has(std::string_view key) const { return node_.IsMap() && node_[std::string(key)].IsDefined(); }

std::optional<Value> Value::find(std::string_view key) const {
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) return std::nullopt;
  return Value(document_, child, child_key(key));
}

Value Value::at(std::string_view key) const {
  if (auto v = find(key)) return *v;
  renamed(child_key(key)).fail("required");
}

std::vector<std::pair<std::string, Value>> Value::entries() const {
  expect_map();
  std::vector<std::pair<std::string, Value>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    out.emplace_back(key, Value(document_, kv.second, child_key(key)));
  }
  return out;
}

std::vector<Value> Value::items() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<Value> out;
  for (const auto& n : node_) out.emplace_back(document_, n, key_);
  return out;
}

std::vector<Value> Value::one_or_list() const {
  if (!node_.IsSequence()) return {*this};
  return items();
}

}  // namespace tb::yaml
