#include "methods/method.hpp"

#include <fmt/format.h>

namespace tb {

void check_entry(const Method& method) {
  if (!method.measure) fail_usage("method catalogue: method " + method.id + " has no measure function");
  if (method.traits.empty()) fail_usage("method catalogue: method " + method.id + " declares no traits");
  if (method.citation.paper.empty()) fail_usage("method catalogue: method " + method.id + " has no citation");
}

std::string with_owner(const std::string& id, const std::string& message) {
  // Already named: "<id>: ...", "<id> (view 3): ...".
  if (message.size() > id.size() && message.compare(0, id.size(), id) == 0 &&
      (message[id.size()] == ':' || message[id.size()] == ' '))
    return message;
  return id + ": " + message;
}

std::vector<std::string> split_globs(const std::string& globs) {
  std::vector<std::string> patterns;
  std::size_t start = 0;
  while (start <= globs.size()) {
    auto comma = globs.find(',', start);
    if (comma == std::string::npos) comma = globs.size();
    auto p = globs.substr(start, comma - start);
    if (!p.empty()) patterns.push_back(p);
    start = comma + 1;
  }
  return patterns;
}

std::string join_ids(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s.empty() ? "none" : s;
}

bool glob_match(const std::string& pattern, const std::string& text) noexcept {
  // Iterative matcher with single-star backtracking: linear in practice.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace tb
